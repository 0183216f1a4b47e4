#pragma once
// The knowledge-aware state propagator: q_{t+1} = f(q_t, u_t(kappa_t)), with
// kappa_t = xi(K_M, q_t) evaluated on the state being propagated and f a fresh
// Box2D world built from that state (so a propagation never depends on what
// was simulated before it).
#include <ompl/control/StatePropagator.h>

#include "planning/problem.hpp"

namespace kpmp
{
    class KnowledgePropagator : public ompl::control::StatePropagator
    {
    public:
        explicit KnowledgePropagator(const ompl::control::SpaceInformationPtr &si, const Problem &problem)
          : ompl::control::StatePropagator(si), problem_(problem)
        {
        }
        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override;
        bool canPropagateBackward() const override
        {
            return false;
        }

    private:
        const Problem &problem_;
    };
}  // namespace kpmp
