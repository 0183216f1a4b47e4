#include "stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace cli::bench
{
    namespace
    {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

        /// An index in [0, n): the high bits of one draw scaled, exact for n < 2^32
        /// (std::uniform_int_distribution's algorithm differs between libraries).
        std::size_t draw(std::mt19937 &rng, std::size_t n)
        {
            return static_cast<std::size_t>((static_cast<std::uint64_t>(rng()) * n) >> 32);
        }

        double resampledMedian(std::mt19937 &rng, const std::vector<double> &v, std::vector<double> &scratch)
        {
            scratch.resize(v.size());
            for (double &x : scratch)
                x = v[draw(rng, v.size())];
            return median(scratch);
        }

        /// The p-quantile of sorted values, linear between neighbours.
        double quantile(const std::vector<double> &sorted, double p)
        {
            const double at = p * static_cast<double>(sorted.size() - 1);
            const std::size_t i = static_cast<std::size_t>(at);
            const double f = at - static_cast<double>(i);
            return i + 1 < sorted.size() ? sorted[i] + f * (sorted[i + 1] - sorted[i]) : sorted[i];
        }
    }  // namespace

    double median(std::vector<double> v)
    {
        if (v.empty())
            return kNaN;
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }

    Interval medianRatioInterval(const std::vector<double> &k, const std::vector<double> &b, unsigned resamples,
                                 std::uint32_t seed)
    {
        if (k.empty() || b.empty() || resamples == 0)
            return {kNaN, kNaN};
        std::mt19937 rng(seed);
        std::vector<double> ratios, scratch;
        ratios.reserve(resamples);
        for (unsigned r = 0; r < resamples; ++r)
        {
            const double mk = resampledMedian(rng, k, scratch), mb = resampledMedian(rng, b, scratch);
            if (mb == 0.0)
                return {kNaN, kNaN};
            ratios.push_back(mk / mb);
        }
        std::sort(ratios.begin(), ratios.end());
        return {quantile(ratios, 0.025), quantile(ratios, 0.975)};
    }
}  // namespace cli::bench
