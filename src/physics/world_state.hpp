#pragma once
// The dynamic state of every body that moves, independent of OMPL and Box2D:
// body 0 is the robot, body 1 + i is the scene's movable object i.
#include <vector>

#include "core/geometry.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    struct BodyState
    {
        Pose pose;
        double vx = 0.0, vy = 0.0, w = 0.0;
    };

    struct WorldState
    {
        std::vector<BodyState> bodies;

        const BodyState &robot() const
        {
            return bodies[0];
        }
        const BodyState &object(std::size_t i) const
        {
            return bodies[1 + i];
        }
    };

    /// The scene's start: every body at rest at its initial pose.
    inline WorldState startWorldState(const Scene &scene)
    {
        WorldState w;
        w.bodies.assign(1 + scene.movable.size(), BodyState{});
        w.bodies[0].pose = scene.robot.start;
        w.bodies[0].pose.theta = 0.0;  // the disc robot does not rotate
        for (std::size_t i = 0; i < scene.movable.size(); ++i)
            w.bodies[1 + i].pose = scene.movable[i].pose;
        return w;
    }
}  // namespace kpmp
