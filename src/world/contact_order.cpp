#include "world/contact_order.hpp"

#include <algorithm>

namespace kpmp
{
    ContactOrder::ContactOrder(b2World &world)
      // b2World hands out its contact manager as const only ("for testing"); the manager itself
      // is an ordinary member of a world that is not const, so writing through it is defined.
      // Its AddPair and FindNewContacts are public: they are the broad phase's callbacks.
      : manager_(const_cast<b2ContactManager &>(world.GetContactManager()))
    {
        world.SetContactFilter(this);
    }

    void ContactOrder::name(b2Fixture *fixture, std::uint64_t id)
    {
        named_.push_back({id, nullptr});
        fixture->GetUserData().pointer = named_.size();
    }

    void ContactOrder::findProxies()
    {
        struct Collect
        {
            const b2BroadPhase &broadPhase;
            std::vector<Named> &named;
            bool QueryCallback(int32 proxyId)
            {
                auto *proxy = static_cast<b2FixtureProxy *>(broadPhase.GetUserData(proxyId));
                const uintptr_t slot = proxy->fixture->GetUserData().pointer;
                if (slot > 0)
                    named[slot - 1].proxy = proxy;
                return true;
            }
        } collect{manager_.m_broadPhase, named_};
        b2AABB everywhere;
        everywhere.lowerBound.Set(-1e30f, -1e30f);
        everywhere.upperBound.Set(1e30f, 1e30f);
        manager_.m_broadPhase.Query(&collect, everywhere);
    }

    bool ContactOrder::ShouldCollide(b2Fixture *a, b2Fixture *b)
    {
        if (!b2ContactFilter::ShouldCollide(a, b))
            return false;  // Box2D's own filter (a robot part that collides with nothing)
        if (creating_)
            return true;
        const uintptr_t sa = a->GetUserData().pointer, sb = b->GetUserData().pointer;
        if (sa == 0 || sb == 0)
            return true;  // a fixture kpmp did not name: Box2D's order (kpmp names every fixture)
        const std::uint64_t ia = named_[sa - 1].id, ib = named_[sb - 1].id;
        if (ia < ib)
            found_.push_back({ia, ib, static_cast<std::uint32_t>(sa - 1), static_cast<std::uint32_t>(sb - 1)});
        else
            found_.push_back({ib, ia, static_cast<std::uint32_t>(sb - 1), static_cast<std::uint32_t>(sa - 1)});
        return false;
    }

    void ContactOrder::create()
    {
        if (!primed_)
        {
            // The world's first pairs: b2World::Step would look for them at its start, in the
            // tree's order; found here, they are made below, and Step finds none left.
            primed_ = true;
            findProxies();
            manager_.FindNewContacts();
        }
        if (found_.empty())
            return;
        std::sort(found_.begin(), found_.end());
        creating_ = true;
        for (std::size_t k = 0; k < found_.size(); ++k)
        {
            const Found &f = found_[k];
            if (k > 0 && !(found_[k - 1] < f))
                continue;  // found twice (the step's solve, then its time-of-impact pass)
            // The lower id's fixture first: Box2D's pair (A, B) decides the manifold's reference
            // shape when both are polygons, so it too must not depend on the world.
            manager_.AddPair(named_[f.lowSlot].proxy, named_[f.highSlot].proxy);
        }
        creating_ = false;
        found_.clear();
    }
}  // namespace kpmp
