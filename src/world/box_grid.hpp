#pragma once
// A uniform grid over a set of world boxes, rebuilt in O(n) for each state, that answers
// "which boxes come within `gap` of this one" by the cells they cover: the reach bound asks
// it for pressed pairs and for the objects a pushed object can reach, so its cost follows
// what is near, not the scene's size.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <box2d/b2_collision.h>

namespace kpmp
{
    class BoxGrid
    {
    public:
        /// Indexes `boxes` (kept by reference until the next build). The cell side is twice the
        /// boxes' mean extent, widened so that there are at most about 4 cells a box.
        void build(const std::vector<b2AABB> &boxes);

        /// Calls `f(j)` once for every box j >= `from` whose box may lie within `gap` of `box` (a
        /// superset: every box that does, and some that do not), in the order of the cells
        /// scanned. Inlined, with `f`, into the hot loops that ask it. It changes nothing, so
        /// threads may ask one grid at once: a box spanning several cells is reported from the
        /// first of them the scan meets (the corner of its cells and the query's that lies lowest).
        template <typename F>
        [[gnu::always_inline]] inline void near(const b2AABB &box, float gap, std::size_t from, F &&f) const
        {
            if (boxes_ == nullptr || boxes_->empty())
                return;
            if (nx_ == 1 && ny_ == 1)  // one cell: every box, once each
            {
                for (std::size_t j = from; j < boxes_->size(); ++j)
                    f(j);
                return;
            }
            const int x0 = cellX(box.lowerBound.x - gap), x1 = cellX(box.upperBound.x + gap);
            const int y0 = cellY(box.lowerBound.y - gap), y1 = cellY(box.upperBound.y + gap);
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                {
                    const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
                                          static_cast<std::size_t>(x);
                    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
                    {
                        const std::uint32_t j = items_[k];
                        if (j < from || x != std::max(x0, firstX_[j]) || y != std::max(y0, firstY_[j]))
                            continue;
                        f(static_cast<std::size_t>(j));
                    }
                }
        }

    private:
        /// Up to this many boxes the grid is one cell.
        static constexpr std::size_t kOneCell = 16;
        /// The cell column of x, clamped to the grid (inlined: near() and build() ask it per box).
        int cellX(float x) const
        {
            return nx_ == 1 ? 0 : std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, nx_ - 1);
        }
        int cellY(float y) const
        {
            return ny_ == 1 ? 0 : std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, ny_ - 1);
        }

        const std::vector<b2AABB> *boxes_ = nullptr;
        float x0_ = 0.0f, y0_ = 0.0f, cell_ = 1.0f;
        int nx_ = 1, ny_ = 1;
        std::vector<std::uint32_t> start_, items_;
        std::vector<int> firstX_, firstY_;  ///< per box: the first cell it covers (its lowest corner's)
    };
}  // namespace kpmp
