#pragma once
// What differs between the robot kinds (disc, car, arm), behind one interface,
// so that the physics world, the state space, the reasoning process, the
// validity checker and the power figures treat every robot alike.
//
// A robot owns the first bodies of a WorldState; one of them is its tool, the
// body that may push objects (the disc, the car's chassis, the arm's end
// effector). The reasoning process gives a force range for the tool; the
// robot turns a normalised control and that range into actuation (a force,
// wheel torques, joint torques through the transposed Jacobian).
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <box2d/box2d.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include "core/control_range.hpp"
#include "physics/world_state.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// What the robot's actuators apply during one propagation step.
    struct Actuation
    {
        Vec2 force;                  ///< disc: on its centre; arm: the end-effector force f, N
        double moment = 0.0;         ///< arm: the end-effector moment, N m
        std::vector<double> torques; ///< car: drive torque per tyre, then steering torque; arm: joint torques, N m
    };

    /// More control dimensions than any robot kind has, with room for the
    /// selector that directed sampling adds.
    constexpr unsigned kMaxControlDimension = 8;

    class RobotModel
    {
    public:
        virtual ~RobotModel() = default;

        // ---- bodies in the world
        virtual std::size_t bodyCount() const = 0;
        virtual std::size_t toolBody() const = 0;
        virtual const b2Shape &bodyShape(std::size_t body) const = 0;
        /// Does this body collide (a car's tyres, under its chassis, do not)?
        virtual bool bodyCollides(std::size_t body) const = 0;
        double bodyRadius(std::size_t body) const;
        /// Creates the robot's bodies and joints in `world` at `state`; appends them to `bodies`.
        virtual void build(b2World &world, b2Body *ground, const WorldState &state,
                           std::vector<b2Body *> &bodies) const = 0;
        /// Applies `a` for one Box2D step (Box2D clears forces after each step).
        virtual void actuate(const std::vector<b2Body *> &bodies, const Actuation &a) const = 0;

        // ---- the robot's part of the OMPL state (the first subspaces)
        virtual void addSubspaces(ompl::base::CompoundStateSpace &space, const Scene &scene) const = 0;
        virtual unsigned subspaceCount() const = 0;
        virtual void read(const ompl::base::CompoundState *state, WorldState &out) const = 0;
        virtual void write(const WorldState &in, ompl::base::CompoundState *state) const = 0;
        /// The robot's bodies at the start of the scene (Robot::start, velocity, joints).
        virtual void start(WorldState &out) const = 0;
        /// Joint coordinates the start gives (Robot::joints): an arm's links, a car's steering.
        virtual std::size_t jointCount() const
        {
            return 0;
        }
        /// The joint coordinates and rates of the robot in `w`, as Robot::joints gives them.
        virtual void readJoints(const WorldState &, std::vector<double> &q, std::vector<double> &dq) const
        {
            q.clear();
            dq.clear();
        }
        /// Does the start give the tool's pose (disc, car), or does it follow from the joints (arm)?
        virtual bool posedByJoints() const
        {
            return false;
        }
        /// Moves the robot so that its tool is at `p` (best effort for an arm): goal and SyCLoP sampling.
        virtual void placeTool(WorldState &w, Vec2 p, double heading) const = 0;

        // ---- controls and power
        virtual unsigned controlDimension() const = 0;
        virtual ompl::base::RealVectorBounds controlBounds() const = 0;
        /// Rewrites the heading part of normalised control `u` so that the tool
        /// pushes (or drives) along world heading `heading` (rad); the magnitude
        /// part stays as sampled. Directed control sampling calls it.
        virtual void aim(const WorldState &state, double heading, double *u) const = 0;
        /// Sets the magnitude part of normalised control `u` to `effort` in [0, 1]
        /// of the range (the heading part stays): shortcutting's runs use it.
        virtual void setEffort(double effort, double *u) const = 0;
        /// The actuation of normalised control `u` when the tool's force lies in `range`.
        virtual Actuation actuation(const WorldState &state, const ControlRange &range, const double *u) const = 0;
        /// Actuations that drive one joint alone, at `effort` of its motor's limit either way (an
        /// arm's: a link pressed into a fixed body may need a turn its tool's force does not give);
        /// none for a robot whose controls are its tool's (the closed loop's back-off tries them).
        virtual std::vector<Actuation> jointPushes(double /*effort*/) const
        {
            return {};
        }
        /// Does track() correct anything (an arm's joints), or are the robot's plans played as they are?
        virtual bool tracks() const
        {
            return false;
        }
        /// Feedback for a plan carried out in a world that differs from the model (the closed loop):
        /// corrects `a`, the plan's actuation for its step from `from` to `to` (`duration` s), towards
        /// where the plan has the robot `share` (0 to 1) of the way through that step, the robot's
        /// joints measured at `joints` and `rates` (Robot::joints), with gains set by `frequency`
        /// (rad/s). The default adds nothing: a mobile base's plans are played as they are.
        virtual void track(const WorldState & /*from*/, const WorldState & /*to*/, double /*duration*/,
                           double /*share*/, const std::vector<double> & /*joints*/,
                           const std::vector<double> & /*rates*/, double /*frequency*/, Actuation & /*a*/) const
        {
        }
        /// Power of one step from `before` to `after` (paper: f.d/dt for the disc, sum tau.omega otherwise).
        virtual double stepPower(const WorldState &before, const WorldState &after, const Actuation &a,
                                 double dt) const = 0;
        /// Where the robot can be during the next `seconds` under actuation `a`
        /// (for culling what it cannot reach): its bodies lie within `radius`
        /// of `centre` now and stay within `radius` of a point that moves no farther than
        /// `centreTravel`, and no point of it moves farther than `travel`.
        /// `extraSpeed` bounds what collisions could add to its speed. The
        /// default serves mobile bases: the tool's speed and the actuation's
        /// force (the disc's push, the car's drive; never above the robot's
        /// largest force) carry its centre, and a chassis that turns moves its rim by
        /// at most its diameter more (turning keeps it within `radius` of its centre).
        struct Sweep
        {
            Vec2 centre;
            double radius = 0.0, centreTravel = 0.0, travel = 0.0;
            /// What its points likely travel: `centreTravel` and the rim's arc through the turn
            /// the robot's kinematics give (likelyTurn), not a half turn. Not a bound: a step
            /// drawn from it that meets a body it left out is simulated again within `travel`.
            double likelyTravel = 0.0;
        };
        virtual Sweep sweep(const WorldState &w, double seconds, double extraSpeed, const Actuation &a) const;
        /// Does the tool turn (a car's chassis) or keep its heading (the disc)?
        virtual bool rotates() const
        {
            return true;
        }
        /// The angle (rad) the tool likely turns through in `seconds` at speeds up to `speed`;
        /// pi or more where the robot has no estimate (the bound's half turn is then kept).
        virtual double likelyTurn(const WorldState & /*w*/, double /*seconds*/, double /*speed*/) const
        {
            return M_PI;
        }
        /// Is `w` within the robot's own bounds (speeds, joint limits)? "" when it is.
        virtual const char *violatesLimits(const WorldState &w) const = 0;

    protected:
        explicit RobotModel(const Scene &scene) : scene_(scene)
        {
        }
        /// A dynamic body with the given shape, pose and velocity, mass set exactly.
        b2Body *makeBody(b2World &world, const b2Shape &shape, const BodyState &s, double mass, bool collides,
                         bool fixedRotation) const;
        const Scene &scene_;
    };

    std::unique_ptr<RobotModel> makeRobotModel(const Scene &scene);

    /// How far past a joint's stop a start may stand: Box2D holds a joint at its limit only to
    /// within its angular slop (and in float), so a robot measured at a stop stands a little past
    /// it, and a scene derived from that state must still be valid and load from its file.
    inline const double kJointStopSlop = static_cast<double>(b2_angularSlop);

    /// `body` with its heading moved by whole turns to lie within pi of `parentHeading`. A state
    /// holds each body's heading wrapped into [-pi, pi), so two jointed bodies whose headings lie
    /// either side of pi would give Box2D a joint angle 2 pi off the joint's, past its stop, and its
    /// limit solver would swing the body round by itself. A heading that needs no turn keeps its bits.
    inline BodyState unwrappedAgainst(BodyState body, double parentHeading)
    {
        body.pose.theta += 2.0 * M_PI * std::round((parentHeading - body.pose.theta) / (2.0 * M_PI));
        return body;
    }

    /// Fixed bodies and movable objects carry these tags in their user data's
    /// low bits (a movable object's index above them), so a contact check needs no lookup.
    constexpr uintptr_t kFixedBodyTag = 1;
    constexpr uintptr_t kObjectBodyTag = 2;
    constexpr uintptr_t kTagBits = 3;
    inline uintptr_t objectUserData(std::size_t object)
    {
        return kObjectBodyTag | (static_cast<uintptr_t>(object) << 2);
    }

    /// Shared by the kinds' limit checks: `message` when `body` moves faster
    /// than `maxSpeed`, "" otherwise.
    inline const char *fasterThan(const BodyState &body, double maxSpeed, const char *message)
    {
        return std::hypot(body.vx, body.vy) > maxSpeed ? message : "";
    }

    /// The scene's start state: the robot's start, every object at its pose with its velocity.
    WorldState startWorldState(const Scene &scene, const RobotModel &robot);

    /// A body's two OMPL spaces: its pose (SE2, within the workspace) and its velocity (vx, vy,
    /// w, within the scene's speed limits).
    struct BodySpaces
    {
        ompl::base::StateSpacePtr pose, velocity;
    };
    BodySpaces bodySpaces(const Scene &scene);

    /// Helpers for robots whose state is body poses and velocities.
    void addBodySubspaces(ompl::base::CompoundStateSpace &space, const Scene &scene, double poseWeight,
                          double velocityWeight);
    void readBody(const ompl::base::CompoundState *state, unsigned subspace, BodyState &out);
    void writeBody(const BodyState &in, ompl::base::CompoundState *state, unsigned subspace);
}  // namespace kpmp
