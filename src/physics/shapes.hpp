#pragma once
// Box2D shapes from scene shapes, and the distance queries between two posed
// shapes that the reasoning, the validity checker and the load checks use (no
// world is involved in a query).
#include <memory>

#include <box2d/b2_collision.h>
#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "core/geometry.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// A b2Shape from a validated scene shape (the caller owns it).
    std::unique_ptr<b2Shape> makeB2Shape(const Shape &shape);

    inline b2Transform toB2Transform(const Pose &p)
    {
        return b2Transform(b2Vec2(static_cast<float>(p.x), static_cast<float>(p.y)), b2Rot(static_cast<float>(p.theta)));
    }

    /// Radius of the smallest circle about the body origin holding a Box2D shape.
    double shapeRadius(const b2Shape &s);

    struct Closest
    {
        double gap;  ///< as shapeDistance()
        Vec2 onB;    ///< the point of b nearest to a, world frame (valid when gap <= cutoff)
    };

    /// Gap between two shapes (0 when they overlap). Bounding circles (radii
    /// ra, rb) answer first, so far-apart pairs cost no GJK call.
    Closest closestPoints(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb, double rb,
                          double cutoff);
    /// Where two shapes touch, from Box2D's own contact manifold: the normal
    /// (from a into b) and the mean of the contact points, world frame.
    /// `slack` widens a's skin, so shapes that far apart count as touching.
    struct ContactPatch
    {
        bool touching = false;
        Vec2 normal, point;
    };
    ContactPatch contactPatch(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb, double slack);

    /// How far two shapes' skins (Box2D's polygon radius, a circle's radius)
    /// overlap beyond Box2D's linear slop, less a millimetre: above 0, Box2D's
    /// position solver may push the two apart even when neither moves (bodies
    /// pushed together come to rest right at the slop, where its float
    /// manifold and this distance query may disagree in the last bits: the
    /// millimetre keeps them on the safe side). 0 when it cannot.
    double pressedDepth(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb, double rb);

    /// The world box of a posed shape, its skin included (Box2D's own box).
    inline b2AABB shapeBox(const b2Shape &s, const Pose &p)
    {
        b2AABB box;
        s.ComputeAABB(&box, toB2Transform(p), 0);
        return box;
    }

    /// Whether two world boxes lie farther apart than `gap` along x or y. The shapes in them are
    /// then farther apart than `gap` too, so no GJK call need say so: a long wall's bounding
    /// circle holds half a room, its box does not. A tenth of a millimetre more keeps float
    /// rounding on the side of asking GJK.
    inline bool boxesApart(const b2AABB &a, const b2AABB &b, double gap)
    {
        const float g = static_cast<float>(gap + 1e-4);
        return a.lowerBound.x - b.upperBound.x > g || b.lowerBound.x - a.upperBound.x > g ||
               a.lowerBound.y - b.upperBound.y > g || b.lowerBound.y - a.upperBound.y > g;
    }

    inline double shapeDistance(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb,
                                double rb, double cutoff)
    {
        return closestPoints(a, pa, ra, b, pb, rb, cutoff).gap;
    }
}  // namespace kpmp
