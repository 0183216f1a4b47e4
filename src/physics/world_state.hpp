#pragma once
// The dynamic state of every body that moves, independent of OMPL and Box2D:
// the robot's bodies first (robotBodies of them, `tool` among them), then the
// scene's movable objects in file order.
#include <vector>

#include "core/geometry.hpp"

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
        std::size_t robotBodies = 1;  ///< bodies the robot owns, at the front
        std::size_t tool = 0;         ///< the robot body that may push objects

        /// The robot's tool: the disc, the car's chassis, the arm's end effector.
        const BodyState &robot() const
        {
            return bodies[tool];
        }
        const BodyState &object(std::size_t i) const
        {
            return bodies[robotBodies + i];
        }
        BodyState &object(std::size_t i)
        {
            return bodies[robotBodies + i];
        }
        std::size_t objectCount() const
        {
            return bodies.size() - robotBodies;
        }
    };
}  // namespace kpmp
