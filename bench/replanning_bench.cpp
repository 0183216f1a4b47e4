// Open loop against closed loop in worlds that differ from the model (docs/robustness.md).
// For each scene and seed, a nominal plan (κ-KPIECE1 by default) is executed in W fresh
// worlds drawn from the uncertainty, in two ways side by side:
//  - open loop: its forces and torques played back step by step (as kpmp robustness plays it);
//  - closed loop: the same, but after every step the executor measures its world and, when the
//    tool or an object is farther than --tolerance from where the plan expects it, plans again
//    from the world as it is (a scene derived from the measured state, the model's physics) and
//    goes on with the new plan; at most --replans times per world.
// A world succeeds when the goal is reached with no rule broken on the way. Prints per scene:
// the mean share of worlds that succeed each way, the replans per world and their planning time.
//
//   build/bench/replanning_bench --uncertainty FILE [--seeds N] [--worlds W] [--time-limit S]
//       [--replan-budget P] [--replans R] [--tolerance M] SCENE...
#include <algorithm>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "bench_files.hpp"
#include "robustness/drawn_world.hpp"
#include "checks/execution_check.hpp"
#include "loading/live_state.hpp"
#include "loading/loaded_scene.hpp"
#include "session/planner_session.hpp"
#include "robustness/robustness.hpp"
#include "core/error.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"
#include "robot/robot_kind.hpp"
#include "scene/uncertainty_json.hpp"

using namespace kpmp;

namespace
{
    struct Options
    {
        int seeds = 5;
        std::size_t worlds = 50;
        double timeLimit = 60.0;
        std::size_t replanBudget = 100000;  ///< propagations per replan: the same plans on any machine
        int replans = 10;
        double tolerance = 0.05;
        std::string uncertainty;
        std::vector<std::string> scenes;
    };

    PlannerSettings settingsFor(const Scene &scene, std::uint32_t seed, double timeLimit, std::size_t budget)
    {
        // As kpmp_planner_def_init leaves a definition: every field the scene's but these.
        kpmp_planner_def def{};
        def.struct_size = sizeof def;
        def.goal_bias = def.selection_radius = def.pruning_radius = -1.0;
        def.planner = "kpiece";
        def.mode = KPMP_MODE_KAPPA;
        def.seed = seed;
        def.time_limit_s = timeLimit;
        def.max_propagations = budget;
        return resolveSettings(scene, def);
    }

    /// Why a world failed.
    enum Failure
    {
        kNone,
        kRuleBroken,   ///< a state broke a rule (nothing undoes it)
        kPlanOver,     ///< the plan ended short of the goal (open loop, or no replans left)
        kNoReplan,     ///< a replan found no path in its budget
        kBadStart,     ///< the measured world is no valid start (a scene derived from it is refused)
        kFailures
    };
    const char *const kFailureNames[] = {"", "rule broken", "plan over", "replan unsolved", "start refused"};

    struct Execution
    {
        bool succeeded = false;
        Failure failure = kNone;
        int replans = 0;
        double replanSeconds = 0.0;
    };

