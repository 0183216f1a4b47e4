#pragma once
#include <string>

#include "scene/scene.hpp"

namespace kpmp
{
    /// Parses a scene document. Values the file leaves out that the ontology
    /// may give (masses, frictions, sizes, robot limits, classes) stay unset;
    /// completeKnowledge() fills them and validateScene() checks the result.
    /// `baseDir` resolves a relative "ontology" path. Throws kpmp::Error.
    /// The robot object is read by `readRobot` (the robot layer's reader:
    /// kinds live above the scene model).
    class JsonReader;
    using RobotReader = void (*)(const JsonReader &robot, Robot &out);
    Scene parseScene(const std::string &text, const std::string &baseDir, RobotReader readRobot);

    /// Range and consistency checks on a complete scene, before Box2D or
    /// OMPL sees any value; the robot's own are the robot layer's
    /// (validateRobot). Throws kpmp::Error naming the field.
    void validateScene(const Scene &scene);

    /// Throws a scene error naming `path` unless `v` is set and in [lo, hi].
    void requireInRange(double v, double lo, double hi, const std::string &path);

    /// Limits that keep Box2D within the sizes it is built for and keep the
    /// planner's work bounded.
    namespace limits
    {
        constexpr double kMinSize = 0.02;     ///< m, smallest body extent
        constexpr double kMaxSize = 50.0;     ///< m, largest body extent
        constexpr double kMaxWorkspace = 500.0;
        constexpr double kMaxMass = 1.0e5;    ///< kg
        constexpr double kMaxForce = 1.0e6;   ///< N
        constexpr double kMaxFriction = 10.0;
        constexpr std::size_t kMaxFixed = 1024;
        constexpr std::size_t kMaxMovable = 1024;
        constexpr int kMaxPolygonVertices = 8;  ///< b2_maxPolygonVertices in Debian's Box2D
        constexpr double kMaxTimeLimit = 86400.0;
        constexpr int kMaxControlSteps = 10000;
    }  // namespace limits
}  // namespace kpmp
