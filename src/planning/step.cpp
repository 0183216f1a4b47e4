#include "planning/step.hpp"

#include "planning/step_hook.hpp"
#include "world/physics_world.hpp"

namespace kpmp
{
    StepHook *&stepHook()
    {
        thread_local StepHook *hook = nullptr;
        return hook;
    }

    StepOutcome step(const Problem &problem, const WorldState &from, const double *u, int boxSteps, WorldState &to,
                     StepExtras extras)
    {
        if (StepHook *hook = stepHook())
            hook->beforeStep();
        StepOutcome out;
        out.decision = problem.decide(from, u);
        const int steps = boxSteps * out.decision.hold;
        const StepRule *rule = problem.stepRule();
        RunWatch *watch = extras.watch ? &out.watch : nullptr;
        const auto simulate = [&](const SimulatedBodies *bodies) {
            PhysicsWorld world(problem.scene(), problem.geometry(), from, bodies);
            const RunEnd end = world.run(out.decision.actuation, steps, watch, rule);
            if (end != RunEnd::ReachedCulled)
                world.read(to);
            return end;
        };
        thread_local SimulatedBodies simulated;
        if (!extras.fullWorld)
            bodiesInReach(problem.scene(), problem.geometry(), from, steps * problem.scene().physics.timeStep,
                          out.decision.actuation, simulated);
        RunEnd end = simulate(extras.fullWorld ? nullptr : &simulated);
        if (end == RunEnd::ReachedCulled)
        {
            // The reach bound left out a body that the step then met: simulate
            // it again with every body, so a step is always the full world's.
            problem.countCullingMiss();
            out.watch = {};
            end = simulate(nullptr);
        }
        out.forbiddenOnTheWay = end == RunEnd::Forbidden;
        if (extras.settle)
            problem.space().settle(to);
        if (extras.power)
            out.power = problem.robot().stepPower(from, to, out.decision.actuation,
                                                  problem.scene().physics.propagationStep() * out.decision.hold);
        problem.countPropagation(out.decision.kappa.location);
        return out;
    }
}  // namespace kpmp
