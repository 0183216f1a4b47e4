#pragma once
// The OMPL state space of a pushing problem: the robot's part (its model's
// subspaces: a disc's or car's body poses and velocities, an arm's joint
// angles and speeds), then for every movable object an SE(2) pose and a
// 3-vector of linear and angular velocity. The default projection is the
// position of the robot's tool, with cell sizes set so that
// StateSpace::setup() cannot swap in a random projection.
#include <atomic>

#include <ompl/base/StateSpace.h>

#include "physics/world_state.hpp"
#include "robot/robot_model.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    class PushStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        PushStateSpace(const Scene &scene, const RobotModel &robot);

        void read(const ompl::base::State *state, WorldState &out) const;
        void write(const WorldState &in, ompl::base::State *state) const;
        /// `w` as this space holds it (write, then read): an arm's state is its
        /// joints, so its bodies are where the joints put them.
        void settle(WorldState &w) const;
        /// Where the robot's tool is (the projection KPIECE1, EST and PDST
        /// discretise and SyCLoP decomposes).
        Vec2 toolPosition(const ompl::base::State *state) const;
        const RobotModel &robot() const
        {
            return robot_;
        }

        void registerProjections() override;

        /// Counted, so a solve can be bounded by the memory its tree holds.
        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;
        std::size_t liveStates() const
        {
            return live_.load(std::memory_order_relaxed);
        }

    private:
        const RobotModel &robot_;
        std::size_t objects_;
        double cellSize_;
        mutable std::atomic<std::size_t> live_{0};
    };

    class ToolPositionProjection : public ompl::base::ProjectionEvaluator
    {
    public:
        ToolPositionProjection(const PushStateSpace *space, double cellSize);
        unsigned int getDimension() const override
        {
            return 2;
        }
        void defaultCellSizes() override;
        void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override;

    private:
        const PushStateSpace *space_;
        double cellSize_;
    };
}  // namespace kpmp
