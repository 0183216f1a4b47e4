#pragma once
// A query a game advances in frame-sized slices (the C ABI's kpmp_query):
// one solve, run on a worker thread of its own and paused between slices by
// a SliceGate, so that slices of any size give the solve's own result. The
// caller's thread waits while a slice runs: from its side each advance() is
// a call that returns within its budget and one expansion.
#include <atomic>
#include <exception>
#include <memory>
#include <optional>
#include <thread>

#include "session/exit_drain.hpp"
#include "session/planner_session.hpp"
#include "session/slice_gate.hpp"

namespace kpmp
{
    class SlicedQuery
    {
    public:
        /// Refuses settings that race several searches (KPMP_E_INVALID_ARGUMENT).
        SlicedQuery(std::shared_ptr<const LoadedScene> scene, PlannerSettings settings);
        ~SlicedQuery();
        SlicedQuery(const SlicedQuery &) = delete;
        SlicedQuery &operator=(const SlicedQuery &) = delete;

        /// Runs one slice (budgets as SliceGate::advance). Rethrows what the solve threw.
        kpmp_query_status advance(std::size_t propagations, double milliseconds);
        /// Runs to the end; the result.
        const Solution &finish();
        /// The same, shared (the C ABI's solution holds it without a copy).
        std::shared_ptr<const Solution> finishShared();
        /// Finishes within a time budget: advances a running query for at most `milliseconds`
        /// (0: not at all) and gives the result if it is then over; null while still running.
        std::shared_ptr<const Solution> finishWithin(double milliseconds);
        /// The best path so far (the result once over), shared, never copied; null before the first.
        std::shared_ptr<const Solution> best();
        /// Tells the worker to stop for good and returns at once; the destructor then waits for it
        /// (kpmp_query_destroy runs that on kpmp's release thread).
        void stop();
        /// Asks the solve to stop: the next advance winds it down (kpmp_query_cancel).
        void cancel()
        {
            cancelled_.store(true);
        }
        /// Propagation steps so far, and in the last advance.
        std::size_t work() const
        {
            return gate_.work();
        }
        std::size_t lastAdvanceWork() const
        {
            return lastAdvance_;
        }
        /// Why the search ended; KPMP_QUERY_END_NONE while it runs.
        kpmp_query_end end() const;

    private:
        const Solution &result();

        DrainedQuery drained_{*this};  // the drain at exit stops it (session/exit_drain.hpp)
        std::atomic<bool> cancelled_{false};  // before session_: its solves read it
        std::atomic<bool> stopped_{false};    ///< stop(): for good (a query being destroyed)
        PlannerSession session_;
        SliceGate gate_;
        std::size_t lastAdvance_ = 0;
        std::shared_ptr<const Solution> result_;  ///< shared: finish() and best() hand it out without a copy
        std::exception_ptr error_;
        std::thread worker_;
    };

    /// A query its owner is done with: stopped at once (O(1) for the caller), its search unwound
    /// and freed on kpmp's release thread (kpmp_query_destroy, a closed loop's replan). `query`
    /// is left empty.
    void retire(std::unique_ptr<SlicedQuery> &query);
}  // namespace kpmp
