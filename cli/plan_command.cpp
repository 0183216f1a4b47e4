// kpmp plan: plans one scene and prints the result (a summary, JSON or a trace).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli_common.hpp"
#include "plan_options.hpp"

namespace cli
{
    namespace
    {
        /// On a terminal the progress line is rewritten in place; elsewhere (a cluster job's log,
        /// a pipe) each report is a line of its own.
        bool progressInPlace()
        {
            static const bool tty = isatty(STDERR_FILENO) != 0;
            return tty;
        }

        int reportProgress(void *, double elapsed, size_t propagations, size_t treeStates)
        {
            std::fprintf(stderr, "%skpmp: planning %6.1f s, %zu tree states, %zu propagations%s",
                         progressInPlace() ? "\r" : "", elapsed, treeStates, propagations,
                         progressInPlace() ? "" : "\n");
            std::fflush(stderr);
            return 0;
        }

    }  // namespace

    int planCommand(const std::vector<std::string> &args)
    {
        PlanOptions options;
        kpmp_planner_def &def = options.def;
        std::string path, error;
        bool json = false, trace = false, progress = isatty(STDERR_FILENO) != 0;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            const OptionRead read = readPlanOption(args, i, options, error);
            if (read == OptionRead::Bad)
                return usageError(error);
            if (read == OptionRead::Taken)
                continue;
            if (a == "--json")
                json = true;
            else if (a == "--trace")
                trace = true;
            else if (a == "--progress")
                progress = true;
            else if (!a.empty() && a[0] == '-')
                return usageError("unknown option " + a);
            else if (path.empty())
                path = a;
            else
                return usageError("more than one scene given");
        }
        if (path.empty())
            return usageError("plan needs a SCENE file");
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
        st = createPlanner(scene, options, &p);
        if (st != KPMP_OK)
        {
            kpmp_scene_destroy(scene);
            return libraryError(st);
        }
        kpmp_solution *solution = nullptr;
        st = kpmp_planner_solve(p, &solution);
        if (progress && progressInPlace())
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
