#include "planning/seeded_samplers.hpp"

#include "core/random.hpp"

namespace kpmp
{
    std::recursive_mutex &rngConstructionMutex()
    {
        static std::recursive_mutex m;
        return m;
    }

    std::uint32_t SeedSequence::next()
    {
        // splitmix-style mixing: nearby seeds and counters give unrelated streams.
        const auto s = static_cast<std::uint32_t>(splitmix64((static_cast<std::uint64_t>(seed_) << 32) + counter_.fetch_add(1)));
        return s == 0 ? 1u : s;
    }
}  // namespace kpmp

#include <algorithm>
#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "planning/objects_state_space.hpp"

namespace ob = ompl::base;

namespace kpmp
{
    namespace
    {
        /// Visits every real coordinate of a compound of SE2, R^n and objects' spaces
        /// with its bounds; `angle` marks SO(2) coordinates.
        template <typename F>
        void forEachCoordinate(const ob::StateSpace *space, ob::State *state, F &&f)
        {
            const auto *cs = space->as<ob::CompoundStateSpace>();
            auto *cstate = state->as<ob::CompoundState>();
            for (unsigned int i = 0; i < cs->getSubspaceCount(); ++i)
            {
                const ob::StateSpacePtr &sub = cs->getSubspace(i);
                if (auto *se2 = dynamic_cast<const ob::SE2StateSpace *>(sub.get()))
                {
                    auto *s = cstate->as<ob::SE2StateSpace::StateType>(i);
                    const ob::RealVectorBounds &b = se2->getBounds();
                    double x = s->getX(), y = s->getY(), yaw = s->getYaw();
                    f(x, b.low[0], b.high[0], false);
                    f(y, b.low[1], b.high[1], false);
                    f(yaw, -M_PI, M_PI, true);
                    s->setXY(x, y);
                    s->setYaw(yaw);
                }
                else if (auto *objects = dynamic_cast<const ObjectsStateSpace *>(sub.get()))
                {
                    // Each object as an SE2 space and a velocity space would be visited, in turn.
                    ob::State *os = cstate->components[i];
                    const double *lo = objects->low(), *hi = objects->high();
                    for (std::size_t m = 0; m < objects->objectCount(); ++m)
                    {
                        double *v = objects->mutableObject(os, m);
                        f(v[0], lo[0], hi[0], false);
                        f(v[1], lo[1], hi[1], false);
                        f(v[2], -M_PI, M_PI, true);
                        for (int k = 0; k < 3; ++k)
                            f(v[3 + k], lo[2 + k], hi[2 + k], false);
                    }
                }
                else
                {
                    const auto *rv = sub->as<ob::RealVectorStateSpace>();
                    auto *s = cstate->as<ob::RealVectorStateSpace::StateType>(i);
                    for (unsigned int k = 0; k < rv->getDimension(); ++k)
                        f(s->values[k], rv->getBounds().low[k], rv->getBounds().high[k], false);
                }
            }
        }

        double settle(double v, double lo, double hi, bool angle)
        {
            return angle ? std::remainder(v, 2.0 * M_PI) : std::clamp(v, lo, hi);
        }
    }  // namespace

    SeededStateSampler::SeededStateSampler(const ob::StateSpace *space, std::uint32_t seed) : ob::StateSampler(space)
    {
        rng_.setLocalSeed(seed);
    }

    void SeededStateSampler::sampleUniform(ob::State *state)
    {
        forEachCoordinate(space_, state, [this](double &v, double lo, double hi, bool) { v = rng_.uniformReal(lo, hi); });
    }

    void SeededStateSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
    {
        space_->copyState(state, near);
        forEachCoordinate(space_, state, [this, distance](double &v, double lo, double hi, bool angle) {
            v = settle(v + rng_.uniformReal(-distance, distance), lo, hi, angle);
        });
    }

    void SeededStateSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
    {
        space_->copyState(state, mean);
        forEachCoordinate(space_, state, [this, stdDev](double &v, double lo, double hi, bool angle) {
            v = settle(v + rng_.gaussian(0.0, stdDev), lo, hi, angle);
        });
    }
}  // namespace kpmp
