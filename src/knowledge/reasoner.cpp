#include "knowledge/reasoner.hpp"

#include <algorithm>
#include <cmath>

namespace kpmp
{
    namespace
    {
        constexpr double kOccupancyInset = 0.03;  // m

        constexpr double kFaceSlack = 0.02;  // m: Box2D's skin and contact overlap

        /// Inside a convex counter-clockwise polygon, or within `slack` of it.
        bool insideConvex(const std::vector<Vec2> &poly, Vec2 p, double slack)
        {
            for (std::size_t i = 0; i < poly.size(); ++i)
            {
                const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
                if (cross(e, p - poly[i]) < -slack * length(e))
                    return false;
            }
            return true;
        }
    }  // namespace

    Reasoner::Reasoner(const Scene &scene, const SceneGeometry &geometry, const ManipulationKnowledge &km)
      : scene_(scene), geometry_(geometry), km_(km)
    {
        // The tool is near a face when it could reach it: what is left of the
        // region's depth once the tool itself is in it.
        nearGap_ = std::max(km.regionDepth - geometry.robotRadius(), 2.0 * scene.physics.contactTolerance);
        for (const ObjectKnowledge &o : km.objects)
        {
            std::vector<b2PolygonShape> shapes;
            std::vector<double> radii;
            for (const MRegion &r : o.regions)
            {
                Vec2 c{0.0, 0.0};
                for (const Vec2 &v : r.polygon)
                    c = c + v;
                c = (1.0 / r.polygon.size()) * c;
                std::vector<b2Vec2> pts;
                double radius = 0.0;
                for (const Vec2 &v : r.polygon)
                {
                    const Vec2 d = v - c;
                    const double len = length(d);
                    const Vec2 in = v - (std::min(kOccupancyInset, 0.4 * len) / len) * d;
                    pts.emplace_back(static_cast<float>(in.x), static_cast<float>(in.y));
                    radius = std::max(radius, length(in));
                }
                b2PolygonShape s;
                s.Set(pts.data(), static_cast<int32>(pts.size()));
                shapes.push_back(s);
                radii.push_back(radius);
            }
            occupancyShapes_.push_back(std::move(shapes));
            occupancyRadius_.push_back(std::move(radii));
        }
    }

    double Reasoner::robotGap(const WorldState &state, std::size_t object, double cutoff) const
    {
        return shapeDistance(geometry_.robotShape(), state.robot().pose, geometry_.robotRadius(),
                                       geometry_.movableShape(object), state.object(object).pose,
                                       geometry_.movableRadius(object), cutoff);
    }

    Closest Reasoner::probe(const WorldState &state, std::size_t object, double cutoff) const
    {
        Closest c =
            closestPoints(geometry_.robotShape(), state.robot().pose, geometry_.robotRadius(),
                                   geometry_.movableShape(object), state.object(object).pose,
                                   geometry_.movableRadius(object), cutoff);
        c.onB = toLocal(state.object(object).pose, c.onB);
        return c;
    }

    bool Reasoner::facesRegion(Vec2 nearestLocal, std::size_t object, std::size_t region) const
    {
        return insideConvex(km_.objects[object].regions[region].polygon, nearestLocal, kFaceSlack);
    }

    bool Reasoner::regionOccupied(const WorldState &state, std::size_t object, std::size_t region) const
    {
        const Pose &op = state.object(object).pose;
        const b2PolygonShape &shape = occupancyShapes_[object][region];
        const double radius = occupancyRadius_[object][region];
        // The region leaves the workspace: nothing can stand there.
        for (int i = 0; i < shape.m_count; ++i)
            if (!scene_.workspace.contains(toWorld(op, {shape.m_vertices[i].x, shape.m_vertices[i].y})))
                return true;
        for (std::size_t f = 0; f < scene_.fixed.size(); ++f)
            if (shapeDistance(shape, op, radius, geometry_.fixedShape(f), scene_.fixed[f].pose,
                                        geometry_.fixedRadius(f), 0.0) <= 0.0)
                return true;
        for (std::size_t m = 0; m < scene_.movable.size(); ++m)
            if (m != object && shapeDistance(shape, op, radius, geometry_.movableShape(m),
                                                       state.object(m).pose, geometry_.movableRadius(m), 0.0) <= 0.0)
                return true;
        return false;
    }

