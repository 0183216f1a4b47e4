#include "world/rest_index.hpp"

#include <algorithm>

#include "physics/shapes.hpp"
#include "world/physics_world.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    namespace
    {
        /// Per object i of `n`, the other ends of `pairs` that name it first (and, `bothWays`,
        /// second), ascending, as `list[start[i] .. start[i + 1])`.
        void lists(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>> &pairs, bool bothWays,
                   std::vector<std::size_t> &start, std::vector<std::uint32_t> &list)
        {
            start.assign(n + 1, 0);
            for (const auto &[i, j] : pairs)
            {
                ++start[i + 1];
                if (bothWays)
                    ++start[j + 1];
            }
            for (std::size_t i = 0; i < n; ++i)
                start[i + 1] += start[i];
            list.resize(start[n]);
            std::vector<std::size_t> fill(start.begin(), start.end() - 1);
            for (const auto &[i, j] : pairs)
            {
                list[fill[i]++] = j;
                if (bothWays)
                    list[fill[j]++] = i;
            }
            for (std::size_t k = 0; k < n; ++k)
                std::sort(list.begin() + static_cast<std::ptrdiff_t>(start[k]),
                          list.begin() + static_cast<std::ptrdiff_t>(start[k + 1]));
        }
    }  // namespace

    RestIndex::RestIndex(const Scene &scene, const SceneGeometry &geometry)
    {
        const std::size_t n = scene.movable.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            at_.push_back(scene.movable[i].pose);
            radius_.push_back(geometry.movableRadius(i));
            largestRadius_ = std::max(largestRadius_, geometry.movableRadius(i));
            b2AABB b = shapeBox(geometry.movableShape(i), scene.movable[i].pose);
            const float slack = static_cast<float>(kSlack);
            b.lowerBound -= b2Vec2(slack, slack);
            b.upperBound += b2Vec2(slack, slack);
            boxes_.push_back(b);
        }
        grid_.build(boxes_);
        for (std::size_t i = 0; i < n; ++i)
        {
            grid_.near(boxes_[i], 0.0f, i + 1, [&](std::size_t j) {
                if (b2TestOverlap(boxes_[i], boxes_[j]))
                    pairs_.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
            });
            for (std::size_t f = 0; f < scene.fixed.size(); ++f)
                if (b2TestOverlap(boxes_[i], geometry.fixedBox(f)))
                    fixedPairs_.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(f));
        }
        // Each object's neighbours, both ways round (a step that moves one object looks at its own).
        lists(n, pairs_, true, neighbourStart_, neighbours_);
        lists(n, fixedPairs_, false, fixedNeighbourStart_, fixedNeighbours_);

        // The pairs pressed at the scene poses, measured as a step's reach bound measures them
        // (bodiesInReach: the shapes' own boxes, skins included, then the manifold's depth).
        for (const auto &[i, j] : pairs_)
        {
            const Pose &pi = scene.movable[i].pose, &pj = scene.movable[j].pose;
            if (!b2TestOverlap(shapeBox(geometry.movableShape(i), pi), shapeBox(geometry.movableShape(j), pj)))
                continue;
            const double d = pressedDepth(geometry.movableShape(i), pi, geometry.movableRadius(i),
                                          geometry.movableShape(j), pj, geometry.movableRadius(j));
            if (d > 0.0)
                pressedAtRest_.push_back({i, j, d});
        }
        for (const auto &[i, f] : fixedPairs_)
        {
            const Pose &pi = scene.movable[i].pose;
            if (!b2TestOverlap(shapeBox(geometry.movableShape(i), pi), geometry.fixedBox(f)))
                continue;
            const double d = pressedDepth(geometry.movableShape(i), pi, geometry.movableRadius(i),
                                          geometry.fixedShape(f), scene.fixed[f].pose, geometry.fixedRadius(f));
            if (d > 0.0)
                pressedOnFixedAtRest_.push_back({i, f, d});
        }
        // A body left out at rest at its scene pose is read back as outOfReach gives it, the
        // velocities' zeros kept: whether that moves it depends on its pose alone.
        for (std::size_t i = 0; i < n; ++i)
            if (!heldAsIs(at_[i], geometry.movableCentre(i)))
                roundedAtRest_.push_back(i);
    }
}  // namespace kpmp
