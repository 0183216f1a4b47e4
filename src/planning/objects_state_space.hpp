#pragma once
// The movable objects' part of a pushing problem's state, as one OMPL subspace whose states share
// what did not change. Each object has a pose (x, y, heading) and a velocity (vx, vy, w), the
// values an SE2 space and a 3-vector space would hold, in their order. They are kept in blocks of
// up to kBlock objects; a state holds a pointer to each block, and a copy of a state shares its
// blocks (counted references) instead of copying them. Writing an object's values through this
// space (write(), mutableObject()) copies its block first when another state shares it. So a
// tree's states cost the blocks their propagations changed: a step that pushes two boxes among a
// thousand adds two blocks, not a thousand objects' values.
//
// Every way OMPL writes into a state goes through this space's own methods (copyState,
// interpolate, enforceBounds, getValueAddressAtIndex, deserialize, its sampler), each of which
// copies a shared block before writing. Answers (distance, bounds, extent, measure, serialised
// values) are an SE2 and a 3-vector space's for every object, in the order those spaces would
// give them.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include <ompl/base/StateSpace.h>

#include "robot/robot_model.hpp"

namespace kpmp
{
    class ObjectsStateSpace : public ompl::base::StateSpace
    {
    public:
        /// Objects per block: small enough that a push copies little, large enough that a state's
        /// pointers cost little (a thousand objects: 63 pointers).
        static constexpr std::size_t kBlock = 16;
        static constexpr std::size_t kValues = 6;  ///< x, y, heading, vx, vy, w

        /// A block's header; its `objects` rows of kValues doubles follow it in the same allocation.
        struct Block
        {
            std::atomic<std::uint32_t> references;
            std::uint16_t objects;
            /// 1 once satisfiesBounds found every object of the block inside its bounds; every
            /// write (mutableObject) clears it. A block is written only while one state owns it,
            /// so a shared block's flag stays true to its values: a tree's untouched objects are
            /// checked once, not once a propagation.
            std::atomic<std::uint8_t> inBounds;
            /// 1: kept by the space until it goes (ObjectsStateSpace::share), its count no longer
            /// kept: shared by many states, it would cost an atomic count at each copy.
            std::atomic<std::uint8_t> kept;
            /// Unique to what the rows hold: a new block, and every write, takes the next of a
            /// process-wide count, so two blocks (or one block at two times) with one stamp hold
            /// the same values (RowsSeen).
            std::uint64_t stamp;
        };
        static_assert(sizeof(Block) % alignof(double) == 0, "a block's rows of doubles follow its header");
        static double *rows(Block *b)
        {
            return reinterpret_cast<double *>(b + 1);
        }
        static const double *rows(const Block *b)
        {
            return reinterpret_cast<const double *>(b + 1);
        }
        class StateType : public ompl::base::State
        {
        public:
            Block **blocks = nullptr;
        };

        /// `n` objects, object i's pose weighed `poseWeight[i]` and its velocity `velocityWeight` in
        /// distances, each with the bounds of `body`'s spaces (robot/robot_model.hpp).
        ObjectsStateSpace(std::size_t n, std::vector<double> poseWeight, double velocityWeight, const BodySpaces &body);
        ~ObjectsStateSpace() override;
        ObjectsStateSpace(const ObjectsStateSpace &) = delete;
        ObjectsStateSpace &operator=(const ObjectsStateSpace &) = delete;

        std::size_t objectCount() const
        {
            return n_;
        }
        /// The stamps of the blocks last copied into one WorldState (PushStateSpace::read): a
        /// block whose stamp is unchanged is not copied again.
        struct RowsSeen
        {
            std::size_t robotBodies = 0;
            std::vector<std::uint64_t> stamps;
            /// Per block, a bit for each of its objects that the scene's rest index does not hold
            /// (PushStateSpace::read: it reads the index's answer with the rows).
            std::vector<std::uint16_t> offRest;
            /// Those objects, ascending (objectsOffRest's answer for the WorldState read).
            std::vector<std::size_t> offRestList;
            /// As offRest, for the objects not at rest exactly at their scene poses
            /// (RestIndex::atScenePose): a superset.
            std::vector<std::uint16_t> offScene;
            /// Those objects, ascending (objectsOffScene's answer for the WorldState read).
            std::vector<std::size_t> offSceneList;
            /// Object i of the WorldState read has been written since: its block is copied again
            /// at the next read.
            void forget(std::size_t i)
            {
                if (i / kBlock < stamps.size())
                    stamps[i / kBlock] = 0;
            }
        };
        static_assert(kBlock <= 16, "RowsSeen::offRest holds a block's objects in 16 bits");
        std::size_t blockCount() const
        {
            return blocks();
        }
        static const Block *block(const ompl::base::State *state, std::size_t k)
        {
            return state->as<StateType>()->blocks[k];
        }

