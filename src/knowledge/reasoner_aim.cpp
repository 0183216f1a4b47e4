// Where the knowledge steers the search: the direction a directed control
// sampler aims (at the active region best placed for a push towards the
// goal, or the object to place next), and which object of goal.place is next.
#include "knowledge/reasoner.hpp"

#include <algorithm>
#include <cmath>

#include "physics/goal_pose.hpp"

namespace kpmp
{
    template <typename Alignment>
    Vec2 Reasoner::bestRegionCentre(const WorldState &state, std::size_t object, const Alignment &alignment,
                                    Vec2 none) const
    {
        const Pose &op = state.object(object).pose;
        double bestAlign = -2.0;
        Vec2 centreOfBest = none;
        for (std::size_t r = 0; r < km_.objects[object].regions.size(); ++r)
        {
            if (!regionActive(state, object, r))
                continue;
            const double align = alignment(r);
            if (align > bestAlign)
            {
                bestAlign = align;
                centreOfBest = toWorld(op, regionShapes_[object][r].room.centre);
            }
        }
        return centreOfBest;
    }

    double Reasoner::aim(const WorldState &state, const Kappa &kappa, double selector, Vec2 goal) const
    {
        const Call call;
        const Pose &tool = state.robot().pose;
        const auto heading = [&](Vec2 to) { return std::atan2(to.y - tool.y, to.x - tool.x); };
        const auto pushDirection = [&](int object, int region) {
            const Vec2 n = km_.objects[static_cast<std::size_t>(object)].regions[static_cast<std::size_t>(region)].normal;
            const double th = state.object(static_cast<std::size_t>(object)).pose.theta;
            return std::atan2(-(std::sin(th) * n.x + std::cos(th) * n.y), -(std::cos(th) * n.x - std::sin(th) * n.y));
        };
        // Pushing the object to place: along its route, within the cone of the region's push.
        const int placing = nextToPlace(state);
        const auto towardsPlace = [&](int object, int region) {
            const double push = pushDirection(object, region);
            if (object != placing)
                return push;
            const Pose &o = state.object(static_cast<std::size_t>(object)).pose;
            const Vec2 way = routes_->way(placeOf(object), {o.x, o.y});
            const double wanted = std::atan2(way.y, way.x);
            const double off = std::remainder(wanted - push, 2.0 * M_PI);
            return push + std::clamp(off, -km_.settings.steerCone, km_.settings.steerCone);
        };
        // An object already in its place is let go: the tool backs away from it, so the object
        // comes to rest there (a push from its region would carry it on, out of the place).
        const auto awayFrom = [&](int object) {
            const Pose &o = state.object(static_cast<std::size_t>(object)).pose;
            return std::atan2(tool.y - o.y, tool.x - o.x);
        };
        const Vec2 from{tool.x, tool.y};
        // With a tool route, the goal the tool heads for is a point a little way down it. On the way
        // to the object to place, the same, while the object is still where the way leads (within
        // its radius of its start) and the tool is not yet beside it (within its radius and two
        // region depths, where the projection tells sides apart): there the errand is aimed at.
        bool approaching = false;
        std::size_t placeIndex = 0;
        if (placing >= 0 && routes_->hasApproach())
        {
            placeIndex = placeOf(placing);
            const Pose &o = state.object(static_cast<std::size_t>(placing)).pose;
            const double r = geometry_.movableRadius(static_cast<std::size_t>(placing));
            const Vec2 at{o.x, o.y};
            approaching = length(at - routes_->approachEnd(placeIndex)) <= r &&
                          length(at - from) > r + geometry_.robotRadius() + 2.0 * km_.regionDepth;
        }
        const bool routed = (placing < 0 && routes_->hasTool()) || approaching;
        if (routed)
        {
            const Vec2 w = approaching ? routes_->approachWay(placeIndex, from) : routes_->toolWay(from);
            const double lookahead = approaching ? routes_->approachLookahead() : routes_->toolLookahead();
            if (length(w) > 0.0)
                goal = from + std::min(length(goal - from), lookahead) * w;
        }
        // Where object i stands along the way tool -> goal: its centre's share `t` of the way,
        // and whether it is within reach of the way's line (an object there is in the way).
        const Vec2 way = goal - from;
        const double wayLength2 = dot(way, way);
        const auto besideTheWay = [&](std::size_t i, double &t) {
            if (wayLength2 <= 0.0)
                return false;
            const Vec2 c{state.object(i).pose.x, state.object(i).pose.y};
            t = dot(c - from, way) / wayLength2;
            const Vec2 foot = from + t * way;
            return length(c - foot) <= geometry_.movableRadius(i) + geometry_.robotRadius() + km_.regionDepth;
        };
        // Near or touching an object the route does not lead into, the goal's share of the
        // directed controls goes on along the route instead of pushing it: it is gone round.
        if (routed && selector < 0.5 * km_.settings.steerShare)
        {
            const int object = kappa.location == KPMP_LOCATION_CONTACT       ? kappa.contactObject
                               : kappa.location == KPMP_LOCATION_INTERACTION ? kappa.nearObject
                                                                             : -1;
            double t = 0.0;
            if (object >= 0 && !(besideTheWay(static_cast<std::size_t>(object), t) && t > 0.0))
                return heading(goal);
        }
        if (kappa.location == KPMP_LOCATION_CONTACT && kappa.contactRegion >= 0)
            return inPlace(state, kappa.contactObject) ? awayFrom(kappa.contactObject)
                                                       : towardsPlace(kappa.contactObject, kappa.contactRegion);
        if (kappa.location == KPMP_LOCATION_CONTACT && kappa.contactVertex)
        {
            // A corner push: through the centre of mass, where it stays stable.
            const std::size_t i = static_cast<std::size_t>(kappa.contactObject);
            const b2Vec2 &lc = geometry_.movableCentre(i);
            return inPlace(state, kappa.contactObject) ? awayFrom(kappa.contactObject)
                                                       : heading(toWorld(state.object(i).pose, {lc.x, lc.y}));
        }
        if (kappa.location == KPMP_LOCATION_INTERACTION)
            return inPlace(state, kappa.nearObject) ? awayFrom(kappa.nearObject)
                                                    : towardsPlace(kappa.nearObject, kappa.nearRegion);
        if (selector < 0.5 * km_.settings.steerShare)
            return heading(goal);
        // An object in the way: its centre within reach of the segment tool -> goal, and between them.
        // Such a centre (a pose's origin) lies within that reach of the segment, and within the
        // object's radius of its box: inside the segment's box grown by the largest reach and the
        // largest radius again. Only the objects that may stand there are looked at, in index order.
        int best = -1;
        double bestT = 1.0;  // only objects between the tool and the goal stand in the way
        const double largest = geometry_.rest().largestRadius();
        const float grow = static_cast<float>(2.0 * largest + geometry_.robotRadius() + km_.regionDepth + 0.01);
        const b2AABB wayBox{b2Vec2(static_cast<float>(std::min(from.x, goal.x)) - grow,
                                static_cast<float>(std::min(from.y, goal.y)) - grow),
                         b2Vec2(static_cast<float>(std::max(from.x, goal.x)) + grow,
                                static_cast<float>(std::max(from.y, goal.y)) + grow)};
        forEachNear(state, wayBox, [&](std::size_t i) {
            if (!km_.objects[i].manipulatable() || static_cast<int>(i) == scene_.goal.objectIndex ||
                static_cast<int>(i) == placing)
                return true;
            double t = 0.0;
            if (besideTheWay(i, t) && t > 0.0 && t < bestT)
            {
                best = static_cast<int>(i);
                bestT = t;
            }
            return true;
        });
        if (best < 0)
            return heading(goal);
        // Of its active regions, the one whose push points most along the way to the goal.
        const std::size_t i = static_cast<std::size_t>(best);
        const double toGoal = heading(goal);
        return heading(bestRegionCentre(state, i, [&](std::size_t r) {
            return std::cos(pushDirection(best, static_cast<int>(r)) - toGoal);
        }, goal));
    }


