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

    RunEnd simulate(const Problem &problem, const Scene &scene, const SceneGeometry &geometry, const WorldState &from,
                    const Actuation &a, int steps, bool fullWorld, RunWatch *watch, WorldState &to)
    {
        const StepRule *rule = problem.stepRule();
        const auto run = [&](const SimulatedBodies *bodies) {
            PhysicsWorld world(scene, geometry, from, bodies);
            const RunEnd end = world.run(a, steps, watch, rule);
            if (end != RunEnd::ReachedCulled)
                world.read(to);
            return end;
        };
        thread_local SimulatedBodies simulated;
        if (!fullWorld)
            bodiesInReach(scene, geometry, from, steps * scene.physics.timeStep, a, simulated);
        RunEnd end = run(fullWorld ? nullptr : &simulated);
        if (end == RunEnd::ReachedCulled)
        {
            // The reach bound left out a body that the step then met: simulate
            // it again with every body, so a step is always the full world's.
            problem.countCullingMiss();
            if (watch)
                *watch = {};
            end = run(nullptr);
        }
        return end;
    }

    StepOutcome step(const Problem &problem, const WorldState &from, const double *u, int boxSteps, WorldState &to,
                     StepExtras extras)
    {
        if (StepHook *hook = stepHook())
            hook->beforeStep();
        StepOutcome out;
        out.decision = problem.decide(from, u);
        const int steps = boxSteps * out.decision.hold;
        const RunEnd end = simulate(problem, problem.scene(), problem.geometry(), from, out.decision.actuation, steps,
                                    extras.fullWorld, extras.watch ? &out.watch : nullptr, to);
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
