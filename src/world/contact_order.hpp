#pragma once
// Contacts made in kpmp's order, not in the order of Box2D's broad-phase tree.
//
// Box2D's solver is order-dependent (Gauss-Seidel over an island's contacts, in the order
// its bodies' contact lists give them), and it makes contacts in the order its broad phase
// reports new pairs: for each proxy that moved, the tree's traversal order, which the tree's
// shape decides, and so every other proxy in the world, however far. A world of fewer bodies
// would then pair its bodies in another order and compute other numbers.
//
// So kpmp makes every contact itself. The filter turns every pair Box2D's broad phase finds
// down, noting it; before each step, create() makes the noted pairs, sorted by the fixtures'
// canonical ids (a fixture's place in the world of every body). Box2D finds a pair when one
// of its two proxies moved out of its fat box and the two fat boxes overlap: a property of
// the two bodies alone. So any world that holds two bodies makes their contact in the same
// step as every other world that holds them, in the same order relative to the contacts the
// other world shares with it; and its contact lists, islands and solver order follow
// (docs/architecture.md, "Culling").
//
// The contacts are made between Box2D steps rather than inside one: a pair found at the end of
// a step's solve is made before the next step's collision pass, as Box2D would make it, but it
// takes no part in that step's time-of-impact pass.
#include <cstdint>
#include <vector>

#include <box2d/box2d.h>

namespace kpmp
{
    class ContactOrder : public b2ContactFilter
    {
    public:
        /// Filters `world`'s contacts from now on (the world must outlive it).
        explicit ContactOrder(b2World &world);
        ContactOrder(const ContactOrder &) = delete;
        ContactOrder &operator=(const ContactOrder &) = delete;

        /// Gives `fixture` (of `world`, one child: a polygon or a circle) its canonical id, unique
        /// in the world of every body. Every fixture that may collide must be named before the
        /// first create().
        void name(b2Fixture *fixture, std::uint64_t id);

        /// Makes the contacts Box2D's broad phase found since the last call, in canonical order.
        /// Call it before every b2World::Step.
        void create();

        /// Box2D's question for a new pair: noted, and turned down, unless create() asks it.
        bool ShouldCollide(b2Fixture *a, b2Fixture *b) override;

    private:
        struct Named
        {
            std::uint64_t id;
            b2FixtureProxy *proxy = nullptr;
        };
        struct Found
        {
            std::uint64_t low, high;          ///< the two fixtures' canonical ids, low < high
            std::uint32_t lowSlot, highSlot;  ///< their places in named_
            bool operator<(const Found &o) const
            {
                return low != o.low ? low < o.low : high < o.high;
            }
        };
        /// Finds each named fixture's broad-phase proxy (once, after the world is built).
        void findProxies();

        b2ContactManager &manager_;
        std::vector<Named> named_;  ///< indexed by the fixture's user data less one
        std::vector<Found> found_;
        bool creating_ = false;
        bool primed_ = false;
    };
}  // namespace kpmp
