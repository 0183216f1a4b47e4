#pragma once
// The JSON documents kpmp writes, in one place: the manipulation knowledge,
// the scene's geometry, a planning result and its robustness.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "loading/loaded_scene.hpp"
#include "robustness/robustness.hpp"
#include "paths/solution.hpp"

namespace kpmp
{
    class Reasoner;

    /// K_M with the instantiated knowledge kappa at the scene's start, and the load's warnings.
    std::string knowledgeToJson(const LoadedScene &scene);
    /// The scene's geometry: the workspace, every body's outline in its own frame and start pose, the goal.
    std::string sceneGeometryJson(const LoadedScene &scene);
    /// The start's Box2D world for another engine: bodies' masses, inertia, damping, friction, joints,
    /// and how the robot's motors act (the "physics" member of the geometry).
    nlohmann::json physicsJson(const LoadedScene &scene);
    /// A result: metrics; `includePath` adds the path per step, `includeTree` the projected search tree.
    std::string solutionToJson(const Solution &s, bool includePath, bool includeTree = false);
    /// How a plan fared in drawn worlds (docs/metrics.md, "Robustness").
    std::string robustnessToJson(const LoadedScene &scene, kpmp_mode mode, const RobustnessReport &r);
}  // namespace kpmp
