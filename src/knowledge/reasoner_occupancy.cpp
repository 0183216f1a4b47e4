// The reasoning process's view of what stands in an object's way: whether a
// region's room is free to stand in, whether a push from it would drive the
// object into something it cannot move (followed through chains of pushable
// neighbours), and so which regions are active in a state (docs/scene-format.md,
// "Chain pushes").
#include "knowledge/reasoner.hpp"

#include <algorithm>
#include <cmath>

#include "physics/goal_pose.hpp"

namespace kpmp
{
    namespace
    {
        /// How many neighbours deep a chain push is followed (docs/scene-format.md).
        constexpr int kMaxChainDepth = 4;
        /// A neighbour's face takes a push when the push lies within 45 degrees of its inward normal.
        const double kChainAlignment = std::sqrt(0.5);
    }  // namespace

    Occupancy Reasoner::occupancy(const WorldState &state, std::size_t object, std::size_t region) const
    {
        const Call call;
        return occupancy(state, object, region, 0, Extent::Region);
    }

    Occupancy Reasoner::pushedInto(const WorldState &state, std::size_t object, std::size_t region) const
    {
        const int opposite = km_.objects[object].regions[region].opposite;
        if (opposite < 0)
            return {};
        // The paper's rule: whatever occupies the opposite region. The chain rule: what the object
        // would be pressed into, within a few centimetres of its face ahead; a body farther off
        // (the back of a bay half a metre away) leaves room to push, and is met, and judged, when
        // the object reaches it.
        return occupancy(state, object, static_cast<std::size_t>(opposite), 0,
                         km_.settings.chainPushes ? Extent::Face : Extent::Region);
    }

    Occupancy Reasoner::occupancy(const WorldState &state, std::size_t object, std::size_t region, int depth,
                                  Extent extent) const
    {
        Occupancy occ;
        const Pose &op = state.object(object).pose;
        const RegionShapes &rs = regionShapes_[object][region];
        // The region: where the robot would stand. The face: what the object touches there.
        const Part &part = extent == Extent::Region ? rs.room : rs.face;
        const b2PolygonShape &shape = part.shape;
        const double radius = part.radius;
        // The region leaves the workspace: nothing can stand there.
        for (int i = 0; i < shape.m_count; ++i)
            if (!scene_.workspace.contains(toWorld(op, {shape.m_vertices[i].x, shape.m_vertices[i].y})))
            {
                occ.blocked = true;
                return occ;
            }
        const b2AABB box = shapeBox(shape, op);
        for (std::size_t f = 0; f < scene_.fixed.size(); ++f)
            if (!boxesApart(box, geometry_.fixedBox(f), 0.0) &&
                shapeDistance(shape, op, radius, geometry_.fixedShape(f), scene_.fixed[f].pose, geometry_.fixedRadius(f),
                              0.0) <= 0.0)
            {
                occ.blocked = true;
                return occ;
            }
        // What stands in the region is pushed along the region's outward normal.
        const Vec2 along = rotate(op.theta, km_.objects[object].regions[region].normal);
        const bool clear = forEachNear(state, box, [&](std::size_t m) {
            if (m == object || shapeDistance(shape, op, radius, geometry_.movableShape(m), state.object(m).pose,
                                             geometry_.movableRadius(m), 0.0) > 0.0)
                return true;
            // A neighbour that can itself be pushed along leaves the region
            // usable (a chain push); a fixed, too heavy or goal-carrying one
            // does not, nor one that is pinned: what stands ahead of it blocks
            // in turn, to kMaxChainDepth neighbours (beyond, it blocks).
            const bool pushable = km_.settings.chainPushes && km_.objects[m].manipulatable() &&
                                  static_cast<int>(m) != scene_.goal.objectIndex && depth < kMaxChainDepth;
            const Occupancy ahead = pushable ? aheadOf(state, m, along, depth + 1) : Occupancy{true, 0.0};
            if (ahead.blocked)
                return false;
            occ.pushable += km_.objects[m].pushForce + ahead.pushable;
            return true;
        });
        if (!clear)
        {
            occ.blocked = true;
            return occ;
        }
        // Pushing the object and what stands there together must be within the
        // robot's force; beyond it the neighbour blocks as in the paper's rule.
        if (km_.objects[object].pushForce + occ.pushable > km_.robot.maxForce)
            occ.blocked = true;
        return occ;
    }

