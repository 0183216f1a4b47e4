#pragma once
// One propagation step, the one place it is decided and simulated:
// q_{t+1} = f(q_t, u(kappa_t)), with kappa_t = xi(K_M, q_t) the reasoning on
// the state being propagated and f a fresh Box2D world built from it (so a
// step never depends on what was simulated before it). The OMPL propagator,
// the validity checker (through the step's verdict) and replay all use it.
#include <string>

#include "planning/problem.hpp"
#include "world/physics_world.hpp"
#include "world/reach.hpp"

namespace kpmp
{
    struct StepOutcome
    {
        StepDecision decision;      ///< the reasoning's verdict at `from` and the actuation it allowed
        /// A robot body touched a fixed object, or broke a touch rule, after a Box2D step
        /// part-way: the run stopped there and its state is invalid.
        bool forbiddenOnTheWay = false;
        /// Only the robot (and fixed bodies) was simulated, to the step's end: no object was in
        /// reach, so every object is as it was. Robust planning's drawn worlds follow such a step
        /// without simulating it (planning/robust_worlds.hpp).
        bool robotAlone = false;
        double power = 0.0;         ///< the step's power, W (when asked for)
        int boxSteps = 0;           ///< Box2D steps simulated (a run that stopped early, a full world's again)
        long bodySteps = 0;         ///< of those, summed over the bodies each simulated (when asked for: StepExtras::count)
        RunWatch watch;             ///< object speeds and robot contacts seen during the step (when asked for)
    };

    /// Told the step's decision before its simulation starts (robust planning starts its drawn
    /// worlds there, beside the nominal one).
    class StepStart
    {
    public:
        virtual void decided(const StepDecision &decision, int steps) = 0;

    protected:
        ~StepStart() = default;
    };

    /// What a caller wants besides the next state.
    struct StepExtras
    {
        /// Leave `to` as the state space holds it (the OMPL propagator writes
        /// its result into the tree, which does the same).
        bool settle = false;
        bool power = false;  ///< compute the step's power (replay and reports need it; the search does not)
        bool watch = false;  ///< watch object speeds and robot contacts between Box2D steps (replay)
        bool fullWorld = false;  ///< simulate every body, no culling (the judge of a returned path)
        StepStart *start = nullptr;  ///< told the decision and the Box2D steps it holds for
        bool count = false;  ///< count the bodies each Box2D step simulated (bench/step_cost)
        /// The objects of `from` the scene's rest index does not hold, when the caller knows them
        /// (objectsOffRest: world/reach.hpp); else they are found by a look at every object.
        const std::vector<std::size_t> *offRest = nullptr;
        /// The objects of `from` not at rest exactly at their scene poses, when the caller knows
        /// them (objectsOffScene); else found by a look at every object.
        const std::vector<std::size_t> *offScene = nullptr;
        /// Filled with the objects whose values in `to` may differ from `from`'s, ascending; the
        /// others are `from`'s, bit for bit (PhysicsWorld::read).
        std::vector<std::size_t> *changed = nullptr;
        /// With `changed`: `to` holds `from`'s objects already (the propagator reads both from the
        /// same tree state), so only the bodies that may differ are written into it, the robot's
        /// always (PhysicsWorld::readChanged): a step among a thousand objects writes a handful.
        bool toHoldsFrom = false;
    };

    /// Simulates `steps` Box2D steps of actuation `a` from `from` in the world of `scene` and
    /// `geometry` (the problem's own, or a drawn one's of the same bodies) into `to`, under
    /// `problem`'s step rule: only the bodies in reach unless `fullWorld`, and again with every
    /// body when a body left out was met. How the run ended; `robotAlone`, when given, whether no
    /// object was simulated; `boxSteps`, when given, the Box2D steps simulated; `bodySteps`, when
    /// given, those steps times the bodies each simulated.
    /// `known` (StepExtras's offRest and offScene), `changed` and `toHoldsFrom`, when given, as
    /// StepExtras's.
    RunEnd simulate(const Problem &problem, const Scene &scene, const SceneGeometry &geometry, const WorldState &from,
                    const Actuation &a, int steps, bool fullWorld, RunWatch *watch, WorldState &to,
                    bool *robotAlone = nullptr, int *boxSteps = nullptr, long *bodySteps = nullptr,
                    KnownObjects known = {}, std::vector<std::size_t> *changed = nullptr, bool toHoldsFrom = false);

    /// Plays one step of a plan as it acted (actuation `a` for `boxSteps` Box2D steps) in the world
    /// of `scene` and `geometry` from `w`, which becomes the step's end as the state space holds it:
    /// robustness checks, robust planning's drawn worlds and executors step this way. The rule of
    /// `problem`'s mode the end or the way to it broke ("" when none).
    std::string playStep(const Problem &problem, const Scene &scene, const SceneGeometry &geometry, WorldState &w,
                         const Actuation &a, int boxSteps, bool fullWorld);

    /// Propagates `from` under normalised control `u` for `boxSteps` Box2D steps into `to`.
    StepOutcome step(const Problem &problem, const WorldState &from, const double *u, int boxSteps, WorldState &to,
                     StepExtras extras = {});
}  // namespace kpmp
