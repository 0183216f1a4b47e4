#pragma once
// What shortcutting edits with: a path's trace (where each control starts and
// what the path has cost by then) and a simulator that re-simulates a path
// from one of its controls on, or drives a straight run of one-step controls
// towards a target, each step exactly as the search and replay take it
// (planning/step.hpp) and checked by the search's validity rules.
#include <cstddef>
#include <vector>

#include <ompl/base/State.h>

#include "loading/loaded_scene.hpp"
#include "paths/solution.hpp"
#include "planning/problem.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    namespace shortcutting
    {
        /// A run towards a later point of the path ends this near it, m (the rest of the
        /// path starts from wherever the run ends and is re-simulated from there).
        constexpr double kRunTolerance = 0.05;

        /// What a stretch of path costs: its duration and its share of P.
        struct Cost
        {
            double time = 0.0;   ///< s
            double power = 0.0;  ///< W, summed over steps as P is

        };

        /// What an edit must improve. Duration or power: that figure falls and
        /// the other does not rise. Balanced: the larger of the two as a share of
        /// the planned path's (duration / planned duration, P / planned P) falls,
        /// or stays while their sum falls; an edit may then trade one figure for
        /// the other, as a run at a lower effort trades time for power.
        struct Objective
        {
            kpmp_shortcut_cost cost = KPMP_SHORTCUT_DURATION;
            Cost planned;  ///< the path as the planner gave it

            bool better(const Cost &a, const Cost &b) const;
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

            /// Where it is in `s`.
            Vec2 at(const Goal &goal, const WorldState &s) const;
        };

        /// Where each segment of a path starts and what the path has cost by then.
        struct Trace
        {
            std::vector<WorldState> starts;
            std::vector<Cost> costs;  ///< at each segment's start
            Cost total;
        };

        /// The first `n` segment starts of a trace and their costs: what an edit from segment n - 1 on keeps.
        Trace prefix(const Trace &t, std::size_t n);

        /// Re-simulates a path from a segment on and checks it: valid
        /// throughout and inside the goal at the end, where the path is cut at
        /// the first state in the goal.
        class PathSimulator
        {
        public:
            PathSimulator(const LoadedScene &ls, kpmp_mode mode);
            ~PathSimulator();
            PathSimulator(const PathSimulator &) = delete;
            PathSimulator &operator=(const PathSimulator &) = delete;

            /// The scene's start state, settled as the state space holds it.
            void start(WorldState &w) const;

            /// Re-simulates `path` from segment `first` on, whose start `trace`
            /// already holds, and records the rest of the trace. False when a
            /// state is invalid or the goal is never reached.
            bool run(std::vector<Segment> &path, std::size_t first, Trace &trace, std::size_t &steps);

            /// A straight run from `from`, where the path has cost `base`, towards
            /// `to`: one-step controls, each aimed from the state it starts in at
            /// the target at `effort` of the range, until the robot is as near
            /// the target as it gets (within kRunTolerance, or the next step
            /// would take it farther), the goal is reached, or the run has cost
            /// as much time or power as `limit` (then false: it is no shortcut).
            /// The run's states and costs are the ones a re-simulation of the
            /// edited path gives, so they go into its trace as they are.
            bool runTowards(const WorldState &from, const Cost &base, const Target &to, double effort,
                            const Cost &limit, Run &run, std::size_t &steps);

            /// A run to the goal from `from` by way of `waypoints`: a run to
            /// each in turn, then on to the goal, all at `effort` and within `limit` in all.
            bool runVia(const WorldState &from, const Cost &base, const std::vector<Target> &waypoints, double effort,
                        const Cost &limit, Run &run, std::size_t &steps);

            /// How a run that ends a push early leaves the object the tool
            /// touches in `w` (within kRunTolerance; not the goal's object):
            /// straight back off it, out to its side that faces the goal, far
            /// enough that the run on to the goal clears it; both points keep
            /// their place relative to the object while it slides on. Touching
            /// it from elsewhere than the face it was pushed through (a corner)
            /// could be invalid: hence back off first. False when the tool touches none.
            bool releaseWaypoints(const WorldState &w, std::vector<Target> &out) const;

        private:
            /// One propagation step from `w` under `u` into `next`, its cost added; false when it is invalid.
            /// When it is invalid, toolBlocked_ says whether the tool of a mobile base (the robot's only
            /// body that collides) met what it may not touch: a run aimed at a point drives such a
            /// robot along the same line at any effort, so a lower effort would meet it too. An
            /// arm's end effector follows a path its dynamics bend, differently at each effort.
            bool advance(const WorldState &w, const double *u, WorldState &next, Cost &cost, std::size_t &steps);
            bool valid(const WorldState &w);
            /// Rewrites run control `u`, aimed along `heading` at `effort`, whose step from `w` left the
            /// tool faster than the robot's limit after a change of speed `response`, into one that
            /// heads for speed `cap` along `heading`; false when none can be told (no response).
            bool governSpeed(const WorldState &w, double response, double cap, double heading, double effort,
                             std::vector<double> &u) const;

            const LoadedScene &ls_;
            Problem problem_;
            const PhysicsValidityChecker &checker_;
            ompl::base::State *scratch_;
            bool toolBlocked_ = false;
            bool overSpeed_ = false;  ///< the last invalid step broke the robot's speed limit and nothing else on the way
            bool toolIsTheOnlyCollider_ = true;
        };
    }  // namespace shortcutting
}  // namespace kpmp
