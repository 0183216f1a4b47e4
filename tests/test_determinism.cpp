// The propagator is a pure function of (state, control, duration): the same
// inputs give bit-identical results whatever was propagated before, even in
// contact, where a world restored in place would not be reproducible.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "robot/robot_kind.hpp"
#include "world/reach.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

namespace oc = ompl::control;
using namespace kpmp;

namespace
{
    std::vector<double> coordinates(const Problem &p, const ompl::base::State *s)
    {
        std::vector<double> v;
        p.si()->getStateSpace()->copyToReals(v, s);
        return v;
    }

    void setControl(oc::Control *c, double direction, double magnitude)
    {
        double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
        u[0] = direction;  // the disc robot: direction, then normalised magnitude
        u[1] = magnitude;
    }

    void run(kpmp_mode mode)
    {
        const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1);
        const auto &si = problem.si();
        const double dt = si->getPropagationStepSize();

        // The robot pressed against the blue cube in its gap: contacts from the first step.
        WorldState w;
        problem.startState(w);
        w.bodies[0].pose.x = 5.0 - 0.3 - 0.2;
        w.bodies[0].pose.y = 2.0;
        w.bodies[0].vx = 0.5;
        ompl::base::State *start = si->allocState(), *a = si->allocState(), *b = si->allocState(),
                          *scratch = si->allocState();
        problem.space().write(w, start);
        oc::Control *push = si->allocControl(), *other = si->allocControl();
        setControl(push, 0.0, 0.8);

        si->getStatePropagator()->propagate(start, push, dt, a);
        // Unrelated work in between: other states, other controls, many steps.
        si->copyState(scratch, start);
        for (int k = 0; k < 50; ++k)
        {
            setControl(other, 0.3 * k - 3.0, (k % 7) / 6.0);
            si->getStatePropagator()->propagate(scratch, other, dt, scratch);
        }
        si->getStatePropagator()->propagate(start, push, dt, b);

        const std::vector<double> va = coordinates(problem, a), vb = coordinates(problem, b);
        assert_int_equal(va.size(), vb.size());
        assert_memory_equal(va.data(), vb.data(), va.size() * sizeof(double));
        // It did push: the cube moved.
        WorldState after;
        problem.space().read(a, after);
        assert_true(after.object(0).pose.x > 5.0);

        // A second problem (fresh space information) agrees too: that is what a replay relies on.
        Problem again(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 99);
        ompl::base::State *s2 = again.si()->allocState(), *c2 = again.si()->allocState();
        again.space().write(w, s2);
        again.si()->getStatePropagator()->propagate(s2, push, dt, c2);
        const std::vector<double> vc = coordinates(again, c2);
        assert_memory_equal(va.data(), vc.data(), va.size() * sizeof(double));

