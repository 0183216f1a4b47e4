#include "planning/step.hpp"

#include "planning/step_hook.hpp"
#include "planning/validity_checker.hpp"
#include "world/physics_world.hpp"

namespace kpmp
{
    StepHook *&stepHook()
    {
        thread_local StepHook *hook = nullptr;
        return hook;
    }

    RunEnd simulate(const Problem &problem, const Scene &scene, const SceneGeometry &geometry, const WorldState &from,
                    const Actuation &a, int steps, bool fullWorld, RunWatch *watch, WorldState &to,
                    bool *robotAlone, int *boxSteps, long *bodySteps, KnownObjects known,
                    std::vector<std::size_t> *changed, bool toHoldsFrom)
    {
        const StepRule *rule = problem.stepRule();
        const auto run = [&](const SimulatedBodies *bodies) {
            PhysicsWorld world(scene, geometry, from, bodies);
            const RunEnd end = world.run(a, steps, watch, rule);
            if (boxSteps)
                *boxSteps += world.stepsRun();
            if (bodySteps)
                *bodySteps += static_cast<long>(world.stepsRun()) * static_cast<long>(world.simulatedBodies());
            if (end != RunEnd::ReachedCulled)
            {
                if (changed && toHoldsFrom)
                    world.readChanged(to, *changed);
                else if (changed)
                    world.read(to, *changed);
                else
                    world.read(to);
            }
            return end;
        };
        thread_local SimulatedBodies simulated;
        if (!fullWorld)
            bodiesInReach(scene, geometry, from, steps * scene.physics.timeStep, a, simulated, known, Reach::Likely);
        RunEnd end = run(fullWorld ? nullptr : &simulated);
        bool everyBody = fullWorld;
        if (end == RunEnd::ReachedCulled && simulated.likely)
        {
            // The robot's likely travel left out a body the step met: again within the bound's
            // (a skid or a push turned the car faster than its steering would).
            problem.countCullingMiss(true);
            if (watch)
                *watch = {};
            bodiesInReach(scene, geometry, from, steps * scene.physics.timeStep, a, simulated, known);
            end = run(&simulated);
        }
        if (end == RunEnd::ReachedCulled)
        {
            everyBody = true;
            // The reach bound left out a body that the step then met: simulate
            // it again with every body, so a step is always the full world's.
            problem.countCullingMiss(false);
            if (watch)
                *watch = {};
            end = run(nullptr);
        }
        if (robotAlone)
            *robotAlone = from.objectCount() == 0 ||
                          (!everyBody && simulated.noObject());
        return end;
    }

    std::string playStep(const Problem &problem, const Scene &scene, const SceneGeometry &geometry, WorldState &w,
                         const Actuation &a, int boxSteps, bool fullWorld)
    {
        thread_local WorldState next;
        const RunEnd end = simulate(problem, scene, geometry, w, a, boxSteps, fullWorld, nullptr, next);
        problem.space().settle(next);
        w.bodies.swap(next.bodies);
        w.robotBodies = next.robotBodies;
        w.tool = next.tool;
        const auto &checker =
            *static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        std::string why = checker.whyInvalid(w);
        if (why.empty() && end == RunEnd::Forbidden)
            why = "a rule was broken part-way through the step";
        return why;
    }

    StepOutcome step(const Problem &problem, const WorldState &from, const double *u, int boxSteps, WorldState &to,
                     StepExtras extras)
    {
        if (StepHook *hook = stepHook())
            hook->beforeStep();
        StepOutcome out;
        out.decision = problem.decide(from, u, extras.offRest);
        const int steps = boxSteps * out.decision.hold;
        if (extras.start)
            extras.start->decided(out.decision, steps);
        const RunEnd end = simulate(problem, problem.scene(), problem.geometry(), from, out.decision.actuation, steps,
                                    extras.fullWorld, extras.watch ? &out.watch : nullptr, to, &out.robotAlone,
                                    &out.boxSteps, extras.count ? &out.bodySteps : nullptr, {extras.offRest, extras.offScene},
                                    extras.changed, extras.toHoldsFrom);
        out.forbiddenOnTheWay = end == RunEnd::Forbidden;
        out.robotAlone = out.robotAlone && end == RunEnd::Completed;
        if (extras.settle)
            problem.space().settle(to);
        if (extras.power)
            out.power = problem.robot().stepPower(from, to, out.decision.actuation,
                                                  problem.scene().physics.propagationStep() * out.decision.hold);
        problem.countPropagation(out.decision.kappa.location);
        return out;
    }
}  // namespace kpmp
