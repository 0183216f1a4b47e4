#include "world/scene_geometry.hpp"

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
        }
        for (const MovableObject &m : scene.movable)
        {
            movable_.push_back(makeB2Shape(m.shape));
            movableRadius_.push_back(m.shape.boundingRadius());
            b2MassData md;
            movable_.back()->ComputeMass(&md, 1.0f);
            movableCentre_.push_back(md.center);
        }
    }
}  // namespace kpmp
