#include "robustness/robustness.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "robustness/drawn_world.hpp"
#include "core/error.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    WorldOutcome playPlan(const Problem &problem, const Scene &scene, const SceneGeometry &geometry, WorldState w,
                          const std::vector<PlayedStep> &plan)
    {
        const auto &checker =
            *static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        const Goal &goal = problem.scene().goal;
        const PushStateSpace &space = problem.space();
        WorldOutcome out;
        space.settle(w);  // the start as a plan's path holds it
        const std::string atStart = checker.whyInvalid(w);
        if (!atStart.empty())
        {
            out.firstInvalid = 0;
            out.why = atStart;
        }
        out.reachesGoal = goalReached(goal, w);
        for (std::size_t k = 0; k < plan.size() && !out.reachesGoal; ++k)
        {
            const std::string why = playStep(problem, scene, geometry, w, plan[k].actuation, plan[k].boxSteps, true);
            ++out.steps;
            if (!why.empty() && out.firstInvalid < 0)
            {
                out.firstInvalid = static_cast<long long>(k + 1);
                out.why = why;
            }
            out.reachesGoal = goalReached(goal, w);
        }
        out.goalDistance = goalDistance(goal, w);
        for (const PlaceOutcome &p : placeOutcomes(goal, w))
            out.placeErrors.push_back(p.error);
        return out;
    }

    Quantiles quantiles(std::vector<double> v)
    {
        Quantiles q;
        if (v.empty())
            return q;
        std::sort(v.begin(), v.end());
        const auto at = [&v](double share) {
            const auto k = static_cast<std::size_t>(std::ceil(share * static_cast<double>(v.size())));
            return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
        };
        q.any = true;
        q.min = v.front();
        q.median = at(0.5);
        q.p90 = at(0.9);
        q.max = v.back();
        return q;
    }

    std::pair<double, double> wilsonInterval(std::size_t successes, std::size_t trials)
    {
        if (trials == 0)
            return {0.0, 1.0};
        const double z = 1.959963984540054, n = static_cast<double>(trials);
        const double p = static_cast<double>(successes) / n;
        const double centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
        const double half = z / (1.0 + z * z / n) * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n));
        return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
    }

    std::vector<PlayedStep> playedSteps(const Scene &scene, const std::vector<StepRecord> &steps)
    {
        std::vector<PlayedStep> plan;
        plan.reserve(steps.size());
        for (const StepRecord &r : steps)
            plan.push_back({r.actuation, static_cast<int>(std::lround(r.duration / scene.physics.timeStep))});
        return plan;
    }

    RobustnessReport checkRobustness(const LoadedScene &ls, kpmp_mode mode, const std::vector<PlayedStep> &plan,
                                     std::size_t samples, std::uint32_t seed, unsigned threads, const Scene *drawFrom)
    {
        const Scene &spreads = drawFrom ? *drawFrom : ls.scene;
        if (samples == 0)
            throw Error(KPMP_E_INVALID_ARGUMENT, "samples: at least 1 world");
        if (samples > kMaxRobustnessSamples)
            throw Error(KPMP_E_INVALID_ARGUMENT,
                        "samples: at most " + std::to_string(kMaxRobustnessSamples) + " worlds, " + std::to_string(samples) +
                            " asked for");
        const auto began = std::chrono::steady_clock::now();
        RobustnessReport report;
        report.seed = seed;
        report.uncertain = spreads.uncertain();
        {
            const Problem judge(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1);
            WorldState start;
            judge.startState(start);
            report.nominal = playPlan(judge, ls.scene, *ls.geometry, start, plan);
        }
        report.worlds.resize(samples);
        std::atomic<std::size_t> next{0};
        std::mutex failed;
        std::exception_ptr failure;  // what no world explains (out of memory): rethrown once all have joined
        const auto work = [&] {
            try
            {
                // The rules of the plan's mode, a problem per thread (a checker is not shared).
                const Problem judge(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1);
                for (std::size_t i = next.fetch_add(1); i < samples; i = next.fetch_add(1))
                {
                    WorldOutcome &o = report.worlds[i];
                    try
                    {
                        const std::unique_ptr<DrawnWorld> w = drawWorld(spreads, seed, i);
                        o = playPlan(judge, w->scene, *w->geometry, w->start, plan);
                    }
                    catch (const Error &e)
                    {
                        // The drawn start never came to rest: that world cannot be played.
                        o.settled = false;
                        o.why = e.what();
                    }
                }
            }
            catch (...)
            {
                const std::lock_guard<std::mutex> lock(failed);
                if (!failure)
                    failure = std::current_exception();
                next = samples;
            }
        };
        const unsigned n = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(samples)));
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < n; ++t)
            pool.emplace_back(work);
        work();
        for (std::thread &t : pool)
            t.join();
        if (failure)
            std::rethrow_exception(failure);

        const std::vector<PlaceGoal> &places = ls.scene.goal.place;
        std::vector<double> distances;
        std::vector<std::vector<double>> errors(places.size());
        report.placed.resize(places.size());
        for (const WorldOutcome &o : report.worlds)
        {
            report.succeeded += o.succeeded() ? 1 : 0;
            report.reached += o.settled && o.reachesGoal ? 1 : 0;
            report.brokeRule += o.settled && o.firstInvalid >= 0 ? 1 : 0;
            report.unsettled += o.settled ? 0 : 1;
            if (!o.settled)
                continue;
            distances.push_back(o.goalDistance);
            for (std::size_t k = 0; k < o.placeErrors.size() && k < places.size(); ++k)
            {
                errors[k].push_back(o.placeErrors[k]);
                report.placed[k].withinTolerance += o.placeErrors[k] <= places[k].tolerance ? 1 : 0;
                report.placeErrorMax = std::max(report.placeErrorMax, o.placeErrors[k]);
            }
        }
        report.goalDistance = quantiles(std::move(distances));
        for (std::size_t k = 0; k < places.size(); ++k)
            report.placed[k].error = quantiles(std::move(errors[k]));
        report.share = samples ? static_cast<double>(report.succeeded) / static_cast<double>(samples) : 0.0;
        std::tie(report.shareLow, report.shareHigh) = wilsonInterval(report.succeeded, samples);
        report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
        return report;
    }
}  // namespace kpmp
