#include "robot/arm_robot.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "core/error.hpp"
#include "scene/scene_parser.hpp"

namespace ob = ompl::base;

namespace kpmp
{
    namespace
    {
        constexpr double kAngleWeight = 1.0, kSpeedWeight = 0.1;
        constexpr unsigned kDirection = 0, kMagnitude = 1, kMoment = 2;
        constexpr int kIkIterations = 100;
        constexpr double kIkDamping = 0.05;
        using limits::kMaxSize;
        using limits::kMinSize;

        void readArm(const JsonReader &r, Robot &robot)
        {
            auto spec = std::make_shared<ArmSpec>();
            ArmSpec &a = *spec;
            a.base = r.vec2("base");
            const std::size_t n = r.arraySize("links", 1, 8);
            const JsonReader links = r.array("links");
            for (std::size_t i = 0; i < n; ++i)
            {
                const JsonReader l = links.element(i);
                l.allowOnly({"length", "width", "mass", "limits", "start", "start_rate"});
                ArmLink link;
                link.length = l.number("length", kMinSize, kMaxSize);
                link.width = l.number("width", kMinSize, kMaxSize);
                link.mass = l.number("mass", 1e-3, limits::kMaxMass);
                const Vec2 lim = l.vec2("limits");
                if (!(lim.x < lim.y) || lim.x < -M_PI || lim.y > M_PI)
                    throw sceneError(l.childPath("limits"), "must be [lower, upper] with -pi <= lower < upper <= pi");
                link.lower = lim.x;
                link.upper = lim.y;
                robot.joints.push_back(l.number("start", lim.x - kJointStopSlop, lim.y + kJointStopSlop,
                                                0.0 < lim.x || 0.0 > lim.y ? lim.x : 0.0));
                robot.jointRates.push_back(l.number("start_rate", -100.0, 100.0, 0.0));
                a.links.push_back(link);
            }
            if (r.has("effector"))
            {
                const JsonReader e = r.object("effector");
                e.allowOnly({"length", "width", "mass"});
                a.effectorLength = e.number("length", kMinSize, kMaxSize, a.effectorLength);
                a.effectorWidth = e.number("width", kMinSize, kMaxSize, a.effectorWidth);
                a.effectorMass = e.number("mass", 1e-3, limits::kMaxMass, a.effectorMass);
            }
            a.maxJointTorque = r.number("max_joint_torque", 1e-4, limits::kMaxForce, a.maxJointTorque);
            a.maxMoment = r.number("max_moment", 0.0, limits::kMaxForce, a.maxMoment);
            a.jointFriction = r.number("joint_friction", 0.0, limits::kMaxForce, a.jointFriction);
            a.maxJointSpeed = r.number("max_joint_speed", 0.01, 100.0, a.maxJointSpeed);
            robot.start = {a.base.x, a.base.y, 0.0};
            robot.spec = std::move(spec);
        }

        void describeArmMotors(const Robot &, nlohmann::json &out)
        {
            out["kind"] = "joints";
            out["doc"] = "every Box2D step, torque[j] on link j (robot body j) and -torque[j] on link j - 1 "
                         "(the base, for link 0, takes nothing)";
        }

        void writeArmStart(const Robot &robot, nlohmann::json &out)
        {
            nlohmann::json &links = out["links"];
            for (std::size_t i = 0; i < links.size() && i < robot.joints.size(); ++i)
            {
                links[i]["start"] = robot.joints[i];
                links[i].erase("start_rate");
                if (robot.jointRates[i] != 0.0)
                    links[i]["start_rate"] = robot.jointRates[i];
            }
        }

        /// The start's joints, however they were given (a file, or a state set through the API).
        void validateArm(const Scene &scene)
        {
            const ArmSpec &a = armSpec(scene.robot);
            const Robot &r = scene.robot;
            if (r.joints.size() != a.links.size() || r.jointRates.size() != a.links.size())
                throw sceneError("robot.links", "the start needs one angle and one rate per link (" +
                                                    std::to_string(a.links.size()) + ")");
            for (std::size_t i = 0; i < a.links.size(); ++i)
            {
                const std::string link = "robot.links[" + std::to_string(i) + "]";
                requireInRange(r.joints[i], a.links[i].lower - kJointStopSlop, a.links[i].upper + kJointStopSlop,
                               link + ".start");
                requireInRange(r.jointRates[i], -a.maxJointSpeed, a.maxJointSpeed, link + ".start_rate");
            }
        }

