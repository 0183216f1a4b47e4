#include "planning/target_aimed_sampler.hpp"

#include <cmath>

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning/problem.hpp"

namespace kpmp
{
    TargetAimedControlSampler::TargetAimedControlSampler(const ompl::control::SpaceInformation *si,
                                                         const Problem &problem)
      : ompl::control::DirectedControlSampler(si), problem_(problem), controls_(si->allocControlSampler())
    {
    }

    unsigned int TargetAimedControlSampler::sampleTo(ompl::control::Control *control, const ompl::base::State *source,
                                                     ompl::base::State *dest)
    {
        return sample(control, nullptr, source, dest);
    }

    unsigned int TargetAimedControlSampler::sampleTo(ompl::control::Control *control,
                                                     const ompl::control::Control *previous,
                                                     const ompl::base::State *source, ompl::base::State *dest)
    {
        return sample(control, previous, source, dest);
    }

    unsigned int TargetAimedControlSampler::sample(ompl::control::Control *control,
                                                   const ompl::control::Control *previous,
                                                   const ompl::base::State *source, ompl::base::State *dest)
    {
        if (previous)
            controls_->sampleNext(control, previous, source);
        else
            controls_->sample(control, source);
        double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        const ReasoningSettings &rs = problem_.reasoner().knowledge().settings;
        const double selector = u[problem_.robot().controlDimension()];
        if (rs.selectorBand(selector) == ReasoningSettings::Selector::Target)
        {
            thread_local WorldState from;
            problem_.space().read(source, from);
            const Vec2 to = problem_.space().toolPosition(dest), at{from.robot().pose.x, from.robot().pose.y};
            if (to.x != at.x || to.y != at.y)
                problem_.robot().aim(from, std::atan2(to.y - at.y, to.x - at.x), u);
        }
        const unsigned int steps = controls_->sampleStepCount(si_->getMinControlDuration(), si_->getMaxControlDuration());
        return si_->propagateWhileValid(source, control, steps, dest);
    }
}  // namespace kpmp
