#include "robustness/plan_judge.hpp"

#include <atomic>
#include <cstring>
#include <exception>
#include <functional>
#include <thread>

#include "core/error.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    namespace
    {
        bool sameStep(const PlayedStep &a, const PlayedStep &b)
        {
            const Actuation &x = a.actuation, &y = b.actuation;
            return a.boxSteps == b.boxSteps && std::memcmp(&x.force, &y.force, sizeof x.force) == 0 &&
                   std::memcmp(&x.moment, &y.moment, sizeof x.moment) == 0 && x.torques.size() == y.torques.size() &&
                   (x.torques.empty() ||
                    std::memcmp(x.torques.data(), y.torques.data(), x.torques.size() * sizeof(double)) == 0);
        }
    }  // namespace

    PlanJudge::PlanJudge(const Problem &problem, std::vector<ParticleWorld> worlds, std::vector<PlayedStep> plan,
                         std::size_t first, const Problem *second)
      : problem_(problem), second_(second), worlds_(std::move(worlds)), plan_(std::move(plan)), first_(first)
    {
        plays_.resize(worlds_.size());
        eachWorld([this](const Problem &p, std::size_t i) {
            const auto &checker = *static_cast<const PhysicsValidityChecker *>(p.si()->getStateValidityChecker().get());
            Play &play = plays_[i];
            play.trail.push_back(worlds_[i].start);
            WorldState &w = play.trail.back();
            p.space().settle(w);  // the start as a plan's path holds it
            if (!checker.whyInvalid(w).empty())
                play.end = End::Broken;
            else if (goalReached(p.scene().goal, w))
                play.end = End::Arrived;
            else
                playOn(p, worlds_[i], play, plan_);
        }, [] { return false; });
        for (std::size_t i = 0; i < worlds_.size(); ++i)
        {
            const std::size_t arrived = plays_[i].end == End::Arrived ? 1 : 0;
            successes_.all += arrived;
            successes_.first += i < first_ ? arrived : 0;
        }
    }

    void PlanJudge::eachWorld(const std::function<void(const Problem &, std::size_t)> &play,
                              const std::function<bool()> &stop) const
    {
        std::atomic<std::size_t> next{0};
        const std::size_t n = worlds_.size();
        const auto work = [&](const Problem &problem) {
            while (!stop())
            {
                const std::size_t i = next.fetch_add(1);
                if (i >= n)
                    return;
                play(problem, i);
            }
        };
        std::exception_ptr failure;
        std::thread helper;
        if (second_)
            helper = std::thread([&] {
                try
                {
                    work(*second_);
                }
                catch (...)
                {
                    failure = std::current_exception();
                    next.store(n);
                }
            });
        try
        {
            work(problem_);
        }
        catch (...)
        {
            next.store(n);  // the helper stops after its world
            if (helper.joinable())
                helper.join();
            throw;
        }
        if (helper.joinable())
            helper.join();
        if (failure)
            std::rethrow_exception(failure);
    }

    void PlanJudge::playOn(const Problem &problem, const ParticleWorld &world, Play &play,
                           const std::vector<PlayedStep> &plan) const
    {
        const Goal &goal = problem.scene().goal;
        play.end = End::PlayedOut;
        for (std::size_t k = play.trail.size() - 1; k < plan.size(); ++k)
        {
            WorldState w = play.trail.back();
            const std::string why =
                playStep(problem, *world.scene, *world.geometry, w, plan[k].actuation, plan[k].boxSteps, true);
            play.trail.push_back(std::move(w));
            if (!why.empty())
            {
                play.end = End::Broken;  // a rule broken before the goal: the world fails, whatever follows
                return;
            }
            if (goalReached(goal, play.trail.back()))
            {
                play.end = End::Arrived;  // an executor stops there
                return;
            }
        }
    }

    PlanJudge::Count PlanJudge::judge(const std::vector<PlayedStep> &candidate, Count needed)
    {
        std::size_t same = 0;  // the steps the candidate shares with the current plan
        while (same < candidate.size() && same < plan_.size() && sameStep(candidate[same], plan_[same]))
            ++same;
        candidate_ = candidate;
        trial_.assign(worlds_.size(), Play{});
        trialComplete_ = false;
        // The failures each count can take before it falls short of `needed`.
        const std::size_t n = worlds_.size();
        if (needed.all > n || needed.first > first_)
            return Count{};
        const std::size_t spareAll = n - needed.all, spareFirst = first_ - needed.first;
        std::atomic<std::size_t> failedAll{0}, failedFirst{0};
        const auto shortOf = [&] {
            return failedAll.load(std::memory_order_relaxed) > spareAll ||
                   failedFirst.load(std::memory_order_relaxed) > spareFirst;
        };
        eachWorld([&](const Problem &problem, std::size_t i) {
            const Play &was = plays_[i];
            Play &now = trial_[i];
            // A world whose play ended within the shared steps ends there again.
            const std::size_t played = was.trail.size() - 1;
            if (was.end != End::PlayedOut && played <= same)
                now = was;
            else
            {
                now.trail.assign(was.trail.begin(), was.trail.begin() + static_cast<std::ptrdiff_t>(same + 1));
                playOn(problem, worlds_[i], now, candidate_);
            }
            if (now.end != End::Arrived)
            {
                failedAll.fetch_add(1, std::memory_order_relaxed);
                if (i < first_)
                    failedFirst.fetch_add(1, std::memory_order_relaxed);
            }
        }, shortOf);
        Count got;
        got.all = n - failedAll.load();
        got.first = first_ - failedFirst.load();
        if (shortOf())
            return got;  // short of `needed` (worlds left unplayed are counted as succeeding)
        trialSuccesses_ = got;
        trialComplete_ = true;
        return got;
    }

    void PlanJudge::accept()
    {
        if (!trialComplete_)
            throw Error(KPMP_E_INTERNAL, "PlanJudge::accept: the last candidate was not played in every world");
        plan_.swap(candidate_);
        plays_.swap(trial_);
        successes_ = trialSuccesses_;
        trialComplete_ = false;
    }
}  // namespace kpmp
