#pragma once
// Judges a robust plan's shortcut edits: in how many of a set of worlds (the
// nominal one, the planning worlds and more drawn ones) a plan succeeds,
// played as kpmp robustness plays it (robustness/robustness.hpp). An edit changes a
// path from some step on and leaves the steps before it as they were, so each
// world keeps its states along the current plan and an edit is played from the
// first step it changes: a step's end depends on its start state and its
// actuation alone (planning/step.hpp), so the count is the one a play from the
// start gives. The first worlds (the nominal and planning ones) are also
// counted on their own, so an edit can be held to both counts.
#include <cstddef>
#include <functional>
#include <vector>

#include "robustness/robustness.hpp"
#include "planning/robust_worlds.hpp"

namespace kpmp
{
    class PlanJudge
    {
    public:
        /// Worlds succeeded in: of the first ones (the constructor's `first`), and of all.
        struct Count
        {
            std::size_t first = 0, all = 0;
        };

        /// Plays `plan` in each of `worlds` (their robots played in full whatever `robotAsNominal`
        /// says: a judge has no nominal play to follow), judged by `problem`'s rules (the plan's mode); the
        /// first `first` of them are counted on their own too. With `second` (a problem of the
        /// same scene and mode: a rule checker serves one thread), the worlds are played on two
        /// threads, with the same counts.
        PlanJudge(const Problem &problem, std::vector<ParticleWorld> worlds, std::vector<PlayedStep> plan,
                  std::size_t first, const Problem *second = nullptr);

        /// The worlds the current plan succeeds in.
        Count successes() const
        {
            return successes_;
        }
        /// Plays `candidate` and returns the worlds it succeeds in; stops, with a count below
        /// `needed` in one of the two, once that one cannot reach it. accept() then makes it the
        /// current plan.
        Count judge(const std::vector<PlayedStep> &candidate, Count needed);
        /// The candidate judge() played last, played in full, becomes the current plan.
        void accept();

    private:
        /// How a world's play ended: at the goal, with a rule broken, or with the plan played out.
        enum class End
        {
            Arrived,
            Broken,
            PlayedOut
        };
        struct Play
        {
            std::vector<WorldState> trail;  ///< the start, then each played step's end
            End end = End::PlayedOut;
        };
        /// Calls `play` with each world's index and the problem to judge it by, on two threads
        /// when there is a second problem, until every world is played or `stop` says so.
        void eachWorld(const std::function<void(const Problem &, std::size_t)> &play,
                       const std::function<bool()> &stop) const;
        /// Plays `plan` on in `play` from the end of its trail, by `problem`'s rules.
        void playOn(const Problem &problem, const ParticleWorld &world, Play &play, const std::vector<PlayedStep> &plan) const;

        const Problem &problem_;
        const Problem *second_;
        std::vector<ParticleWorld> worlds_;
        std::vector<PlayedStep> plan_, candidate_;
        std::vector<Play> plays_, trial_;
        std::size_t first_;
        Count successes_, trialSuccesses_;
        bool trialComplete_ = false;
    };
}  // namespace kpmp