    Occupancy Reasoner::aheadOf(const WorldState &state, std::size_t object, Vec2 along, int depth) const
    {
        // The region of `object` a push along `along` comes from: the one whose
        // push direction (its face's inward normal) lies nearest to it; what
        // stands in the region opposite is what the object is pushed into.
        const ObjectKnowledge &o = km_.objects[object];
        const double th = state.object(object).pose.theta;
        int from = -1;
        double best = kChainAlignment;
        for (std::size_t r = 0; r < o.regions.size(); ++r)
        {
            const double push = -dot(rotate(th, o.regions[r].normal), along);
            if (push > best)
            {
                best = push;
                from = static_cast<int>(r);
            }
        }
        // No face takes the push (a constrained object pushed across its axis): pinned.
        if (from < 0 || o.regions[static_cast<std::size_t>(from)].opposite < 0)
            return {true, 0.0};
        return occupancy(state, object, static_cast<std::size_t>(o.regions[static_cast<std::size_t>(from)].opposite),
                         depth, Extent::Face);
    }

    bool Reasoner::regionActive(const WorldState &state, std::size_t object, std::size_t region,
                                Occupancy *ahead) const
    {
        const Call call;
        return regionActive(state, object, region, occupancy(state, object, region), ahead);
    }

    bool Reasoner::regionActive(const WorldState &state, std::size_t object, std::size_t region,
                                const Occupancy &standing, Occupancy *ahead) const
    {
        // Blocked regions are switched off, and so are their opposites: pushing
        // from there would drive the object into whatever blocks the other side.
        if (standing.blocked)
            return false;
        // Pushing from here drives the object into what stands ahead: allowed
        // unless that blocks (occupancy() counts the force it takes).
        const Occupancy into = pushedInto(state, object, region);
        if (ahead)
            *ahead = into;
        if (!into.blocked)
            return true;
        // An object on its way to its place may be pushed on along its route though something
        // blocks ahead: that lies beyond, where the route leads (the back of a bay, the wall a
        // place stands by), and the route keeps clear of it.
        return pushFollowsRoute(state, object, region);
    }

    bool Reasoner::pushFollowsRoute(const WorldState &state, std::size_t object, std::size_t region) const
    {
        for (std::size_t k = 0; k < scene_.goal.place.size(); ++k)
        {
            const PlaceGoal &p = scene_.goal.place[k];
            if (p.objectIndex != static_cast<int>(object) || placeDistance(p, state) <= p.tolerance)
                continue;
            const Pose &o = state.object(object).pose;
            const Vec2 n = km_.objects[object].regions[region].normal;  // outward: the push is against it
            const Vec2 push = rotate(o.theta, Vec2{-n.x, -n.y});
            return dot(push, routes_->way(k, {o.x, o.y})) >= std::cos(km_.settings.steerCone);
        }
        return false;
    }

    RegionActivity Reasoner::regions(const WorldState &state, std::size_t object) const
    {
        const Call call;
        const std::size_t n = km_.objects[object].regions.size();
        RegionActivity a;
        a.occupied.resize(n);
        a.active.resize(n);
        for (std::size_t r = 0; r < n; ++r)
        {
            const Occupancy occ = occupancy(state, object, r);
            a.occupied[r] = occ.blocked || occ.pushable > 0.0;
            a.active[r] = regionActive(state, object, r, occ);
            a.constrained = a.constrained || !a.active[r];
        }
        a.constrained = a.constrained || km_.objects[object].objectClass == KPMP_OBJECT_CONSTRAINED;
        return a;
    }
}  // namespace kpmp
