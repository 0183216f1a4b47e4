#pragma once
// The statistics the bench summary reports: medians, and how far a ratio of
// two medians can be trusted from ten or thirty seeds.
#include <cstdint>
#include <vector>

namespace cli::bench
{
    /// The median, NaN for no values.
    double median(std::vector<double> v);

    /// A percentile bootstrap interval for median(k) / median(b): both samples
    /// resampled with replacement `resamples` times (independently: a κ run and
    /// a baseline run with the same seed share nothing but the seed), the
    /// ratio's 2.5th and 97.5th percentiles. Deterministic: the resampling draws
    /// from a 32-bit Mersenne Twister seeded with `seed`, the same on every
    /// machine and standard library. NaN bounds when a sample is empty or a
    /// baseline median is 0.
    struct Interval
    {
        double lo, hi;
    };
    Interval medianRatioInterval(const std::vector<double> &k, const std::vector<double> &b,
                                 unsigned resamples = 2000, std::uint32_t seed = 1);
}  // namespace cli::bench
