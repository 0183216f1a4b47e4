#pragma once
// The dynamic state of every body that moves, independent of OMPL and Box2D:
// body 0 is the robot, body 1 + i is the scene's movable object i.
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

        const BodyState &robot() const
        {
            return bodies[0];
        }
        const BodyState &object(std::size_t i) const
        {
            return bodies[1 + i];
        }
    };
}  // namespace kpmp
