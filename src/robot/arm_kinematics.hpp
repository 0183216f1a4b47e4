#pragma once
// Forward kinematics and the Jacobian of a planar serial arm (Eigen).
#include <vector>

#include <Eigen/Dense>

#include "core/geometry.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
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

    private:
        Vec2 base_;
        std::vector<double> lengths_;
        double effectorOffset_;  ///< effector centre beyond the last joint's tip, m
    };
}  // namespace kpmp
