#pragma once
// The scene's bodies as the world builder, the validity checker and the
// reasoning process see them: the robot model and the Box2D shapes of every
// object, built once per loaded scene and shared read-only.
#include <memory>
#include <vector>

#include <box2d/box2d.h>

#include "physics/shapes.hpp"
#include "robot/robot_model.hpp"
#include "scene/scene.hpp"
#include "world/rest_index.hpp"

namespace kpmp
{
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
        /// Fixed object i's world box at its pose (fixed bodies never move).
        const b2AABB &fixedBox(std::size_t i) const
        {
            return fixedBox_[i];
        }
        double fixedRadius(std::size_t i) const
        {
            return fixedRadius_[i];
        }
        double movableRadius(std::size_t i) const
        {
            return movableRadius_[i];
        }
        /// How much faster than the point that pushes it any point of movable
        /// object i can move, spin included (docs/architecture.md, "Culling").
        double movableSpeedFactor(std::size_t i) const
        {
            return movableSpeedFactor_[i];
        }
        /// Where Box2D puts movable object i's centre of mass, in its body frame.
        const b2Vec2 &movableCentre(std::size_t i) const
        {
            return movableCentre_[i];
        }
        /// The objects at rest where the scene puts them (world/rest_index.hpp).
        const RestIndex &rest() const
        {
            return *rest_;
        }
        /// Builds the rest index again at `scene`'s poses: the load settles the start with this
        /// geometry, and the objects then rest where it left them (loading/settle_start.hpp).
        /// References to the index taken before are left dangling.
        void restAt(const Scene &scene)
        {
            rest_ = std::make_unique<RestIndex>(scene, *this);
        }

    private:
        std::unique_ptr<RobotModel> robot_;
        double robotRadius_;
        std::vector<std::unique_ptr<b2Shape>> fixed_, movable_;
        std::vector<double> fixedRadius_, movableRadius_, movableSpeedFactor_;
        std::vector<b2Vec2> movableCentre_;
        std::vector<b2AABB> fixedBox_;
        std::unique_ptr<RestIndex> rest_;
    };
}  // namespace kpmp
