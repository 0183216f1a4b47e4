// The propagator is a pure function of (state, control, duration): the same
// inputs give bit-identical results whatever was propagated before, even in
// contact, where a world restored in place would not be reproducible.
#include <cstring>
#include <vector>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "app/loaded_scene.hpp"
#include "planning/problem.hpp"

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
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
