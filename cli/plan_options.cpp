#include "plan_options.hpp"

#include "cli_common.hpp"

namespace cli
{
    const char *kPlanOptionsUsage =
        "  [--planner NAME] [--mode kappa|plain|plain-narrow|kappa-first] [--seed N] [--time-limit S]\n"
        "  [--min-steps N] [--max-steps N] [--goal-bias B] [--max-states N] [--grid N]\n"
        "  [--max-propagations N] [--param KEY=VALUE]... [--threads N]\n"
        "  [--no-shortcut | --shortcut-budget N] [--shortcut-cost duration|power|balanced]\n"
        "  [--uncertainty JSON|@FILE]\n"
        "  defaults: the scene's \"planner\" block, else its defaults (docs/scene-format.md: kpiece, kappa,\n"
        "  seed 1, 30 s); --time-limit bounds the search and shortcutting together; shortcutting is on, within as\n"
        "  many re-simulated steps as the search propagated, and at least twice a pass over the path's controls\n";

    PlanOptions::PlanOptions()
    {
        kpmp_planner_def_default(&def);
    }

    OptionRead readPlanOption(const std::vector<std::string> &args, std::size_t &i, PlanOptions &o,
                              std::string &error)
    {
        const std::string &a = args[i];
        kpmp_planner_def &def = o.def;
        // The option's value, or null when it has none.
        const auto value = [&]() -> const char * { return i + 1 < args.size() ? args[++i].c_str() : nullptr; };
        const auto bad = [&](const std::string &message) {
            error = message;
            return OptionRead::Bad;
        };
        const char *v = nullptr;
        double d = 0.0;
        long long n = 0;
        if (a == "--planner")
        {
            if (!(v = value()))
                return bad("--planner needs a name");
            o.planner = v;
        }
        else if (a == "--mode")
        {
            if (!(v = value()))
                return bad("--mode needs kappa, plain, plain-narrow or kappa-first");
            if (kpmp_mode_from_name(v, &def.mode) != KPMP_OK)
                return bad(std::string("--mode: ") + kpmp_last_error());
        }
        else if (a == "--seed")
        {
            if (!(v = value()) || !parseWhole(v, 1, 4294967295LL, n))
                return bad("--seed needs a whole number from 1 to 4294967295");
            def.seed = static_cast<uint32_t>(n);
        }
        else if (a == "--time-limit")
        {
            if (!(v = value()) || !parseNumber(v, d) || !(d > 0.0))
                return bad("--time-limit needs a positive number of seconds");
            def.time_limit_s = d;
        }
        else if (a == "--min-steps" || a == "--max-steps")
        {
            if (!(v = value()) || !parseWhole(v, 1, 10000, n))
                return bad(a + " needs a whole number from 1 to 10000");
            (a == "--min-steps" ? def.min_control_steps : def.max_control_steps) = static_cast<int>(n);
        }
        else if (a == "--grid")
        {
            if (!(v = value()) || !parseWhole(v, 2, 200, n))
                return bad("--grid needs a whole number from 2 to 200 (SyCLoP cells per side)");
            def.grid_cells = static_cast<int>(n);
        }
        else if (a == "--max-states")
        {
            if (!(v = value()) || !parseWhole(v, 1, 1000000000LL, n))
                return bad("--max-states needs a whole number from 1 to 1000000000");
            def.max_tree_states = static_cast<size_t>(n);
        }
        else if (a == "--max-propagations")
        {
            if (!(v = value()) || !parseWhole(v, 1, 1000000000000LL, n))
                return bad("--max-propagations needs a whole number from 1 to 1000000000000");
            def.max_propagations = static_cast<size_t>(n);
        }
        else if (a == "--no-shortcut")
            def.shortcut_budget = -1;
        else if (a == "--shortcut-cost")
        {
            if (!(v = value()) || !parseShortcutCost(v, def.shortcut_cost))
                return bad("--shortcut-cost needs duration, power or balanced");
        }
        else if (a == "--shortcut-budget")
        {
            if (!(v = value()) || !parseWhole(v, 1, 1000000000000LL, n))
                return bad("--shortcut-budget needs a whole number of propagation steps");
            def.shortcut_budget = n;
        }
        else if (a == "--threads")
        {
            if (!(v = value()) || !parseWhole(v, 1, 256, n))
                return bad("--threads needs a whole number from 1 to 256");
            def.threads = static_cast<unsigned>(n);
        }
        else if (a == "--param")
        {
            std::string key;
            if (!(v = value()) || !parseParam(v, key, d))
                return bad("--param needs KEY=VALUE with a number (kpmp planners lists the keys)");
            o.params.emplace_back(key, d);
        }
        else if (a == "--uncertainty")
        {
            if (!(v = value()))
                return bad("--uncertainty needs JSON text or @FILE (docs/scene-format.md, \"Uncertainty\")");
            o.uncertainty = v;
            if (o.uncertainty.empty())
                return bad("--uncertainty needs JSON text or @FILE (docs/scene-format.md, \"Uncertainty\")");
            if (o.uncertainty[0] == '@' && !readFile(o.uncertainty.substr(1), o.uncertainty))
                return bad("--uncertainty: cannot open " + std::string(v + 1));
        }
        else if (a == "--goal-bias")
        {
            if (!(v = value()) || !parseNumber(v, d) || d < 0.0 || d > 1.0)
                return bad("--goal-bias needs a number in [0, 1]");
            def.goal_bias = d;
        }
        else
            return OptionRead::NotMine;
        return OptionRead::Taken;
    }

    kpmp_status createPlanner(const kpmp_scene *scene, PlanOptions &o, kpmp_planner **out)
    {
        o.def.planner = o.planner.empty() ? nullptr : o.planner.c_str();
        kpmp_status st = kpmp_planner_create(out, scene, &o.def);
        for (const auto &[key, number] : o.params)
            if (st == KPMP_OK && (st = kpmp_planner_set_param(*out, key.c_str(), number)) != KPMP_OK)
            {
                kpmp_planner_destroy(*out);
                *out = nullptr;
            }
        if (st == KPMP_OK && !o.uncertainty.empty() &&
            (st = kpmp_planner_set_uncertainty(*out, o.uncertainty.c_str())) != KPMP_OK)
        {
            kpmp_planner_destroy(*out);
            *out = nullptr;
        }
        return st;
    }
}  // namespace cli
