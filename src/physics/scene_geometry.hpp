#pragma once
// Box2D shapes of every body in a scene, built once and shared read-only by
// the world builder, the validity checker and the reasoning process, with the
// distance queries they need (no world is involved in a query).
#include <memory>
#include <vector>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "robot/robot_model.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// A b2Shape from a validated scene shape (the caller owns it).
    std::unique_ptr<b2Shape> makeB2Shape(const Shape &shape);

    inline b2Transform toB2Transform(const Pose &p)
    {
        return b2Transform(b2Vec2(static_cast<float>(p.x), static_cast<float>(p.y)), b2Rot(static_cast<float>(p.theta)));
    }

    class SceneGeometry
    {
    public:
        explicit SceneGeometry(const Scene &scene);

        const RobotModel &robot() const
        {
            return *robot_;
        }
        /// The robot's tool: the body the reasoning and the validity checker look at.
        const b2Shape &robotShape() const
        {
            return robot_->bodyShape(robot_->toolBody());
        }
        double robotRadius() const
        {
            return robotRadius_;
        }
        const b2Shape &fixedShape(std::size_t i) const
        {
            return *fixed_[i];
        }
        const b2Shape &movableShape(std::size_t i) const
        {
            return *movable_[i];
        }
        double fixedRadius(std::size_t i) const
        {
            return fixedRadius_[i];
        }
        double movableRadius(std::size_t i) const
        {
            return movableRadius_[i];
        }

        /// Gap between two shapes (0 when they overlap). Bounding circles
        /// answer first, so far-apart pairs cost no GJK call.
        static double distance(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb,
                               double rb, double cutoff);

        struct Closest
        {
            double gap;   ///< as distance()
            Vec2 onB;     ///< the point of b nearest to a, world frame (valid when gap <= cutoff)
        };
        static Closest closest(const b2Shape &a, const Pose &pa, double ra, const b2Shape &b, const Pose &pb,
                               double rb, double cutoff);

    private:
        std::unique_ptr<RobotModel> robot_;
        double robotRadius_;
        std::vector<std::unique_ptr<b2Shape>> fixed_, movable_;
        std::vector<double> fixedRadius_, movableRadius_;
    };
}  // namespace kpmp
