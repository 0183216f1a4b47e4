#pragma once
#include <array>

#include "robot/robot_kind.hpp"
#include "robot/robot_model.hpp"

namespace kpmp
{
    /// A top-down car-like robot. Tyres sit under the chassis (they do not
    /// collide); the chassis is what pushes.
    struct CarSpec : RobotSpec
    {
        double length = kUnset, width = kUnset;  ///< chassis, m (x along the heading)
        double wheelRadius = 0.05;               ///< m: drive torque = force * wheel radius
        double maxSteerAngle = 0.5;              ///< rad, the front tyres' joint limit
        double maxSteerTorque = 2.0;             ///< N m, steering torque bound
        double steerFriction = 0.2;              ///< N m resisting steering (joint motor at rest)
        double maxLateralImpulse = 2.0;          ///< N s per step a tyre's grip can cancel: beyond it, it skids
        double rollingResistance = 0.5;          ///< N per (m/s) of forward speed, per tyre
    };

    const RobotKind &carKind();

    /// A top-down car: a chassis (the tool) and four tyres on revolute joints,
    /// the front ones steered. Controls: drive in [-1, 1] (sign and normalised
    /// magnitude of the push force, turned into wheel torque by the wheel
    /// radius) and steering in [-1, 1] of the steering torque bound. A tyre
    /// model cancels each tyre's sideways velocity every step, up to a cap
    /// (beyond it the tyre skids), and applies rolling resistance.
    class CarRobot : public RobotModel
    {
    public:
        explicit CarRobot(const Scene &scene);
        std::size_t bodyCount() const override
        {
            return 5;
        }
        std::size_t toolBody() const override
        {
            return 0;
        }
        const b2Shape &bodyShape(std::size_t body) const override
        {
            return body == 0 ? static_cast<const b2Shape &>(chassis_) : tyre_;
        }
        bool bodyCollides(std::size_t body) const override
        {
            return body == 0;
        }
        void build(b2World &world, b2Body *ground, const WorldState &state, std::vector<b2Body *> &bodies) const override;
        void actuate(const std::vector<b2Body *> &bodies, const Actuation &a) const override;
        void addSubspaces(ompl::base::CompoundStateSpace &space, const Scene &scene) const override;
        unsigned subspaceCount() const override
        {
            return 10;
        }
        void read(const ompl::base::CompoundState *state, WorldState &out) const override;
        void write(const WorldState &in, ompl::base::CompoundState *state) const override;
        void start(WorldState &out) const override;
        std::size_t jointCount() const override
        {
            return 1;  // the steering
        }
        void readJoints(const WorldState &w, std::vector<double> &q, std::vector<double> &dq) const override;
        void placeTool(WorldState &w, Vec2 p, double heading) const override;
        unsigned controlDimension() const override
        {
            return 2;
        }
        ompl::base::RealVectorBounds controlBounds() const override;
        void aim(const WorldState &state, double heading, double *u) const override;
        void setEffort(double effort, double *u) const override;
        Actuation actuation(const WorldState &state, const ControlRange &range, const double *u) const override;
        double stepPower(const WorldState &before, const WorldState &after, const Actuation &a, double dt) const override;
        const char *violatesLimits(const WorldState &w) const override;
        /// Its yaw rate now and, on top, the bicycle model's at full lock and `speed`.
        double likelyTurn(const WorldState &w, double seconds, double speed) const override;

        /// Forward speed of tyre `k` (1..4) in `w`, m/s.
        double tyreForwardSpeed(const WorldState &w, std::size_t k) const;
        /// Steering angle of front tyre `k` (1 or 2) relative to the chassis.
        static double steerAngle(const WorldState &w, std::size_t k);

        static constexpr std::size_t kTyres = 4;  ///< bodies 1..4: front left, front right, rear left, rear right
        static constexpr std::size_t kSteerTorque = kTyres;  ///< index in Actuation::torques

    private:
        void placeTyres(WorldState &w) const;
        b2PolygonShape chassis_, tyre_;
        std::array<Vec2, kTyres> mounts_;  ///< tyre centres in the chassis frame
        const CarSpec &car_;
        double tyreMass_, chassisMass_;
    };
}  // namespace kpmp
