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

    /// A configured, not yet set-up planner. `goalBias` < 0 keeps the planner's default.
    ompl::base::PlannerPtr makePlanner(const std::string &name, const Problem &problem, double goalBias);
}  // namespace kpmp
