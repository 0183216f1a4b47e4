#pragma once
// The goal region: the robot's tool within `tolerance` of the goal point (and
// of its heading, when one is given), the point fixed in the workspace or
// attached to an object (a grasp pose). Sampleable, as SyCLoP requires: a goal
// sample is the start state with the tool moved into the goal; with objects to
// place, each in its place and (without a goal for the tool) the tool beside one.
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"

namespace kpmp
{
    class RobotGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        RobotGoal(const ompl::base::SpaceInformationPtr &si, const Problem &problem, std::uint32_t seed);
        double distanceGoal(const ompl::base::State *state) const override;
        bool isSatisfied(const ompl::base::State *state) const override
        {
            return isSatisfied(state, nullptr);
        }
        bool isSatisfied(const ompl::base::State *state, double *distance) const override;
        void sampleGoal(ompl::base::State *state) const override;
        unsigned int maxSampleCount() const override
        {
            return 1u << 30;
        }

    private:
        /// How far the nominal world's state `w` is (with a placing goal's guidance).
        double nominalDistance(const WorldState &w) const;

        const Problem &problem_;
        mutable ompl::RNG rng_;
    };
}  // namespace kpmp
