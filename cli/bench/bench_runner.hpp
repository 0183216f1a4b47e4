#pragma once
#include <functional>
#include <vector>

#include "bench_types.hpp"
#include "kpmp/kpmp.h"

namespace cli::bench
{
    /// Runs every spec on `settings.threads` threads, each run with its own
    /// planner (and so its own worlds) on the shared, read-only scenes, within
    /// the settings' time limit and work budget. Results come back in spec
    /// order; a run's result depends only on its spec (and, when the time limit
    /// ends it rather than the budget, on the machine's speed). Prints a
    /// progress line on stderr. `done` (when given) is called with each spec's place and its result
    /// the moment the run ends, one call at a time.
    std::vector<RunResult> runAll(const std::vector<RunSpec> &specs, const std::vector<const kpmp_scene *> &scenes,
                                  const Settings &settings,
                                  const std::function<void(std::size_t, RunResult &)> &done = {});
}  // namespace cli::bench
