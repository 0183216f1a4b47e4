#include "cli_common.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "plan_options.hpp"

namespace cli
{
    namespace
    {
        /// Each command's usage and what it does, in the order `kpmp --help` lists them.
        struct Usage
        {
            const char *command, *synopsis, *notes;
        };
        const Usage kUsages[] = {
            {"plan",
             "kpmp plan SCENE [planner options] [--json] [--trace] [--progress]\n",
             "plans SCENE and prints the result; --json prints one JSON object; --trace adds the path with,\n"
             "per step, the force, the robot's location class and the control range in force.\n"
             "exit status: 0 solved, 1 not solved in time, 2 bad input or usage\n"},
            {"knowledge", "kpmp knowledge SCENE [--json]\n",
             "prints the manipulation knowledge (classes, mRegions, the robot's limits) and the load's warnings\n"
             "exit status: 0 printed, 2 bad input or usage\n"},
            {"bench",
             "kpmp bench SCENE... --out DIR [--planners LIST] [--modes kappa,plain,plain-narrow,kappa-first] [--runs N]\n"
             "                  [--time-limit S] [--max-propagations N] [--param KEY=VALUE]... [--seed S0]\n"
             "                  [--threads T] [--search-threads N] [--shard K/N] [--resume]\n"
             "                  [--no-shortcut | --shortcut-budget N] [--shortcut-cost duration|power|balanced]\n"
             "                  [--robustness W] [--uncertainty JSON|@FILE]\n"
             "kpmp bench --merge DIR... --out DIR\n",
             "runs a campaign (scenes x planners x modes x seeds) and writes OMPL benchmark logs, a summary and\n"
             "charts to DIR; --threads T runs T campaign runs at a time, --search-threads N races N searches\n"
             "in each run; --robustness W plays each solved plan in W fresh worlds drawn from the scenes'\n"
             "uncertainty, or from the spreads --uncertainty lays on them (which robust planning's\n"
             "--param robust.particles=K draws from too), and adds a Robustness table.\n"
             "defaults: --planners rrt,kpiece,sycloprrt --modes kappa,plain,plain-narrow --runs 10\n"
             "--time-limit 20 --seed 1 --threads 1 (a bare `kpmp bench SCENE --out DIR` is 90 runs of up\n"
             "to 20 s); two scenes of one name are refused (their files would overwrite each other);\n"
             "--merge refuses shards of other campaigns and fails naming the shards it lacks; each run is\n"
             "appended to DIR/runs.journal as it ends, and --resume (the same command again) runs only the\n"
             "runs the journal lacks, refusing a journal of another campaign.\n"
             "exit status: 0 every run solved, 1 some run did not solve, 2 a run failed or bad input\n"},
            {"render",
             "kpmp render SCENE [--out FILE.svg] [--plan [planner options] [--tree] | --result PLAN.json]\n"
             "                  [--animate FILE.html]\n",
             "draws SCENE, and a plan made now (--plan) or read from `kpmp plan --trace` (--result), as SVG\n"
             "(with a PNG beside an --out FILE.svg) and as an animated HTML page; the files' directories are\n"
             "created. Each object has its own colour, its class is its outline; the legend names every mark.\n"
             "exit status: 0 written (a plan that reaches the goal), 1 the plan does not reach it, 2 bad input\n"},
            {"planners", "kpmp planners [--markdown | --json]\n",
             "lists every planner and its parameters for --param\n"
             "exit status: 0 listed, 2 usage\n"},
            {"generate",
             "kpmp generate corridor|goal-ring|relocate|sort|gap|arm-clutter --out DIR [--objects N] [--seed S]\n"
             "                  [--name NAME] [--clutter M] [--robot disc|car] [--shapes boxes|mixed]\n"
             "                  [--base-ontology PATH]\n",
             "writes a generated scene (deterministic by seed) and its ontology to DIR:\n"
             "corridor and goal-ring put N boxes between the robot and its goal (a corridor longer than 13 m\n"
             "for more than 40); relocate asks for one crate\n"
             "pushed onto a place among N boxes (the room grows with N); sort asks for N crates (default 3)\n"
             "pushed onto N places along the east wall, among M boxes of clutter (--clutter, default 10);\n"
             "gap puts a wall across the room whose doorway a box, turned at random, nearly fills (2 to 6 cm\n"
             "to spare) between the robot and its goal, among N boxes of clutter; arm-clutter has the bundled\n"
             "arm (arm-push's) push a crate to a goal within its reach, among N small boxes (0.1 to 0.18 m)\n"
             "strewn where it sweeps (no --robot). --shapes mixed makes the\n"
             "clutter boxes, circles and regular pentagons or hexagons, a third each, in the same layout.\n"
             "defaults: --objects 10 (sort: 3 crates), --seed 1, --name FAMILY-N, the robot disc, --shapes boxes\n"
             "exit status: 0 written (and loaded back), 2 bad input, usage, or N objects that do not fit\n"},
            {"replay", "kpmp replay SCENE RESULT.json [--json]\n",
             "re-simulates a result's controls (plan --json --trace) in SCENE, in full worlds, and reports\n"
             "each step's validity and deviation (position and heading) from the result's path.\n"
             "exit status: 0 the goal reached, every state valid and no departure from the path (1e-4 m,\n"
             "1e-4 rad), 1 not, 2 bad input\n"},
            {"robustness",
             "kpmp robustness SCENE RESULT.json [--samples N] [--seed S] [--uncertainty JSON|@FILE] [--json]\n",
             "plays a result's forces and torques (plan --json --trace), step by step, in N worlds (default\n"
             "100) drawn with seed S (default 1) from SCENE's uncertainty (masses, floor frictions, start\n"
             "poses; docs/scene-format.md), or from the spreads --uncertainty lays on it, in full physics,\n"
             "and reports the share that reach the goal breaking no rule, with its 95 % interval.\n"
             "exit status: 0 the report was made, 2 bad input\n"},
            {"version", "kpmp version\n", "prints the library's version and ABI\nexit status: 0\n"},
        };

