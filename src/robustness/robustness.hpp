#pragma once
// How robust is a plan? Its forces and torques, step by step as the plan
// applied them (open loop: what an executor that plays the plan back does),
// replayed in worlds drawn from the scene's uncertainty (robustness/drawn_world.hpp),
// in full physics (every body), every state judged by the rules of the plan's
// mode. A world succeeds when the goal is reached with no rule broken before
// it. The report gives the share that succeed with a 95 % interval, the spread
// of final goal distances and placement errors, and the rules broken
// (docs/metrics.md, "Robustness").
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "loading/loaded_scene.hpp"
#include "paths/solution.hpp"

namespace kpmp
{
    /// One step of a plan as it acts on the robot.
    struct PlayedStep
    {
        Actuation actuation;
        int boxSteps = 0;  ///< Box2D steps it lasts
    };

    /// What the plan did in one world.
    struct WorldOutcome
    {
        bool settled = true;      ///< the drawn start came to rest (otherwise nothing was replayed)
        bool reachesGoal = false;
        long long firstInvalid = -1;  ///< the step after which a rule was first broken (before the goal); -1: none
        std::string why;              ///< which rule
        double goalDistance = 0.0;    ///< where the replay ended (at the goal, or after the plan's last step), m
        std::vector<double> placeErrors;  ///< each object to place: its centre's distance from its place, m
        std::size_t steps = 0;            ///< replayed

        bool succeeded() const
        {
            return settled && reachesGoal && firstInvalid < 0;
        }
    };

    /// A figure's spread over the worlds played (nearest-rank percentiles: values some world had).
    struct Quantiles
    {
        bool any = false;  ///< some world was played
        double min = 0.0, median = 0.0, p90 = 0.0, max = 0.0;
    };
    Quantiles quantiles(std::vector<double> values);

    struct RobustnessReport
    {
        std::uint32_t seed = 1;
        bool uncertain = false;             ///< the scene drawn from states any uncertainty
        WorldOutcome nominal;               ///< the plan in the scene's own world (no draw)
        std::vector<WorldOutcome> worlds;   ///< one per drawn world, by sample number
        std::size_t succeeded = 0, reached = 0, brokeRule = 0, unsettled = 0;
        double share = 0.0;                 ///< succeeded / worlds
        double shareLow = 0.0, shareHigh = 0.0;  ///< Wilson score interval, 95 %
        Quantiles goalDistance;             ///< final distance from the goal, m
        /// Each object to place (goal.place's order): worlds where it ended within its tolerance,
        /// and its final error's spread, m.
        struct Placed
        {
            std::size_t withinTolerance = 0;
            Quantiles error;
        };
        std::vector<Placed> placed;
        double placeErrorMax = 0.0;         ///< of any object to place in any world played, m
        double seconds = 0.0;               ///< wall-clock time of the whole check
    };

    class Problem;
    /// Plays `plan` from `start` in the world of `scene` and `geometry` (the problem's own or a
    /// drawn one of the same bodies; full physics, every body), judging every state by
    /// `problem`'s rules, stopping where the goal is met.
    WorldOutcome playPlan(const Problem &problem, const Scene &scene, const SceneGeometry &geometry, WorldState start,
                          const std::vector<PlayedStep> &plan);

    /// The Wilson score interval of `successes` in `trials` at 95 % ({0, 1} for no trials).
    std::pair<double, double> wilsonInterval(std::size_t successes, std::size_t trials);

    /// The plan's steps as a solution records them.
    std::vector<PlayedStep> playedSteps(const Scene &scene, const std::vector<StepRecord> &steps);

    /// Replays `plan` (planned in `mode` on `scene`) from the start of each of `samples` worlds
    /// drawn with `seed` from `drawFrom` (`scene.scene` with other spreads, such as a what-if
    /// given at run time; null: `scene.scene` itself), on up to `threads` threads (the report is
    /// the same for any number). Throws KPMP_E_INVALID_ARGUMENT for no samples or too many.
    RobustnessReport checkRobustness(const LoadedScene &scene, kpmp_mode mode, const std::vector<PlayedStep> &plan,
                                     std::size_t samples, std::uint32_t seed, unsigned threads,
                                     const Scene *drawFrom = nullptr);

    /// Most worlds one check draws.
    constexpr std::size_t kMaxRobustnessSamples = 100000;
}  // namespace kpmp
