#include "planning/propagator.hpp"

#include <cmath>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning/step.hpp"

namespace kpmp
{
    void KnowledgePropagator::propagate(const ompl::base::State *state, const ompl::control::Control *control,
                                        double duration, ompl::base::State *result) const
    {
        // `from` is written by this read alone, so it keeps the objects it holds already.
        thread_local WorldState from;
        thread_local ObjectsStateSpace::RowsSeen fromRows;
        const PushStateSpace &space = problem_.space();
        space.read(state, from, fromRows);
        const double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        const int steps = static_cast<int>(std::lround(duration / problem_.scene().physics.timeStep));
        const RobustWorlds *robust = problem_.robust();
        if (!robust)
        {
            // `end` holds `from`'s objects, read from the same state the same way, and the step
            // writes over it what it changed (those blocks are read again next time) and every
            // robot body (the world's read: so the robot's part is not read here).
            thread_local WorldState end;  // only this branch writes it: its rows stay its own
            thread_local ObjectsStateSpace::RowsSeen endRows;
            space.readObjects(state, end, endRows);
            thread_local std::vector<std::size_t> changed;
            StepExtras extras;
            extras.offRest = &fromRows.offRestList;
            extras.offScene = &fromRows.offSceneList;
            extras.changed = &changed;
            extras.toHoldsFrom = true;
            StepOutcome out;
            try
            {
                out = step(problem_, from, u, steps, end, extras);
            }
            catch (...)
            {
                endRows.stamps.clear();  // written in part: read it all again next time
                throw;
            }
            for (std::size_t i : changed)
                endRows.forget(i);
            // The result starts as a copy of the state it came from, so that it shares the blocks
            // of the objects the step did not move (ObjectsStateSpace), and the step's end is
            // written over it: of the objects, those the step may have changed.
            space.copyState(result, state);
            space.write(end, result, changed);
            problem_.noteStepEnd(result, end, out.forbiddenOnTheWay);
            return;
        }
        // The drawn worlds follow under the actuation chosen on the nominal state, from `from` as
        // the tree holds it (read from it); they start once it is chosen, beside the nominal
        // step, and the result's particles go with the result's stored form.
        struct StartWorlds final : StepStart
        {
            const RobustWorlds &robust;
            const Problem &problem;
            const WorldState &from;
            RobustWorlds::Propagation &propagation;
            StartWorlds(const RobustWorlds &r, const Problem &p, const WorldState &f, RobustWorlds::Propagation &g)
              : robust(r), problem(p), from(f), propagation(g)
            {
            }
            void decided(const StepDecision &d, int held) override
            {
                robust.begin(problem, from, d.actuation, held, propagation);
            }
        };
        RobustWorlds::Propagation propagation;
        StartWorlds start(*robust, problem_, from, propagation);
        StepExtras extras;
        extras.start = &start;
        thread_local WorldState to;
        const StepOutcome out = step(problem_, from, u, steps, to, extras);
        space.copyState(result, state);
        space.write(to, result);
        problem_.noteStepEnd(result, to, out.forbiddenOnTheWay);
        thread_local WorldState held;
        space.read(result, held);
        robust->finish(propagation, held, out.robotAlone);
    }
}  // namespace kpmp
