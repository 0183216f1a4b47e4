#include "session/planner_session.hpp"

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
#include "paths/replay.hpp"
#include "robustness/robustness.hpp"
#include "loading/live_state.hpp"
#include "session/slice_gate.hpp"
#include "paths/tree_path.hpp"
#include "planning/validity_checker.hpp"
#include "scene/scene_parser.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kpmp
{
    PlannerSession::PlannerSession(std::shared_ptr<const LoadedScene> scene, PlannerSettings settings)
      : scene_(std::move(scene)), settings_(std::move(settings))
    {
    }

    Solution PlannerSession::solutionHeader(const Problem &problem, const ob::Planner &planner, std::uint32_t seed,
                                            double planningTime, bool withTree) const
    {
        const LoadedScene &ls = *scene_;
        Solution sol;
        sol.scene = ls.scene.name;
        sol.planner = settings_.planner;
        sol.mode = problem.mode();  // kappa-first: the mode of the search whose path this is
        sol.seed = seed;
        sol.planningTime = planningTime;
        sol.propagations = problem.propagations();
        sol.propagationsMove = problem.propagations(KPMP_LOCATION_MOVE);
        sol.propagationsInteraction = problem.propagations(KPMP_LOCATION_INTERACTION);
        sol.propagationsContact = problem.propagations(KPMP_LOCATION_CONTACT);
        for (const MovableObject &m : ls.scene.movable)
            sol.objectNames.push_back(m.name);
        if (!withTree)
            return sol;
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
            if (settings_.mode == KPMP_MODE_KAPPA_FIRST)
                throw Error(KPMP_E_INVALID_ARGUMENT, "mode: kappa-first is not for place_stages 1 (each stage's path "
                                                     "could be another mode's, and the joined path has one)");
            return solveInStages();
        }
        const bool portfolio = settings_.mode == KPMP_MODE_KAPPA_FIRST;
        const unsigned n = std::max(settings_.threads, portfolio ? 2u : 1u);
        Race race;
        if (n == 1)
        {
            Solution sol = std::move(*solveOne(settings_.seed, settings_.mode, 0, race));
            shortcut(sol);
            return sol;
        }
        // N searches race on the query; the first exact solution wins and stops
        // the others within one expansion. Each search is exactly a solve with
        // its mode and seed alone (nothing a planner draws depends on other
        // threads), so the winner's mode and seed reproduce the path. Racing
        // searches of one mode have derived seeds; kappa-first's alternate kappa
        // and plain, each pair on one seed (search 0 kappa, 1 plain, 2 kappa with
        // the first derived seed, ...).
        std::vector<std::optional<Solution>> results(n);
        std::vector<std::exception_ptr> errors(n);
        const auto run = [&](unsigned k) {
            try
            {
                if (portfolio)
                    results[k] = solveOne(raceSeed(settings_.seed, k / 2), k % 2 ? KPMP_MODE_PLAIN : KPMP_MODE_KAPPA,
                                          k, race);
                else
                    results[k] = solveOne(raceSeed(settings_.seed, k), settings_.mode, k, race);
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

    std::optional<Solution> PlannerSession::solveOne(std::uint32_t seed, kpmp_mode mode, unsigned index, Race &race)
    {
        const LoadedScene &ls = *scene_;
        const PlannerSettings &st = settings_;
        // A fresh problem per solve: repeated solves start from nothing and agree.
        Problem problem(ls.scene, *ls.geometry, *ls.reasoner, mode, st.minControlSteps, st.maxControlSteps, seed);
        armRobust(problem);
        problem.setDirectedSamples(static_cast<unsigned>(parameterValue(st.parameters, "directed_samples")));

        WorldState start;
        problem.startState(start);
        const auto *checker = static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        const std::string why = checker->whyInvalid(start);
        if (!why.empty())
        {
            const bool plainAccepts = mode == KPMP_MODE_KAPPA && startRuleBroken(ls, KPMP_MODE_PLAIN).empty();
            // kappa-first: a start that breaks kappa's rules alone is the plain searches' to plan.
            if (plainAccepts && st.mode == KPMP_MODE_KAPPA_FIRST)
            {
                if (index == 0)
                    race.reporter.store(1);  // the first plain search reports progress instead
                return std::nullopt;
            }
            throw Error(KPMP_E_SCENE, "robot.start: the start state is invalid in " + std::string(modeName(mode)) +
                                          " mode: " + why + (plainAccepts ? " (plain and plain-narrow modes accept it)" : ""));
        }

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
        const std::size_t baseStates = problem.space().liveStates(), baseBlocks = problem.space().liveBlocks();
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
            if (st.progress && static_cast<int>(index) == race.reporter.load(std::memory_order_relaxed) &&
                elapsed >= nextReport)
            {
                nextReport = elapsed + st.progressInterval;
                if (st.progress(st.progressUser, elapsed, problem.propagations(), treeStates()) != 0)
                    cancel_.store(true);
            }
            return cancel_.load(std::memory_order_relaxed);
        });
        if (gate_)
            gate_->setBestSource([&] {
                // No copy of the tree beyond the path's: the states alive count it.
                Solution best = solutionHeader(problem, *planner, seed, seconds(searching), false);
                best.treeStates = treeStates();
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
        sol.treeBytes = problem.space().treeBytes(treeStates(), baseBlocks);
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

    PlannerSession::WorkingClock PlannerSession::startClock() const
    {
        return {std::chrono::steady_clock::now(), gate_ ? gate_->pausedSeconds() : 0.0};
    }

    double PlannerSession::seconds(const WorkingClock &c) const
    {
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
        return total - (gate_ ? gate_->pausedSeconds() - c.pausedAtStart : 0.0);
    }
}  // namespace kpmp
