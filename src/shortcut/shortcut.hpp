#pragma once
// Path shortcutting by re-simulation. OMPL cannot shorten control paths, but
// kpmp's propagation is exact, so any edit of a path can be re-simulated from
// the start and checked: an edit is kept when every state stays valid, the
// goal is still reached (the path ends at the first state inside the goal),
// and the chosen cost falls without the other rising: by default the
// duration falls and the power P does not rise (KPMP_SHORTCUT_POWER: the
// other way round). First straight
// runs: one-step controls, each aimed from its own state at the goal (or at
// where a later segment starts, the rest of the path following), at full,
// half or quarter effort; to the goal from the start, then from the last
// segment back. From a state where the tool touches an object, a run to the
// goal first tries to end the push there: back off the object, out to its
// side that faces the goal, then on to the goal (a path that pushed an object
// all the way to the goal leaves it as soon as it is out of the way). Then local edits, latest segment first, in passes until one
// changes nothing: drop a segment, halve its duration, merge it into its
// predecessor's control. The work is bounded by a count of re-simulated
// propagation steps, not by time, so the result is the same on any machine.
#include <cstddef>
#include <functional>
#include <vector>

#include "loading/loaded_scene.hpp"
#include "paths/solution.hpp"

namespace kpmp
{
    struct ShortcutResult
    {
        std::vector<Segment> segments;  ///< the shortened path's controls
        std::size_t accepted = 0;       ///< edits kept
        std::size_t tried = 0;          ///< edits re-simulated
        std::size_t steps = 0;          ///< propagation steps re-simulated
    };

    /// Shortens `segments` (an exact path of `mode` on `scene`) within `budget`
    /// re-simulated steps; no segment grows beyond `maxControlSteps` propagation steps. `stop`, asked between edits with the steps re-simulated
    /// so far, ends it early (a cancel or a progress stop): the best path so far is kept.
    /// `alsoKeeps`, when given, is asked last of an edit that would be kept (robust planning:
    /// does the edited path succeed in as many of the planning worlds?); false drops it.
    ShortcutResult shortcutPath(const LoadedScene &scene, kpmp_mode mode, const std::vector<Segment> &segments,
                                std::size_t budget, unsigned maxControlSteps,
                                kpmp_shortcut_cost cost = KPMP_SHORTCUT_DURATION,
                                const std::function<bool(std::size_t steps)> &stop = {},
                                const std::function<bool(const std::vector<Segment> &)> &alsoKeeps = {});
}  // namespace kpmp
