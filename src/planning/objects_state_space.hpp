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

        struct Block
        {
            std::atomic<std::uint32_t> references;
            std::uint32_t objects;
            double values[1][kValues];  ///< `objects` rows (the block is allocated to fit them)
        };
        class StateType : public ompl::base::State
        {
        public:
            Block **blocks = nullptr;
        };

        /// `n` objects, object i's pose weighed `poseWeight[i]` and its velocity `velocityWeight` in
        /// distances, each with the bounds of `body`'s spaces (robot/robot_model.hpp).
        ObjectsStateSpace(std::size_t n, std::vector<double> poseWeight, double velocityWeight, const BodySpaces &body);

        std::size_t objectCount() const
        {
            return n_;
        }
        /// Object i's six values, to read.
        const double *object(const ompl::base::State *state, std::size_t i) const
        {
            const Block *b = state->as<StateType>()->blocks[i / kBlock];
            return b->values[i % kBlock];
        }
        /// Object i's six values, to write: its block is this state's own after the call.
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
        double *getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const override;
        void printState(const ompl::base::State *state, std::ostream &out) const override;
        void printSettings(std::ostream &out) const override;

    private:
        Block *newBlock(std::size_t objects) const;
        void release(Block *b) const;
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
    };
}  // namespace kpmp
