#include "checks/execution_check.hpp"

#include <algorithm>
#include <cmath>

#include "paths/replay.hpp"
#include "core/error.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    WorldState worldStateIn(const LoadedScene &ls, const LiveState &state)
    {
        requireStateOf(ls, state, "state", "this plan's");
        WorldState w = robotStateIn(ls, state);
        for (std::size_t i = 0; i < ls.rootObjects.size(); ++i)
        {
            const LiveObject &o = state.objects[ls.rootObjects[i]];
            if (!o.present)
                throw Error(KPMP_E_INVALID_ARGUMENT, "state: object '" + ls.scene.movable[i].name +
                                                         "' is in the plan's world but not in the state's");
            w.object(i).pose = o.pose;
            w.object(i).vx = o.velocity.vx;
            w.object(i).vy = o.velocity.vy;
            w.object(i).w = o.velocity.w;
        }
        return w;
    }

    WorldState robotStateIn(const LoadedScene &ls, const LiveState &state)
    {
        // The robot's bodies as the kind builds them from a start (Robot::start, velocity, joints).
        Scene s = ls.scene;
        s.robot.start = state.robotPose;
        s.robot.velocity = state.robotVelocity;
        s.robot.joints = state.joints;
        s.robot.jointRates = state.jointRates;
        const std::unique_ptr<RobotModel> robot = makeRobotModel(s);
        return startWorldState(s, *robot);
    }

    double placeDeviation(const WorldState &a, const WorldState &b)
    {
        const auto apart = [](const BodyState &p, const BodyState &q) {
            return std::hypot(p.pose.x - q.pose.x, p.pose.y - q.pose.y);
        };
        double worst = apart(a.robot(), b.robot());
        for (std::size_t i = 0; i < std::min(a.objectCount(), b.objectCount()); ++i)
            worst = std::max(worst, apart(a.object(i), b.object(i)));
        return worst;
    }

    ExecutionCheck checkFrom(const LoadedScene &ls, const Solution &sol, std::size_t stepIndex,
                             const WorldState &measured, double tolerance)
    {
        if (stepIndex > sol.steps.size())
            throw Error(KPMP_E_INDEX, "step_index: " + std::to_string(stepIndex) + " is past the plan's last state (" +
                                          std::to_string(sol.steps.size()) + ")");
        // The plan's controls from step `stepIndex` on: the rest of its segment, then the others.
        std::vector<Segment> rest;
        std::size_t first = 0;
        for (const Segment &seg : sol.segments)
        {
            if (first + seg.steps > stepIndex)
            {
                Segment part = seg;
                part.steps = static_cast<unsigned>(std::min<std::size_t>(seg.steps, first + seg.steps - stepIndex));
                rest.push_back(std::move(part));
            }
            first += seg.steps;
        }
        const Problem problem(ls.scene, *ls.geometry, *ls.reasoner, sol.mode, 1, 1, 1);
        const auto *checker = static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        const Replay r = replayPath(problem, rest, true, &measured);
        ExecutionCheck c;
        c.steps = r.steps.size();
        c.startDeviation = placeDeviation(r.states[0], sol.states[stepIndex]);
        c.maxDeviation = c.startDeviation;
        if (c.startDeviation > tolerance)
            c.departsAt = static_cast<long long>(stepIndex);
        const Goal &goal = ls.scene.goal;
        c.reachesGoal = goalReached(goal, r.states[0]);
        for (std::size_t k = 0; k < r.steps.size(); ++k)
        {
            const WorldState &next = r.states[k + 1];
            const std::size_t at = stepIndex + k + 1;
            if (c.valid && (r.steps[k].forbiddenOnTheWay || !checker->whyInvalid(next).empty()))
            {
                c.valid = false;
                c.firstInvalid = static_cast<long long>(at);
            }
            const double dev = placeDeviation(next, sol.states[at]);
            c.maxDeviation = std::max(c.maxDeviation, dev);
            if (dev > tolerance && c.departsAt < 0)
                c.departsAt = static_cast<long long>(at);
            c.reachesGoal = c.reachesGoal || goalReached(goal, next);
        }
        c.goalDistance = goalDistance(goal, r.states.back());
        return c;
    }
}  // namespace kpmp
