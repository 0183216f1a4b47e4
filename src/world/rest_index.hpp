#pragma once
// Where the scene's objects stand at rest: each movable object's box at the scene's pose, grown
// by a slack, in a grid built once per scene, and the pairs of those boxes that overlap (each
// other, or a fixed body's). In a search most objects are never touched: an object that stands
// within the slack of its scene pose, at rest, lies inside its grown box, so what is near it can
// be read from this index without building anything per propagation; only the objects that moved
// are looked at one by one (world/reach.hpp).
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <box2d/b2_collision.h>

#include "physics/world_state.hpp"
#include "scene/scene.hpp"
#include "world/box_grid.hpp"

namespace kpmp
{
    class SceneGeometry;

    class RestIndex
    {
    public:
        /// How far an object may stand from its scene pose (its farthest point) and still be read
        /// from the index, m.
        static constexpr double kSlack = 0.02;

        RestIndex(const Scene &scene, const SceneGeometry &geometry);
        RestIndex(const RestIndex &) = delete;
        RestIndex &operator=(const RestIndex &) = delete;

        /// Is object i, as `s` holds it, at rest within the slack of its scene pose (so its box lies
        /// inside box(i))?
        bool holds(std::size_t i, const BodyState &s) const
        {
            if (s.vx != 0.0 || s.vy != 0.0 || s.w != 0.0)
                return false;
            const Pose &p = at_[i];
            const double dx = s.pose.x - p.x, dy = s.pose.y - p.y, turn = s.pose.theta - p.theta;
            // Every point of it has moved at most this far along either axis; less a margin for
            // the float rounding of Box2D's boxes.
            return std::max(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy) + (turn < 0 ? -turn : turn) * radius_[i] <=
                   kSlack - 1e-4;
        }
        /// Object i's box at its scene pose, skins included, grown by the slack.
        const b2AABB &box(std::size_t i) const
        {
            return boxes_[i];
        }
        const BoxGrid &grid() const
        {
            return grid_;
        }
        /// The pairs of objects (i < j) whose grown boxes overlap.
        const std::vector<std::pair<std::uint32_t, std::uint32_t>> &pairs() const
        {
            return pairs_;
        }
        /// The pairs (object, fixed body) whose grown and fixed boxes overlap.
        const std::vector<std::pair<std::uint32_t, std::uint32_t>> &fixedPairs() const
        {
            return fixedPairs_;
        }
        /// The largest bounding radius of a movable object (about its origin), m.
        double largestRadius() const
        {
            return largestRadius_;
        }

    private:
        std::vector<Pose> at_;
        std::vector<double> radius_;
        std::vector<b2AABB> boxes_;
        BoxGrid grid_;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_, fixedPairs_;
        double largestRadius_ = 0.0;
    };
}  // namespace kpmp
