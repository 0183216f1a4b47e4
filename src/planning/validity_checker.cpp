#include "planning/validity_checker.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "world/rest_index.hpp"

namespace kpmp
{
    PhysicsValidityChecker::PhysicsValidityChecker(const ompl::base::SpaceInformationPtr &si, const Problem &problem)
      : ompl::base::StateValidityChecker(si), problem_(problem)
    {
        const std::vector<ObjectKnowledge> &objects = problem.reasoner().knowledge().objects;
        // alwaysJudged_: the objects the rest index may hold (at rest within its slack of the
        // scene's pose) that may still break an object rule there: a constrained one may turn or
        // drift past its tolerances within the slack, one whose centre lies within the slack of
        // the workspace's edge may cross it.
        const Scene &scene = problem.scene();
        const Workspace &ws = scene.workspace;
        const double edge = 2.0 * RestIndex::kSlack;
        for (std::size_t i = 0; i < objects.size(); ++i)
        {
            const bool constrained = objects[i].objectClass == KPMP_OBJECT_CONSTRAINED;
            const Pose &p = scene.movable[i].pose;
            if (constrained)
                constrained_.push_back(i);
            if (constrained || std::min({p.x - ws.min.x, ws.max.x - p.x, p.y - ws.min.y, ws.max.y - p.y}) <= edge)
                alwaysJudged_.push_back(i);
        }
    }

    bool PhysicsValidityChecker::isValid(const ompl::base::State *state) const
    {
        if (!si_->satisfiesBounds(state))
            return false;
        thread_local WorldState scratch;  // written by this read alone: it keeps the objects it holds
        thread_local ObjectsStateSpace::RowsSeen scratchRows;
        problem_.space().read(state, scratch, scratchRows);
        if (problem_.forbiddenOnTheWay(state, scratch))
            return false;
        const Reasoner::KnownOffRest known(scratch, scratchRows.offRestList);  // the read listed them
        if (!whyInvalid(scratch).empty())
            return false;
        if (const RobustWorlds *robust = problem_.robust())
        {
            // Robust planning: enough of the drawn worlds must keep the rules too. A state whose
            // worlds are unknown (none were propagated to it) is not taken.
            const std::shared_ptr<const Particles> p = robust->find(scratch);
            return p && robust->alive(*p) >= robust->needed();
        }
        return true;
    }

    std::string PhysicsValidityChecker::whyInvalid(const WorldState &s) const
    {
        const Scene &scene = problem_.scene();
        const char *limit = problem_.geometry().robot().violatesLimits(s);
        if (*limit)
            return limit;
        const std::string touch = robotBodyTouch(s);
        if (!touch.empty())
            return touch;
        const bool kappa = problem_.mode() == KPMP_MODE_KAPPA;
        // In the objects' order, as the messages come: an object out of the workspace, off its
        // axis, or touched against the rules. Those that may be: every object off the scene's
        // rest index, those within a touch of the tool, and those the index may hold that a rule
        // may still refuse (alwaysJudged_).
        thread_local std::vector<std::size_t> near, candidates;
        problem_.reasoner().objectsNearTool(s, problem_.reasoner().touchReach(), near);
        candidates.clear();
        std::set_union(near.begin(), near.end(), alwaysJudged_.begin(), alwaysJudged_.end(),
                       std::back_inserter(candidates));
        const std::vector<ObjectKnowledge> &objects = problem_.reasoner().knowledge().objects;
        for (std::size_t i : candidates)
        {
            const Pose &p = s.object(i).pose;
            if (!scene.workspace.contains({p.x, p.y}))
                return "object '" + scene.movable[i].name + "' left the workspace";
            if (!kappa)
                continue;
            if (objects[i].objectClass == KPMP_OBJECT_CONSTRAINED)
            {
                std::string drift = constrainedDrift(s, i);
                if (!drift.empty())
                    return drift;
            }
            const Reasoner::Touch t = problem_.reasoner().touch(s, i);
            if (t != Reasoner::Touch::None && t != Reasoner::Touch::Allowed)
                return objectTouch(s, i);
        }
        return "";
    }

    std::string PhysicsValidityChecker::brokenTouchRule(const WorldState &s, const std::vector<RobotTouch> &touches) const
    {
        if (problem_.mode() != KPMP_MODE_KAPPA)
            return "";
        for (const RobotTouch &t : touches)
        {
            std::string touch = t.body != problem_.geometry().robot().toolBody() ? linkTouch(s, t.body, t.object)
                                                                                  : objectTouch(s, t.object);
            if (!touch.empty())
                return touch;
        }
        for (std::size_t i : constrained_)
        {
            std::string drift = constrainedDrift(s, i);
            if (!drift.empty())
                return drift;
        }
        return "";
    }

