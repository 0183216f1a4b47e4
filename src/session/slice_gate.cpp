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
        if (phase_ != Phase::Working || (work_ < workEnd_ && clock::now() < deadline_))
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
                std::function<Solution()> source = bestSource_;
                lock.unlock();
                std::optional<Solution> answer;
                if (source)
                    answer = source();
                lock.lock();
                bestAnswer_ = std::move(answer);
                bestWanted_ = false;
                changed_.notify_all();
                continue;
            }
            changed_.wait(lock);
        }
        paused_ += std::chrono::duration<double>(clock::now() - since).count();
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
        deadline_ = milliseconds > 0.0 ? clock::now() + std::chrono::duration_cast<clock::duration>(
                                                            std::chrono::duration<double, std::milli>(milliseconds))
                                       : clock::time_point::max();
        phase_ = Phase::Working;
        changed_.notify_all();
        changed_.wait(lock, [&] { return phase_ == Phase::Paused || phase_ == Phase::Done; });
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

    std::optional<Solution> SliceGate::best()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (phase_ != Phase::Paused)
            return std::nullopt;
        bestWanted_ = true;
        changed_.notify_all();
        changed_.wait(lock, [&] { return !bestWanted_; });
        return std::move(bestAnswer_);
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
