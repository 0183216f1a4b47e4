#include "cli_common.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace cli
{
    const char *kUsage =
        "usage:\n"
        "  kpmp plan SCENE [--planner NAME] [--mode kappa|plain|plain-narrow] [--seed N] [--time-limit S]\n"
        "                  [--min-steps N] [--max-steps N] [--goal-bias B] [--max-states N] [--grid N]\n"
        "                  [--max-propagations N] [--param KEY=VALUE]... [--threads N]\n"
        "                  [--no-shortcut | --shortcut-budget N] [--shortcut-cost duration|power|balanced]\n"
        "                  [--json] [--trace] [--progress]\n"
        "  kpmp knowledge SCENE [--json]\n"
        "  kpmp bench SCENE... --out DIR [--planners LIST] [--modes kappa,plain,plain-narrow] [--runs N]\n"
        "                  [--time-limit S] [--max-propagations N] [--param KEY=VALUE]... [--seed S0]\n"
        "                  [--threads T] [--search-threads N] [--shard K/N]\n"
        "                  [--no-shortcut | --shortcut-budget N] [--shortcut-cost duration|power|balanced]\n"
        "  kpmp bench --merge DIR... --out DIR\n"
        "  kpmp render SCENE [--out FILE.svg] [--plan [--planner P] [--mode M] [--seed N] [--time-limit S] [--tree]\n"
        "                  | --result PLAN.json] [--animate FILE.html]\n"
        "  kpmp planners [--markdown | --json]\n"
        "  kpmp generate corridor|goal-ring --out DIR [--objects N] [--seed S] [--name NAME]\n"
        "                  [--robot disc|car] [--base-ontology PATH]\n"
        "  kpmp replay SCENE RESULT.json [--json]\n"
        "  kpmp version\n"
        "\n"
        "planners: kpiece rrt sycloprrt syclopest est pdst sst (default: the scene's);\n"
        "`kpmp planners` lists each one's parameters for --param (--grid N and --goal-bias B\n"
        "are short for --param grid_cells=N and --param goal_bias=B)\n"
        "--json prints one JSON object; --trace adds the path with, per step, the force,\n"
        "the robot's location class and the control range in force.\n"
        "--max-propagations is a work budget: a run it ends gives the same result on any machine.\n"
        "plan --threads N (bench --search-threads N) races N searches with derived seeds on the\n"
        "query; the first exact solution wins and its seed is reported (bench --threads T runs T\n"
        "campaign runs at a time).\n"
        "replay re-simulates a result's controls (plan --json --trace) in SCENE, in full worlds,\n"
        "and reports each step's validity and deviation from the result's path.\n"
        "exit status: 0 solved (replay: the goal reached, every state valid), 1 not solved in\n"
        "time (replay: not), 2 bad input or usage\n";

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

    bool parseShortcutCost(const std::string &text, kpmp_shortcut_cost &out)
    {
        for (kpmp_shortcut_cost c : {KPMP_SHORTCUT_DURATION, KPMP_SHORTCUT_POWER, KPMP_SHORTCUT_BALANCED})
            if (text == kpmp_shortcut_cost_name(c))
            {
                out = c;
                return true;
            }
        return false;
    }
}  // namespace cli
