#pragma once
// Pauses a solve between expansions so that a caller can run it in slices
// (session/sliced_query.hpp). The solve runs on a worker thread of its own and
// calls checkpoint() wherever it may stop anyway (OMPL's termination
// condition, shortcutting's stop test); there the gate blocks it once the
// slice's work or time budget is spent, until the caller opens the next
// slice. Nothing the solve computes depends on where it paused, so a query
// advanced in any slices does exactly what one solve does.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>

#include "paths/solution.hpp"
#include "planning/step_hook.hpp"

namespace kpmp
{
    /// A time budget this long or longer (ms; about 31 years, within what the steady clock holds
    /// past now) bounds nothing, as an infinite one does.
    constexpr double kLongestBudgetMs = 1e12;

    class SliceGate : public StepHook
    {
    public:
        using clock = std::chrono::steady_clock;

        // ---- the worker's side
        /// Blocks until the caller opens the first slice.
        void awaitFirstSlice();
        /// `work`: propagation steps done so far. Blocks once the slice is spent.
        void checkpoint(std::size_t work);
        /// Between the search's expansions the gate is met at OMPL's termination condition;
        /// after the search, before every propagation step this thread simulates (one more step of work).
        void pauseAtSteps(bool on);
        void beforeStep() override;
        /// A point in long work that simulates nothing (reading the tree): the time budget may end the slice here.
        void tick();
        /// While set, how the worker builds the best path so far when the caller asks (at a pause).
        void setBestSource(std::function<Solution()> source);
        /// The solve is over: the caller's advance() returns for good.
        void finished();
        /// Time the worker spent paused, so that limits count working time only, s.
        double pausedSeconds() const;

        // ---- the caller's side
        /// Opens a slice of at most `propagations` more steps (0: unbounded) and `milliseconds`
        /// (0: unbounded), and waits until the worker pauses or finishes, or the time budget is
        /// spent (the worker then pauses at its next checkpoint, in the background). True once it
        /// has finished.
        bool advance(std::size_t propagations, double milliseconds);
        /// Lets the worker run to its end without pausing again.
        void release();
        /// Never waits: the newest best path so far the worker built (nullopt: none yet), and a
        /// request for a newer one, which the worker builds at its next pause.
        std::shared_ptr<const Solution> best();
        bool done() const;
        /// Propagation steps the worker has simulated, as of its last pause.
        std::size_t work() const;

    private:
        enum class Phase
        {
            Paused,
            Working,
            Released,
            Done
        };
        /// Pauses when the slice's budget is spent (`work_` is current).
        void passLocked(std::unique_lock<std::mutex> &lock);
        /// Builds the best path asked for, if one was (the lock released meanwhile).
        void buildBestLocked(std::unique_lock<std::mutex> &lock);
        /// Waits, paused, for the next slice, answering best-path requests meanwhile.
        void pauseLocked(std::unique_lock<std::mutex> &lock);

        mutable std::mutex mutex_;
        std::condition_variable changed_;
        Phase phase_ = Phase::Paused;
        std::size_t work_ = 0;     ///< at the last checkpoint
        std::size_t workEnd_ = 0;  ///< the slice ends when work reaches this
        clock::time_point deadline_;
        double paused_ = 0.0;
        bool bestWanted_ = false;
        std::shared_ptr<const Solution> bestAnswer_;
        std::function<Solution()> bestSource_;
    };
}  // namespace kpmp