    /// Executes `plan` (planned on `nominal`, expecting `expected` states) in drawn world `w`,
    /// replanning from measured states when `closed` and the world departs from the plan.
    Execution execute(const std::shared_ptr<const LoadedScene> &nominal, const DrawnWorld &w, Solution plan,
                      bool closed, const Options &o)
    {
        const Problem judge(nominal->scene, *nominal->geometry, *nominal->reasoner, KPMP_MODE_KAPPA, 1, 1, 1);
        const auto &checker = *static_cast<const PhysicsValidityChecker *>(judge.si()->getStateValidityChecker().get());
        const Goal &goal = nominal->scene.goal;
        Execution e;
        WorldState s = w.start;
        judge.space().settle(s);
        e.failure = kRuleBroken;
        if (!checker.whyInvalid(s).empty())
            return e;
        std::vector<PlayedStep> steps = playedSteps(nominal->scene, plan.steps);
        std::size_t k = 0, executed = 0;
        const std::size_t most = 5 * std::max<std::size_t>(steps.size(), 50);
        while (!goalReached(goal, s))
        {
            if (k >= steps.size() || executed >= most)
            {
                e.failure = kPlanOver;
                if (!closed || e.replans >= o.replans || executed >= most)
                    return e;  // the plan is over short of the goal
            }
            else
            {
                const std::string why =
                    playStep(judge, w.scene, *w.geometry, s, steps[k].actuation, steps[k].boxSteps, true);
                ++k;
                ++executed;
                e.failure = kRuleBroken;
                if (!why.empty())
                    return e;  // a rule broken: nothing undoes it
                if (goalReached(goal, s))
                    break;
                if (!closed || placeDeviation(s, plan.states[k]) <= o.tolerance)
                    continue;
                if (e.replans >= o.replans)
                    continue;  // no replans left: play the rest as it is
            }
            // Plan again from the world as it is, in the model's physics.
            const auto t0 = std::chrono::steady_clock::now();
            ++e.replans;
            try
            {
                const std::shared_ptr<const LoadedScene> here = deriveScene(stateOf(nominal, s), goal);
                PlannerSession session(here, settingsFor(here->scene, static_cast<std::uint32_t>(e.replans + 1),
                                                         o.timeLimit, o.replanBudget));
                Solution again = session.solve();
                e.replanSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                e.failure = kNoReplan;
                if (!again.solved)
                    return e;
                plan = std::move(again);
                steps = playedSteps(here->scene, plan.steps);
                k = 0;
            }
            catch (const Error &error)
            {
                if (std::getenv("KPMP_BENCH_VERBOSE"))
                    std::fprintf(stderr, "replan refused: %s\n", error.what());
                e.replanSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                e.failure = kBadStart;
                return e;  // the measured world is no valid start of a plan
            }
        }
        e.succeeded = true;
        e.failure = kNone;
        return e;
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // the planners' chatter, once per replan
    Options o;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const bool v = i + 1 < argc;
        if (a == "--seeds" && v)
            o.seeds = std::atoi(argv[++i]);
        else if (a == "--worlds" && v)
            o.worlds = static_cast<std::size_t>(std::atoll(argv[++i]));
        else if (a == "--time-limit" && v)
            o.timeLimit = std::atof(argv[++i]);
        else if (a == "--replan-budget" && v)
            o.replanBudget = static_cast<std::size_t>(std::atoll(argv[++i]));
        else if (a == "--replans" && v)
            o.replans = std::atoi(argv[++i]);
        else if (a == "--tolerance" && v)
            o.tolerance = std::atof(argv[++i]);
        else if (a == "--uncertainty" && v)
        {
            if (!bench::readTextFile(argv[++i], o.uncertainty))
            {
                std::fprintf(stderr, "replanning_bench: cannot open %s\n", argv[i]);
                return 2;
            }
        }
        else if (!a.empty() && a[0] == '-')
        {
            std::fprintf(stderr, "replanning_bench: unknown option %s\n", a.c_str());
            return 2;
        }
        else
            o.scenes.push_back(a);
    }
    if (o.scenes.empty() || o.uncertainty.empty())
    {
        std::fprintf(stderr, "usage: replanning_bench --uncertainty FILE [--seeds N] [--worlds W] [--time-limit S] "
                             "[--replan-budget P] [--replans R] [--tolerance M] SCENE...\n");
        return 2;
    }
    std::printf("open against closed loop: kappa-kpiece plans, %d seeds, each executed in %zu fresh worlds; replan "
                "when the world is %.2f m from the plan, at most %d times, %zu propagations each\n\n",
                o.seeds, o.worlds, o.tolerance, o.replans, o.replanBudget);
    std::printf("| scene | plans | open loop success %% | closed loop success %% | replans per world | replan time "
                "per world s | closed loop failures |\n|---|---|---|---|---|---|---|\n");
    try
    {
        for (const std::string &path : o.scenes)
        {
            const std::shared_ptr<const LoadedScene> nominal = loadSceneFile(path);
            Scene spreads = nominal->scene;
            applyUncertaintyText(spreads, o.uncertainty);
            validateRobot(spreads);
            double open = 0.0, closed = 0.0, replans = 0.0, seconds = 0.0;
            int plans = 0;
            std::size_t failures[kFailures] = {};
            for (int seed = 1; seed <= o.seeds; ++seed)
            {
                PlannerSession session(nominal, settingsFor(nominal->scene, static_cast<std::uint32_t>(seed),
                                                            o.timeLimit, 0));
                const Solution plan = session.solve();
                if (!plan.solved)
                    continue;
                ++plans;
                int openOk = 0, closedOk = 0;
                for (std::size_t i = 0; i < o.worlds; ++i)
                {
                    std::unique_ptr<DrawnWorld> w;
                    try
                    {
                        w = drawWorld(spreads, 1000u + static_cast<std::uint32_t>(seed), i);
                    }
                    catch (const Error &)
                    {
                        continue;  // a start that never comes to rest: no execution at all
                    }
                    openOk += execute(nominal, *w, plan, false, o).succeeded ? 1 : 0;
                    const Execution c = execute(nominal, *w, plan, true, o);
                    closedOk += c.succeeded ? 1 : 0;
                    ++failures[c.failure];
                    replans += c.replans;
                    seconds += c.replanSeconds;
                }
                const double n = static_cast<double>(o.worlds);
                open += openOk / n;
                closed += closedOk / n;
                std::fprintf(stderr, "%s seed %d: open %.0f %%, closed %.0f %%\n", nominal->scene.name.c_str(), seed,
                             100.0 * openOk / n, 100.0 * closedOk / n);
            }
            const double worlds = static_cast<double>(plans) * static_cast<double>(o.worlds);
            std::string why;
            for (int f = kRuleBroken; f < kFailures; ++f)
                if (failures[f] > 0)
                    why += (why.empty() ? "" : ", ") + std::string(kFailureNames[f]) + " " + std::to_string(failures[f]);
            std::printf("| %s | %d/%d | %.1f | %.1f | %.2f | %.2f | %s |\n", nominal->scene.name.c_str(), plans, o.seeds,
                        plans ? 100.0 * open / plans : 0.0, plans ? 100.0 * closed / plans : 0.0,
                        worlds > 0 ? replans / worlds : 0.0, worlds > 0 ? seconds / worlds : 0.0,
                        why.empty() ? "-" : why.c_str());
            std::fflush(stdout);
        }
    }
    catch (const Error &e)
    {
        std::fprintf(stderr, "replanning_bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
