#pragma once
// The options that set up a planner (--planner, --mode, --seed, budgets,
// shortcutting, --param ...), read the same way by every command that plans.
#include <string>
#include <utility>
#include <vector>

#include "kpmp/kpmp.h"

namespace cli
{
    struct PlanOptions
    {
        PlanOptions();
        kpmp_planner_def def;
        std::string planner;
        std::vector<std::pair<std::string, double>> params;
        /// --uncertainty: spreads laid on the scene's (JSON text, read from @FILE), for robust
        /// planning's drawn worlds and a bench's robustness column; empty: the scene's own.
        std::string uncertainty;
    };

    enum class OptionRead
    {
        NotMine,  ///< not a planner option: the command reads it
        Taken,    ///< read (with its value, `i` moved past it)
        Bad       ///< a planner option with a missing or bad value: `error` says which
    };

    /// Reads args[i] if it is a planner option.
    OptionRead readPlanOption(const std::vector<std::string> &args, std::size_t &i, PlanOptions &options,
                              std::string &error);

    /// Creates a planner for `scene` with `options` (its parameters set); a kpmp_status.
    kpmp_status createPlanner(const kpmp_scene *scene, PlanOptions &options, kpmp_planner **out);

    /// The usage lines of the planner options, for a command's --help.
    extern const char *kPlanOptionsUsage;
}  // namespace cli
