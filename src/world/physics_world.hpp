#pragma once
// A top-down Box2D world built fresh from a WorldState for each propagation.
// Box2D has no snapshots, and a world restored in place keeps warm-start
// impulses, joint impulses and a broad-phase shape from its history, so it is
// not reproducible; a world built from scratch is, bit for bit, and costs less
// than one step. Gravity is zero; floor friction is a b2FrictionJoint from a
// static ground body to every object (and to the disc robot).
#include <algorithm>
#include <vector>

#include <box2d/box2d.h>

#include "world/contact_order.hpp"
#include "world/scene_geometry.hpp"
#include "world/sleepers.hpp"
#include "physics/world_state.hpp"
#include "world/reach.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// What a run saw between its Box2D steps, for the path's figures
    /// (kpmp_metrics): replay asks for it, the search does not.
    struct RunWatch
    {
        double peakObjectSpeed = 0.0;  ///< largest speed of any object over any Box2D step, m/s (velocity or displacement)
        int contactSteps = 0;          ///< Box2D steps after which the robot touched an object
    };

    /// A robot body touching a movable object after a Box2D step.
    struct RobotTouch
    {
        std::size_t body;    ///< the robot's body
        std::size_t object;  ///< the movable object's index
    };

    /// A rule the state must keep after every Box2D step of a run (the
    /// validity checker's touch rules): a propagation ends at the first step
    /// that breaks it, as it does at a fixed object.
    class StepRule
    {
    public:
        virtual ~StepRule() = default;
        /// Must the rule look at every step, touches or not (a constrained object's axis)?
        virtual bool everyStep() const = 0;
        /// Does `now`, with the robot touching what `touches` lists, break the rule? `offRest`,
        /// when given, holds (ascending) every object of `now` that the scene's rest index may
        /// not hold: the others stand where the index has them (Reasoner::KnownOffRest).
        virtual bool broken(const WorldState &now, const std::vector<RobotTouch> &touches,
                            const std::vector<std::size_t> *offRest) const = 0;
    };

    /// How a run ended.
    enum class RunEnd
    {
        Completed,      ///< every step was simulated
        Forbidden,      ///< a robot body touched a fixed object, or the step rule broke: the run stopped there
        ReachedCulled,  ///< a simulated body met one left out: the step must be simulated with every body
    };

    /// An object a step left out of reach, as the step gives it back: at rest where it was, to
    /// the bit as a full world would (`localCentre`: its centre of mass in its own frame).
    BodyState outOfReach(const BodyState &was, const b2Vec2 &localCentre);
    /// Does a body at rest at `pose` come back from outOfReach at `pose`, bit for bit? If not,
    /// `heldAt` (when given) receives where it comes back.
    bool heldAsIs(const Pose &pose, const b2Vec2 &localCentre, Pose *heldAt = nullptr);

    class PhysicsWorld
    {
    public:
        /// Builds the robot and, of the scene's objects, those `simulate` marks
        /// (all when it is null); the others are copied through by read().
        /// A body left out is not in the world at all: contacts are made in an
        /// order of kpmp's (ContactOrder), so the bodies that are pair, and are
        /// solved, as in the world of every body, whatever else stands in it;
        /// after each step the bodies left out are looked up near the simulated
        /// ones (through the scene's rest index: world/rest_index.hpp) to tell when one is reached.
        PhysicsWorld(const Scene &scene, const SceneGeometry &geometry, const WorldState &state,
                     const SimulatedBodies *simulate = nullptr);
        PhysicsWorld(const PhysicsWorld &) = delete;
        PhysicsWorld &operator=(const PhysicsWorld &) = delete;

        /// Steps `steps` times with the robot actuated by `a`. Stops early on
        /// the first step after which a robot body touches a fixed object or
        /// `rule` (when given) is broken: such a state is invalid, and the
        /// validity checker, which sees only the end state, must not miss it.
        /// Stops too when a simulated body reached one left out (the caller
        /// then runs the step again in a full world). `watch`, when given,
        /// records the objects' speeds and the robot's contacts.
        RunEnd run(const Actuation &a, int steps, RunWatch *watch = nullptr, const StepRule *rule = nullptr);

        void read(WorldState &out) const;
        /// The same; `changed` gets the objects whose values in `out` may differ from the state the
        /// world was built from, ascending (the others are that state's, bit for bit: left out, and
        /// already as Box2D's rounding leaves them).
        void read(WorldState &out, std::vector<std::size_t> &changed) const;
        /// As read(out, changed), for an `out` that holds the objects of the state the world was
        /// built from already: writes only the bodies whose values may differ from it (the robot's
        /// and the other simulated ones, and those left out that Box2D's rounding moves), so its
        /// cost follows what the step simulates, not the scene's size.
        void readChanged(WorldState &out, std::vector<std::size_t> &changed) const;

        /// Box2D steps the runs of this world have taken (a run that stops early counts those it took).
        int stepsRun() const
        {
            return stepsRun_;
        }
        /// The robot's and the objects' bodies this world simulates.
        std::size_t simulatedBodies() const
        {
            return built_.size();
        }
        /// Objects put to sleep after the first Box2D step (world/sleepers.hpp), woken or not since.
        std::size_t objectsPutToSleep() const
        {
            return asleep_;
        }

        /// The Box2D world as built, to describe it to another engine (report/physics_json;
        /// Box2D's own getters are not const).
        b2World &box2d()
        {
            return world_;
        }
        const b2Body *ground() const
        {
            return ground_;
        }
        /// The robot's bodies, then movable object i (null when left out).
        const std::vector<b2Body *> &bodies() const
        {
            return bodies_;
        }

    private:
        enum class Bodies
        {
            All,       ///< every body
            Simulated  ///< the simulated ones: `out` holds the others from a read of this world's
        };
        void read(WorldState &out, Bodies which, std::vector<std::size_t> *changed = nullptr) const;
        /// Builds movable object i into bodies_.
        void addObject(std::size_t i, const b2Shape &shape, const BodyState &s, const MovableObject &m);
        bool robotTouches(uintptr_t tag) const;
        /// The robot's touching contacts with movable objects.
        void robotTouchesObjects(std::vector<RobotTouch> &out) const;
        /// Would a body left out be in contact with a simulated one in the next collision pass
        /// (Box2D's manifold at the bodies as they stand now)?
        bool reachedCulled() const;
        /// Does `fixture` of simulated body `body` reach a body left out?
        bool reachesCulled(const b2Body &body, const b2Fixture &fixture) const;
        /// Records the step in `watch`; `was` holds the objects' positions before it, and then after.
        void observe(RunWatch &watch, std::vector<b2Vec2> &was) const;

        const Scene &scene_;
        const SceneGeometry &geometry_;
        const RobotModel &robot_;
        b2World world_;
        ContactOrder contacts_{world_};
        Sleepers sleepers_;  // the world's contact listener
        b2Body *ground_ = nullptr;
        std::vector<b2Body *> bodies_;  // the robot's, then movable object i (null when not simulated)
        /// Where bodies_ is not null, ascending: what a Box2D step touches is looked at, not the
        /// scene's every object.
        std::vector<std::size_t> built_;
        const WorldState &start_;       // what the bodies left out keep
        const SimulatedBodies *simulate_;
        int stepsRun_ = 0;
        std::size_t asleep_ = 0;
        std::size_t robotBodies_ = 0;
    };
}  // namespace kpmp
