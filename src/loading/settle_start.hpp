#pragma once
// A scene's start at rest in full physics. A scene file may place bodies
// inside each other's contact skin (a box a few millimetres from a wall):
// Box2D's position solver then moves them on its own, in every propagation
// that simulates them and in none that leaves them out, so a plan would hold
// only for kpmp's culled stepping. At load the start is simulated with every
// body and the robot held, a second at a time, until no point of an object
// (its origin's move plus its turn times its radius) moves more than
// kSettledMove in one second; the objects' poses become where they
// came to rest. A scene whose objects never come to rest is refused. A start
// in motion (a velocity given) is taken as it is. Either way each object at rest
// is put where Box2D holds a body at rest (its pose on Box2D's floats: what a
// step of the world of every body reads back), so that a step that leaves it
// out leaves it at its scene pose, bit for bit.
#include <string>

#include "scene/scene.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    /// Under this, in one second of physics with the robot at rest, the start is at rest, m.
    constexpr double kSettledMove = 1e-5;
    /// Seconds of physics a start may take to come to rest.
    constexpr int kSettleSeconds = 10;

    struct SettleReport
    {
        double largestMove = 0.0;  ///< how far a point of the farthest-moved object went to rest, m
        int object = -1;           ///< which (-1: nothing moved beyond Box2D's float rounding)
    };

    /// Does any body of the start move (a velocity or a joint rate)? Such a start
    /// is a moment of a live world, not a layout: it is taken as it is, unsettled.
    bool startsMoving(const Scene &scene);

    /// Settles `scene`'s movable objects in place (their poses change when
    /// they move, and `geometry`'s rest index is built again where they rest, so that an object
    /// still there is read as at rest exactly at its pose). Throws KPMP_E_SCENE naming the object
    /// that does not come to rest.
    SettleReport settleStart(Scene &scene, SceneGeometry &geometry);

    /// Largest distance any object moves in `seconds` of full physics from the
    /// scene's start with the robot at rest (the load's own check, for tests).
    double restlessness(const Scene &scene, const SceneGeometry &geometry, double seconds);
}  // namespace kpmp
