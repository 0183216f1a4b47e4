#pragma once
// The OMPL control planners kpmp offers, one row each: the name, what it is,
// its parameters (type, range, default, doc line) and its factory. The scene
// reader's checks, the C ABI (kpmp_planner_set_param, kpmp_planners_json),
// the command line's options and help, the bindings and docs/planners.md all
// read this table, so a new planner parameter is one line here.
#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "planning/problem.hpp"

namespace kpmp
{
    struct PlannerParameter
    {
        const char *key;
        bool integer;
        double min, max;
        double fallback;  ///< the value when none is given; NaN: the planner's own (OMPL's) default
        const char *doc;
    };

    /// Parameter values by key; a missing key takes its fallback.
    using ParameterValues = std::map<std::string, double>;

    struct PlannerRow
    {
        const char *name;  ///< as scene files, the C ABI and the command line say it
        const char *doc;
        std::vector<const PlannerParameter *> parameters;
        /// A configured, not yet set-up planner whose random stream is seeded from `problem`'s seed.
        ompl::base::PlannerPtr (*make)(const Problem &problem, const ParameterValues &values);
    };

    const std::vector<PlannerRow> &plannerTable();
    /// The row of `name`, or null.
    const PlannerRow *findPlanner(const std::string &name);
    /// "\"kpiece\", \"rrt\", ...": for messages.
    std::string plannerNameList();
    /// A parameter by key, whichever planner has it; null when none does.
    const PlannerParameter *findParameter(const std::string &key);
    /// The value of parameter `key` in `values`, or the table's default when none is given.
    double parameterValue(const ParameterValues &values, const std::string &key);
    /// Does `row` take parameter `key`?
    bool hasParameter(const PlannerRow &row, const std::string &key);

    /// Throws KPMP_E_INVALID_ARGUMENT (or `status`) naming `path` unless `value`
    /// suits parameter `p` (a whole number where it must be one, within range).
    void checkParameter(const PlannerParameter &p, double value, const std::string &path, kpmp_status status);

    /// The table as JSON (name, doc, parameters with type, min, max, default, doc).
    std::string plannerTableJson();
}  // namespace kpmp
