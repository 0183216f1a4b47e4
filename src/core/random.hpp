#pragma once
// Seeded randomness that is the same on every platform and compiler (the
// standard library's distributions are not): splitmix64 and what is drawn from it.
#include <cmath>
#include <cstdint>

namespace kpmp
{
    /// splitmix64's output for `x`: nearby inputs give unrelated outputs.
    inline std::uint64_t splitmix64(std::uint64_t x)
    {
        std::uint64_t z = x + 0x9E3779B97F4A7C15ull;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    /// A stream of draws keyed by a 64-bit number (mix a seed and indices into it).
    class RandomStream
    {
    public:
        explicit RandomStream(std::uint64_t key) : state_(splitmix64(key))
        {
        }
        /// Uniform in [0, 1), 53 bits.
        double uniform01()
        {
            state_ += 0x9E3779B97F4A7C15ull;
            return static_cast<double>(splitmix64(state_) >> 11) * (1.0 / 9007199254740992.0);
        }
        double uniform(double lo, double hi)
        {
            return lo + (hi - lo) * uniform01();
        }
        /// Standard normal (Box-Muller, one of its pair).
        double gaussian()
        {
            const double u1 = 1.0 - uniform01();  // (0, 1]: the logarithm stays finite
            const double u2 = uniform01();
            return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
        }

    private:
        std::uint64_t state_;
    };
}  // namespace kpmp
