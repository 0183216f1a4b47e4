// A live world's costs, over the C ABI as a game links it (docs/live-world.md):
//  1. a game loop: queries on each scene, kappa and plain, advanced with a time budget per frame
//     until they end, the best path so far asked every 15 frames, then finished and destroyed;
//     every call's duration by kind (median, 99th percentile, largest), and beside them what the
//     machine itself gives a timed wait of the same budget while another thread computes;
//  2. replanning: from a changed state and goal, derived without file I/O (kpmp_scene_derive), against
//     loading the same scene from its JSON text, and the search itself, side by side per seed.
//
//   build/bench/live_world_bench [--seeds N] [--budget-ms B] [--best-every F] [--max-propagations P] [SCENE...]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kpmp/kpmp.h"

namespace
{
    using clock_type = std::chrono::steady_clock;

    double msSince(clock_type::time_point t0)
    {
        return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
    }

    double quantile(std::vector<double> v, double q)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
        return v[i];
    }

    void check(kpmp_status st, const char *what)
    {
        if (st != KPMP_OK)
        {
            std::fprintf(stderr, "live_world_bench: %s: %s: %s\n", what, kpmp_status_name(st), kpmp_last_error());
            std::exit(2);
        }
    }

    kpmp_planner *makePlanner(const kpmp_scene *scene, kpmp_mode mode, uint32_t seed, std::size_t budget)
    {
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        def.mode = mode;
        def.seed = seed;
        def.time_limit_s = 60.0;
        def.max_propagations = budget;
        kpmp_planner *p = nullptr;
        check(kpmp_planner_create(&p, scene, &def), "planner");
        return p;
    }

    /// The scene's start with the robot (or an arm's first joint) and the first object moved, the goal moved
    /// (objects to place alone: `goal.struct_size` 0, the scene's goal kept).
    kpmp_state *changedState(const kpmp_scene *scene, kpmp_goal &goal, uint32_t seed)
    {
        kpmp_state *state = nullptr;
        check(kpmp_state_from_scene(scene, &state), "state");
        const double shift = 0.02 * static_cast<double>(seed % 5);
        if (kpmp_state_joint_count(state) > 1)
        {
            double q[8], dq[8];
            std::size_t n = 0;
            check(kpmp_state_joints(state, q, dq, 8, &n), "joints");
            q[0] += shift;
            check(kpmp_state_set_joints(state, q, nullptr, n), "set joints");
        }
        else
        {
            kpmp_pose p;
            check(kpmp_state_robot(state, &p, nullptr), "robot");
            p.y += shift;
            check(kpmp_state_set_robot(state, &p, nullptr), "set robot");
        }
        kpmp_pose o;
        check(kpmp_state_object(state, 0, &o, nullptr, nullptr), "object");
        o.x -= shift;
        check(kpmp_state_set_object(state, 0, &o, nullptr), "set object");
        goal.struct_size = sizeof goal;
        if (kpmp_scene_place_count(scene) > 0 && kpmp_scene_goal(scene, &goal) != KPMP_OK)
            goal.struct_size = 0;  // objects to place alone: the scene's goal stands (no goal for the tool to move)
        else
        {
            check(kpmp_scene_goal(scene, &goal), "goal");
            goal.y += goal.object ? 0.0 : shift;
        }
        return state;
    }
    /// What the machine itself gives a timed wait: the caller's thread waits `budgetMs` on a
    /// condition variable with a deadline (as kpmp_query_advance does) while another thread
    /// computes (as the search does), `calls` times; the largest such wait bounds what any call
    /// with that budget can promise here, whatever kpmp does.
    void machineWait(double budgetMs, std::size_t calls)
    {
        std::atomic<bool> stop{false};
        std::thread busy([&] {
            volatile double x = 1.0;
            while (!stop.load(std::memory_order_relaxed))
                for (int i = 0; i < 1000; ++i)
                    x = x * 1.0000001 + 1e-9;
        });
        std::mutex m;
        std::condition_variable never;
        std::vector<double> waits;
        waits.reserve(calls);
        for (std::size_t k = 0; k < calls; ++k)
        {
            std::unique_lock<std::mutex> lock(m);
            const auto t0 = clock_type::now();
            never.wait_until(lock, t0 + std::chrono::duration_cast<clock_type::duration>(
                                              std::chrono::duration<double, std::milli>(budgetMs)),
                             [] { return false; });
            waits.push_back(msSince(t0));
        }
        stop = true;
        busy.join();
        std::printf("The machine's own timed wait, for comparison: %zu waits of %.1f ms on a condition variable "
                    "beside a busy thread: median %.3f, p99 %.3f, largest %.3f ms\n\n",
                    calls, budgetMs, quantile(waits, 0.5), quantile(waits, 0.99), quantile(waits, 1.0));
    }
}  // namespace