        void describeArm(const Robot &robot, nlohmann::json &out)
        {
            const ArmSpec &a = armSpec(robot);
            nlohmann::json limits = nlohmann::json::array();
            for (const ArmLink &l : a.links)
                limits.push_back({l.lower, l.upper});
            out["joint_limits"] = limits;
            out["max_joint_speed"] = a.maxJointSpeed;
            out["base"] = {a.base.x, a.base.y};
        }

        b2PolygonShape box(double length, double width, Vec2 centre)
        {
            b2PolygonShape s;
            s.SetAsBox(static_cast<float>(0.5 * length), static_cast<float>(0.5 * width),
                       b2Vec2(static_cast<float>(centre.x), static_cast<float>(centre.y)), 0.0f);
            return s;
        }
    }  // namespace

    const RobotKind &armKind()
    {
        static const RobotKind kind{"arm",
                                    {"base", "links", "effector", "max_joint_torque", "max_moment", "joint_friction",
                                     "max_joint_speed"},
                                    "robot.base",
                                    "robot.links",
                                    false,
                                    false,
                                    false,
                                    readArm,
                                    validateArm,
                                    describeArm,
                                    writeArmStart,
                                    describeArmMotors,
                                    [](const Scene &scene) -> std::unique_ptr<RobotModel> {
                                        return std::make_unique<ArmRobot>(scene);
                                    }};
        return kind;
    }

    ArmRobot::ArmRobot(const Scene &scene)
      : RobotModel(scene), arm_(armSpec(scene.robot)), kinematics_(arm_)
    {
        const ArmSpec &a = arm_;
        for (const ArmLink &l : a.links)
            links_.push_back(box(l.length, l.width, {0.0, 0.0}));
        effector_ = box(a.effectorLength, a.effectorWidth, {0.0, 0.0});
    }

