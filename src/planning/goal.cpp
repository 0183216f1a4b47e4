#include "planning/goal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kpmp
{
    namespace
    {
        constexpr double kToolWayWeight = 0.25;
    }  // namespace

    RobotGoal::RobotGoal(const ompl::base::SpaceInformationPtr &si, const Problem &problem, std::uint32_t seed)
      : ompl::base::GoalSampleableRegion(si), problem_(problem), rng_(seed)
    {
        // A goal of the tool alone: within its tolerance. With objects to place: nothing beyond
        // any tolerance and the placed objects at rest (goal_pose.hpp).
        const kpmp::Goal &goal = problem.scene().goal;
        setThreshold(goal.place.empty() ? goal.tolerance : 0.0);
    }

    bool RobotGoal::isSatisfied(const ompl::base::State *state, double *distance) const
    {
        const double d = distanceGoal(state);
        if (distance)
            *distance = d;
        // OMPL's region holds below its threshold, strictly: a goal of objects to place is met at
        // distance 0 exactly (goalReached), which that test could never accept.
        return problem_.scene().goal.place.empty() ? d < threshold_ : d <= 0.0;
    }

    double RobotGoal::distanceGoal(const ompl::base::State *state) const
    {
        thread_local WorldState w;  // written by this read alone: it keeps the objects it holds
        thread_local ObjectsStateSpace::RowsSeen wRows;
        problem_.space().read(state, w, wRows);
        const Reasoner::KnownOffRest known(w, wRows.offRestList);  // the read listed them: no scan
        const double d = nominalDistance(w);
        const RobustWorlds *robust = problem_.robust();
        if (!robust)
            return d;
        // Robust planning: the goal is as far as the nearest world of the share p that must reach
        // it (an arrived world at 0, a broken one never there), and never nearer than the nominal.
        const std::shared_ptr<const Particles> p = robust->find(w);
        if (!p)
            return std::numeric_limits<double>::infinity();
        thread_local std::vector<double> far;
        far.assign(1, d);
        for (std::size_t k = 0; k < p->states.size(); ++k)
            far.push_back(p->fates[k] == ParticleFate::Arrived  ? 0.0
                          : p->fates[k] == ParticleFate::Broken ? std::numeric_limits<double>::infinity()
                                                                : goalDistance(problem_.scene().goal, p->states[k]));
        const std::size_t n = robust->needed() - 1;
        std::nth_element(far.begin(), far.begin() + static_cast<std::ptrdiff_t>(n), far.end());
        return std::max(d, far[n]);
    }

    double RobotGoal::nominalDistance(const WorldState &w) const
    {
        const kpmp::Goal &goal = problem_.scene().goal;
        if (goal.place.empty())
            return goalDistance(goal, w);
        // Short of the goal, each object's detour (its route less the straight line) is added, so a
        // state with the crate at the doorway counts nearer than one with it against the wall; and
        // the tool's way to the region it would push the next object from, at a quarter weight,
        // so a tool on its way round to the right side counts as progress too (a metre of the
        // tool's travel against a quarter metre of the object's).
        double d = goalDistance(goal, w);
        if (d > 0.0)
        {
            const Reasoner &reasoner = problem_.reasoner();
            const Routes &routes = reasoner.routes();
            for (std::size_t k = 0; k < goal.requiredPlaces(); ++k)
            {
                const Pose &o = w.object(static_cast<std::size_t>(goal.place[k].objectIndex)).pose;
                const Vec2 place = goal.place[k].position;
                d += routes.distance(k, {o.x, o.y}) - std::hypot(o.x - place.x, o.y - place.y);
            }
            const Vec2 errand = reasoner.errand(w);
            d += kToolWayWeight * std::hypot(w.robot().pose.x - errand.x, w.robot().pose.y - errand.y);
        }
        return d + placedRestlessness(goal, w);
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
        if (goal.place.empty() && rng_.uniform01() < 0.5)
        {
            const Workspace &ws = problem_.scene().workspace;
            for (std::size_t i = 0; i < w.objectCount(); ++i)
                if (static_cast<int>(i) != goal.objectIndex)
                    w.object(i).pose = {rng_.uniformReal(ws.min.x, ws.max.x), rng_.uniformReal(ws.min.y, ws.max.y),
                                        rng_.uniformReal(-M_PI, M_PI)};
        }
        // Objects to place: each inside its place, at rest.
        for (std::size_t k = 0; k < goal.requiredPlaces(); ++k)
        {
            const PlaceGoal &p = goal.place[k];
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
            // The tool beside an object in its place, facing it, from any side: where a push that
            // placed it ends. Left at its start, the tool would pull the sample's nearest tree state
            // towards a robot near the start (the robot weighs as much as the object to place).
            const PlaceGoal &p = goal.place[rng_.uniformInt(0, static_cast<int>(goal.requiredPlaces()) - 1)];
            const auto i = static_cast<std::size_t>(p.objectIndex);
            const Pose &o = w.object(i).pose;
            const double reach = problem_.geometry().movableRadius(i) + problem_.geometry().robotRadius();
            const double side = rng_.uniformReal(-M_PI, M_PI);
            problem_.robot().placeTool(w, {o.x + reach * std::cos(side), o.y + reach * std::sin(side)},
                                       std::remainder(side + M_PI, 2.0 * M_PI));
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
