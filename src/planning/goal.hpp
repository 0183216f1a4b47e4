#pragma once
// The goal region: the robot's position within `tolerance` of the goal point,
// whatever the objects do. Sampleable, as SyCLoP requires: a goal sample is
// the start state with the robot moved into the goal disc.
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "planning/problem.hpp"

namespace kpmp
{
    class RobotGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        RobotGoal(const ompl::base::SpaceInformationPtr &si, const Problem &problem, std::uint32_t seed);
        double distanceGoal(const ompl::base::State *state) const override;
        void sampleGoal(ompl::base::State *state) const override;
        unsigned int maxSampleCount() const override
        {
            return 1u << 30;
        }

    private:
        const Problem &problem_;
        mutable ompl::RNG rng_;
    };
}  // namespace kpmp
