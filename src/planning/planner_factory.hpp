#pragma once
// OMPL control planners by name.
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "planning/problem.hpp"

namespace kpmp
{
    /// The names accepted everywhere (C ABI, CLI, scene files).
    const std::vector<std::string> &plannerNames();
    bool isPlannerName(const std::string &name);

    struct PlannerParameters
    {
        double goalBias = -1.0;  ///< < 0: the planner's default
        int gridCells = 12;      ///< SyCLoP's decomposition, cells per side
        double selectionRadius = -1.0, pruningRadius = -1.0;  ///< SST; < 0: OMPL's defaults
    };

    /// A configured, not yet set-up planner.
    ompl::base::PlannerPtr makePlanner(const std::string &name, const Problem &problem, const PlannerParameters &p);
}  // namespace kpmp
