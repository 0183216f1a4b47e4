#include "planning/target_aimed_sampler.hpp"

#include <cmath>

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning/problem.hpp"

namespace kpmp
{
    TargetAimedControlSampler::TargetAimedControlSampler(const ompl::control::SpaceInformation *si,
                                                         const Problem &problem, unsigned candidates, bool aims)
      : ompl::control::DirectedControlSampler(si)
      , problem_(problem)
      , controls_(si->allocControlSampler())
      , candidates_(candidates)
      , aims_(aims)
    {
        if (candidates_ > 1)
        {
            target_ = si->allocState();
            tryEnd_ = si->allocState();
            tryControl_ = si->allocControl();
        }
    }

    TargetAimedControlSampler::~TargetAimedControlSampler()
    {
        if (candidates_ > 1)
        {
            si_->freeState(target_);
            si_->freeState(tryEnd_);
            si_->freeControl(tryControl_);
        }
    }

    unsigned int TargetAimedControlSampler::sampleTo(ompl::control::Control *control, const ompl::base::State *source,
                                                     ompl::base::State *dest)
    {
        return bestOf(control, nullptr, source, dest);
    }

    unsigned int TargetAimedControlSampler::sampleTo(ompl::control::Control *control,
                                                     const ompl::control::Control *previous,
                                                     const ompl::base::State *source, ompl::base::State *dest)
    {
        return bestOf(control, previous, source, dest);
    }

    unsigned int TargetAimedControlSampler::bestOf(ompl::control::Control *control,
                                                   const ompl::control::Control *previous,
                                                   const ompl::base::State *source, ompl::base::State *dest)
    {
        if (candidates_ == 1)
            return candidate(control, previous, source, dest, dest);
        si_->copyState(target_, dest);
        const unsigned least = si_->getMinControlDuration();
        unsigned steps = candidate(control, previous, source, target_, dest);
        double nearest = si_->distance(dest, target_);
        for (unsigned k = 1; k < candidates_; ++k)
        {
            const unsigned s = candidate(tryControl_, previous, source, target_, tryEnd_);
            const double d = si_->distance(tryEnd_, target_);
            const bool ran = s >= least, bestRan = steps >= least;
            if ((ran && !bestRan) || (ran == bestRan && d < nearest))
            {
                si_->copyState(dest, tryEnd_);
                si_->copyControl(control, tryControl_);
                steps = s;
                nearest = d;
            }
        }
        return steps;
    }

    unsigned int TargetAimedControlSampler::candidate(ompl::control::Control *control,
                                                      const ompl::control::Control *previous,
                                                      const ompl::base::State *source,
                                                      const ompl::base::State *target, ompl::base::State *end)
    {
        if (previous)
            controls_->sampleNext(control, previous, source);
        else
            controls_->sample(control, source);
        if (aims_)
        {
            double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
            const ReasoningSettings &rs = problem_.reasoner().knowledge().settings;
            const double selector = u[problem_.robot().controlDimension()];
            if (rs.selectorBand(selector) == ReasoningSettings::Selector::Target)
            {
                thread_local WorldState from;
                problem_.space().read(source, from);
                const Vec2 to = problem_.space().toolPosition(target), at{from.robot().pose.x, from.robot().pose.y};
                if (to.x != at.x || to.y != at.y)
                    problem_.robot().aim(from, std::atan2(to.y - at.y, to.x - at.x), u);
            }
        }
        const unsigned int steps = controls_->sampleStepCount(si_->getMinControlDuration(), si_->getMaxControlDuration());
        return si_->propagateWhileValid(source, control, steps, end);
    }
}  // namespace kpmp
