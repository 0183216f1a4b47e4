#include "app/plan_judge.hpp"

#include <cstring>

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

    PlanJudge::PlanJudge(const Problem &problem, std::vector<World> worlds, std::vector<PlayedStep> plan,
                         std::size_t first)
      : problem_(problem), worlds_(std::move(worlds)), plan_(std::move(plan)), first_(first)
    {
        const auto &checker =
            *static_cast<const PhysicsValidityChecker *>(problem_.si()->getStateValidityChecker().get());
        plays_.resize(worlds_.size());
        for (std::size_t i = 0; i < worlds_.size(); ++i)
        {
            Play &p = plays_[i];
            p.trail.push_back(worlds_[i].start);
            WorldState &w = p.trail.back();
            problem_.space().settle(w);  // the start as a plan's path holds it
            if (!checker.whyInvalid(w).empty())
                p.end = End::Broken;
            else if (goalReached(problem_.scene().goal, w))
                p.end = End::Arrived;
            else
                playOn(worlds_[i], p, plan_);
            const std::size_t arrived = p.end == End::Arrived ? 1 : 0;
            successes_.all += arrived;
            successes_.first += i < first_ ? arrived : 0;
        }
    }

    void PlanJudge::playOn(const World &world, Play &play, const std::vector<PlayedStep> &plan) const
    {
        const Goal &goal = problem_.scene().goal;
        play.end = End::PlayedOut;
        for (std::size_t k = play.trail.size() - 1; k < plan.size(); ++k)
        {
            WorldState w = play.trail.back();
            const std::string why =
                playStep(problem_, *world.scene, *world.geometry, w, plan[k].actuation, plan[k].boxSteps, true);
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
        trialSuccesses_ = Count{};
        trialComplete_ = false;
        for (std::size_t i = 0; i < worlds_.size(); ++i)
        {
            const Count &got = trialSuccesses_;
            if (got.all + (worlds_.size() - i) < needed.all ||
                (i < first_ && got.first + (first_ - i) < needed.first))
                return got;  // short of `needed` whatever the rest do
            const Play &was = plays_[i];
            Play &now = trial_[i];
            // A world whose play ended within the shared steps ends there again.
            const std::size_t played = was.trail.size() - 1;
            if (was.end != End::PlayedOut && played <= same)
                now = was;
            else
            {
                now.trail.assign(was.trail.begin(), was.trail.begin() + static_cast<std::ptrdiff_t>(same + 1));
                playOn(worlds_[i], now, candidate_);
            }
            const std::size_t arrived = now.end == End::Arrived ? 1 : 0;
            trialSuccesses_.all += arrived;
            trialSuccesses_.first += i < first_ ? arrived : 0;
        }
        trialComplete_ = true;
        return trialSuccesses_;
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
