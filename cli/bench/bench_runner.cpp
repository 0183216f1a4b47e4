#include "bench_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include <unistd.h>

namespace cli::bench
{
    namespace
    {
        RunResult runOne(const RunSpec &spec, const kpmp_scene *scene, const Settings &settings)
        {
            RunResult r;
            r.spec = spec;
            kpmp_planner_def def;
            kpmp_planner_def_default(&def);
            def.planner = spec.planner.c_str();
            kpmp_mode_from_name(spec.mode.c_str(), &def.mode);  // checked when the campaign was read
            def.seed = spec.seed;
            def.time_limit_s = settings.timeLimit;
            def.max_propagations = settings.maxPropagations;
            def.threads = settings.searchThreads;
            def.shortcut_cost = settings.shortcutCost;
            def.shortcut_budget = settings.shortcutBudget;
            kpmp_planner *planner = nullptr;
            kpmp_solution *solution = nullptr;
            bool ok = kpmp_planner_create(&planner, scene, &def) == KPMP_OK;
            // A parameter applies to the planners that have it (a grid size to SyCLoP only).
            for (const auto &[key, value] : settings.params)
                if (ok && kpmp_planner_set_param(planner, key.c_str(), value) != KPMP_OK &&
                    std::string(kpmp_last_error()).find("has no parameter") == std::string::npos)
                    ok = false;
            if (ok && !settings.uncertainty.empty() &&
                kpmp_planner_set_uncertainty(planner, settings.uncertainty.c_str()) != KPMP_OK)
                ok = false;
            if (!ok || kpmp_planner_solve(planner, &solution) != KPMP_OK)
            {
                r.error = kpmp_last_error();
                kpmp_planner_destroy(planner);
                return r;
            }
            r.m.struct_size = sizeof r.m;
            kpmp_solution_metrics(solution, &r.m);
            r.ok = true;
            // A solved plan in fresh drawn worlds (their seed the run's: robust planning draws its own
            // worlds from a seed derived otherwise).
            if (settings.robustnessWorlds > 0 && r.m.solved)
            {
                r.robustness.struct_size = sizeof r.robustness;
                if (kpmp_solution_robustness(solution, settings.uncertainty.empty() ? nullptr : settings.uncertainty.c_str(),
                                             settings.robustnessWorlds, spec.seed, &r.robustness) != KPMP_OK)
                {
                    r.ok = false;
                    r.error = kpmp_last_error();
                }
            }
            for (std::size_t i = 0; i < r.m.path_steps; ++i)
            {
                kpmp_step_info st;
                st.struct_size = sizeof st;
                kpmp_solution_step(solution, i, &st);
                r.stepPower.push_back(st.power);
                r.stepDuration.push_back(st.duration_s);
            }
            kpmp_solution_destroy(solution);
            kpmp_planner_destroy(planner);
            return r;
        }

        /// A log's longest silence between progress lines, s (a terminal's line is rewritten each run).
        constexpr double kLogLineEvery_s = 60.0;
    }  // namespace

    std::vector<RunResult> runAll(const std::vector<RunSpec> &specs, const std::vector<const kpmp_scene *> &scenes,
                                  const Settings &settings, const std::function<void(std::size_t, RunResult &)> &done)
    {
        std::vector<RunResult> results(specs.size());
        std::atomic<std::size_t> next{0}, finished{0};
        std::mutex printMutex;  // one run's `done` call and progress line at a time
        const auto t0 = std::chrono::steady_clock::now();
        const bool tty = isatty(STDERR_FILENO) != 0;
        double lastLine = 0.0;  // s since t0 of the last line a log got (under printMutex)
        const auto worker = [&] {
            for (std::size_t i = next.fetch_add(1); i < specs.size(); i = next.fetch_add(1))
            {
                results[i] = runOne(specs[i], scenes[specs[i].scene], settings);
                std::lock_guard<std::mutex> lock(printMutex);
                if (done)
                    done(i, results[i]);
                const std::size_t n = finished.fetch_add(1) + 1;
                const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const double remaining = elapsed / n * (specs.size() - n);
                // A terminal gets one line rewritten in place; a log gets a line per tenth, and one
                // at least a minute after the last, so a campaign of long runs is never silent for long.
                const std::size_t tenth = std::max<std::size_t>(1, specs.size() / 10);
                if (!tty && n % tenth != 0 && n != specs.size() && elapsed - lastLine < kLogLineEvery_s)
                    continue;
                lastLine = elapsed;
                std::fprintf(stderr, "%skpmp bench: %zu/%zu runs, %.0f s elapsed, about %.0f s to go%s", tty ? "\r" : "",
                             n, specs.size(), elapsed, remaining, tty ? "   " : "\n");
                std::fflush(stderr);
            }
        };
        std::vector<std::thread> pool;
        for (int t = 1; t < settings.threads; ++t)
            pool.emplace_back(worker);
        worker();
        for (std::thread &t : pool)
            t.join();
        if (tty)
            std::fprintf(stderr, "\n");
        return results;
    }
}  // namespace cli::bench
