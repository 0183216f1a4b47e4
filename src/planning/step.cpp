#include "planning/step.hpp"

#include "world/physics_world.hpp"

namespace kpmp
{
    StepOutcome step(const Problem &problem, const WorldState &from, const double *u, int boxSteps, WorldState &to,
                     StepExtras extras)
    {
        StepOutcome out;
        out.decision = problem.decide(from, u);
        const int steps = boxSteps * out.decision.hold;
        thread_local SimulatedBodies simulated;
        bodiesInReach(problem.scene(), problem.geometry(), from, steps * problem.scene().physics.timeStep,
                      out.decision.actuation, simulated);
        PhysicsWorld world(problem.scene(), problem.geometry(), from, &simulated);
        out.touchedFixed = !world.run(out.decision.actuation, steps, extras.watch ? &out.watch : nullptr);
        world.read(to);
        if (extras.settle)
            problem.space().settle(to);
        if (extras.power)
            out.power = problem.robot().stepPower(from, to, out.decision.actuation,
                                                  problem.scene().physics.propagationStep() * out.decision.hold);
        problem.countPropagation(out.decision.kappa.location);
        return out;
    }
}  // namespace kpmp
