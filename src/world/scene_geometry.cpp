#include "world/scene_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace kpmp
{
    SceneGeometry::SceneGeometry(const Scene &scene)
    {
        robot_ = makeRobotModel(scene);
        robotRadius_ = robot_->bodyRadius(robot_->toolBody());
        for (const FixedObject &f : scene.fixed)
        {
            fixed_.push_back(makeB2Shape(f.shape));
            fixedRadius_.push_back(f.shape.boundingRadius());
            fixedBox_.push_back(shapeBox(*fixed_.back(), f.pose));
        }
        for (const MovableObject &m : scene.movable)
        {
            movable_.push_back(makeB2Shape(m.shape));
            movableRadius_.push_back(m.shape.boundingRadius());
            b2MassData md;
            movable_.back()->ComputeMass(&md, 1.0f);
            movableCentre_.push_back(md.center);
            // An impulse at r from the centre of mass that brings the contact
            // point to speed u moves a point p at most |u| (1 + |r| |p - r| /
            // (g^2 + |r|^2)), g the radius of gyration; over |r| <= rho and
            // |p - r| <= 2 rho that is at most 1 + rho / g. Without restitution
            // (kpmp's fixtures have none) the contact point is never faster than
            // its pusher's.
            const double rho = movableRadius_.back() + std::hypot(md.center.x, md.center.y);
            const double g2 = (md.I - md.mass * md.center.LengthSquared()) / md.mass;
            movableSpeedFactor_.push_back(1.0 + rho / std::sqrt(std::max(g2, 1e-12)));
        }
        rest_ = std::make_unique<RestIndex>(scene, *this);
    }
}  // namespace kpmp
