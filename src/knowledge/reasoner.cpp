#include "knowledge/reasoner.hpp"

#include <algorithm>
#include <cmath>

#include "physics/goal_pose.hpp"

namespace kpmp
{
    namespace
    {
        constexpr double kOccupancyInset = 0.03;  // m
        /// How near the face ahead a body must stand to pin an object a chain pushes:
        /// Box2D's two skins and the contact tolerance, with room to spare.
        constexpr double kPinDepth = 0.05;  // m

        constexpr double kFaceSlack = 0.02;  // m: Box2D's skin and contact overlap
        /// The tool must stand this far inside a face's ends for a touch to count
        /// for that face's region: at a corner it would push the object sideways.
        constexpr double kFaceEndMargin = 0.02;  // m
        /// A touch presses on a face when its contact normal lies within 30 degrees of the face's.
        const double kFaceAlignment = std::cos(M_PI / 6.0);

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

    Reasoner::Reasoner(const Scene &scene, const SceneGeometry &geometry, const ManipulationKnowledge &km,
                       std::shared_ptr<const Routes> routes)
      : scene_(scene), geometry_(geometry), km_(km),
        routes_(routes ? std::move(routes) : std::make_shared<const Routes>(scene, geometry, km))
    {
        // The tool is near a face when it could reach it: what is left of the
        // region's depth once the tool itself is in it.
        nearGap_ = std::max(km.regionDepth - geometry.robotRadius(), 2.0 * scene.physics.contactTolerance);
        // Nearer than this, a touch is decided by Box2D's manifold (physics/shapes.hpp, kManifoldReach).
        touchReach_ = kManifoldReach * (2.0 * b2_polygonRadius + scene.physics.contactTolerance);
        probeReach_ = std::max(nearGap_, touchReach_);
        approachOnly_ = km.settings.approachOnly != 0;  // off under the paper rule (ManipulationKnowledge)
        stillSpeed_ = scene.physics.contactTolerance / scene.physics.propagationStep();
        // Box2D mixes two fixtures' friction as the square root of their product (b2MixFriction):
        // the cone a corner push must keep its line of force in.
        for (std::size_t i = 0; i < km.objects.size(); ++i)
        {
            const bool on = km.settings.chainPushes && km.settings.vertexPushes != 0 &&
                            km.objects[i].manipulatable() && km.objects[i].objectClass != KPMP_OBJECT_CONSTRAINED &&
                            scene.movable[i].shape.type != ShapeType::Circle;
            const double mu = std::sqrt(scene.robot.surfaceFriction * scene.movable[i].surfaceFriction);
            vertexCone_.push_back(on ? std::cos(std::atan(mu)) : -2.0);
        }
        for (const ObjectKnowledge &o : km.objects)
        {
            std::vector<RegionShapes> shapes;
            for (const MRegion &r : o.regions)
            {
                RegionShapes rs;
                rs.room = shrunk(r.polygon);
                if (r.sector)
                {
                    // What pins an object pushed along a chain touches the face ahead: for a
                    // sector, its region.
                    rs.face = rs.room;
                    shapes.push_back(rs);
                    continue;
                }
                // What pins it along a face: a slab a few centimetres deep along that face.
                const Vec2 a = r.faceStart(), b = r.faceEnd();
                const double faceLength = length(b - a);
                const Vec2 along = (1.0 / faceLength) * (b - a);
                const double inset = std::min(kOccupancyInset, 0.25 * faceLength);
                const Vec2 p0 = a + inset * along, p1 = b - inset * along, out = kPinDepth * r.normal;
                rs.face = exactly({p0, p1, p1 + out, p0 + out});
                shapes.push_back(std::move(rs));
            }
            regionShapes_.push_back(std::move(shapes));
        }
    }

    Reasoner::Part Reasoner::exactly(const std::vector<Vec2> &polygon)
    {
        Part part;
        std::vector<b2Vec2> pts;
        Vec2 c{0.0, 0.0};
        for (const Vec2 &v : polygon)
        {
            pts.emplace_back(static_cast<float>(v.x), static_cast<float>(v.y));
            part.radius = std::max(part.radius, length(v));
            c = c + v;
        }
        part.shape.Set(pts.data(), static_cast<int32>(pts.size()));
        part.centre = (1.0 / polygon.size()) * c;
        return part;
    }

