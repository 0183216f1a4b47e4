#include "app/planner_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "core/error.hpp"
#include "core/names.hpp"
#include "core/random.hpp"
#include "planning/goal.hpp"
#include "app/replay.hpp"
#include "app/robustness.hpp"
#include "app/live_state.hpp"
#include "app/shortcut.hpp"
#include "app/slice_gate.hpp"
#include "app/tree_path.hpp"
#include "planning/validity_checker.hpp"
#include "scene/scene_parser.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kpmp
{
    namespace
    {
        // Replayed states must match the planned ones exactly: both come from
        // fresh worlds built from identical states.
        constexpr double kReplayTolerance = 1e-9;
    }  // namespace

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

    PlannerSession::PlannerSession(std::shared_ptr<const LoadedScene> scene, PlannerSettings settings)
      : scene_(std::move(scene)), settings_(std::move(settings))
    {
    }

    namespace
    {
        /// OMPL checks the goal at a motion's end; a motion of several steps may reach it sooner. The
        /// path, its tree states and its replay are cut at the step that first reaches it, where a
        /// replay or an executor stops.
        void cutAtFirstArrival(const Goal &goal, std::vector<Segment> &segments, std::vector<WorldState> &planned,
                               Replay &r)
        {
            std::size_t k = 0;  // the step's index in r.states (0: the start)
            for (std::size_t i = 0; i < segments.size(); ++i)
                for (unsigned s = 0; s < segments[i].steps; ++s)
                    if (goalReached(goal, r.states[++k]))
                    {
                        // A segment cut short no longer ends at its tree state.
                        const bool whole = s + 1 == segments[i].steps;
                        segments[i].steps = s + 1;
                        segments.resize(i + 1);
                        planned.resize(std::min(planned.size(), whole ? i + 1 : i));
                        r.states.resize(k + 1);
                        r.steps.resize(k);
                        r.segmentEnds.resize(i + 1);
                        r.segmentEnds[i] = k;
                        return;
                    }
        }

        /// OMPL's own check of a path given as replayed states and controls:
        /// it re-propagates every control and compares with the states.
        bool checkPath(const Problem &problem, const Replay &r, const std::vector<Segment> &segments)
        {
            const oc::SpaceInformationPtr &si = problem.si();
            oc::PathControl path(si);
            ob::State *s = si->allocState();
            problem.space().write(r.states.front(), s);
            path.append(s);
            for (std::size_t i = 0; i < segments.size(); ++i)
            {
                oc::Control *c = si->allocControl();
                double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
                std::copy(segments[i].control.begin(), segments[i].control.end(), u);
                problem.space().write(r.states[r.segmentEnds[i]], s);
                path.append(s, c, segments[i].steps * si->getPropagationStepSize());
                si->freeControl(c);
            }
            si->freeState(s);
            return path.check();
        }
    }  // namespace

    Solution PlannerSession::solutionHeader(const Problem &problem, const ob::Planner &planner, std::uint32_t seed,
                                            double planningTime) const
    {
        const LoadedScene &ls = *scene_;
        Solution sol;
        sol.scene = ls.scene.name;
        sol.planner = settings_.planner;
        sol.mode = settings_.mode;
        sol.seed = seed;
        sol.planningTime = planningTime;
        sol.propagations = problem.propagations();
        sol.propagationsMove = problem.propagations(KPMP_LOCATION_MOVE);
        sol.propagationsInteraction = problem.propagations(KPMP_LOCATION_INTERACTION);
        sol.propagationsContact = problem.propagations(KPMP_LOCATION_CONTACT);
        for (const MovableObject &m : ls.scene.movable)
            sol.objectNames.push_back(m.name);
        ob::PlannerData data(problem.si());
        planner.getPlannerData(data);
        sol.treeStates = data.numVertices();
        std::vector<unsigned int> out;
        for (unsigned int v = 0; v < data.numVertices(); ++v)
        {
            if (gate_ && v % 256 == 255)
                gate_->tick();  // a large tree takes long to read: a sliced solve may pause here
            const Vec2 a = problem.space().toolPosition(data.getVertex(v).getState());
            data.getEdges(v, out);
            for (unsigned int e : out)
            {
                const Vec2 b = problem.space().toolPosition(data.getVertex(e).getState());
                sol.treeEdges.push_back({a.x, a.y, b.x, b.y});
            }
        }
        return sol;
    }

    std::uint32_t raceSeed(std::uint32_t seed, unsigned k)
    {
        if (k == 0)
            return seed;
        // splitmix64 of (seed, k): nearby seeds and indices give unrelated streams.
        const auto s = static_cast<std::uint32_t>(splitmix64(static_cast<std::uint64_t>(seed) << 32 | k));
        return s == 0 ? 1u : s;
    }

    Solution PlannerSession::solve()
    {
        cancel_.store(false);
        drawRobustWorlds();
        Solution sol = solveSearches();
        judgeRobust(sol);
        return sol;
    }

    Solution PlannerSession::solveSearches()
    {
        struct StepPausesOff  // whatever ends the solve, this thread's step hook goes with it
        {
            SliceGate *gate;
            ~StepPausesOff()
            {
                if (gate)
                    gate->pauseAtSteps(false);
            }
        } off{gate_};
        const auto stages = settings_.parameters.find("place_stages");
        if (stages != settings_.parameters.end() && stages->second >= 1.0 && scene_->scene.goal.place.size() > 1 &&
            !gate_)
        {
            if (!drawn_.empty())
                throw Error(KPMP_E_INVALID_ARGUMENT, "robust.particles: not with place_stages 1 (each stage would "
                                                     "start its drawn worlds afresh)");
            return solveInStages();
        }
        const unsigned n = settings_.threads > 1 ? settings_.threads : 1;
        Race race;
        if (n == 1)
        {
            Solution sol = std::move(*solveOne(settings_.seed, 0, race));
            shortcut(sol);
            return sol;
        }
        // N searches with derived seeds race on the query; the first exact
        // solution wins and stops the others within one expansion. Each search
        // is exactly a solve with its seed alone (nothing a planner draws
        // depends on other threads), so the winning seed reproduces the path.
        std::vector<std::optional<Solution>> results(n);
        std::vector<std::exception_ptr> errors(n);
        const auto run = [&](unsigned k) {
            try
            {
                results[k] = solveOne(raceSeed(settings_.seed, k), k, race);
            }
            catch (...)
            {
                errors[k] = std::current_exception();
                race.over.store(true);
            }
        };
        std::vector<std::thread> others;
        for (unsigned k = 1; k < n; ++k)
            others.emplace_back(run, k);
        run(0);
        for (std::thread &t : others)
            t.join();
        for (const std::exception_ptr &e : errors)
            if (e)
                std::rethrow_exception(e);
        const int w = race.winner.load();
        if (w >= 0)
        {
            Solution sol = std::move(*results[static_cast<std::size_t>(w)]);
            shortcut(sol);  // on this thread, after the others are gone
            return sol;
        }
        // No exact solution: the approximate one that ends nearest the goal (the lowest index on a tie).
        std::size_t best = 0;
        for (std::size_t k = 1; k < n; ++k)
            if (results[k] && (!results[best] || results[k]->goalDistance < results[best]->goalDistance))
                best = k;
        return std::move(*results[best]);
    }

    std::optional<Solution> PlannerSession::solveOne(std::uint32_t seed, unsigned index, Race &race)
    {
        const LoadedScene &ls = *scene_;
        const PlannerSettings &st = settings_;
        // A fresh problem per solve: repeated solves start from nothing and agree.
        Problem problem(ls.scene, *ls.geometry, *ls.reasoner, st.mode, st.minControlSteps, st.maxControlSteps, seed);
        armRobust(problem);
        problem.setDirectedSamples(static_cast<unsigned>(parameterValue(st.parameters, "directed_samples")));

        WorldState start;
        problem.startState(start);
        const auto *checker = static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        const std::string why = checker->whyInvalid(start);
        if (!why.empty())
            throw Error(KPMP_E_SCENE, "robot.start: the start state is invalid in " + std::string(modeName(st.mode)) +
                                          " mode: " + why +
                                          (st.mode == KPMP_MODE_KAPPA && startRuleBroken(ls, KPMP_MODE_PLAIN).empty()
                                               ? " (plain and plain-narrow modes accept it)"
                                               : ""));

        ob::PlannerPtr planner;
        ob::ProblemDefinitionPtr pdef;
        {
            // The planner's, its samplers' and the goal's random streams are
            // seeded from our seed alone (setLocalSeed). What OMPL keeps private
            // (SyCLoP's region picker, the nearest-neighbour structures' pivot
            // choice) draws from the process-wide generator when constructed:
            // re-seeded here, under the lock that every RNG construction in kpmp
            // holds, those draws are a function of our seed too.
            std::lock_guard<std::recursive_mutex> lock(rngConstructionMutex());
            const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // setSeed complains once RNGs exist; expected here
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
            planner = findPlanner(st.planner)->make(problem, st.parameters);
            pdef = problem.makeProblemDefinition();
            planner->setProblemDefinition(pdef);
            planner->setup();
        }

        const WorkingClock searching = startClock();
        double nextReport = st.progressInterval;
        // States alive before the search starts are not the tree's.
        const std::size_t baseStates = problem.space().liveStates();
        const auto treeStates = [&] {
            const std::size_t live = problem.space().liveStates();
            return live > baseStates ? live - baseStates : 0;
        };
        // What the state limit bounds: the tree's states and, in robust planning, every drawn
        // world's state kept beside a nominal one (K of them for each propagation's end), which
        // outgrow the tree: they are kept for every propagation, taken into the tree or not.
        const auto keptStates = [&] {
            const RobustWorlds *robust = problem.robust();
            return treeStates() + (robust ? robust->stored() * robust->count() : 0);
        };
        // OMPL evaluates this between iterations: every stop request (cancel,
        // time, state limit, work budget, progress) takes effect within one
        // expansion. The state limit and the work budget are counted, not timed:
        // a solve they end is the same on any machine.
        const ob::PlannerTerminationCondition ptc([&]() {
            if (gate_)
                gate_->checkpoint(problem.propagations());  // a sliced solve pauses here, between expansions
            if (cancel_.load(std::memory_order_relaxed) || race.over.load(std::memory_order_relaxed) ||
                (parentCancel_ && parentCancel_->load(std::memory_order_relaxed)))
                return true;
            if (st.maxTreeStates > 0 && keptStates() >= st.maxTreeStates)
                return true;
            if (st.maxPropagations > 0 && problem.propagations() >= st.maxPropagations)
                return true;
            const double elapsed = seconds(searching);
            if (elapsed >= st.timeLimit)
                return true;
            if (st.progress && index == 0 && elapsed >= nextReport)
            {
                nextReport = elapsed + st.progressInterval;
                if (st.progress(st.progressUser, elapsed, problem.propagations(), treeStates()) != 0)
                    cancel_.store(true);
            }
            return cancel_.load(std::memory_order_relaxed);
        });
        if (gate_)
            gate_->setBestSource([&] {
                Solution best = solutionHeader(problem, *planner, seed, seconds(searching));
                best.segments = treePathNearestGoal(problem, *planner, pdef);
                best.approximate = true;
                best.pathCheckOk = true;  // a path of the tree's own motions (tree_path.hpp), replayed below
                judgePath(best, {}, false);
                return best;
            });
        const ob::PlannerStatus status = planner->solve(ptc);
        if (gate_)
        {
            gate_->setBestSource(nullptr);
            gate_->checkpoint(problem.propagations());  // the search's last expansions counted
            gate_->pauseAtSteps(true);  // what follows pauses before each step it simulates
        }
        // Exact means the path reaches the goal, as the problem definition records it:
        // OMPL 1.5.2's SyCLoP returns EXACT_SOLUTION for any path it adds, its
        // best-so-far approximate one included.
        const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();
        const bool approximate = !exact && pdef->hasSolution();
        if (exact)
        {
            int none = -1;
            if (race.winner.compare_exchange_strong(none, static_cast<int>(index)))
                race.over.store(true);  // the others stop within one expansion
        }
        else if (race.winner.load() >= 0)
            return std::nullopt;  // another search won: nothing of this one is wanted

        Solution sol = solutionHeader(problem, *planner, seed, seconds(searching));
        if (status == ob::PlannerStatus::CRASH || status == ob::PlannerStatus::INVALID_START ||
            status == ob::PlannerStatus::INVALID_GOAL || status == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
            throw Error(KPMP_E_PLANNER, st.planner + ": " + status.asString());

        // "solved" means the goal is reached; an approximate path is reported as such.
        const bool cancelled = cancel_.load(std::memory_order_relaxed) ||
                               (parentCancel_ && parentCancel_->load(std::memory_order_relaxed));
        sol.end = exact       ? KPMP_QUERY_END_SOLVED
                  : cancelled ? KPMP_QUERY_END_CANCELLED
                  : st.maxPropagations > 0 && problem.propagations() >= st.maxPropagations ? KPMP_QUERY_END_WORK
                  : st.maxTreeStates > 0 && keptStates() >= st.maxTreeStates              ? KPMP_QUERY_END_STATES
                                                                                          : KPMP_QUERY_END_TIME;
        sol.exact = exact;
        sol.solved = sol.exact;
        sol.approximate = approximate;
        const bool hasPath = sol.exact || sol.approximate;
        std::vector<WorldState> planned;  // the tree's states at the end of each control
        if (hasPath)
        {
            auto &path = *pdef->getSolutionPath()->as<oc::PathControl>();
            sol.pathCheckOk = path.check();
            const double dt = problem.si()->getPropagationStepSize();
            for (std::size_t i = 0; i < path.getControlCount(); ++i)
            {
                const double *u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
                const unsigned dims = problem.controlDimension();
                sol.segments.push_back({std::vector<double>(u, u + dims),
                                        static_cast<unsigned>(std::lround(path.getControlDuration(i) / dt))});
                WorldState w;
                problem.space().read(path.getState(i + 1), w);
                planned.push_back(std::move(w));
            }
        }

        // A robust goal is the worlds' share, not the nominal state: its path ends where the search found it.
        judgePath(sol, std::move(planned), sol.exact && !problem.robust());
        if (problem.robust())
            sol.robustUnknownStates = problem.robust()->misses();
        return sol;
    }

    void PlannerSession::judgePath(Solution &sol, std::vector<WorldState> planned, bool endAtFirstArrival) const
    {
        const LoadedScene &ls = *scene_;
        // The path as an executor sees it: the controls replayed from the start,
        // and each propagation judged by a world of every body.
        const Problem judge(ls.scene, *ls.geometry, *ls.reasoner, settings_.mode, 1, 1, 1);
        Replay r = replayPath(judge, sol.segments);
        if (endAtFirstArrival)
            cutAtFirstArrival(ls.scene.goal, sol.segments, planned, r);
        double worst = fullWorldDeviation(judge, sol.segments, r);
        for (std::size_t i = 0; i < planned.size(); ++i)
            worst = std::max(worst, stateDeviation(planned[i], r.states[r.segmentEnds[i]]));
        sol.replayMaxError = worst;
        sol.figures = pathFigures(r);
        sol.before = sol.figures;
        setPath(sol, std::move(r));
    }

    PlannerSession::WorkingClock PlannerSession::startClock() const
    {
        return {std::chrono::steady_clock::now(), gate_ ? gate_->pausedSeconds() : 0.0};
    }

    double PlannerSession::seconds(const WorkingClock &c) const
    {
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
        return total - (gate_ ? gate_->pausedSeconds() - c.pausedAtStart : 0.0);
    }

    void PlannerSession::setPath(Solution &sol, Replay &&r) const
    {
        const Scene &scene = scene_->scene;
        sol.states = std::move(r.states);
        sol.steps = std::move(r.steps);
        sol.goalDistance = goalDistance(scene.goal, sol.states.back());
        sol.placed = placeOutcomes(scene.goal, sol.states.back());
        sol.replayOk = replayVerdict(sol);
    }

    bool PlannerSession::replayVerdict(const Solution &sol) const
    {
        return (sol.exact || sol.approximate) && sol.pathCheckOk && sol.replayMaxError <= kReplayTolerance &&
               (!sol.exact || goalReached(scene_->scene.goal, sol.states.back()));
    }

    void PlannerSession::shortcut(Solution &sol)
    {
        // Shortcutting by re-simulation, within a budget of re-simulated steps (by default as
        // many as the search propagated: it costs about as much again at most) and within what
        // the time limit leaves after the search.
        const PlannerSettings &st = settings_;
        if (!sol.exact || st.shortcutBudget < 0 || sol.replayMaxError > kReplayTolerance)
            return;
        const LoadedScene &ls = *scene_;
        const WorkingClock shortcutting = startClock();
        const std::size_t budget = st.shortcutBudget > 0 ? static_cast<std::size_t>(st.shortcutBudget) : sol.propagations;
        // On the solving thread, as the search: cancel() and the progress callback reach it too
        // (the callback sees the time and propagation steps of search and shortcutting together).
        double nextReport = st.progressInterval;  // s since shortcutting began
        const auto stop = [&](std::size_t steps) {
            if (cancel_.load(std::memory_order_relaxed) ||
                (parentCancel_ && parentCancel_->load(std::memory_order_relaxed)))
                return true;
            const double since = seconds(shortcutting);
            // The time limit bounds the search and shortcutting together: what the search left.
            if (sol.planningTime + since >= st.timeLimit)
                return true;
            if (st.progress && since >= nextReport)
            {
                nextReport = since + st.progressInterval;
                if (st.progress(st.progressUser, sol.planningTime + since, sol.propagations + steps, sol.treeStates) != 0)
                    cancel_.store(true);
            }
            return cancel_.load(std::memory_order_relaxed);
        };
        sol.shortcutCost = st.shortcutCost;
        // Robust planning: an edit is kept only when the edited path succeeds in as many of the
        // planning worlds, and of those and robust.shortcut_worlds more, as the path it edits
        // (its other checks are the nominal world's). A found path succeeds in all of its planning worlds
        // as a rule, so they alone cannot see an edit that makes it less robust; the more worlds
        // can (holonomic-push seed 3: an edit kept by the 9 planning worlds took the plan from
        // 85 % of 200 fresh worlds to 74 %).
        std::function<bool(const std::vector<Segment> &)> keepsShare;
        const Problem judge(ls.scene, *ls.geometry, *ls.reasoner, st.mode, 1, 1, 1);
        std::vector<std::unique_ptr<DrawnWorld>> moreWorlds;  // the judge's worlds refer to them
        std::unique_ptr<PlanJudge> robustJudge;
        std::optional<Problem> secondJudge;  // the judge's second thread, where there is a second core
        if (!drawn_.empty())
        {
            moreWorlds = drawShortcutWorlds();
            if (std::thread::hardware_concurrency() > 1)
                secondJudge.emplace(ls.scene, *ls.geometry, *ls.reasoner, st.mode, 1, 1, 1);
            robustJudge = std::make_unique<PlanJudge>(judge, judgeWorlds(moreWorlds, judge),
                                                      playedSteps(ls.scene, sol.steps), drawn_.size() + 1,
                                                      secondJudge ? &*secondJudge : nullptr);
            keepsShare = [&](const std::vector<Segment> &candidate) {
                PlanJudge &j = *robustJudge;
                const PlanJudge::Count was = j.successes(),
                                       now = j.judge(playedSteps(ls.scene, replayPath(judge, candidate).steps), was);
                if (now.first < was.first || now.all < was.all)
                    return false;
                j.accept();
                return true;
            };
        }
        ShortcutResult cut = shortcutPath(ls, st.mode, sol.segments, budget,
                                          static_cast<unsigned>(st.maxControlSteps), st.shortcutCost, stop, keepsShare);
        sol.shortcutEdits = cut.accepted;
        sol.shortcutSteps = cut.steps;
        if (cut.accepted > 0)
        {
            // One problem of its own for the replay and OMPL's check of the final path.
            const Problem problem(ls.scene, *ls.geometry, *ls.reasoner, st.mode, st.minControlSteps,
                                  st.maxControlSteps, sol.seed);
            Replay r = replayPath(problem, cut.segments);
            sol.segments = std::move(cut.segments);
            sol.figures = pathFigures(r);
            sol.pathCheckOk = checkPath(problem, r, sol.segments);
            sol.replayMaxError = fullWorldDeviation(problem, sol.segments, r);
            setPath(sol, std::move(r));
        }
        sol.shortcutTime = seconds(shortcutting);
    }
}  // namespace kpmp
