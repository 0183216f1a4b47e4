#include "planning/straggler_aimed_sampler.hpp"

#include <cmath>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"

namespace kpmp
{
    void StragglerAimedControlSampler::sample(ompl::control::Control *control, const ompl::base::State *state)
    {
        SeededControlSampler::sample(control);
        aimAtStraggler(control, state);
    }

    void StragglerAimedControlSampler::sampleNext(ompl::control::Control *control, const ompl::control::Control *,
                                                  const ompl::base::State *state)
    {
        SeededControlSampler::sample(control);  // as OMPL's default: the previous control plays no part
        aimAtStraggler(control, state);
    }

    void StragglerAimedControlSampler::aimAtStraggler(ompl::control::Control *control, const ompl::base::State *state)
    {
        const RobustWorlds *robust = problem_.robust();
        const Goal &goal = problem_.scene().goal;
        // A goal of objects to place is not reached by heading somewhere: left to the knowledge.
        if (!robust || !state || !goal.forTool || !goal.place.empty())
            return;
        double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        const ReasoningSettings &rs = problem_.reasoner().knowledge().settings;
        if (rs.selectorBand(u[problem_.robot().controlDimension()]) != ReasoningSettings::Selector::Target)
            return;
        thread_local WorldState nominal;
        problem_.space().read(state, nominal);
        const std::shared_ptr<const Particles> p = robust->find(nominal);
        if (!p)
            return;
        // Only once the goal has been reached somewhere: before, heading for it is the knowledge's
        // steering on the nominal state.
        const std::size_t arrived = robust->arrived(*p);
        // The drawn worlds still on their way (alive() counts the nominal world too).
        const std::size_t going = robust->alive(*p) - 1 - arrived;
        if (going == 0 || (arrived == 0 && !goalReached(goal, nominal)))
            return;
        std::size_t pick = static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(going) - 1));
        for (std::size_t k = 0; k < p->fates.size(); ++k)
        {
            if (p->fates[k] != ParticleFate::Going || pick-- != 0)
                continue;
            const WorldState &w = p->states[k];
            const Pose g = goalPose(goal, w), &tool = w.robot().pose;
            problem_.robot().aim(w, std::atan2(g.y - tool.y, g.x - tool.x), u);
            return;
        }
    }
}  // namespace kpmp