    Reasoner::Part Reasoner::shrunk(const std::vector<Vec2> &polygon)
    {
        // Shrunk a little towards its centre: a neighbour merely touching its rim does not occupy it.
        Vec2 c{0.0, 0.0};
        for (const Vec2 &v : polygon)
            c = c + v;
        c = (1.0 / polygon.size()) * c;
        std::vector<Vec2> in;
        for (const Vec2 &v : polygon)
        {
            const Vec2 d = v - c;
            const double len = length(d);
            in.push_back(v - (std::min(kOccupancyInset, 0.4 * len) / len) * d);
        }
        Part part = exactly(in);
        part.centre = c;
        return part;
    }

    bool Reasoner::facesRegion(Vec2 nearestLocal, Vec2 toolLocal, std::size_t object, std::size_t region) const
    {
        const MRegion &r = km_.objects[object].regions[region];
        if (r.sector)
            return insideConvex(r.polygon, nearestLocal, kFaceSlack);
        const Vec2 a = r.faceStart(), e = r.faceEnd() - a;
        const double len = length(e);
        const Vec2 along = (1.0 / len) * e;
        // The tool stands in front of the face, between its ends less a margin:
        // then (the object being convex) what it meets is that face, not a
        // corner or a neighbouring face. (The nearest point itself is no guide
        // once the bodies overlap within Box2D's skin: it is then the midpoint
        // of the two cores.)
        const double t = dot(toolLocal - a, along);
        return dot(toolLocal - a, r.normal) > 0.0 && t > kFaceEndMargin && t < len - kFaceEndMargin;
    }


    int Reasoner::activeFacedRegion(const WorldState &state, std::size_t object, const Closest &c) const
    {
        const Vec2 tool = toLocal(state.object(object).pose, {state.robot().pose.x, state.robot().pose.y});
        for (std::size_t r = 0; r < km_.objects[object].regions.size(); ++r)
            if (facesRegion(c.onB, tool, object, r) && regionActive(state, object, r))
                return static_cast<int>(r);
        return -1;
    }

    bool Reasoner::approaches(const WorldState &state, std::size_t object, std::size_t region, Vec2 nearestLocal) const
    {
        // The gentle range near a face is for the approach: a tool passing the face, or leaving
        // it, will not meet it within the step, and at αF it only crawls past (docs/scene-format.md,
        // "Approach only"). How the two outlines move where they would meet, at the object's point
        // nearest the tool: a body's velocity there, turning included; a circle's outline does
        // not move as it spins, only with its centre.
        const BodyState &tool = state.robot(), &o = state.object(object);
        const Vec2 at = toWorld(o.pose, nearestLocal);
        const b2Vec2 &lc = geometry_.movableCentre(object);
        const Vec2 centre = toWorld(o.pose, {lc.x, lc.y});
        const double toolTurn = geometry_.robotShape().GetType() == b2Shape::e_circle ? 0.0 : tool.w;
        const double objectTurn = geometry_.movableShape(object).GetType() == b2Shape::e_circle ? 0.0 : o.w;
        const Vec2 fromTool = at - Vec2{tool.pose.x, tool.pose.y}, fromCentre = at - centre;
        const Vec2 v{tool.vx - toolTurn * fromTool.y - (o.vx - objectTurn * fromCentre.y),
                     tool.vy + toolTurn * fromTool.x - (o.vy + objectTurn * fromCentre.x)};
        const double speed = length(v);
        if (speed < stillSpeed_)
            return true;  // still: any control may head into the face
        const MRegion &r = km_.objects[object].regions[region];
        // Into a face: against its outward normal. Into a circle: towards its centre from the tool.
        Vec2 inward = rotate(o.pose.theta, Vec2{-r.normal.x, -r.normal.y});
        if (r.sector)
        {
            const Vec2 toCentre = centre - Vec2{tool.pose.x, tool.pose.y};
            const double d = length(toCentre);
            if (d <= 0.0)
                return true;
            inward = (1.0 / d) * toCentre;
        }
        return dot(v, inward) >= kFaceAlignment * speed;  // within the cone of a touch that presses on a face
    }

    bool Reasoner::touchesRegion(Vec2 normalLocal, Vec2 pointLocal, std::size_t object, std::size_t region) const
    {
        const MRegion &r = km_.objects[object].regions[region];
        if (r.sector)
            return insideConvex(r.polygon, pointLocal, kFaceSlack);
        if (-dot(normalLocal, r.normal) < kFaceAlignment)
            return false;  // it presses on another face, or on this one's corner
        const Vec2 a = r.faceStart(), e = r.faceEnd() - a;
        const double len = length(e);
        const double t = dot(pointLocal - a, (1.0 / len) * e);
        return t > kFaceEndMargin && t < len - kFaceEndMargin;
    }

