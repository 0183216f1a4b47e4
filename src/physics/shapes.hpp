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

    /// Box2D's skin around a shape's core: a polygon's radius (b2_polygonRadius); a circle has none
    /// beyond its own radius.
    inline double skin(const b2Shape &s)
    {
        return s.m_type == b2Shape::e_polygon ? s.m_radius : 0.0;
    }

    struct Closest
    {
        double gap;  ///< as shapeDistance()
        Vec2 onB;    ///< the point of b nearest to a, world frame (valid when gap <= cutoff)
    };

    /// Gap between two shapes, skins included (0 when they overlap), and b's nearest point, by GJK.
    Closest nearestPoints(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb);

    /// Gap between two shapes, skins included (0 when they overlap). Bounding circles (radii
    /// ra, rb, grown by the skins when they leave them out) answer first, so far-apart pairs cost
    /// no GJK call; inline, as the loops over every object that ask it mostly meet such pairs.
    inline Closest closestPoints(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb,
                                 double rb, double cutoff)
    {
        // Answered from the centres, squared (no hypot). The skins count (the distance below
        // includes them): a bounding radius that leaves a polygon's skin out would call a touch
        // through the skin no touch.
        ra += skin(a);
        rb += skin(b);
        const double dx = pa.x - pb.x, dy = pa.y - pb.y, reach = cutoff + ra + rb;
        const double d2 = dx * dx + dy * dy;
        if (reach < 0.0 || d2 > reach * reach)
            return {std::sqrt(d2) - ra - rb, {pb.x, pb.y}};
        return nearestPoints(a, pa, b, pb);
    }
    /// Where two shapes touch, from Box2D's own contact manifold: the normal
    /// (from a into b) and the mean of the contact points, world frame.
    /// `slack` widens a's skin, so shapes that far apart count as touching.
    struct ContactPatch
    {
        bool touching = false;
        Vec2 normal, point;
    };
    ContactPatch contactPatch(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb, double slack);

    /// How far apart, in units of the skins (and the contact tolerance, where it widens them), two
    /// shapes' cores may stand while Box2D's manifold still holds a point: its separating axis is
    /// a face's normal, which at a square corner shows the cores sqrt 2 times nearer than they are,
    /// more at sharper corners. Three covers corners to 70 degrees off a face's normal; beyond it
    /// no manifold is computed (pressedDepth, Reasoner::touchReach).
    constexpr double kManifoldReach = 3.0;

    /// Would Box2D's collision pass give the two posed shapes manifold points, that is a contact
    /// its solver acts on (with a's skin widened by `slack`)? This is Box2D's own test, not the
    /// distance: at corners its manifold holds points while the skins are still apart.
    inline bool manifoldTouch(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb, double slack)
    {
        return contactPatch(a, pa, b, pb, slack).touching;
    }
    /// The same at bodies' own transforms, with no slack: exactly Box2D's next collision pass.
    bool manifoldTouch(const b2Shape &a, const b2Transform &xa, const b2Shape &b, const b2Transform &xb);

    /// How far Box2D's position solver may push two resting shapes apart: the deepest point of
    /// their contact manifold (Box2D's own, so a corner pressed into a corner counts as its
    /// solver sees it, not as the distance between the cores does) beyond Box2D's linear slop,
    /// plus a millimetre (the manifold's float world points and the solver's own in the last
    /// bits). 0 when it cannot: no point deeper than the slop. `ra` and `rb` are bounding radii
    /// of the cores; pairs farther apart than they allow for answer first.
    double pressedDepth(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb, double rb);

    /// Distance between two shapes' cores (without Box2D's skins: a circle's core is its centre),
    /// 0 when they overlap. Always one GJK call.
    double coreDistance(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb);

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
