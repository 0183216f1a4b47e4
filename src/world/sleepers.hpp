#pragma once
// Objects that stand still in a world, put to sleep after its first Box2D step so that a step
// costs what moves, with the world's numbers those of every body awake, bit for bit.
//
// A sleeper was at rest in the state the world was built from and still is after the first step
// (no velocity; its centre of mass and angle where they were built: the position solver did not
// press it away), and touches nothing but fixed bodies and other sleepers. Awake, it would stay
// there: its friction joint and contacts hold no impulse, and a step of zero impulses and zero
// velocity changes no bit. Box2D wakes the two bodies of a contact that starts touching in the
// step's collision pass, before the solver forms the step's islands; a sleeper's resting
// neighbours (touching it, asleep too) are woken then with it (BeginContact), so the islands are
// seeded from the same awake bodies, in body-creation order, as in the world of every body
// awake. docs/architecture.md, "Sleeping".
#include <cstddef>
#include <vector>

#include <box2d/box2d.h>

#include "physics/world_state.hpp"

namespace kpmp
{
    class Sleepers : public b2ContactListener
    {
    public:
        /// After the world's first step: puts to sleep the objects among `built` (places in
        /// `bodies`, the robot's `robotBodies` first) that qualify, `start` the state the world
        /// was built from. Returns how many.
        std::size_t putToSleep(const std::vector<b2Body *> &bodies, const std::vector<std::size_t> &built,
                               std::size_t robotBodies, const WorldState &start);
        /// Box2D's call when a contact starts touching: wakes the sleepers resting against
        /// either body, and theirs.
        void BeginContact(b2Contact *contact) override;

    private:
        /// Object i's place among the sleepers' flags, or -1 for a body that is not an object.
        static long objectOf(b2Body *body);
        /// From `from` through touching contacts to objects: `visit(object, body)` for each,
        /// going on from those it returns true for.
        template <typename Visit>
        void spreadThroughTouching(b2Body *from, Visit visit);

        static constexpr unsigned char kAwake = 0, kAsleep = 1;
        std::vector<unsigned char> slept_;  ///< per object: kAsleep when put to sleep by putToSleep
        std::vector<b2Body *> stack_;
    };
}  // namespace kpmp
