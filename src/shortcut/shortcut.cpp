#include "shortcut/shortcut.hpp"

#include "paths/path_simulator.hpp"

namespace kpmp
{
    namespace
    {
        using namespace shortcutting;

        /// The efforts a run tries: fastest first when the duration is the cost (a
        /// slower run may be the one that costs no more power), gentlest first when
        /// P is; the first that beats the path is kept. A balanced cost tries them
        /// all and keeps the best: each trades time for power differently.
        constexpr double kFastFirst[] = {1.0, 0.5, 0.25};
        constexpr double kGentleFirst[] = {0.25, 0.5, 1.0};

        /// How much shortcutting may still do: a budget of re-simulated steps, and a caller's stop.
        struct Work
        {
            std::size_t budget;
            unsigned maxControlSteps;  ///< the planner's: a merged segment may not hold a control longer
            Objective objective;
            const std::function<bool(std::size_t)> &stop;
            const std::function<bool(const std::vector<Segment> &)> &alsoKeeps;

            bool over(const ShortcutResult &r) const
            {
                return r.steps >= budget || (stop && stop(r.steps));
            }
        };

        /// Keeps `candidate`, whose trace `trial` is complete, when it beats the current path.
        bool keepIfBetter(std::vector<Segment> &candidate, Trace &trial, ShortcutResult &r, Trace &trace,
                          const Work &work)
        {
            if (!work.objective.better(trial.total, trace.total) || (work.alsoKeeps && !work.alsoKeeps(candidate)))
                return false;
            r.segments = std::move(candidate);
            trace = std::move(trial);
            ++r.accepted;
            return true;
        }

        /// Keeps `candidate` (re-simulated from segment `from`) when it beats the current path.
        bool tryEdit(PathSimulator &sim, std::vector<Segment> &candidate, std::size_t from, ShortcutResult &r, Trace &trace,
                     const Work &work)
        {
            ++r.tried;
            if (from >= trace.starts.size())
                return false;
            Trace trial = prefix(trace, from + 1);  // sim.run starts where segment `from` does
            return sim.run(candidate, from, trial, r.steps) && keepIfBetter(candidate, trial, r, trace, work);
        }

        /// A straight run from the start of segment i to `target` (the goal
        /// when null, or where segment j starts, the path going on from there),
        /// in effort order, kept when it beats the path. The run's own steps are
        /// simulated once: only the rest of the path is re-simulated after it.
        /// From a state that touches an object, a run to the goal first tries
        /// to end the push there: back off the object, out to its side, then
        /// on to the goal. A mobile base's run that meets a wall or a forbidden
        /// touch is not tried at the other efforts: it would meet it too.
        bool tryRun(PathSimulator &sim, std::size_t i, std::size_t j, ShortcutResult &r, Trace &trace, const Work &work)
        {
            const std::size_t n = r.segments.size();
            const bool toGoal = j >= n;
            // What the run replaces: it must cost less time and no more power (the path after it may gain the rest).
            const Cost &end = toGoal ? trace.total : trace.costs[j];
            const Cost replaced{end.time - trace.costs[i].time, end.power - trace.costs[i].power};
            Target to;
            if (!toGoal)
            {
                to.kind = Target::Kind::Point;
                to.point = {trace.starts[j].robot().pose.x, trace.starts[j].robot().pose.y};
            }
            std::vector<Target> release;
            const bool releases = toGoal && sim.releaseWaypoints(trace.starts[i], release);
            const kpmp_shortcut_cost cost = work.objective.cost;
            const bool tryAll = cost == KPMP_SHORTCUT_BALANCED;
            std::vector<Segment> bestCandidate;
            Trace best;
            bool found = false;
            Run run;
            for (int shape = releases ? 0 : 1; shape < 2 && !found; ++shape)
                for (double effort : cost == KPMP_SHORTCUT_POWER ? kGentleFirst : kFastFirst)
                {
                    if (work.over(r))
                        return found && keepIfBetter(bestCandidate, best, r, trace, work);
                    ++r.tried;
                    const bool ran =
                        shape == 0 ? sim.runVia(trace.starts[i], trace.costs[i], release, effort, replaced, run, r.steps)
                                   : sim.runTowards(trace.starts[i], trace.costs[i], to, effort, replaced, run,
                                                    r.steps);
                    if (!ran && run.blocked)
                        break;  // what blocks the way at one effort blocks it at the others
                    if (!ran)
                        continue;
                    std::vector<Segment> candidate(r.segments.begin(),
                                                   r.segments.begin() + static_cast<std::ptrdiff_t>(i));
                    candidate.insert(candidate.end(), run.segments.begin(), run.segments.end());
                    Trace trial = prefix(trace, i);
                    trial.starts.insert(trial.starts.end(), run.starts.begin(), run.starts.end());
                    trial.costs.insert(trial.costs.end(), run.costs.begin(), run.costs.end());
                    if (run.reachedGoal)  // the path ends with the run
                        trial.total = run.endCost;
                    else
                    {
                        candidate.insert(candidate.end(), r.segments.begin() + static_cast<std::ptrdiff_t>(j),
                                         r.segments.end());
                        trial.starts.push_back(run.end);
                        trial.costs.push_back(run.endCost);
                        if (!sim.run(candidate, candidate.size() - (n - j), trial, r.steps))
                            continue;
                    }
                    // The best of the efforts that beat the path (the first, unless all are tried);
                    // the other shape is not tried after one.
                    if (work.objective.better(trial.total, found ? best.total : trace.total))
                    {
                        bestCandidate = std::move(candidate);
                        best = std::move(trial);
                        found = true;
                        if (!tryAll)
                            break;
                    }
                }
            return found && keepIfBetter(bestCandidate, best, r, trace, work);
        }

