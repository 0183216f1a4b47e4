#include "session/sliced_query.hpp"

#include "core/error.hpp"
#include "session/background_release.hpp"

namespace kpmp
{
    SlicedQuery::SlicedQuery(std::shared_ptr<const LoadedScene> scene, PlannerSettings settings)
      : session_(std::move(scene), std::move(settings))
    {
        if (session_.settings().threads > 1)
            throw Error(KPMP_E_INVALID_ARGUMENT, "threads: a query in slices runs one search (threads 0 or 1)");
        if (session_.settings().mode == KPMP_MODE_KAPPA_FIRST)
            throw Error(KPMP_E_INVALID_ARGUMENT, "mode: kappa-first races two searches, and a query in slices runs "
                                                 "one (kappa or plain)");
        session_.setGate(&gate_);
        session_.cancelWith(&cancelled_);
        startReleaseThread();  // where kpmp_query_destroy will free it
        // Counted from here, so the drain at exit waits for it whenever it starts.
        auto running = std::make_shared<RunningSearch>();
        worker_ = std::thread([this, running] {  // the thread's copy goes when its work returns
            gate_.awaitFirstSlice();
            if (stopped_.load())  // destroyed before its first slice: nothing to search
            {
                gate_.finished();
                return;
            }
            try
            {
                result_ = std::make_shared<const Solution>(session_.solve());
            }
            catch (...)
            {
                error_ = std::current_exception();
            }
            gate_.finished();
        });
    }

    SlicedQuery::~SlicedQuery()
    {
        drained_.withdraw();  // from here on its own destructor stops it
        stop();
        if (worker_.joinable())
            worker_.join();
    }

    void SlicedQuery::stop()
    {
        stopped_.store(true);
        session_.cancel();
        gate_.release();
    }

    kpmp_query_status SlicedQuery::advance(std::size_t propagations, double milliseconds)
    {
        const std::size_t before = gate_.work();
        const bool over = gate_.advance(propagations, milliseconds);
        lastAdvance_ = gate_.work() - before;
        if (!over)
            return KPMP_QUERY_RUNNING;
        return result().solved ? KPMP_QUERY_SOLVED : KPMP_QUERY_FAILED;
    }

    std::shared_ptr<const Solution> SlicedQuery::finishShared()
    {
        finish();
        return result_;
    }

    std::shared_ptr<const Solution> SlicedQuery::finishWithin(double milliseconds)
    {
        if (!gate_.done() && milliseconds > 0.0)
            advance(0, milliseconds);
        if (!gate_.done())
            return nullptr;
        return finishShared();  // over: the worker has returned or is returning, so the join is short
    }

    const Solution &SlicedQuery::finish()
    {
        gate_.release();
        if (worker_.joinable())
            worker_.join();
        return result();
    }

    const Solution &SlicedQuery::result()
    {
        // The worker has finished: what it wrote is visible after the gate's lock.
        if (error_)
            std::rethrow_exception(error_);
        return *result_;
    }

    kpmp_query_end SlicedQuery::end() const
    {
        if (!gate_.done() || error_)
            return KPMP_QUERY_END_NONE;
        return result_->end;
    }

    std::shared_ptr<const Solution> SlicedQuery::best()
    {
        if (gate_.done())
        {
            result();  // rethrows what the solve threw
            return result_;
        }
        return gate_.best();
    }

    void retire(std::unique_ptr<SlicedQuery> &query)
    {
        if (!query)
            return;
        query->stop();
        // The release thread holds the last reference: the join and the frees happen there.
        std::shared_ptr<SlicedQuery> last(std::move(query));
        releaseInBackground([last] {});
    }
}  // namespace kpmp
