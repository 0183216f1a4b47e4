#include "planning/push_state_space.hpp"

#include <algorithm>

namespace ob = ompl::base;

namespace kpmp
{
    namespace
    {
        // Object poses matter less than the robot's for distances, velocities least.
        constexpr double kObjectPoseWeight = 0.3, kObjectVelocityWeight = 0.02;
        constexpr double kCellsAcross = 24.0;
    }  // namespace

    PushStateSpace::PushStateSpace(const Scene &scene, const RobotModel &robot)
      : robot_(robot), objects_(scene.movable.size())
    {
        setName("PushStateSpace");
        const Workspace &ws = scene.workspace;
        cellSize_ = std::max(ws.max.x - ws.min.x, ws.max.y - ws.min.y) / kCellsAcross;
        robot.addSubspaces(*this, scene);
        for (std::size_t i = 0; i < objects_; ++i)
            addBodySubspaces(*this, scene, kObjectPoseWeight, kObjectVelocityWeight);
        lock();
    }

    void PushStateSpace::read(const ob::State *state, WorldState &out) const
    {
        const auto *cs = state->as<StateType>();
        out.robotBodies = robot_.bodyCount();
        out.tool = robot_.toolBody();
        out.bodies.resize(out.robotBodies + objects_);
        robot_.read(cs, out);
        const unsigned first = robot_.subspaceCount();
        for (std::size_t i = 0; i < objects_; ++i)
            readBody(cs, first + 2 * static_cast<unsigned>(i), out.object(i));
    }

    void PushStateSpace::write(const WorldState &in, ob::State *state) const
    {
        auto *cs = state->as<StateType>();
        robot_.write(in, cs);
        const unsigned first = robot_.subspaceCount();
        for (std::size_t i = 0; i < objects_; ++i)
            writeBody(in.object(i), cs, first + 2 * static_cast<unsigned>(i));
    }

    void PushStateSpace::settle(WorldState &w) const
    {
        ob::State *s = ob::CompoundStateSpace::allocState();
        write(w, s);
        read(s, w);
        ob::CompoundStateSpace::freeState(s);
    }

    Vec2 PushStateSpace::toolPosition(const ob::State *state) const
    {
        thread_local WorldState scratch;
        read(state, scratch);
        return {scratch.robot().pose.x, scratch.robot().pose.y};
    }

    ob::State *PushStateSpace::allocState() const
    {
        live_.fetch_add(1, std::memory_order_relaxed);
        return ob::CompoundStateSpace::allocState();
    }

    void PushStateSpace::freeState(ob::State *state) const
    {
        live_.fetch_sub(1, std::memory_order_relaxed);
        ob::CompoundStateSpace::freeState(state);
    }

    void PushStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<ToolPositionProjection>(this, cellSize_));
    }

    ToolPositionProjection::ToolPositionProjection(const PushStateSpace *space, double cellSize)
      : ob::ProjectionEvaluator(space), space_(space), cellSize_(cellSize)
    {
    }

    void ToolPositionProjection::defaultCellSizes()
    {
        cellSizes_.assign(2, cellSize_);
    }

    void ToolPositionProjection::project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const
    {
        const Vec2 p = space_->toolPosition(state);
        projection(0) = p.x;
        projection(1) = p.y;
    }
}  // namespace kpmp