        /// Local edits of segment i: drop it, halve its duration, hold the previous control through it.
        bool tryLocalEdits(PathSimulator &sim, std::size_t i, ShortcutResult &r, Trace &trace, const Work &work)
        {
            for (int edit = 0; edit < 3 && !work.over(r); ++edit)
            {
                std::vector<Segment> candidate = r.segments;
                std::size_t from = i;
                if (edit == 0)  // drop the segment
                {
                    if (candidate.size() < 2)
                        continue;
                    candidate.erase(candidate.begin() + static_cast<std::ptrdiff_t>(i));
                }
                else if (edit == 1)  // halve its duration
                {
                    if (candidate[i].steps < 2)
                        continue;
                    candidate[i].steps /= 2;
                }
                else  // hold the previous segment's control through it instead
                {
                    if (i == 0 || candidate[i - 1].steps + candidate[i].steps > work.maxControlSteps)
                        continue;
                    candidate[i - 1].steps += candidate[i].steps;
                    candidate.erase(candidate.begin() + static_cast<std::ptrdiff_t>(i));
                    from = i - 1;
                }
                if (tryEdit(sim, candidate, from, r, trace, work))
                    return true;
            }
            return false;
        }
    }  // namespace

    ShortcutResult shortcutPath(const LoadedScene &ls, kpmp_mode mode, const std::vector<Segment> &segments,
                                std::size_t budget, unsigned maxControlSteps, kpmp_shortcut_cost cost,
                                const std::function<bool(std::size_t)> &stop,
                                const std::function<bool(const std::vector<Segment> &)> &alsoKeeps)
    {
        ShortcutResult r;
        r.segments = segments;
        PathSimulator sim(ls, mode);
        Trace trace;
        trace.starts.resize(1);
        trace.costs.resize(1);
        sim.start(trace.starts[0]);
        if (!sim.run(r.segments, 0, trace, r.steps))
            return r;  // not an exact path as given: nothing to shorten
        const Work work{budget, maxControlSteps, Objective{cost, trace.total}, stop, alsoKeeps};
        // A path that wanders is mostly replaced by runs. First to the goal:
        // from the start (when nothing is in the way, one run is the whole
        // path), then from the last segment back: runs near the goal are short
        // and cheap, each kept one shortens the path's end, and a run from
        // earlier on replaces the runs after it when it beats them. A run that
        // meets a wall, or costs what it would replace, stops within a few steps. ...
        if (!tryRun(sim, 0, r.segments.size(), r, trace, work))
            for (std::size_t i = r.segments.size(); i-- > 1 && !work.over(r);)
                tryRun(sim, i, r.segments.size(), r, trace, work);
        // ... then to where a later segment starts, the rest following (every
        // trial re-simulates that rest): a quarter, half, three quarters of the way on.
        for (std::size_t i = 0; i + 2 < r.segments.size() && !work.over(r); ++i)
            for (double share : {0.25, 0.5, 0.75})
            {
                const std::size_t n = r.segments.size();
                const std::size_t j = i + 2 + static_cast<std::size_t>(share * static_cast<double>(n - i - 2));
                if (j < n && tryRun(sim, i, j, r, trace, work))
                    break;
            }
        // Then local edits, latest segment first, in passes until one changes nothing.
        for (bool improved = true; improved && !work.over(r);)
        {
            improved = false;
            for (std::size_t i = r.segments.size(); i-- > 0 && !work.over(r);)
                if (i < r.segments.size() && tryLocalEdits(sim, i, r, trace, work))
                {
                    improved = true;
                    break;
                }
        }
        return r;
    }
}  // namespace kpmp
