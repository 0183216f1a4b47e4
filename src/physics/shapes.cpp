#include "physics/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kpmp
{
    std::unique_ptr<b2Shape> makeB2Shape(const Shape &shape)
    {
        if (shape.type == ShapeType::Circle)
        {
            auto c = std::make_unique<b2CircleShape>();
            c->m_radius = static_cast<float>(shape.radius);
            return c;
        }
        std::vector<b2Vec2> points;
        for (const Vec2 &v : shape.outline())
            points.emplace_back(static_cast<float>(v.x), static_cast<float>(v.y));
        auto p = std::make_unique<b2PolygonShape>();
        p->Set(points.data(), static_cast<int32>(points.size()));
        return p;
    }

    double shapeRadius(const b2Shape &s)
    {
        if (s.m_type == b2Shape::e_circle)
            return s.m_radius;
        const auto &p = static_cast<const b2PolygonShape &>(s);
        double r = 0.0;
        for (int i = 0; i < p.m_count; ++i)
            r = std::max(r, static_cast<double>(p.m_vertices[i].Length()));
        return r + p.m_radius;
    }

    namespace
    {
        /// Box2D's distance query (GJK) between two posed shapes, with their skins or between cores.
        b2DistanceOutput gjk(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb, bool withSkins)
        {
            b2DistanceInput in;
            in.proxyA.Set(&a, 0);
            in.proxyB.Set(&b, 0);
            in.transformA = toB2Transform(pa);
            in.transformB = toB2Transform(pb);
            in.useRadii = withSkins;
            b2SimplexCache cache;
            cache.count = 0;
            b2DistanceOutput out;
            b2Distance(&out, &cache, &in);
            return out;
        }

        /// Box2D's manifold between two shapes at two transforms, a's skin grown by `grow`; the
        /// world manifold too when `wm` is given. Box2D's normal points from its first shape to
        /// its second: `sign` is -1 when the pair was swapped (a circle and a polygon).
        b2Manifold collide(const b2Shape &a, const b2Transform &xa, const b2Shape &b, const b2Transform &xb, float grow,
                           b2WorldManifold *wm, float &sign)
        {
            b2PolygonShape polyA, polyB;
            b2CircleShape circleA, circleB;
            const bool aCircle = a.m_type == b2Shape::e_circle, bCircle = b.m_type == b2Shape::e_circle;
            if (aCircle)
                circleA = static_cast<const b2CircleShape &>(a);
            else
                polyA = static_cast<const b2PolygonShape &>(a);
            if (bCircle)
                circleB = static_cast<const b2CircleShape &>(b);
            else
                polyB = static_cast<const b2PolygonShape &>(b);
            (aCircle ? circleA.m_radius : polyA.m_radius) += grow;
            b2Manifold m;
            sign = 1.0f;
            if (!aCircle && !bCircle)
            {
                b2CollidePolygons(&m, &polyA, xa, &polyB, xb);
                if (wm)
                    wm->Initialize(&m, xa, polyA.m_radius, xb, polyB.m_radius);
            }
            else if (!aCircle)
            {
                b2CollidePolygonAndCircle(&m, &polyA, xa, &circleB, xb);
                if (wm)
                    wm->Initialize(&m, xa, polyA.m_radius, xb, circleB.m_radius);
            }
            else if (!bCircle)
            {
                b2CollidePolygonAndCircle(&m, &polyB, xb, &circleA, xa);
                if (wm)
                    wm->Initialize(&m, xb, polyB.m_radius, xa, circleA.m_radius);
                sign = -1.0f;
            }
            else
            {
                b2CollideCircles(&m, &circleA, xa, &circleB, xb);
                if (wm)
                    wm->Initialize(&m, xa, circleA.m_radius, xb, circleB.m_radius);
            }
            return m;
        }
    }  // namespace

    ContactPatch contactPatch(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb, double slack)
    {
        b2WorldManifold wm;
        float sign = 1.0f;
        const b2Manifold m =
            collide(a, toB2Transform(pa), b, toB2Transform(pb), static_cast<float>(slack), &wm, sign);
        ContactPatch patch;
        if (m.pointCount == 0)
            return patch;
        patch.touching = true;
        patch.normal = {sign * wm.normal.x, sign * wm.normal.y};
        for (int i = 0; i < m.pointCount; ++i)
            patch.point = patch.point + (1.0 / m.pointCount) * Vec2{wm.points[i].x, wm.points[i].y};
        return patch;
    }

    bool manifoldTouch(const b2Shape &a, const b2Transform &xa, const b2Shape &b, const b2Transform &xb)
    {
        float sign = 1.0f;
        return collide(a, xa, b, xb, 0.0f, nullptr, sign).pointCount > 0;
    }

    double pressedDepth(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb, double rb)
    {
        const double reach = ra + rb + kManifoldReach * (skin(a) + skin(b));
        const double dx = pa.x - pb.x, dy = pa.y - pb.y;
        if (dx * dx + dy * dy >= reach * reach)  // on the hot path: no hypot
            return 0.0;
        b2WorldManifold wm;
        float sign = 1.0f;
        const b2Manifold m = collide(a, toB2Transform(pa), b, toB2Transform(pb), 0.0f, &wm, sign);
        double deepest = 0.0;  // the most negative separation, skins included
        for (int i = 0; i < m.pointCount; ++i)
            deepest = std::min(deepest, static_cast<double>(wm.separations[i]));
        constexpr double kSafety = 0.001;  // m
        const double depth = -deepest - b2_linearSlop + kSafety;
        return m.pointCount > 0 ? std::max(depth, 0.0) : 0.0;
    }

    double coreDistance(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb)
    {
        return gjk(a, pa, b, pb, false).distance;
    }

    Closest nearestPoints(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb)
    {
        const b2DistanceOutput out = gjk(a, pa, b, pb, true);
        return {out.distance, {out.pointB.x, out.pointB.y}};
    }
}  // namespace kpmp