        /// Object i's six values, to read.
        const double *object(const ompl::base::State *state, std::size_t i) const
        {
            return rows(state->as<StateType>()->blocks[i / kBlock]) + (i % kBlock) * kValues;
        }
        /// Object i's six values, to write: its block is this state's own after the call. The pointer
        /// is for writing now: a copy of the state made later shares the block again, so a write
        /// through a pointer kept from before would change the copy too. A state is written from one
        /// thread at a time (as any OMPL state).
        double *mutableObject(ompl::base::State *state, std::size_t i) const;
        /// Writes object i's values where they differ from the state's (a block another state
        /// shares is copied only then).
        void write(ompl::base::State *state, std::size_t i, const double values[kValues]) const;

        double poseWeight(std::size_t i) const
        {
            return poseWeight_[i];
        }
        double velocityWeight() const
        {
            return velocityWeight_;
        }
        /// OMPL's SE2 space's weights of its plane and its heading.
        static constexpr double kPlaneWeight = 1.0, kTurnWeight = 0.5;
        /// An object's bounds: x, y, vx, vy, w.
        const double *low() const
        {
            return low_;
        }
        const double *high() const
        {
            return high_;
        }
        /// The spaces of one object (an SE2 and a 3-vector space), whose answers this space gives.
        const BodySpaces &body() const
        {
            return body_;
        }
        /// Blocks alive (shared ones once), and the bytes they and the states' pointers take.
        std::size_t liveBlocks() const
        {
            return liveBlocks_.load(std::memory_order_relaxed);
        }
        std::size_t blockBytes(std::size_t objects) const;
        /// Of those, the blocks the space keeps until it goes (share()), the zeros included.
        std::size_t keptBlocks() const
        {
            std::lock_guard<std::mutex> lock(keptMutex_);
            return kept_.size();
        }

        // ompl::base::StateSpace
        unsigned int getDimension() const override;
        double getMaximumExtent() const override;
        double getMeasure() const override;
        void enforceBounds(ompl::base::State *state) const override;
        bool satisfiesBounds(const ompl::base::State *state) const override;
        void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;
        unsigned int getSerializationLength() const override;
        void serialize(void *serialization, const ompl::base::State *state) const override;
        void deserialize(ompl::base::State *state, const void *serialization) const override;
        double distance(const ompl::base::State *a, const ompl::base::State *b) const override;
        bool equalStates(const ompl::base::State *a, const ompl::base::State *b) const override;
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;
        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;
        /// For writing (mutableObject): OMPL's readers through it (copyToReals, ScopedState's
        /// reals()) copy a shared block too, which costs memory but changes no value.
        double *getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const override;
        /// As OMPL's CompoundStateSpace of an SE2 and a velocity space an object would: the largest
        /// of the objects' spaces' counts, each with its own longest valid segment.
        unsigned int validSegmentCount(const ompl::base::State *a, const ompl::base::State *b) const override;
        void setLongestValidSegmentFraction(double segmentFraction) override;
        void setup() override;
        void printState(const ompl::base::State *state, std::ostream &out) const override;
        void printSettings(std::ostream &out) const override;

    private:
        Block *newBlock(std::size_t objects) const;
        /// One state more holds `b`. A block shared by kKeptFrom states is kept by the space from
        /// then on: the start's blocks are shared by nearly every state of a tree, and counting
        /// them took two atomic operations a block at every copy (among a thousand objects, 63
        /// blocks: about a quarter of a propagation's own work). Kept blocks are freed with the space.
        void share(Block *b) const;
        void release(Block *b) const;
        /// Ends what newBlock() began (the caller counts it out of liveBlocks_ where it counts).
        static void freeBlock(Block *b);
        void keep(Block *b) const;
        /// Sharers at which a block is kept: far above the threads that may let a block go while
        /// it is being kept (a count a few short of them stays above 0).
        static constexpr std::uint32_t kKeptFrom = 64;
        std::size_t blocks() const
        {
            return (n_ + kBlock - 1) / kBlock;
        }

        /// Object i's values as OMPL's own states (what the rare operations are delegated to, so
        /// that their answers are OMPL's).
        struct View;
        void toView(const ompl::base::State *state, std::size_t i, View &v) const;
        void fromView(ompl::base::State *state, std::size_t i, const View &v) const;

        std::size_t n_;
        BodySpaces body_;
        std::vector<double> poseWeight_;
        double velocityWeight_;
        double low_[5], high_[5];
        mutable std::atomic<std::size_t> liveBlocks_{0};
        /// Blocks of zeros that every new state shares (this space holds a reference to each, so a
        /// state's write copies them first): a new state costs its pointers, not a block each.
        Block *zeros_ = nullptr, *lastZeros_ = nullptr;  ///< kBlock objects; the last block's count
        mutable std::mutex keptMutex_;
        mutable std::vector<Block *> kept_;  ///< the blocks kept (the zeros too), freed with the space
    };
}  // namespace kpmp
