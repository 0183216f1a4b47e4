// Off-centre impacts, at random: rods, boxes, a hexagon and a circle around
// a disc, a car and an arm (clutter_fixtures.hpp), pushed with the whole range of either mode. Each
// propagation is simulated twice from the same state, with culling and in a
// full world (every body), and must end the same, bit for bit (also with the
// objects already moving, thrown at random); and the reach
// bound must never leave out a body the step then meets (such a step would be
// simulated again in full: correct, but the bound would not be conservative).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "loading/loaded_scene.hpp"
#include "paths/replay.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"
#include "world/physics_world.hpp"
#include "world/reach.hpp"

#include "clutter_fixtures.hpp"
#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    /// A disc robot's scene entry, starting at (x, y), for the hand-built scenes below.
    std::string discAt(double x, double y)
    {
        return R"("robot": {"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12], "max_force": 40,
            "max_speed": 4, "start": [)" +
               std::to_string(x) + ", " + std::to_string(y) + "]}";
    }

    struct Counts
    {
        std::size_t cases = 0, differing = 0, misses = 0, leftOut = 0, objectsMoved = 0;
        std::size_t likelyMisses = 0;   ///< steps the robot's likely travel culled too much of (simulated again)
        std::size_t likelyLeftOut = 0;  ///< bodies the likely travel left out
        std::size_t miscounted = 0;  ///< steps whose count of Box2D steps or simulated bodies is wrong
        /// Steps that, told which objects of the start the rest index does not hold, end otherwise
        /// than a step told nothing, or leave out of their list of changed objects one that changed.
        std::size_t misreported = 0;
    };

    /// Random walks of random controls from random tool placements around the objects.
    void walk(const std::string &json, kpmp_mode mode, Vec2 centre, double spread, std::size_t cases, Counts &c,
              double throwSpeed = 0.0)
    {
        std::string full = json;
        full.insert(full.find("\"workspace\""), "\"physics\": {\"culling\": \"off\"}, ");
        const auto ls = loadScene(json, ".");
        const auto lf = loadScene(full, ".");
        Problem culled(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1);
        Problem whole(lf->scene, *lf->geometry, *lf->reasoner, mode, 1, 10, 1);
        const auto *checker = static_cast<const PhysicsValidityChecker *>(whole.si()->getStateValidityChecker().get());
        const RobotModel &robot = ls->geometry->robot();
        const ompl::base::RealVectorBounds bounds = robot.controlBounds();
        const unsigned dims = culled.controlDimension();
        std::uint64_t lcg = 0x9E3779B97F4A7C15ull ^ (mode * 977u) ^ json.size();
        const auto next = [&lcg] {
            lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(lcg >> 11) / 9007199254740992.0;
        };
        const double dt = ls->scene.physics.timeStep;
        const int boxSteps = ls->scene.physics.stepsPerPropagation;
        WorldState w, a, b;
        int left = 0;
        const std::size_t missesBefore = culled.cullingMisses(), likelyBefore = culled.likelyMisses();
        for (std::size_t k = 0; k < cases;)
        {
            if (left == 0)
            {
                // A fresh placement: the tool anywhere near the objects, heading anywhere, at a random speed.
                culled.startState(w);
                robot.placeTool(w, {centre.x + spread * (2 * next() - 1), centre.y + spread * (2 * next() - 1)},
                                2 * M_PI * next());
                if (robot.rotates() || w.robotBodies == 1)
                {
                    const double v = 3.0 * next(), h = 2 * M_PI * next();
                    w.bodies[w.tool].vx = v * std::cos(h);
                    w.bodies[w.tool].vy = v * std::sin(h);
                }
                // Objects thrown (throwSpeed above 0): each moving and spinning at random.
                for (std::size_t i = 0; i < w.objectCount() && throwSpeed > 0.0; ++i)
                {
                    const double v = throwSpeed * next(), h = 2 * M_PI * next();
                    w.object(i).vx = v * std::cos(h);
                    w.object(i).vy = v * std::sin(h);
                    w.object(i).w = throwSpeed * (2 * next() - 1);
                }
                culled.space().settle(w);
                if (!checker->forbiddenTouch(w).empty() || !checker->whyInvalid(w).empty())
                    continue;
                left = 20;
            }
            double u[kMaxControlDimension];
            for (unsigned d = 0; d < dims; ++d)
                u[d] = d < bounds.low.size() ? bounds.low[d] + (bounds.high[d] - bounds.low[d]) * next() : next();
            const StepDecision decision = culled.decide(w, u);
            SimulatedBodies sim;
            bodiesInReach(ls->scene, *ls->geometry, w, dt * boxSteps * decision.hold, decision.actuation, sim);
            c.leftOut += sim.culled;
            {
                // The likely travel leaves out at least what the bound does.
                SimulatedBodies likely;
                bodiesInReach(ls->scene, *ls->geometry, w, dt * boxSteps * decision.hold, decision.actuation, likely,
                              {}, Reach::Likely);
                c.likelyLeftOut += likely.culled;
                for (std::size_t i = 0; i < sim.objects.size(); ++i)
                    c.misreported += likely.objects[i] > sim.objects[i];
            }
            StepExtras counting;
            counting.count = true;
            const std::size_t missesNow = culled.cullingMisses();
            const StepOutcome oc = step(culled, w, u, boxSteps, a, counting);
            const StepOutcome of = step(whole, w, u, boxSteps, b, counting);
            // Told what the search knows (the objects off the rest index, as the propagator's read
            // finds them), the step ends the same, and names every object it changed.
            {
                std::vector<std::size_t> offRest, offScene, changed;
                objectsOffRest(ls->geometry->rest(), w, offRest);
                objectsOffScene(ls->geometry->rest(), w, offScene);
                // The bound told both lists leaves out what it leaves out looking at every object.
                SimulatedBodies toldSim;
                bodiesInReach(ls->scene, *ls->geometry, w, dt * boxSteps * decision.hold, decision.actuation, toldSim,
                              {&offRest, &offScene});
                c.misreported += toldSim.objects != sim.objects || toldSim.fixed != sim.fixed ||
                                 toldSim.simulatedList != sim.simulatedList;
                StepExtras told;
                told.offRest = &offRest;
                told.offScene = &offScene;
                told.changed = &changed;
                WorldState t;
                step(culled, w, u, boxSteps, t, told);
                bool wrong = t.bodies.size() != a.bodies.size() ||
                             std::memcmp(t.bodies.data(), a.bodies.data(), a.bodies.size() * sizeof(BodyState)) != 0;
                for (std::size_t i = 0; i < ls->scene.movable.size() && !wrong; ++i)
                    wrong = std::find(changed.begin(), changed.end(), i) == changed.end() &&
                            std::memcmp(&t.object(i), &w.object(i), sizeof(BodyState)) != 0;
                // Told that its end holds the start already (the propagator's), the step writes
                // what it changed over it, and ends the same, naming the same objects.
                std::vector<std::size_t> overChanged;
                WorldState over = w;
                told.changed = &overChanged;
                told.toHoldsFrom = true;
                step(culled, w, u, boxSteps, over, told);
                wrong = wrong || overChanged != changed ||
                        std::memcmp(over.bodies.data(), a.bodies.data(), a.bodies.size() * sizeof(BodyState)) != 0;
                c.misreported += wrong;
            }
            // The full world simulates every body for every step it took: all of them unless it
            // stopped at a broken rule; the culled one as many steps, on fewer bodies, unless it
            // met a body it left out and ran again in full.
            const long bodies = static_cast<long>(w.robotBodies + ls->scene.movable.size());
            const int held = boxSteps * decision.hold;
            c.miscounted += of.forbiddenOnTheWay ? !(of.boxSteps >= 1 && of.boxSteps <= held) : of.boxSteps != held;
            c.miscounted += of.bodySteps != of.boxSteps * bodies;
            if (culled.cullingMisses() == missesNow)
                c.miscounted += oc.boxSteps != of.boxSteps || oc.bodySteps > of.bodySteps;
            ++k;
            ++c.cases;
            c.differing += stateDeviation(a, b) != 0.0 || oc.forbiddenOnTheWay != of.forbiddenOnTheWay;
            for (std::size_t i = 0; i < ls->scene.movable.size(); ++i)
                c.objectsMoved += b.object(i).vx != 0.0 || b.object(i).vy != 0.0 || b.object(i).w != 0.0;
            --left;
            w = b;
            if (of.forbiddenOnTheWay || !checker->whyInvalid(w).empty())
                left = 0;
        }
        c.misses += culled.cullingMisses() - missesBefore;
        c.likelyMisses += culled.likelyMisses() - likelyBefore;
    }

    /// Prints the walks' counts, and asserts that culled and full worlds agreed bit for bit,
    /// that each counted the Box2D steps and bodies it simulated, and that, told what the search
    /// knows, each named what it changed.
    void reportAgreement(const Counts &c)
    {
        print_message("%zu propagations, %zu bodies left out (%zu by the likely travel), %zu object motions, %zu bound "
                      "misses, %zu likely misses\n",
                      c.cases, c.leftOut, c.likelyLeftOut, c.objectsMoved, c.misses, c.likelyMisses);
        assert_int_equal(c.differing, 0);
        assert_int_equal(c.miscounted, 0);
        assert_int_equal(c.misreported, 0);
    }

    void test_random_off_centre_impacts_culled_as_in_full(void **)
    {
        using namespace clutter;
        Counts c;
        for (kpmp_mode mode : {KPMP_MODE_PLAIN, KPMP_MODE_KAPPA})
        {
            walk(scene("impacts", kDisc, kRoom, 6, 4), mode, {6, 4}, 1.3, 1700, c);
            walk(scene("impacts", kCar, kRoom, 6, 4), mode, {6, 4}, 1.5, 1700, c);
            walk(scene("impacts", kArm, kArmRoom, 0.1, 1.1), mode, {0.2, 0.9}, 0.6, 1700, c);
        }
        reportAgreement(c);
        assert_true(c.cases >= 10000);
        assert_int_equal(c.misses, 0);     // and the bound never left out what a step met
        assert_true(c.objectsMoved > 1000);  // the walks pushed things
        assert_true(c.leftOut > 5000);       // and the bound left things out
        assert_true(c.likelyLeftOut > c.leftOut);  // the car's likely travel more (20,638 against 17,467 measured)
    }
    /// Objects already moving (a live state's, or one a previous step left coasting): the same
    /// walks with every object thrown at up to 1, 3 or 6 m/s and spun. Their own speed widens
    /// their reach, and the step must still equal the full world's.
    void test_thrown_objects_culled_as_in_full(void **)
    {
        using namespace clutter;
        Counts c;
        for (double speed : {1.0, 3.0, 6.0})
            for (kpmp_mode mode : {KPMP_MODE_PLAIN, KPMP_MODE_KAPPA})
            {
                walk(scene("thrown", kDisc, kRoom, 6, 4), mode, {6, 4}, 1.0, 500, c, speed);
                walk(scene("thrown", kCar, kRoom, 6, 4), mode, {6, 4}, 1.0, 500, c, speed);
                walk(scene("thrown", kArm, kArmRoom, 0.1, 1.1), mode, {0.2, 0.9}, 0.6, 500, c, speed);
            }
        reportAgreement(c);
        assert_int_equal(c.misses, 0);
        assert_true(c.objectsMoved > 9000);  // the objects moved
        assert_true(c.leftOut > 1000);       // and culling still left some out
    }
    /// A crowd of 432 objects (72 groups of the six above, 2.6 m apart): culling leaves out
    /// hundreds of bodies a propagation, and what it simulates must still be the world of every
    /// body's, bit for bit, whatever the crowd's broad-phase tree would have made of it.
    void test_a_crowd_culled_as_in_full(void **)
    {
        using namespace clutter;
        std::string room;
        const std::string objects = crowd(9, 8, room);
        Counts c;
        for (const std::string *robot : {&kDisc, &kCar})
        {
            const std::string json = R"({"format": "kpmp-scene", "version": 1, "name": "crowd", "workspace": )" + room +
                                     R"(, "robot": )" + *robot + R"(, "movable": )" + objects +
                                     R"(, "goal": {"position": [1, 1], "tolerance": 0.2}})";
            for (kpmp_mode mode : {KPMP_MODE_PLAIN, KPMP_MODE_KAPPA})
                walk(json, mode, {12.4, 11.1}, 10.5, 500, c);
        }
        reportAgreement(c);
        assert_true(c.leftOut > 380 * c.cases);  // most of the crowd is left out of every step (397 measured)
        assert_true(c.objectsMoved > 200);       // and the walks pushed things
    }
    /// The case the bound once missed: a disc drives into a 1.2 m rod off its
    /// centre, the rod spins, and its end sweeps faster than the disc towards a
    /// small box beside it. From a sweep of gaps, offsets, speeds and efforts
    /// the bound never leaves out the box when the step reaches it, and does
    /// leave it out from far enough.
    void test_a_spinning_rod_stays_within_the_bound(void **)
    {
        std::size_t misses = 0, moved = 0, leftOut = 0;
        for (kpmp_mode mode : {KPMP_MODE_PLAIN, KPMP_MODE_KAPPA})
            for (double gap = 0.03; gap < 0.8; gap += 0.02)
            {
                const std::string json =
                    R"({"format": "kpmp-scene", "version": 1, "name": "rod", "workspace": {"min": [0, 0], "max": [12, 8]}, )" +
                    discAt(1, 1) + R"(, "movable": [
                    {"name": "rod", "shape": {"type": "box", "width": 1.2, "depth": 0.1}, "pose": [6, 4, 0], "mass": 0.6,
                     "ground_friction": 0.5, "class": "free"},
                    {"name": "box", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, "pose": [6.5, )" +
                    std::to_string(4.15 + gap) + R"(, 0], "mass": 0.3, "ground_friction": 0.5, "class": "free"}],
                    "goal": {"position": [10, 1], "tolerance": 0.2}})";
                const auto ls = loadScene(json, ".");
                Problem p(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1);
                for (double off : {0.2, 0.3, 0.4, 0.5})
                for (double approach : {0.005, 0.1, 0.25})
                    for (double speed : {0.5, 1.5, 3.0})
                        for (double effort : {0.3, 1.0})
                        {
                            WorldState w, to;
                            p.startState(w);
                            w.bodies[0].pose = {6.0 + off, 4.0 - 0.05 - 0.2 - approach, 0.0};
                            w.bodies[0].vy = speed;
                            p.space().settle(w);
                            const double u[3] = {0.5 * M_PI, effort, 0.99};  // north, undirected
                            const std::size_t before = p.cullingMisses();
                            const StepDecision d = p.decide(w, u);
                            SimulatedBodies sim;
                            bodiesInReach(ls->scene, *ls->geometry, w,
                                          ls->scene.physics.timeStep * ls->scene.physics.stepsPerPropagation * d.hold,
                                          d.actuation, sim);
                            step(p, w, u, ls->scene.physics.stepsPerPropagation, to);
                            misses += p.cullingMisses() - before;
                            moved += to.object(1).vx != 0.0 || to.object(1).vy != 0.0;
                            leftOut += !sim.objects[1];
                        }
            }
        print_message("%zu steps moved the box, %zu left it out, %zu misses\n", moved, leftOut, misses);
        assert_int_equal(misses, 0);
        assert_true(moved > 50);
        assert_true(leftOut > 50);
    }

    /// Resting boxes corner to corner: a box and a neighbour (movable or fixed, either turned a
    /// little) whose corners stand 0 to 30 mm apart along the diagonal, where Box2D's polygon
    /// manifold presses them apart though their skins barely meet, and a disc somewhere within
    /// two metres, driven at random. Each propagation from the scene's settled start is
    /// simulated culled and in a full world: the two agree bit for bit (pose, heading and
    /// velocities).
    void test_resting_corners_culled_as_in_full(void **)
    {
        std::uint64_t lcg = 0x5851F42D4C957F2Dull;
        const auto next = [&lcg] {
            lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(lcg >> 11) / 9007199254740992.0;
        };
        std::size_t cases = 0, differing = 0, leftOut = 0, pressedMoved = 0;
        double worst = 0.0;
        for (int scene = 0; cases < 10000; ++scene)
        {
            // Box A at (6, 4); B beyond A's north-east corner, its own south-west corner
            // `gap` away along the diagonal (cores), each turned up to 0.1 rad.
            const double half = 0.15, gap = 0.03 * next(), ta = 0.2 * next() - 0.1, tb = 0.2 * next() - 0.1;
            const double ca = std::cos(ta), sa = std::sin(ta), cb = std::cos(tb), sb = std::sin(tb);
            const double cornerAx = 6.0 + half * (ca - sa), cornerAy = 4.0 + half * (sa + ca);
            const double bx = cornerAx + gap / std::sqrt(2.0) + half * (cb - sb);
            const double by = cornerAy + gap / std::sqrt(2.0) + half * (sb + cb);
            const bool fixedB = scene % 3 == 2;
            const std::string a = R"({"name": "a", "shape": {"type": "box", "width": 0.3, "depth": 0.3}, "pose": [6, 4, )" +
                                  std::to_string(ta) + R"(], "mass": 0.5, "ground_friction": 0.5, "class": "free"})";
            const std::string b = R"({"name": "b", "shape": {"type": "box", "width": 0.3, "depth": 0.3}, "pose": [)" +
                                  std::to_string(bx) + ", " + std::to_string(by) + ", " + std::to_string(tb) + "]" +
                                  (fixedB ? "}" : R"(, "mass": 0.5, "ground_friction": 0.5, "class": "free"})");
            const double rx = 6.0 + 4.0 * next() - 2.0, ry = 4.0 + 4.0 * next() - 2.0;
            if (std::hypot(rx - 6.0, ry - 4.0) < 0.45 || std::hypot(rx - bx, ry - by) < 0.45)
                continue;
            const std::string json =
                R"({"format": "kpmp-scene", "version": 1, "name": "corners", "workspace": {"min": [0, 0], "max": [12, 8]}, )" +
                discAt(rx, ry) + ", " +
                (fixedB ? R"("fixed": [)" + b + R"(], "movable": [)" + a + "]"
                        : R"("movable": [)" + a + ", " + b + "]") +
                R"(, "goal": {"position": [10, 1], "tolerance": 0.2}})";
            std::string full = json;
            full.insert(full.find("\"workspace\""), "\"physics\": {\"culling\": \"off\"}, ");
            const auto ls = loadScene(json, ".");
            const auto lf = loadScene(full, ".");
            const kpmp_mode mode = scene % 2 ? KPMP_MODE_KAPPA : KPMP_MODE_PLAIN;
            Problem culled(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1);
            Problem whole(lf->scene, *lf->geometry, *lf->reasoner, mode, 1, 10, 1);
            const int boxSteps = ls->scene.physics.stepsPerPropagation;
            WorldState w, x, y;
            culled.startState(w);
            for (int k = 0; k < 20; ++k, ++cases)
            {
                const double u[3] = {2 * M_PI * next() - M_PI, next(), 0.99};  // undirected
                const StepDecision d = culled.decide(w, u);
                SimulatedBodies sim;
                bodiesInReach(ls->scene, *ls->geometry, w, ls->scene.physics.timeStep * boxSteps * d.hold,
                              d.actuation, sim);
                leftOut += sim.culled;
                step(culled, w, u, boxSteps, x);
                step(whole, w, u, boxSteps, y);
                const double dev = stateDeviation(x, y);
                worst = std::max(worst, dev);
                differing += dev > 1e-9;
                for (std::size_t i = 0; i < w.objectCount(); ++i)
                    pressedMoved += y.object(i).pose.x != w.object(i).pose.x && std::hypot(rx - 6.0, ry - 4.0) > 1.5;
            }
        }
        print_message("%zu propagations, %zu bodies left out, %zu moves of a resting box, worst difference %g\n",
                      cases, leftOut, pressedMoved, worst);
        assert_int_equal(differing, 0);
        assert_true(leftOut > 3000);  // culling did leave bodies out
    }
    /// A step that meets a body the set left out says so (and is then simulated again): a disc
    /// driven into a box it is told to leave out, and the same step with the box.
    void test_a_step_that_meets_a_body_left_out_says_so(void **)
    {
        const std::string json =
            R"({"format": "kpmp-scene", "version": 1, "name": "miss", "workspace": {"min": [0, 0], "max": [6, 4]}, )" +
            discAt(1, 2) + R"(, "movable": [
            {"name": "box", "shape": {"type": "box", "width": 0.3, "depth": 0.3}, "pose": [1.45, 2, 0], "mass": 0.5,
             "ground_friction": 0.5, "class": "free"},
            {"name": "far", "shape": {"type": "box", "width": 0.3, "depth": 0.3}, "pose": [5, 3, 0], "mass": 0.5,
             "ground_friction": 0.5, "class": "free"}],
            "goal": {"position": [5, 1], "tolerance": 0.2}})";
        const auto ls = loadScene(json, ".");
        Problem p(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_PLAIN, 1, 10, 1);
        WorldState w;
        p.startState(w);
        w.bodies[0].vx = 2.0;  // east, into the box
        const double u[3] = {0.0, 1.0, 0.99};
        const StepDecision d = p.decide(w, u);
        const int steps = ls->scene.physics.stepsPerPropagation;
        SimulatedBodies sim;
        bodiesInReach(ls->scene, *ls->geometry, w, ls->scene.physics.timeStep * steps, d.actuation, sim);
        assert_true(sim.objects[0] && !sim.objects[1]);  // the box in, the far one out
        {
            PhysicsWorld world(ls->scene, *ls->geometry, w, &sim);
            assert_int_equal(static_cast<int>(world.run(d.actuation, steps)), static_cast<int>(RunEnd::Completed));
        }
        sim.objects.set(0, 0);  // told to leave the box out
        sim.simulatedList.clear();
        sim.mayBeOffRest.clear();
        {
            PhysicsWorld world(ls->scene, *ls->geometry, w, &sim);
            assert_int_equal(static_cast<int>(world.run(d.actuation, steps)), static_cast<int>(RunEnd::ReachedCulled));
            assert_true(world.stepsRun() < steps);  // it stops at the step that met the box
        }
    }
    /// Objects at rest, touching nothing or only each other, sleep after the first Box2D step
    /// (physics.culling on) and wake when a contact starts touching: a disc driven into a row of
    /// three boxes, 5 cm apart (each wakes the next as it reaches it) or resting skin to skin (17
    /// mm between the cores, within the skins' 20 but not pressed: woken together), from a sweep
    /// of speeds and offsets, ends as in a world with every body awake (culling off), bit for
    /// bit; and the sleepers did get pushed.
    void test_resting_objects_sleep_as_if_awake(void **)
    {
        std::size_t runs = 0, slept = 0, lastMoved = 0, touchingRows = 0;
        for (double spacing : {0.35, 0.317})
        for (double speed : {0.5, 1.0, 2.0, 3.5})
            for (double offset : {-0.12, 0.0, 0.07, 0.14})
            {
                std::string json =
                    R"({"format": "kpmp-scene", "version": 1, "name": "row", "workspace": {"min": [0, 0], "max": [6, 4]}, )" +
                    discAt(1, 2 + offset) + R"(, "movable": [)";
                for (int k = 0; k < 3; ++k)
                    json += std::string(k ? ", " : "") + R"({"name": "box_)" + std::to_string(k) +
                            R"(", "shape": {"type": "box", "width": 0.3, "depth": 0.3}, "pose": [)" +
                            std::to_string(1.6 + spacing * k) + R"(, 2, 0.1], "mass": 0.5, "ground_friction": 0.5, "class": "free"})";
                json += R"(], "goal": {"position": [5, 1], "tolerance": 0.2}})";
                std::string awake = json;
                awake.insert(awake.find("\"workspace\""), "\"physics\": {\"culling\": \"off\"}, ");
                const auto ls = loadScene(json, ".");
                const auto la = loadScene(awake, ".");
                Problem p(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_PLAIN, 1, 10, 1);
                WorldState w, asleep, reference;
                p.startState(w);
                w.bodies[0].vx = speed;  // east, into the row
                const double u[3] = {0.0, 0.6, 0.99};
                const Actuation a = p.decide(w, u).actuation;
                {
                    PhysicsWorld world(ls->scene, *ls->geometry, w);
                    world.run(a, 1);
                    // Skin to skin, the boxes' contacts touch from the first step on.
                    bool touching = false;
                    for (const b2ContactEdge *e = world.bodies()[1]->GetContactList(); e; e = e->next)
                        touching = touching || (e->other == world.bodies()[2] && e->contact->IsTouching());
                    assert_true(touching == (spacing < 0.34));
                    touchingRows += touching;
                    world.run(a, 79);
                    world.read(asleep);
                    slept += world.objectsPutToSleep();
                }
                {
                    PhysicsWorld world(la->scene, *la->geometry, w);
                    world.run(a, 80);
                    world.read(reference);
                    assert_int_equal(world.objectsPutToSleep(), 0);  // culling off: every body awake
                }
                assert_int_equal(asleep.bodies.size(), reference.bodies.size());
                assert_memory_equal(asleep.bodies.data(), reference.bodies.data(), asleep.bodies.size() * sizeof(BodyState));
                lastMoved += asleep.object(2).pose.x != w.object(2).pose.x;
                ++runs;
            }
        print_message("%zu runs (%zu skin to skin), %zu objects put to sleep, the last box pushed in %zu\n", runs,
                      touchingRows, slept, lastMoved);
        assert_int_equal(slept, 3 * runs);  // all three boxes slept at first
        assert_true(lastMoved > runs / 2);  // and the row woke box by box
    }
    /// A scene's objects at rest are put on Box2D's float grid at load (where a body at rest is read
    /// back after steps: a heading of π wraps to −π and rounds once more), so the first step leaves
    /// none "a little off" its scene pose; a moving object keeps the file's pose.
    void test_a_start_at_rest_is_on_box2d_s_floats(void **)
    {
        for (const char *velocity : {"", R"(, "velocity": [0.2, 0.0, 0.0])"})
        {
            const std::string box = R"({"name": "box", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, )"
                                    R"("pose": [2.300000123, 1.700000123, 0.1])" + std::string(velocity) +
                                    R"(, "mass": 0.5, "ground_friction": 0.5, "class": "free"})";
            const std::string turned = R"({"name": "turned", "shape": {"type": "box", "width": 0.3, "depth": 0.2}, )"
                                       R"("pose": [3.300000123, 1.700000123, 3.141592653589793], "mass": 0.5, )"
                                       R"("ground_friction": 0.5, "class": "free"})";
            const std::string json =
                R"({"format": "kpmp-scene", "version": 1, "name": "grid", "workspace": {"min": [0, 0], "max": [6, 4]}, )" +
                discAt(1, 2) + R"(, "movable": [)" + box + ", " + turned +
                R"(], "goal": {"position": [5, 1], "tolerance": 0.2}})";
            const auto ls = loadScene(json, ".");
            const bool moving = *velocity != '\0';
            BodyState file;
            file.pose = {2.300000123, 1.700000123, 0.1};
            const Pose grid = outOfReach(file, ls->geometry->movableCentre(0)).pose;
            assert_memory_equal(&ls->scene.movable[0].pose, moving ? &file.pose : &grid, sizeof(Pose));
            // The turned box: read back where it stands, and within rounding of the file's heading.
            BodyState at;
            at.pose = ls->scene.movable[1].pose;
            const Pose back = outOfReach(at, ls->geometry->movableCentre(1)).pose;
            assert_memory_equal(&back, &at.pose, sizeof(Pose));
            assert_true(std::fabs(std::remainder(at.pose.theta - M_PI, 2.0 * M_PI)) < 1e-6);
            assert_int_equal(ls->geometry->rest().roundedAtRest().size(), moving ? 1 : 0);
        }
    }
    /// A step told that its end holds the start already (the propagator's) writes over it only
    /// what may differ, and ends as a step into a fresh state: bodies left out that Box2D's float
    /// rounding moves are written too, whether at their scene poses (a moving start's objects keep
    /// the file's poses, between floats: here stopped there) or off them (moved at rest to poses
    /// between floats).
    void test_a_step_over_its_start_writes_what_it_changed(void **)
    {
        std::string json =
            R"({"format": "kpmp-scene", "version": 1, "name": "over", "workspace": {"min": [0, 0], "max": [6, 4]}, )" +
            discAt(1, 2) + R"(, "movable": [)";
        for (int k = 0; k < 13; ++k)
        {
            const double x = k == 0 ? 1.6 : 2.5 + 0.45 * (k % 6), y = k == 0 ? 2.0 : 0.7 + 0.9 * (k / 6);
            char pose[96];
            std::snprintf(pose, sizeof pose, "%.12f, %.12f, 0.1]%s", x + 1.23e-7, y,
                          k >= 7 ? R"(, "velocity": [0.0, 0.0, 0.01])" : "");  // off the float grid
            json += std::string(k ? ", " : "") + R"({"name": "box_)" + std::to_string(k) +
                    R"(", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, "pose": [)" + pose +
                    R"(, "mass": 0.5, "ground_friction": 0.5, "class": "free"})";
        }
        json += R"(], "goal": {"position": [5, 1], "tolerance": 0.2}})";
        const auto ls = loadScene(json, ".");
        assert_int_equal(ls->geometry->rest().roundedAtRest().size(), 6);  // the moving ones
        Problem p(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_PLAIN, 1, 10, 1);
        const int boxSteps = ls->scene.physics.stepsPerPropagation;
        std::size_t cases = 0, atPoseWritten = 0, offPoseWritten = 0;
        for (int moved = 0; moved < 2; ++moved)
            for (double speed : {0.0, 1.0, 2.5})
                for (double turn : {-0.6, 0.0, 0.6})
                {
                    WorldState w;
                    p.startState(w);
                    w.bodies[0].vx = speed;
                    for (std::size_t i = 7; i < w.objectCount(); ++i)
                    {
                        w.object(i).w = 0.0;  // stopped at its scene pose
                        if (moved)
                            w.object(i).pose.x += 0.00123456789;  // at rest off its scene pose, between floats
                    }
                    std::vector<std::size_t> offRest, offScene, changed, overChanged;
                    objectsOffRest(ls->geometry->rest(), w, offRest);
                    objectsOffScene(ls->geometry->rest(), w, offScene);
                    const double u[3] = {0.5 + 0.5 * turn, 0.5, 0.99};
                    StepExtras told;
                    told.offRest = &offRest;
                    told.offScene = &offScene;
                    told.changed = &changed;
                    WorldState fresh, over = w;
                    step(p, w, u, boxSteps, fresh, told);
                    told.changed = &overChanged;
                    told.toHoldsFrom = true;
                    step(p, w, u, boxSteps, over, told);
                    assert_true(overChanged == changed);
                    assert_int_equal(over.bodies.size(), fresh.bodies.size());
                    assert_memory_equal(over.bodies.data(), fresh.bodies.data(), fresh.bodies.size() * sizeof(BodyState));
                    for (std::size_t i : changed)
                        if (i >= 7 && std::memcmp(&fresh.object(i), &w.object(i), sizeof(BodyState)) != 0 &&
                            fresh.object(i).vx == 0.0)
                            (moved ? offPoseWritten : atPoseWritten) += 1;
                    ++cases;
                }
        print_message("%zu steps; left-out boxes moved by rounding: %zu at their scene poses, %zu off them\n", cases,
                      atPoseWritten, offPoseWritten);
        assert_true(atPoseWritten > 0 && offPoseWritten > 0);
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_random_off_centre_impacts_culled_as_in_full),
        cmocka_unit_test(test_thrown_objects_culled_as_in_full),
        cmocka_unit_test(test_a_crowd_culled_as_in_full),
        cmocka_unit_test(test_a_spinning_rod_stays_within_the_bound),
        cmocka_unit_test(test_resting_corners_culled_as_in_full),
        cmocka_unit_test(test_a_step_that_meets_a_body_left_out_says_so),
        cmocka_unit_test(test_resting_objects_sleep_as_if_awake),
        cmocka_unit_test(test_a_start_at_rest_is_on_box2d_s_floats),
        cmocka_unit_test(test_a_step_over_its_start_writes_what_it_changed),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
