#pragma once
// Robust planning's control sampler for KPIECE1 (which asks the control sampler for a control
// from the state it expands). Once the goal has been reached in one of the worlds (the nominal
// one in it, or a drawn world arrived), what is left is to bring the others in: pushed
// differently, their robots lag or stray, up to a metre from the nominal one on holonomic-push,
// and the same forces move them all alike. So the controls of the target band (the selector
// between steer_share and steer_share + target_share of the rest: uniform for KPIECE1, which
// never aims at a target state) head one of the worlds still on its way, drawn at random,
// straight for the goal as that world sees it. The control is then a control like any other:
// decide() takes a target-band control as it stands, so a path replays without the drawn worlds.
#include <ompl/control/Control.h>

#include "planning/seeded_samplers.hpp"

namespace kpmp
{
    class Problem;

    class StragglerAimedControlSampler : public SeededControlSampler
    {
    public:
        StragglerAimedControlSampler(const ompl::control::ControlSpace *space, std::uint32_t seed,
                                     const Problem &problem)
          : SeededControlSampler(space, seed), problem_(problem)
        {
        }
        void sample(ompl::control::Control *control, const ompl::base::State *state) override;
        void sampleNext(ompl::control::Control *control, const ompl::control::Control *previous,
                        const ompl::base::State *state) override;

    private:
        /// Aims `control` (its target band) at the goal for a drawn world still on its way at
        /// `state`, if the goal has been reached in another.
        void aimAtStraggler(ompl::control::Control *control, const ompl::base::State *state);

        const Problem &problem_;
    };
}  // namespace kpmp
