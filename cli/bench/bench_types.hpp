#pragma once
// The data of a benchmark: what was run and what each run gave.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kpmp/kpmp.h"

namespace cli::bench
{
    struct RunSpec
    {
        std::size_t scene = 0;  ///< index into the loaded scenes
        std::string planner;
        std::string mode;  ///< "kappa", "plain" or "plain-narrow"
        std::uint32_t seed = 1;
    };

    struct RunResult
    {
        std::size_t index = 0;  ///< the run's place in the whole campaign (shards keep it)
        RunSpec spec;
        bool ok = false;  ///< the library answered (an error is recorded in `error`)
        std::string error;
        kpmp_metrics m{};  ///< what kpmp_solution_metrics gave (run_fields.hpp lists what is recorded)
        kpmp_robustness robustness{};  ///< the solved plan in fresh drawn worlds (--robustness; samples 0: not asked)
        std::vector<double> stepPower;     ///< power of each step along the path, W
        std::vector<double> stepDuration;  ///< duration of each step, s (kappa holds free-space steps longer)
    };

    struct Settings
    {
        std::vector<std::string> scenePaths, sceneNames, planners, modes;
        int runs = 10;
        double timeLimit = 20.0;
        std::size_t maxPropagations = 0;  ///< the work budget per run; 0: the time limit alone
        std::vector<std::pair<std::string, double>> params;  ///< planner parameters (--param), for every planner that has them
        std::uint32_t seed = 1;
        int threads = 1;
        unsigned searchThreads = 1;  ///< searches racing within each run
        kpmp_shortcut_cost shortcutCost = KPMP_SHORTCUT_DURATION;  ///< what each run's shortcutting lowers
        long long shortcutBudget = 0;  ///< as kpmp_planner_def.shortcut_budget: 0 default, < 0 off
        std::string out;
        std::size_t shard = 0, shards = 1;  ///< run the shard-th (1-based) of `shards` disjoint slices
        std::size_t robustnessWorlds = 0;   ///< --robustness: each solved plan played in this many drawn worlds
        std::string uncertainty;            ///< --uncertainty: spreads laid on the scenes' (JSON text)
        std::vector<std::string> merge;     ///< --merge: shard folders to join
    };

    /// The configuration label used in logs, tables and charts: "kappa-kpiece".
    inline std::string label(const std::string &mode, const std::string &planner)
    {
        return mode + "-" + planner;
    }
}  // namespace cli::bench
