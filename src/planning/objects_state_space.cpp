#include "planning/objects_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <ostream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;

namespace kpmp
{
    /// One object as OMPL's states hold it: an SE2 state (a plane and a heading) and a velocity.
    struct ObjectsStateSpace::View
    {
        ob::SE2StateSpace::StateType pose;
        ob::State *poseParts[2];
        ob::RealVectorStateSpace::StateType plane;
        ob::SO2StateSpace::StateType heading;
        ob::RealVectorStateSpace::StateType speed;
        double planeValues[2];
        double speedValues[3];
        View()
        {
            pose.components = poseParts;
            poseParts[0] = &plane;
            poseParts[1] = &heading;
            plane.values = planeValues;
            speed.values = speedValues;
        }
    };

    namespace
    {
        std::uint64_t nextStamp()
        {
            static std::atomic<std::uint64_t> count{0};
            return count.fetch_add(1, std::memory_order_relaxed) + 1;
        }
        /// Uniform values within each object's bounds, drawn as OMPL's SE2 and 3-vector samplers
        /// would (for a space used alone; kpmp's planners draw through SeededStateSampler).
        class ObjectsSampler : public ob::StateSampler
        {
        public:
            explicit ObjectsSampler(const ObjectsStateSpace *space) : ob::StateSampler(space), objects_(space)
            {
            }
            void sampleUniform(ob::State *state) override
            {
                for (std::size_t i = 0; i < objects_->objectCount(); ++i)
                {
                    double *v = objects_->mutableObject(state, i);
                    v[0] = rng_.uniformReal(objects_->low()[0], objects_->high()[0]);
                    v[1] = rng_.uniformReal(objects_->low()[1], objects_->high()[1]);
                    v[2] = rng_.uniformReal(-M_PI, M_PI);
                    for (int k = 0; k < 3; ++k)
                        v[3 + k] = rng_.uniformReal(objects_->low()[2 + k], objects_->high()[2 + k]);
                }
            }
            void sampleUniformNear(ob::State *state, const ob::State *near, double distance) override
            {
                objects_->copyState(state, near);
                for (std::size_t i = 0; i < objects_->objectCount(); ++i)
                {
                    double *v = objects_->mutableObject(state, i);
                    for (std::size_t k = 0; k < ObjectsStateSpace::kValues; ++k)
                        v[k] = rng_.uniformReal(v[k] - distance, v[k] + distance);
                }
                objects_->enforceBounds(state);
            }
            void sampleGaussian(ob::State *state, const ob::State *mean, double stdDev) override
            {
                objects_->copyState(state, mean);
                for (std::size_t i = 0; i < objects_->objectCount(); ++i)
                {
                    double *v = objects_->mutableObject(state, i);
                    for (std::size_t k = 0; k < ObjectsStateSpace::kValues; ++k)
                        v[k] = rng_.gaussian(v[k], stdDev);
                }
                objects_->enforceBounds(state);
            }

        private:
            const ObjectsStateSpace *objects_;
        };
    }  // namespace

    ObjectsStateSpace::ObjectsStateSpace(std::size_t n, std::vector<double> poseWeight, double velocityWeight,
                                         const BodySpaces &body)
      : n_(n), body_(body), poseWeight_(std::move(poseWeight)), velocityWeight_(velocityWeight)
    {
        setName("Objects" + getName());
        const ob::RealVectorBounds &plane = body_.pose->as<ob::SE2StateSpace>()->getBounds();
        const ob::RealVectorBounds &speed = body_.velocity->as<ob::RealVectorStateSpace>()->getBounds();
        for (int k = 0; k < 2; ++k)
            low_[k] = plane.low[k], high_[k] = plane.high[k];
        for (int k = 0; k < 3; ++k)
            low_[2 + k] = speed.low[k], high_[2 + k] = speed.high[k];
        const auto zeros = [this](std::size_t objects) {
            Block *b = newBlock(objects);
            std::memset(rows(b), 0, objects * kValues * sizeof(double));
            keep(b);
            return b;
        };
        if (n_ >= kBlock)
            zeros_ = zeros(kBlock);
        if (n_ % kBlock != 0)
            lastZeros_ = zeros(n_ % kBlock);
    }

