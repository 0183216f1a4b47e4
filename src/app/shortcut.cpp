#include "app/shortcut.hpp"

#include <cmath>

#include <ompl/base/State.h>

#include "physics/goal_pose.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    namespace
    {
        /// A run towards a later point of the path ends this near it, m (the rest of the
        /// path starts from wherever the run ends and is re-simulated from there).
        constexpr double kRunTolerance = 0.05;
        /// The efforts a run tries: fastest first when the duration is the cost (a
        /// slower run may be the one that costs no more power), gentlest first when P is.
        constexpr double kFastFirst[] = {1.0, 0.5, 0.25};
        constexpr double kGentleFirst[] = {0.25, 0.5, 1.0};

        /// What a stretch of path costs: its duration and its share of P.
        struct Cost
        {
            double time = 0.0;   ///< s
            double power = 0.0;  ///< W, summed over steps as P is

            /// The edit rule: the chosen cost falls, the other does not rise.
            bool betterThan(const Cost &o, kpmp_shortcut_cost cost) const
            {
                return cost == KPMP_SHORTCUT_POWER ? power < o.power && time <= o.time
                                                   : time < o.time && power <= o.power;
            }
        };

        /// A straight run: its one-step controls, where each starts and what the
        /// path has cost by then, and where and at what cost the run ends.
        struct Run
        {
            std::vector<Segment> segments;
            std::vector<WorldState> starts;
            std::vector<Cost> costs;
            WorldState end;
            Cost endCost;
            bool reachedGoal = false;  ///< the run ends inside the goal (the path ends with it)
            bool blocked = false;      ///< it met an invalid state (a wall, a forbidden touch) on the way
        };

        /// Where a run heads: the goal, a point, or a point that keeps beside a
        /// (pushed, still moving) object.
        struct Target
        {
            enum class Kind
            {
                Goal,
                Point,
                Beside
            } kind = Kind::Goal;
            Vec2 point;              ///< Point: the point; Beside: its offset from the object's centre
            std::size_t object = 0;  ///< Beside: the object

            Vec2 at(const Goal &goal, const WorldState &s) const
            {
                if (kind == Kind::Point)
                    return point;
                if (kind == Kind::Beside)
                    return {s.object(object).pose.x + point.x, s.object(object).pose.y + point.y};
                const Pose g = goalPose(goal, s);
                return {g.x, g.y};
            }
        };

        /// Where each segment of a path starts and what the path has cost by then.
        struct Trace
        {
            std::vector<WorldState> starts;
            std::vector<Cost> costs;  ///< at each segment's start
            Cost total;
        };

        /// The first `n` segment starts of a trace and their costs: what an edit from segment n - 1 on keeps.
        Trace prefix(const Trace &t, std::size_t n)
        {
            Trace p;
            p.starts.assign(t.starts.begin(), t.starts.begin() + static_cast<std::ptrdiff_t>(n));
            p.costs.assign(t.costs.begin(), t.costs.begin() + static_cast<std::ptrdiff_t>(n));
            return p;
        }

        /// Re-simulates a path from a segment on and checks it: valid
        /// throughout and inside the goal at the end, where the path is cut at
        /// the first state in the goal.
        class Simulator
        {
        public:
            Simulator(const LoadedScene &ls, kpmp_mode mode)
              : ls_(ls), problem_(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1),
                checker_(static_cast<const PhysicsValidityChecker &>(*problem_.si()->getStateValidityChecker())),
                scratch_(problem_.si()->allocState())
            {
            }
            ~Simulator()
            {
                problem_.si()->freeState(scratch_);
            }
            Simulator(const Simulator &) = delete;
            Simulator &operator=(const Simulator &) = delete;

            void start(WorldState &w) const
            {
                problem_.startState(w);
                problem_.space().settle(w);
            }

            /// Re-simulates `path` from segment `first` on, whose start `trace`
            /// already holds, and records the rest of the trace. False when a
            /// state is invalid or the goal is never reached.
            bool run(std::vector<Segment> &path, std::size_t first, Trace &trace, std::size_t &steps)
            {
                WorldState w = trace.starts[first], next;
                Cost cost = trace.costs[first];
                trace.starts.resize(first);
                trace.costs.resize(first);
                for (std::size_t i = first; i < path.size(); ++i)
                {
                    trace.starts.push_back(w);
                    trace.costs.push_back(cost);
                    for (unsigned k = 0; k < path[i].steps; ++k)
                    {
                        if (!advance(w, path[i].control.data(), next, cost, steps))
                            return false;
                        w = next;
                        if (goalDistance(ls_.scene.goal, w) <= ls_.scene.goal.tolerance)
                        {
                            path[i].steps = k + 1;
                            path.resize(i + 1);
                            trace.total = cost;
                            return true;
                        }
                    }
                }
                return false;
            }

            /// A straight run from `from`, where the path has cost `base`, towards
            /// `target`: one-step controls, each aimed from
            /// the state it starts in at the target at `effort` of the range, until
            /// the robot is as near the target as it gets (within kRunTolerance, or
            /// the next step would take it farther), the goal is reached, or the
            /// run has cost as much time or power as `limit` (then false: it is no
            /// shortcut). The run's states and costs are the ones a re-simulation
            /// of the edited path gives, so they go into its trace as they are.
            bool runTowards(const WorldState &from, const Cost &base, const Target &to, double effort,
                            const Cost &limit, Run &run, std::size_t &steps)
            {
                const RobotModel &robot = problem_.robot();
                const double lead = ls_.scene.physics.propagationStep();
                const unsigned dims = problem_.controlDimension();
                const bool target = to.kind != Target::Kind::Goal;
                const auto aimPoint = [&](const WorldState &s) { return to.at(ls_.scene.goal, s); };
                const auto distance = [&](const WorldState &s) {
                    const Vec2 g = aimPoint(s);
                    return std::hypot(g.x - s.robot().pose.x, g.y - s.robot().pose.y);
                };
                WorldState w = from, next;
                Cost cost = base;
                double last = distance(w);
                run = Run{};
                while (cost.time - base.time < limit.time && cost.power - base.power <= limit.power)
                {
                    // Aimed a step ahead of where the robot's speed carries it, so it does not orbit the target.
                    const Vec2 g = aimPoint(w);
                    const BodyState &tool = w.robot();
                    const double heading =
                        std::atan2(g.y - tool.pose.y - tool.vy * lead, g.x - tool.pose.x - tool.vx * lead);
                    std::vector<double> u(dims, 0.0);
                    if (dims > robot.controlDimension())
                        u.back() = 1.0;  // kappa's selector: the control as given, not re-aimed by the knowledge
                    robot.setEffort(effort, u.data());
                    robot.aim(w, heading, u.data());
                    const Cost before = cost;
                    if (!advance(w, u.data(), next, cost, steps))
                    {
                        run.blocked = toolBlocked_;
                        return false;
                    }
                    const double d = distance(next);
                    if (target && d > last)
                    {
                        // The nearest it gets: the run ends before this step moves it away.
                        run.end = w;
                        run.endCost = before;
                        return !run.segments.empty();
                    }
                    run.segments.push_back({u, 1});
                    run.starts.push_back(w);
                    run.costs.push_back(before);
                    w = next;
                    last = d;
                    run.reachedGoal = goalDistance(ls_.scene.goal, w) <= ls_.scene.goal.tolerance;
                    if (run.reachedGoal || (target && d <= kRunTolerance))
                    {
                        run.end = w;
                        run.endCost = cost;
                        return true;
                    }
                }
                return false;
            }

            /// A run to the goal from `from` by way of `waypoints`: a run to
            /// each in turn, then on to the goal, all at `effort` and within `limit` in all.
            bool runVia(const WorldState &from, const Cost &base, const std::vector<Target> &waypoints, double effort,
                        const Cost &limit, Run &run, std::size_t &steps)
            {
                run = Run{};
                run.end = from;
                run.endCost = base;
                for (std::size_t k = 0; k <= waypoints.size() && !run.reachedGoal; ++k)
                {
                    const Cost left{limit.time - (run.endCost.time - base.time),
                                    limit.power - (run.endCost.power - base.power)};
                    Run leg;
                    if (!runTowards(run.end, run.endCost, k < waypoints.size() ? waypoints[k] : Target{}, effort, left,
                                    leg, steps))
                    {
                        run.blocked = leg.blocked;
                        return false;
                    }
                    run.segments.insert(run.segments.end(), leg.segments.begin(), leg.segments.end());
                    run.starts.insert(run.starts.end(), leg.starts.begin(), leg.starts.end());
                    run.costs.insert(run.costs.end(), leg.costs.begin(), leg.costs.end());
                    run.end = leg.end;
                    run.endCost = leg.endCost;
                    run.reachedGoal = leg.reachedGoal;
                }
                return run.reachedGoal;
            }

            /// How a run that ends a push early leaves the object the tool
            /// touches in `w` (within kRunTolerance; not the goal's object):
            /// straight back off it, out to its side that faces the goal, far
            /// enough that the run on to the goal clears it; both points keep
            /// their place relative to the object while it slides on. Touching
            /// it from elsewhere than the face it was pushed through (a corner)
            /// could be invalid: hence back off first. False when the tool touches none.
            bool releaseWaypoints(const WorldState &w, std::vector<Target> &out) const
            {
                const Vec2 tool{w.robot().pose.x, w.robot().pose.y};
                const Pose g = goalPose(ls_.scene.goal, w);
                int touched = -1;
                double nearest = kRunTolerance;
                for (std::size_t k = 0; k < w.objectCount(); ++k)
                {
                    if (static_cast<int>(k) == ls_.scene.goal.objectIndex)
                        continue;
                    const double gap = problem_.reasoner().robotGap(w, k, kRunTolerance);
                    if (gap <= nearest)
                    {
                        nearest = gap;
                        touched = static_cast<int>(k);
                    }
                }
                if (touched < 0)
                    return false;
                const std::size_t k = static_cast<std::size_t>(touched);
                const Pose &o = w.object(k).pose;
                const double along = std::hypot(tool.x - o.x, tool.y - o.y);
                if (along <= 0.0)
                    return false;
                const Vec2 back{(tool.x - o.x) / along, (tool.y - o.y) / along};  // from the object to the tool
                Vec2 side{-back.y, back.x};
                if (side.x * (g.x - tool.x) + side.y * (g.y - tool.y) < 0.0)
                    side = {-side.x, -side.y};
                const double off = along + 2.0 * kRunTolerance;
                const double clearance = ls_.geometry->movableRadius(k) + ls_.geometry->robotRadius() + kRunTolerance;
                Target t;
                t.kind = Target::Kind::Beside;
                t.object = k;
                t.point = {back.x * off, back.y * off};
                out.assign(1, t);
                t.point = {back.x * off + side.x * clearance, back.y * off + side.y * clearance};
                out.push_back(t);
                return true;
            }

        private:
            /// One propagation step from `w` under `u` into `next`, its cost added; false when it is invalid.
            /// When it is invalid, toolBlocked_ says whether the tool of a mobile base (the robot's only
            /// body that collides) met what it may not touch: a run aimed at a point drives such a
            /// robot along the same line at any effort, so a lower effort would meet it too. An
            /// arm's end effector follows a path its dynamics bend, differently at each effort.
            bool advance(const WorldState &w, const double *u, WorldState &next, Cost &cost, std::size_t &steps)
            {
                const StepOutcome out = step(problem_, w, u, ls_.scene.physics.stepsPerPropagation, next,
                                             {true, true, false});
                ++steps;
                cost.time += ls_.scene.physics.propagationStep() * out.decision.hold;
                cost.power += out.power;
                if (!out.touchedFixed && valid(next))
                    return true;
                toolBlocked_ = toolIsTheOnlyCollider_ && (out.touchedFixed || toolTouchesForbidden(next));
                return false;
            }

            /// Does the tool touch a fixed object, or (kappa) an object it may not touch there?
            bool toolTouchesForbidden(const WorldState &w) const
            {
                const SceneGeometry &g = *ls_.geometry;
                const double tolerance = ls_.scene.physics.contactTolerance;
                for (std::size_t f = 0; f < ls_.scene.fixed.size(); ++f)
                    if (shapeDistance(g.robotShape(), w.robot().pose, g.robotRadius(), g.fixedShape(f),
                                      ls_.scene.fixed[f].pose, g.fixedRadius(f), tolerance) <= tolerance)
                        return true;
                if (problem_.mode() != KPMP_MODE_KAPPA)
                    return false;
                for (std::size_t i = 0; i < w.objectCount(); ++i)
                {
                    const Reasoner::Touch t = problem_.reasoner().touch(w, i);
                    if (t == Reasoner::Touch::NotManipulable || t == Reasoner::Touch::OutsideRegions)
                        return true;
                }
                return false;
            }

            bool valid(const WorldState &w)
            {
                problem_.space().write(w, scratch_);
                return problem_.si()->satisfiesBounds(scratch_) && checker_.whyInvalid(w).empty();
            }

            const LoadedScene &ls_;
            Problem problem_;
            const PhysicsValidityChecker &checker_;
            ompl::base::State *scratch_;
            bool toolBlocked_ = false;
            const bool toolIsTheOnlyCollider_ = [this] {
                const RobotModel &robot = problem_.robot();
                for (std::size_t b = 0; b < robot.bodyCount(); ++b)
                    if (b != robot.toolBody() && robot.bodyCollides(b))
                        return false;
                return true;
            }();
        };

        /// How much shortcutting may still do: a budget of re-simulated steps, and a caller's stop.
        struct Work
        {
            std::size_t budget;
            kpmp_shortcut_cost cost;
            const std::function<bool(std::size_t)> &stop;

            bool over(const ShortcutResult &r) const
            {
                return r.steps >= budget || (stop && stop(r.steps));
            }
        };

        /// Keeps `candidate`, whose trace `trial` is complete, when it beats the current path.
        bool keepIfBetter(std::vector<Segment> &candidate, Trace &trial, ShortcutResult &r, Trace &trace,
                          const Work &work)
        {
            if (!trial.total.betterThan(trace.total, work.cost))
                return false;
            r.segments = std::move(candidate);
            trace = std::move(trial);
            ++r.accepted;
            return true;
        }

        /// Keeps `candidate` (re-simulated from segment `from`) when it beats the current path.
        bool tryEdit(Simulator &sim, std::vector<Segment> &candidate, std::size_t from, ShortcutResult &r, Trace &trace,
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
        bool tryRun(Simulator &sim, std::size_t i, std::size_t j, ShortcutResult &r, Trace &trace, const Work &work)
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
            Run run;
            for (int shape = releases ? 0 : 1; shape < 2; ++shape)
                for (double effort : work.cost == KPMP_SHORTCUT_POWER ? kGentleFirst : kFastFirst)
                {
                    if (work.over(r))
                        return false;
                    ++r.tried;
                    const bool ran =
                        shape == 0 ? sim.runVia(trace.starts[i], trace.costs[i], release, effort, replaced, run, r.steps)
                                   : sim.runTowards(trace.starts[i], trace.costs[i], to, effort, replaced, run,
                                                    r.steps);
                    if (!ran && run.blocked)
                        break;  // what blocks the way at one effort blocks it at the others
                    if (!ran || (toGoal && !run.reachedGoal))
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
                    if (keepIfBetter(candidate, trial, r, trace, work))
                        return true;
                }
            return false;
        }

        /// Local edits of segment i: drop it, halve its duration, hold the previous control through it.
        bool tryLocalEdits(Simulator &sim, std::size_t i, ShortcutResult &r, Trace &trace, const Work &work)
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
                    if (i == 0)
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
                                std::size_t budget, kpmp_shortcut_cost cost,
                                const std::function<bool(std::size_t)> &stop)
    {
        ShortcutResult r;
        r.segments = segments;
        const Work work{budget, cost, stop};
        Simulator sim(ls, mode);
        Trace trace;
        trace.starts.resize(1);
        trace.costs.resize(1);
        sim.start(trace.starts[0]);
        if (!sim.run(r.segments, 0, trace, r.steps))
            return r;  // not an exact path as given: nothing to shorten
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
