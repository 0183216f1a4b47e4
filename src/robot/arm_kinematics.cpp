#include "robot/arm_kinematics.hpp"

#include <cmath>

namespace kpmp
{
    ArmKinematics::ArmKinematics(const ArmSpec &spec) : base_(spec.base), effectorOffset_(0.5 * spec.effectorLength)
    {
        // Each body a uniform box, as Box2D's polygon mass data makes it: m (l^2 + w^2) / 12 about its centre.
        const auto add = [&](double length, double width, double mass) {
            masses_.push_back(mass);
            centralInertias_.push_back(mass * (length * length + width * width) / 12.0);
        };
        for (const ArmLink &l : spec.links)
        {
            lengths_.push_back(l.length);
            add(l.length, l.width, l.mass);
        }
        add(spec.effectorLength, spec.effectorWidth, spec.effectorMass);
    }

    Eigen::VectorXd ArmKinematics::jointInertias(const Eigen::VectorXd &q) const
    {
        const std::vector<Vec2> joints = jointPositions(q);
        std::vector<Pose> links;
        Pose effector;
        poses(q, links, effector);
        links.push_back(effector);
        Eigen::VectorXd inertia = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(lengths_.size()));
        for (std::size_t i = 0; i < lengths_.size(); ++i)
            for (std::size_t b = i; b < links.size(); ++b)  // joint i turns body b about joints[i]
            {
                const double rx = links[b].x - joints[i].x, ry = links[b].y - joints[i].y;
                inertia[static_cast<Eigen::Index>(i)] += centralInertias_[b] + masses_[b] * (rx * rx + ry * ry);
            }
        return inertia;
    }

    std::vector<Vec2> ArmKinematics::jointPositions(const Eigen::VectorXd &q) const
    {
        std::vector<Vec2> p{base_};
        double theta = 0.0;
        for (std::size_t i = 0; i < lengths_.size(); ++i)
        {
            theta += q[static_cast<Eigen::Index>(i)];
            p.push_back(p.back() + lengths_[i] * Vec2{std::cos(theta), std::sin(theta)});
        }
        return p;
    }

    void ArmKinematics::poses(const Eigen::VectorXd &q, std::vector<Pose> &links, Pose &effector) const
    {
        const std::vector<Vec2> joints = jointPositions(q);
        links.clear();
        double theta = 0.0;
        for (std::size_t i = 0; i < lengths_.size(); ++i)
        {
            theta += q[static_cast<Eigen::Index>(i)];
            const Vec2 c = joints[i] + 0.5 * lengths_[i] * Vec2{std::cos(theta), std::sin(theta)};
            links.push_back({c.x, c.y, std::remainder(theta, 2.0 * M_PI)});
        }
        const Vec2 e = joints.back() + effectorOffset_ * Vec2{std::cos(theta), std::sin(theta)};
        effector = {e.x, e.y, std::remainder(theta, 2.0 * M_PI)};
    }

    Pose ArmKinematics::effector(const Eigen::VectorXd &q) const
    {
        std::vector<Pose> links;
        Pose e;
        poses(q, links, e);
        return e;
    }

    Eigen::MatrixXd ArmKinematics::jacobian(const Eigen::VectorXd &q) const
    {
        const std::vector<Vec2> joints = jointPositions(q);
        const Pose e = effector(q);
        Eigen::MatrixXd j(3, static_cast<Eigen::Index>(lengths_.size()));
        for (std::size_t i = 0; i < lengths_.size(); ++i)
        {
            // A revolute joint turns the effector about the joint: z x (p_e - p_i).
            const auto c = static_cast<Eigen::Index>(i);
            j(0, c) = -(e.y - joints[i].y);
            j(1, c) = e.x - joints[i].x;
            j(2, c) = 1.0;
        }
        return j;
    }

    Vec2 ArmKinematics::pointVelocity(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, std::size_t link, Vec2 p) const
    {
        const std::vector<Vec2> joints = jointPositions(q);
        Vec2 v{0.0, 0.0};
        for (std::size_t i = 0; i <= link; ++i)
        {
            const double w = dq[static_cast<Eigen::Index>(i)];
            v = v + Vec2{-w * (p.y - joints[i].y), w * (p.x - joints[i].x)};
        }
        return v;
    }
}  // namespace kpmp
