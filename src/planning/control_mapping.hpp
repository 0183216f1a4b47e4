#pragma once
// How a sampled control becomes a force. Every OMPL control planner samples
// controls differently (KPIECE1 sampleNext, RRT/EST/PDST/SyclopRRT sampleTo,
// SyclopEST sample(c, state), SST sample(c) with no state at all), so the
// state-dependent range cannot live in a sampler. Instead a control is a
// direction and a normalised magnitude in [0, 1], and the propagator maps the
// magnitude into the range the reasoning process gives for the state being
// propagated. Every planner thereby gets the kappa range.
#include "core/geometry.hpp"
#include "knowledge/reasoner.hpp"

namespace kpmp
{
    constexpr unsigned int kControlDirection = 0;  ///< radians, [-pi, pi]
    constexpr unsigned int kControlMagnitude = 1;  ///< [0, 1]

    /// What one propagation step applies, and why.
    struct StepDecision
    {
        Vec2 force;
        Kappa kappa;  ///< location class and range in force
    };

    inline Vec2 forceFromControl(const ControlRange &range, double direction, double magnitude)
    {
        const double f = range.min + magnitude * (range.max - range.min);
        return {f * std::cos(direction), f * std::sin(direction)};
    }
}  // namespace kpmp
