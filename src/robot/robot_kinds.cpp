#include "robot/robot_kind.hpp"

#include <string>

#include "core/error.hpp"
#include "robot/arm_robot.hpp"
#include "robot/car_robot.hpp"
#include "robot/disc_robot.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        double optionalNumber(const JsonReader &r, const char *key, double lo, double hi)
        {
            return r.has(key) ? r.number(key, lo, hi) : kUnset;
        }
    }  // namespace

    const std::vector<const RobotKind *> &robotKinds()
    {
        static const std::vector<const RobotKind *> kinds{&discKind(), &carKind(), &armKind()};
        return kinds;
    }

    void readRobot(const JsonReader &r, Robot &robot)
    {
        const std::vector<const RobotKind *> &kinds = robotKinds();
        const std::string type = r.has("type") ? r.string("type") : kinds.front()->name;
        robot.kind = nullptr;
        std::string names;
        for (const RobotKind *k : kinds)
        {
            names += std::string(names.empty() ? "" : ", ") + "\"" + k->name + "\"";
            if (type == k->name)
                robot.kind = k;
        }
        if (!robot.kind)
            throw sceneError(r.childPath("type"), "\"" + type + "\" is not one of " + names);
        std::vector<const char *> allowed{"type", "name", "surface_friction", "force_range", "max_force", "max_speed"};
        allowed.insert(allowed.end(), robot.kind->fields.begin(), robot.kind->fields.end());
        r.allowOnly(allowed);

        robot.name = r.string("name", "robot");
        robot.surfaceFriction = r.number("surface_friction", 0.0, limits::kMaxFriction, 0.5);
        if (r.has("force_range"))
        {
            const Vec2 f = r.vec2("force_range");
            robot.forceMin = f.x;
            robot.forceMax = f.y;
        }
        robot.maxForce = optionalNumber(r, "max_force", 1e-6, limits::kMaxForce);
        robot.maxSpeed = optionalNumber(r, "max_speed", 1e-3, 100.0);
        // Values some kinds take from the scene or the ontology; validateRobot says which are required.
        robot.radius = optionalNumber(r, "radius", 0.5 * limits::kMinSize, 0.5 * limits::kMaxSize);
        robot.mass = optionalNumber(r, "mass", 1e-3, limits::kMaxMass);
        robot.groundFriction = optionalNumber(r, "ground_friction", 0.0, limits::kMaxFriction);
        robot.linearDamping = optionalNumber(r, "linear_damping", 0.0, 100.0);
        robot.kind->read(r, robot);
    }

    void validateRobot(const Scene &s)
    {
        const Robot &r = s.robot;
        const RobotKind &kind = *r.kind;
        // A robot's spreads are only of what its kind simulates: the arm's links carry
        // their own masses and its base stands where it is fixed; the car rolls on its tyres.
        const bool mobile = std::string(kind.positionField) == "robot.start";
        const auto refuse = [&](const Spread &spread, const char *key, bool allowed, const char *why) {
            if (spread.given() && !allowed)
                throw sceneError(std::string("uncertainty.robot.") + key,
                                 std::string("a robot of kind \"") + kind.name + "\" " + why);
        };
        refuse(r.uncertainty.mass, "mass", kind.needsMass, "has no one mass to draw (its bodies' masses are its own)");
        refuse(r.uncertainty.groundFriction, "ground_friction", kind.needsGroundFriction,
               "has no floor friction of its own to draw");
        refuse(r.uncertainty.position, "position", mobile, "stands on a fixed base");
        refuse(r.uncertainty.heading, "heading", mobile, "stands on a fixed base");
        if (kind.needsRadius)
            requireInRange(r.radius, 0.5 * limits::kMinSize, 0.5 * limits::kMaxSize, "robot.radius");
        if (kind.needsGroundFriction)
            requireInRange(r.groundFriction, 0.0, limits::kMaxFriction, "robot.ground_friction");
        if (kind.needsMass)
            requireInRange(r.mass, 1e-3, limits::kMaxMass, "robot.mass");
        requireInRange(r.maxForce, 1e-6, limits::kMaxForce, "robot.max_force");
        requireInRange(r.forceMin, 0.0, r.maxForce, "robot.force_range[0]");
        requireInRange(r.forceMax, 0.0, r.maxForce, "robot.force_range[1]");
        if (!(r.forceMin < r.forceMax))
            throw sceneError("robot.force_range", "minimum must be below maximum");
        requireInRange(r.maxSpeed, 1e-3, s.physics.maxLinearSpeed, "robot.max_speed");
        if (!isUnset(r.linearDamping))
            requireInRange(r.linearDamping, 0.0, 100.0, "robot.linear_damping");
        if (!s.workspace.contains({r.start.x, r.start.y}))
            throw sceneError(kind.positionField, "lies outside the workspace");
        requireInRange(std::hypot(r.velocity.vx, r.velocity.vy), 0.0, r.maxSpeed, "robot.velocity");
        requireInRange(r.velocity.w, -s.physics.maxAngularSpeed, s.physics.maxAngularSpeed, "robot.velocity[2]");
        if (kind.validate)
            kind.validate(s);
    }
}  // namespace kpmp