    bool Reasoner::regionActive(const WorldState &state, std::size_t object, std::size_t region) const
    {
        // Blocked regions are switched off, and so are their opposites: pushing
        // from there would drive the object into whatever blocks the other side.
        if (regionOccupied(state, object, region))
            return false;
        const int opposite = km_.objects[object].regions[region].opposite;
        return opposite < 0 || !regionOccupied(state, object, static_cast<std::size_t>(opposite));
    }

    RegionActivity Reasoner::regions(const WorldState &state, std::size_t object) const
    {
        const std::size_t n = km_.objects[object].regions.size();
        RegionActivity a;
        a.occupied.resize(n);
        a.active.resize(n);
        for (std::size_t r = 0; r < n; ++r)
            a.occupied[r] = regionOccupied(state, object, r);
        for (std::size_t r = 0; r < n; ++r)
        {
            const int opp = km_.objects[object].regions[r].opposite;
            a.active[r] = !a.occupied[r] && (opp < 0 || !a.occupied[static_cast<std::size_t>(opp)]);
            a.constrained = a.constrained || !a.active[r];
        }
        a.constrained = a.constrained || km_.objects[object].objectClass == KPMP_OBJECT_CONSTRAINED;
        return a;
    }

    bool Reasoner::contactAllowed(const WorldState &state, std::size_t object) const
    {
        if (!km_.objects[object].manipulatable())
            return false;
        const Vec2 at = probe(state, object, nearGap_).onB;
        for (std::size_t r = 0; r < km_.objects[object].regions.size(); ++r)
            if (facesRegion(at, object, r) && regionActive(state, object, r))
                return true;
        return false;
    }

    Reasoner::Touch Reasoner::touch(const WorldState &state, std::size_t object) const
    {
        const double tolerance = scene_.physics.contactTolerance;
        if (robotGap(state, object, tolerance) > tolerance)
            return Touch::None;
        const Closest c = probe(state, object, nearGap_);
        if (!km_.objects[object].manipulatable())
            return Touch::NotManipulable;
        for (std::size_t r = 0; r < km_.objects[object].regions.size(); ++r)
            if (facesRegion(c.onB, object, r) && regionActive(state, object, r))
                return Touch::Allowed;
        return Touch::OutsideRegions;
    }

    Kappa Reasoner::reason(const WorldState &state) const
    {
        const RobotKnowledge &rk = km_.robot;
        const double tolerance = scene_.physics.contactTolerance;
        Kappa k;
        double pushForce = 0.0;
        for (std::size_t i = 0; i < km_.objects.size(); ++i)
        {
            const Closest c = probe(state, i, nearGap_);
            const double gap = c.gap;
            if (gap > nearGap_)
                continue;
            if (gap <= tolerance)
            {
                if (k.contactObject < 0)
                    k.contactObject = static_cast<int>(i);
                pushForce += km_.objects[i].pushForce;  // several touched objects are pushed together
                continue;
            }
            if (k.nearObject >= 0 || !km_.objects[i].manipulatable())
                continue;
            for (std::size_t r = 0; r < km_.objects[i].regions.size(); ++r)
                if (facesRegion(c.onB, i, r) && regionActive(state, i, r))
                {
                    k.nearObject = static_cast<int>(i);
                    k.nearRegion = static_cast<int>(r);
                    break;
                }
        }
        if (k.contactObject >= 0)
        {
            k.location = KPMP_LOCATION_CONTACT;
            k.range = {rk.forceMin + pushForce, rk.forceMax + pushForce};
        }
        else if (k.nearObject >= 0)
        {
            k.location = KPMP_LOCATION_INTERACTION;
            k.range = {km_.alpha * rk.forceMin, km_.alpha * rk.forceMax};
        }
        else
        {
            k.location = KPMP_LOCATION_MOVE;
            k.range = {rk.forceMin, rk.forceMax};
        }
        k.range.min = std::min(k.range.min, rk.maxForce);
        k.range.max = std::min(k.range.max, rk.maxForce);
        return k;
    }
}  // namespace kpmp
