#pragma once
// The OMPL state space of a pushing problem: for every moving body (robot
// first, then each movable object) an SE(2) pose and a 3-vector of linear and
// angular velocity. The default projection is the robot's position, with cell
// sizes set so that StateSpace::setup() cannot swap in a random projection.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/StateSpace.h>

#include <atomic>

#include "physics/world_state.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    class PushStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        explicit PushStateSpace(const Scene &scene);

        std::size_t bodyCount() const
        {
            return bodies_;
        }
        void read(const ompl::base::State *state, WorldState &out) const;
        void write(const WorldState &in, ompl::base::State *state) const;
        Vec2 robotPosition(const ompl::base::State *state) const;
        /// Cell size of the robot-position projection, m.
        double projectionCellSize() const
        {
            return cellSize_;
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
        const ompl::base::SE2StateSpace::StateType &pose(const ompl::base::State *s, std::size_t body) const;
        std::size_t bodies_;
        double cellSize_;
        mutable std::atomic<std::size_t> live_{0};
    };

    /// Robot (x, y): the projection KPIECE1, EST and PDST discretise and
    /// SyCLoP decomposes.
    class RobotPositionProjection : public ompl::base::ProjectionEvaluator
    {
    public:
        RobotPositionProjection(const PushStateSpace *space, double cellSize);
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