        const char *kPlannerNotes =
            "planners: kpiece rrt sycloprrt syclopest est pdst sst (default: the scene's);\n"
            "`kpmp planners` lists each one's parameters for --param (--grid N and --goal-bias B\n"
            "are short for --param grid_cells=N and --param goal_bias=B).\n"
            "--max-propagations is a work budget: a run it ends gives the same result on any machine.\n"
            "--threads N races N searches with derived seeds on the query; the first exact solution\n"
            "wins and its seed is reported.\n";

        std::string current;  // the command being run, for the hint after an error
    }  // namespace

    void setCommand(const std::string &command)
    {
        current = command;
    }

    bool printUsage(const std::string &command)
    {
        for (const Usage &u : kUsages)
            if (command.empty() || command == u.command)
            {
                std::printf("%s", u.synopsis);
                if (command.empty())
                    continue;
                std::printf("\n%s", u.notes);
                if (command == "plan" || command == "render")
                    std::printf("\nplanner options:\n%s\n%s", kPlanOptionsUsage, kPlannerNotes);
                return true;
            }
        if (!command.empty())
            return false;
        std::printf("\nplanner options (plan, render --plan):\n%s\n%s"
                    "`kpmp COMMAND --help` tells more of each command.\n",
                    kPlanOptionsUsage, kPlannerNotes);
        return true;
    }

    int usageError(const std::string &message)
    {
        std::fprintf(stderr, "kpmp: %s\nrun 'kpmp %s--help' for the usage\n", message.c_str(),
                     current.empty() ? "" : (current + " ").c_str());
        return kExitBadInput;
    }

    int libraryError(kpmp_status status, const std::string &context)
    {
        std::fprintf(stderr, "kpmp: %s%s%s: %s\n", context.c_str(), context.empty() ? "" : ": ",
                     kpmp_status_name(status), kpmp_last_error());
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

    bool readFile(const std::string &path, std::string &out)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            return false;
        std::ostringstream text;
        text << in.rdbuf();
        out = text.str();
        return true;
    }

    int reportOnPlan(const std::string &command, const std::vector<std::string> &files, const PlanReport &make,
                     std::string &report)
    {
        if (files.size() != 2)
            return usageError(command + " needs a SCENE file and a RESULT.json (from kpmp plan --json --trace)");
        std::string result;
        if (!readFile(files[1], result))
            return usageError(command + ": cannot open " + files[1]);
        kpmp_scene *scene = nullptr;
        kpmp_status st = kpmp_scene_load_file(&scene, files[0].c_str());
        if (st != KPMP_OK)
            return libraryError(st);
        char *text = nullptr;
        st = make(scene, result, &text);
        kpmp_scene_destroy(scene);
        if (st != KPMP_OK)
            return libraryError(st);
        report = text;
        kpmp_string_free(text);
        return kExitSolved;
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
