#include "planning/push_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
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
      : robot_(geometry.robot()), rest_(geometry.rest()), objects_(scene.movable.size()), reasoner_(reasoner)
    {
        for (const MovableObject &m : scene.movable)
        {
            startsAtIndex_ = startsAtIndex_ && std::memcmp(&m.pose, &rest_.at(startPoses_.size()), sizeof(Pose)) == 0;
            startPoses_.push_back(m.pose);
        }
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
        for (unsigned i = 0; i < robot_.subspaceCount(); ++i)
            robotValues_ += components_[i]->getDimension();
        if (objects_ > 0)
        {
            std::vector<double> poseWeight;
            for (std::size_t i = 0; i < objects_; ++i)
            {
                const bool toPlace = std::find(placed_.begin(), placed_.end(), i) != placed_.end();
                poseWeight.push_back(toPlace ? kPlacedPoseWeight : kObjectPoseWeight);
            }
            objectSpace_ = std::make_shared<ObjectsStateSpace>(objects_, std::move(poseWeight), kObjectVelocityWeight,
                                                               bodySpaces(scene));
            addSubspace(objectSpace_, 1.0);
            const auto &se2 = *objectSpace_->body().pose->as<ob::CompoundStateSpace>();
            planeWeight_ = se2.getSubspaceWeight(0);
            turnWeight_ = se2.getSubspaceWeight(1);
        }
        lock();
    }

    bool PushStateSpace::satisfiesBounds(const ob::State *state) const
    {
        const auto *cs = state->as<StateType>();
        const unsigned first = robot_.subspaceCount();
        for (unsigned i = 0; i < first; ++i)
            if (!components_[i]->satisfiesBounds(cs->components[i]))
                return false;
        return objects_ == 0 || objectSpace_->satisfiesBounds(cs->components[first]);
    }

    double PushStateSpace::distance(const ob::State *a, const ob::State *b) const
    {
        const auto *ca = a->as<StateType>(), *cb = b->as<StateType>();
        const unsigned first = robot_.subspaceCount();
        double d = 0.0;
        for (unsigned i = 0; i < first; ++i)
            d += weights_[i] * components_[i]->distance(ca->components[i], cb->components[i]);
        // Each object: an SE2 space (its plane and heading weighed as OMPL builds it), then its
        // velocity; the sums in the order of a CompoundStateSpace of those two spaces an object,
        // so the value is the same double.
        if (objects_ == 0)
            return d;
        const ob::State *oa = ca->components[first], *ob = cb->components[first];
        const double velocityWeight = objectSpace_->velocityWeight();
        for (std::size_t i = 0; i < objects_; ++i)
        {
            const double *pa = objectSpace_->object(oa, i), *pb = objectSpace_->object(ob, i);
            const double dx = pa[0] - pb[0], dy = pa[1] - pb[1];
            const double turn = std::fabs(pa[2] - pb[2]);
            double se2 = 0.0;
            se2 += planeWeight_ * std::sqrt(0.0 + dx * dx + dy * dy);
            se2 += turnWeight_ * (turn > M_PI ? 2.0 * M_PI - turn : turn);
            double v2 = 0.0;
            for (int k = 3; k < 6; ++k)
                v2 += (pa[k] - pb[k]) * (pa[k] - pb[k]);
            d += objectSpace_->poseWeight(i) * se2;
            d += velocityWeight * std::sqrt(v2);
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
        if (objects_ == 0)
            return;
        const ob::State *objects = cs->components[robot_.subspaceCount()];
        for (std::size_t i = 0; i < objects_; ++i)
            copyObject(objects, i, out);
    }

    void PushStateSpace::copyObject(const ob::State *objects, std::size_t i, WorldState &out) const
    {
        const double *o = objectSpace_->object(objects, i);
        BodyState &b = out.object(i);
        b.pose = {o[0], o[1], o[2]};
        b.vx = o[3], b.vy = o[4], b.w = o[5];
    }

    void PushStateSpace::read(const ob::State *state, WorldState &out, ObjectsStateSpace::RowsSeen &seen) const
    {
        read(state, out, seen, Read::Whole);
    }

    void PushStateSpace::readObjects(const ob::State *state, WorldState &out, ObjectsStateSpace::RowsSeen &seen) const
    {
        read(state, out, seen, Read::ObjectsOnly);
    }

    void PushStateSpace::read(const ob::State *state, WorldState &out, ObjectsStateSpace::RowsSeen &seen,
                              Read what) const
    {
        const auto *cs = state->as<StateType>();
        const std::size_t blocks = objects_ == 0 ? 0 : objectSpace_->blockCount();
        if (seen.robotBodies != robot_.bodyCount() || out.bodies.size() != robot_.bodyCount() + objects_ ||
            seen.stamps.size() != blocks)
        {
            // Another problem's layout (or the first read): nothing is known to be there.
            seen.robotBodies = robot_.bodyCount();
            seen.stamps.assign(blocks, 0);  // 0: no block's stamp
            seen.offRest.assign(blocks, 0);
            seen.offScene.assign(blocks, 0);
        }
        out.robotBodies = robot_.bodyCount();
        out.tool = robot_.toolBody();
        out.bodies.resize(out.robotBodies + objects_);
        const bool whole = what == Read::Whole;
        if (whole)
            robot_.read(cs, out);
        seen.offRestList.clear();
        seen.offSceneList.clear();
        if (objects_ == 0)
            return;
        const ob::State *objects = cs->components[robot_.subspaceCount()];
        for (std::size_t k = 0; k < blocks; ++k)
        {
            const ObjectsStateSpace::Block *b = ObjectsStateSpace::block(objects, k);
            const std::size_t first = k * ObjectsStateSpace::kBlock;
            if (seen.stamps[k] != b->stamp)
            {
                std::uint16_t off = 0, offScene = 0;
                for (std::size_t j = 0; j < b->objects; ++j)
                {
                    copyObject(objects, first + j, out);
                    const BodyState &o = out.object(first + j);
                    if (!rest_.holds(first + j, o))
                        off = static_cast<std::uint16_t>(off | (1u << j));
                    if (!rest_.atScenePose(first + j, o))
                        offScene = static_cast<std::uint16_t>(offScene | (1u << j));
                }
                seen.stamps[k] = b->stamp;
                seen.offRest[k] = off;
                seen.offScene[k] = offScene;
            }
            if (!whole)
                continue;
            for (std::uint16_t off = seen.offRest[k]; off != 0; off = static_cast<std::uint16_t>(off & (off - 1)))
                seen.offRestList.push_back(first + static_cast<std::size_t>(__builtin_ctz(off)));
            for (std::uint16_t off = seen.offScene[k]; off != 0; off = static_cast<std::uint16_t>(off & (off - 1)))
                seen.offSceneList.push_back(first + static_cast<std::size_t>(__builtin_ctz(off)));
        }
    }

    void PushStateSpace::write(const WorldState &in, ob::State *state) const
    {
        auto *cs = state->as<StateType>();
        robot_.write(in, cs);
        if (objects_ == 0)
            return;
        ob::State *objects = cs->components[robot_.subspaceCount()];
        for (std::size_t i = 0; i < objects_; ++i)
            writeObject(in, i, objects);
    }

    void PushStateSpace::writeObject(const WorldState &in, std::size_t i, ob::State *objects) const
    {
        const BodyState &b = in.object(i);
        const double values[ObjectsStateSpace::kValues] = {b.pose.x, b.pose.y, b.pose.theta, b.vx, b.vy, b.w};
        objectSpace_->write(objects, i, values);
    }

    void PushStateSpace::write(const WorldState &in, ob::State *state, const std::vector<std::size_t> &changed) const
    {
        auto *cs = state->as<StateType>();
        robot_.write(in, cs);
        if (objects_ == 0)
            return;
        ob::State *objects = cs->components[robot_.subspaceCount()];
        for (std::size_t i : changed)
            writeObject(in, i, objects);
    }

    std::size_t PushStateSpace::treeBytes(std::size_t states, std::size_t blocksBefore) const
    {
        const std::size_t own =
            robotValues_ * sizeof(double) + (objects_ == 0 ? 0 : objectSpace_->blockCount() * sizeof(void *));
        const std::size_t blocks = liveBlocks() > blocksBefore ? liveBlocks() - blocksBefore : 0;
        return states * own + (objects_ == 0 ? 0 : blocks * objectSpace_->blockBytes(ObjectsStateSpace::kBlock));
    }

    void PushStateSpace::settle(WorldState &w) const
    {
        // Only the robot's part can change in the round trip (an arm's bodies follow its joints);
        // the objects' values are held as they are written.
        struct RobotPart  // the robot's subspaces' states, freed whatever happens
        {
            const PushStateSpace &space;
            std::vector<ob::State *> parts;
            ob::CompoundState state;
            explicit RobotPart(const PushStateSpace &s) : space(s)
            {
                for (unsigned i = 0; i < s.robot_.subspaceCount(); ++i)
                    parts.push_back(s.components_[i]->allocState());
                state.components = parts.data();
            }
            ~RobotPart()
            {
                for (std::size_t i = 0; i < parts.size(); ++i)
                    space.components_[i]->freeState(parts[i]);
                state.components = nullptr;
            }
        } part(*this);
        robot_.write(w, &part.state);
        robot_.read(&part.state, w);
    }

    Vec2 PushStateSpace::toolPosition(const ob::State *state) const
    {
        thread_local WorldState scratch;  // written by this read alone: it keeps the objects it holds
        thread_local ObjectsStateSpace::RowsSeen scratchRows;
        read(state, scratch, scratchRows);
        return {scratch.robot().pose.x, scratch.robot().pose.y};
    }

    ob::State *PushStateSpace::allocState() const
    {
        ob::State *state = ob::CompoundStateSpace::allocState();
        live_.fetch_add(1, std::memory_order_relaxed);
        return state;
    }

    void PushStateSpace::freeState(ob::State *state) const
    {
        live_.fetch_sub(1, std::memory_order_relaxed);
        ob::CompoundStateSpace::freeState(state);
    }

    void PushStateSpace::copyState(ob::State *destination, const ob::State *source) const
    {
        // The robot's values copied, the objects' blocks shared (ObjectsStateSpace). The propagator
        // copies a state onto itself when OMPL propagates a state in place.
        if (destination == source)
            return;
        auto *d = destination->as<StateType>();
        const auto *s = source->as<StateType>();
        for (unsigned i = 0; i < componentCount_; ++i)
            components_[i]->copyState(d->components[i], s->components[i]);
    }

    double PushStateSpace::getMaximumExtent() const
    {
        // CompoundStateSpace's sum over the robot's subspaces, then each object's two (an SE2 and a
        // velocity space, weighed), in that order: the double a space of those subspaces gives.
        const double eps = std::numeric_limits<double>::epsilon();
        double e = 0.0;
        for (unsigned i = 0; i < robot_.subspaceCount(); ++i)
            if (weights_[i] >= eps)
                e += weights_[i] * components_[i]->getMaximumExtent();
        for (std::size_t i = 0; i < objects_; ++i)
        {
            if (objectSpace_->poseWeight(i) >= eps)
                e += objectSpace_->poseWeight(i) * objectSpace_->body().pose->getMaximumExtent();
            if (objectSpace_->velocityWeight() >= eps)
                e += objectSpace_->velocityWeight() * objectSpace_->body().velocity->getMaximumExtent();
        }
        return e;
    }

    double PushStateSpace::getMeasure() const
    {
        const double eps = std::numeric_limits<double>::epsilon();
        double m = 1.0;
        for (unsigned i = 0; i < robot_.subspaceCount(); ++i)
            if (weights_[i] >= eps)
                m *= weights_[i] * components_[i]->getMeasure();
        for (std::size_t i = 0; i < objects_; ++i)
        {
            if (objectSpace_->poseWeight(i) >= eps)
                m *= objectSpace_->poseWeight(i) * objectSpace_->body().pose->getMeasure();
            if (objectSpace_->velocityWeight() >= eps)
                m *= objectSpace_->velocityWeight() * objectSpace_->body().velocity->getMeasure();
        }
        return m;
    }

    double *PushStateSpace::getValueAddressAtIndex(ob::State *state, unsigned int index) const
    {
        // Straight to an object's value: CompoundStateSpace's walk asks the objects' space for every
        // index before it, and each answer is for writing (it copies the object's block).
        if (index < robotValues_ || objects_ == 0)
            return ob::CompoundStateSpace::getValueAddressAtIndex(state, index);
        return objectSpace_->getValueAddressAtIndex(state->as<StateType>()->components[robot_.subspaceCount()],
                                                    index - robotValues_);
    }

    double PushStateSpace::objectDisplacement(const WorldState &w, const std::vector<std::size_t> *offScene) const
    {
        if (!placed_.empty())
        {
            // Objects to place: how far they still must travel to their places.
            const Routes &routes = reasoner_.routes();
            double left = 0.0;
            for (std::size_t k = 0; k < placed_.size(); ++k)
                left += routes.distance(k, {w.object(placed_[k]).pose.x, w.object(placed_[k]).pose.y});
            return left;
        }
        double moved = 0.0;
        const auto add = [&](std::size_t i) {
            moved += std::hypot(w.object(i).pose.x - startPoses_[i].x, w.object(i).pose.y - startPoses_[i].y);
        };
        if (!offScene || !startsAtIndex_)
        {
            for (std::size_t i = 0; i < objects_; ++i)
                add(i);
            return moved;
        }
        // In index order, as the sum over every object: an object at its scene pose (its start) adds
        // +0 and leaves the sum as it was, so the answer is that sum's, bit for bit (it fixes
        // KPIECE1's cells).
        for (std::size_t i : *offScene)
            add(i);
        return moved;
    }

    Vec2 PushStateSpace::toolBesidePlacing(const WorldState &w) const
    {
        const int next = reasoner_.nextToPlace(w);
        const std::size_t k = next >= 0 ? reasoner_.placeOf(next) : placed_.size() - 1;
        const Pose &o = w.object(placed_[k]).pose, &tool = w.robot().pose;
        Vec2 v{tool.x - o.x, tool.y - o.y};
        // Farther out the distance is drawn in to its logarithm: the cells beside the object stay
        // the tool's radius across, while a tool far off is told apart by how many times farther it
        // stands (a ring per factor of about 1 + cell / reach), so a tree that gets nearer
        // finds new cells, and a large room does not outnumber the object's side.
        const double d = length(v), reach = approachReach_[k];
        if (d > reach)
            v = (reach * (1.0 + std::log(d / reach)) / d) * v;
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
        thread_local WorldState w;  // written by this read alone: it keeps the objects it holds
        thread_local ObjectsStateSpace::RowsSeen wRows;
        space_->read(state, w, wRows);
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
            projection(2) = space_->objectDisplacement(w, &wRows.offSceneList);
    }
}  // namespace kpmp
