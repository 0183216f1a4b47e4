#include "world/rest_index.hpp"

#include <algorithm>

#include "physics/shapes.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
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
    }
}  // namespace kpmp
