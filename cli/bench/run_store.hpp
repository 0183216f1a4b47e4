#pragma once
// runs.json: a campaign's (or a shard's) runs with its settings, for --merge.
#include <fstream>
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

    /// runs.journal: each run appended as one line the moment it ends (the first line the
    /// campaign's settings), so a campaign cut short loses none of its finished runs and
    /// `kpmp bench --resume` runs only the others.
    class Journal
    {
    public:
        /// A new journal for the campaign `s` at `path`, or (append) the one a resumed campaign goes on with.
        Journal(const std::string &path, const Settings &s, bool append);
        void add(const RunResult &r);

    private:
        std::ofstream out_;
    };
    /// The runs of the journal at `path` into `done`; false with `error` set when it cannot be
    /// read or is of another campaign than `s` (naming the settings that differ).
    bool readJournal(const std::string &path, const Settings &s, std::vector<RunResult> &done, std::string &error);
}  // namespace cli::bench
