#pragma once
// Where the goal is in a world state: a fixed point, or a grasp pose attached
// to an object wherever that object now is.
#include <vector>

#include "physics/world_state.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// Where the tool must be in `w` (heading NaN: any).
    Pose goalPose(const Goal &goal, const WorldState &w);
    /// The tool's distance to its goal in `w`, heading included: at most goal.tolerance exactly
    /// when the tool is at its goal.
    double toolGoalDistance(const Goal &goal, const WorldState &w);
    /// How far placed object `p.objectIndex` is from its place in `w`, its heading error scaled
    /// as the tool's is: at most p.tolerance exactly when it is in its place.
    double placeDistance(const PlaceGoal &p, const WorldState &w);
    /// How far `w` is from the goal. A goal of the tool alone: the tool's distance (as above).
    /// With objects to place: how far each placed object's centre lies beyond its tolerance
    /// (headings scaled likewise), and the tool beyond its own, summed, m: 0 when all are in.
    double goalDistance(const Goal &goal, const WorldState &w);
    /// By how much the placed objects move faster than kPlacedRestSpeed, summed, m/s.
    double placedRestlessness(const Goal &goal, const WorldState &w);
    /// How one object to place ends up in `w`.
    struct PlaceOutcome
    {
        int object = -1;             ///< the object's index
        double error = 0.0;          ///< its centre's distance from its place, m
        double headingError = 0.0;   ///< |heading - wanted|, rad; NaN when any heading will do
        double speed = 0.0;          ///< m/s
        bool inPlace = false;        ///< within its tolerances and at rest (kPlacedRestSpeed)
    };
    /// One outcome per goal.place entry, in its order.
    std::vector<PlaceOutcome> placeOutcomes(const Goal &goal, const WorldState &w);
    /// Is the goal met in `w`: the tool at its goal, every placed object in its place and at rest.
    bool goalReached(const Goal &goal, const WorldState &w);
}  // namespace kpmp
