#pragma once
// Where the scene's objects stand at rest: each movable object's box at the scene's pose, grown
// by a slack, in a grid built once per scene, and the pairs of those boxes that overlap (each
// other, or a fixed body's). In a search most objects are never touched: an object that stands
// within the slack of its scene pose, at rest, lies inside its grown box, so what is near it can
// be read from this index without building anything per propagation; only the objects that moved
// are looked at one by one (world/reach.hpp).
#include <algorithm>
#include <cstdint>
#include <cstring>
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
        /// Object i's scene pose, as the index was built from it.
        const Pose &at(std::size_t i) const
        {
            return at_[i];
        }
        /// Is object i, as `s` holds it, at rest exactly at its scene pose (bit for bit)? Whatever is
        /// computed from such objects' poses alone is the same as at load (pressedAtRest()).
        bool atScenePose(std::size_t i, const BodyState &s) const
        {
            return s.vx == 0.0 && s.vy == 0.0 && s.w == 0.0 && std::memcmp(&s.pose, &at_[i], sizeof(Pose)) == 0;
        }
        /// The objects each object's grown box overlaps (both ways round: pairs()), ascending.
        const std::uint32_t *neighboursBegin(std::size_t i) const
        {
            return neighbours_.data() + neighbourStart_[i];
        }
        const std::uint32_t *neighboursEnd(std::size_t i) const
        {
            return neighbours_.data() + neighbourStart_[i + 1];
        }
        /// The fixed bodies whose boxes object i's grown box overlaps (fixedPairs()), ascending.
        const std::uint32_t *fixedNeighboursBegin(std::size_t i) const
        {
            return fixedNeighbours_.data() + fixedNeighbourStart_[i];
        }
        const std::uint32_t *fixedNeighboursEnd(std::size_t i) const
        {
            return fixedNeighbours_.data() + fixedNeighbourStart_[i + 1];
        }
        /// A pair (two objects, or an object and a fixed body) whose shapes, at their scene poses,
        /// Box2D's position solver would press apart, and how deep (pressedDepth, > 0).
        struct Pressed
        {
            std::uint32_t i, j;
            double depth;
        };
        /// Of pairs(), those pressed at the scene poses; at a settled start, none.
        const std::vector<Pressed> &pressedAtRest() const
        {
            return pressedAtRest_;
        }
        /// Of fixedPairs() (j: the fixed body), those pressed at the scene poses.
        const std::vector<Pressed> &pressedOnFixedAtRest() const
        {
            return pressedOnFixedAtRest_;
        }
        /// The objects whose scene pose Box2D's float rounding moves (outOfReach: the pose a body
        /// left out at rest there is read back at differs, bit for bit), ascending; the load puts
        /// objects at rest where it does not (loading/settle_start.hpp), so these are a moving
        /// start's objects, or ones whose read-back did not settle within its passes.
        const std::vector<std::size_t> &roundedAtRest() const
        {
            return roundedAtRest_;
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
        std::vector<std::size_t> neighbourStart_, fixedNeighbourStart_;
        std::vector<std::uint32_t> neighbours_, fixedNeighbours_;
        std::vector<Pressed> pressedAtRest_, pressedOnFixedAtRest_;
        std::vector<std::size_t> roundedAtRest_;
        double largestRadius_ = 0.0;
    };
}  // namespace kpmp
