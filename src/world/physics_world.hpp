#pragma once
// A top-down Box2D world built fresh from a WorldState for each propagation.
// Box2D has no snapshots, and a world restored in place keeps warm-start
// impulses, joint impulses and a broad-phase shape from its history, so it is
// not reproducible; a world built from scratch is, bit for bit, and costs less
// than one step. Gravity is zero; floor friction is a b2FrictionJoint from a
// static ground body to every object (and to the disc robot).
#include <vector>

#include <box2d/box2d.h>

#include "world/scene_geometry.hpp"
#include "physics/world_state.hpp"
#include "world/reach.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// What a run saw between its Box2D steps, for the path's figures
    /// (kpmp_metrics): replay asks for it, the search does not.
    struct RunWatch
    {
        double peakObjectSpeed = 0.0;  ///< largest linear speed of any object after any Box2D step, m/s
        int contactSteps = 0;          ///< Box2D steps after which the robot touched an object
    };

    class PhysicsWorld
    {
    public:
        /// Builds the robot and, of the scene's objects, those `simulate` marks
        /// (all when it is null); the others are copied through by read().
        PhysicsWorld(const Scene &scene, const SceneGeometry &geometry, const WorldState &state,
                     const SimulatedBodies *simulate = nullptr);
        PhysicsWorld(const PhysicsWorld &) = delete;
        PhysicsWorld &operator=(const PhysicsWorld &) = delete;

        /// Steps `steps` times with the robot actuated by `a`. Stops early,
        /// returning false, on the first step after which a robot body touches
        /// a fixed object: such a state is invalid, and the validity checker,
        /// which sees only the end state, must not miss it. `watch`, when
        /// given, records the objects' speeds and the robot's contacts.
        bool run(const Actuation &a, int steps, RunWatch *watch = nullptr);

        void read(WorldState &out) const;

    private:
        void addObject(const b2Shape &shape, const BodyState &s, const MovableObject &m);
        bool robotTouches(uintptr_t tag) const;
        void observe(RunWatch &watch) const;

        const Scene &scene_;
        const RobotModel &robot_;
        b2World world_;
        b2Body *ground_ = nullptr;
        std::vector<b2Body *> bodies_;  // the robot's, then movable object i (null when not simulated)
        const WorldState &start_;       // what the bodies left out keep
        std::size_t robotBodies_ = 0;
    };
}  // namespace kpmp
