#pragma once
// Re-simulates a path's controls from the start state through a problem of
// its own (its own space information, propagator and fresh Box2D worlds),
// recording every propagation step: what an executor of the plan would see.
#include <vector>

#include "loading/loaded_scene.hpp"
#include "paths/solution.hpp"

namespace kpmp
{
    class Problem;

    struct Replay
    {
        std::vector<WorldState> states;   ///< one per step, plus the start
        std::vector<StepRecord> steps;
        std::vector<std::size_t> segmentEnds;  ///< index into states where each segment ends
    };

    Replay replayPath(const LoadedScene &scene, kpmp_mode mode, const std::vector<Segment> &segments);
    /// The same through `problem` (fresh worlds all the same: a step depends on its start state only);
    /// `fullWorld`: every step in a world of every body (no culling); `from`: a start of the
    /// caller's (an executor's measured state) instead of the scene's.
    Replay replayPath(const Problem &problem, const std::vector<Segment> &segments, bool fullWorld = false,
                      const WorldState *from = nullptr);

    /// Full physics as the judge: every propagation of a replayed path run
    /// again from its own start state in a world of every body (no culling),
    /// and the largest deviation from the path's next state.
    double fullWorldDeviation(const Problem &problem, const std::vector<Segment> &segments, const Replay &replay);

    /// Largest coordinate difference between two world states.
    double stateDeviation(const WorldState &a, const WorldState &b);
}  // namespace kpmp
