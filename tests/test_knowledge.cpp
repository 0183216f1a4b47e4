// The manipulation knowledge and the reasoning process, rule by rule, on
// hand-placed states with hand-computed expectations.
#include <algorithm>
#include <cmath>
#include <string>

#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/target_aimed_sampler.hpp"
#include "planning/validity_checker.hpp"

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;
namespace oc = ompl::control;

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
      "goal": {"position": [3, 3], "tolerance": 0.3}, "reasoning": {"rule": "RULE"}})";

    constexpr double kPush = 0.5 * 1.0 * 9.81;  // mu m g of "box"

    std::string scene(const std::string &cls = "free", const std::string &axis = "", const std::string &blockerMass = "1.0",
                      const std::string &rule = "chain", int vertexPushes = 1)
    {
        std::string s = kScene;
        s.replace(s.find("RULE"), 5, rule + "\", \"vertex_pushes\": " + std::to_string(vertexPushes));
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
        Fixture f(scene("free", "", "1.0", "paper"));  // the paper's rule: any neighbour blocks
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
        Fixture f(scene("constrained", R"(, "axis": "x")", "1.0", "paper"));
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

    void test_chain_push_keeps_regions_and_sums_the_range(void **)
    {
        Fixture f(scene());  // chain pushes: the default rule
        f.w.bodies[2].pose = {2.45, 2.0, 0.0};  // the 1 kg blocker in the box's east region, 15 cm off its face
        const RegionActivity a = f.problem->reasoner().regions(f.w, 0);
        for (std::size_t r = 0; r < a.active.size(); ++r)
            assert_true(a.active[r]);  // the blocker can be pushed along: nothing switches off
        f.robotAt(1.595, 2.0);         // touching the box from the west, the blocker ahead of it
        assert_string_equal(f.why().c_str(), "");
        Kappa k = f.reason();
        assert_int_equal(k.location, KPMP_LOCATION_CONTACT);
        // 15 cm ahead the blocker is not pushed yet: F + the box's mu m g.
        assert_true(std::fabs(k.range.min - kPush) < 1e-9);
        // Against the box's east face it is pushed along: F + the summed mu m g.
        f.w.bodies[2].pose = {2.2 + 0.1 + 0.005, 2.0, 0.0};
        k = f.reason();
        const double blocker = 0.5 * 1.0 * 9.81;
        assert_true(std::fabs(k.range.min - (kPush + blocker)) < 1e-9);
        assert_true(std::fabs(k.range.max - (5.0 + kPush + blocker)) < 1e-9);
        // A neighbour too heavy to push along still blocks: 4 kg of it (19.6 N) with the box exceeds 20 N.
        // Standing 15 cm ahead it takes the east region from the robot, not the push from the west ...
        Fixture g(scene("free", "", "4.0"));
        g.w.bodies[2].pose = {2.45, 2.0, 0.0};
        const ObjectKnowledge &box = g.ls->knowledge.objects[0];
        RegionActivity b = g.problem->reasoner().regions(g.w, 0);
        for (std::size_t r = 0; r < b.active.size(); ++r)
            assert_int_equal(b.active[r], box.regions[r].normal.x < 0.5);
        // ... against the box's face it takes both.
        g.w.bodies[2].pose = {2.2 + 0.1 + 0.005, 2.0, 0.0};
        b = g.problem->reasoner().regions(g.w, 0);
        for (std::size_t r = 0; r < b.active.size(); ++r)
            assert_int_equal(b.active[r], std::fabs(box.regions[r].normal.x) < 0.5);
    }

    void test_a_wall_ahead_leaves_room_to_push_until_it_is_met(void **)
    {
        // The box 20 cm west of the fixed post: the post stands in the box's east region (the robot
        // cannot stand there), but pushing from the west still moves the box, until it meets the post.
        Fixture f(scene());
        f.w.bodies[1].pose = {3.3 - 0.2 - 0.2, 0.65, 0.0};
        const ObjectKnowledge &box = f.ls->knowledge.objects[0];
        RegionActivity a = f.problem->reasoner().regions(f.w, 0);
        for (std::size_t r = 0; r < a.active.size(); ++r)
            assert_int_equal(a.active[r], box.regions[r].normal.x < 0.5);
        f.robotAt(2.9 - 0.2 - 0.2 - 0.005, 0.65);  // touching the box's west face
        assert_string_equal(f.why().c_str(), "");
        // Against the post: the push from the west would press the box into it.
        f.w.bodies[1].pose.x = 3.3 - 0.2 - 0.005;
        a = f.problem->reasoner().regions(f.w, 0);
        for (std::size_t r = 0; r < a.active.size(); ++r)
            assert_int_equal(a.active[r], std::fabs(box.regions[r].normal.x) < 0.5);
        f.robotAt(3.095 - 0.2 - 0.2 - 0.005, 0.65);
        assert_string_equal(f.why().c_str(), "the robot touches 'box' outside its active mRegions");
        // The paper's rule: the post in the east region switches the west off, however far.
        Fixture p(scene("free", "", "1.0", "paper"));
        p.w.bodies[1].pose = {3.3 - 0.2 - 0.2, 0.65, 0.0};
        a = p.problem->reasoner().regions(p.w, 0);
        for (std::size_t r = 0; r < a.active.size(); ++r)
            assert_int_equal(a.active[r], std::fabs(box.regions[r].normal.x) < 0.5);
    }

    void test_an_object_in_its_place_is_let_go(void **)
    {
        // The box to be placed; the robot touching its west face.
        const auto placeAt = [](double x) {
            std::string json = scene();
            const std::string tool = R"("goal": {"position": [3, 3], "tolerance": 0.3})";
            json.replace(json.find(tool), tool.size(),
                         R"("goal": {"place": [{"object": "box", "position": [)" + std::to_string(x) +
                             R"(, 2.0], "tolerance": 0.1}]})");
            return json;
        };
        Fixture away(placeAt(3.0));
        away.robotAt(1.595, 2.0);
        Kappa k = away.reason();
        assert_int_equal(k.location, KPMP_LOCATION_CONTACT);
        // Not in its place yet: pushed on, east, along its route (a route on a grid: within a few degrees).
        assert_true(std::fabs(away.problem->reasoner().aim(away.w, k, 0.0, {3.0, 3.0})) < 0.1);
        // In its place (still moving or not): the tool backs away west, letting it come to rest.
        Fixture there(placeAt(2.05));
        there.robotAt(1.595, 2.0);
        k = there.reason();
        assert_int_equal(k.location, KPMP_LOCATION_CONTACT);
        assert_true(std::fabs(std::fabs(there.problem->reasoner().aim(there.w, k, 0.0, {3.0, 3.0})) - M_PI) < 1e-6);
        // Near it (in its west region, not touching): the same.
        there.robotAt(1.45, 2.0);
        k = there.reason();
        assert_int_equal(k.location, KPMP_LOCATION_INTERACTION);
        assert_true(std::fabs(std::fabs(there.problem->reasoner().aim(there.w, k, 0.0, {3.0, 3.0})) - M_PI) < 1e-6);
    }

    void test_an_object_left_with_no_region_is_a_load_warning(void **)
    {
        // A constrained diamond whose axis ends at its vertices: no face lies across the axis.
        std::string json = scene("constrained", R"(, "axis": "x")");
        json.replace(json.find(R"({"type": "box", "width": 0.4, "depth": 0.4}, "pose": [2, 2, 0])"),
                     std::string(R"({"type": "box", "width": 0.4, "depth": 0.4}, "pose": [2, 2, 0])").size(),
                     R"({"type": "polygon", "vertices": [[0.3, 0], [0, 0.2], [-0.3, 0], [0, -0.2]]}, "pose": [2, 2, 0])");
        const auto ls = loadScene(json, ".");
        assert_true(ls->knowledge.objects[0].regions.empty());
        assert_int_equal(ls->warnings.size(), 1);
        assert_string_equal(ls->warnings[0].c_str(),
                            "movable[0]: 'box' has no mRegion: in kappa mode the robot may push it from nowhere");
        assert_true(loadScene(scene(), ".")->warnings.empty());
    }

    void test_a_pinned_neighbour_switches_the_region_off(void **)
    {
        // The box flush against the blocker, the blocker flush against the fixed post:
        // pushing the box east would press the pair into the post.
        Fixture f(scene());
        f.w.bodies[1].pose = {3.3 - 0.2 - 0.2, 0.65, 0.0};
        f.w.bodies[2].pose = {3.3 - 0.1, 0.65, 0.0};
        const RegionActivity a = f.problem->reasoner().regions(f.w, 0);
        for (std::size_t r = 0; r < a.active.size(); ++r)
            assert_int_equal(a.active[r], std::fabs(f.ls->knowledge.objects[0].regions[r].normal.x) < 0.5);
        f.robotAt(2.9 - 0.2 - 0.2 - 0.005, 0.65);  // touching the box's west face
        assert_string_equal(f.why().c_str(), "the robot touches 'box' outside its active mRegions");
        // Half a metre from the post (more than a region's depth) the same pair can be pushed east.
        f.w.bodies[1].pose.x -= 0.5;
        f.w.bodies[2].pose.x -= 0.5;
        f.robotAt(2.4 - 0.2 - 0.2 - 0.005, 0.65);
        assert_string_equal(f.why().c_str(), "");
        assert_int_equal(f.reason().location, KPMP_LOCATION_CONTACT);
    }

    void test_a_corner_touch_counts_for_no_region(void **)
    {
        Fixture f(scene("free", "", "1.0", "chain", 0));  // the face regions alone
        f.robotAt(1.8 - 0.1412, 2.2 + 0.1412);  // touching the box's north-west corner
        assert_true(f.why().find("outside its active mRegions") != std::string::npos);
        f.robotAt(1.595, 2.15);  // in front of the west face, 5 cm inside its end: counts
        assert_string_equal(f.why().c_str(), "");
        f.robotAt(1.595, 2.195);  // in front of the west face but at its end: does not
        assert_true(f.why().find("outside its active mRegions") != std::string::npos);
    }

    /// A disc touching the box's north-west corner at `degrees` from the corner's outward
    /// diagonal (0: on the line through the centre of mass).
    void touchCorner(Fixture &f, double degrees)
    {
        const double th = (135.0 + degrees) * M_PI / 180.0;
        f.robotAt(1.8 + 0.203 * std::cos(th), 2.2 + 0.203 * std::sin(th));
    }

    void test_a_stable_corner_push_is_admitted(void **)
    {
        // docs/scene-format.md, "Vertex pushes": the friction cone's half-angle is atan(0.5),
        // 26.6 degrees, for the default surface frictions of 0.5.
        Fixture f(scene());
        for (double degrees : {0.0, 10.0, -20.0})
        {
            touchCorner(f, degrees);
            assert_string_equal(f.why().c_str(), "");
            const Kappa k = f.reason();
            assert_int_equal(k.location, KPMP_LOCATION_CONTACT);
            assert_true(k.contactVertex);
            assert_int_equal(k.contactRegion, -1);
            assert_true(std::fabs(k.range.max - (5.0 + kPush)) < 1e-9);  // F + mu m g, as any contact
        }
        for (double degrees : {35.0, -32.0})  // the line of force passes outside the cone: it spins the box
        {
            touchCorner(f, degrees);
            assert_true(f.why().find("outside its active mRegions") != std::string::npos);
        }
        // The paper's rule, and vertex_pushes 0, keep the face regions alone.
        Fixture paper(scene("free", "", "1.0", "paper"));
        touchCorner(paper, 0.0);
        assert_true(paper.why().find("outside its active mRegions") != std::string::npos);
        Fixture off(scene("free", "", "1.0", "chain", 0));
        touchCorner(off, 0.0);
        assert_true(off.why().find("outside its active mRegions") != std::string::npos);
        // A constrained object takes no corner push.
        Fixture slider(scene("constrained", R"(, "axis": "x")"));
        touchCorner(slider, 0.0);
        assert_true(slider.why().find("outside its active mRegions") != std::string::npos);
    }

    /// A box turned 45 degrees that nearly fills a doorway: every face's region overlaps a wall,
    /// so no face region is active; pushed at its corner through its centre, along the doorway,
    /// it slides past the walls beside it and the push is admitted. Pressed into a wall ahead, not.
    void test_a_wedged_box_is_pushed_at_its_corner(void **)
    {
        const auto json = [](double crateX, double wallX) {
            return R"({"format": "kpmp-scene", "version": 1, "name": "wedged",
              "workspace": {"min": [0, 0], "max": [6, 4]},
              "robot": {"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12], "max_force": 40,
                        "max_speed": 4, "start": [1.0, 2.0]},
              "fixed": [{"name": "wall_lower", "shape": {"type": "box", "width": 0.2, "depth": 1.7}, "pose": [3.0, 0.85]},
                        {"name": "wall_upper", "shape": {"type": "box", "width": 0.2, "depth": 1.7}, "pose": [3.0, 3.15]},
                        {"name": "ahead", "shape": {"type": "box", "width": 0.2, "depth": 0.6}, "pose": [)" +
                   std::to_string(wallX) + R"(, 2.0]}],
              "movable": [{"name": "crate", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                           "pose": [)" + std::to_string(crateX) + R"(, 2.0, 0.7853981634],
                           "mass": 1.0, "ground_friction": 0.5, "class": "free"}],
              "goal": {"position": [5.0, 3.0], "tolerance": 0.2}})";
        };
        const double corner = 0.2 * std::sqrt(2.0);  // from the crate's centre to its west corner
        Fixture f(json(3.0, 5.5));
        const RegionActivity a = f.problem->reasoner().regions(f.w, 0);
        for (char active : a.active)
            assert_false(active);  // every face's region is against a wall
        f.robotAt(3.0 - corner - 0.203, 2.0);
        assert_string_equal(f.why().c_str(), "");
        assert_true(f.reason().contactVertex);
        // The same push with a wall 3 cm ahead of the crate's east corner: pinned, not admitted.
        Fixture pinned(json(3.0, 3.0 + corner + 0.01 + 0.03 + 0.1));
        pinned.robotAt(3.0 - corner - 0.203, 2.0);
        assert_true(pinned.why().find("outside its active mRegions") != std::string::npos);
    }

    /// A tool of any shape resting on a cube's corner touches no region; the
    /// same tool pressing flat on the cube's face touches that face's region.
    /// `side`: how far from its middle the tool's side is straight (a disc's is not).
    void cornerAndFaceTouches(const std::string &robot, double halfLength, double halfWidth, double side)
    {
        const std::string json = R"({"format": "kpmp-scene", "version": 1, "name": "touch",
          "workspace": {"min": [-3, -3], "max": [6, 6]}, "robot": )" + robot + R"(,
          "movable": [{"name": "cube", "shape": {"type": "box", "width": 0.3, "depth": 0.3}, "pose": [5, 5, 0],
                       "mass": 0.75, "ground_friction": 0.5, "class": "free"}],
          "goal": {"position": [4, -2], "tolerance": 0.2}, "reasoning": {"vertex_pushes": 0}})";
        const auto ls = loadScene(json, ".");
        const Reasoner &reasoner = *ls->reasoner;
        const RobotModel &model = ls->geometry->robot();
        const double half = 0.15, diagonal = 0.15 * std::sqrt(2.0), gap = 0.002;
        int corners = 0, faces = 0;
        for (double heading : {0.3, 1.2, 2.5})
            for (double along = -0.9; along <= 0.9; along += 0.3)
            {
                WorldState w = startWorldState(ls->scene, model);
                model.placeTool(w, {0.5, 1.0}, heading);
                const Pose t = w.robot().pose;
                const auto at = [&](double x, double y) {
                    return Vec2{t.x + std::cos(t.theta) * x - std::sin(t.theta) * y,
                                t.y + std::sin(t.theta) * x + std::cos(t.theta) * y};
                };
                // A corner of the cube (turned 45 degrees to the tool) on the tool's side.
                const Vec2 c = at(along * side, halfWidth + diagonal + gap);
                w.object(0).pose = {c.x, c.y, t.theta + M_PI / 4.0};
                assert_true(reasoner.touch(w, 0) == Reasoner::Touch::OutsideRegions);
                ++corners;
                // The cube square to the tool, its face flat against the tool's front.
                const Vec2 f = at(halfLength + half + gap, 0.3 * along * half);
                w.object(0).pose = {f.x, f.y, t.theta};
                assert_true(reasoner.touch(w, 0) == Reasoner::Touch::Allowed);
                ++faces;
            }
        assert_int_equal(corners, 21);
        assert_int_equal(faces, 21);
    }

    void test_a_corner_touch_counts_for_no_region_with_any_tool(void **)
    {
        cornerAndFaceTouches(R"({"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12],
                                 "max_force": 40, "max_speed": 4, "start": [0, 0]})", 0.2, 0.2, 0.0);
        cornerAndFaceTouches(R"({"type": "car", "mass": 4, "start": [0, 0, 0], "chassis": {"length": 0.8,
                                 "width": 0.4}, "force_range": [0, 20], "max_force": 30, "max_speed": 4})", 0.4, 0.2, 0.4);
        cornerAndFaceTouches(R"({"type": "arm", "base": [0.0, 0.0], "links": [{"length": 0.6, "width": 0.06,
            "mass": 1.0, "limits": [-3.1, 3.1], "start": 0.5}, {"length": 0.5, "width": 0.05, "mass": 0.8,
            "limits": [-2.6, 2.6], "start": 0.5}, {"length": 0.35, "width": 0.04, "mass": 0.5, "limits": [-2.6, 2.6],
            "start": 0.5}], "effector": {"length": 0.1, "width": 0.08, "mass": 0.2}, "max_joint_torque": 8.0,
            "max_moment": 0.5, "joint_friction": 0.3, "max_joint_speed": 3.0, "max_force": 20, "force_range": [0, 8],
            "max_speed": 3})", 0.05, 0.04, 0.05);
    }

    /// Held free-space steps (free_space_hold x 6 Box2D steps) driven past a box's
    /// corners from a sweep of offsets, headings and efforts. An observer steps the
    /// same world one Box2D step at a time and judges every intermediate state: a
    /// step during which the disc touched the box outside its active mRegions is
    /// never accepted, whatever its end state.
    void test_no_graze_outside_the_regions_is_accepted_part_way(void **)
    {
        Fixture f(scene());
        const Problem &p = *f.problem;
        const auto &checker = static_cast<const PhysicsValidityChecker &>(*p.si()->getStateValidityChecker());
        const Reasoner &reasoner = p.reasoner();
        const int boxSteps = f.ls->scene.physics.stepsPerPropagation;
        int grazes = 0, accepted = 0, held = 0;
        for (double y = 1.55; y <= 2.45; y += 0.01)
            for (double heading : {-0.15, 0.0, 0.15})
                for (double effort : {0.4, 1.0})
                {
                    WorldState w = f.w, to;
                    w.bodies[0].pose = {1.2, y, 0.0};
                    w.bodies[0].vx = 1.5;
                    p.space().settle(w);
                    const double u[3] = {heading, effort, 0.99};  // uniform, not directed
                    const StepDecision d = p.decide(w, u);
                    if (d.kappa.location != KPMP_LOCATION_MOVE)
                        continue;
                    held += d.hold > 1;
                    // The observer: every Box2D step of the same world, judged.
                    bool graze = false;
                    {
                        PhysicsWorld world(p.scene(), p.geometry(), w);
                        WorldState now;
                        for (int k = 0; k < boxSteps * d.hold && !graze; ++k)
                        {
                            world.run(d.actuation, 1);
                            world.read(now);
                            graze = p.reasoner().robotGap(now, 0, 0.0) <= 0.0 &&
                                    reasoner.touch(now, 0) == Reasoner::Touch::OutsideRegions;
                        }
                    }
                    const StepOutcome out = step(p, w, u, boxSteps, to, {true});
                    const bool valid = !out.forbiddenOnTheWay && checker.whyInvalid(to).empty();
                    grazes += graze;
                    accepted += valid;
                    if (graze && valid)
                        fail_msg("y %.2f heading %.2f effort %.1f: a graze outside the regions part-way was accepted", y,
                                 heading, effort);
                }
        assert_true(grazes > 20);    // the sweep grazes corners
        assert_true(accepted > 50);  // and passes clear of them too
        assert_true(held > 50);      // with held steps (18 Box2D steps)
    }

    void test_a_constrained_object_stays_on_its_axis(void **)
    {
        Fixture f(scene("constrained", R"(, "axis": "x")"));
        f.w.bodies[1].pose = {2.3, 2.03, 0.0};  // along x, 3 cm off: within the 5 cm default
        assert_string_equal(f.why().c_str(), "");
        f.w.bodies[1].pose = {2.3, 2.08, 0.0};
        assert_true(f.why().find("'box' drifted off its axis") != std::string::npos);
        f.w.bodies[1].pose = {2.3, 2.0, 0.2};  // turned by more than 0.15 rad
        assert_true(f.why().find("'box' turned") != std::string::npos);
    }

    void test_plain_range_counts_only_pushable_objects(void **)
    {
        // The 5 kg blocker (24.5 N) is too heavy to push: plain mode's one range
        // is F widened by the box's 4.9 N, not by the blocker's.
        Fixture f(scene("free", "", "5.0"), KPMP_MODE_PLAIN);
        const ManipulationKnowledge &km = f.ls->reasoner->knowledge();
        const ControlRange plain = baselineRange(f.ls->scene, km, KPMP_MODE_PLAIN);
        assert_true(std::fabs(plain.max - (5.0 + kPush)) < 1e-9);
        assert_true(std::fabs(plain.min) < 1e-12);
        // The narrow baseline: just above the box's friction, by the default 25 % margin.
        const ControlRange narrow = baselineRange(f.ls->scene, km, KPMP_MODE_PLAIN_NARROW);
        assert_true(std::fabs(narrow.max - 1.25 * kPush) < 1e-9);
        assert_true(std::fabs(narrow.min) < 1e-12);
        // And the step the narrow mode takes uses it: full control, full range.
        Fixture n(scene("free", "", "5.0"), KPMP_MODE_PLAIN_NARROW);
        const double u[kMaxControlDimension] = {1.0, 0.0, 0.0};
        const StepDecision d = n.problem->decide(n.w, u);
        assert_int_equal(d.kappa.location, KPMP_LOCATION_PLAIN);
        assert_true(std::fabs(d.kappa.range.max - 1.25 * kPush) < 1e-9);
    }

    void test_a_fixed_touch_part_way_makes_the_step_invalid(void **)
    {
        Fixture f(scene());
        const auto &si = f.problem->si();
        ompl::base::State *from = si->allocState(), *to = si->allocState();
        ompl::control::Control *c = si->allocControl();
        double *u = c->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        u[0] = M_PI;  // west, at full force, away from the post it is coasting into
        u[1] = 1.0;
        u[2] = 0.99;  // uniform (not directed)
        f.robotAt(3.5 - 0.4 - 0.03, 0.5);
        f.w.bodies[0].vx = 2.0;
        f.problem->space().write(f.w, from);
        si->getStatePropagator()->propagate(from, c, si->getPropagationStepSize(), to);
        WorldState end;
        f.problem->space().read(to, end);
        assert_true(f.problem->forbiddenOnTheWay(to, end));
        assert_false(si->isValid(to));
        // The propagation ended where it met the post, though its control drives it
        // away: run on to its end, it would finish clear of the post, and valid.
        const auto *checker = static_cast<const PhysicsValidityChecker *>(si->getStateValidityChecker().get());
        assert_string_equal(checker->whyInvalid(end).c_str(), "the robot touches fixed object 'post'");
        assert_true(end.robot().pose.x > 3.5 - 0.4 - 0.03);
        // The same memory, then holding a step that touches nothing, is judged by its state alone.
        f.robotAt(1.0, 1.0);
        f.w.bodies[0].vx = 0.0;
        f.problem->space().write(f.w, from);
        si->getStatePropagator()->propagate(from, c, si->getPropagationStepSize(), to);
        f.problem->space().read(to, end);
        assert_false(f.problem->forbiddenOnTheWay(to, end));
        assert_true(si->isValid(to));
        si->freeState(from);
        si->freeState(to);
        si->freeControl(c);
    }

    /// reasoning.link_pushes: an arm's link may push an object where the end effector's touch
    /// would count, judged on the link's own contact; off, or under the paper rule, it may not
    /// touch objects at all. A 0.2 m box lies flat on the first link's side (its bottom face's
    /// region, active: admitted), then turned 10 degrees onto a corner, whose line to the centre
    /// of mass lies 35 degrees off the contact normal, outside the friction cone (atan 0.5).
    void test_an_arm_link_pushes_by_the_tool_s_rules(void **)
    {
        const auto arm = [](const std::string &reasoning) {
            return R"({"format": "kpmp-scene", "version": 1, "name": "links",
              "workspace": {"min": [-1, -1], "max": [1, 1]},
              "robot": {"type": "arm", "base": [0, 0],
                        "links": [{"length": 0.6, "width": 0.06, "mass": 1.0, "limits": [-1, 1], "start": 0}],
                        "effector": {"length": 0.1, "width": 0.08, "mass": 0.2},
                        "max_joint_torque": 8, "max_moment": 0.5, "max_force": 20, "force_range": [0, 8],
                        "max_speed": 3},
              "movable": [{"name": "box", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, "pose": [-0.6, -0.6, 0],
                           "mass": 0.5, "ground_friction": 0.5, "class": "free"}],
              "goal": {"position": [0, 0.8], "tolerance": 0.1}, "reasoning": )" + reasoning + "}";
        };
        // The box in the first link's frame: `x` along it, resting on its +y side (skins overlapping).
        const auto onLink = [](WorldState &w, const RobotModel &robot, double turn) {
            const auto &link = static_cast<const b2PolygonShape &>(robot.bodyShape(0));
            double top = -1.0, low = 1.0, high = -1.0;
            for (int k = 0; k < link.m_count; ++k)
            {
                top = std::max(top, static_cast<double>(link.m_vertices[k].y));
                low = std::min(low, static_cast<double>(link.m_vertices[k].x));
                high = std::max(high, static_cast<double>(link.m_vertices[k].x));
            }
            // The box's lowest point: its half side, or its corner when turned.
            const double drop = 0.1 * (std::cos(turn) + std::sin(turn));
            const double x = 0.5 * (low + high) + 0.1 * (std::cos(turn) - std::sin(turn)), y = top + 0.015 + drop;
            const Pose &l = w.bodies[0].pose;
            w.object(0).pose = {l.x + std::cos(l.theta) * x - std::sin(l.theta) * y,
                                l.y + std::sin(l.theta) * x + std::cos(l.theta) * y, l.theta + turn};
        };
        {
            Fixture f(arm("{}"));
            assert_true(f.w.tool != 0);  // body 0 is the first link, not the effector
            onLink(f.w, f.ls->geometry->robot(), 0.0);
            assert_true(f.problem->reasoner().bodyTouch(f.w, 0, 0) == Reasoner::Touch::Allowed);
            assert_string_equal(f.why().c_str(), "");
            onLink(f.w, f.ls->geometry->robot(), 10.0 * M_PI / 180.0);
            assert_true(f.problem->reasoner().bodyTouch(f.w, 0, 0) == Reasoner::Touch::OutsideRegions);
            assert_string_equal(f.why().c_str(), "a robot link touches 'box' outside its active mRegions");
        }
        for (const char *off : {R"({"link_pushes": 0})", R"({"rule": "paper"})"})
        {
            Fixture f(arm(off));
            onLink(f.w, f.ls->geometry->robot(), 0.0);
            assert_string_equal(f.why().c_str(), "a robot link other than the end effector touches 'box'");
        }
        {
            Fixture f(arm("{}"), KPMP_MODE_PLAIN);  // plain has no touch rules
            onLink(f.w, f.ls->geometry->robot(), 0.0);
            assert_string_equal(f.why().c_str(), "");
        }
    }

    void test_directed_controls_stay_inside_their_cone(void **)
    {
        Fixture f(scene());
        const ReasoningSettings &rs = f.ls->knowledge.settings;
        f.robotAt(0.5, 0.5);  // free space; the goal is at (3, 3)
        const double toGoal = std::atan2(3.0 - 0.5, 3.0 - 0.5);
        int directed = 0;
        for (int k = 0; k < 200; ++k)
        {
            const double u[3] = {-M_PI + 2.0 * M_PI * k / 200.0, 1.0, 0.5 * rs.steerShare * k / 200.0};
            const StepDecision d = f.problem->decide(f.w, u);
            assert_true(d.directed);
            assert_int_equal(d.hold, rs.freeSpaceHold);  // held long in free space
            const double heading = std::atan2(d.actuation.force.y, d.actuation.force.x);
            assert_true(std::fabs(std::remainder(heading - toGoal, 2.0 * M_PI)) <= rs.steerCone + 1e-9);
            ++directed;
        }
        assert_int_equal(directed, 200);
        // In contact from the west region: along the push direction (east), within the cone.
        f.robotAt(1.595, 2.0);
        for (int k = 0; k < 50; ++k)
        {
            const double u[3] = {0.0, 0.5, rs.steerShare * k / 50.0};
            const StepDecision d = f.problem->decide(f.w, u);
            assert_int_equal(d.kappa.location, KPMP_LOCATION_CONTACT);
            assert_int_equal(d.hold, 1);  // short near objects
            const double heading = std::atan2(d.actuation.force.y, d.actuation.force.x);
            assert_true(std::fabs(heading) <= rs.steerCone + 1e-9);
        }
        // Above the share the control stays as sampled (uniform).
        const double u[3] = {2.0, 1.0, 0.99};
        const StepDecision d = f.problem->decide(f.w, u);
        assert_false(d.directed);
        assert_true(std::fabs(std::atan2(d.actuation.force.y, d.actuation.force.x) - 2.0) < 1e-12);
    }

    /// RRT-like planners ask for a control towards a target state: in kappa mode
    /// the target band of the undirected controls heads for it (the disc pushes
    /// along the heading to the target's position), the rest stay as sampled;
    /// the baselines keep OMPL's default sampler.
    void test_target_aimed_controls_head_for_the_target(void **)
    {
        Fixture f(scene());
        const ReasoningSettings &rs = f.ls->knowledge.settings;
        const auto &si = f.problem->si();
        const oc::DirectedControlSamplerPtr sampler = si->allocDirectedControlSampler();
        assert_non_null(dynamic_cast<TargetAimedControlSampler *>(sampler.get()));
        f.robotAt(0.5, 0.5);  // free space; the goal is at (3, 3), the target due north
        ompl::base::State *from = si->allocState(), *to = si->allocState();
        oc::Control *c = si->allocControl();
        WorldState target = f.w, end;
        target.bodies[0].pose = {0.5, 2.5, 0.0};
        f.problem->space().write(f.w, from);
        int aimed = 0;
        const int n = 400;
        for (int k = 0; k < n; ++k)
        {
            f.problem->space().write(target, to);
            const unsigned steps = sampler->sampleTo(c, from, to);
            const double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
            const bool inBand = u[2] >= rs.steerShare && u[2] < rs.steerShare + rs.targetShare * (1.0 - rs.steerShare);
            if (!inBand)
                continue;
            ++aimed;
            assert_true(u[0] == std::atan2(2.0, 0.0));  // due north, exactly
            assert_true(steps >= 1);
            f.problem->space().read(to, end);  // the control ran from `from`: the robot went north
            assert_true(end.bodies[0].pose.y >= 0.5 && std::fabs(end.bodies[0].pose.x - 0.5) < 1e-6);
        }
        // About target_share of the undirected share, (1 - 0.7) / 2 = 15 %, of the draws.
        assert_true(aimed > n / 10 && aimed < n / 5);
        si->freeState(from);
        si->freeState(to);
        si->freeControl(c);
        Fixture plain(scene(), KPMP_MODE_PLAIN);
        assert_null(dynamic_cast<TargetAimedControlSampler *>(plain.problem->si()->allocDirectedControlSampler().get()));
    }

    /// directed_samples k: each extension tries k controls towards its target and keeps the one
    /// that ends nearest (both modes; OMPL's own sampler for a baseline at k = 1). The kept control,
    /// run again from the tree state for the steps returned, reaches the end returned, bit for bit;
    /// and over the same targets the ends of k = 8 lie nearer than those of one control.
    void test_directed_samples_keep_the_nearest_of_k(void **)
    {
        for (const kpmp_mode mode : {KPMP_MODE_KAPPA, KPMP_MODE_PLAIN})
        {
            double meanDistance[2] = {0.0, 0.0};
            for (const unsigned k : {1u, 8u})
            {
                Fixture f(scene(), mode);
                f.problem->setDirectedSamples(k);
                const auto &si = f.problem->si();
                const oc::DirectedControlSamplerPtr sampler = si->allocDirectedControlSampler();
                if (k > 1 || mode == KPMP_MODE_KAPPA)
                    assert_non_null(dynamic_cast<TargetAimedControlSampler *>(sampler.get()));
                f.robotAt(0.5, 0.5);
                ompl::base::State *from = si->allocState(), *to = si->allocState(), *target = si->allocState(),
                                  *again = si->allocState();
                oc::Control *c = si->allocControl();
                f.problem->space().write(f.w, from);
                const int n = 100;
                for (int j = 0; j < n; ++j)
                {
                    WorldState t = f.w;
                    t.bodies[0].pose = {0.5 + 2.0 * std::cos(0.37 * j), 0.5 + 2.0 * std::sin(0.37 * j), 0.0};
                    f.problem->space().write(t, target);
                    si->copyState(to, target);
                    const unsigned steps = sampler->sampleTo(c, from, to);
                    meanDistance[k > 1] += si->distance(to, target) / n;
                    if (steps == 0)
                        continue;
                    si->propagate(from, c, steps, again);
                    assert_true(si->equalStates(again, to));
                }
                si->freeState(from);
                si->freeState(to);
                si->freeState(target);
                si->freeState(again);
                si->freeControl(c);
            }
            assert_true(meanDistance[1] < meanDistance[0]);
        }
    }

    /// KPIECE1, EST and PDST discretise the default projection: the tool's
    /// position and how far the objects have moved in all, so that a tree tells
    /// a world where something was pushed from the one where it was not.
    void test_default_projection_tells_pushed_worlds_apart(void **)
    {
        Fixture f(scene());
        const auto &si = f.problem->si();
        const ompl::base::ProjectionEvaluatorPtr projection = si->getStateSpace()->getDefaultProjection();
        assert_int_equal(projection->getDimension(), 3);
        assert_int_equal(projection->getCellSizes().size(), 3);
        ompl::base::State *a = si->allocState(), *b = si->allocState();
        f.robotAt(0.5, 0.5);
        f.problem->space().write(f.w, a);
        WorldState pushed = f.w;
        pushed.object(0).pose.x += 0.3;
        pushed.object(1).pose.y -= 0.4;
        f.problem->space().write(pushed, b);
        Eigen::VectorXd pa(3), pb(3);
        projection->project(a, pa);
        projection->project(b, pb);
        assert_true(pa(0) == 0.5 && pa(1) == 0.5 && pb(0) == 0.5 && pb(1) == 0.5);  // the tool, unmoved
        assert_true(pa(2) == 0.0);                                                 // nothing pushed yet
        assert_true(std::fabs(pb(2) - 0.7) < 1e-9);                                // 0.3 + 0.4 m
        si->freeState(a);
        si->freeState(b);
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
        cmocka_unit_test(test_chain_push_keeps_regions_and_sums_the_range),
        cmocka_unit_test(test_a_pinned_neighbour_switches_the_region_off),
        cmocka_unit_test(test_a_wall_ahead_leaves_room_to_push_until_it_is_met),
        cmocka_unit_test(test_an_object_in_its_place_is_let_go),
        cmocka_unit_test(test_an_object_left_with_no_region_is_a_load_warning),
        cmocka_unit_test(test_a_corner_touch_counts_for_no_region),
        cmocka_unit_test(test_a_stable_corner_push_is_admitted),
        cmocka_unit_test(test_a_wedged_box_is_pushed_at_its_corner),
        cmocka_unit_test(test_a_corner_touch_counts_for_no_region_with_any_tool),
        cmocka_unit_test(test_no_graze_outside_the_regions_is_accepted_part_way),
        cmocka_unit_test(test_target_aimed_controls_head_for_the_target),
        cmocka_unit_test(test_directed_samples_keep_the_nearest_of_k),
        cmocka_unit_test(test_default_projection_tells_pushed_worlds_apart),
        cmocka_unit_test(test_a_constrained_object_stays_on_its_axis),
        cmocka_unit_test(test_plain_range_counts_only_pushable_objects),
        cmocka_unit_test(test_a_fixed_touch_part_way_makes_the_step_invalid),
        cmocka_unit_test(test_an_arm_link_pushes_by_the_tool_s_rules),
        cmocka_unit_test(test_directed_controls_stay_inside_their_cone),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
