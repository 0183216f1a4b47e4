#include "planning/goal.hpp"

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
        const Vec2 p = problem_.space().robotPosition(state);
        const Vec2 g = problem_.scene().goal.position;
        return std::hypot(p.x - g.x, p.y - g.y);
    }

    void RobotGoal::sampleGoal(ompl::base::State *state) const
    {
        WorldState w;
        problem_.startState(w);
        const kpmp::Goal &goal = problem_.scene().goal;
        const double r = goal.tolerance * std::sqrt(rng_.uniform01());
        const double a = rng_.uniformReal(-M_PI, M_PI);
        w.bodies[0].pose.x = goal.position.x + r * std::cos(a);
        w.bodies[0].pose.y = goal.position.y + r * std::sin(a);
        w.bodies[0].vx = w.bodies[0].vy = 0.0;
        problem_.space().write(w, state);
        si_->enforceBounds(state);
    }
}  // namespace kpmp
