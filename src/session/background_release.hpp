#pragma once
// Releasing what takes long to release off the caller's thread: a query stopped mid-search
// unwinds its search and frees its tree (100,000 states: tens of milliseconds), which a game
// cannot wait for within a frame. One thread of kpmp's own runs such releases in turn, at the
// lowest priority; it is started on first use and, when the program exits, runs what is left
// and is joined.
#include <functional>

namespace kpmp
{
    /// Runs `release` on the release thread. If that thread cannot be started, runs it here.
    void releaseInBackground(std::function<void()> release);
    /// Starts the release thread now (a query does as it begins), so that the first release
    /// does not pay for it.
    void startReleaseThread();
}  // namespace kpmp
