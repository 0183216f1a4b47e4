#pragma once
// An independent check of a plan: a result's controls (the JSON of a solution
// with its path, as `kpmp plan --json --trace` writes it) re-simulated in a
// scene, which may differ from the one the plan was made in (other masses,
// friction, start poses), in full worlds (every body, no culling), with every
// state judged by the validity rules. It reports per step whether the state
// is valid and how far it departs from the result's own path, the largest
// deviation, and whether the goal is reached.
#include <string>

#include "loading/loaded_scene.hpp"

namespace kpmp
{
    /// Above this a replayed state departs from the result's path: in position, m, and in
    /// heading, rad (a pose the result writes in full: replaying the planner's own world gives 0).
    constexpr double kDepartureTolerance = 1e-4;
    constexpr double kHeadingDepartureTolerance = 1e-4;

    /// The report (JSON, docs/metrics.md "Checking a plan"). Throws kpmp::Error
    /// (KPMP_E_PARSE, KPMP_E_INVALID_ARGUMENT) naming the result's bad field.
    std::string replayReport(const LoadedScene &scene, const std::string &resultJson);
}  // namespace kpmp
