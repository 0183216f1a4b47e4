#pragma once
// Samplers whose random streams are seeded from the planner's seed rather
// than from OMPL's process-wide seed generator, so that a solve's result does
// not depend on what other planners in the process (or on other threads) did.
#include <atomic>
#include <mutex>
#include <cstdint>

#include <ompl/base/StateSampler.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace kpmp
{
    /// Held wherever kpmp constructs OMPL objects that own an ompl::RNG: while
    /// the process-wide seed generator is re-seeded and a planner is built, while
    /// a problem's state space is set up, and while a sampler is made. Every
    /// RNG draws a seed from that generator when constructed; streams we can
    /// reach are re-seeded locally, and the lock keeps the draws of those we
    /// cannot (OMPL's private ones) from depending on other threads.
    std::recursive_mutex &rngConstructionMutex();

    /// Hands out a distinct, reproducible seed per sampler allocation.
    class SeedSequence
    {
    public:
        explicit SeedSequence(std::uint32_t seed) : seed_(seed)
        {
        }
        std::uint32_t next();

    private:
        std::uint32_t seed_;
        std::atomic<std::uint32_t> counter_{0};
    };

    class SeededControlSampler : public ompl::control::RealVectorControlUniformSampler
    {
    public:
        SeededControlSampler(const ompl::control::ControlSpace *space, std::uint32_t seed)
          : ompl::control::RealVectorControlUniformSampler(space)
        {
            rng_.setLocalSeed(seed);
        }
    };

    /// Uniform over the whole compound space (each body's pose and velocity).
    class SeededStateSampler : public ompl::base::StateSampler
    {
    public:
        SeededStateSampler(const ompl::base::StateSpace *space, std::uint32_t seed);
        void sampleUniform(ompl::base::State *state) override;
        void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
        void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

    private:
        ompl::base::StateSamplerPtr inner_;  // OMPL's compound sampler, re-seeded
    };
}  // namespace kpmp
