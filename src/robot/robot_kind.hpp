#pragma once
// One entry per robot kind (disc, car, arm): what the kind reads from a scene
// file, what it checks, which values it needs from the ontology, how it
// describes itself, and how it builds its model. Everything outside
// src/robot/ goes through this table, so adding a robot is a new file pair
// here, one line in robot_kinds.cpp, its docs and its tests.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    class RobotModel;

    struct RobotKind
    {
        const char *name;  ///< "type" in a scene's robot object
        /// The robot fields this kind reads beyond those every robot has.
        std::vector<const char *> fields;
        /// Where a scene gives the robot's position ("robot.start", "robot.base"),
        /// and the field blamed when its bodies overlap something at the start.
        const char *positionField, *bodiesField;
        /// Values the scene or its ontology must give for this kind.
        bool needsMass, needsGroundFriction, needsRadius;

        /// Reads this kind's fields into robot.spec (and robot.start).
        void (*read)(const JsonReader &robot, Robot &out);
        /// Range and consistency checks of this kind's values; throws naming the field.
        void (*validate)(const Scene &scene);
        /// This kind's kinematic limits and layout, as JSON members of `out`.
        void (*describe)(const Robot &robot, nlohmann::json &out);
        /// Writes the robot's start (pose, velocity, joints) into `out`, a scene file's
        /// robot object, as `read` reads it back.
        void (*writeStart)(const Robot &robot, nlohmann::json &out);
        /// How this kind's actuation acts on its bodies (a step's force and torques), as JSON
        /// members of `out`, for another engine to apply a plan's controls (docs/live-world.md).
        void (*describeMotors)(const Robot &robot, nlohmann::json &out);
        std::unique_ptr<RobotModel> (*makeModel)(const Scene &scene);
        /// Can the tool head any way from where it stands (a disc)? A grid route's turns suit only
        /// such a tool: it is what reasoning.tool_route defaults to.
        bool turnsOnTheSpot = false;
        /// What reasoning.approach_only defaults to: on for the disc and the car, whose generated
        /// scenes gained from it; off for the arm, whose generated scenes did not (bench/notebook).
        bool approachOnly = false;
    };

    /// Every robot kind, in the order the docs list them.
    const std::vector<const RobotKind *> &robotKinds();

    /// Reads a scene's "robot" object: its kind, the fields every robot has, then its kind's.
    void readRobot(const JsonReader &r, Robot &robot);
    /// Checks the robot of a complete scene (after the ontology filled it in).
    void validateRobot(const Scene &scene);

    /// Shared by the kinds' control mappings: the force a normalised magnitude
    /// in [0, 1] asks for within the range the reasoning gives.
    inline double forceInRange(double lo, double hi, double magnitude)
    {
        return lo + magnitude * (hi - lo);
    }
}  // namespace kpmp
