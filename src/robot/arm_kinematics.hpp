#pragma once
// Forward kinematics and the Jacobian of a planar serial arm (Eigen).
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "core/geometry.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    struct ArmLink
    {
        double length = 0.0, width = 0.0, mass = 0.0;
        double lower = -M_PI, upper = M_PI;  ///< joint limits, rad (the start angles are Robot::joints)
    };

    /// A planar manipulator: revolute joints on a fixed base, the last link
    /// carrying the end effector (the gripper), the only part that may touch.
    struct ArmSpec : RobotSpec
    {
        Vec2 base;
        std::vector<ArmLink> links;
        double effectorLength = 0.1, effectorWidth = 0.08, effectorMass = 0.2;
        double maxJointTorque = 20.0;  ///< N m per joint
        double maxMoment = 1.0;        ///< N m, bound of the end-effector moment the controls ask for
        double jointFriction = 0.05;   ///< N m resisting joint motion
        double maxJointSpeed = 4.0;    ///< rad/s, the state bound
    };

    /// The arm spec of a scene whose robot is an arm.
    inline const ArmSpec &armSpec(const Robot &robot)
    {
        return static_cast<const ArmSpec &>(*robot.spec);
    }

    class ArmKinematics
    {
    public:
        explicit ArmKinematics(const ArmSpec &spec);

        std::size_t joints() const
        {
            return lengths_.size();
        }
        /// Pose of each link's centre and of the end effector's centre for joint angles `q`.
        void poses(const Eigen::VectorXd &q, std::vector<Pose> &links, Pose &effector) const;
        Pose effector(const Eigen::VectorXd &q) const;
        /// d(effector x, y, heading) / dq: 3 x joints. Torques for an effector
        /// wrench w = (fx, fy, m) are tau = J^T w.
        Eigen::MatrixXd jacobian(const Eigen::VectorXd &q) const;
        /// Velocity (vx, vy) of a point `p` on link `link` for joint angles `q` and speeds `dq`.
        Vec2 pointVelocity(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, std::size_t link, Vec2 p) const;
        /// Joint positions (the base first).
        std::vector<Vec2> jointPositions(const Eigen::VectorXd &q) const;
        /// Each joint's inertia about its axis of every body beyond it (links and effector) for joint
        /// angles `q`, kg m^2: the diagonal of the arm's joint-space inertia matrix.
        Eigen::VectorXd jointInertias(const Eigen::VectorXd &q) const;

    private:
        Vec2 base_;
        std::vector<double> lengths_;
        std::vector<double> masses_, centralInertias_;  ///< per body (the links, then the effector): kg, kg m^2
        double effectorOffset_;  ///< effector centre beyond the last joint's tip, m
    };
}  // namespace kpmp
