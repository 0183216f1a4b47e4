#include "paths/path_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "physics/goal_pose.hpp"
#include "planning/step.hpp"

namespace kpmp::shortcutting
{
    Vec2 Target::at(const Goal &goal, const WorldState &s) const
    {
        if (kind == Kind::Point)
            return point;
        if (kind == Kind::Beside)
            return {s.object(object).pose.x + point.x, s.object(object).pose.y + point.y};
        const Pose g = goalPose(goal, s);
        return {g.x, g.y};
    }

    bool Objective::better(const Cost &a, const Cost &b) const
    {
        switch (cost)
        {
            case KPMP_SHORTCUT_POWER:
                return a.power < b.power && a.time <= b.time;
            case KPMP_SHORTCUT_BALANCED:
            {
                // Shares of the planned path's figures; a planned figure of 0 cannot fall.
                const auto share = [](double v, double of) { return of > 0.0 ? v / of : 0.0; };
                const double at = share(a.time, planned.time), ap = share(a.power, planned.power);
                const double bt = share(b.time, planned.time), bp = share(b.power, planned.power);
                const double aWorst = std::max(at, ap), bWorst = std::max(bt, bp);
                return aWorst < bWorst || (aWorst == bWorst && at + ap < bt + bp);
            }
            default:
                return a.time < b.time && a.power <= b.power;
        }
    }

    Trace prefix(const Trace &t, std::size_t n)
    {
        Trace p;
        p.starts.assign(t.starts.begin(), t.starts.begin() + static_cast<std::ptrdiff_t>(n));
        p.costs.assign(t.costs.begin(), t.costs.begin() + static_cast<std::ptrdiff_t>(n));
        return p;
    }

    PathSimulator::PathSimulator(const LoadedScene &ls, kpmp_mode mode)
      : ls_(ls), problem_(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1),
        checker_(static_cast<const PhysicsValidityChecker &>(*problem_.si()->getStateValidityChecker())),
        scratch_(problem_.si()->allocState())
    {
        const RobotModel &robot = problem_.robot();
        for (std::size_t b = 0; b < robot.bodyCount(); ++b)
            if (b != robot.toolBody() && robot.bodyCollides(b))
                toolIsTheOnlyCollider_ = false;
    }

    PathSimulator::~PathSimulator()
    {
        problem_.si()->freeState(scratch_);
    }

    void PathSimulator::start(WorldState &w) const
    {
        problem_.startState(w);
        problem_.space().settle(w);
    }

    bool PathSimulator::run(std::vector<Segment> &path, std::size_t first, Trace &trace, std::size_t &steps)
    {
        WorldState w = trace.starts[first], next;
        Cost cost = trace.costs[first];
        trace.starts.resize(first);
        trace.costs.resize(first);
        for (std::size_t i = first; i < path.size(); ++i)
        {
            trace.starts.push_back(w);
            trace.costs.push_back(cost);
            for (unsigned k = 0; k < path[i].steps; ++k)
            {
                if (!advance(w, path[i].control.data(), next, cost, steps))
                    return false;
                w = next;
                if (goalReached(ls_.scene.goal, w))
                {
                    path[i].steps = k + 1;
                    path.resize(i + 1);
                    trace.total = cost;
                    return true;
                }
            }
        }
        return false;
    }

    bool PathSimulator::runTowards(const WorldState &from, const Cost &base, const Target &to, double effort,
                                   const Cost &limit, Run &run, std::size_t &steps)
    {
        const RobotModel &robot = problem_.robot();
        const double lead = ls_.scene.physics.propagationStep();
        const unsigned dims = problem_.controlDimension();
        const bool target = to.kind != Target::Kind::Goal;
        const auto aimPoint = [&](const WorldState &s) { return to.at(ls_.scene.goal, s); };
        const auto distance = [&](const WorldState &s) {
            const Vec2 g = aimPoint(s);
            return std::hypot(g.x - s.robot().pose.x, g.y - s.robot().pose.y);
        };
        WorldState w = from, next;
        Cost cost = base;
        double last = distance(w);
        run = Run{};
        while (cost.time - base.time < limit.time && cost.power - base.power <= limit.power)
        {
            // Aimed a step ahead of where the robot's speed carries it, so it does not orbit the target.
            const Vec2 g = aimPoint(w);
            const BodyState &tool = w.robot();
            const double heading =
                std::atan2(g.y - tool.pose.y - tool.vy * lead, g.x - tool.pose.x - tool.vx * lead);
            std::vector<double> u(dims, 0.0);
            if (dims > robot.controlDimension())
                u.back() = 1.0;  // kappa's selector: the control as given, not re-aimed by the knowledge
            robot.setEffort(effort, u.data());
            robot.aim(w, heading, u.data());
            const Cost before = cost;
            bool ok = advance(w, u.data(), next, cost, steps);
            if (!ok && overSpeed_)
            {
                // Too fast: taken again aimed at a velocity below the limit, first at the limit,
                // then, if the robot's response is not as linear as that assumes, lower.
                const double response = std::hypot(next.robot().vx - tool.vx, next.robot().vy - tool.vy);
                const double limit = ls_.scene.robot.maxSpeed;
                for (const double cap : {limit, limit * limit / (limit + response)})
                {
                    if (ok || !overSpeed_ || !governSpeed(w, response, cap, heading, effort, u))
                        break;
                    cost = before;
                    ok = advance(w, u.data(), next, cost, steps);
                }
            }
            if (!ok)
            {
                run.blocked = toolBlocked_;
                return false;
            }
            const double d = distance(next);
            if (target && d > last)
            {
                // The nearest it gets: the run ends before this step moves it away.
                run.end = w;
                run.endCost = before;
                return !run.segments.empty();
            }
            run.segments.push_back({u, 1});
            run.starts.push_back(w);
            run.costs.push_back(before);
            w = next;
            last = d;
            run.reachedGoal = goalReached(ls_.scene.goal, w);
            if (run.reachedGoal || (target && d <= kRunTolerance))
            {
                run.end = w;
                run.endCost = cost;
                return true;
            }
        }
        return false;
    }

