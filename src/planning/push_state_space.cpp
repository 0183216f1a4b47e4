#include "planning/push_state_space.hpp"

#include <algorithm>
#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

namespace ob = ompl::base;

namespace kpmp
{
    namespace
    {
        // Object poses matter less than the robot's for distances, velocities least; an object to
        // place is the task, and weighs as the robot does. At 0.3 the nearest tree state to a random
        // state was the one whose robot stood nearest, whatever its crate: on generated relocate
        // scenes (10 and 20 boxes, 100,000 propagations) κ-RRT placed 4 of 10 at 0.3, 8 at 1 and 3.
        constexpr double kObjectPoseWeight = 0.3, kPlacedPoseWeight = 1.0, kObjectVelocityWeight = 0.02;
        constexpr double kCellsAcross = 24.0;
    }  // namespace

    PushStateSpace::PushStateSpace(const Scene &scene, const SceneGeometry &geometry, const Reasoner &reasoner)
      : robot_(geometry.robot()), objects_(scene.movable.size()), reasoner_(reasoner)
    {
        for (const MovableObject &m : scene.movable)
            startPoses_.push_back(m.pose);
        const double regionDepth = reasoner.knowledge().regionDepth;
        for (const PlaceGoal &p : scene.goal.place)
        {
            placed_.push_back(static_cast<std::size_t>(p.objectIndex));
            approachReach_.push_back(geometry.movableRadius(placed_.back()) + 2.0 * regionDepth);
        }
        followsPlacing_ = !placed_.empty() && !scene.goal.forTool;
        setName("PushStateSpace");
        const Workspace &ws = scene.workspace;
        cellSize_ = followsPlacing_ ? geometry.robotRadius()
                                    : std::max(ws.max.x - ws.min.x, ws.max.y - ws.min.y) / kCellsAcross;
        robot_.addSubspaces(*this, scene);
        for (std::size_t i = 0; i < objects_; ++i)
        {
            const bool toPlace = std::find(placed_.begin(), placed_.end(), i) != placed_.end();
            addBodySubspaces(*this, scene, toPlace ? kPlacedPoseWeight : kObjectPoseWeight, kObjectVelocityWeight);
        }
        lock();
        if (objects_ > 0)
        {
            const auto &se2 = *components_[robot_.subspaceCount()]->as<ob::CompoundStateSpace>();
            planeWeight_ = se2.getSubspaceWeight(0);
            turnWeight_ = se2.getSubspaceWeight(1);
        }
    }

    double PushStateSpace::distance(const ob::State *a, const ob::State *b) const
    {
        const auto *ca = a->as<StateType>(), *cb = b->as<StateType>();
        const unsigned first = robot_.subspaceCount();
        double d = 0.0;
        for (unsigned i = 0; i < first; ++i)
            d += weights_[i] * components_[i]->distance(ca->components[i], cb->components[i]);
        // Each object: an SE2 space (its plane and heading weighed as OMPL builds it), then its
        // velocity; the sums in CompoundStateSpace's order, so the value is the same double.
        for (unsigned i = first; i < componentCount_; i += 2)
        {
            const auto *pa = ca->components[i]->as<ob::SE2StateSpace::StateType>();
            const auto *pb = cb->components[i]->as<ob::SE2StateSpace::StateType>();
            const double dx = pa->getX() - pb->getX(), dy = pa->getY() - pb->getY();
            const double turn = std::fabs(pa->getYaw() - pb->getYaw());
            double se2 = 0.0;
            se2 += planeWeight_ * std::sqrt(0.0 + dx * dx + dy * dy);
            se2 += turnWeight_ * (turn > M_PI ? 2.0 * M_PI - turn : turn);
            const double *va = ca->components[i + 1]->as<ob::RealVectorStateSpace::StateType>()->values;
            const double *vb = cb->components[i + 1]->as<ob::RealVectorStateSpace::StateType>()->values;
            double v2 = 0.0;
            for (int k = 0; k < 3; ++k)
                v2 += (va[k] - vb[k]) * (va[k] - vb[k]);
            d += weights_[i] * se2;
            d += weights_[i + 1] * std::sqrt(v2);
        }
        return d;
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

    double PushStateSpace::objectDisplacement(const WorldState &w) const
    {
        if (!placed_.empty())
        {
            // Objects to place: how far they still must travel to their places.
            const PlaceRoutes &routes = reasoner_.routes();
            double left = 0.0;
            for (std::size_t k = 0; k < placed_.size(); ++k)
                left += routes.distance(k, {w.object(placed_[k]).pose.x, w.object(placed_[k]).pose.y});
            return left;
        }
        double moved = 0.0;
        for (std::size_t i = 0; i < objects_; ++i)
            moved += std::hypot(w.object(i).pose.x - startPoses_[i].x, w.object(i).pose.y - startPoses_[i].y);
        return moved;
    }

    Vec2 PushStateSpace::toolBesidePlacing(const WorldState &w) const
    {
        const int next = reasoner_.nextToPlace(w);
        const std::size_t k = next >= 0 ? reasoner_.placeOf(next) : placed_.size() - 1;
        const Pose &o = w.object(placed_[k]).pose, &tool = w.robot().pose;
        Vec2 v{tool.x - o.x, tool.y - o.y};
        // Farther out only the direction is told apart: a tool roaming the room is one ring of cells.
        const double d = length(v);
        if (d > approachReach_[k])
            v = (approachReach_[k] / d) * v;
        return v;
    }

    void PushStateSpace::keepOthersAtStart(ob::State *state) const
    {
        if (placed_.empty())
            return;
        thread_local WorldState w;
        read(state, w);
        for (std::size_t i = 0; i < objects_; ++i)
            if (std::find(placed_.begin(), placed_.end(), i) == placed_.end())
            {
                w.object(i) = BodyState{};
                w.object(i).pose = startPoses_[i];
            }
        write(w, state);
    }

    void PushStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<ToolAndPushProjection>(this, cellSize_));
    }

    ToolAndPushProjection::ToolAndPushProjection(const PushStateSpace *space, double cellSize)
      : ob::ProjectionEvaluator(space), space_(space), cellSize_(cellSize)
    {
    }

    void ToolAndPushProjection::defaultCellSizes()
    {
        cellSizes_.assign(getDimension(), cellSize_);
    }

    void ToolAndPushProjection::project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const
    {
        thread_local WorldState w;
        space_->read(state, w);
        if (space_->followsPlacing())
        {
            const Vec2 v = space_->toolBesidePlacing(w);
            projection(0) = v.x;
            projection(1) = v.y;
        }
        else
        {
            projection(0) = w.robot().pose.x;
            projection(1) = w.robot().pose.y;
        }
        if (space_->objectCount() > 0)
            projection(2) = space_->objectDisplacement(w);
    }
}  // namespace kpmp
