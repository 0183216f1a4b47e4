#pragma once
#include "robot/arm_kinematics.hpp"
#include "robot/robot_kind.hpp"
#include "robot/robot_model.hpp"

namespace kpmp
{
    /// A planar manipulator: links on revolute joints (with limits) from a
    /// fixed base, and an end effector (the tool) welded to the last link.
    /// State: joint angles and joint speeds. Controls: an end-effector force
    /// (direction, normalised magnitude in the range) and moment, turned into
    /// joint torques by the transposed Jacobian, tau = J^T (f, m).
    const RobotKind &armKind();

    class ArmRobot : public RobotModel
    {
    public:
        explicit ArmRobot(const Scene &scene);
        std::size_t bodyCount() const override
        {
            return links_.size() + 1;
        }
        std::size_t toolBody() const override
        {
            return links_.size();
        }
        const b2Shape &bodyShape(std::size_t body) const override
        {
            return body < links_.size() ? links_[body] : effector_;
        }
        bool bodyCollides(std::size_t) const override
        {
            return true;
        }
        void build(b2World &world, b2Body *ground, const WorldState &state, std::vector<b2Body *> &bodies) const override;
        void actuate(const std::vector<b2Body *> &bodies, const Actuation &a) const override;
        void addSubspaces(ompl::base::CompoundStateSpace &space, const Scene &scene) const override;
        unsigned subspaceCount() const override
        {
            return 2;
        }
        void read(const ompl::base::CompoundState *state, WorldState &out) const override;
        void write(const WorldState &in, ompl::base::CompoundState *state) const override;
        void start(WorldState &out) const override;
        std::size_t jointCount() const override
        {
            return links_.size();
        }
        void readJoints(const WorldState &w, std::vector<double> &q, std::vector<double> &dq) const override;
        bool posedByJoints() const override
        {
            return true;
        }
        void placeTool(WorldState &w, Vec2 p, double heading) const override;
        unsigned controlDimension() const override
        {
            return 3;
        }
        ompl::base::RealVectorBounds controlBounds() const override;
        void aim(const WorldState &state, double heading, double *u) const override;
        void setEffort(double effort, double *u) const override;
        /// The arm never leaves the circle of its reach about its base.
        Sweep sweep(const WorldState &w, double seconds, double extraSpeed, const Actuation &a) const override;
        Actuation actuation(const WorldState &state, const ControlRange &range, const double *u) const override;
        double stepPower(const WorldState &before, const WorldState &after, const Actuation &a, double dt) const override;
        const char *violatesLimits(const WorldState &w) const override;
        std::vector<Actuation> jointPushes(double effort) const override;
        bool tracks() const override
        {
            return true;
        }
        /// Joint-space feedback about the plan's joint path, each joint's gain scaled by its inertia.
        void track(const WorldState &from, const WorldState &to, double duration, double share,
                   const std::vector<double> &joints, const std::vector<double> &rates, double frequency,
                   Actuation &a) const override;

        const ArmKinematics &kinematics() const
        {
            return kinematics_;
        }
        /// Joint angles and speeds of the arm in `w`.
        void joints(const WorldState &w, Eigen::VectorXd &q, Eigen::VectorXd &dq) const;
        /// The arm's bodies at joint angles `q` and speeds `dq`.
        void setJoints(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, WorldState &w) const;

    private:
        const ArmSpec &arm_;
        ArmKinematics kinematics_;
        std::vector<b2PolygonShape> links_;
        b2PolygonShape effector_;
    };
}  // namespace kpmp
