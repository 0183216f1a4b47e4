// The tool's route (reasoning.tool_route): κ's free-space steering heads round an object where
// there is room and through it where there is none, and an object the route does not lead
// into is left, not pushed on.
#include <cmath>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "loading/live_state.hpp"
#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    // A disc (radius 0.2 m) at the west end of a room HEIGHT m high, its goal at the east end,
    // a 0.4 m box halfway between them on the straight line.
    std::string room(double height, int toolRoute, const std::string &rule = "chain")
    {
        const std::string mid = std::to_string(0.5 * height);
        return R"({"format": "kpmp-scene", "version": 1, "name": "route",
          "workspace": {"min": [0, 0], "max": [6, )" + std::to_string(height) + R"(]},
          "robot": {"radius": 0.2, "mass": 1.0, "ground_friction": 0.1, "force_range": [0, 5],
                    "max_force": 20, "max_speed": 3, "start": [1, )" + mid + R"(]},
          "movable": [{"name": "box", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [3, )" + mid + R"(, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"}],
          "goal": {"position": [5, )" + mid + R"(], "tolerance": 0.2},
          "reasoning": {"rule": ")" + rule + R"(", "tool_route": )" + std::to_string(toolRoute) + "}}";
    }

    struct Fixture
    {
        std::shared_ptr<const LoadedScene> ls;
        std::unique_ptr<Problem> problem;
        WorldState w;

        explicit Fixture(const std::string &json)
          : ls(loadScene(json, "."))
          , problem(std::make_unique<Problem>(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1))
        {
            problem->startState(w);
        }
        /// Where a directed control with the goal's selector heads, the robot at (x, y).
        double aimFrom(double x, double y)
        {
            w.bodies[0].pose = {x, y, 0.0};
            const Reasoner &r = problem->reasoner();
            return r.aim(w, r.reason(w), 0.0, ls->scene.goal.position);
        }
    };

    void test_the_tool_goes_round_a_box_with_room_beside_it(void **)
    {
        Fixture f(room(4.0, 1));
        assert_true(f.ls->reasoner->routes().hasTool());
        // Just short of the box's region, the heading turns off the straight line to pass it.
        const double heading = f.aimFrom(2.3, 2.0);
        assert_true(std::fabs(std::sin(heading)) > 0.3);
        // Past the box the way is straight on to the goal.
        assert_true(std::fabs(f.aimFrom(4.0, 2.0)) < 0.2);
        // Without the route, straight at the goal, through the box.
        Fixture straight(room(4.0, 0));
        assert_false(straight.ls->reasoner->routes().hasTool());
        assert_true(std::fabs(straight.aimFrom(2.3, 2.0)) < 1e-9);
    }

    void test_a_box_that_fills_the_way_is_pushed_through(void **)
    {
        // A room 0.5 m high: the box (0.4 m) leaves no room for the disc (0.4 m) beside it, so
        // the route crosses it, at a cost, rather than being closed.
        Fixture f(room(0.5, 1));
        const Routes &routes = f.ls->reasoner->routes();
        assert_true(routes.hasTool());
        const Vec2 way = routes.toolWay({2.3, 0.25});
        assert_true(way.x > 0.99);
        // Touching the box's west face, the goal's controls push it on, east.
        const double push = f.aimFrom(2.595, 0.25);
        assert_int_equal(f.problem->reasoner().reason(f.w).location, KPMP_LOCATION_CONTACT);
        assert_true(std::fabs(push) < 0.1);
    }

    void test_a_box_off_the_route_is_left_not_pushed(void **)
    {
        // The disc touches the box's east face, the box behind it on the way east: a push from
        // there would carry it back west. With the route the goal's controls go on east; without
        // it they push the box west.
        Fixture f(room(4.0, 1));
        const double x = 3.0 + 0.2 + 0.2 + 0.005, y = 2.0;
        const double heading = f.aimFrom(x, y);
        assert_int_equal(f.problem->reasoner().reason(f.w).location, KPMP_LOCATION_CONTACT);
        assert_true(std::cos(heading) > 0.9);
        Fixture pushes(room(4.0, 0));
        const double push = pushes.aimFrom(x, y);
        assert_int_equal(pushes.problem->reasoner().reason(pushes.w).location, KPMP_LOCATION_CONTACT);
        assert_true(std::cos(push) < -0.99);
    }

    // The disc at the west end of a room 4 m high, a box on the straight line east, a crate
    // beyond it to push onto its place at the east end.
    std::string crateRoom(int toolRoute)
    {
        return R"({"format": "kpmp-scene", "version": 1, "name": "approach",
          "workspace": {"min": [0, 0], "max": [8, 4]},
          "robot": {"radius": 0.2, "mass": 1.0, "ground_friction": 0.1, "force_range": [0, 5],
                    "max_force": 20, "max_speed": 3, "start": [1, 2]},
          "movable": [{"name": "box", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [3, 2, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"},
                      {"name": "crate", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [5, 2, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"}],
          "goal": {"place": [{"object": "crate", "position": [7, 2], "tolerance": 0.2}]},
          "reasoning": {"tool_route": )" + std::to_string(toolRoute) + "}}";
    }

    void test_the_way_to_the_object_to_place_goes_round_a_box(void **)
    {
        Fixture f(crateRoom(1));
        const Reasoner &r = f.problem->reasoner();
        assert_true(r.routes().hasApproach());
        assert_false(r.routes().hasTool());
        const auto aimFrom = [&](Fixture &g, double x, double y) {
            g.w.bodies[0].pose = {x, y, 0.0};
            return g.problem->reasoner().aim(g.w, g.problem->reasoner().reason(g.w), 0.0, r.errand(g.w));
        };
        // Short of the box, the heading turns off the straight line to the crate to pass the box.
        assert_true(std::fabs(std::sin(aimFrom(f, 2.3, 2.0))) > 0.3);
        // Without the route, straight at the errand (the crate's west region), through the box.
        Fixture straight(crateRoom(0));
        assert_false(straight.problem->reasoner().routes().hasApproach());
        assert_true(std::fabs(std::sin(aimFrom(straight, 2.3, 2.0))) < 0.05);
        // Beside the crate the errand is aimed at, as without the route.
        const double beside = aimFrom(f, 4.3, 2.0), besideStraight = aimFrom(straight, 4.3, 2.0);
        assert_true(std::fabs(beside - besideStraight) < 1e-12);
        // A crate pushed off where the way leads (more than its radius from its start): aimed at.
        f.w.object(1).pose.y = 2.5;
        straight.w.object(1).pose.y = 2.5;
        assert_true(std::fabs(aimFrom(f, 2.3, 2.0) - aimFrom(straight, 2.3, 2.0)) < 1e-12);
    }

    void test_the_paper_rule_has_no_route(void **)
    {
        Fixture f(room(4.0, 1, "paper"));
        assert_false(f.ls->reasoner->routes().hasTool());
        std::string crate = crateRoom(1);
        crate.replace(crate.find(R"("tool_route")"), 0, R"("rule": "paper", )");
        assert_false(Fixture(crate).ls->reasoner->routes().hasApproach());
    }

    void test_the_default_is_the_disc_s(void **)
    {
        // The disc turns on the spot and follows the route's turns; the car needs room to turn
        // and is steered straight at its goal unless the scene asks for the route.
        assert_true(loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json")->reasoner->routes().hasTool());
        const auto car = loadSceneFile(KPMP_SOURCE_DIR "/scenes/car-push.json");
        assert_false(car->reasoner->routes().hasTool());
        assert_int_equal(car->knowledge.settings.toolRoute, 0);
        nlohmann::json file = nlohmann::json::parse(sceneFileJson(*car));
        file["reasoning"]["tool_route"] = 1;
        const auto routed = loadScene(file.dump(), KPMP_SOURCE_DIR "/scenes");
        assert_true(routed->reasoner->routes().hasTool());
    }

    void test_a_bad_tool_route_is_refused_by_name(void **)
    {
        try
        {
            loadScene(room(4.0, 2), ".");
            fail_msg("tool_route 2 was accepted");
        }
        catch (const Error &e)
        {
            assert_non_null(std::strstr(e.what(), "reasoning.tool_route"));
        }
    }
}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_tool_goes_round_a_box_with_room_beside_it),
        cmocka_unit_test(test_a_box_that_fills_the_way_is_pushed_through),
        cmocka_unit_test(test_a_box_off_the_route_is_left_not_pushed),
        cmocka_unit_test(test_the_way_to_the_object_to_place_goes_round_a_box),
        cmocka_unit_test(test_the_paper_rule_has_no_route),
        cmocka_unit_test(test_the_default_is_the_disc_s),
        cmocka_unit_test(test_a_bad_tool_route_is_refused_by_name),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
