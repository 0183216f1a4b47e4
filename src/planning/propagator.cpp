#include "planning/propagator.hpp"

#include <cmath>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning/step.hpp"

namespace kpmp
{
    void KnowledgePropagator::propagate(const ompl::base::State *state, const ompl::control::Control *control,
                                        double duration, ompl::base::State *result) const
    {
        thread_local WorldState from, to;
        const PushStateSpace &space = problem_.space();
        space.read(state, from);
        const double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        const int steps = static_cast<int>(std::lround(duration / problem_.scene().physics.timeStep));
        const StepOutcome out = step(problem_, from, u, steps, to);
        space.write(to, result);
        problem_.noteStepEnd(result, to, out.forbiddenOnTheWay);
        if (const RobustWorlds *robust = problem_.robust())
        {
            // The drawn worlds follow under the actuation chosen on the nominal state. `from` is as
            // the tree holds it (read from it); the result's particles go with its stored form.
            thread_local WorldState held;
            space.read(result, held);
            robust->propagate(problem_, from, held, out.decision.actuation, steps * out.decision.hold,
                              out.robotAlone);
        }
    }
}  // namespace kpmp
