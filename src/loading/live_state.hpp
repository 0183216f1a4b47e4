#pragma once
// A moment of a scene's world as a value a program reads and edits (the C
// ABI's kpmp_state): the robot's pose, velocity and joints, each object's pose
// and velocity, and which objects are in the world. Planning from it derives a
// scene of its own: the scene with this start and a goal, checked, settled
// and reasoned about exactly as the scene file with that start and goal would
// be when loaded (sceneFileJson writes that file), without reading any file.
#include <memory>
#include <string>
#include <vector>

#include "loading/loaded_scene.hpp"

namespace kpmp
{
    struct LiveObject
    {
        Pose pose;
        Twist velocity;
        bool present = true;  ///< in the world; taken out, a derived scene leaves it out
    };

    struct LiveState
    {
        /// The scene loaded from a file whose robot and objects these are: objects
        /// are indexed as in its file, whether or not they are in this world.
        std::shared_ptr<const LoadedScene> root;
        Pose robotPose;  ///< the tool's pose (disc, car chassis); an arm's follows from its joints
        Twist robotVelocity;
        std::vector<double> joints, jointRates;  ///< Robot::joints: an arm's link angles, a car's steering
        std::vector<LiveObject> objects;
    };

    /// Throws KPMP_E_INVALID_ARGUMENT naming `field` unless `state` is a state of `scene`'s root
    /// (the scene loaded from a file; another load of the same file is another scene). `whose`
    /// says whose scene it is in the message ("the planner's", "this plan's").
    void requireStateOf(const LoadedScene &scene, const LiveState &state, const char *field, const char *whose);

    /// The start of `scene` (a loaded or a derived one) as a state of its root.
    LiveState startState(const std::shared_ptr<const LoadedScene> &scene);
    /// World state `w` of `scene` (a state of a solution planned on it) as a state of its root.
    LiveState stateOf(const std::shared_ptr<const LoadedScene> &scene, const WorldState &w);

    /// `state`'s root scene with `state` as its start and `goal` as its goal (the object a goal
    /// names resolved among the objects present), loaded without file I/O. Throws kpmp::Error
    /// naming the field of the scene file that would hold the bad value. The derived scene's
    /// routes (knowledge/routes.hpp) are built from its own poses, or are `keepRoutes` (routes of a
    /// scene of the same objects, every one present, and the same goal.place list): a stage of a
    /// solve in stages steers as the scene its joined path is replayed in, whose tool routes go
    /// round objects where they stood there.
    std::shared_ptr<const LoadedScene> deriveScene(const LiveState &state, const Goal &goal,
                                                   std::shared_ptr<const Routes> keepRoutes = nullptr);

    /// The planner's own check of `scene`'s start in `mode` (the validity checker's: limits,
    /// fixed bodies, and in κ mode the touch rules): "" when the start is valid, else why not.
    std::string startRuleBroken(const LoadedScene &scene, kpmp_mode mode);
    /// Throws KPMP_E_SCENE (field robot.start) when the start breaks κ's rules or plain's,
    /// saying which mode would accept it (kpmp_state_validate).
    void requireValidStart(const LoadedScene &scene);

    /// The scene file `scene` is: a loaded one's as read, a derived one's its root's file
    /// with the derived start and goal (the ontology path made absolute). Loading it gives
    /// the same scene: plans from both are the same, bit for bit.
    std::string sceneFileJson(const LoadedScene &scene);
}  // namespace kpmp
