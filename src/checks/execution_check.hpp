#pragma once
// Executing a plan in a world that is not kpmp's: given the state an executor
// measured at some step of a solution, the rest of the plan's controls are
// re-simulated from it in full worlds (every body), judged by the validity
// rules of the plan's mode, and compared with the plan's own states: does it
// still reach the goal, and where does the world depart from the plan?
#include "loading/live_state.hpp"
#include "paths/solution.hpp"

namespace kpmp
{
    struct ExecutionCheck
    {
        bool reachesGoal = false;   ///< some state from the measured one on lies in the goal region
        bool valid = true;          ///< every re-simulated state obeys the rules
        long long firstInvalid = -1;  ///< solution step index of the first invalid state; -1: none
        long long departsAt = -1;     ///< first step after which the tool or an object is farther than the tolerance
        double startDeviation = 0.0;  ///< the measured state against the plan's at the step, m
        double maxDeviation = 0.0;    ///< the largest along the rest, m
        double goalDistance = 0.0;    ///< at the end, m
        std::size_t steps = 0;        ///< re-simulated
    };

    /// The robot's and objects' world state that `state` gives in `scene` (the objects `scene`
    /// has must be in its world). Throws KPMP_E_INVALID_ARGUMENT naming what does not fit.
    WorldState worldStateIn(const LoadedScene &scene, const LiveState &state);

    /// The robot's bodies that `state` gives in `scene` (the objects at the scene's start).
    WorldState robotStateIn(const LoadedScene &scene, const LiveState &state);

    /// How far the tool and the objects of two states of one scene lie apart: the largest centre distance, m.
    double placeDeviation(const WorldState &a, const WorldState &b);

    /// The rest of `solution` (planned on `scene`) from its step `stepIndex` on, from `measured`.
    ExecutionCheck checkFrom(const LoadedScene &scene, const Solution &solution, std::size_t stepIndex,
                             const WorldState &measured, double tolerance);
}  // namespace kpmp
