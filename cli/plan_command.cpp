// kpmp plan: plans one scene and prints the result (a summary, JSON or a trace).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli_common.hpp"

namespace cli
{
    namespace
    {
        int reportProgress(void *, double elapsed, size_t propagations, size_t treeStates)
        {
            std::fprintf(stderr, "\rkpmp: planning %6.1f s, %zu tree states, %zu propagations", elapsed, treeStates,
                         propagations);
            std::fflush(stderr);
            return 0;
        }

    }  // namespace

    int planCommand(const std::vector<std::string> &args)
    {
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        std::string path, planner;
        std::vector<std::pair<std::string, double>> params;
        bool json = false, trace = false, progress = isatty(STDERR_FILENO) != 0;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            const auto value = [&](const char *name) -> const char * {
                if (i + 1 >= args.size())
                    return nullptr;
                (void)name;
                return args[++i].c_str();
            };
            const char *v = nullptr;
            double d = 0.0;
            long long n = 0;
            if (a == "--json")
                json = true;
            else if (a == "--trace")
                trace = true;
            else if (a == "--progress")
                progress = true;
            else if (a == "--planner")
            {
                if (!(v = value("--planner")))
                    return usageError("--planner needs a name");
                planner = v;
            }
            else if (a == "--mode")
            {
                if (!(v = value("--mode")))
                    return usageError("--mode needs kappa, plain or plain-narrow");
                if (kpmp_mode_from_name(v, &def.mode) != KPMP_OK)
                    return usageError(std::string("--mode: ") + kpmp_last_error());
            }
            else if (a == "--seed")
            {
                if (!(v = value("--seed")) || !parseWhole(v, 1, 4294967295LL, n))
                    return usageError("--seed needs a whole number from 1 to 4294967295");
                def.seed = static_cast<uint32_t>(n);
            }
            else if (a == "--time-limit")
            {
                if (!(v = value("--time-limit")) || !parseNumber(v, d) || !(d > 0.0))
                    return usageError("--time-limit needs a positive number of seconds");
                def.time_limit_s = d;
            }
            else if (a == "--min-steps" || a == "--max-steps")
            {
                if (!(v = value(a.c_str())) || !parseWhole(v, 1, 10000, n))
                    return usageError(a + " needs a whole number from 1 to 10000");
                (a == "--min-steps" ? def.min_control_steps : def.max_control_steps) = static_cast<int>(n);
            }
            else if (a == "--grid")
            {
                if (!(v = value("--grid")) || !parseWhole(v, 2, 200, n))
                    return usageError("--grid needs a whole number from 2 to 200 (SyCLoP cells per side)");
                def.grid_cells = static_cast<int>(n);
            }
            else if (a == "--max-states")
            {
                if (!(v = value("--max-states")) || !parseWhole(v, 1, 1000000000LL, n))
                    return usageError("--max-states needs a whole number from 1 to 1000000000");
                def.max_tree_states = static_cast<size_t>(n);
            }
            else if (a == "--max-propagations")
            {
                if (!(v = value("--max-propagations")) || !parseWhole(v, 1, 1000000000000LL, n))
                    return usageError("--max-propagations needs a whole number from 1 to 1000000000000");
                def.max_propagations = static_cast<size_t>(n);
            }
            else if (a == "--no-shortcut")
                def.shortcut_budget = -1;
            else if (a == "--shortcut-cost")
            {
                if (!(v = value("--shortcut-cost")) || !parseShortcutCost(v, def.shortcut_cost))
                    return usageError("--shortcut-cost needs duration, power or balanced");
            }
            else if (a == "--shortcut-budget")
            {
                if (!(v = value("--shortcut-budget")) || !parseWhole(v, 1, 1000000000000LL, n))
                    return usageError("--shortcut-budget needs a whole number of propagation steps");
                def.shortcut_budget = n;
            }
            else if (a == "--threads")
            {
                if (!(v = value("--threads")) || !parseWhole(v, 1, 256, n))
                    return usageError("--threads needs a whole number from 1 to 256");
                def.threads = static_cast<unsigned>(n);
            }
            else if (a == "--param")
            {
                std::string key;
                if (!(v = value("--param")) || !parseParam(v, key, d))
                    return usageError("--param needs KEY=VALUE with a number (kpmp planners lists the keys)");
                params.emplace_back(key, d);
            }
            else if (a == "--goal-bias")
            {
                if (!(v = value("--goal-bias")) || !parseNumber(v, d) || d < 0.0 || d > 1.0)
                    return usageError("--goal-bias needs a number in [0, 1]");
                def.goal_bias = d;
            }
            else if (!a.empty() && a[0] == '-')
                return usageError("unknown option " + a);
            else if (path.empty())
                path = a;
            else
                return usageError("more than one scene given");
        }
        if (path.empty())
            return usageError("plan needs a SCENE file");
        if (!planner.empty())
            def.planner = planner.c_str();
        if (progress)
        {
            def.progress = reportProgress;
            def.progress_interval_s = 1.0;
        }

