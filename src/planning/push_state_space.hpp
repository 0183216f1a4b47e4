#pragma once
// The OMPL state space of a pushing problem: the robot's part (its model's
// subspaces: a disc's or car's body poses and velocities, an arm's joint
// angles and speeds), then the movable objects' part, one subspace holding each
// object's SE(2) pose and 3-vector of linear and angular velocity in blocks that
// a state shares with the state it was copied from (ObjectsStateSpace: a tree's
// memory grows with what its propagations moved). The default projection (what
// KPIECE1, EST and PDST discretise) is the position of the robot's tool and
// how far the objects have moved from their start (with objects to place and
// no goal for the tool: where the tool is beside the next object to place, and
// how far the objects still must travel), with cell sizes set so that
// StateSpace::setup() cannot swap in a random projection.
#include <atomic>
#include <vector>

#include <ompl/base/StateSpace.h>

#include "knowledge/reasoner.hpp"
#include "planning/objects_state_space.hpp"
#include "planning/seeded_samplers.hpp"
#include "physics/world_state.hpp"
#include "robot/robot_model.hpp"
#include "scene/scene.hpp"
#include "world/rest_index.hpp"

namespace kpmp
{
    class PushStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        /// `reasoner` and `geometry` must outlive the space.
        PushStateSpace(const Scene &scene, const SceneGeometry &geometry, const Reasoner &reasoner);

        void read(const ompl::base::State *state, WorldState &out) const;
        /// The same, for a WorldState written by nothing else between reads: the objects' blocks
        /// `seen` says it holds already are not copied again (a propagation's start, whose
        /// untouched objects are the same blocks in every state of the tree).
        void read(const ompl::base::State *state, WorldState &out, ObjectsStateSpace::RowsSeen &seen) const;
        /// The same for the objects alone: the robot's bodies in `out` are left as they are (the
        /// propagator's end state, whose robot bodies the step's world writes every time), and
        /// `seen`'s lists are left empty (nothing asks that state which objects are off).
        void readObjects(const ompl::base::State *state, WorldState &out, ObjectsStateSpace::RowsSeen &seen) const;
        /// Writes the robot's part of `in`, and of the objects only `changed` (ascending): the
        /// others must hold `state`'s values already (a propagation's result, copied from its
        /// start, and the objects the step left as they were: StepExtras::changed).
        void write(const WorldState &in, ompl::base::State *state, const std::vector<std::size_t> &changed) const;
        void write(const WorldState &in, ompl::base::State *state) const;
        /// `w` as this space holds it (write, then read): an arm's state is its
        /// joints, so its bodies are where the joints put them.
        void settle(WorldState &w) const;
        /// Where the robot's tool is (what SyCLoP decomposes; the first two
        /// coordinates of the default projection).
        Vec2 toolPosition(const ompl::base::State *state) const;
        /// How far the movable objects' centres lie from where the scene puts
        /// them, summed, m (the default projection's third coordinate); with
        /// objects to place, how far their routes to their places are, summed. `offScene`, when
        /// given, is objectsOffScene's answer for `w` (read() lists it): the sum then looks at those
        /// objects only, and is the same double (the others add exactly 0).
        double objectDisplacement(const WorldState &w, const std::vector<std::size_t> *offScene = nullptr) const;
        std::size_t objectCount() const
        {
            return objects_;
        }
        /// Does the projection follow the next object to place (goal.place without a goal for the tool)?
        bool followsPlacing() const
        {
            return followsPlacing_;
        }
        /// The tool's position relative to the next object to place (Reasoner::nextToPlace; the
        /// last listed once all are in place); beyond that object's approach reach its distance is
        /// drawn in to reach (1 + ln(distance / reach)).
        Vec2 toolBesidePlacing(const WorldState &w) const;
        std::size_t objectsToPlace() const
        {
            return placed_.size();
        }
        /// Puts every movable object that is not one to place back where the scene puts it, at rest.
        void keepOthersAtStart(ompl::base::State *state) const;
        const RobotModel &robot() const
        {
            return robot_;
        }

        void registerProjections() override;

        /// The compound distance OMPL's CompoundStateSpace gives, bit for bit, with each object's
        /// pose and velocity read in place: RRT's, SST's and SyCLoP's nearest-neighbour queries
        /// call it for most tree states, and among twenty boxes OMPL's nested virtual calls (an
        /// SE2 space of two more per object) took half a search's time.
        double distance(const ompl::base::State *a, const ompl::base::State *b) const override;

        /// CompoundStateSpace's answer, the same for every state, with each object's pose and
        /// velocity tested in place against the bounds its subspaces hold (OMPL's nested virtual
        /// calls cost a thousand objects' states more than their propagation's physics).
        bool satisfiesBounds(const ompl::base::State *state) const override;

