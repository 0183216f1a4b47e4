#include "planning/goal.hpp"

#include <algorithm>
#include <cmath>

namespace kpmp
{
    RobotGoal::RobotGoal(const ompl::base::SpaceInformationPtr &si, const Problem &problem, std::uint32_t seed)
      : ompl::base::GoalSampleableRegion(si), problem_(problem), rng_(seed)
    {
        // A goal of the tool alone: within its tolerance. With objects to place: nothing beyond
        // any tolerance and the placed objects at rest (goal_pose.hpp).
        const kpmp::Goal &goal = problem.scene().goal;
        setThreshold(goal.place.empty() ? goal.tolerance : 0.0);
    }

    double RobotGoal::distanceGoal(const ompl::base::State *state) const
    {
        thread_local WorldState w;
        problem_.space().read(state, w);
        const kpmp::Goal &goal = problem_.scene().goal;
        if (goal.place.empty())
            return goalDistance(goal, w);
        return goalDistance(goal, w) + placedRestlessness(goal, w);
    }

    void RobotGoal::sampleGoal(ompl::base::State *state) const
    {
        WorldState w;
        problem_.startState(w);
        const kpmp::Goal &goal = problem_.scene().goal;
        // Objects are where they start in half the samples and anywhere in the
        // others: a goal that is only reachable once objects have been pushed
        // away (the arm's grasp pose behind the yellow box) still has valid
        // samples, which SyCLoP needs. The goal's own object stays put.
        if (rng_.uniform01() < 0.5)
        {
            const Workspace &ws = problem_.scene().workspace;
            for (std::size_t i = 0; i < w.objectCount(); ++i)
                if (static_cast<int>(i) != goal.objectIndex)
                    w.object(i).pose = {rng_.uniformReal(ws.min.x, ws.max.x), rng_.uniformReal(ws.min.y, ws.max.y),
                                        rng_.uniformReal(-M_PI, M_PI)};
        }
        // Objects to place: each inside its place, at rest.
        for (const PlaceGoal &p : goal.place)
        {
            const double r = p.tolerance * std::sqrt(rng_.uniform01());
            const double a = rng_.uniformReal(-M_PI, M_PI);
            BodyState &o = w.object(static_cast<std::size_t>(p.objectIndex));
            o = BodyState{};
            o.pose = {p.position.x + r * std::cos(a), p.position.y + r * std::sin(a),
                      isUnset(p.heading) ? rng_.uniformReal(-M_PI, M_PI)
                                         : p.heading + rng_.uniformReal(-1.0, 1.0) * p.headingTolerance};
        }
        if (!goal.forTool)
        {
            problem_.space().write(w, state);
            si_->enforceBounds(state);
            return;
        }
        const Pose target = goalPose(goal, w);
        const double r = goal.tolerance * std::sqrt(rng_.uniform01());
        const double a = rng_.uniformReal(-M_PI, M_PI);
        problem_.robot().placeTool(w, {target.x + r * std::cos(a), target.y + r * std::sin(a)},
                                   std::isnan(target.theta) ? target.theta
                                                            : target.theta + rng_.uniformReal(-1.0, 1.0) *
                                                                                 goal.headingTolerance);
        problem_.space().write(w, state);
        si_->enforceBounds(state);
    }
}  // namespace kpmp
