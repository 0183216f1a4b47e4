#include "session/slice_gate.hpp"

#include <limits>

namespace kpmp
{
    void SliceGate::awaitFirstSlice()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        pauseLocked(lock);
    }

    void SliceGate::checkpoint(std::size_t work)
    {
        std::unique_lock<std::mutex> lock(mutex_);
        work_ = work;
        passLocked(lock);
    }

    void SliceGate::passLocked(std::unique_lock<std::mutex> &lock)
    {
        const auto spent = [&] { return phase_ == Phase::Working && (work_ >= workEnd_ || clock::now() >= deadline_); };
        if (!spent())
            return;
        // A best path asked for during the slice is built at its end, before the pause: the
        // caller's next kpmp_query_best has it. (The build may pause in its turn, and a new
        // slice begin meanwhile.)
        buildBestLocked(lock);
        if (!spent())
            return;
        phase_ = Phase::Paused;
        changed_.notify_all();
        pauseLocked(lock);
    }

    void SliceGate::pauseAtSteps(bool on)
    {
        stepHook() = on ? this : nullptr;
    }

    void SliceGate::beforeStep()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        ++work_;
        passLocked(lock);
    }

    void SliceGate::tick()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        passLocked(lock);
    }

    void SliceGate::pauseLocked(std::unique_lock<std::mutex> &lock)
    {
        const auto since = clock::now();
        while (phase_ == Phase::Paused)
        {
            if (bestWanted_)
            {
                buildBestLocked(lock);  // asked for while paused: built now, in the background
                continue;
            }
            changed_.wait(lock);
        }
        paused_ += std::chrono::duration<double>(clock::now() - since).count();
    }

    void SliceGate::buildBestLocked(std::unique_lock<std::mutex> &lock)
    {
        if (!bestWanted_)
            return;
        bestWanted_ = false;
        std::function<Solution()> source = bestSource_;
        if (!source)
            return;  // no tree to read (before the search, or after it): the last path stands
        lock.unlock();
        std::shared_ptr<const Solution> answer = std::make_shared<const Solution>(source());
        lock.lock();
        bestAnswer_ = std::move(answer);
    }

    void SliceGate::setBestSource(std::function<Solution()> source)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        bestSource_ = std::move(source);
    }

    void SliceGate::finished()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        phase_ = Phase::Done;
        bestSource_ = nullptr;
        changed_.notify_all();
    }

    double SliceGate::pausedSeconds() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return paused_;
    }

    bool SliceGate::advance(std::size_t propagations, double milliseconds)
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (phase_ == Phase::Done)
            return true;
        workEnd_ = propagations > 0 && work_ <= std::numeric_limits<std::size_t>::max() - propagations
                       ? work_ + propagations
                       : std::numeric_limits<std::size_t>::max();
        // A budget past any deadline the clock can hold (or infinite) bounds nothing.
        const bool timed = milliseconds > 0.0 && milliseconds < kLongestBudgetMs;
        deadline_ = timed ? clock::now() + std::chrono::duration_cast<clock::duration>(
                                               std::chrono::duration<double, std::milli>(milliseconds))
                          : clock::time_point::max();
        phase_ = Phase::Working;
        changed_.notify_all();
        const auto stopped = [&] { return phase_ == Phase::Paused || phase_ == Phase::Done; };
        // A time budget bounds the call itself: work the worker cannot pause in (freeing a large
        // tree, copying it) goes on in the background, and it pauses at its next checkpoint.
        if (timed)
            changed_.wait_until(lock, deadline_, stopped);
        else
            changed_.wait(lock, stopped);
        return phase_ == Phase::Done;
    }

    void SliceGate::release()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (phase_ == Phase::Done)
            return;
        phase_ = Phase::Released;
        changed_.notify_all();
    }

    std::shared_ptr<const Solution> SliceGate::best()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (phase_ == Phase::Done)
            return nullptr;
        // Never waits: the newest path the worker built, and a request for a newer one, which the
        // worker builds at its next pause.
        bestWanted_ = true;
        changed_.notify_all();
        return bestAnswer_;
    }

    std::size_t SliceGate::work() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return work_;
    }

    bool SliceGate::done() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return phase_ == Phase::Done;
    }
}  // namespace kpmp
