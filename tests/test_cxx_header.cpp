// The C++ header (include/kpmp/kpmp.hpp) alone: a program built against the
// shared library with nothing but that header plans a bundled scene.
#include <optional>
#include <string>

#include "kpmp/kpmp.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

namespace
{
    void test_plans_a_bundled_scene(void **)
    {
        const kpmp::Scene scene = kpmp::Scene::load(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        assert_string_equal(scene.name().c_str(), "holonomic-push");
        assert_int_equal(scene.objectCount(), 2);
        kpmp::Planner planner(scene, "kpiece", KPMP_MODE_KAPPA, 1);
        planner.definition().time_limit_s = 60;
        const kpmp::Solution s = planner.solve();
        assert_true(s.solved() && s.metrics().replay_ok);
        const std::vector<kpmp::Pose> path = s.robotPoses();
        assert_int_equal(path.size(), s.metrics().path_steps + 1);
        assert_true(path.back().x > 8.0);  // at the goal, (8.5, 3) within 0.3 m
        assert_int_equal(s.objectPoses(0).size(), path.size());
        assert_true(s.json().find("\"path\"") != std::string::npos);
        assert_int_equal(s.seed(), 1);
    }

    void test_errors_carry_status_and_message(void **)
    {
        try
        {
            kpmp::Scene::load("/no/such/scene.json");
            fail();
        }
        catch (const kpmp::Error &e)
        {
            assert_int_equal(e.status(), KPMP_E_IO);
            assert_true(std::string(e.what()).find("/no/such/scene.json") != std::string::npos);
        }
        const kpmp::Scene scene = kpmp::Scene::load(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        kpmp::Planner planner(scene, "rrt");
        planner.param("grid_cells", 8);  // SyCLoP's, not RRT's
        try
        {
            planner.solve();
            fail();
        }
        catch (const kpmp::Error &e)
        {
            assert_int_equal(e.status(), KPMP_E_INVALID_ARGUMENT);
            assert_true(std::string(e.what()).find("grid_cells") != std::string::npos);
        }
    }
}  // namespace

namespace
{
    // A live world in C++: a state edited, a query in slices from it, the rest checked.
    void test_live_world(void **)
    {
        const kpmp::Scene scene = kpmp::Scene::load(KPMP_SOURCE_DIR "/scenes/car-push.json");
        kpmp::State state = scene.startState();
        auto [pose, velocity] = state.robot();
        pose.x += 0.2;
        state.setRobot(pose, velocity);
        assert_int_equal(state.jointCount(), 1);  // the steering
        state.setJoints({0.2});
        kpmp::State copy = state;
        copy.setPresent(1, false);
        assert_false(copy.object(1).present);
        assert_true(state.object(1).present);
        kpmp::Goal goal = scene.goal();
        goal.y -= 0.2;
        const kpmp::Scene derived = kpmp::Scene::derive(state, goal);
        assert_true(derived.json().find("\"steer\": 0.2") != std::string::npos);
        kpmp::Planner planner(scene, "kpiece", KPMP_MODE_KAPPA, 2);
        planner.definition().max_propagations = 60000;
        kpmp::Query query = planner.query(&state, &goal);
        int slices = 0;
        std::size_t work = 0;
        while (query.advance(500) == KPMP_QUERY_RUNNING)
        {
            ++slices;
            work += query.progress().last_advance_propagations;
        }
        work += query.progress().last_advance_propagations;
        assert_int_equal(query.progress().propagations, work);
        assert_int_equal(query.progress().end, KPMP_QUERY_END_SOLVED);
        const kpmp::Solution s = query.finish();
        assert_true(s.solved() && slices > 0);
        // Within a budget: nothing while it runs, then the result one finish gives.
        kpmp::Query framed = planner.query(&state, &goal);
        assert_false(framed.finishWithin(0.0).has_value());
        std::optional<kpmp::Solution> within;
        while (!within)
            within = framed.finishWithin(5.0);
        assert_int_equal(within->metrics().path_steps, s.metrics().path_steps);
        assert_int_equal(s.robotBodies(0).size(), 5);
        assert_int_equal(s.stepTorques(0).size(), 5);  // four tyres and the steering
        const kpmp_execution_check c = s.checkFrom(0, s.state(0));
        assert_true(c.reaches_goal && c.departs_at == -1);
        // In its own world the plan succeeds; in worlds whose robot starts a metre off it does not.
        assert_true(s.robustness(3).nominal_succeeds && s.robustness(3).succeeded == 3);
        const kpmp_robustness shifted = s.robustness(3, 1, R"({"robot": {"position": {"uniform": [1, 1]}}})");
        assert_true(shifted.uncertain && shifted.succeeded == 0);
        kpmp::Planner robust(scene, "kpiece", KPMP_MODE_KAPPA, 2);
        robust.definition().max_propagations = 1;
        robust.param("robust.particles", 2).uncertainty(R"({"objects": {"mass": {"uniform": [2, 1]}}})");
        try
        {
            robust.solve();
            fail();
        }
        catch (const kpmp::Error &e)
        {
            assert_true(std::string(e.what()).find("uncertainty.objects.mass.uniform") != std::string::npos);
        }
        try
        {
            kpmp::State bad = s.state(0);
            bad.setObject(0, kpmp::Pose{6.0, 1.3, 0.0});  // inside barrier_south
            bad.validate(goal);
            fail();
        }
        catch (const kpmp::Error &e)
        {
            assert_int_equal(e.status(), KPMP_E_SCENE);
            assert_true(std::string(e.what()).find("movable[0].pose") != std::string::npos);
        }
    }
}  // namespace

namespace
{
    // The kernel's closed loop in C++: in the ideal world of the plan's own states, it plans,
    // executes the plan's steps as they are, and arrives without planning again.
    void test_closed_loop(void **)
    {
        const kpmp::Scene scene = kpmp::Scene::load(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        kpmp::Planner planner(scene, "kpiece", KPMP_MODE_KAPPA, 1);
        planner.definition().max_propagations = 60000;
        kpmp_executor_def def = kpmp::Executor::defaults();
        def.budget_ms = 0.0;
        def.budget_propagations = 2000;
        kpmp::Executor executor = planner.executor(def);
        kpmp::State world = scene.startState();
        kpmp_command c{};
        for (int call = 0; call < 100000; ++call)
        {
            c = executor.step(world);
            if (c.phase != KPMP_EXECUTOR_PLANNING && c.phase != KPMP_EXECUTOR_EXECUTING)
                break;
            if (c.phase == KPMP_EXECUTOR_EXECUTING)
                world = executor.plan().state(c.plan_step + 1);
        }
        assert_int_equal(c.phase, KPMP_EXECUTOR_REACHED);
        assert_int_equal(c.replans, 0);
        assert_true(executor.problem().empty());
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_plans_a_bundled_scene),
        cmocka_unit_test(test_errors_carry_status_and_message),
        cmocka_unit_test(test_live_world),
        cmocka_unit_test(test_closed_loop),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