    ObjectsStateSpace::~ObjectsStateSpace()
    {
        for (Block *b : kept_)
            freeBlock(b);
    }

    ObjectsStateSpace::Block *ObjectsStateSpace::newBlock(std::size_t objects) const
    {
        const std::size_t bytes = blockBytes(objects);
        void *memory = std::malloc(bytes);
        if (!memory)
            throw std::bad_alloc();
        auto *b = static_cast<Block *>(memory);
        new (&b->references) std::atomic<std::uint32_t>(1);
        b->objects = static_cast<std::uint16_t>(objects);
        new (&b->inBounds) std::atomic<std::uint8_t>(0);
        new (&b->kept) std::atomic<std::uint8_t>(0);
        b->stamp = nextStamp();
        liveBlocks_.fetch_add(1, std::memory_order_relaxed);
        return b;
    }

    std::size_t ObjectsStateSpace::blockBytes(std::size_t objects) const
    {
        return sizeof(Block) + objects * kValues * sizeof(double);
    }

    void ObjectsStateSpace::keep(Block *b) const
    {
        std::uint8_t no = 0;
        if (!b->kept.compare_exchange_strong(no, 1, std::memory_order_acq_rel))
            return;  // kept already (another thread got there first)
        std::lock_guard<std::mutex> lock(keptMutex_);
        kept_.push_back(b);
    }

    void ObjectsStateSpace::share(Block *b) const
    {
        if (b->kept.load(std::memory_order_acquire))
            return;
        if (b->references.fetch_add(1, std::memory_order_relaxed) + 1 >= kKeptFrom)
            keep(b);
    }

    void ObjectsStateSpace::release(Block *b) const
    {
        if (b->kept.load(std::memory_order_acquire))
            return;  // the space frees it
        // The last state to let go frees it; the others only count down.
        if (b->references.fetch_sub(1, std::memory_order_acq_rel) == 1)
        {
            freeBlock(b);
            liveBlocks_.fetch_sub(1, std::memory_order_relaxed);
        }
    }

    void ObjectsStateSpace::freeBlock(Block *b)
    {
        b->references.~atomic();
        b->inBounds.~atomic();
        b->kept.~atomic();
        std::free(b);
    }

    double *ObjectsStateSpace::mutableObject(ob::State *state, std::size_t i) const
    {
        Block *&b = state->as<StateType>()->blocks[i / kBlock];
        if (b->kept.load(std::memory_order_acquire) || b->references.load(std::memory_order_acquire) != 1)
        {
            // Shared with another state: this state gets a copy of its own to write into.
            Block *own = newBlock(b->objects);
            std::memcpy(rows(own), rows(b), b->objects * kValues * sizeof(double));
            release(b);
            b = own;
        }
        b->inBounds.store(0, std::memory_order_relaxed);  // about to change: checked again when asked
        b->stamp = nextStamp();
        return rows(b) + (i % kBlock) * kValues;
    }

    void ObjectsStateSpace::write(ob::State *state, std::size_t i, const double values[kValues]) const
    {
        // Compared bit for bit (a -0.0 is written over a 0.0): unchanged values keep the block shared.
        if (std::memcmp(object(state, i), values, kValues * sizeof(double)) != 0)
            std::memcpy(mutableObject(state, i), values, kValues * sizeof(double));
    }

    void ObjectsStateSpace::toView(const ob::State *state, std::size_t i, View &v) const
    {
        const double *o = object(state, i);
        v.pose.setXY(o[0], o[1]);
        v.pose.setYaw(o[2]);
        v.speedValues[0] = o[3], v.speedValues[1] = o[4], v.speedValues[2] = o[5];
    }

    void ObjectsStateSpace::fromView(ob::State *state, std::size_t i, const View &v) const
    {
        const double values[kValues] = {v.pose.getX(), v.pose.getY(), v.pose.getYaw(),
                                        v.speedValues[0], v.speedValues[1], v.speedValues[2]};
        write(state, i, values);
    }

