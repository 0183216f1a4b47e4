// Approach only (reasoning.approach_only): the tool is near an mRegion (C_int: αF and short steps)
// while it stands in the region and closes on its face, still or moving into it within the touch
// rule's 30°; passing the face or leaving it is free space. Off, and under the paper rule, C_int is
// wherever the tool stands in the region, as in the paper.
#include <cmath>
#include <cstdlib>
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
    // A disc (radius 0.2 m, F = [0, 5] N, alpha 0.5) 0.35 m out of the west face of a 0.4 m box
    // at (2, 2): inside that face's mRegion, 0.14 m from the face.
    // `shape` and `heading` replace the box's (a circle of radius 0.2 m stands as far out).
    std::string room(const std::string &reasoning, const std::string &heading = "0",
                     const std::string &shape = R"({"type": "box", "width": 0.4, "depth": 0.4})")
    {
        return R"({"format": "kpmp-scene", "version": 1, "name": "approach",
          "workspace": {"min": [0, 0], "max": [4, 4]},
          "robot": {"radius": 0.2, "mass": 1.0, "ground_friction": 0.1, "force_range": [0, 5],
                    "max_force": 20, "max_speed": 3, "start": [1.45, 2.0]},
          "movable": [{"name": "box", "shape": )" + shape + R"(,
                       "pose": [2, 2, )" + heading + R"(], "mass": 1.0, "ground_friction": 0.5, "class": "free"}],
          "goal": {"position": [3.5, 3.5], "tolerance": 0.2}, "reasoning": {)" +
               reasoning + "}}";
    }

    struct Fixture
    {
        std::shared_ptr<const LoadedScene> ls;
        std::unique_ptr<Problem> problem;
        WorldState w;

        explicit Fixture(const std::string &reasoning, const std::string &heading = "0",
                         const std::string &shape = R"({"type": "box", "width": 0.4, "depth": 0.4})")
          : ls(loadScene(room(reasoning, heading, shape), "."))
          , problem(std::make_unique<Problem>(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1))
        {
            problem->startState(w);
        }
        /// The location with the tool moving at (vx, vy) and the box at (bx, by), turning at bw.
        kpmp_location movingAt(double vx, double vy, double bx = 0.0, double by = 0.0, double bw = 0.0)
        {
            w.bodies[w.tool].vx = vx;
            w.bodies[w.tool].vy = vy;
            w.object(0).vx = bx;
            w.object(0).vy = by;
            w.object(0).w = bw;
            return problem->reasoner().reason(w).location;
        }
        void toolAt(double x, double y)
        {
            w.bodies[w.tool].pose = {x, y, 0.0};
        }
        /// The speed under which the tool is still: the contact tolerance in a propagation step.
        double stillSpeed() const
        {
            return ls->scene.physics.contactTolerance / ls->scene.physics.propagationStep();
        }
    };

    void test_a_tool_closing_on_the_face_is_near(void **)
    {
        Fixture f("");
        assert_int_equal(f.movingAt(0.0, 0.0), KPMP_LOCATION_INTERACTION);  // still
        assert_int_equal(f.movingAt(1.0, 0.0), KPMP_LOCATION_INTERACTION);  // straight into the face
        // 20° off the face's inward normal: within the touch rule's 30°.
        assert_int_equal(f.movingAt(std::cos(0.35), std::sin(0.35)), KPMP_LOCATION_INTERACTION);
        const Kappa k = f.problem->reasoner().reason(f.w);
        assert_true(k.range.min == 0.0 && std::fabs(k.range.max - 2.5) < 1e-12);  // alpha F
        assert_int_equal(k.nearObject, 0);
    }

    void test_a_tool_passing_or_leaving_the_face_is_in_free_space(void **)
    {
        Fixture f("");
        assert_int_equal(f.movingAt(0.0, 1.0), KPMP_LOCATION_MOVE);   // along the face
        assert_int_equal(f.movingAt(-1.0, 0.0), KPMP_LOCATION_MOVE);  // away from it
        // 40° off the inward normal: it would meet the face at a slant no touch rule counts as a push.
        assert_int_equal(f.movingAt(std::cos(0.7), std::sin(0.7)), KPMP_LOCATION_MOVE);
        const Kappa k = f.problem->reasoner().reason(f.w);
        assert_true(k.range.min == 0.0 && k.range.max == 5.0);  // F
        assert_int_equal(k.nearObject, -1);
    }

    void test_still_is_slower_than_the_contact_tolerance_a_step(void **)
    {
        Fixture f("");
        const double still = f.stillSpeed();
        assert_true(still > 0.0);
        assert_int_equal(f.movingAt(0.0, 0.9 * still), KPMP_LOCATION_INTERACTION);
        assert_int_equal(f.movingAt(0.0, 1.1 * still), KPMP_LOCATION_MOVE);
    }

    void test_the_motion_counts_relative_to_the_object(void **)
    {
        Fixture f("");
        // The box slides north with the tool: relative to it the tool is still.
        assert_int_equal(f.movingAt(0.0, 1.0, 0.0, 1.0), KPMP_LOCATION_INTERACTION);
        // The box comes west towards a still tool: the tool closes on its face.
        assert_int_equal(f.movingAt(0.0, 0.0, -1.0, 0.0), KPMP_LOCATION_INTERACTION);
        // The box moves off east faster than the tool follows: the tool falls behind, it does not close.
        assert_int_equal(f.movingAt(0.5, 0.0, 1.0, 0.0), KPMP_LOCATION_MOVE);
    }

    void test_a_turned_box_is_closed_on_through_its_face(void **)
    {
        // Turned a quarter (the face towards the tool is another of its faces) and 0.3 rad.
        for (const char *heading : {"1.5707963267948966", "0.3"})
        {
            Fixture f("", heading);
            const double th = std::atof(heading), inward = th - std::round(th / (0.5 * M_PI)) * 0.5 * M_PI;
            // Into the face the tool stands before: along the turned face's inward normal.
            assert_int_equal(f.movingAt(std::cos(inward), std::sin(inward)), KPMP_LOCATION_INTERACTION);
            // Along that face.
            assert_int_equal(f.movingAt(-std::sin(inward), std::cos(inward)), KPMP_LOCATION_MOVE);
        }
    }

    void test_a_box_turning_under_a_still_tool_is_passed_along_its_face(void **)
    {
        Fixture f("");
        // The box turns at 2 rad/s: its west face, 0.2 m from its centre, sweeps past the tool at
        // 0.4 m/s, four times the still speed.
        assert_int_equal(f.movingAt(0.0, 0.0, 0.0, 0.0, 2.0), KPMP_LOCATION_MOVE);
        assert_int_equal(f.movingAt(0.0, 0.0, 0.0, 0.0, 0.1 * f.stillSpeed()), KPMP_LOCATION_INTERACTION);
        // A spinning disc's outline does not move: the tool closes on the face as when it does not spin.
        f.w.bodies[f.w.tool].w = 5.0;
        assert_int_equal(f.movingAt(1.0, 0.0), KPMP_LOCATION_INTERACTION);
        assert_int_equal(f.movingAt(0.0, 0.0), KPMP_LOCATION_INTERACTION);
    }

    void test_a_circle_is_closed_on_towards_its_centre(void **)
    {
        // A circle of radius 0.2 m: its four sectors' middles lie at 0, 90, 180 and 270 degrees. The
        // tool stands 0.35 m out of its rim at 180 and at 220 degrees (40 degrees off a middle).
        Fixture f("", "0", R"({"type": "circle", "radius": 0.2})");
        for (double angle : {M_PI, 220.0 * M_PI / 180.0})
        {
            f.toolAt(2.0 + 0.55 * std::cos(angle), 2.0 + 0.55 * std::sin(angle));
            // Straight at the centre.
            assert_int_equal(f.movingAt(-std::cos(angle), -std::sin(angle)), KPMP_LOCATION_INTERACTION);
            // Round the rim.
            assert_int_equal(f.movingAt(-std::sin(angle), std::cos(angle)), KPMP_LOCATION_MOVE);
        }
    }

    void test_off_and_the_paper_rule_keep_the_papers_c_int(void **)
    {
        for (const char *reasoning : {R"("approach_only": 0)", R"("rule": "paper")", R"("rule": "paper", "approach_only": 1)"})
        {
            Fixture f(reasoning);
            assert_int_equal(f.movingAt(0.0, 1.0), KPMP_LOCATION_INTERACTION);
            assert_int_equal(f.movingAt(-1.0, 0.0), KPMP_LOCATION_INTERACTION);
            assert_int_equal(f.ls->reasoner->knowledge().settings.approachOnly, 0);
        }
        Fixture on("");
        assert_int_equal(on.ls->reasoner->knowledge().settings.approachOnly, 1);  // the default
    }

    void test_the_default_is_the_disc_s_and_the_car_s(void **)
    {
        // Chosen on generated scenes: the disc's and the car's gained, the arm's did not.
        assert_int_equal(loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json")->knowledge.settings.approachOnly, 1);
        assert_int_equal(loadSceneFile(KPMP_SOURCE_DIR "/scenes/car-push.json")->knowledge.settings.approachOnly, 1);
        const auto arm = loadSceneFile(KPMP_SOURCE_DIR "/scenes/arm-push.json");
        assert_int_equal(arm->knowledge.settings.approachOnly, 0);
        nlohmann::json file = nlohmann::json::parse(sceneFileJson(*arm));
        file["reasoning"]["approach_only"] = 1;
        assert_int_equal(loadScene(file.dump(), KPMP_SOURCE_DIR "/scenes")->knowledge.settings.approachOnly, 1);
    }

    void test_a_bad_approach_only_is_refused_by_name(void **)
    {
        try
        {
            loadScene(room(R"("approach_only": 2)"), ".");
            fail_msg("approach_only 2 was accepted");
        }
        catch (const Error &e)
        {
            assert_non_null(std::strstr(e.what(), "reasoning.approach_only"));
        }
    }
}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_tool_closing_on_the_face_is_near),
        cmocka_unit_test(test_a_tool_passing_or_leaving_the_face_is_in_free_space),
        cmocka_unit_test(test_still_is_slower_than_the_contact_tolerance_a_step),
        cmocka_unit_test(test_the_motion_counts_relative_to_the_object),
        cmocka_unit_test(test_a_turned_box_is_closed_on_through_its_face),
        cmocka_unit_test(test_a_box_turning_under_a_still_tool_is_passed_along_its_face),
        cmocka_unit_test(test_a_circle_is_closed_on_towards_its_centre),
        cmocka_unit_test(test_off_and_the_paper_rule_keep_the_papers_c_int),
        cmocka_unit_test(test_the_default_is_the_disc_s_and_the_car_s),
        cmocka_unit_test(test_a_bad_approach_only_is_refused_by_name),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
