// kpmp: plan and inspect kappa-PMP scenes from the command line.
// Uses only the public C header, as any program embedding libkpmp would.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "kpmp/kpmp.h"

namespace
{
    constexpr int kExitSolved = 0, kExitUnsolved = 1, kExitBadInput = 2;

    const char *kUsage =
        "usage:\n"
        "  kpmp plan SCENE [--planner NAME] [--mode kappa|plain] [--seed N] [--time-limit S]\n"
        "                  [--min-steps N] [--max-steps N] [--goal-bias B] [--max-states N]\n"
        "                  [--json] [--trace] [--progress]\n"
        "  kpmp knowledge SCENE [--json]\n"
        "  kpmp version\n"
        "\n"
        "planners: kpiece rrt sycloprrt syclopest est pdst sst (default: the scene's)\n"
        "--json prints one JSON object; --trace adds the path with, per step, the force,\n"
        "the robot's location class and the control range in force.\n"
        "exit status: 0 solved, 1 not solved in time, 2 bad input or usage\n";

    int usageError(const std::string &message)
    {
        std::fprintf(stderr, "kpmp: %s\n\n%s", message.c_str(), kUsage);
        return kExitBadInput;
    }

    int libraryError(kpmp_status status)
    {
        std::fprintf(stderr, "kpmp: %s: %s\n", kpmp_status_name(status), kpmp_last_error());
        return kExitBadInput;
    }

    bool parseNumber(const char *text, double &out)
    {
        char *end = nullptr;
        errno = 0;
        out = std::strtod(text, &end);
        return *text && *end == '\0' && errno == 0;
    }

    bool parseWhole(const char *text, long long lo, long long hi, long long &out)
    {
        char *end = nullptr;
        errno = 0;
        out = std::strtoll(text, &end, 10);
        return *text && *end == '\0' && errno == 0 && out >= lo && out <= hi;
    }

    int reportProgress(void *, double elapsed, size_t propagations, size_t treeStates)
    {
        std::fprintf(stderr, "\rkpmp: planning %6.1f s, %zu tree states, %zu propagations", elapsed, treeStates,
                     propagations);
        std::fflush(stderr);
        return 0;
    }

    const char *className(kpmp_object_class c)
    {
        switch (c)
        {
            case KPMP_OBJECT_FIXED:
                return "fixed";
            case KPMP_OBJECT_FREE:
                return "free-mObject";
            case KPMP_OBJECT_CONSTRAINED:
                return "co-mObject";
            case KPMP_OBJECT_TOO_HEAVY:
                return "fixed (too heavy to push)";
        }
        return "?";
    }

    int knowledgeCommand(const std::vector<std::string> &args)
    {
        std::string path;
        bool json = false;
        for (const std::string &a : args)
        {
            if (a == "--json")
                json = true;
            else if (!a.empty() && a[0] == '-')
                return usageError("unknown option " + a);
            else if (path.empty())
                path = a;
            else
                return usageError("more than one scene given");
        }
        if (path.empty())
            return usageError("knowledge needs a SCENE file");
        kpmp_scene *scene = nullptr;
        kpmp_status st = kpmp_scene_load_file(&scene, path.c_str());
        if (st != KPMP_OK)
            return libraryError(st);
        if (json)
        {
            char *text = nullptr;
            st = kpmp_scene_knowledge_json(scene, &text);
            if (st == KPMP_OK)
                std::printf("%s\n", text);
            kpmp_string_free(text);
        }
        else
        {
            std::printf("scene %s: %zu movable objects\n", kpmp_scene_name(scene), kpmp_scene_object_count(scene));
            for (size_t i = 0; i < kpmp_scene_object_count(scene); ++i)
            {
                kpmp_object_info info;
                info.struct_size = sizeof info;
                st = kpmp_scene_object(scene, i, &info);
                if (st != KPMP_OK)
                    break;
                std::printf("  %-16s %-26s mass %6.2f kg  mu %.2f  push force %7.2f N  %zu mRegions\n", info.name,
                            className(info.object_class), info.mass, info.ground_friction, info.push_force,
                            info.region_count);
            }
        }
        kpmp_scene_destroy(scene);
        return st == KPMP_OK ? 0 : libraryError(st);
    }

    int planCommand(const std::vector<std::string> &args)
    {
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        std::string path, planner;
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
                    return usageError("--mode needs kappa or plain");
                if (std::strcmp(v, "kappa") == 0)
                    def.mode = KPMP_MODE_KAPPA;
                else if (std::strcmp(v, "plain") == 0)
                    def.mode = KPMP_MODE_PLAIN;
                else
                    return usageError(std::string("--mode: \"") + v + "\" is not kappa or plain");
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
            else if (a == "--max-states")
            {
                if (!(v = value("--max-states")) || !parseWhole(v, 1, 1000000000LL, n))
                    return usageError("--max-states needs a whole number from 1 to 1000000000");
                def.max_tree_states = static_cast<size_t>(n);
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
            code = m.exact ? kExitSolved : kExitUnsolved;
            if (json || trace)
            {
                char *text = nullptr;
                st = kpmp_solution_json(solution, trace, &text);
                if (st == KPMP_OK)
                    std::printf("%s\n", text);
                kpmp_string_free(text);
            }
            else
            {
                std::printf("%s: %s with %s in %s mode, seed %u, in %.2f s\n", kpmp_scene_name(scene),
                            m.exact ? "solved" : m.solved ? "approximate path only" : "not solved",
                            kpmp_solution_planner(solution), kpmp_solution_mode(solution) == KPMP_MODE_PLAIN ? "plain" : "kappa",
                            kpmp_solution_seed(solution), m.planning_time_s);
                std::printf("  path: %zu steps, %.2f s, ends %.3f m from the goal\n", m.path_steps, m.path_duration_s,
                            m.goal_distance);
                std::printf("  power %.2f W, energy %.2f J\n", m.power, m.energy_j);
                std::printf("  replay %s (largest deviation %.3g), %zu tree states, %zu propagations\n",
                            m.replay_ok ? "ok" : "FAILED", m.replay_max_error, m.tree_states, m.propagations);
            }
        }
        kpmp_solution_destroy(solution);
        kpmp_planner_destroy(p);
        kpmp_scene_destroy(scene);
        return code;
    }
}  // namespace

int main(int argc, char **argv)
{
    if (kpmp_version_number() != KPMP_VERSION_NUMBER)
        std::fprintf(stderr, "kpmp: warning: built against libkpmp %d but running %s\n", KPMP_VERSION_NUMBER,
                     kpmp_version_string());
    if (argc < 2)
        return usageError("no command given");
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    if (command == "plan")
        return planCommand(args);
    if (command == "knowledge")
        return knowledgeCommand(args);
    if (command == "version")
    {
        std::printf("kpmp %s (ABI %d)\n", kpmp_version_string(), kpmp_abi_version());
        return 0;
    }
    if (command == "--help" || command == "-h" || command == "help")
    {
        std::printf("%s", kUsage);
        return 0;
    }
    return usageError("unknown command " + command);
}
