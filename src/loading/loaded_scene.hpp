#pragma once
// A scene ready to plan on: the validated scene, its Box2D shapes and its
// manipulation knowledge. Immutable once loaded; shared by planners.
#include <memory>
#include <optional>
#include <string>

#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "knowledge/manipulation_knowledge.hpp"
#include "loading/settle_start.hpp"
#include "knowledge/reasoner.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    struct LoadedScene
    {
        Scene scene;
        std::unique_ptr<SceneGeometry> geometry;
        ManipulationKnowledge knowledge;
        /// The reasoning process over this scene (its region shapes built once, here).
        std::unique_ptr<Reasoner> reasoner;
        /// How the start came to rest at load (loading/settle_start.hpp).
        SettleReport settled;
        /// What the load accepted but a user should know ("kpmp knowledge" prints them).
        std::vector<std::string> warnings;

        /// The scene file this scene is loaded from, as parsed. A scene derived from a
        /// state (loading/live_state.hpp) shares its root's: the file it would be is that
        /// one with its start and goal (sceneFileJson).
        std::shared_ptr<const nlohmann::json> document;
        /// The scene loaded from a file that this one derives from (null: it is that scene),
        /// and each of this scene's objects' index there (a state taken out some objects).
        std::shared_ptr<const LoadedScene> root;
        std::vector<std::size_t> rootObjects;
        /// The objects' start poses as given, before settling moved any (sceneFileJson writes these).
        std::vector<Pose> givenPoses;
        /// When set before finishLoad: the routes the reasoner steers by, another scene's (a stage
        /// of a solve in stages keeps its root's: deriveScene).
        std::shared_ptr<const Routes> keptRoutes;
    };

    /// How many movable objects the scene file has: every index the C ABI hands out or takes is
    /// the file's (a derived scene leaves out the objects its state took out of the world).
    std::size_t fileObjectCount(const LoadedScene &scene);
    /// The scene file's object `fileIndex` as an object of `scene`, or -1 when its state took it out.
    int objectOfFile(const LoadedScene &scene, std::size_t fileIndex);

    /// The scene file parsed (robot kinds included), not yet completed from the ontology.
    Scene readScene(const std::string &json, const std::string &baseDir);
    /// Every range and consistency check of a complete scene, the robot's included.
    void checkScene(const Scene &scene);
    /// A point of one of the robot's bodies in `w` that lies outside the workspace, if any: a scene
    /// (and so a plan) can start only from a robot wholly inside it.
    std::optional<Vec2> robotReachesOutside(const Scene &scene, const SceneGeometry &geometry, const WorldState &w);

    /// Parses, completes from the ontology, validates, checks the start state,
    /// settles it at rest and infers K_M. Throws kpmp::Error naming what is wrong.
    std::shared_ptr<const LoadedScene> loadScene(const std::string &json, const std::string &baseDir);
    std::shared_ptr<const LoadedScene> loadSceneFile(const std::string &path);
    /// What a load does once the scene is complete: the checks, settling, K_M and the
    /// reasoner, for a scene read from a file or derived from a state (`loaded.scene` set).
    void finishLoad(LoadedScene &loaded);
}  // namespace kpmp