        /// Counted, so a solve can be bounded by the memory its tree holds.
        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;
        /// The robot's values copied, the objects' blocks shared.
        void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;
        /// What a CompoundStateSpace of the robot's subspaces and an SE2 and a velocity space an
        /// object gives, double for double.
        double getMaximumExtent() const override;
        double getMeasure() const override;
        /// An object's value straight from its block (for writing, as ObjectsStateSpace's).
        double *getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const override;
        /// The objects' part (null without objects).
        const ObjectsStateSpace *objectSpace() const
        {
            return objectSpace_.get();
        }
        std::size_t liveStates() const
        {
            return live_.load(std::memory_order_relaxed);
        }
        /// Blocks of objects alive in this space's states (ObjectsStateSpace::liveBlocks; 0 without objects).
        std::size_t liveBlocks() const
        {
            return objects_ == 0 ? 0 : objectSpace_->liveBlocks();
        }
        /// What `states` states hold that were made after `blocksBefore` blocks were alive: each
        /// state's own values and block pointers, and each block made since once, bytes
        /// (kpmp_metrics::tree_bytes; OMPL's allocation headers are not counted).
        std::size_t treeBytes(std::size_t states, std::size_t blocksBefore) const;

    private:
        enum class Read
        {
            Whole,       ///< the robot's bodies, the objects and seen's lists
            ObjectsOnly  ///< readObjects()
        };
        void read(const ompl::base::State *state, WorldState &out, ObjectsStateSpace::RowsSeen &seen,
                  Read what) const;
        void copyObject(const ompl::base::State *objects, std::size_t i, WorldState &out) const;
        void writeObject(const WorldState &in, std::size_t i, ompl::base::State *objects) const;

        const RobotModel &robot_;
        const RestIndex &rest_;
        std::size_t objects_;
        std::vector<Pose> startPoses_;  ///< every movable object's, as the scene puts it
        /// Is every start pose the rest index's pose for its object (the index is built where the
        /// start rests)? Then the displacement sum may add the objects off their scene poses alone.
        bool startsAtIndex_ = true;
        std::vector<std::size_t> placed_;  ///< the objects goal.place lists, in its order
        const Reasoner &reasoner_;
        bool followsPlacing_ = false;
        /// Per goal.place entry: how far from its object's centre the tool's place beside it is
        /// told apart (the object's radius and two region depths: its regions and the way round them).
        std::vector<double> approachReach_;
        /// The projection's cells: the tool's radius when it follows the object to place (what
        /// tells one side of a crate from the next at any room size), else a 24th of the room.
        double cellSize_;
        std::shared_ptr<ObjectsStateSpace> objectSpace_;
        double planeWeight_ = 1.0, turnWeight_ = 0.5;  ///< an object's SE2 space's own weights
        unsigned robotValues_ = 0;  ///< the robot's subspaces' values, before the objects' first
        mutable std::atomic<std::size_t> live_{0};
    };

    /// The random states RRT, SST and SyCLoP grow towards, with objects to place: the robot and
    /// the objects to place anywhere (as SeededStateSampler draws them), every other object
    /// where the scene puts it. Drawn anywhere, twenty boxes' poses outweighed the robot's and the
    /// crate's in the distance to the nearest tree state, and the tree grew from states near a
    /// random clutter, not from those near the target; the clutter is not the task.
    class PlaceTaskStateSampler : public SeededStateSampler
    {
    public:
        PlaceTaskStateSampler(const PushStateSpace *space, std::uint32_t seed)
          : SeededStateSampler(space, seed), push_(space)
        {
        }
        void sampleUniform(ompl::base::State *state) override
        {
            SeededStateSampler::sampleUniform(state);
            push_->keepOthersAtStart(state);
        }

    private:
        const PushStateSpace *push_;
    };

    /// The tool's position and, when there are objects, how far they have
    /// moved in all. A grid over the tool alone calls two states the same
    /// however the objects lie: a tree that pushed an object somewhere
    /// unhelpful then keeps expanding beside it, its cells looking explored.
    /// The third coordinate tells pushed worlds apart, in cells as wide as the
    /// tool's (a push of about one cell is a new place to grow from). With
    /// objects to place it is how far they still must travel, so the
    /// grid orders pushed worlds by their progress; and, without a goal for the
    /// tool, the first two are where the tool is beside the next object to place
    /// (PushStateSpace::toolBesidePlacing): over the whole room the tree spent
    /// its cells on the tool roaming among boxes far from the crate, the few
    /// cells beside the crate, where progress is made, a shrinking share of a
    /// growing room; and with a far tool drawn onto one ring, a tree among hundreds
    /// of boxes seldom got to the crate at all (docs/architecture.md, "Projection").
    class ToolAndPushProjection : public ompl::base::ProjectionEvaluator
    {
    public:
        ToolAndPushProjection(const PushStateSpace *space, double cellSize);
        unsigned int getDimension() const override
        {
            return space_->objectCount() > 0 ? 3 : 2;
        }
        void defaultCellSizes() override;
        void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override;

    private:
        const PushStateSpace *space_;
        double cellSize_;
    };
}  // namespace kpmp
