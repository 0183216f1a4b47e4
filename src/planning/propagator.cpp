#include "planning/propagator.hpp"

#include <cmath>

#include "world/physics_world.hpp"

namespace kpmp
{
    void KnowledgePropagator::propagate(const ompl::base::State *state, const ompl::control::Control *control,
                                        double duration, ompl::base::State *result) const
    {
        thread_local WorldState scratch;
        const PushStateSpace &space = problem_.space();
        space.read(state, scratch);
        const StepDecision d = problem_.decide(scratch, control);
        const Physics &p = problem_.scene().physics;
        const int steps = static_cast<int>(std::lround(duration / p.timeStep));
        PhysicsWorld world(problem_.scene(), problem_.geometry(), scratch);
        world.run(d.actuation, steps);
        world.read(scratch);
        space.write(scratch, result);
        problem_.countPropagation();
    }
}  // namespace kpmp
