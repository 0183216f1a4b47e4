#pragma once
// A plan carried out in a world kpmp does not own (a game's, a robot's), closed loop: the
// policy that brings a plan home, in the kernel so that every host has it. The host calls
// step() once per Box2D step of its world with the state it measured, and applies the command
// it gets for that step. Planning runs as a sliced query within a budget per call, the robot
// idling meanwhile; the plan aims within `aim` of the goal's tolerance (a plan that ends just
// inside the goal leaves no room for a world that differs a little), and arrival is judged on
// the measured world with the whole tolerance. Every `checkEvery` plan steps the measured world
// is compared with the plan's state: within `tolerance` (tool and objects) the plan holds; farther
// off, the rest of the plan is re-simulated from the measured world (checks/execution_check.hpp).
// When it no longer reaches the goal, or the plan ends short of it, the robot idles until the world is at rest
// (so that the world a new plan starts from is still the world when it is ready) and plans
// again from the world as it is. While a plan is executed, the robot's command is the plan's with
// feedback about where the plan has the robot (RobotModel::track: an arm's joints; a mobile base
// plays its plan as it is), so that a world a little off is pulled back rather than left to drift
// past the tolerance. A measured start that breaks κ's touch rules but not plain's
// (the robot left touching an object outside its mRegions) is planned from in plain mode, once
// per such start; from a start no mode accepts (a link pressed into a fixed body, an arm past
// the workspace) the robot is first backed off (execution/back_off.hpp), then the world is let
// come to rest and planned from again.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "execution/back_off.hpp"
#include "loading/live_state.hpp"
#include "paths/solution.hpp"
#include "session/planner_session.hpp"
#include "session/sliced_query.hpp"

namespace kpmp
{
    struct ClosedLoopSettings
    {
        double budgetMs = 4.0;                ///< planning time per step() call, ms (0: none)
        std::size_t budgetPropagations = 0;   ///< planning work per call (0: none; one of the two must be given)
        unsigned checkEvery = 1;              ///< plan steps between checks of the rest of the plan
        unsigned maxReplans = 30;
        double tolerance = 0.05;              ///< how far the world may depart from the plan, m
        double aim = 1.0;                     ///< the share of the goal's tolerance a plan aims within
        double restSpeed = 1e-3;              ///< m/s: at rest, for planning again
        unsigned maxRestSteps = 180;          ///< Box2D steps to wait for rest at most
        double trackFrequency = 2.5;          ///< rad/s: feedback about the plan's motion (0: none; RobotModel::track)
        bool closed = true;                   ///< false: open loop (the first plan played as it is)
    };

    class ClosedLoop
    {
    public:
        enum class Phase
        {
            Planning,   ///< a query runs; the robot idles
            Executing,  ///< the command is the plan's
            Waiting,    ///< the robot idles until the world is at rest, then plans again
            Reached,    ///< the measured world meets the goal
            Failed,     ///< replans spent, or no plan
            BackingOff  ///< from a start no mode accepts: a way out is sought (the robot idles), then applied
        };
        struct Command
        {
            Phase phase = Phase::Planning;
            Actuation actuation;          ///< for this Box2D step (idle: none)
            std::size_t planStep = 0;     ///< the plan's step being executed
        };

        /// Plans first from `start` (a state of `root`) to `goal` (`root`'s own when empty).
        /// Throws KPMP_E_INVALID_ARGUMENT naming a bad setting.
        ClosedLoop(std::shared_ptr<const LoadedScene> root, PlannerSettings settings, const LiveState &start,
                   std::optional<Goal> goal, ClosedLoopSettings loop);
        /// Returns at once: a running query is retired to the release thread.
        ~ClosedLoop();
        ClosedLoop(const ClosedLoop &) = delete;
        ClosedLoop &operator=(const ClosedLoop &) = delete;

        /// One Box2D step of the host's world, from the state it measured before it.
        Command step(const LiveState &measured);

        Phase phase() const
        {
            return phase_;
        }
        std::size_t replans() const
        {
            return replans_;
        }
        std::size_t plainFallbacks() const
        {
            return plainFallbacks_;
        }
        /// Back-offs begun from a start no mode accepted (each counts as a replan too).
        std::size_t backOffs() const
        {
            return backOffs_;
        }
        /// Why the last plan could not begin or failed ("" if none did).
        const std::string &lastProblem() const
        {
            return lastProblem_;
        }
        /// The plan being executed (null before the first), and the scene it was planned on.
        const std::shared_ptr<const Solution> &plan() const
        {
            return plan_;
        }
        const std::shared_ptr<const LoadedScene> &planScene() const
        {
            return planScene_;
        }

    private:
        void beginQuery(const LiveState &measured);
        /// The executing phase: the check due at a plan step's end, then this Box2D step's command.
        Command execute(const LiveState &measured);
        /// The query retired and one more replan counted; false (and Failed) when none is left.
        bool countReplan();
        void planAgain();
        /// Idle until the world is at rest, then plan again (Waiting).
        void waitForRest();
        /// A start no mode accepts: seek a way out of it (BackingOff), or fail once the replans are spent.
        void backOff(std::shared_ptr<const LoadedScene> scene, WorldState start);
        Command backingOff(const LiveState &measured);
        /// Does the plan still hold at its step `stepIndex` in the measured world: the world within the
        /// tolerance of the plan's state there, or the rest of the plan re-simulated from it arriving?
        bool planHolds(const LiveState &measured, std::size_t stepIndex);
        bool goalMet(const LiveState &measured) const;
        Command idle() const;

        std::shared_ptr<const LoadedScene> root_;
        PlannerSettings settings_;
        Goal goal_;  ///< the goal arrival is judged against (the whole tolerance)
        ClosedLoopSettings loop_;
        Phase phase_ = Phase::Planning;
        std::unique_ptr<SlicedQuery> query_;
        std::shared_ptr<const LoadedScene> queryScene_, planScene_;
        std::shared_ptr<const Solution> plan_;
        std::size_t step_ = 0, sub_ = 0;  ///< the plan's step, and Box2D steps of it applied
        bool checkDue_ = false;            ///< a plan step ended: check the rest at the next call
        unsigned restSteps_ = 0;
        std::unique_ptr<BackOff> backOff_;  ///< the search for a way out, while one runs or is applied
        unsigned backOffLeft_ = 0;           ///< Box2D steps of the chosen push still to apply
        std::size_t replans_ = 0, plainFallbacks_ = 0, backOffs_ = 0;
        std::string lastProblem_;
    };
}  // namespace kpmp
