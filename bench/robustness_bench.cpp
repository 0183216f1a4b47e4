// Plans that survive a different world, over the C ABI (docs/metrics.md "Robustness",
// docs/robustness.md). For each scene and seed, in turn, side by side:
// the nominal plan (robust.particles 0) and a robust plan for each K of --particles,
// each played in W fresh worlds drawn from the uncertainty (a seed of their own, never
// the planning worlds'). Prints, per scene and K: plans solved, median planning time and
// its ratio to the nominal planner's, and the plans' success in the fresh worlds (mean,
// least, how many reach the target share), besides reaching the goal with rules broken, and
// the median time the solved plans spent shortcutting after the search (not in the planning time).
//
//   build/bench/robustness_bench --uncertainty FILE [--seeds N] [--time-limit S] [--worlds W]
//       [--particles K1,K2,...] [--share p] [--target t] [--planner NAME] [--mode M] SCENE...
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "bench_files.hpp"
#include "kpmp/kpmp.h"

namespace
{
    void check(kpmp_status st, const char *what)
    {
        if (st != KPMP_OK)
        {
            std::fprintf(stderr, "robustness_bench: %s: %s: %s\n", what, kpmp_status_name(st), kpmp_last_error());
            std::exit(2);
        }
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    struct Run
    {
        bool solved = false;
        double time = 0.0;             ///< planning time, s (the limit when unsolved)
        double shortcut = 0.0;         ///< shortcutting after the search, s (0 when unsolved)
        double share = 0.0;            ///< fresh worlds that succeed (0 without a plan)
        double reached = 0.0;          ///< fresh worlds that reach the goal, rules broken or not
        double planned = 0.0;          ///< robust plans: the share of their planning worlds
    };

    struct Options
    {
        int seeds = 10;
        double timeLimit = 60.0;
        std::size_t worlds = 200;
        std::vector<int> particles{8};
        double share = 0.9, target = 0.9;
        std::string planner = "kpiece", mode = "kappa", uncertainty;
        std::vector<std::string> scenes;
    };

    Run plan(const kpmp_scene *scene, const Options &o, int particles, uint32_t seed)
    {
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        def.planner = o.planner.c_str();
        check(kpmp_mode_from_name(o.mode.c_str(), &def.mode), "mode");
        def.seed = seed;
        def.time_limit_s = o.timeLimit;
        kpmp_planner *p = nullptr;
        check(kpmp_planner_create(&p, scene, &def), "planner");
        check(kpmp_planner_set_uncertainty(p, o.uncertainty.c_str()), "uncertainty");
        if (particles > 0)
        {
            check(kpmp_planner_set_param(p, "robust.particles", particles), "robust.particles");
            check(kpmp_planner_set_param(p, "robust.success_share", o.share), "robust.success_share");
        }
        kpmp_solution *s = nullptr;
        check(kpmp_planner_solve(p, &s), "solve");
        kpmp_metrics m;
        m.struct_size = sizeof m;
        check(kpmp_solution_metrics(s, &m), "metrics");
        Run r;
        r.solved = m.solved != 0;
        r.time = m.planning_time_s;
        r.shortcut = m.shortcut_time_s;
        if (r.solved)
        {
            // Fresh worlds: a seed of their own (the planning worlds are drawn from a seed derived otherwise).
            kpmp_robustness rb;
            rb.struct_size = sizeof rb;
            check(kpmp_solution_robustness(s, o.uncertainty.c_str(), o.worlds, 1000u + seed, &rb), "robustness");
            r.share = rb.success_share;
            r.reached = static_cast<double>(rb.reached_goal) / static_cast<double>(rb.samples);
            if (particles > 0)
            {
                char *json = nullptr;
                check(kpmp_solution_json(s, 0, &json), "json");
                const char *at = std::strstr(json, "\"planned_share\":");
                r.planned = at ? std::atof(at + std::strlen("\"planned_share\":")) : 0.0;
                kpmp_string_free(json);
            }
        }
        kpmp_solution_destroy(s);
        kpmp_planner_destroy(p);
        return r;
    }

    std::vector<int> parseList(const char *text)
    {
        std::vector<int> out;
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ','))
            out.push_back(std::atoi(item.c_str()));
        return out;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options o;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const bool v = i + 1 < argc;
        if (a == "--seeds" && v)
            o.seeds = std::atoi(argv[++i]);
        else if (a == "--time-limit" && v)
            o.timeLimit = std::atof(argv[++i]);
        else if (a == "--worlds" && v)
            o.worlds = static_cast<std::size_t>(std::atoll(argv[++i]));
        else if (a == "--particles" && v)
            o.particles = parseList(argv[++i]);
        else if (a == "--share" && v)
            o.share = std::atof(argv[++i]);
        else if (a == "--target" && v)
            o.target = std::atof(argv[++i]);
        else if (a == "--planner" && v)
            o.planner = argv[++i];
        else if (a == "--mode" && v)
            o.mode = argv[++i];
        else if (a == "--uncertainty" && v)
        {
            if (!bench::readTextFile(argv[++i], o.uncertainty))
            {
                std::fprintf(stderr, "robustness_bench: cannot open %s\n", argv[i]);
                return 2;
            }
        }
        else if (!a.empty() && a[0] == '-')
        {
            std::fprintf(stderr, "robustness_bench: unknown option %s\n", a.c_str());
            return 2;
        }
        else
            o.scenes.push_back(a);
    }
    if (o.scenes.empty() || o.uncertainty.empty())
    {
        std::fprintf(stderr, "usage: robustness_bench --uncertainty FILE [--seeds N] [--time-limit S] [--worlds W] "
                             "[--particles K,...] [--share p] [--target t] [--planner NAME] [--mode M] SCENE...\n");
        return 2;
    }
    std::printf("robustness: %s-%s, %d seeds, %.0f s per plan, each solved plan played in %zu fresh worlds; robust "
                "plans need %.2f of their K + 1 worlds; a plan 'holds' at %.0f %% of the fresh worlds\n\n",
                o.mode.c_str(), o.planner.c_str(), o.seeds, o.timeLimit, o.worlds, o.share, 100.0 * o.target);
    std::printf("| scene | K | solved | median time s | time ratio | mean success %% | least %% | plans holding | "
                "mean reached %% | mean planned %% | median shortcut s |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string &path : o.scenes)
    {
        kpmp_scene *scene = nullptr;
        check(kpmp_scene_load_file(&scene, path.c_str()), path.c_str());
        std::vector<int> ks{0};
        ks.insert(ks.end(), o.particles.begin(), o.particles.end());
        std::vector<std::vector<Run>> runs(ks.size());
        for (int seed = 1; seed <= o.seeds; ++seed)
            for (std::size_t k = 0; k < ks.size(); ++k)  // side by side, seed by seed
            {
                runs[k].push_back(plan(scene, o, ks[k], static_cast<uint32_t>(seed)));
                const Run &r = runs[k].back();
                std::fprintf(stderr, "%s seed %d K %d: %s %.2f s, %.1f %% of fresh worlds\n", kpmp_scene_name(scene),
                             seed, ks[k], r.solved ? "solved" : "unsolved", r.time, 100.0 * r.share);
            }
        std::vector<double> nominalTimes;
        for (const Run &r : runs[0])
            nominalTimes.push_back(r.time);
        const double nominalMedian = median(nominalTimes);
        for (std::size_t k = 0; k < ks.size(); ++k)
        {
            std::vector<double> times, shortcuts;
            double share = 0.0, reached = 0.0, planned = 0.0, least = 1.0;
            int solved = 0, holding = 0;
            for (const Run &r : runs[k])
            {
                times.push_back(r.time);
                if (r.solved)
                    shortcuts.push_back(r.shortcut);
                solved += r.solved ? 1 : 0;
                holding += r.solved && r.share >= o.target ? 1 : 0;
                share += r.share;
                reached += r.reached;
                planned += r.planned;
                least = std::min(least, r.share);
            }
            const double n = static_cast<double>(runs[k].size());
            std::printf("| %s | %d | %d/%zu | %.3f | %.1f | %.1f | %.1f | %d/%zu | %.1f | %s | %.3f |\n",
                        kpmp_scene_name(scene), ks[k], solved, runs[k].size(), median(times),
                        median(times) / nominalMedian, 100.0 * share / n, 100.0 * least, holding, runs[k].size(),
                        100.0 * reached / n,
                        ks[k] > 0 ? std::to_string(static_cast<int>(100.0 * planned / n + 0.5)).c_str() : "-",
                        median(shortcuts));
        }
        kpmp_scene_destroy(scene);
    }
    return 0;
}