    ContactPatch Reasoner::toolContact(const WorldState &state, std::size_t object) const
    {
        // Box2D's own manifold, as its next collision pass computes it, widened by the contact
        // tolerance: every contact Box2D's solver would act on is a touch, skins and corners
        // included (a distance query calls a corner-to-corner touch no touch).
        return contactPatch(geometry_.robotShape(), state.robot().pose, geometry_.movableShape(object),
                            state.object(object).pose, scene_.physics.contactTolerance);
    }

    int Reasoner::activeTouchedRegion(const WorldState &state, std::size_t object, const ContactPatch &c,
                                      Occupancy *ahead) const
    {
        if (!c.touching)
            return -1;
        const Pose &op = state.object(object).pose;
        const Vec2 normal = rotate(-op.theta, c.normal);
        const Vec2 point = toLocal(op, c.point);
        for (std::size_t r = 0; r < km_.objects[object].regions.size(); ++r)
            if (touchesRegion(normal, point, object, r) && regionActive(state, object, r, ahead))
                return static_cast<int>(r);
        return -1;
    }

    Reasoner::Touch Reasoner::touch(const WorldState &state, std::size_t object) const
    {
        if (robotGap(state, object, touchReach_) > touchReach_)  // far apart: no manifold to compute
            return Touch::None;
        return judged(state, object, toolContact(state, object));
    }

    Reasoner::Touch Reasoner::bodyTouch(const WorldState &state, std::size_t body, std::size_t object) const
    {
        return judged(state, object,
                      contactPatch(geometry_.robot().bodyShape(body), state.bodies[body].pose,
                                   geometry_.movableShape(object), state.object(object).pose,
                                   scene_.physics.contactTolerance));
    }

    Reasoner::Touch Reasoner::judged(const WorldState &state, std::size_t object, const ContactPatch &c) const
    {
        if (!c.touching)
            return Touch::None;
        if (!km_.objects[object].manipulatable())
            return Touch::NotManipulable;
        const Call call;  // here, where the occupancy tests begin: the validity checker asks every object
        if (activeTouchedRegion(state, object, c) >= 0 || vertexPush(state, object, c, nullptr))
            return Touch::Allowed;
        return Touch::OutsideRegions;
    }

    bool Reasoner::vertexPush(const WorldState &state, std::size_t object, const ContactPatch &c,
                              Occupancy *ahead) const
    {
        const double cone = vertexCone_[object];
        if (cone < -1.0 || !c.touching)
            return false;
        const Pose &op = state.object(object).pose;
        // A corner's touch only: one that presses on a face counts for that face's region, and
        // is judged by it (an inactive face region stays off).
        const Vec2 normalLocal = rotate(-op.theta, c.normal), pointLocal = toLocal(op, c.point);
        for (std::size_t r = 0; r < km_.objects[object].regions.size(); ++r)
            if (touchesRegion(normalLocal, pointLocal, object, r))
                return false;
        const b2Vec2 &lc = geometry_.movableCentre(object);
        const Vec2 toCentre = toWorld(op, {lc.x, lc.y}) - c.point;
        const double d = length(toCentre);
        if (d <= 0.0 || dot(c.normal, toCentre) < cone * d)
            return false;  // the line of force passes the centre of mass outside the cone: the object spins
        // An object on its way to its place is pushed along its route, as from a face (pushFollowsRoute).
        for (std::size_t k = 0; k < scene_.goal.place.size(); ++k)
            if (scene_.goal.place[k].objectIndex == static_cast<int>(object) &&
                dot(c.normal, routes_->way(k, {op.x, op.y})) < std::cos(km_.settings.steerCone))
                return false;
        const Occupancy front = vertexAhead(state, object, c.normal);
        if (ahead)
            *ahead = front;
        return !front.blocked;
    }

