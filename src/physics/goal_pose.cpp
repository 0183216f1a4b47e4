#include "physics/goal_pose.hpp"

#include <cmath>

namespace kpmp
{
    Pose goalPose(const Goal &goal, const WorldState &w)
    {
        if (goal.objectIndex < 0)
            return {goal.position.x, goal.position.y, goal.heading};
        const Pose &o = w.object(static_cast<std::size_t>(goal.objectIndex)).pose;
        const Vec2 p = toWorld(o, goal.position);
        return {p.x, p.y, std::isnan(goal.heading) ? goal.heading : std::remainder(o.theta + goal.heading, 2.0 * M_PI)};
    }

    double goalDistance(const Goal &goal, const WorldState &w)
    {
        const Pose target = goalPose(goal, w);
        const Pose &tool = w.robot().pose;
        const double d = std::hypot(tool.x - target.x, tool.y - target.y);
        if (std::isnan(target.theta))
            return d;
        // Scaled so that the distance is within the tolerance exactly when the
        // position and the heading both are.
        const double headingError = std::fabs(std::remainder(tool.theta - target.theta, 2.0 * M_PI));
        return std::max(d, goal.tolerance * headingError / goal.headingTolerance);
    }

}  // namespace kpmp