    bool PathSimulator::governSpeed(const WorldState &w, double response, double cap, double heading, double effort,
                                    std::vector<double> &u) const
    {
        // The speed change a step at `effort` gave (`response`) is the robot's response to that
        // control (a car's drive, a disc's push, an arm's torques through its inertia): the
        // control is aimed at the velocity `cap` along the run's heading, its effort scaled to
        // what that response says takes it there (0 when it is there already: it coasts).
        if (!(response > 0.0) || !(cap > 0.0))
            return false;
        const BodyState &v = w.robot();
        const double ex = cap * std::cos(heading) - v.vx, ey = cap * std::sin(heading) - v.vy;
        const RobotModel &robot = problem_.robot();
        robot.setEffort(effort * std::min(1.0, std::hypot(ex, ey) / response), u.data());
        robot.aim(w, std::atan2(ey, ex), u.data());
        return true;
    }

    bool PathSimulator::runVia(const WorldState &from, const Cost &base, const std::vector<Target> &waypoints,
                               double effort, const Cost &limit, Run &run, std::size_t &steps)
    {
        run = Run{};
        run.end = from;
        run.endCost = base;
        for (std::size_t k = 0; k <= waypoints.size() && !run.reachedGoal; ++k)
        {
            const Cost left{limit.time - (run.endCost.time - base.time),
                            limit.power - (run.endCost.power - base.power)};
            Run leg;
            if (!runTowards(run.end, run.endCost, k < waypoints.size() ? waypoints[k] : Target{}, effort, left,
                            leg, steps))
            {
                run.blocked = leg.blocked;
                return false;
            }
            run.segments.insert(run.segments.end(), leg.segments.begin(), leg.segments.end());
            run.starts.insert(run.starts.end(), leg.starts.begin(), leg.starts.end());
            run.costs.insert(run.costs.end(), leg.costs.begin(), leg.costs.end());
            run.end = leg.end;
            run.endCost = leg.endCost;
            run.reachedGoal = leg.reachedGoal;
        }
        return run.reachedGoal;
    }

    bool PathSimulator::releaseWaypoints(const WorldState &w, std::vector<Target> &out) const
    {
        const Vec2 tool{w.robot().pose.x, w.robot().pose.y};
        const Pose g = goalPose(ls_.scene.goal, w);
        int touched = -1;
        double nearest = kRunTolerance;
        for (std::size_t k = 0; k < w.objectCount(); ++k)
        {
            if (static_cast<int>(k) == ls_.scene.goal.objectIndex)
                continue;
            const double gap = problem_.reasoner().robotGap(w, k, kRunTolerance);
            if (gap <= nearest)
            {
                nearest = gap;
                touched = static_cast<int>(k);
            }
        }
        if (touched < 0)
            return false;
        const std::size_t k = static_cast<std::size_t>(touched);
        const Pose &o = w.object(k).pose;
        const double along = std::hypot(tool.x - o.x, tool.y - o.y);
        if (along <= 0.0)
            return false;
        const Vec2 back{(tool.x - o.x) / along, (tool.y - o.y) / along};  // from the object to the tool
        Vec2 side{-back.y, back.x};
        if (side.x * (g.x - tool.x) + side.y * (g.y - tool.y) < 0.0)
            side = {-side.x, -side.y};
        const double off = along + 2.0 * kRunTolerance;
        const double clearance = ls_.geometry->movableRadius(k) + ls_.geometry->robotRadius() + kRunTolerance;
        Target t;
        t.kind = Target::Kind::Beside;
        t.object = k;
        t.point = {back.x * off, back.y * off};
        out.assign(1, t);
        t.point = {back.x * off + side.x * clearance, back.y * off + side.y * clearance};
        out.push_back(t);
        return true;
    }

    bool PathSimulator::advance(const WorldState &w, const double *u, WorldState &next, Cost &cost,
                                std::size_t &steps)
    {
        const StepOutcome out = step(problem_, w, u, ls_.scene.physics.stepsPerPropagation, next,
                                     {true, true, false});
        ++steps;
        cost.time += ls_.scene.physics.propagationStep() * out.decision.hold;
        cost.power += out.power;
        overSpeed_ = false;
        if (!out.forbiddenOnTheWay && valid(next))
            return true;
        overSpeed_ = !out.forbiddenOnTheWay && *problem_.robot().violatesLimits(next) != '\0';  // "": within
        toolBlocked_ = toolIsTheOnlyCollider_ && (out.forbiddenOnTheWay || !checker_.forbiddenTouch(next).empty());
        return false;
    }

    bool PathSimulator::valid(const WorldState &w)
    {
        problem_.space().write(w, scratch_);
        return problem_.si()->satisfiesBounds(scratch_) && checker_.whyInvalid(w).empty();
    }
}  // namespace kpmp::shortcutting
