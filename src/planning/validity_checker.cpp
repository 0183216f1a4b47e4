#include "planning/validity_checker.hpp"

#include <cmath>

namespace kpmp
{
    bool PhysicsValidityChecker::isValid(const ompl::base::State *state) const
    {
        if (!si_->satisfiesBounds(state))
            return false;
        thread_local WorldState scratch;
        problem_.space().read(state, scratch);
        return whyInvalid(scratch).empty();
    }

    std::string PhysicsValidityChecker::whyInvalid(const WorldState &s) const
    {
        const Scene &scene = problem_.scene();
        const SceneGeometry &g = problem_.geometry();
        const double tolerance = scene.physics.contactTolerance;
        const BodyState &robot = s.robot();
        if (std::hypot(robot.vx, robot.vy) > scene.robot.maxSpeed)
            return "the robot is faster than robot.max_speed";
        for (std::size_t f = 0; f < scene.fixed.size(); ++f)
            if (SceneGeometry::distance(g.robotShape(), robot.pose, scene.robot.radius, g.fixedShape(f),
                                        scene.fixed[f].pose, g.fixedRadius(f), tolerance) <= tolerance)
                return "the robot touches fixed object '" + scene.fixed[f].name + "'";
        const bool kappa = problem_.mode() == KPMP_MODE_KAPPA;
        for (std::size_t i = 0; i < scene.movable.size(); ++i)
        {
            const Pose &p = s.object(i).pose;
            if (!scene.workspace.contains({p.x, p.y}))
                return "object '" + scene.movable[i].name + "' left the workspace";
            if (!kappa || problem_.reasoner().robotGap(s, i, tolerance) > tolerance ||
                problem_.reasoner().contactAllowed(s, i))
                continue;
            if (!problem_.reasoner().knowledge().objects[i].manipulatable())
                return "the robot touches '" + scene.movable[i].name + "', which the knowledge classifies as fixed";
            return "the robot touches '" + scene.movable[i].name + "' outside its active mRegions";
        }
        return "";
    }
}  // namespace kpmp
