// Goals for objects ("goal.place"): read and checked at load, met only when
// every listed object is in its place and at rest, with the distance left to
// go; written back by the scene file writer and drawn by the geometry.
#include <string>

#include <nlohmann/json.hpp>

#include "app/live_state.hpp"
#include "app/loaded_scene.hpp"
#include "core/error.hpp"
#include "physics/goal_pose.hpp"
#include "report/reports.hpp"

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
}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_met_in_place_and_at_rest),
        cmocka_unit_test(test_a_fixed_object_cannot_be_placed),
        cmocka_unit_test(test_written_and_drawn),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
