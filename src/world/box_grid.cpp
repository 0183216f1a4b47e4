#include "world/box_grid.hpp"

#include <algorithm>
#include <cmath>

namespace kpmp
{
    void BoxGrid::build(const std::vector<b2AABB> &boxes)
    {
        boxes_ = &boxes;
        const std::size_t n = boxes.size();
        if (n == 0)
            return;
        if (n <= kOneCell)
        {
            // So few boxes that scanning them all costs less than sorting them into cells.
            nx_ = ny_ = 1;
            return;
        }
        b2AABB all = boxes[0];
        double extent = 0.0;
        for (const b2AABB &b : boxes)
        {
            all.Combine(b);
            extent += std::max(b.upperBound.x - b.lowerBound.x, b.upperBound.y - b.lowerBound.y);
        }
        const double width = all.upperBound.x - all.lowerBound.x, height = all.upperBound.y - all.lowerBound.y;
        // Twice the mean extent, so a box covers few cells; no smaller than makes about 4 cells a
        // box, so that clearing and scanning the cells stays O(n).
        const double cell = std::max({2.0 * extent / static_cast<double>(n), std::sqrt(width * height / (4.0 * n)), 1e-3});
        cell_ = static_cast<float>(cell);
        x0_ = all.lowerBound.x;
        y0_ = all.lowerBound.y;
        nx_ = std::max(1, static_cast<int>(std::ceil(width / cell)) + 1);
        ny_ = std::max(1, static_cast<int>(std::ceil(height / cell)) + 1);
        const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
        start_.assign(cells + 1, 0);
        // Counting sort of (cell, box): counts, prefix sums, then the boxes in cell order.
        for (const b2AABB &b : boxes)
            for (int y = cellY(b.lowerBound.y); y <= cellY(b.upperBound.y); ++y)
                for (int x = cellX(b.lowerBound.x); x <= cellX(b.upperBound.x); ++x)
                    ++start_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x) + 1];
        for (std::size_t c = 0; c < cells; ++c)
            start_[c + 1] += start_[c];
        items_.resize(start_[cells]);
        thread_local std::vector<std::uint32_t> fill;  // each cell's next free slot
        fill.assign(cells, 0);
        firstX_.resize(n);
        firstY_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const b2AABB &b = boxes[i];
            firstX_[i] = cellX(b.lowerBound.x);
            firstY_[i] = cellY(b.lowerBound.y);
            for (int y = cellY(b.lowerBound.y); y <= cellY(b.upperBound.y); ++y)
                for (int x = cellX(b.lowerBound.x); x <= cellX(b.upperBound.x); ++x)
                {
                    const std::size_t c =
                        static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
                    items_[start_[c] + fill[c]++] = static_cast<std::uint32_t>(i);
                }
        }
    }

}  // namespace kpmp
