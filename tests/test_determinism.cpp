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

#include "app/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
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

    /// Culling is conservative: along a random walk of pushes through a box-strewn
    /// corridor, every step with culling ends where the same step without it
    /// does (Box2D computes in float: to its rounding), although it left bodies out.
    void test_culling_matches_the_full_world(void **)
    {
        const std::string dir = KPMP_SOURCE_DIR "/scenes/clutter";
        std::string json = readText(dir + "/corridor-20.json");
        const std::string on = json, key = "\"workspace\"";
        json.replace(json.find(key), key.size(), "\"physics\": {\"culling\": \"off\"}, " + key);
        const auto culled = loadScene(on, dir), full = loadScene(json, dir);
        assert_true(culled->scene.physics.culling && !full->scene.physics.culling);
        Problem pc(culled->scene, *culled->geometry, *culled->reasoner, KPMP_MODE_PLAIN, 1, 10, 1);
        Problem pf(full->scene, *full->geometry, *full->reasoner, KPMP_MODE_PLAIN, 1, 10, 1);
        WorldState w, a, b;
        pf.startState(w);
        std::uint64_t lcg = 12345;
        const auto next = [&lcg] {
            lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(lcg >> 11) / 9007199254740992.0;
        };
        std::size_t leftOut = 0;
        double worst = 0.0;
        for (int k = 0; k < 400; ++k)
        {
            // Mostly east, at any force: the robot ploughs into the boxes.
            const double u[2] = {-1.2 + 2.4 * next(), next()};
            SimulatedBodies sim;
            bodiesInReach(culled->scene, *culled->geometry, w, 0.1, sim);
            leftOut += sim.culled;
            step(pc, w, u, culled->scene.physics.stepsPerPropagation, a);
            step(pf, w, u, full->scene.physics.stepsPerPropagation, b);
            worst = std::max(worst, deviation(a, b));
            w = b;
            if (!full->scene.workspace.contains({w.robot().pose.x, w.robot().pose.y}) || w.robot().pose.x > 11.0)
                pf.startState(w);  // back to the start when it leaves or arrives
        }
        assert_true(leftOut > 1000);  // the test means something: bodies were left out
        assert_true(worst < 1e-5);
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
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
