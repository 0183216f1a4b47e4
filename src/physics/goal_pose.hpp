#pragma once
// Where the goal is in a world state: a fixed point, or a grasp pose attached
// to an object wherever that object now is.
#include "physics/world_state.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// Where the tool must be in `w` (heading NaN: any).
    Pose goalPose(const Goal &goal, const WorldState &w);
    /// The tool's distance to the goal in `w`, heading included: at most
    /// goal.tolerance exactly when the goal is reached.
    double goalDistance(const Goal &goal, const WorldState &w);
}  // namespace kpmp
