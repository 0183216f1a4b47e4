#include "app/shortcut.hpp"

#include <ompl/base/State.h>

#include "physics/goal_pose.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    namespace
    {
        /// Re-simulates a path from `prefixStart` (the state where segment
        /// `first` begins) and checks it: valid throughout and inside the goal
        /// at the end, where the path is cut at the first state in the goal.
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

            /// Re-simulates `path` from segment `first` on, starting at `from`,
            /// after `elapsed` seconds: records where (and when) each segment
            /// starts and the total duration. False when a state is invalid or
            /// the goal is never reached; the path is cut where it is first reached.
            bool run(std::vector<Segment> &path, std::size_t first, const WorldState &from, double elapsed,
                     std::vector<WorldState> &starts, std::vector<double> &startTimes, double &total,
                     std::size_t &steps)
            {
                WorldState w = from, next;
                starts.resize(first);
                startTimes.resize(first);
                const Physics &physics = ls_.scene.physics;
                for (std::size_t i = first; i < path.size(); ++i)
                {
                    starts.push_back(w);
                    startTimes.push_back(elapsed);
                    for (unsigned k = 0; k < path[i].steps; ++k)
                    {
                        const StepOutcome out =
                            step(problem_, w, path[i].control.data(), physics.stepsPerPropagation, next, {true, false});
                        ++steps;
                        elapsed += physics.propagationStep() * out.decision.hold;
                        if (out.touchedFixed || !valid(next))
                            return false;
                        w = next;
                        if (goalDistance(ls_.scene.goal, w) <= ls_.scene.goal.tolerance)
                        {
                            path[i].steps = k + 1;
                            path.resize(i + 1);
                            total = elapsed;
                            return true;
                        }
                    }
                }
                return false;
            }

        private:
            bool valid(const WorldState &w)
            {
                problem_.space().write(w, scratch_);
                return problem_.si()->satisfiesBounds(scratch_) && checker_.whyInvalid(w).empty();
            }

            const LoadedScene &ls_;
            Problem problem_;
            const PhysicsValidityChecker &checker_;
            ompl::base::State *scratch_;
        };

    }  // namespace

    ShortcutResult shortcutPath(const LoadedScene &ls, kpmp_mode mode, const std::vector<Segment> &segments,
                                std::size_t budget)
    {
        ShortcutResult r;
        r.segments = segments;
        Simulator sim(ls, mode);
        WorldState start;
        sim.start(start);
        std::vector<WorldState> starts;
        std::vector<double> startTimes;
        double total = 0.0;
        if (!sim.run(r.segments, 0, start, 0.0, starts, startTimes, total, r.steps))
            return r;  // not an exact path as given: nothing to shorten
        for (bool improved = true; improved && r.steps < budget;)
        {
            improved = false;
            for (std::size_t i = r.segments.size(); i-- > 0 && r.steps < budget;)
            {
                if (i >= r.segments.size())
                    continue;  // an accepted edit cut the path short of i
                for (int edit = 0; edit < 3 && r.steps < budget; ++edit)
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
                    ++r.tried;
                    std::vector<WorldState> trialStarts = starts;
                    std::vector<double> trialTimes = startTimes;
                    double trialTotal = 0.0;
                    if (from < starts.size() &&
                        sim.run(candidate, from, starts[from], startTimes[from], trialStarts, trialTimes, trialTotal,
                                r.steps) &&
                        trialTotal < total)
                    {
                        r.segments = std::move(candidate);
                        starts = std::move(trialStarts);
                        startTimes = std::move(trialTimes);
                        total = trialTotal;
                        ++r.accepted;
                        improved = true;
                        break;
                    }
                }
            }
        }
        return r;
    }
}  // namespace kpmp
