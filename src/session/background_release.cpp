#include "session/background_release.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "session/exit_drain.hpp"

namespace kpmp
{
    namespace
    {
        class ReleaseThread
        {
        public:
            ReleaseThread() : thread_([this] { run(); })
            {
            }
            ~ReleaseThread()
            {
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    exiting_ = true;
                }
                changed_.notify_all();
                thread_.join();
            }
            /// Takes `job` (left empty) unless the queue cannot grow; then `job` is as it was.
            void post(std::function<void()> &job)
            {
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    jobs_.push_back(std::move(job));
                }
                changed_.notify_all();
            }

        private:
            void run()
            {
                // Freeing is never urgent: the lowest priority, so that it takes no core from a
                // game's frame (Linux gives each thread its own nice value).
                setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
                std::unique_lock<std::mutex> lock(mutex_);
                for (;;)
                {
                    changed_.wait(lock, [&] { return exiting_ || !jobs_.empty(); });
                    if (jobs_.empty())
                        return;  // exiting, and every release has run
                    std::function<void()> job = std::move(jobs_.front());
                    jobs_.pop_front();
                    lock.unlock();
                    job();
                    lock.lock();
                }
            }

            std::mutex mutex_;
            std::condition_variable changed_;
            std::deque<std::function<void()>> jobs_;
            bool exiting_ = false;
            std::thread thread_;  // last: it starts once the rest is built
        };
    }  // namespace

    namespace
    {
        ReleaseThread &releaseThread()
        {
            static ReleaseThread thread;
            return thread;
        }
    }  // namespace

    void startReleaseThread()
    {
        try
        {
            armExitDrain();  // first: destroyed after the release thread, before OMPL's statics
            releaseThread();
        }
        catch (...)  // no thread: releases run where they are asked for
        {
        }
    }

    void releaseInBackground(std::function<void()> release)
    {
        // Only the release thread may hold the last copy of what `release` owns: it is moved, not copied.
        try
        {
            releaseThread().post(release);
        }
        catch (...)  // no thread (or no memory for the job): release it here, as before
        {
            if (release)
                release();
        }
    }
}  // namespace kpmp