    unsigned int ObjectsStateSpace::getDimension() const
    {
        return static_cast<unsigned int>(n_ * (body_.pose->getDimension() + body_.velocity->getDimension()));
    }

    double ObjectsStateSpace::getMaximumExtent() const
    {
        double e = 0.0;
        for (std::size_t i = 0; i < n_; ++i)
        {
            e += poseWeight_[i] * body_.pose->getMaximumExtent();
            e += velocityWeight_ * body_.velocity->getMaximumExtent();
        }
        return e;
    }

    double ObjectsStateSpace::getMeasure() const
    {
        double m = 1.0;
        for (std::size_t i = 0; i < n_; ++i)
        {
            m *= poseWeight_[i] * body_.pose->getMeasure();
            m *= velocityWeight_ * body_.velocity->getMeasure();
        }
        return m;
    }

    void ObjectsStateSpace::enforceBounds(ob::State *state) const
    {
        View v;
        for (std::size_t i = 0; i < n_; ++i)
        {
            toView(state, i, v);
            body_.pose->enforceBounds(&v.pose);
            body_.velocity->enforceBounds(&v.speed);
            fromView(state, i, v);
        }
    }

    bool ObjectsStateSpace::satisfiesBounds(const ob::State *state) const
    {
        // OMPL asks this of every propagation's end: a block found in bounds once (and not
        // written since) is not asked again, so the cost follows the blocks a step changed.
        // OMPL's own tests, object by object: a real value within its bounds less a double's
        // epsilon either way, a heading in [-pi, pi) (SO2StateSpace); the tests of
        // test_state_space.cpp hold them to OMPL's answers.
        const double eps = std::numeric_limits<double>::epsilon();
        const auto within = [&](double v, int k) { return !(v - eps > high_[k] || v + eps < low_[k]); };
        Block *const *blocks = state->as<StateType>()->blocks;
        for (std::size_t k = 0; k < this->blocks(); ++k)
        {
            Block *b = blocks[k];
            if (b->inBounds.load(std::memory_order_relaxed) != 0)
                continue;
            for (std::size_t i = 0; i < b->objects; ++i)
            {
                const double *o = rows(b) + i * kValues;
                const double yaw = o[2];
                if (!within(o[0], 0) || !within(o[1], 1) || !(yaw < M_PI && yaw >= -M_PI) || !within(o[3], 2) ||
                    !within(o[4], 3) || !within(o[5], 4))
                    return false;
            }
            b->inBounds.store(1, std::memory_order_relaxed);
        }
        return true;
    }

    void ObjectsStateSpace::copyState(ob::State *destination, const ob::State *source) const
    {
        if (destination == source)
            return;
        Block **to = destination->as<StateType>()->blocks;
        Block *const *from = source->as<StateType>()->blocks;
        for (std::size_t k = 0; k < blocks(); ++k)
        {
            if (to[k] == from[k])
                continue;
            share(from[k]);
            release(to[k]);
            to[k] = from[k];
        }
    }

    unsigned int ObjectsStateSpace::getSerializationLength() const
    {
        return static_cast<unsigned int>(n_ * kValues * sizeof(double));
    }

    void ObjectsStateSpace::serialize(void *serialization, const ob::State *state) const
    {
        // As an SE2 space (x, y, then the heading) and a 3-vector space would, object by object.
        auto *out = static_cast<char *>(serialization);
        for (std::size_t i = 0; i < n_; ++i)
            std::memcpy(out + i * kValues * sizeof(double), object(state, i), kValues * sizeof(double));
    }

    void ObjectsStateSpace::deserialize(ob::State *state, const void *serialization) const
    {
        const auto *in = static_cast<const char *>(serialization);
        for (std::size_t i = 0; i < n_; ++i)
        {
            double values[kValues];
            std::memcpy(values, in + i * kValues * sizeof(double), sizeof values);
            write(state, i, values);
        }
    }

