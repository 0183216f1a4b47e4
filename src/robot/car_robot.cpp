#include "robot/car_robot.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        constexpr double kChassisPoseWeight = 1.0, kChassisVelocityWeight = 0.1;
        constexpr double kTyreWeight = 1e-3;  // tyres follow the chassis: they barely matter for distance
        constexpr double kTyreMassShare = 0.05;
        constexpr unsigned kDrive = 0, kSteer = 1;
        using limits::kMaxSize;
        using limits::kMinSize;

        void readCar(const JsonReader &r, Robot &robot)
        {
            auto spec = std::make_shared<CarSpec>();
            CarSpec &c = *spec;
            const JsonReader chassis = r.object("chassis");
            chassis.allowOnly({"length", "width"});
            c.length = chassis.number("length", kMinSize, kMaxSize);
            c.width = chassis.number("width", kMinSize, kMaxSize);
            c.wheelRadius = r.number("wheel_radius", 0.005, 5.0, c.wheelRadius);
            c.maxSteerAngle = r.number("max_steer_angle", 0.01, 1.4, c.maxSteerAngle);
            c.maxSteerTorque = r.number("max_steer_torque", 1e-4, limits::kMaxForce, c.maxSteerTorque);
            c.steerFriction = r.number("steer_friction", 0.0, limits::kMaxForce, c.steerFriction);
            c.maxLateralImpulse = r.number("max_lateral_impulse", 0.0, limits::kMaxForce, c.maxLateralImpulse);
            c.rollingResistance = r.number("rolling_resistance", 0.0, 1000.0, c.rollingResistance);
            robot.spec = std::move(spec);
            robot.start = r.pose("start");
            robot.velocity = r.velocity("velocity", true);
            robot.joints = {r.number("steer", -1.4, 1.4, 0.0)};
            robot.jointRates = {r.number("steer_rate", -100.0, 100.0, 0.0)};
        }

        void describeCarMotors(const Robot &robot, nlohmann::json &out)
        {
            const CarSpec &c = static_cast<const CarSpec &>(*robot.spec);
            out["kind"] = "car";
            out["doc"] = "every Box2D step, for tyre k = 1..4 (robot bodies): a sideways impulse cancelling "
                         "grip_mass times its sideways velocity, at most max_lateral_impulse; along its heading "
                         "the force torque[k-1] / wheel_radius minus rolling_resistance times its forward speed; "
                         "torque[4] on tyres 1 and 2 (the front) and -2 torque[4] on the chassis";
            out["wheel_radius"] = c.wheelRadius;
            out["max_lateral_impulse"] = c.maxLateralImpulse;
            out["rolling_resistance"] = c.rollingResistance;
            out["grip_mass"] = robot.mass / static_cast<double>(CarRobot::kTyres);
        }

        void writeCarStart(const Robot &robot, nlohmann::json &out)
        {
            out["start"] = {robot.start.x, robot.start.y, robot.start.theta};
            for (const char *key : {"velocity", "steer", "steer_rate"})
                out.erase(key);
            if (!robot.velocity.atRest())
                out["velocity"] = {robot.velocity.vx, robot.velocity.vy, robot.velocity.w};
            if (robot.joints[0] != 0.0)
                out["steer"] = robot.joints[0];
            if (robot.jointRates[0] != 0.0)
                out["steer_rate"] = robot.jointRates[0];
        }

        void validateCar(const Scene &scene)
        {
            const Robot &r = scene.robot;
            const double max = static_cast<const CarSpec &>(*r.spec).maxSteerAngle;
            if (r.joints.size() != 1 || r.jointRates.size() != 1)
                throw sceneError("robot.steer", "a car has one steering angle and its rate");
            // A car measured at full lock stands a little past it (kJointStopSlop).
            requireInRange(r.joints[0], -max - kJointStopSlop, max + kJointStopSlop, "robot.steer");
            requireInRange(r.jointRates[0], -scene.physics.maxAngularSpeed, scene.physics.maxAngularSpeed,
                           "robot.steer_rate");
        }

        void describeCar(const Robot &robot, nlohmann::json &out)
        {
            out["max_steer_angle"] = static_cast<const CarSpec &>(*robot.spec).maxSteerAngle;
        }

    }  // namespace

    const RobotKind &carKind()
    {
        static const RobotKind kind{"car",
                                    {"mass", "start", "velocity", "steer", "steer_rate", "chassis", "wheel_radius", "max_steer_angle", "max_steer_torque",
                                     "steer_friction", "max_lateral_impulse", "rolling_resistance"},
                                    "robot.start",
                                    "robot.start",
                                    true,
                                    false,
                                    false,
                                    readCar,
                                    validateCar,
                                    describeCar,
                                    writeCarStart,
                                    describeCarMotors,
                                    [](const Scene &scene) -> std::unique_ptr<RobotModel> {
                                        return std::make_unique<CarRobot>(scene);
                                    },
                                    false,
                                    true};
        return kind;
    }

    CarRobot::CarRobot(const Scene &scene)
      : RobotModel(scene), car_(static_cast<const CarSpec &>(*scene.robot.spec))
    {
        const CarSpec &c = car_;
        chassis_.SetAsBox(static_cast<float>(0.5 * c.length), static_cast<float>(0.5 * c.width));
        const double tyreLength = std::max(2.0 * c.wheelRadius, 0.02), tyreWidth = std::max(0.15 * c.width, 0.02);
        tyre_.SetAsBox(static_cast<float>(0.5 * tyreLength), static_cast<float>(0.5 * tyreWidth));
        const double x = 0.3 * c.length, y = 0.5 * c.width - 0.5 * tyreWidth;
        mounts_ = {Vec2{x, y}, Vec2{x, -y}, Vec2{-x, y}, Vec2{-x, -y}};
        tyreMass_ = kTyreMassShare * scene.robot.mass;
        chassisMass_ = scene.robot.mass - kTyres * tyreMass_;
    }

    void CarRobot::build(b2World &world, b2Body *, const WorldState &state, std::vector<b2Body *> &bodies) const
    {
        const CarSpec &c = car_;
        b2Body *chassis = makeBody(world, chassis_, state.bodies[0], chassisMass_, true, false);
        bodies.push_back(chassis);
        for (std::size_t k = 0; k < kTyres; ++k)
        {
            // Unwrapped against the chassis's heading: Box2D's joint angle is then the steering's (a
            // car facing west has its tyres' wrapped headings either side of pi).
            b2Body *tyre = makeBody(world, tyre_, unwrappedAgainst(state.bodies[1 + k], state.bodies[0].pose.theta),
                                    tyreMass_, false, false);
            bodies.push_back(tyre);
            b2RevoluteJointDef jd;
            jd.bodyA = chassis;
            jd.bodyB = tyre;
            jd.localAnchorA.Set(static_cast<float>(mounts_[k].x), static_cast<float>(mounts_[k].y));
            jd.localAnchorB.SetZero();
            jd.referenceAngle = 0.0f;  // straight ahead, whatever the tyre's angle now
            jd.enableLimit = true;
            const bool front = k < 2;
            jd.lowerAngle = front ? static_cast<float>(-c.maxSteerAngle) : 0.0f;
            jd.upperAngle = front ? static_cast<float>(c.maxSteerAngle) : 0.0f;
            // A motor at rest is the steering's friction: torque must overcome it.
            jd.enableMotor = front;
            jd.motorSpeed = 0.0f;
            jd.maxMotorTorque = static_cast<float>(c.steerFriction);
            world.CreateJoint(&jd);
        }
    }

    void CarRobot::actuate(const std::vector<b2Body *> &bodies, const Actuation &a) const
    {
        const CarSpec &c = car_;
        for (std::size_t k = 0; k < kTyres; ++k)
        {
            b2Body *tyre = bodies[1 + k];
            const b2Vec2 forward = tyre->GetWorldVector(b2Vec2(1.0f, 0.0f));
            const b2Vec2 right = tyre->GetWorldVector(b2Vec2(0.0f, 1.0f));
            const b2Vec2 v = tyre->GetLinearVelocity();
            // Grip: cancel the sideways velocity of the quarter of the car the
            // tyre carries, up to what the tyre can hold (beyond it, it skids).
            b2Vec2 impulse = -static_cast<float>(scene_.robot.mass / kTyres) * b2Dot(right, v) * right;
            const float cap = static_cast<float>(c.maxLateralImpulse);
            if (impulse.Length() > cap)
                impulse *= cap / impulse.Length();
            tyre->ApplyLinearImpulse(impulse, tyre->GetWorldCenter(), true);
            // Drive (torque / wheel radius) and rolling resistance, along the tyre.
            const float drive = static_cast<float>(a.torques[k] / c.wheelRadius);
            const float rolling = static_cast<float>(-c.rollingResistance) * b2Dot(forward, v);
            tyre->ApplyForceToCenter((drive + rolling) * forward, true);
        }
        // Steering: a torque between the chassis and each front tyre.
        const float steer = static_cast<float>(a.torques[kSteerTorque]);
        bodies[1]->ApplyTorque(steer, true);
        bodies[2]->ApplyTorque(steer, true);
        bodies[0]->ApplyTorque(-2.0f * steer, true);
    }

    void CarRobot::addSubspaces(ompl::base::CompoundStateSpace &space, const Scene &scene) const
    {
        addBodySubspaces(space, scene, kChassisPoseWeight, kChassisVelocityWeight);
        for (std::size_t k = 0; k < kTyres; ++k)
            addBodySubspaces(space, scene, kTyreWeight, kTyreWeight);
    }

    void CarRobot::read(const ompl::base::CompoundState *state, WorldState &out) const
    {
        for (unsigned b = 0; b < 5; ++b)
            readBody(state, 2 * b, out.bodies[b]);
    }

    void CarRobot::write(const WorldState &in, ompl::base::CompoundState *state) const
    {
        for (unsigned b = 0; b < 5; ++b)
            writeBody(in.bodies[b], state, 2 * b);
    }

    void CarRobot::placeTyres(WorldState &w) const
    {
        const BodyState &c = w.bodies[0];
        for (std::size_t k = 0; k < kTyres; ++k)
        {
            const Vec2 p = toWorld(c.pose, mounts_[k]);
            w.bodies[1 + k] = BodyState{};
            w.bodies[1 + k].pose = {p.x, p.y, c.pose.theta};
            // A rigid car: each tyre moves with the chassis.
            const Vec2 r = rotate(c.pose.theta, mounts_[k]);
            w.bodies[1 + k].vx = c.vx - c.w * r.y;
            w.bodies[1 + k].vy = c.vy + c.w * r.x;
            w.bodies[1 + k].w = c.w;
        }
    }

    void CarRobot::start(WorldState &out) const
    {
        const Robot &r = scene_.robot;
        out.bodies[0] = BodyState{};
        out.bodies[0].pose = r.start;
        out.bodies[0].vx = r.velocity.vx;
        out.bodies[0].vy = r.velocity.vy;
        out.bodies[0].w = r.velocity.w;
        placeTyres(out);
        // The front tyres turned by the steering angle about their mounts, turning at its rate.
        for (std::size_t k = 1; k <= 2; ++k)
        {
            out.bodies[k].pose.theta = std::remainder(r.start.theta + r.joints[0], 2.0 * M_PI);
            out.bodies[k].w += r.jointRates[0];
        }
    }

    void CarRobot::readJoints(const WorldState &w, std::vector<double> &q, std::vector<double> &dq) const
    {
        // The two front tyres' mean: their joints hold them together to Box2D's tolerance.
        q = {0.5 * (steerAngle(w, 1) + steerAngle(w, 2))};
        dq = {0.5 * (w.bodies[1].w + w.bodies[2].w) - w.bodies[0].w};
    }

    void CarRobot::placeTool(WorldState &w, Vec2 p, double heading) const
    {
        w.bodies[0] = BodyState{};
        w.bodies[0].pose = {p.x, p.y, std::isnan(heading) ? w.bodies[0].pose.theta : heading};
        placeTyres(w);
    }

    ompl::base::RealVectorBounds CarRobot::controlBounds() const
    {
        ompl::base::RealVectorBounds b(2);
        b.setLow(-1.0);
        b.setHigh(1.0);
        return b;
    }

    void CarRobot::aim(const WorldState &state, double heading, double *u) const
    {
        // Drive forwards when the heading lies ahead, backwards when behind, and
        // steer the front tyres towards it (reversing, the other way).
        double error = std::remainder(heading - state.bodies[0].pose.theta, 2.0 * M_PI);
        const bool ahead = std::fabs(error) <= 0.5 * M_PI;
        if (!ahead)
            error = std::remainder(error + M_PI, 2.0 * M_PI);
        u[kDrive] = (ahead ? 1.0 : -1.0) * std::fabs(u[kDrive]);
        const double target = std::clamp(error, -car_.maxSteerAngle, car_.maxSteerAngle) * (ahead ? 1.0 : -1.0);
        const double steer = 0.5 * (steerAngle(state, 1) + steerAngle(state, 2));
        u[kSteer] = std::clamp((target - steer) / car_.maxSteerAngle, -1.0, 1.0);
    }

    void CarRobot::setEffort(double effort, double *u) const
    {
        u[kDrive] = u[kDrive] < 0.0 ? -effort : effort;  // forwards or backwards as it was
    }

    Actuation CarRobot::actuation(const WorldState &state, const ControlRange &range, const double *u) const
    {
        const CarSpec &c = car_;
        const double drive = std::clamp(u[kDrive], -1.0, 1.0);
        // The push force the range allows, made wheel torque, shared by the four tyres.
        const double force = forceInRange(range.min, range.max, std::fabs(drive));
        const double perTyre = (drive < 0.0 ? -1.0 : 1.0) * force * c.wheelRadius / kTyres;
        Actuation a;
        const double heading = state.bodies[0].pose.theta, push = drive < 0.0 ? -force : force;
        a.force = {push * std::cos(heading), push * std::sin(heading)};  // the drive, as a push along the heading
        a.torques.assign(kTyres, perTyre);
        a.torques.push_back(std::clamp(u[kSteer], -1.0, 1.0) * c.maxSteerTorque);
        return a;
    }

    double CarRobot::tyreForwardSpeed(const WorldState &w, std::size_t k) const
    {
        const BodyState &t = w.bodies[k];
        return std::cos(t.pose.theta) * t.vx + std::sin(t.pose.theta) * t.vy;
    }

    double CarRobot::steerAngle(const WorldState &w, std::size_t k)
    {
        return std::remainder(w.bodies[k].pose.theta - w.bodies[0].pose.theta, 2.0 * M_PI);
    }

    double CarRobot::stepPower(const WorldState &before, const WorldState &after, const Actuation &a, double dt) const
    {
        // Paper, eq. (rotpower): sum of tau . omega, the wheels' omega = forward speed / wheel radius
        // (mean over the step), plus the steering torque times the steering rate.
        const double r = car_.wheelRadius;
        double p = 0.0;
        // Each motor counts |tau . omega|: it spends energy braking too.
        for (std::size_t k = 0; k < kTyres; ++k)
            p += std::fabs(a.torques[k] * 0.5 * (tyreForwardSpeed(before, 1 + k) + tyreForwardSpeed(after, 1 + k)) / r);
        for (std::size_t k = 1; k <= 2; ++k)
            p += std::fabs(a.torques[kSteerTorque] *
                           std::remainder(steerAngle(after, k) - steerAngle(before, k), 2.0 * M_PI) / dt);
        return p;
    }

    const char *CarRobot::violatesLimits(const WorldState &w) const
    {
        return fasterThan(w.bodies[0], scene_.robot.maxSpeed, "the car is faster than robot.max_speed");
    }

    double CarRobot::likelyTurn(const WorldState &w, double seconds, double speed) const
    {
        // A skid or a push can turn it faster; the step then meets what this left out and is
        // simulated again within the bound (planning/step.cpp).
        const double wheelbase = 2.0 * mounts_[0].x;
        return seconds * (std::fabs(w.bodies[0].w) + speed * std::tan(car_.maxSteerAngle) / wheelbase);
    }
}  // namespace kpmp
