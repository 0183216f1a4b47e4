#pragma once
// runs.json: a campaign's (or a shard's) runs with its settings, for --merge.
#include <string>
#include <vector>

#include "bench_types.hpp"

namespace cli::bench
{
    void writeRuns(const std::string &path, const Settings &s, const std::vector<RunResult> &results, double seconds);
    /// Appends the runs of `path` to `results`; fills `s` from the first file and checks the
    /// others against it. False with `error` set when the file is unreadable or of another campaign.
    bool readRuns(const std::string &path, Settings &s, std::vector<RunResult> &results, double &seconds,
                  std::string &error);
}  // namespace cli::bench