    double ObjectsStateSpace::distance(const ob::State *a, const ob::State *b) const
    {
        View va, vb;
        double d = 0.0;
        for (std::size_t i = 0; i < n_; ++i)
        {
            toView(a, i, va);
            toView(b, i, vb);
            d += poseWeight_[i] * body_.pose->distance(&va.pose, &vb.pose);
            d += velocityWeight_ * body_.velocity->distance(&va.speed, &vb.speed);
        }
        return d;
    }

    bool ObjectsStateSpace::equalStates(const ob::State *a, const ob::State *b) const
    {
        View va, vb;
        for (std::size_t i = 0; i < n_; ++i)
        {
            toView(a, i, va);
            toView(b, i, vb);
            if (!body_.pose->equalStates(&va.pose, &vb.pose) || !body_.velocity->equalStates(&va.speed, &vb.speed))
                return false;
        }
        return true;
    }

    void ObjectsStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const
    {
        View va, vb, vs;
        for (std::size_t i = 0; i < n_; ++i)
        {
            toView(from, i, va);
            toView(to, i, vb);
            body_.pose->interpolate(&va.pose, &vb.pose, t, &vs.pose);
            body_.velocity->interpolate(&va.speed, &vb.speed, t, &vs.speed);
            fromView(state, i, vs);
        }
    }

    ob::StateSamplerPtr ObjectsStateSpace::allocDefaultStateSampler() const
    {
        return std::make_shared<ObjectsSampler>(this);
    }

    ob::State *ObjectsStateSpace::allocState() const
    {
        // Every block starts as the space's shared zeros: most states are copied into next
        // (copyState), which would let a block of their own go again at once.
        auto state = std::make_unique<StateType>();
        auto blocks = std::make_unique<Block *[]>(this->blocks());
        for (std::size_t k = 0; k < this->blocks(); ++k)
        {
            Block *zeros = n_ - k * kBlock >= kBlock ? zeros_ : lastZeros_;
            blocks[k] = zeros;  // kept: no count
        }
        state->blocks = blocks.release();
        return state.release();
    }

    void ObjectsStateSpace::freeState(ob::State *state) const
    {
        auto *s = state->as<StateType>();
        for (std::size_t k = 0; k < blocks(); ++k)
            release(s->blocks[k]);
        delete[] s->blocks;
        delete s;
    }

    double *ObjectsStateSpace::getValueAddressAtIndex(ob::State *state, unsigned int index) const
    {
        // The address may be written through: the block is made this state's own first.
        if (index >= n_ * kValues)
            return nullptr;
        return mutableObject(state, index / kValues) + index % kValues;
    }

    unsigned int ObjectsStateSpace::validSegmentCount(const ob::State *a, const ob::State *b) const
    {
        View va, vb;
        unsigned int count = 0;
        for (std::size_t i = 0; i < n_; ++i)
        {
            toView(a, i, va);
            toView(b, i, vb);
            count = std::max({count, body_.pose->validSegmentCount(&va.pose, &vb.pose),
                              body_.velocity->validSegmentCount(&va.speed, &vb.speed)});
        }
        return count;
    }

    void ObjectsStateSpace::setLongestValidSegmentFraction(double segmentFraction)
    {
        ob::StateSpace::setLongestValidSegmentFraction(segmentFraction);
        body_.pose->setLongestValidSegmentFraction(segmentFraction);
        body_.velocity->setLongestValidSegmentFraction(segmentFraction);
    }

    void ObjectsStateSpace::setup()
    {
        body_.pose->setup();
        body_.velocity->setup();
        ob::StateSpace::setup();
    }

    void ObjectsStateSpace::printState(const ob::State *state, std::ostream &out) const
    {
        out << "Objects [";
        for (std::size_t i = 0; i < n_; ++i)
        {
            const double *o = object(state, i);
            out << (i ? "; " : "") << o[0] << ' ' << o[1] << ' ' << o[2] << ' ' << o[3] << ' ' << o[4] << ' ' << o[5];
        }
        out << ']' << std::endl;
    }

    void ObjectsStateSpace::printSettings(std::ostream &out) const
    {
        out << "Objects state space '" << getName() << "': " << n_ << " objects, in blocks of " << kBlock << std::endl;
    }
}  // namespace kpmp
