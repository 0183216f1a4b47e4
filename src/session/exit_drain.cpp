#include "session/exit_drain.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/tools/config/SelfConfig.h>

#include "session/sliced_query.hpp"

namespace kpmp
{
    namespace
    {
        struct Alive
        {
            std::mutex mutex;
            std::condition_variable gone;
            std::set<SlicedQuery *> stoppable;
            std::size_t running = 0;  ///< searches that have not returned
        };
        /// Never destroyed: queries may outlive every static (a host's own statics hold them).
        Alive &alive()
        {
            static Alive *a = new Alive;
            return *a;
        }

        class ExitDrain
        {
        public:
            ~ExitDrain()
            {
                Alive &a = alive();
                std::unique_lock<std::mutex> lock(a.mutex);
                for (SlicedQuery *q : a.stoppable)
                    q->stop();
                a.gone.wait_for(lock, std::chrono::seconds(5), [&] { return a.running == 0; });
            }
        };
    }  // namespace

    void armExitDrain()
    {
        // OMPL makes the statics its planners' setup uses on first use: made here first, they are
        // destroyed after the drain (statics go in the reverse order of their making).
        static const bool omplStatics = [] {
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
            space->setBounds(0.0, 1.0);
            auto si = std::make_shared<ompl::base::SpaceInformation>(space);
            ompl::tools::SelfConfig config(si);
            return true;
        }();
        static ExitDrain drain;
        (void)omplStatics;
        (void)drain;
    }

    DrainedQuery::DrainedQuery(SlicedQuery &query) : query_(&query)
    {
        Alive &a = alive();
        std::lock_guard<std::mutex> lock(a.mutex);
        a.stoppable.insert(query_);
    }

    void DrainedQuery::withdraw()
    {
        Alive &a = alive();
        std::lock_guard<std::mutex> lock(a.mutex);
        a.stoppable.erase(query_);
    }

    DrainedQuery::~DrainedQuery()
    {
        withdraw();
    }

    RunningSearch::RunningSearch()
    {
        Alive &a = alive();
        std::lock_guard<std::mutex> lock(a.mutex);
        ++a.running;
    }

    RunningSearch::~RunningSearch()
    {
        Alive &a = alive();
        {
            std::lock_guard<std::mutex> lock(a.mutex);
            --a.running;
        }
        a.gone.notify_all();
    }
}  // namespace kpmp