    std::string PhysicsValidityChecker::constrainedDrift(const WorldState &s, std::size_t i) const
    {
        const ObjectKnowledge &o = problem_.reasoner().knowledge().objects[i];
        if (o.objectClass != KPMP_OBJECT_CONSTRAINED)
            return "";
        // A co-mObject moves along its axis: off it by more than the knowledge's tolerances is invalid.
        const Scene &scene = problem_.scene();
        const ReasoningSettings &rs = problem_.reasoner().knowledge().settings;
        const Pose &p = s.object(i).pose, &p0 = scene.movable[i].pose;
        const double axis = p0.theta + (o.axis == MotionAxis::Y ? 0.5 * M_PI : 0.0);
        const double drift = std::fabs(-std::sin(axis) * (p.x - p0.x) + std::cos(axis) * (p.y - p0.y));
        if (drift > rs.driftTolerance)
            return "constrained object '" + scene.movable[i].name + "' drifted off its axis";
        if (std::fabs(std::remainder(p.theta - p0.theta, 2.0 * M_PI)) > rs.rotationTolerance)
            return "constrained object '" + scene.movable[i].name + "' turned";
        return "";
    }

    TouchRulesOnTheWay::TouchRulesOnTheWay(std::shared_ptr<const PhysicsValidityChecker> checker)
      : checker_(std::move(checker))
    {
        for (const ObjectKnowledge &o : checker_->knowledge().objects)
            anyConstrained_ = anyConstrained_ || o.objectClass == KPMP_OBJECT_CONSTRAINED;
    }

    std::string PhysicsValidityChecker::forbiddenTouch(const WorldState &s) const
    {
        std::string touch = robotBodyTouch(s);
        for (std::size_t i = 0; touch.empty() && i < problem_.scene().movable.size(); ++i)
            touch = objectTouch(s, i);
        return touch;
    }

    std::string PhysicsValidityChecker::robotBodyTouch(const WorldState &s) const
    {
        const Scene &scene = problem_.scene();
        const SceneGeometry &g = problem_.geometry();
        const double tolerance = scene.physics.contactTolerance;
        const RobotModel &robot = g.robot();
        const bool kappa = problem_.mode() == KPMP_MODE_KAPPA;
        const double reach = problem_.reasoner().touchReach();
        for (std::size_t b = 0; b < robot.bodyCount(); ++b)
        {
            if (!robot.bodyCollides(b))
                continue;
            const Pose &pose = s.bodies[b].pose;
            const double radius = robot.bodyRadius(b);
            const b2AABB box = shapeBox(robot.bodyShape(b), pose);
            for (std::size_t f = 0; f < scene.fixed.size(); ++f)
                if (!boxesApart(box, g.fixedBox(f), tolerance) &&
                    shapeDistance(robot.bodyShape(b), pose, radius, g.fixedShape(f), scene.fixed[f].pose,
                                            g.fixedRadius(f), tolerance) <= tolerance)
                    return "the robot touches fixed object '" + scene.fixed[f].name + "'";
            // An arm link other than the end effector touches an object only as the tool may
            // (reasoning.link_pushes; off: not at all). A touch is Box2D's (its manifold, as the
            // tool's is in Reasoner::touch).
            if (kappa && b != robot.toolBody())
                for (std::size_t i = 0; i < scene.movable.size(); ++i)
                    if (shapeDistance(robot.bodyShape(b), pose, radius, g.movableShape(i), s.object(i).pose,
                                      g.movableRadius(i), reach) <= reach &&
                        manifoldTouch(robot.bodyShape(b), pose, g.movableShape(i), s.object(i).pose, tolerance))
                    {
                        std::string why = linkTouch(s, b, i);
                        if (!why.empty())
                            return why;
                    }
        }
        return "";
    }

    std::string PhysicsValidityChecker::linkTouch(const WorldState &s, std::size_t body, std::size_t i) const
    {
        if (!problem_.reasoner().knowledge().settings.linkPushes)
            return "a robot link other than the end effector touches '" + problem_.scene().movable[i].name + "'";
        return touchMessage("a robot link", problem_.reasoner().bodyTouch(s, body, i), i);
    }

    std::string PhysicsValidityChecker::objectTouch(const WorldState &s, std::size_t i) const
    {
        if (problem_.mode() != KPMP_MODE_KAPPA)
            return "";
        return touchMessage("the robot", problem_.reasoner().touch(s, i), i);
    }

    std::string PhysicsValidityChecker::touchMessage(const char *who, Reasoner::Touch t, std::size_t i) const
    {
        const std::string &name = problem_.scene().movable[i].name;
        switch (t)
        {
            case Reasoner::Touch::None:
            case Reasoner::Touch::Allowed:
                break;
            case Reasoner::Touch::NotManipulable:
                return std::string(who) + " touches '" + name + "', which the knowledge classifies as fixed";
            case Reasoner::Touch::OutsideRegions:
                return std::string(who) + " touches '" + name + "' outside its active mRegions";
        }
        return "";
    }
}  // namespace kpmp
