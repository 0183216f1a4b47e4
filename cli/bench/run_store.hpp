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
        /// Appends `r`, which ended `elapsed` s into the campaign (resumed sessions add up).
        void add(const RunResult &r, double elapsed);
        /// False when the file could not be opened for writing.
        bool open() const { return out_.is_open() && out_.good(); }

    private:
        std::ofstream out_;
    };
    /// The runs of the journal at `path` into `done`, and the campaign's seconds so far; false with
    /// `error` set when it cannot be read or is of another campaign than `s` (naming the settings
    /// that differ).
    bool readJournal(const std::string &path, const Settings &s, std::vector<RunResult> &done, double &seconds,
                     std::string &error);
}  // namespace cli::bench
