#pragma once
// A scene ready to plan on: the validated scene, its Box2D shapes and its
// manipulation knowledge. Immutable once loaded; shared by planners.
#include <memory>
#include <string>

#include "knowledge/manipulation_knowledge.hpp"
#include <vector>

#include "app/settle_start.hpp"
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
        /// How the start came to rest at load (app/settle_start.hpp).
        SettleReport settled;
        /// What the load accepted but a user should know ("kpmp knowledge" prints them).
        std::vector<std::string> warnings;
    };

    /// The scene file parsed (robot kinds included), not yet completed from the ontology.
    Scene readScene(const std::string &json, const std::string &baseDir);
    /// Every range and consistency check of a complete scene, the robot's included.
    void checkScene(const Scene &scene);

    /// Parses, completes from the ontology, validates, checks the start state,
    /// settles it at rest and infers K_M. Throws kpmp::Error naming what is wrong.
    std::shared_ptr<const LoadedScene> loadScene(const std::string &json, const std::string &baseDir);
    std::shared_ptr<const LoadedScene> loadSceneFile(const std::string &path);
}  // namespace kpmp