    Occupancy Reasoner::vertexAhead(const WorldState &state, std::size_t object, Vec2 along) const
    {
        Occupancy occ;
        const Pose &op = state.object(object).pose;
        const Pose moved{op.x + kPinDepth * along.x, op.y + kPinDepth * along.y, op.theta};
        const b2Shape &shape = geometry_.movableShape(object);
        if (!scene_.workspace.contains({moved.x, moved.y}))
            return {true, 0.0};
        // A body the move closes on stands ahead: the move brings the cores nearer and within the
        // two skins (a circle's radius is its skin here). One it only slides along (a wall beside
        // a box pushed through a gap) does not.
        const auto closesOn = [&](const b2Shape &other, const Pose &at) {
            const double after = coreDistance(shape, moved, other, at);
            return after <= shape.m_radius + other.m_radius && after < coreDistance(shape, op, other, at) - 1e-4;
        };
        const b2AABB box = shapeBox(shape, moved);
        for (std::size_t f = 0; f < scene_.fixed.size(); ++f)
            if (!boxesApart(box, geometry_.fixedBox(f), 0.0) &&
                closesOn(geometry_.fixedShape(f), scene_.fixed[f].pose))
                return {true, 0.0};
        const bool clear = forEachNear(state, box, [&](std::size_t m) {
            if (m == object || boxesApart(box, shapeBox(geometry_.movableShape(m), state.object(m).pose), 0.0) ||
                !closesOn(geometry_.movableShape(m), state.object(m).pose))
                return true;
            if (!km_.objects[m].manipulatable() || static_cast<int>(m) == scene_.goal.objectIndex)
                return false;
            // Pushed along in turn, unless it is pinned (the chain rule of occupancy()).
            const Occupancy next = aheadOf(state, m, along, 1);
            if (next.blocked)
                return false;
            occ.pushable += km_.objects[m].pushForce + next.pushable;
            return true;
        });
        if (!clear)
            return {true, 0.0};
        occ.blocked = km_.objects[object].pushForce + occ.pushable > km_.robot.maxForce;
        return occ;
    }

    Kappa Reasoner::reason(const WorldState &state) const
    {
        const Call call;
        const RobotKnowledge &rk = km_.robot;
        Kappa k;
        double pushForce = 0.0;
        thread_local std::vector<std::size_t> near;
        objectsNearTool(state, probeReach_, near);
        for (std::size_t i : near)
        {
            const Closest c = probe(state, i, probeReach_);
            if (c.gap > probeReach_)
                continue;
            // In contact when Box2D would solve a contact between the tool and the object (the
            // validity checker's touch, touch()).
            const ContactPatch patch = c.gap <= touchReach_ ? toolContact(state, i) : ContactPatch{};
            if (patch.touching)
            {
                pushForce += km_.objects[i].pushForce;  // several touched objects are pushed together
                Occupancy ahead;
                const int region = km_.objects[i].manipulatable() ? activeTouchedRegion(state, i, patch, &ahead) : -1;
                const bool vertex = region < 0 && vertexPush(state, i, patch, &ahead);
                if (region >= 0 || vertex)  // what stands ahead of the push is pushed along: its mu*m*g too
                    pushForce += ahead.pushable;
                if (k.contactObject < 0)
                {
                    k.contactObject = static_cast<int>(i);
                    k.contactRegion = region;
                    k.contactVertex = vertex;
                }
                continue;
            }
            if (c.gap > nearGap_ || k.nearObject >= 0 || !km_.objects[i].manipulatable())
                continue;
            const int region = activeFacedRegion(state, i, c);
            if (region >= 0 && (!approachOnly_ || approaches(state, i, static_cast<std::size_t>(region), c.onB)))
            {
                k.nearObject = static_cast<int>(i);
                k.nearRegion = region;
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

    Closest Reasoner::probe(const WorldState &state, std::size_t object, double cutoff) const
    {
        Closest c = closestPoints(geometry_.robotShape(), state.robot().pose, geometry_.robotRadius(),
                                  geometry_.movableShape(object), state.object(object).pose,
                                  geometry_.movableRadius(object), cutoff);
        if (c.gap <= cutoff)  // beyond, nothing reads the point (and most objects lie beyond)
            c.onB = toLocal(state.object(object).pose, c.onB);
        return c;
    }

    double Reasoner::robotGap(const WorldState &state, std::size_t object, double cutoff) const
    {
        return shapeDistance(geometry_.robotShape(), state.robot().pose, geometry_.robotRadius(),
                             geometry_.movableShape(object), state.object(object).pose,
                             geometry_.movableRadius(object), cutoff);
    }
}  // namespace kpmp
