#include "planning/goal.hpp"

#include <algorithm>
#include <cmath>

namespace kpmp
{
    RobotGoal::RobotGoal(const ompl::base::SpaceInformationPtr &si, const Problem &problem, std::uint32_t seed)
      : ompl::base::GoalSampleableRegion(si), problem_(problem), rng_(seed)
    {
        setThreshold(problem.scene().goal.tolerance);
    }

    double RobotGoal::distanceGoal(const ompl::base::State *state) const
    {
        thread_local WorldState w;
        problem_.space().read(state, w);
        const kpmp::Goal &goal = problem_.scene().goal;
        const Pose &tool = w.robot().pose;
        const double d = std::hypot(tool.x - goal.position.x, tool.y - goal.position.y);
        if (std::isnan(goal.heading))
            return d;
        // Scaled so that the distance is within the tolerance exactly when the
        // position and the heading both are.
        const double headingError = std::fabs(std::remainder(tool.theta - goal.heading, 2.0 * M_PI));
        return std::max(d, goal.tolerance * headingError / goal.headingTolerance);
    }

    void RobotGoal::sampleGoal(ompl::base::State *state) const
    {
        WorldState w;
        problem_.startState(w);
        const kpmp::Goal &goal = problem_.scene().goal;
        const double r = goal.tolerance * std::sqrt(rng_.uniform01());
        const double a = rng_.uniformReal(-M_PI, M_PI);
        problem_.robot().placeTool(w, {goal.position.x + r * std::cos(a), goal.position.y + r * std::sin(a)},
                                   std::isnan(goal.heading) ? goal.heading
                                                            : goal.heading + rng_.uniformReal(-1.0, 1.0) *
                                                                                 goal.headingTolerance);
        problem_.space().write(w, state);
        si_->enforceBounds(state);
    }
}  // namespace kpmp
