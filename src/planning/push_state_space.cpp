#include "planning/push_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
            const ob::RealVectorBounds &plane = components_[robot_.subspaceCount()]->as<ob::SE2StateSpace>()->getBounds();
            const ob::RealVectorBounds &speed =
                components_[robot_.subspaceCount() + 1]->as<ob::RealVectorStateSpace>()->getBounds();
            for (int k = 0; k < 2; ++k)
                objectLow_[k] = plane.low[k], objectHigh_[k] = plane.high[k];
            for (int k = 0; k < 3; ++k)
                objectLow_[2 + k] = speed.low[k], objectHigh_[2 + k] = speed.high[k];
        }
    }

    bool PushStateSpace::satisfiesBounds(const ob::State *state) const
    {
        const auto *cs = state->as<StateType>();
        const unsigned first = robot_.subspaceCount();
        for (unsigned i = 0; i < first; ++i)
            if (!components_[i]->satisfiesBounds(cs->components[i]))
                return false;
        // OMPL's tests: a real value within its bounds less a double's epsilon either way, a
        // heading in [-pi, pi) (SO2StateSpace).
        const double eps = std::numeric_limits<double>::epsilon();
        const auto within = [&](double v, int k) { return !(v - eps > objectHigh_[k] || v + eps < objectLow_[k]); };
        for (unsigned i = first; i < componentCount_; i += 2)
        {
            const auto *p = cs->components[i]->as<ob::SE2StateSpace::StateType>();
            const double *v = cs->components[i + 1]->as<ob::RealVectorStateSpace::StateType>()->values;
            const double yaw = p->getYaw();
            if (!within(p->getX(), 0) || !within(p->getY(), 1) || !(yaw < M_PI && yaw >= -M_PI) ||
                !within(v[0], 2) || !within(v[1], 3) || !within(v[2], 4))
                return false;
        }
        return true;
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

    namespace
    {
        /// One object's part of a state: an SE2 state (a plane and a heading) and a velocity, as
        /// OMPL's subspaces would allocate them one by one.
        struct ObjectStates
        {
            ob::SE2StateSpace::StateType pose;
            ob::State *poseParts[2];
            ob::RealVectorStateSpace::StateType plane;
            ob::SO2StateSpace::StateType heading;
            ob::RealVectorStateSpace::StateType speed;
            double planeValues[2];
            double speedValues[3];
        };

        /// A state of PushStateSpace: the robot's components as its subspaces allocate them, the
        /// objects' in one block.
        struct PushState : ob::CompoundStateSpace::StateType
        {
            ObjectStates *objects = nullptr;
        };
    }  // namespace

    ob::State *PushStateSpace::allocState() const
    {
        live_.fetch_add(1, std::memory_order_relaxed);
        auto *state = new PushState;
        state->components = new ob::State *[componentCount_];
        const unsigned first = robot_.subspaceCount();
        for (unsigned i = 0; i < first; ++i)
            state->components[i] = components_[i]->allocState();
        state->objects = new ObjectStates[objects_];
        for (std::size_t k = 0; k < objects_; ++k)
        {
            ObjectStates &o = state->objects[k];
            o.pose.components = o.poseParts;
            o.poseParts[0] = &o.plane;
            o.poseParts[1] = &o.heading;
            o.plane.values = o.planeValues;
            o.speed.values = o.speedValues;
            state->components[first + 2 * k] = &o.pose;
            state->components[first + 2 * k + 1] = &o.speed;
        }
        return state;
    }

    void PushStateSpace::freeState(ob::State *state) const
    {
        live_.fetch_sub(1, std::memory_order_relaxed);
        auto *s = static_cast<PushState *>(state);
        for (unsigned i = 0; i < robot_.subspaceCount(); ++i)
            components_[i]->freeState(s->components[i]);
        delete[] s->objects;
        delete[] s->components;
        delete s;
    }

    void PushStateSpace::copyState(ob::State *destination, const ob::State *source) const
    {
        auto *d = destination->as<StateType>();
        const auto *s = source->as<StateType>();
        const unsigned first = robot_.subspaceCount();
        for (unsigned i = 0; i < first; ++i)
            components_[i]->copyState(d->components[i], s->components[i]);
        for (unsigned i = first; i < componentCount_; i += 2)
        {
            const auto *from = s->components[i]->as<ob::SE2StateSpace::StateType>();
            auto *to = d->components[i]->as<ob::SE2StateSpace::StateType>();
            to->setXY(from->getX(), from->getY());
            to->setYaw(from->getYaw());
            const double *v = s->components[i + 1]->as<ob::RealVectorStateSpace::StateType>()->values;
            double *w = d->components[i + 1]->as<ob::RealVectorStateSpace::StateType>()->values;
            w[0] = v[0], w[1] = v[1], w[2] = v[2];
        }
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
