#include "robot/disc_robot.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "physics/body_helpers.hpp"

namespace kpmp
{
    namespace
    {
        // Nearest-neighbour planners judge progress mostly by where the robot is.
        constexpr double kPoseWeight = 1.0, kVelocityWeight = 0.1;
        constexpr unsigned kDirection = 0, kMagnitude = 1;

        void readDisc(const JsonReader &r, Robot &robot)
        {
            robot.spec = std::make_shared<DiscSpec>();
            robot.start = r.pose("start");
            robot.velocity = r.velocity("velocity", false);
        }

        void describeDisc(const Robot &, nlohmann::json &)
        {
        }

        void describeDiscMotors(const Robot &, nlohmann::json &out)
        {
            out["kind"] = "force";
            out["doc"] = "the step's force (force_x, force_y) on robot body 0's centre, every Box2D step";
        }

        void writeDiscStart(const Robot &robot, nlohmann::json &out)
        {
            out["start"] = {robot.start.x, robot.start.y};
            out.erase("velocity");
            if (!robot.velocity.atRest())
                out["velocity"] = {robot.velocity.vx, robot.velocity.vy};
        }
    }  // namespace

    const RobotKind &discKind()
    {
        static const RobotKind kind{"disc",
                                    {"radius", "mass", "ground_friction", "linear_damping", "start", "velocity"},
                                    "robot.start",
                                    "robot.start",
                                    true,
                                    true,
                                    true,
                                    readDisc,
                                    nullptr,
                                    describeDisc,
                                    writeDiscStart,
                                    describeDiscMotors,
                                    [](const Scene &scene) -> std::unique_ptr<RobotModel> {
                                        return std::make_unique<DiscRobot>(scene);
                                    },
                                    true,
                                    true};
        return kind;
    }

    DiscRobot::DiscRobot(const Scene &scene) : RobotModel(scene)
    {
        shape_.m_radius = static_cast<float>(scene.robot.radius);
    }

    void DiscRobot::build(b2World &world, b2Body *ground, const WorldState &state, std::vector<b2Body *> &bodies) const
    {
        const Robot &r = scene_.robot;
        b2Body *body = makeBody(world, shape_, state.bodies[0], r.mass, true, true);
        body->SetLinearDamping(static_cast<float>(isUnset(r.linearDamping) ? 0.0 : r.linearDamping));
        addFloorFriction(world, ground, body, r.groundFriction, scene_.physics.gravity);
        bodies.push_back(body);
    }

    void DiscRobot::actuate(const std::vector<b2Body *> &bodies, const Actuation &a) const
    {
        bodies[0]->ApplyForceToCenter(b2Vec2(static_cast<float>(a.force.x), static_cast<float>(a.force.y)), true);
    }

    void DiscRobot::addSubspaces(ompl::base::CompoundStateSpace &space, const Scene &scene) const
    {
        addBodySubspaces(space, scene, kPoseWeight, kVelocityWeight);
    }

    void DiscRobot::read(const ompl::base::CompoundState *state, WorldState &out) const
    {
        readBody(state, 0, out.bodies[0]);
    }

    void DiscRobot::write(const WorldState &in, ompl::base::CompoundState *state) const
    {
        writeBody(in.bodies[0], state, 0);
    }

    void DiscRobot::start(WorldState &out) const
    {
        out.bodies[0] = BodyState{};
        out.bodies[0].pose = {scene_.robot.start.x, scene_.robot.start.y, 0.0};  // it does not rotate
        out.bodies[0].vx = scene_.robot.velocity.vx;
        out.bodies[0].vy = scene_.robot.velocity.vy;
    }

    void DiscRobot::placeTool(WorldState &w, Vec2 p, double) const
    {
        w.bodies[0].pose.x = p.x;
        w.bodies[0].pose.y = p.y;
        w.bodies[0].vx = w.bodies[0].vy = 0.0;
    }

    ompl::base::RealVectorBounds DiscRobot::controlBounds() const
    {
        ompl::base::RealVectorBounds b(2);
        b.setLow(kDirection, -M_PI);
        b.setHigh(kDirection, M_PI);
        b.setLow(kMagnitude, 0.0);
        b.setHigh(kMagnitude, 1.0);
        return b;
    }

    void DiscRobot::aim(const WorldState &, double heading, double *u) const
    {
        u[kDirection] = std::remainder(heading, 2.0 * M_PI);
    }

    void DiscRobot::setEffort(double effort, double *u) const
    {
        u[kMagnitude] = effort;
    }

    Actuation DiscRobot::actuation(const WorldState &, const ControlRange &range, const double *u) const
    {
        const double f = forceInRange(range.min, range.max, std::clamp(u[kMagnitude], 0.0, 1.0));
        Actuation a;
        a.force = {f * std::cos(u[kDirection]), f * std::sin(u[kDirection])};
        return a;
    }

    double DiscRobot::stepPower(const WorldState &before, const WorldState &after, const Actuation &a, double dt) const
    {
        const Vec2 d{after.bodies[0].pose.x - before.bodies[0].pose.x, after.bodies[0].pose.y - before.bodies[0].pose.y};
        // Paper, eq. (power): f.d / dt, counted as |f.d|: a motor spends energy braking too.
        return std::fabs(dot(a.force, d)) / dt;
    }

    const char *DiscRobot::violatesLimits(const WorldState &w) const
    {
        return fasterThan(w.bodies[0], scene_.robot.maxSpeed, "the robot is faster than robot.max_speed");
    }
}  // namespace kpmp
