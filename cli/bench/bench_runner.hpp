#pragma once
#include <vector>

#include "bench_types.hpp"
#include "kpmp/kpmp.h"

namespace cli::bench
{
    /// Runs every spec on `threads` threads, each run with its own planner
    /// (and so its own worlds) on the shared, read-only scenes. Results come
    /// back in spec order; a run's result depends only on its spec. Prints a
    /// progress line on stderr.
    std::vector<RunResult> runAll(const std::vector<RunSpec> &specs, const std::vector<const kpmp_scene *> &scenes,
                                  double timeLimit, int threads);
}  // namespace cli::bench
