// Goals for objects ("goal.place"): read and checked at load, met only when
// every listed object is in its place and at rest, with the distance left to
// go; written back by the scene file writer and drawn by the geometry.
#include <cmath>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "loading/live_state.hpp"
#include "loading/loaded_scene.hpp"
#include "session/planner_session.hpp"
#include "planning/goal.hpp"
#include "planning/problem.hpp"
#include "core/error.hpp"
#include "physics/goal_pose.hpp"
#include "report/reports.hpp"

#include "nested_space.hpp"
#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    std::string scene(const std::string &objectClass, const std::string &goal)
    {
        return R"({"format": "kpmp-scene", "version": 1, "name": "place",
          "workspace": {"min": [0, 0], "max": [6, 4]},
          "robot": {"type": "disc", "radius": 0.2, "mass": 1.0, "ground_friction": 0.1,
                    "force_range": [0, 5], "max_force": 20, "max_speed": 3, "start": [1, 2]},
          "movable": [{"name": "crate", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [2, 2, 0], "mass": 1.0, "ground_friction": 0.5, "class": ")" +
               objectClass + R"("}],
          "goal": )" + goal + "}";
    }

    const char *kPlace = R"({"place": [{"object": "crate", "position": [4, 2], "tolerance": 0.2}]})";

    /// Crates a and b to places 2 m east of them; `toolGoal` may add a goal for the tool, and
    /// `onlyA` leaves b as clutter.
    std::string twoCrates(const std::string &toolGoal, bool onlyA = false)
    {
        return R"({"format": "kpmp-scene", "version": 1, "name": "two",
          "workspace": {"min": [0, 0], "max": [6, 4]},
          "robot": {"type": "disc", "radius": 0.2, "mass": 1.0, "ground_friction": 0.1,
                    "force_range": [0, 5], "max_force": 20, "max_speed": 3, "start": [1, 2]},
          "movable": [{"name": "a", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [2, 1.2, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"},
                      {"name": "b", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [2, 2.8, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"}],
          "goal": {)" + toolGoal + R"("place": [{"object": "a", "position": [4, 1.2], "tolerance": 0.25})" +
               (onlyA ? std::string() : R"(, {"object": "b", "position": [4, 2.8], "tolerance": 0.25})") + "]}}";
    }

    void test_met_in_place_and_at_rest(void **)
    {
        const auto ls = loadScene(scene("free", kPlace), ".");
        const Goal &g = ls->scene.goal;
        assert_false(g.forTool);
        assert_int_equal(g.place.size(), 1);
        WorldState w = startWorldState(ls->scene, ls->geometry->robot());
        assert_false(goalReached(g, w));
        assert_true(std::abs(goalDistance(g, w) - 1.8) < 1e-12);  // 2 m away, 0.2 m tolerance
        w.object(0).pose = {3.85, 2.05, 0.3};
        assert_true(goalDistance(g, w) == 0.0);
        assert_true(goalReached(g, w));
        w.object(0).vx = 2.0 * kPlacedRestSpeed;  // in its place, still sliding: not yet
        assert_false(goalReached(g, w));
        w.object(0).vx = 0.5 * kPlacedRestSpeed;
        assert_true(goalReached(g, w));
        // A tool goal beside it: both must hold.
        const auto both = loadScene(scene("free", R"({"position": [5, 3], "tolerance": 0.3,
            "place": [{"object": "crate", "position": [4, 2], "tolerance": 0.2}]})"),
                                    ".");
        WorldState v = startWorldState(both->scene, both->geometry->robot());
        v.object(0).pose = {4.0, 2.0, 0.0};
        assert_false(goalReached(both->scene.goal, v));
        v.bodies[0].pose = {5.1, 3.0, 0.0};
        assert_true(goalReached(both->scene.goal, v));
    }

    void test_a_fixed_object_cannot_be_placed(void **)
    {
        try
        {
            loadScene(scene("fixed", kPlace), ".");
            fail();
        }
        catch (const Error &e)
        {
            assert_int_equal(e.status(), KPMP_E_SCENE);
            assert_non_null(std::strstr(e.what(), "goal.place[0].object: 'crate' is fixed: it can never be placed"));
        }
    }

    void test_written_and_drawn(void **)
    {
        const auto ls = loadScene(scene("free", kPlace), ".");
        LiveState s = startState(ls);
        s.objects[0].pose = {2.5, 2.0, 0.0};
        const auto derived = deriveScene(s, ls->scene.goal);
        const nlohmann::json file = nlohmann::json::parse(sceneFileJson(*derived));
        assert_false(file["goal"].contains("position"));
        assert_string_equal(file["goal"]["place"][0]["object"].get<std::string>().c_str(), "crate");
        const auto again = loadScene(file.dump(), ".");
        assert_true(again->scene.goal.place[0].position.x == 4.0);
        const nlohmann::json geometry = nlohmann::json::parse(sceneGeometryJson(*again));
        assert_true(geometry["goal"]["place"][0]["tolerance"].get<double>() == 0.2);
    }
    /// A wall across the floor at x = 3 with a 1 m doorway at y 2.5..3.5; the crate (0.4 m) below it.
    std::string doorway()
    {
        return R"({"format": "kpmp-scene", "version": 1, "name": "door",
          "workspace": {"min": [0, 0], "max": [6, 4]},
          "robot": {"type": "disc", "radius": 0.2, "mass": 1.0, "ground_friction": 0.1,
                    "force_range": [0, 5], "max_force": 20, "max_speed": 3, "start": [1, 1]},
          "fixed": [{"name": "wall_low", "shape": {"type": "box", "width": 0.2, "depth": 2.5}, "pose": [3, 1.25]},
                    {"name": "wall_high", "shape": {"type": "box", "width": 0.2, "depth": 0.5}, "pose": [3, 3.75]}],
          "movable": [{"name": "crate", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [2, 1, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"}],
          "goal": {"place": [{"object": "crate", "position": [4, 1], "tolerance": 0.2}]}})";
    }

    void test_the_route_goes_through_the_doorway(void **)
    {
        const auto ls = loadScene(doorway(), ".");
        const Routes &routes = ls->reasoner->routes();
        assert_int_equal(routes.size(), 1);
        // Up to the doorway (about y = 3) and down again: 2 x hypot(1, 2) = 4.47 m, not the straight 2 m.
        const double d = routes.distance(0, {2.0, 1.0});
        assert_true(d > 4.2 && d < 5.2);
        const Vec2 way = routes.way(0, {2.0, 1.0});
        assert_true(way.y > 0.6);  // towards the doorway, not into the wall
        assert_true(std::abs(length(way) - 1.0) < 1e-9);
        // Past the wall the way is straight to the place, and the distance is the straight one.
        assert_true(std::abs(routes.distance(0, {4.0, 2.0}) - 1.0) < 0.1);
        const Vec2 down = routes.way(0, {4.0, 2.0});
        assert_true(down.y < -0.99);
        // Off the grid's reach (inside the wall) the straight distance answers.
        assert_true(routes.distance(0, {3.0, 1.0}) >= 1.0);
    }

    void test_the_route_keeps_a_turned_box_off_the_jambs(void **)
    {
        // Across the doorway, the way is shortest where the crate fits turned any way: its
        // farthest corner (0.28 m from its centre) clears both jambs. The shortest way alone
        // would graze the lower jamb at the crate's half-width (0.2 m), where a turned crate jams.
        const auto ls = loadScene(doorway(), ".");
        const Routes &routes = ls->reasoner->routes();
        const double reach = ls->geometry->movableRadius(0), cell = 0.05;  // a quarter of 0.2 m
        double bestY = 0.0, best = 1e9;
        for (double y = 2.5; y <= 3.5; y += 0.01)
        {
            const double d = routes.distance(0, {3.0, y});
            if (d < best)
            {
                best = d;
                bestY = y;
            }
        }
        assert_true(bestY >= 2.5 + reach - cell && bestY <= 3.5 - reach + cell);
        // Where the doorway leaves no room the tight way stays open: it costs more, not infinitely.
        assert_true(std::isfinite(routes.distance(0, {3.0, 2.65})));
        assert_true(routes.distance(0, {3.0, 2.65}) > best);
    }

    void test_an_open_floor_route_is_straight(void **)
    {
        const auto ls = loadScene(scene("free", kPlace), ".");
        const double d = ls->reasoner->routes().distance(0, {2.0, 2.0});
        assert_true(d >= 2.0 && d < 2.0 * 1.09);  // 8-connected cells overestimate by at most 8 %
    }

    void test_the_goal_accepts_distance_zero(void **)
    {
        // OMPL's region holds strictly below its threshold; a place goal is met at distance 0.
        const auto ls = loadScene(scene("free", kPlace), ".");
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const auto pdef = problem.makeProblemDefinition();
        WorldState w;
        problem.startState(w);
        w.object(0).pose = {3.9, 2.0, 0.0};
        ompl::base::ScopedState<> s(problem.si());
        problem.space().write(w, s.get());
        double distance = -1.0;
        assert_true(pdef->getGoal()->isSatisfied(s.get(), &distance));
        assert_true(distance == 0.0);
        w.object(0).vx = 0.2;  // still sliding
        problem.space().write(w, s.get());
        assert_false(pdef->getGoal()->isSatisfied(s.get(), &distance));
        assert_true(distance > 0.0);
    }

    void test_a_goal_sample_puts_the_tool_beside_a_placed_object(void **)
    {
        // Crates a and b to place, among them nothing else but each other: every sample has both
        // in their places and the tool beside one of them, facing it, never at its start (RRT grew
        // from the start towards such samples). With only a to place, b stays where it starts.
        for (const bool onlyA : {false, true})
        {
            const auto ls = loadScene(twoCrates("", onlyA), ".");
            Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
            const auto pdef = problem.makeProblemDefinition();
            const auto *goal = pdef->getGoal()->as<ompl::base::GoalSampleableRegion>();
            ompl::base::ScopedState<> s(problem.si());
            const double reach = ls->geometry->movableRadius(0) + ls->geometry->robotRadius();
            int besideA = 0, besideB = 0;
            for (int k = 0; k < 200; ++k)
            {
                goal->sampleGoal(s.get());
                WorldState w;
                problem.space().read(s.get(), w);
                const Pose &a = w.object(0).pose, &b = w.object(1).pose, &tool = w.robot().pose;
                assert_true(std::hypot(a.x - 4.0, a.y - 1.2) <= 0.25);
                if (onlyA)  // where it starts: the scene's pose (2, 2.8) on Box2D's floats
                    assert_memory_equal(&b, &ls->scene.movable[1].pose, sizeof b);
                else
                    assert_true(std::hypot(b.x - 4.0, b.y - 2.8) <= 0.25);
                const double da = std::hypot(tool.x - a.x, tool.y - a.y), db = std::hypot(tool.x - b.x, tool.y - b.y);
                besideA += std::fabs(da - reach) < 1e-9;
                besideB += std::fabs(db - reach) < 1e-9;
                assert_true(std::fabs(da - reach) < 1e-9 || std::fabs(db - reach) < 1e-9);
            }
            assert_true(besideA > 0);
            assert_true(onlyA ? besideB == 0 : besideB > 0);
        }
    }

    void test_the_state_distance_weighs_an_object_to_place_as_the_robot(void **)
    {
        // Crate a to place, b not: moved 1 m along x, the robot, a and b lie 1, 1 and 0.3 away
        // (their pose weights). RRT grows from the tree state nearest to a random one by this
        // distance; at 0.3 for a too, the nearest was the one whose robot stood nearest.
        const auto ls = loadScene(twoCrates("", true), ".");
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const PushStateSpace &space = problem.space();
        WorldState w;
        problem.startState(w);
        ompl::base::ScopedState<> s(problem.si()), t(problem.si());
        space.write(w, s.get());
        const auto moved = [&](std::size_t body) {
            WorldState v = w;
            v.bodies[body].pose.x += 1.0;
            space.write(v, t.get());
            return space.distance(s.get(), t.get());
        };
        assert_true(std::fabs(moved(0) - 1.0) < 1e-12);
        assert_true(std::fabs(moved(w.robotBodies) - 1.0) < 1e-12);
        assert_true(std::fabs(moved(w.robotBodies + 1) - 0.3) < 1e-12);
        // Read in place, the distance is OMPL's compound one of an SE2 and a velocity space an
        // object, bit for bit (the same paths).
        const auto reference = nested::space(ls->scene, space);
        ompl::base::State *a = reference->allocState(), *b = reference->allocState();
        const ompl::base::StateSamplerPtr sampler = space.allocDefaultStateSampler();
        for (int k = 0; k < 500; ++k)
        {
            sampler->sampleUniform(s.get());
            sampler->sampleUniform(t.get());
            nested::carry(space, s.get(), *reference, a);
            nested::carry(space, t.get(), *reference, b);
            const double fast = space.distance(s.get(), t.get());
            const double slow = reference->distance(a, b);
            assert_memory_equal(&fast, &slow, sizeof fast);
        }
        reference->freeState(a);
        reference->freeState(b);
    }

    void test_a_crate_is_pushed_into_its_place(void **)
    {
        const auto ls = loadScene(scene("free", kPlace), ".");
        PlannerSettings st;
        st.planner = "kpiece";
        st.timeLimit = 600.0;
        st.maxPropagations = 400000;  // a work budget: the same result on any machine
        const Solution sol = PlannerSession(ls, st).solve();
        assert_true(sol.solved);
        assert_true(sol.replayOk);
        assert_true(goalReached(ls->scene.goal, sol.states.back()));
        const BodyState &crate = sol.states.back().object(0);
        assert_true(std::hypot(crate.pose.x - 4.0, crate.pose.y - 2.0) <= 0.2);
        assert_true(std::hypot(crate.vx, crate.vy) <= kPlacedRestSpeed);
    }
    void test_two_crates_in_stages(void **)
    {
        // Two crates, two places: one search per crate, the second from where the first left.
        const auto ls = loadScene(twoCrates(""), ".");
        PlannerSettings st;
        st.planner = "kpiece";
        st.timeLimit = 600.0;
        st.maxPropagations = 800000;
        st.parameters["place_stages"] = 1.0;
        const Solution sol = PlannerSession(ls, st).solve();
        assert_true(sol.solved);
        assert_true(sol.replayOk);  // the joined controls, replayed from the scene's start
        assert_true(goalReached(ls->scene.goal, sol.states.back()));
        assert_int_equal(sol.placed.size(), 2);
        assert_true(sol.placed[0].inPlace && sol.placed[1].inPlace);
        assert_true(sol.propagations <= 800000 + 10 * 3);  // the stages share the one work budget
        // The same settings again: the same path, bit for bit.
        const Solution again = PlannerSession(ls, st).solve();
        assert_int_equal(again.states.size(), sol.states.size());
        assert_true(std::memcmp(&again.states.back().bodies[0], &sol.states.back().bodies[0],
                                sizeof(BodyState) * sol.states.back().bodies.size()) == 0);
    }

    void test_a_stage_knows_every_object_to_place(void **)
    {
        // Stage 1 of two (place_stages) holds for crate a alone, but its knowledge still sees b as
        // an object to place: a push on b is steered and judged as in the scene itself, where
        // the joined path is replayed.
        const auto ls = loadScene(twoCrates(""), ".");
        LiveState s = startState(ls);
        s.objects[0].pose = {4.0, 1.2, 0.0};  // a in its place, at rest; b where it starts
        Goal first = ls->scene.goal;
        first.placeRequired = 1;
        const auto stage = deriveScene(s, first);
        const auto whole = deriveScene(s, ls->scene.goal);
        const WorldState w = startWorldState(stage->scene, stage->geometry->robot());
        assert_true(goalReached(stage->scene.goal, w));
        assert_false(goalReached(whole->scene.goal, w));
        assert_true(std::abs(goalDistance(whole->scene.goal, w) - 1.75) < 1e-9);  // b: 2 m, 0.25 m tolerance
        assert_int_equal(stage->reasoner->nextToPlace(w), 1);
        assert_int_equal(stage->reasoner->routes().size(), 2);
        for (std::size_t r = 0; r < stage->knowledge.objects[1].regions.size(); ++r)
            assert_int_equal(stage->reasoner->pushFollowsRoute(w, 1, r), whole->reasoner->pushFollowsRoute(w, 1, r));
        const Vec2 errand = stage->reasoner->errand(w), wholeErrand = whole->reasoner->errand(w);
        assert_true(errand.x == wholeErrand.x && errand.y == wholeErrand.y);
        assert_true(errand.x < 2.0);  // the region west of b, which pushes it east to its place
    }

    /// With objects to place and no goal for the tool, KPIECE1's grid (also EST's and PDST's) is
    /// over where the tool stands beside the next object to place (beyond that object's approach
    /// reach, its distance drawn in to its logarithm), and how far the objects still must travel;
    /// in cells of the tool's radius.
    void test_the_projection_follows_the_next_object_to_place(void **)
    {
        const auto ls = loadScene(twoCrates(""), ".");
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const auto &si = problem.si();
        const ompl::base::ProjectionEvaluatorPtr projection = si->getStateSpace()->getDefaultProjection();
        assert_int_equal(projection->getDimension(), 3);
        for (double c : projection->getCellSizes())
            assert_true(std::fabs(c - 0.2) < 1e-6);  // the disc's radius (a float in Box2D), whatever the room's size
        const double reach = ls->geometry->movableRadius(0) + 2.0 * ls->knowledge.regionDepth;
        WorldState w;
        problem.startState(w);
        ompl::base::State *s = si->allocState();
        Eigen::VectorXd p(3);
        const auto project = [&](double x, double y) {
            w.bodies[0].pose = {x, y, 0.0};
            problem.space().write(w, s);
            projection->project(s, p);
        };
        project(1.5, 1.2);  // half a metre west of crate a, the first to place
        assert_true(std::fabs(p(0) + 0.5) < 1e-6 && std::fabs(p(1)) < 1e-6);
        assert_true(std::fabs(p(2) - 4.0) < 0.05);  // both crates 2 m from their places
        project(1.0, 3.9);  // far: the direction from a, and its distance drawn in to its logarithm
        const double far = std::hypot(1.0, 2.7);
        assert_true(far > 2.0 * reach);
        assert_true(std::fabs(std::hypot(p(0), p(1)) - reach * (1.0 + std::log(far / reach))) < 1e-6);
        assert_true(std::fabs(std::atan2(p(1), p(0)) - std::atan2(2.7, -1.0)) < 1e-6);
        const double farOut = std::hypot(p(0), p(1));
        project(1.5, 2.55);  // half as far the same way: reach · ln 2 nearer on the grid
        assert_true(std::fabs(farOut - std::hypot(p(0), p(1)) - reach * std::log(2.0)) < 1e-6);
        w.object(0).pose = {4.0, 1.2, 0.0};  // a in its place: the grid follows b
        project(1.5, 2.8);
        assert_true(std::fabs(p(0) + 0.5) < 1e-6 && std::fabs(p(1)) < 1e-6);
        assert_true(std::fabs(p(2) - 2.0) < 0.05);
        w.object(1).pose = {4.0, 2.8, 0.0};  // both placed: it stays with the last listed
        project(4.0, 3.3);
        assert_true(std::fabs(p(0)) < 1e-6 && std::fabs(p(1) - 0.5) < 1e-6);
        si->freeState(s);

        // With a goal for the tool too, the grid is over the tool's place in the room.
        const auto both = loadScene(twoCrates(R"("position": [5, 3.5], "tolerance": 0.3, )"), ".");
        Problem toolToo(both->scene, *both->geometry, *both->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        WorldState v;
        toolToo.startState(v);
        v.bodies[0].pose = {1.5, 1.2, 0.0};
        ompl::base::State *t = toolToo.si()->allocState();
        toolToo.space().write(v, t);
        toolToo.si()->getStateSpace()->getDefaultProjection()->project(t, p);
        assert_true(std::fabs(p(0) - 1.5) < 1e-6 && std::fabs(p(1) - 1.2) < 1e-6);
        toolToo.si()->freeState(t);
    }

    /// RRT's, SST's and SyCLoP's random targets with an object to place: the robot and that object
    /// anywhere, the clutter where the scene puts it (it is not the task).
    void test_random_targets_leave_the_clutter_in_place(void **)
    {
        const auto ls = loadScene(twoCrates("", true), ".");
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const auto &si = problem.si();
        const ompl::base::StateSamplerPtr sampler = si->allocStateSampler();
        ompl::base::State *s = si->allocState();
        WorldState w;
        double crateTravel = 0.0, robotTravel = 0.0;
        for (int k = 0; k < 20; ++k)
        {
            sampler->sampleUniform(s);
            problem.space().read(s, w);
            const BodyState &b = w.object(1);
            assert_memory_equal(&b.pose, &ls->scene.movable[1].pose, sizeof b.pose);  // (2, 2.8) as Box2D holds it
            assert_true(std::fabs(b.pose.x - 2.0) < 1e-6 && std::fabs(b.pose.y - 2.8) < 1e-6);
            assert_true(b.vx == 0.0 && b.vy == 0.0 && b.w == 0.0);
            crateTravel += std::hypot(w.object(0).pose.x - 2.0, w.object(0).pose.y - 1.2);
            robotTravel += std::hypot(w.robot().pose.x - 1.0, w.robot().pose.y - 2.0);
        }
        assert_true(crateTravel > 10.0 && robotTravel > 10.0);  // both drawn over the 6 m by 4 m room
        si->freeState(s);
        // Without objects to place every object is drawn.
        const auto tool = loadScene(scene("free", R"({"position": [5, 3], "tolerance": 0.3})"), ".");
        Problem toolOnly(tool->scene, *tool->geometry, *tool->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        ompl::base::State *t = toolOnly.si()->allocState();
        toolOnly.si()->allocStateSampler()->sampleUniform(t);
        WorldState v;
        toolOnly.space().read(t, v);
        assert_true(v.object(0).pose.x != 2.0 || v.object(0).pose.y != 2.0);
        toolOnly.si()->freeState(t);
    }
}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_met_in_place_and_at_rest),
        cmocka_unit_test(test_a_fixed_object_cannot_be_placed),
        cmocka_unit_test(test_written_and_drawn),
        cmocka_unit_test(test_the_route_goes_through_the_doorway),
        cmocka_unit_test(test_the_route_keeps_a_turned_box_off_the_jambs),
        cmocka_unit_test(test_an_open_floor_route_is_straight),
        cmocka_unit_test(test_the_goal_accepts_distance_zero),
        cmocka_unit_test(test_a_goal_sample_puts_the_tool_beside_a_placed_object),
        cmocka_unit_test(test_the_state_distance_weighs_an_object_to_place_as_the_robot),
        cmocka_unit_test(test_a_crate_is_pushed_into_its_place),
        cmocka_unit_test(test_two_crates_in_stages),
        cmocka_unit_test(test_a_stage_knows_every_object_to_place),
        cmocka_unit_test(test_the_projection_follows_the_next_object_to_place),
        cmocka_unit_test(test_random_targets_leave_the_clutter_in_place),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
