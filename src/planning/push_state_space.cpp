#include "planning/push_state_space.hpp"

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;

namespace kpmp
{
    namespace
    {
        // Distance weights: nearest-neighbour planners should judge progress
        // mostly by where the robot is; object poses matter less, velocities least.
        constexpr double kRobotPoseWeight = 1.0, kRobotVelocityWeight = 0.1;
        constexpr double kObjectPoseWeight = 0.3, kObjectVelocityWeight = 0.02;
        constexpr double kCellsAcross = 24.0;
    }  // namespace

    PushStateSpace::PushStateSpace(const Scene &scene) : bodies_(1 + scene.movable.size())
    {
        setName("PushStateSpace");
        const Workspace &ws = scene.workspace;
        cellSize_ = std::max(ws.max.x - ws.min.x, ws.max.y - ws.min.y) / kCellsAcross;
        for (std::size_t b = 0; b < bodies_; ++b)
        {
            auto se2 = std::make_shared<ob::SE2StateSpace>();
            ob::RealVectorBounds pb(2);
            pb.setLow(0, ws.min.x);
            pb.setHigh(0, ws.max.x);
            pb.setLow(1, ws.min.y);
            pb.setHigh(1, ws.max.y);
            se2->setBounds(pb);
            auto vel = std::make_shared<ob::RealVectorStateSpace>(3);
            ob::RealVectorBounds vb(3);
            vb.setLow(-scene.physics.maxLinearSpeed);
            vb.setHigh(scene.physics.maxLinearSpeed);
            vb.setLow(2, -scene.physics.maxAngularSpeed);
            vb.setHigh(2, scene.physics.maxAngularSpeed);
            vel->setBounds(vb);
            const bool robot = b == 0;
            addSubspace(se2, robot ? kRobotPoseWeight : kObjectPoseWeight);
            addSubspace(vel, robot ? kRobotVelocityWeight : kObjectVelocityWeight);
        }
        lock();
    }

    const ob::SE2StateSpace::StateType &PushStateSpace::pose(const ob::State *s, std::size_t body) const
    {
        return *s->as<StateType>()->as<ob::SE2StateSpace::StateType>(2 * body);
    }

    void PushStateSpace::read(const ob::State *state, WorldState &out) const
    {
        const auto *cs = state->as<StateType>();
        out.bodies.resize(bodies_);
        for (std::size_t b = 0; b < bodies_; ++b)
        {
            const auto *p = cs->as<ob::SE2StateSpace::StateType>(2 * b);
            const double *v = cs->as<ob::RealVectorStateSpace::StateType>(2 * b + 1)->values;
            BodyState &s = out.bodies[b];
            s.pose = {p->getX(), p->getY(), p->getYaw()};
            s.vx = v[0];
            s.vy = v[1];
            s.w = v[2];
        }
    }

    void PushStateSpace::write(const WorldState &in, ob::State *state) const
    {
        auto *cs = state->as<StateType>();
        for (std::size_t b = 0; b < bodies_; ++b)
        {
            const BodyState &s = in.bodies[b];
            auto *p = cs->as<ob::SE2StateSpace::StateType>(2 * b);
            p->setXY(s.pose.x, s.pose.y);
            p->setYaw(s.pose.theta);
            double *v = cs->as<ob::RealVectorStateSpace::StateType>(2 * b + 1)->values;
            v[0] = s.vx;
            v[1] = s.vy;
            v[2] = s.w;
        }
    }

    Vec2 PushStateSpace::robotPosition(const ob::State *state) const
    {
        const auto &p = pose(state, 0);
        return {p.getX(), p.getY()};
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
        registerDefaultProjection(std::make_shared<RobotPositionProjection>(this, cellSize_));
    }

    RobotPositionProjection::RobotPositionProjection(const PushStateSpace *space, double cellSize)
      : ob::ProjectionEvaluator(space), space_(space), cellSize_(cellSize)
    {
    }

    void RobotPositionProjection::defaultCellSizes()
    {
        cellSizes_.assign(2, cellSize_);
    }

    void RobotPositionProjection::project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const
    {
        const Vec2 p = space_->robotPosition(state);
        projection(0) = p.x;
        projection(1) = p.y;
    }
}  // namespace kpmp