        kpmp_scene *scene = nullptr;
        kpmp_status st = kpmp_scene_load_file(&scene, path.c_str());
        if (st != KPMP_OK)
            return libraryError(st);
        kpmp_planner *p = nullptr;
        st = kpmp_planner_create(&p, scene, &def);
        if (st != KPMP_OK)
        {
            kpmp_scene_destroy(scene);
            return libraryError(st);
        }
        for (const auto &[key, number] : params)
            if ((st = kpmp_planner_set_param(p, key.c_str(), number)) != KPMP_OK)
            {
                kpmp_planner_destroy(p);
                kpmp_scene_destroy(scene);
                return libraryError(st);
            }
        kpmp_solution *solution = nullptr;
        st = kpmp_planner_solve(p, &solution);
        if (progress)
            std::fprintf(stderr, "\n");
        int code = kExitBadInput;
        if (st != KPMP_OK)
            code = libraryError(st);
        else
        {
            kpmp_metrics m;
            m.struct_size = sizeof m;
            kpmp_solution_metrics(solution, &m);
            code = m.solved ? kExitSolved : kExitUnsolved;
            if (json || trace)
            {
                char *text = nullptr;
                st = kpmp_solution_json(solution, trace ? KPMP_JSON_PATH : 0, &text);
                if (st == KPMP_OK)
                    std::printf("%s\n", text);
                kpmp_string_free(text);
            }
            else
            {
                std::printf("%s: %s with %s in %s mode, seed %u, in %.2f s\n", kpmp_scene_name(scene),
                            m.solved ? "solved" : m.approximate ? "not solved (approximate path only)" : "not solved",
                            kpmp_solution_planner(solution), kpmp_mode_name(kpmp_solution_mode(solution)),
                            kpmp_solution_seed(solution), m.planning_time_s);
                std::printf("  path: %zu steps, %.2f s, ends %.3f m from the goal\n", m.path_steps, m.path_duration_s,
                            m.goal_distance);
                std::printf("  power %.2f W, energy %.2f J\n", m.power, m.energy_j);
                if (m.shortcut_edits > 0)
                    std::printf("  shortcut: %zu edits in %.2f s, from %zu steps, %.2f s, %.2f W\n", m.shortcut_edits,
                                m.shortcut_time_s, m.path_steps_before, m.path_duration_before_s, m.power_before);
                std::printf("  replay %s (largest deviation %.3g), %zu tree states, %zu propagations\n",
                            m.replay_ok ? "ok" : "FAILED", m.replay_max_error, m.tree_states, m.propagations);
            }
        }
        kpmp_solution_destroy(solution);
        kpmp_planner_destroy(p);
        kpmp_scene_destroy(scene);
        return code;
    }
}  // namespace cli