    int Reasoner::nextToPlace(const WorldState &state) const
    {
        for (const PlaceGoal &p : scene_.goal.place)
            if (placeDistance(p, state) > p.tolerance)
                return p.objectIndex;
        return -1;
    }

    bool Reasoner::inPlace(const WorldState &state, int object) const
    {
        for (const PlaceGoal &p : scene_.goal.place)
            if (p.objectIndex == object)
                return placeDistance(p, state) <= p.tolerance;
        return false;
    }

    std::size_t Reasoner::placeOf(int object) const
    {
        for (std::size_t k = 0; k < scene_.goal.place.size(); ++k)
            if (scene_.goal.place[k].objectIndex == object)
                return k;
        return 0;  // not reached: callers pass an object goal.place lists
    }

    Vec2 Reasoner::errand(const WorldState &state) const
    {
        const Call call;
        const int placing = nextToPlace(state);
        if (placing < 0)
        {
            if (scene_.goal.forTool)
            {
                const Pose g = goalPose(scene_.goal, state);
                return {g.x, g.y};
            }
            return {state.robot().pose.x, state.robot().pose.y};  // all placed: nowhere to go
        }
        // The active region whose push points most along the object's route; its centre is where to go.
        const std::size_t i = static_cast<std::size_t>(placing);
        const Pose &op = state.object(i).pose;
        const Vec2 way = routes_->way(placeOf(placing), {op.x, op.y});
        return bestRegionCentre(state, i, [&](std::size_t r) {
            const Vec2 n = km_.objects[i].regions[r].normal;  // the face's outward normal: the push is against it
            return dot(rotate(op.theta, Vec2{-n.x, -n.y}), way);
        }, {op.x, op.y});
    }
}  // namespace kpmp
