#pragma once
// One planner over a loaded scene: settings resolved against the scene's
// defaults, and solve() running OMPL to a Solution with its replay check.
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "robustness/drawn_world.hpp"
#include "robustness/plan_judge.hpp"
#include "loading/loaded_scene.hpp"
#include "paths/solution.hpp"
#include "planning/planner_table.hpp"

namespace ompl::base
{
    class Planner;
}

namespace kpmp
{
    struct Replay;
    class SliceGate;
    class Problem;

    struct PlannerSettings
    {
        std::string planner;
        kpmp_mode mode = KPMP_MODE_KAPPA;
        std::uint32_t seed = 1;
        double timeLimit = 30.0;
        int minControlSteps = 1, maxControlSteps = 10;
        double goalBias = -1.0;
        kpmp_progress_fn progress = nullptr;
        void *progressUser = nullptr;
        double progressInterval = 0.5;
        std::size_t maxTreeStates = 0;    ///< 0: no limit
        std::size_t maxPropagations = 0;  ///< the work budget; 0: no limit
        ParameterValues parameters;       ///< the planner's parameters (planner table keys)
        unsigned threads = 1;             ///< searches racing on the query (derived seeds); kappa-first: at least 2
        long long shortcutBudget = 0;     ///< re-simulated steps for shortcutting; 0: the default (session_path.cpp); < 0: off
        kpmp_shortcut_cost shortcutCost = KPMP_SHORTCUT_DURATION;  ///< what shortcutting lowers
    };

    /// The seed of racing search `k` of a solve with `seed` (k = 0: the seed itself).
    std::uint32_t raceSeed(std::uint32_t seed, unsigned k);

    /// The scene's defaults overridden by the non-default fields of `def`.
    /// Throws kpmp::Error (KPMP_E_INVALID_ARGUMENT) naming a bad field.
    PlannerSettings resolveSettings(const Scene &scene, const kpmp_planner_def &def);

    class PlannerSession
    {
    public:
        PlannerSession(std::shared_ptr<const LoadedScene> scene, PlannerSettings settings);
        Solution solve();
        void cancel()
        {
            cancel_.store(true);
        }
        /// A cancel request from outside that the next solve does not clear (a query's, which
        /// may come before its solve starts); it must outlive the session's solves.
        void cancelWith(const std::atomic<bool> *request)
        {
            parentCancel_ = request;
        }
        const PlannerSettings &settings() const
        {
            return settings_;
        }
        const std::shared_ptr<const LoadedScene> &scene() const
        {
            return scene_;
        }
        /// Runs the next solve in slices: it pauses at `gate` (session/slice_gate.hpp), which must outlive it.
        void setGate(SliceGate *gate)
        {
            gate_ = gate;
        }
        /// Sets one of the planner's parameters (a key of its planner table row).
        /// Throws KPMP_E_INVALID_ARGUMENT naming the key when the planner has no
        /// such parameter or the value is out of its range.
        void setParameter(const std::string &key, double value);
        /// Spreads laid on the scene's for the worlds robust planning draws (JSON text as kpmp
        /// robustness --uncertainty takes it; empty: the scene's own). Throws kpmp::Error naming a
        /// bad field.
        void setUncertainty(const std::string &json);

    private:
        /// Several objects to place with `place_stages` 1: one search per object, each from the
        /// state the previous left and keeping the objects before it in place; the searches' paths
        /// joined into one, replayed from the start and judged as any (session/place_stages.cpp).
        Solution solveInStages();
        struct Race
        {
            std::atomic<bool> over{false};
            std::atomic<int> winner{-1};  ///< index of the search whose exact solution won
            std::atomic<int> reporter{0};  ///< index of the search that reports progress
        };
        /// One search in `mode` (kappa, plain or plain-narrow) with `seed`; nullopt when another
        /// search of the race won first, or, in kappa-first, when kappa's rules alone refuse the start.
        std::optional<Solution> solveOne(std::uint32_t seed, kpmp_mode mode, unsigned index, Race &race);
        /// Shortens an exact solution's path (shortcut.hpp) and replays it again.
        void shortcut(Solution &sol);
        /// Takes `r` as the solution's path: states, steps, goal distance, replay verdict.
        void setPath(Solution &sol, Replay &&r) const;
        /// replay_ok: a path was returned, OMPL's check passed, the replay and every full-world
        /// propagation agree with the plan, and an exact path's replay ends in the goal.
        bool replayVerdict(const Solution &sol) const;
        /// Replays `sol.segments` (the path the planner found, ending at the `planned` states),
        /// judges every propagation in full worlds and takes the replay as the path;
        /// `endAtFirstArrival`: the path cut first at the step that first reaches the goal.
        void judgePath(Solution &sol, std::vector<WorldState> planned, bool endAtFirstArrival) const;
        /// Robust planning (robust.particles > 0; session/robust_planning.cpp): the worlds drawn once per
        /// solve, from the scene (with setUncertainty's spreads) and a seed derived from the solve's.
        std::size_t robustParticles() const;
        void drawRobustWorlds();
        /// Gives a search's problem the drawn worlds.
        void armRobust(Problem &problem) const;
        /// The worlds a robust plan is judged in (robustness/plan_judge.hpp): the nominal one, the
        /// planning worlds and `more`, each from its start.
        std::vector<ParticleWorld> judgeWorlds(const std::vector<std::unique_ptr<DrawnWorld>> &more,
                                                  const Problem &judge) const;
        /// The robust.shortcut_worlds worlds that judge shortcut edits besides the planning ones:
        /// drawn from a seed of their own, stratified as the planning worlds are.
        std::vector<std::unique_ptr<DrawnWorld>> drawShortcutWorlds() const;
        /// The returned path's share of the planning worlds, into the solution.
        void judgeRobust(Solution &sol) const;
        /// solve() but for robust planning's worlds: one search, a race, or stages.
        Solution solveSearches();

        /// A stage's session stops when its parent is cancelled (solveInStages).
        const std::atomic<bool> *parentCancel_ = nullptr;
        /// A solution's figures of the search so far (no path yet); `withTree`: the tree's
        /// states counted and its edges copied (a full read of the tree).
        Solution solutionHeader(const Problem &problem, const ompl::base::Planner &planner, std::uint32_t seed,
                                double planningTime, bool withTree = true) const;
        /// When a timed part of a solve began, and how long a sliced solve had paused by then.
        struct WorkingClock
        {
            std::chrono::steady_clock::time_point start;
            double pausedAtStart = 0.0;
        };
        WorkingClock startClock() const;
        /// Seconds of work since `c` started: a sliced solve's pauses left out.
        double seconds(const WorkingClock &c) const;

        std::shared_ptr<const LoadedScene> scene_;
        PlannerSettings settings_;
        std::atomic<bool> cancel_{false};
        SliceGate *gate_ = nullptr;
        std::optional<Scene> uncertainScene_;  ///< the scene with setUncertainty's spreads
        std::vector<std::unique_ptr<DrawnWorld>> drawn_;
    };
}  // namespace kpmp
