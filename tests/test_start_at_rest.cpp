// A scene's start is at rest in full physics once loaded: every bundled and
// generated scene, and a hand-made one with a box inside a wall's contact
// skin (which Box2D's position solver moves on its own: the load settles it,
// reports it, and afterwards nothing moves).
#include <cmath>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "loading/loaded_scene.hpp"
#include "loading/settle_start.hpp"
#include "knowledge/ontology_merge.hpp"
#include "report/reports.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    /// Within a millimetre of the limit, far above Box2D's float rounding.
    constexpr double kAtRest = 1e-4;  // m in one second

    void test_bundled_and_generated_scenes_start_at_rest(void **)
    {
        const char *scenes[] = {"holonomic-push", "car-push", "arm-push", "clutter/corridor-5",
                                "clutter/corridor-10", "clutter/corridor-20", "clutter/corridor-40",
                                "clutter/goal-ring-5", "clutter/goal-ring-10", "clutter/goal-ring-20",
                                "clutter/goal-ring-40"};
        for (const char *name : scenes)
        {
            const auto ls = loadSceneFile(std::string(KPMP_SOURCE_DIR "/scenes/") + name + ".json");
            const double moved = restlessness(ls->scene, *ls->geometry, 1.0);
            if (moved > kAtRest)
                print_error("%s: a body moved %g m\n", name, moved);
            assert_true(moved <= kAtRest);
        }
    }

    void test_a_box_inside_a_walls_skin_is_settled_at_load(void **)
    {
        // The box's north face 5 mm below the wall's: inside Box2D's two 1 cm skins.
        const std::string json = R"({"format": "kpmp-scene", "version": 1, "name": "skin",
          "workspace": {"min": [0, 0], "max": [6, 4]},
          "fixed": [{"name": "wall", "shape": {"type": "box", "width": 6, "depth": 0.2}, "pose": [3, 3.9]}],
          "robot": {"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12], "max_force": 40,
                    "max_speed": 4, "start": [1, 1]},
          "movable": [{"name": "box", "shape": {"type": "box", "width": 0.4, "depth": 0.4}, "pose": [3, 3.595, 0],
                       "mass": 1, "ground_friction": 0.5, "class": "free"}],
          "goal": {"position": [5, 1], "tolerance": 0.2}})";
        Scene raw = readScene(json, ".");
        completeFromOntology(raw);
        checkScene(raw);
        const SceneGeometry rawGeometry(raw);
        assert_true(restlessness(raw, rawGeometry, 1.0) > kAtRest);  // as written, Box2D moves it

        const auto ls = loadScene(json, ".");
        assert_true(restlessness(ls->scene, *ls->geometry, 1.0) <= kAtRest);
        assert_int_equal(ls->settled.object, 0);
        assert_true(ls->settled.largestMove > 1e-4 && ls->settled.largestMove < 0.02);
        assert_true(ls->scene.movable[0].pose.y < 3.595);  // pushed out of the skin, away from the wall
        // The index of where objects rest is where the load left them, so the settled start is at
        // rest exactly at its pose (what is measured from such objects at load holds for it).
        WorldState start = startWorldState(ls->scene, ls->geometry->robot());
        assert_true(std::memcmp(&ls->geometry->rest().at(0), &ls->scene.movable[0].pose, sizeof(Pose)) == 0);
        assert_true(ls->geometry->rest().atScenePose(0, start.object(0)));
        assert_true(rawGeometry.rest().at(0).y == 3.595);
        const nlohmann::json report = nlohmann::json::parse(knowledgeToJson(*ls));
        assert_int_equal(report.at("warnings").size(), 1);
        assert_true(report.at("warnings")[0].get<std::string>().find("'box'") != std::string::npos);
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_and_generated_scenes_start_at_rest),
        cmocka_unit_test(test_a_box_inside_a_walls_skin_is_settled_at_load),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
