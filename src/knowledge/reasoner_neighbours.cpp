// Which objects may stand near a box in a state, for the reasoning process's occupancy tests:
// the objects the scene's rest index holds there (at rest where the scene puts them) read from
// its grid, and the others, found by one scan of the state per reasoning call (Reasoner::Call), or
// named by the caller (Reasoner::KnownOffRest: a propagation knows them).
// In the objects' order, so the sums over them are the same doubles as a loop over every object.
#include "knowledge/reasoner.hpp"

#include <algorithm>

#include "core/index_marks.hpp"
#include "physics/shapes.hpp"

namespace kpmp
{
    namespace
    {
        thread_local int callDepth = 0;
        thread_local std::uint64_t calls = 0;

        /// The objects the rest index does not hold in the state of the current call.
        struct Moved
        {
            const Reasoner *reasoner = nullptr;
            const WorldState *state = nullptr;
            std::uint64_t call = 0;
            IndexMarks<char> flag;  ///< marked(): those objects, ascending
        };
        thread_local Moved moved;

        /// The innermost KnownOffRest of this thread.
        struct Known
        {
            const WorldState *state = nullptr;
            const std::vector<std::size_t> *offRest = nullptr;
        };
        thread_local Known known;
    }  // namespace

    Reasoner::KnownOffRest::KnownOffRest(const WorldState &state, const std::vector<std::size_t> &offRest)
      : state_(known.state), offRest_(known.offRest)
    {
        known = {&state, &offRest};
    }

    Reasoner::KnownOffRest::~KnownOffRest()
    {
        known = {state_, offRest_};
    }

    Reasoner::Call::Call()
    {
        if (callDepth++ == 0)
            ++calls;
    }

    Reasoner::Call::~Call()
    {
        --callDepth;
    }

    void Reasoner::objectsNear(const WorldState &state, const b2AABB &box, std::vector<std::size_t> &out) const
    {
        out.clear();
        const std::size_t n = scene_.movable.size();
        // Outside a call (a caller may change a state in place between calls) nothing is kept.
        Moved &mv = moved;
        if (callDepth == 0 || mv.reasoner != this || mv.state != &state || mv.call != calls)
        {
            const RestIndex &rest = geometry_.rest();
            mv.reasoner = nullptr;  // until the flags are this state's
            mv.flag.reset(n);
            if (known.state == &state)  // the caller knows which objects may stand off the index
                for (std::size_t m : *known.offRest)
                    mv.flag.set(m, 1);
            else
                for (std::size_t m = 0; m < n; ++m)
                    if (!rest.holds(m, state.object(m)))
                        mv.flag.set(m, 1);
            mv.reasoner = this;
            mv.state = &state;
            mv.call = callDepth == 0 ? 0 : calls;
        }
        const RestIndex &rest = geometry_.rest();
        rest.grid().near(box, 0.0f, 0, [&](std::size_t m) {
            if (!mv.flag[m] && b2TestOverlap(box, rest.box(m)))
                out.push_back(m);
        });
        out.insert(out.end(), mv.flag.marked().begin(), mv.flag.marked().end());
        std::sort(out.begin(), out.end());
    }

    void Reasoner::objectsNearTool(const WorldState &state, double reach, std::vector<std::size_t> &out) const
    {
        const std::size_t n = scene_.movable.size();
        if (n < indexFrom_)
        {
            out.resize(n);
            for (std::size_t m = 0; m < n; ++m)
                out[m] = m;
            return;
        }
        // The tool's box grown by the reach and both skins: a gap within reach lies inside it.
        b2AABB box = shapeBox(geometry_.robotShape(), state.robot().pose);
        const float grow = static_cast<float>(reach + 4.0 * b2_polygonRadius);
        box.lowerBound -= b2Vec2(grow, grow);
        box.upperBound += b2Vec2(grow, grow);
        objectsNear(state, box, out);
    }
}  // namespace kpmp