        again.si()->freeState(s2);
        again.si()->freeState(c2);
        for (ompl::base::State *s : {start, a, b, scratch})
            si->freeState(s);
        si->freeControl(push);
        si->freeControl(other);
    }

    std::string readText(const std::string &path)
    {
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    double deviation(const WorldState &a, const WorldState &b)
    {
        double worst = 0.0;
        for (std::size_t i = 0; i < a.bodies.size(); ++i)
            worst = std::max({worst, std::fabs(a.bodies[i].pose.x - b.bodies[i].pose.x),
                              std::fabs(a.bodies[i].pose.y - b.bodies[i].pose.y),
                              std::fabs(std::remainder(a.bodies[i].pose.theta - b.bodies[i].pose.theta, 2 * M_PI)),
                              std::fabs(a.bodies[i].vx - b.bodies[i].vx), std::fabs(a.bodies[i].vy - b.bodies[i].vy),
                              std::fabs(a.bodies[i].w - b.bodies[i].w)});
        return worst;
    }

    /// The same scene JSON with culling switched off (every body built).
    std::string withoutCulling(std::string json)
    {
        json.insert(json.find("\"workspace\""), "\"physics\": {\"culling\": \"off\"}, ");
        return json;
    }

    /// A value as Box2D holds it (float): a pose given in double comes back rounded.
    double asBox2D(double v)
    {
        return static_cast<double>(static_cast<float>(v));
    }

    /// Culling is exact: along a random walk of pushes through a box-strewn
    /// corridor, every body a step leaves out ends that step, in the full world,
    /// exactly where it was and at rest: it could not have been touched; and
    /// every step with culling ends where the same step without it does, bit for
    /// bit, in both modes (the bodies left out stand in the world as sensors, so
    /// Box2D pairs and solves the simulated ones in the full world's order).
    void cullingMatchesTheFullWorld(kpmp_mode mode)
    {
        const std::string dir = KPMP_SOURCE_DIR "/scenes/clutter";
        const std::string json = readText(dir + "/corridor-20.json");
        const auto culled = loadScene(json, dir), full = loadScene(withoutCulling(json), dir);
        assert_true(culled->scene.physics.culling && !full->scene.physics.culling);
        Problem pc(culled->scene, *culled->geometry, *culled->reasoner, mode, 1, 10, 1);
        Problem pf(full->scene, *full->geometry, *full->reasoner, mode, 1, 10, 1);
        WorldState w, a, b;
        pf.startState(w);
        std::uint64_t lcg = 12345;
        const auto next = [&lcg] {
            lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(lcg >> 11) / 9007199254740992.0;
        };
        std::size_t leftOut = 0, touchedLeftOut = 0;
        double worst = 0.0;
        const double dt = culled->scene.physics.timeStep;
        const int boxSteps = culled->scene.physics.stepsPerPropagation;
        for (int k = 0; k < 400; ++k)
        {
            // Mostly east, at any force: the robot ploughs into the boxes
            // (kappa: the selector spread over the whole range, half directed).
            const double u[3] = {-1.2 + 2.4 * next(), next(), next()};
            const StepDecision d = pc.decide(w, u);
            SimulatedBodies sim;
            bodiesInReach(culled->scene, *culled->geometry, w, dt * boxSteps * d.hold, d.actuation, sim);
            leftOut += sim.culled;
            step(pc, w, u, boxSteps, a);
            step(pf, w, u, boxSteps, b);
            for (std::size_t i = 0; i < sim.objects.size(); ++i)
            {
                const BodyState &was = w.object(i), &now = b.object(i);
                if (!sim.objects[i] &&
                    (now.pose.x != asBox2D(was.pose.x) || now.pose.y != asBox2D(was.pose.y) ||
                     now.pose.theta != std::remainder(asBox2D(was.pose.theta), 2.0 * M_PI) || now.vx != 0.0 ||
                     now.vy != 0.0 || now.w != 0.0))
                    ++touchedLeftOut;
            }
            worst = std::max(worst, deviation(a, b));
            w = b;
            if (!full->scene.workspace.contains({w.robot().pose.x, w.robot().pose.y}) || w.robot().pose.x > 11.0)
                pf.startState(w);  // back to the start when it leaves or arrives
        }
        assert_true(leftOut > 1000);  // the test means something: bodies were left out
        assert_int_equal(touchedLeftOut, 0);
        assert_true(worst == 0.0);  // bit for bit: the placeholders keep Box2D's contact order
    }

    /// The reach bound at its edge: a robot driving at a box's corner (where the
    /// box's bounding circle is tight) from a range of gaps, speeds and forces. Whenever the full world's step moves the box,
    /// the culling kept it; and the bound is not empty talk: far boxes are left out.
    void reachBoundHoldsAtItsEdge(const char *robot, double halfLength, kpmp_mode mode)
    {
        std::ostringstream json;
        json << R"({"format": "kpmp-scene", "version": 1, "name": "edge", "workspace": {"min": [0, 0], "max": [12, 4]},
          "robot": )" << robot << R"(, "movable": [{"name": "box", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
          "pose": [6, 2, 0.7853981633974483], "mass": 1, "ground_friction": 0.5, "class": "free"}],
          "goal": {"position": [11, 2], "tolerance": 0.3}})";
        const auto ls = loadScene(json.str(), ".");
        const auto unculled = loadScene(withoutCulling(json.str()), ".");
        assert_false(unculled->scene.physics.culling);
        Problem p(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1);
        Problem full(unculled->scene, *unculled->geometry, *unculled->reasoner, mode, 1, 10, 1);
        const double dt = ls->scene.physics.timeStep;
        const int boxSteps = ls->scene.physics.stepsPerPropagation;
        const double front = 6.0 - 0.2 * std::sqrt(2.0) - halfLength;  // the robot's front at the box's corner
        int moved = 0, leftOut = 0, missed = 0;
        for (double speed : {0.0, 0.5, 1.0, 2.0})
            for (double effort : {0.3, 1.0})
                for (int g = 0; g <= 300; ++g)
                {
                    WorldState w, to;
                    p.startState(w);
                    const double dx = front - 0.005 * g - w.robot().pose.x;
                    for (std::size_t b = 0; b < w.robotBodies; ++b)
                    {
                        w.bodies[b].pose.x += dx;
                        w.bodies[b].vx = speed;
                    }
                    double u[kMaxControlDimension] = {0.0, effort, 0.99};  // heading east, undirected
                    if (ls->scene.robot.kind->name == std::string("car"))
                        u[0] = effort, u[1] = 0.0;  // drive, steering
                    const StepDecision d = p.decide(w, u);
                    SimulatedBodies sim;
                    bodiesInReach(ls->scene, *ls->geometry, w, dt * boxSteps * d.hold, d.actuation, sim);
                    step(full, w, u, boxSteps, to);
                    const bool boxMoved = to.object(0).pose.x != asBox2D(w.object(0).pose.x) || to.object(0).vx != 0.0;
                    moved += boxMoved;
                    leftOut += !sim.objects[0];
                    missed += boxMoved && !sim.objects[0];
                }
        assert_int_equal(missed, 0);
        // The robot reached the box from many of the gaps (in kappa mode fewer: a touch
        // at the corner ends the step where it begins, so the box barely moves).
        assert_true(moved > (mode == KPMP_MODE_KAPPA ? 20 : 50));
        assert_true(leftOut > 50);  // and the bound left it out from the far ones
    }

    void test_reach_bound_holds_at_its_edge(void **)
    {
        const char *disc = R"({"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12],
                               "max_force": 40, "max_speed": 4, "start": [1, 2]})";
        const char *car = R"({"type": "car", "mass": 4, "start": [1, 2, 0], "chassis": {"length": 0.8, "width": 0.4},
                              "force_range": [0, 20], "max_force": 30, "max_speed": 4})";
        for (kpmp_mode mode : {KPMP_MODE_PLAIN, KPMP_MODE_KAPPA})
        {
            reachBoundHoldsAtItsEdge(car, 0.4, mode);
            reachBoundHoldsAtItsEdge(disc, 0.2, mode);
        }
    }

    void test_culling_matches_the_full_world(void **)
    {
        cullingMatchesTheFullWorld(KPMP_MODE_PLAIN);
    }

    void test_culling_matches_the_full_world_in_kappa_mode(void **)
    {
        cullingMatchesTheFullWorld(KPMP_MODE_KAPPA);
    }

    void test_kappa_propagation_is_bit_identical(void **)
    {
        run(KPMP_MODE_KAPPA);
    }

    void test_plain_propagation_is_bit_identical(void **)
    {
        run(KPMP_MODE_PLAIN);
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_kappa_propagation_is_bit_identical),
        cmocka_unit_test(test_plain_propagation_is_bit_identical),
        cmocka_unit_test(test_culling_matches_the_full_world),
        cmocka_unit_test(test_culling_matches_the_full_world_in_kappa_mode),
        cmocka_unit_test(test_reach_bound_holds_at_its_edge),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
