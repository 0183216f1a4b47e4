// A solve's path made final: the controls replayed from the start and judged
// in full worlds (the replay is the path a caller gets), cut where it first
// reaches the goal, checked by OMPL's PathControl::check(), and shortened by
// re-simulated edits (shortcut/shortcut.hpp) within the budget and time the
// search left.
#include "session/planner_session.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <thread>

#include <ompl/control/PathControl.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "paths/replay.hpp"
#include "planning/goal.hpp"
#include "shortcut/shortcut.hpp"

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

    void PlannerSession::judgePath(Solution &sol, std::vector<WorldState> planned, bool endAtFirstArrival) const
    {
        const LoadedScene &ls = *scene_;
        // The path as an executor sees it: the controls replayed from the start,
        // and each propagation judged by a world of every body.
        const Problem judge(ls.scene, *ls.geometry, *ls.reasoner, sol.mode, 1, 1, 1);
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

    namespace
    {
        std::size_t defaultShortcutBudget(const Solution &sol)
        {
            // As many steps as the search propagated, and at least twice what re-simulating the rest
            // of the path from each of its controls costs (each edit re-simulates from where it
            // starts): a path a quick search found is still edited along its length. Chosen on
            // generated scenes (bench/notebook, "shortcutting runs below the speed limit").
            std::size_t rest = 0, pass = 0;
            for (std::size_t i = sol.segments.size(); i-- > 0;)
            {
                rest += sol.segments[i].steps;
                pass += rest;
            }
            return std::max<std::size_t>(sol.propagations, 2 * pass);
        }
    }  // namespace

    void PlannerSession::shortcut(Solution &sol)
    {
        // Shortcutting by re-simulation, within a budget of re-simulated steps
        // (defaultShortcutBudget unless the settings give one) and within what the time limit
        // leaves after the search.
        const PlannerSettings &st = settings_;
        if (!sol.exact || st.shortcutBudget < 0 || sol.replayMaxError > kReplayTolerance)
            return;
        const LoadedScene &ls = *scene_;
        const WorkingClock shortcutting = startClock();
        const std::size_t budget =
            st.shortcutBudget > 0 ? static_cast<std::size_t>(st.shortcutBudget) : defaultShortcutBudget(sol);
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
        const Problem judge(ls.scene, *ls.geometry, *ls.reasoner, sol.mode, 1, 1, 1);
        std::vector<std::unique_ptr<DrawnWorld>> moreWorlds;  // the judge's worlds refer to them
        std::unique_ptr<PlanJudge> robustJudge;
        std::optional<Problem> secondJudge;  // the judge's second thread, where there is a second core
        if (!drawn_.empty())
        {
            moreWorlds = drawShortcutWorlds();
            if (std::thread::hardware_concurrency() > 1)
                secondJudge.emplace(ls.scene, *ls.geometry, *ls.reasoner, sol.mode, 1, 1, 1);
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
        ShortcutResult cut = shortcutPath(ls, sol.mode, sol.segments, budget,
                                          static_cast<unsigned>(st.maxControlSteps), st.shortcutCost, stop, keepsShare);
        sol.shortcutEdits = cut.accepted;
        sol.shortcutSteps = cut.steps;
        if (cut.accepted > 0)
        {
            // One problem of its own for the replay and OMPL's check of the final path.
            const Problem problem(ls.scene, *ls.geometry, *ls.reasoner, sol.mode, st.minControlSteps,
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
