// The closed loop from a start no mode accepts: a disc 4 mm from a wall (within the wall's 1 cm
// skin: touching it), and one whose rim lies 5 mm inside it (no scene can start there). The host's world
// here is kpmp's own physics, stepped once per call with the command the loop gives (every body
// built from the state the host holds). The loop must back the disc off the wall (a push held for
// some Box2D steps, found among its candidates), let it come to rest, plan, and arrive; without
// the back-off it waited at the wall until its replans were spent.
#include <cmath>
#include <string>

#include "checks/execution_check.hpp"
#include "core/error.hpp"
#include "execution/closed_loop.hpp"
#include "world/physics_world.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    /// The loop from the disc at rest with its rim `gap` m east of wall_west (x in [0, 0.2]).
    void backsOffAndArrives(double gap)
    {
        const auto root = loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        LiveState start = startState(root);
        start.robotPose.x = 0.2 + root->geometry->robotRadius() + gap;

        PlannerSettings settings;
        settings.planner = "kpiece";
        settings.seed = 1;
        settings.timeLimit = 600.0;
        settings.maxPropagations = 60000;
        ClosedLoopSettings loop;
        loop.budgetMs = 0.0;
        loop.budgetPropagations = 2000;  // a work budget: the same run on any machine
        ClosedLoop executor(root, settings, start, std::nullopt, loop);

        WorldState host = worldStateIn(*root, start);
        bool backedOff = false, pushed = false;
        ClosedLoop::Command c;
        for (int call = 0; call < 20000; ++call)
        {
            c = executor.step(stateOf(root, host));
            if (c.phase == ClosedLoop::Phase::Reached || c.phase == ClosedLoop::Phase::Failed)
                break;
            backedOff |= c.phase == ClosedLoop::Phase::BackingOff;
            if (c.phase == ClosedLoop::Phase::BackingOff && (c.actuation.force.x != 0.0 || c.actuation.force.y != 0.0))
            {
                pushed = true;
                assert_true(c.actuation.force.x > 0.0);  // away from the wall, to the east
            }
            PhysicsWorld world(root->scene, *root->geometry, host);
            world.run(c.actuation, 1);
            world.read(host);
        }
        assert_true(backedOff && pushed);
        assert_int_equal(executor.backOffs(), 1);
        assert_true(c.phase == ClosedLoop::Phase::Reached);
    }

    void test_a_disc_touching_a_wall_is_backed_off_and_arrives(void **)
    {
        const auto root = loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        LiveState start = startState(root);
        start.robotPose.x = 0.2 + root->geometry->robotRadius() + 0.004;
        assert_false(startRuleBroken(*deriveScene(start, root->scene.goal), KPMP_MODE_PLAIN).empty());
        backsOffAndArrives(0.004);
    }

    void test_a_disc_pressed_into_a_wall_is_backed_off_and_arrives(void **)
    {
        const auto root = loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        LiveState start = startState(root);
        start.robotPose.x = 0.2 + root->geometry->robotRadius() - 0.005;
        bool refused = false;
        try
        {
            deriveScene(start, root->scene.goal);
        }
        catch (const kpmp::Error &e)
        {
            refused = std::string(e.what()).find("robot.start") == 0;
        }
        assert_true(refused);  // no scene starts there: the loop backs off in the file's scene
        backsOffAndArrives(-0.005);
    }
}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_disc_touching_a_wall_is_backed_off_and_arrives),
        cmocka_unit_test(test_a_disc_pressed_into_a_wall_is_backed_off_and_arrives),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
