#pragma once
// Seeded randomness that is the same on every platform and compiler (the
// standard library's distributions are not): splitmix64, uniform draws from it, and
// the normal distribution's function and quantile to turn them into Gaussian ones.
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

    private:
        std::uint64_t state_;
    };

    /// The standard normal distribution function.
    inline double normalCdf(double x)
    {
        return 0.5 * std::erfc(-x / std::sqrt(2.0));
    }

    /// Its inverse, for p in (0, 1) (clamped into it): Acklam's rational approximation, then one
    /// Halley step on normalCdf, to about 1e-15.
    inline double normalQuantile(double p)
    {
        p = std::fmin(std::fmax(p, 1e-300), 1.0 - 0x1p-53);
        static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                   1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
        static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                   6.680131188771972e+01,  -1.328068155288572e+01};
        static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                   -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
        static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                   3.754408661907416e+00};
        const double low = 0.02425;
        double x;
        if (p < low || p > 1.0 - low)
        {
            const double q = std::sqrt(-2.0 * std::log(p < low ? p : 1.0 - p));
            x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
                ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
            if (p > 1.0 - low)
                x = -x;
        }
        else
        {
            const double q = p - 0.5, r = q * q;
            x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
                (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
        }
        const double e = normalCdf(x) - p;
        const double u = e * std::sqrt(2.0 * M_PI) * std::exp(0.5 * x * x);
        return x - u / (1.0 + 0.5 * x * u);
    }
}  // namespace kpmp