int main(int argc, char **argv)
{
    int seeds = 10;
    int bestEvery = 15;  // frames between kpmp_query_best calls; 0: never
    double budgetMs = 4.0;
    std::size_t maxPropagations = 200000;
    std::vector<std::string> scenes;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "--seeds" && i + 1 < argc)
            seeds = std::atoi(argv[++i]);
        else if (a == "--best-every" && i + 1 < argc)
            bestEvery = std::atoi(argv[++i]);
        else if (a == "--budget-ms" && i + 1 < argc)
            budgetMs = std::atof(argv[++i]);
        else if (a == "--max-propagations" && i + 1 < argc)
            maxPropagations = static_cast<std::size_t>(std::atoll(argv[++i]));
        else
            scenes.push_back(a);
    }
    if (scenes.empty())
        scenes = {"scenes/holonomic-push.json", "scenes/car-push.json", "scenes/arm-push.json"};

    // A game loop: one kpmp_query_advance per frame with the budget, kpmp_query_best every
    // `bestEvery` frames (a game drawing the plan so far), then finish and destroy; every call a
    // host makes is timed, by kind.
    std::printf("# 1. a game loop: begin, kpmp_query_advance(query, 0, %.1f ms) per frame until the query ends "
                "(best every %d frames), finish, destroy; %d seeds, work budget %zu\n\n",
                budgetMs, bestEvery, seeds, maxPropagations);
    std::printf("| scene | mode | solved | calls | advance median ms | advance p99 ms | advance largest ms | "
                "last advance largest ms | best largest ms | finish largest ms | destroy largest ms | "
                "every call p99 ms | every call largest ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<double> all, allBest, allDestroy;
    for (const std::string &path : scenes)
    {
        kpmp_scene *scene = nullptr;
        check(kpmp_scene_load_file(&scene, path.c_str()), path.c_str());
        for (kpmp_mode mode : {KPMP_MODE_KAPPA, KPMP_MODE_PLAIN})
        {
            std::vector<double> advances, last, best, finish, destroy, every;
            int solved = 0;
            for (int s = 1; s <= seeds; ++s)
            {
                kpmp_planner *planner = makePlanner(scene, mode, static_cast<uint32_t>(s), maxPropagations);
                auto t0 = clock_type::now();
                kpmp_query *query = nullptr;
                check(kpmp_query_begin(&query, planner, nullptr, nullptr), "query");
                every.push_back(msSince(t0));
                kpmp_query_status status = KPMP_QUERY_RUNNING;
                for (int frame = 1; status == KPMP_QUERY_RUNNING; ++frame)
                {
                    t0 = clock_type::now();
                    check(kpmp_query_advance(query, 0, budgetMs, &status), "advance");
                    advances.push_back(msSince(t0));
                    every.push_back(advances.back());
                    if ((bestEvery > 0 && frame % bestEvery == 0) || status != KPMP_QUERY_RUNNING)
                    {
                        kpmp_solution *sofar = nullptr;
                        t0 = clock_type::now();
                        const kpmp_status st = kpmp_query_best(query, &sofar);
                        best.push_back(msSince(t0));
                        every.push_back(best.back());
                        if (st == KPMP_OK)
                            kpmp_solution_destroy(sofar);
                    }
                }
                last.push_back(advances.back());
                solved += status == KPMP_QUERY_SOLVED;
                kpmp_solution *result = nullptr;
                t0 = clock_type::now();
                check(kpmp_query_finish(query, &result), "finish");
                finish.push_back(msSince(t0));
                every.push_back(finish.back());
                kpmp_solution_destroy(result);
                t0 = clock_type::now();
                kpmp_query_destroy(query);
                destroy.push_back(msSince(t0));
                every.push_back(destroy.back());
                kpmp_planner_destroy(planner);
            }
            all.insert(all.end(), every.begin(), every.end());
            allBest.insert(allBest.end(), best.begin(), best.end());
            allDestroy.insert(allDestroy.end(), destroy.begin(), destroy.end());
            std::printf("| %s | %s | %d/%d | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
                        kpmp_scene_name(scene), kpmp_mode_name(mode), solved, seeds, every.size(),
                        quantile(advances, 0.5), quantile(advances, 0.99), quantile(advances, 1.0),
                        quantile(last, 1.0), quantile(best, 1.0), quantile(finish, 1.0), quantile(destroy, 1.0),
                        quantile(every, 0.99), quantile(every, 1.0));
        }
        kpmp_scene_destroy(scene);
    }
    std::printf("| all | | | %zu | | | | | %.3f | | %.3f | %.3f | %.3f |\n\n", all.size(), quantile(allBest, 1.0),
                quantile(allDestroy, 1.0), quantile(all, 0.99), quantile(all, 1.0));
    machineWait(budgetMs, all.size());

    std::printf("# 2. replanning from a changed state and goal (kappa, work budget %zu), per seed side by side\n\n",
                maxPropagations);
    std::printf("| scene | derive ms (no file I/O) | load from JSON text ms | search ms | begin+finish ms | "
                "begin+finish - search ms | the same, 1-propagation search: replan - solve ms |\n"
                "|---|---|---|---|---|---|---|\n");
    for (const std::string &path : scenes)
    {
        kpmp_scene *scene = nullptr;
        check(kpmp_scene_load_file(&scene, path.c_str()), path.c_str());
        std::vector<double> derive, load, search, query, extra, tinySolve, tinyQuery, overhead;
        for (int s = 1; s <= seeds; ++s)
        {
            kpmp_goal goal;
            kpmp_state *state = changedState(scene, goal, static_cast<uint32_t>(s));
            // The derived scene, timed alone; the same scene from its file text (what replanning cost before).
            auto t0 = clock_type::now();
            kpmp_scene *derived = nullptr;
            check(kpmp_scene_derive(&derived, state, goal.struct_size ? &goal : nullptr), "derive");
            derive.push_back(msSince(t0));
            char *json = nullptr;
            check(kpmp_scene_json(derived, &json), "scene json");
            t0 = clock_type::now();
            kpmp_scene *loaded = nullptr;
            check(kpmp_scene_load_string(&loaded, json, std::strlen(json), nullptr), "load");
            load.push_back(msSince(t0));
            kpmp_string_free(json);
            kpmp_scene_destroy(loaded);
            // The search on the derived scene, and the whole replan (derive inside begin) with the same seed,
            // in turn first and second (the one run first pays for a cold allocator).
            kpmp_planner *onDerived = makePlanner(derived, KPMP_MODE_KAPPA, static_cast<uint32_t>(s), maxPropagations);
            kpmp_planner *planner = makePlanner(scene, KPMP_MODE_KAPPA, static_cast<uint32_t>(s), maxPropagations);
            kpmp_solution *solution = nullptr;
            for (int turn = 0; turn < 2; ++turn)
            {
                if ((turn + s) % 2 == 0)
                {
                    t0 = clock_type::now();
                    check(kpmp_planner_solve(onDerived, &solution), "solve");
                    search.push_back(msSince(t0));
                }
                else
                {
                    t0 = clock_type::now();
                    kpmp_query *q = nullptr;
                    check(kpmp_query_begin(&q, planner, state, goal.struct_size ? &goal : nullptr), "query");
                    check(kpmp_query_finish(q, &solution), "finish");
                    query.push_back(msSince(t0));
                    kpmp_query_destroy(q);
                }
                kpmp_solution_destroy(solution);
            }
            extra.push_back(query.back() - search.back());
            kpmp_planner_destroy(planner);
            kpmp_planner_destroy(onDerived);
            // The same with a search of one propagation: what a replan adds to a search, without its noise.
            onDerived = makePlanner(derived, KPMP_MODE_KAPPA, static_cast<uint32_t>(s), 1);
            planner = makePlanner(scene, KPMP_MODE_KAPPA, static_cast<uint32_t>(s), 1);
            for (int turn = 0; turn < 2; ++turn)
            {
                t0 = clock_type::now();
                if ((turn + s) % 2 == 0)
                {
                    check(kpmp_planner_solve(onDerived, &solution), "solve");
                    tinySolve.push_back(msSince(t0));
                }
                else
                {
                    kpmp_query *q = nullptr;
                    check(kpmp_query_begin(&q, planner, state, goal.struct_size ? &goal : nullptr), "query");
                    check(kpmp_query_finish(q, &solution), "finish");
                    kpmp_query_destroy(q);
                    tinyQuery.push_back(msSince(t0));
                }
                kpmp_solution_destroy(solution);
            }
            overhead.push_back(tinyQuery.back() - tinySolve.back());
            kpmp_planner_destroy(planner);
            kpmp_planner_destroy(onDerived);
            kpmp_scene_destroy(derived);
            kpmp_state_destroy(state);
        }
        std::printf("| %s | %.3f | %.3f | %.1f | %.1f | %.3f | %.3f |\n", kpmp_scene_name(scene),
                    quantile(derive, 0.5), quantile(load, 0.5), quantile(search, 0.5), quantile(query, 0.5),
                    quantile(extra, 0.5), quantile(overhead, 0.5));
        kpmp_scene_destroy(scene);
    }
    std::printf("\n(medians over the seeds; the machine is shared: compare within a row)\n");
    return 0;
}