    void ArmRobot::joints(const WorldState &w, Eigen::VectorXd &q, Eigen::VectorXd &dq) const
    {
        const std::size_t n = links_.size();
        q.resize(static_cast<Eigen::Index>(n));
        dq.resize(static_cast<Eigen::Index>(n));
        double theta = 0.0, omega = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto k = static_cast<Eigen::Index>(i);
            q[k] = std::remainder(w.bodies[i].pose.theta - theta, 2.0 * M_PI);
            dq[k] = w.bodies[i].w - omega;
            theta = w.bodies[i].pose.theta;
            omega = w.bodies[i].w;
        }
    }

    void ArmRobot::setJoints(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, WorldState &w) const
    {
        std::vector<Pose> links;
        Pose effector;
        kinematics_.poses(q, links, effector);
        double omega = 0.0;
        for (std::size_t i = 0; i < links_.size(); ++i)
        {
            omega += dq[static_cast<Eigen::Index>(i)];
            const Vec2 v = kinematics_.pointVelocity(q, dq, i, {links[i].x, links[i].y});
            w.bodies[i] = {links[i], v.x, v.y, omega};
        }
        const Vec2 v = kinematics_.pointVelocity(q, dq, links_.size() - 1, {effector.x, effector.y});
        w.bodies[links_.size()] = {effector, v.x, v.y, omega};
    }

    void ArmRobot::build(b2World &world, b2Body *, const WorldState &state, std::vector<b2Body *> &bodies) const
    {
        const ArmSpec &a = arm_;
        b2BodyDef baseDef;
        baseDef.position.Set(static_cast<float>(a.base.x), static_cast<float>(a.base.y));
        b2Body *base = world.CreateBody(&baseDef);
        b2Filter noSelfContact;
        noSelfContact.groupIndex = -1;  // the arm's bodies never collide with each other
        Eigen::VectorXd q, dq;
        joints(state, q, dq);
        const std::vector<Vec2> joints = kinematics_.jointPositions(q);
        b2Body *previous = base;
        double parentAngle = 0.0;  // the base's
        for (std::size_t i = 0; i <= links_.size(); ++i)
        {
            const bool effector = i == links_.size();
            // Unwrapped against its parent's heading: Box2D's joint angle is then the joint's.
            const BodyState body = unwrappedAgainst(state.bodies[i], parentAngle);
            parentAngle = body.pose.theta;
            b2Body *b = makeBody(world, bodyShape(i), body, effector ? a.effectorMass : a.links[i].mass, true, false);
            b->GetFixtureList()->SetFilterData(noSelfContact);
            bodies.push_back(b);
            const Vec2 anchor = joints[std::min(i, links_.size())];
            if (effector)
            {
                b2WeldJointDef wd;
                wd.Initialize(previous, b, b2Vec2(static_cast<float>(anchor.x), static_cast<float>(anchor.y)));
                world.CreateJoint(&wd);
                break;
            }
            b2RevoluteJointDef jd;
            jd.Initialize(previous, b, b2Vec2(static_cast<float>(anchor.x), static_cast<float>(anchor.y)));
            jd.referenceAngle = 0.0f;  // joint angle = link angle - previous link angle
            jd.enableLimit = true;
            jd.lowerAngle = static_cast<float>(a.links[i].lower);
            jd.upperAngle = static_cast<float>(a.links[i].upper);
            jd.enableMotor = true;  // at rest: the joint's friction
            jd.motorSpeed = 0.0f;
            jd.maxMotorTorque = static_cast<float>(a.jointFriction);
            world.CreateJoint(&jd);
            previous = b;
        }
    }

    void ArmRobot::actuate(const std::vector<b2Body *> &bodies, const Actuation &a) const
    {
        // Joint j's motor turns link j and reacts on link j - 1 (the base takes the first reaction).
        for (std::size_t j = 0; j < links_.size(); ++j)
        {
            const float tau = static_cast<float>(a.torques[j]);
            bodies[j]->ApplyTorque(tau, true);
            if (j > 0)
                bodies[j - 1]->ApplyTorque(-tau, true);
        }
    }

    void ArmRobot::addSubspaces(ob::CompoundStateSpace &space, const Scene &) const
    {
        const ArmSpec &a = arm_;
        const auto n = static_cast<unsigned>(a.links.size());
        auto angles = std::make_shared<ob::RealVectorStateSpace>(n);
        auto speeds = std::make_shared<ob::RealVectorStateSpace>(n);
        ob::RealVectorBounds ab(n), sb(n);
        for (unsigned i = 0; i < n; ++i)
        {
            ab.setLow(i, a.links[i].lower);
            ab.setHigh(i, a.links[i].upper);
        }
        sb.setLow(-a.maxJointSpeed);
        sb.setHigh(a.maxJointSpeed);
        angles->setBounds(ab);
        speeds->setBounds(sb);
        space.addSubspace(angles, kAngleWeight);
        space.addSubspace(speeds, kSpeedWeight);
    }

    void ArmRobot::read(const ob::CompoundState *state, WorldState &out) const
    {
        const auto n = static_cast<Eigen::Index>(links_.size());
        const double *qv = state->as<ob::RealVectorStateSpace::StateType>(0)->values;
        const double *dqv = state->as<ob::RealVectorStateSpace::StateType>(1)->values;
        setJoints(Eigen::Map<const Eigen::VectorXd>(qv, n), Eigen::Map<const Eigen::VectorXd>(dqv, n), out);
    }

    void ArmRobot::write(const WorldState &in, ob::CompoundState *state) const
    {
        Eigen::VectorXd q, dq;
        joints(in, q, dq);
        double *qv = state->as<ob::RealVectorStateSpace::StateType>(0)->values;
        double *dqv = state->as<ob::RealVectorStateSpace::StateType>(1)->values;
        const ArmSpec &a = arm_;
        for (std::size_t i = 0; i < links_.size(); ++i)
        {
            // Box2D's limits are soft: a joint a hair past its stop is at the stop.
            qv[i] = std::clamp(q[static_cast<Eigen::Index>(i)], a.links[i].lower, a.links[i].upper);
            dqv[i] = dq[static_cast<Eigen::Index>(i)];
        }
    }

    void ArmRobot::start(WorldState &out) const
    {
        const auto n = static_cast<Eigen::Index>(links_.size());
        const Robot &r = scene_.robot;
        setJoints(Eigen::Map<const Eigen::VectorXd>(r.joints.data(), n),
                  Eigen::Map<const Eigen::VectorXd>(r.jointRates.data(), n), out);
    }

    void ArmRobot::readJoints(const WorldState &w, std::vector<double> &q, std::vector<double> &dq) const
    {
        Eigen::VectorXd a, r;
        joints(w, a, r);
        q.assign(a.data(), a.data() + a.size());
        dq.assign(r.data(), r.data() + r.size());
    }

    void ArmRobot::placeTool(WorldState &w, Vec2 p, double heading) const
    {
        // Damped least squares, from where the arm is, within the joint limits.
        Eigen::VectorXd q, dq;
        joints(w, q, dq);
        const ArmSpec &a = arm_;
        const bool withHeading = !std::isnan(heading);
        for (int it = 0; it < kIkIterations; ++it)
        {
            const Pose e = kinematics_.effector(q);
            Eigen::Vector3d err(p.x - e.x, p.y - e.y, withHeading ? std::remainder(heading - e.theta, 2.0 * M_PI) : 0.0);
            Eigen::MatrixXd j = kinematics_.jacobian(q);
            if (!withHeading)
                j.row(2).setZero();
            const Eigen::Matrix3d jjt = j * j.transpose() + kIkDamping * kIkDamping * Eigen::Matrix3d::Identity();
            q += j.transpose() * jjt.ldlt().solve(err);
            for (std::size_t i = 0; i < links_.size(); ++i)
                q[static_cast<Eigen::Index>(i)] = std::clamp(q[static_cast<Eigen::Index>(i)], a.links[i].lower, a.links[i].upper);
        }
        setJoints(q, Eigen::VectorXd::Zero(q.size()), w);
    }

    ob::RealVectorBounds ArmRobot::controlBounds() const
    {
        ob::RealVectorBounds b(3);
        b.setLow(kDirection, -M_PI);
        b.setHigh(kDirection, M_PI);
        b.setLow(kMagnitude, 0.0);
        b.setHigh(kMagnitude, 1.0);
        b.setLow(kMoment, -1.0);
        b.setHigh(kMoment, 1.0);
        return b;
    }

    RobotModel::Sweep ArmRobot::sweep(const WorldState &, double, double, const Actuation &) const
    {
        Sweep s;
        s.centre = arm_.base;
        s.radius = std::hypot(arm_.effectorLength, arm_.effectorWidth);
        for (const ArmLink &l : arm_.links)
            s.radius += std::hypot(l.length, l.width);
        s.centreTravel = 0.0;       // the base stays: every point stays within its reach
        s.travel = 2.0 * s.radius;  // anywhere within it
        s.likelyTravel = s.travel;  // no estimate of its own: the bound
        return s;
    }

    void ArmRobot::aim(const WorldState &, double heading, double *u) const
    {
        u[kDirection] = std::remainder(heading, 2.0 * M_PI);  // the end-effector force's direction
    }

    void ArmRobot::setEffort(double effort, double *u) const
    {
        u[kMagnitude] = effort;
    }

    Actuation ArmRobot::actuation(const WorldState &state, const ControlRange &range, const double *u) const
    {
        const ArmSpec &arm = arm_;
        Actuation a;
        const double f = forceInRange(range.min, range.max, std::clamp(u[kMagnitude], 0.0, 1.0));
        a.force = {f * std::cos(u[kDirection]), f * std::sin(u[kDirection])};
        a.moment = std::clamp(u[kMoment], -1.0, 1.0) * arm.maxMoment;
        Eigen::VectorXd q, dq;
        joints(state, q, dq);
        const Eigen::VectorXd tau = kinematics_.jacobian(q).transpose() * Eigen::Vector3d(a.force.x, a.force.y, a.moment);
        for (Eigen::Index i = 0; i < tau.size(); ++i)
            a.torques.push_back(std::clamp(tau[i], -arm.maxJointTorque, arm.maxJointTorque));
        return a;
    }

    void ArmRobot::track(const WorldState &from, const WorldState &to, double duration, double share,
                         const std::vector<double> &measuredJoints, const std::vector<double> &measuredRates,
                         double frequency, Actuation &a) const
    {
        if (frequency <= 0.0 || a.torques.size() < links_.size() || measuredJoints.size() != links_.size() ||
            measuredRates.size() != links_.size())
            return;
        Eigen::VectorXd q0, dq0, q1, dq1;
        joints(from, q0, dq0);
        joints(to, q1, dq1);
        const Eigen::Map<const Eigen::VectorXd> q(measuredJoints.data(), q0.size());
        const Eigen::Map<const Eigen::VectorXd> dq(measuredRates.data(), q0.size());
        // Where the plan has the joints part-way through its step: the cubic through both ends'
        // angles and rates (a constant torque bends the path, so a straight line between the ends
        // would ask for a correction the plan does not want); the rates in between, linearly.
        const double s = share, h10 = s * (1.0 - s) * (1.0 - s), h01 = s * s * (3.0 - 2.0 * s),
                     h11 = s * s * (s - 1.0);
        // Gains of a critically damped joint of inertia I, torque = I (w^2 e + 2 w de/dt), with I the
        // joint's inertia with the others held (the diagonal of the joint-space inertia matrix), so
        // that the distal joints, some 30 times lighter, do not ring at the gain that holds the first.
        // The coupled arm is not critically damped at w: a joint whose neighbours move sees less
        // inertia than I, so some of its modes stand well above w, which is why the frequency that
        // works is low (bench/notebook, "an arm that follows its plan").
        const Eigen::VectorXd inertia = kinematics_.jointInertias(q);
        const double w2 = frequency * frequency, w1 = 2.0 * frequency;
        for (Eigen::Index i = 0; i < q.size(); ++i)
        {
            const double travel = std::remainder(q1[i] - q0[i], 2.0 * M_PI);
            const double wantQ = q0[i] + h10 * duration * dq0[i] + h01 * travel + h11 * duration * dq1[i];
            const double wantDq = dq0[i] + s * (dq1[i] - dq0[i]);
            const double correction =
                inertia[i] * (w2 * std::remainder(wantQ - q[i], 2.0 * M_PI) + w1 * (wantDq - dq[i]));
            double &tau = a.torques[static_cast<std::size_t>(i)];
            tau = std::clamp(tau + correction, -arm_.maxJointTorque, arm_.maxJointTorque);
        }
    }

    double ArmRobot::stepPower(const WorldState &before, const WorldState &after, const Actuation &a, double) const
    {
        // Paper, eq. (mpower): sum of tau . omega over the joints (mean joint speed over the step).
        Eigen::VectorXd q0, dq0, q1, dq1;
        joints(before, q0, dq0);
        joints(after, q1, dq1);
        double p = 0.0;
        for (Eigen::Index i = 0; i < dq0.size(); ++i)
            p += std::fabs(a.torques[static_cast<std::size_t>(i)] * 0.5 * (dq0[i] + dq1[i]));  // |tau . omega| per joint
        return p;
    }

    std::vector<Actuation> ArmRobot::jointPushes(double effort) const
    {
        std::vector<Actuation> out;
        for (std::size_t j = 0; j < links_.size(); ++j)
            for (const double sign : {1.0, -1.0})
            {
                Actuation a;
                a.torques.assign(links_.size(), 0.0);
                a.torques[j] = sign * effort * arm_.maxJointTorque;
                out.push_back(std::move(a));
            }
        return out;
    }

    const char *ArmRobot::violatesLimits(const WorldState &w) const
    {
        const BodyState &e = w.bodies[links_.size()];
        return fasterThan(e, scene_.robot.maxSpeed, "the end effector is faster than robot.max_speed");
    }
}  // namespace kpmp
