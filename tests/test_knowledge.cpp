// The manipulation knowledge and the reasoning process, rule by rule, on
// hand-placed states with hand-computed expectations.
#include <cmath>
#include <string>

#include "app/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "planning/validity_checker.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    // A 0.4 m box "box" at (2, 2); a 0.2 m "blocker" parked far away at (3.5, 3.5);
    // robot radius 0.2, F = [0, 5] N, largest force 20 N, alpha 0.5.
    // Region depth = 2 r + 2 * contact tolerance = 0.42 m.
    const std::string kScene = R"({
      "format": "kpmp-scene", "version": 1, "name": "rules",
      "workspace": {"min": [0, 0], "max": [4, 4]},
      "robot": {"radius": 0.2, "mass": 1.0, "ground_friction": 0.1, "force_range": [0, 5],
                "max_force": 20, "max_speed": 3, "start": [0.5, 0.5]},
      "fixed": [{"name": "post", "shape": {"type": "box", "width": 0.4, "depth": 0.4}, "pose": [3.5, 0.5]}],
      "movable": [
        {"name": "box", "shape": {"type": "box", "width": 0.4, "depth": 0.4}, "pose": [2, 2, 0],
         "mass": 1.0, "ground_friction": 0.5, "class": "CLASS" AXIS},
        {"name": "blocker", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, "pose": [3.5, 3.5, 0],
         "mass": MASS, "ground_friction": 0.5, "class": "free"}],
      "goal": {"position": [3, 3], "tolerance": 0.3}})";

    constexpr double kPush = 0.5 * 1.0 * 9.81;  // mu m g of "box"

    std::string scene(const std::string &cls = "free", const std::string &axis = "", const std::string &blockerMass = "1.0")
    {
        std::string s = kScene;
        s.replace(s.find("CLASS"), 5, cls);
        s.replace(s.find("AXIS"), 4, axis);
        s.replace(s.find("MASS"), 4, blockerMass);
        return s;
    }

    struct Fixture
    {
        std::shared_ptr<const LoadedScene> ls;
        std::unique_ptr<Problem> problem;
        WorldState w;

        explicit Fixture(const std::string &json, kpmp_mode mode = KPMP_MODE_KAPPA)
          : ls(loadScene(json, "."))
          , problem(std::make_unique<Problem>(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1))
        {
            problem->startState(w);
        }
        void robotAt(double x, double y)
        {
            w.bodies[0].pose = {x, y, 0.0};
        }
        Kappa reason() const
        {
            return problem->reasoner().reason(w);
        }
        std::string why() const
        {
            const auto *checker =
                static_cast<const PhysicsValidityChecker *>(problem->si()->getStateValidityChecker().get());
            return checker->whyInvalid(w);
        }
    };

    void test_classification_heavy_object_becomes_fixed(void **)
    {
        // blocker: mu m g = 0.5 * 5 * 9.81 = 24.5 N > 20 N, the robot's largest force.
        Fixture f(scene("free", "", "5.0"));
        const ObjectKnowledge &heavy = f.ls->knowledge.objects[1];
        assert_int_equal(heavy.objectClass, KPMP_OBJECT_TOO_HEAVY);
        assert_true(heavy.regions.empty());
        assert_true(std::fabs(heavy.pushForce - 24.525) < 1e-9);
        // 4 kg: 19.6 N < 20 N, still pushable.
        Fixture g(scene("free", "", "4.0"));
        assert_int_equal(g.ls->knowledge.objects[1].objectClass, KPMP_OBJECT_FREE);
        // Declared fixed stays fixed, however light.
        Fixture h(scene("fixed"));
        assert_int_equal(h.ls->knowledge.objects[0].objectClass, KPMP_OBJECT_FIXED);
    }

    void test_regions_of_free_and_constrained_objects(void **)
    {
        Fixture f(scene());
        const ObjectKnowledge &box = f.ls->knowledge.objects[0];
        assert_int_equal(box.regions.size(), 4);
        for (const MRegion &r : box.regions)
        {
            assert_true(r.opposite >= 0);
            const MRegion &o = box.regions[static_cast<std::size_t>(r.opposite)];
            assert_true(std::fabs(dot(r.normal, o.normal) + 1.0) < 1e-12);
        }
        // The bottom face (0.2 m below the centre), reaching 0.42 m out.
        const MRegion &bottom = box.regions[0];
        assert_true(std::fabs(bottom.normal.y + 1.0) < 1e-12);
        assert_true(std::fabs(bottom.polygon[1].y - (-0.2 - 0.42)) < 1e-6);  // Box2D keeps the radius in float

        Fixture c(scene("constrained", R"(, "axis": "x")"));
        const ObjectKnowledge &co = c.ls->knowledge.objects[0];
        assert_int_equal(co.objectClass, KPMP_OBJECT_CONSTRAINED);
        assert_int_equal(co.regions.size(), 2);  // only the ends of its x axis
        for (const MRegion &r : co.regions)
            assert_true(std::fabs(std::fabs(r.normal.x) - 1.0) < 1e-12);
    }

    void test_three_locations_and_their_ranges(void **)
    {
        Fixture f(scene());
        f.robotAt(1.0, 2.0);  // 0.8 m from the box's west face: free space
        Kappa k = f.reason();
        assert_int_equal(k.location, KPMP_LOCATION_MOVE);
        assert_true(k.range.min == 0.0 && k.range.max == 5.0);

        f.robotAt(1.45, 2.0);  // centre 0.35 m out of the west face: inside its mRegion, 0.14 m gap
        k = f.reason();
        assert_int_equal(k.location, KPMP_LOCATION_INTERACTION);
        assert_int_equal(k.nearObject, 0);
        assert_true(k.range.min == 0.0 && std::fabs(k.range.max - 2.5) < 1e-12);  // alpha F

        f.robotAt(1.595, 2.0);  // touching the west face
        k = f.reason();
        assert_int_equal(k.location, KPMP_LOCATION_CONTACT);
        assert_int_equal(k.contactObject, 0);
        assert_true(std::fabs(k.range.min - kPush) < 1e-9);  // F + mu m g
        assert_true(std::fabs(k.range.max - (5.0 + kPush)) < 1e-9);
    }

    void test_regions_move_with_their_object(void **)
    {
        Fixture f(scene());
        // Box moved to (3, 1.2) and turned 90 degrees: its faces now lie elsewhere.
        f.w.bodies[1].pose = {3.0, 1.2, M_PI / 2};
        f.robotAt(1.45, 2.0);  // where the west region used to be
        assert_int_equal(f.reason().location, KPMP_LOCATION_MOVE);
        f.robotAt(3.0, 1.2 + 0.2 + 0.35);  // 0.35 m out of a face of the moved box
        const Kappa k = f.reason();
        assert_int_equal(k.location, KPMP_LOCATION_INTERACTION);
        assert_int_equal(k.nearObject, 0);
    }

    void test_occupied_region_and_its_opposite_switch_off(void **)
    {
        Fixture f(scene());
        // The blocker sits in the box's east region (x 2.2 .. 2.62).
        f.w.bodies[2].pose = {2.45, 2.0, 0.0};
        const RegionActivity a = f.problem->reasoner().regions(f.w, 0);
        const ObjectKnowledge &box = f.ls->knowledge.objects[0];
        for (std::size_t r = 0; r < box.regions.size(); ++r)
        {
            const bool alongX = std::fabs(box.regions[r].normal.x) > 0.5;
            assert_int_equal(a.occupied[r], box.regions[r].normal.x > 0.5);
            assert_int_equal(a.active[r], !alongX);  // east blocked, so west is useless too
        }
        assert_true(a.constrained);  // a free box with a blocked side moves along y only
        // The robot in the west region is no longer "near an active mRegion" ...
        f.robotAt(1.45, 2.0);
        assert_int_equal(f.reason().location, KPMP_LOCATION_MOVE);
        // ... and touching from there is invalid, while touching from the south is valid.
        f.robotAt(1.595, 2.0);
        assert_true(f.why().find("outside its active mRegions") != std::string::npos);
        f.robotAt(2.0, 1.595);
        assert_string_equal(f.why().c_str(), "");
        // Blocker gone: free again.
        f.w.bodies[2].pose = {3.5, 3.5, 0.0};
        assert_false(f.problem->reasoner().regions(f.w, 0).constrained);
        f.robotAt(1.595, 2.0);
        assert_string_equal(f.why().c_str(), "");
    }

    void test_constrained_object_loses_both_ends(void **)
    {
        Fixture f(scene("constrained", R"(, "axis": "x")"));
        f.w.bodies[2].pose = {2.45, 2.0, 0.0};  // east end blocked
        const RegionActivity a = f.problem->reasoner().regions(f.w, 0);
        assert_int_equal(a.active.size(), 2);
        assert_false(a.active[0]);
        assert_false(a.active[1]);
        f.robotAt(2.0, 1.595);  // touching from the south: not an mRegion of a co-mObject
        assert_true(f.why().find("outside its active mRegions") != std::string::npos);
    }

    void test_validity_rules(void **)
    {
        Fixture f(scene());
        f.robotAt(3.5 - 0.2 - 0.2, 0.5);  // touching the fixed post
        assert_true(f.why().find("touches fixed object 'post'") != std::string::npos);
        f.robotAt(1.0, 1.0);
        assert_string_equal(f.why().c_str(), "");
        f.w.bodies[0].vx = 3.5;  // faster than max_speed 3
        assert_true(f.why().find("faster than robot.max_speed") != std::string::npos);
        f.w.bodies[0].vx = 0.0;
        f.w.bodies[1].pose.x = 4.5;  // the box left the workspace
        assert_true(f.why().find("'box' left the workspace") != std::string::npos);

        // Plain mode: only fixed objects are off limits; touching the box anywhere is fine.
        Fixture p(scene(), KPMP_MODE_PLAIN);
        p.w.bodies[2].pose = {2.45, 2.0, 0.0};
        p.robotAt(1.595, 2.0);
        assert_string_equal(p.why().c_str(), "");
        p.robotAt(3.5 - 0.2 - 0.2, 0.5);
        assert_true(p.why().find("touches fixed object 'post'") != std::string::npos);
        // Touching an object too heavy to push is invalid in kappa mode.
        Fixture h(scene("free", "", "5.0"));
        h.w.bodies[2].pose = {2.0, 3.0, 0.0};
        h.robotAt(2.0 - 0.1 - 0.2 - 0.005, 3.0);
        assert_true(h.why().find("touches 'blocker', which the knowledge classifies as fixed") != std::string::npos);
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_classification_heavy_object_becomes_fixed),
        cmocka_unit_test(test_regions_of_free_and_constrained_objects),
        cmocka_unit_test(test_three_locations_and_their_ranges),
        cmocka_unit_test(test_regions_move_with_their_object),
        cmocka_unit_test(test_occupied_region_and_its_opposite_switch_off),
        cmocka_unit_test(test_constrained_object_loses_both_ends),
        cmocka_unit_test(test_validity_rules),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
