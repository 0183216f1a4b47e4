#include "physics/goal_pose.hpp"

#include <cmath>
#include <limits>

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

    double toolGoalDistance(const Goal &goal, const WorldState &w)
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

    double goalDistance(const Goal &goal, const WorldState &w)
    {
        if (goal.place.empty())
            return toolGoalDistance(goal, w);
        double beyond = goal.forTool ? std::max(0.0, toolGoalDistance(goal, w) - goal.tolerance) : 0.0;
        for (std::size_t k = 0; k < goal.requiredPlaces(); ++k)
            beyond += std::max(0.0, placeDistance(goal.place[k], w) - goal.place[k].tolerance);
        return beyond;
    }

    double placeDistance(const PlaceGoal &p, const WorldState &w)
    {
        const Pose &o = w.object(static_cast<std::size_t>(p.objectIndex)).pose;
        const double d = std::hypot(o.x - p.position.x, o.y - p.position.y);
        if (isUnset(p.heading))
            return d;
        return std::max(d, p.tolerance * std::fabs(std::remainder(o.theta - p.heading, 2.0 * M_PI)) /
                               p.headingTolerance);
    }

    double placedRestlessness(const Goal &goal, const WorldState &w)
    {
        double excess = 0.0;
        for (std::size_t k = 0; k < goal.requiredPlaces(); ++k)
        {
            const BodyState &o = w.object(static_cast<std::size_t>(goal.place[k].objectIndex));
            excess += std::max(0.0, std::hypot(o.vx, o.vy) - kPlacedRestSpeed);
        }
        return excess;
    }

    std::vector<PlaceOutcome> placeOutcomes(const Goal &goal, const WorldState &w)
    {
        std::vector<PlaceOutcome> out;
        for (const PlaceGoal &p : goal.place)
        {
            const BodyState &o = w.object(static_cast<std::size_t>(p.objectIndex));
            PlaceOutcome r;
            r.object = p.objectIndex;
            r.error = std::hypot(o.pose.x - p.position.x, o.pose.y - p.position.y);
            r.headingError = isUnset(p.heading) ? std::numeric_limits<double>::quiet_NaN()
                                                : std::fabs(std::remainder(o.pose.theta - p.heading, 2.0 * M_PI));
            r.speed = std::hypot(o.vx, o.vy);
            r.inPlace = placeDistance(p, w) <= p.tolerance && r.speed <= kPlacedRestSpeed;
            out.push_back(r);
        }
        return out;
    }

    bool goalReached(const Goal &goal, const WorldState &w)
    {
        if (goal.place.empty())
            return toolGoalDistance(goal, w) <= goal.tolerance;
        return goalDistance(goal, w) <= 0.0 && placedRestlessness(goal, w) <= 0.0;
    }

}  // namespace kpmp
