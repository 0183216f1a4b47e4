// A session's settings: the scene's planner defaults overridden by a
// kpmp_planner_def's fields, and a planner parameter set after creation, each
// checked against the planner table before any value reaches OMPL.
#include "session/planner_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "core/names.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    PlannerSettings resolveSettings(const Scene &scene, const kpmp_planner_def &def)
    {
        PlannerSettings s;
        const PlannerDefaults &d = scene.planner;
        s.planner = def.planner ? std::string(def.planner) : d.planner;
        if (!findPlanner(s.planner))
            throw Error(KPMP_E_INVALID_ARGUMENT,
                        "planner: unknown planner \"" + s.planner + "\" (" + plannerNameList() + ")");
        // A C caller may store any int in an enum field: read the bytes, not the enum.
        static_assert(sizeof(kpmp_mode) == sizeof(int), "kpmp_mode is an int-sized enum");
        int mode = 0;
        std::memcpy(&mode, &def.mode, sizeof mode);
        if (std::find(std::begin(kModes), std::end(kModes), mode) == std::end(kModes))
            throw Error(KPMP_E_INVALID_ARGUMENT, "mode: unknown mode " + std::to_string(mode));
        s.mode = mode == KPMP_MODE_SCENE_DEFAULT ? d.mode : static_cast<kpmp_mode>(mode);
        s.seed = def.seed != 0 ? def.seed : d.seed;
        if (std::isnan(def.time_limit_s) || def.time_limit_s > limits::kMaxTimeLimit)
            throw Error(KPMP_E_INVALID_ARGUMENT, "time_limit_s: must be a number up to 86400");
        s.timeLimit = def.time_limit_s > 0.0 ? def.time_limit_s : d.timeLimit;
        s.minControlSteps = def.min_control_steps > 0 ? def.min_control_steps : d.minControlSteps;
        s.maxControlSteps = def.max_control_steps > 0 ? def.max_control_steps : d.maxControlSteps;
        if (s.maxControlSteps > limits::kMaxControlSteps)
            throw Error(KPMP_E_INVALID_ARGUMENT, "max_control_steps: at most 10000");
        if (s.minControlSteps > s.maxControlSteps)
            throw Error(KPMP_E_INVALID_ARGUMENT, "min_control_steps: greater than max_control_steps (" +
                                                     std::to_string(s.maxControlSteps) + ")");
        if (std::isnan(def.goal_bias) || def.goal_bias > 1.0)
            throw Error(KPMP_E_INVALID_ARGUMENT, "goal_bias: must be in [0, 1] (negative: default)");
        if (std::isnan(def.progress_interval_s))
            throw Error(KPMP_E_INVALID_ARGUMENT, "progress_interval_s: not a number");
        s.progress = def.progress;
        s.progressUser = def.progress_user;
        s.progressInterval = def.progress_interval_s > 0.0 ? def.progress_interval_s : 0.5;
        s.maxTreeStates = def.max_tree_states;
        s.maxPropagations = def.max_propagations;
        if (def.threads > 256)
            throw Error(KPMP_E_INVALID_ARGUMENT, "threads: at most 256");
        s.threads = def.threads > 0 ? def.threads : 1;
        s.shortcutBudget = def.shortcut_budget;
        int cost = 0;  // an enum field may hold any int: read its bytes
        static_assert(sizeof(kpmp_shortcut_cost) == sizeof(int), "kpmp_shortcut_cost is an int-sized enum");
        std::memcpy(&cost, &def.shortcut_cost, sizeof cost);
        if (cost != KPMP_SHORTCUT_DURATION && cost != KPMP_SHORTCUT_POWER && cost != KPMP_SHORTCUT_BALANCED)
            throw Error(KPMP_E_INVALID_ARGUMENT,
                        "shortcut_cost: unknown cost " + std::to_string(cost) +
                            " (KPMP_SHORTCUT_DURATION, KPMP_SHORTCUT_POWER or KPMP_SHORTCUT_BALANCED)");
        s.shortcutCost = static_cast<kpmp_shortcut_cost>(cost);
        // The scene's parameters, then the ones the definition's 0.1 fields set
        // (kpmp_planner_set_param sets any parameter after creation).
        s.parameters = d.parameters;
        if (def.goal_bias >= 0.0)
            s.parameters["goal_bias"] = def.goal_bias;
        if (def.grid_cells > 0)
        {
            checkParameter(*findParameter("grid_cells"), def.grid_cells, "grid_cells", KPMP_E_INVALID_ARGUMENT);
            s.parameters["grid_cells"] = def.grid_cells;
        }
        if (std::isnan(def.selection_radius) || std::isnan(def.pruning_radius) || def.selection_radius > 1e3 ||
            def.pruning_radius > 1e3)
            throw Error(KPMP_E_INVALID_ARGUMENT, "selection_radius, pruning_radius: numbers up to 1000 (negative: default)");
        if (def.selection_radius > 0.0)
            s.parameters["selection_radius"] = def.selection_radius;
        if (def.pruning_radius > 0.0)
            s.parameters["pruning_radius"] = def.pruning_radius;
        return s;
    }

    void PlannerSession::setParameter(const std::string &key, double value)
    {
        const PlannerRow &row = *findPlanner(settings_.planner);
        if (!hasParameter(row, key))
        {
            std::string keys;
            for (const PlannerParameter *p : row.parameters)
                keys += std::string(keys.empty() ? "" : ", ") + p->key;
            throw Error(KPMP_E_INVALID_ARGUMENT,
                        std::string("key: ") + row.name + " has no parameter \"" + key + "\" (it has: " + keys + ")");
        }
        checkParameter(*findParameter(key), value, key, KPMP_E_INVALID_ARGUMENT);
        settings_.parameters[key] = value;
    }
}  // namespace kpmp
