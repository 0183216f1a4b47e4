// kpmp bench: every combination of scenes, planners, modes and seeds, run in
// parallel, written as OMPL benchmark logs, a CSV, a summary and SVG charts.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench_runner.hpp"
#include "cli_common.hpp"
#include "reports.hpp"
#include "run_store.hpp"

namespace cli
{
    namespace
    {
        std::vector<std::string> splitList(const std::string &text)
        {
            std::vector<std::string> out;
            std::stringstream in(text);
            for (std::string item; std::getline(in, item, ',');)
                if (!item.empty())
                    out.push_back(item);
            return out;
        }

        /// A scene name safe as a file name.
        std::string fileStem(const std::string &name)
        {
            std::string out;
            for (char c : name)
                out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
            return out.empty() ? "scene" : out;
        }
    }  // namespace

    namespace
    {
        /// Every report of a campaign (or a shard, or merged shards) into s.out.
        int writeReports(const bench::Settings &s, const std::vector<bench::RunResult> &results, double total)
        {
            int failures = 0;
            for (const bench::RunResult &r : results)
                if (!r.ok)
                {
                    ++failures;
                    std::fprintf(stderr, "kpmp bench: %s %s seed %u: %s\n",
                                 bench::label(r.spec.mode, r.spec.planner).c_str(), s.sceneNames[r.spec.scene].c_str(),
                                 r.spec.seed, r.error.c_str());
                }
            std::error_code ec;
            std::filesystem::create_directories(s.out, ec);
            const std::string dir = s.out + "/";
            bench::writeCsv(dir + "runs.csv", s, results);
            bench::writeRuns(dir + "runs.json", s, results, total);
            for (std::size_t sc = 0; sc < s.sceneNames.size(); ++sc)
            {
                const std::string stem = dir + fileStem(s.sceneNames[sc]);
                bench::writeOmplLog(stem + ".log", sc, s, results, total);
                bench::writeBarChart(
                    stem + "-power.svg", "Average power P of solved runs", "P (W)", s, results, sc,
                    [](const std::vector<const bench::RunResult *> &runs) { return bench::meanPowerOfSolved(runs); },
                    [](const std::vector<const bench::RunResult *> &runs) {
                        std::vector<double> v;
                        for (const bench::RunResult *r : runs)
                            if (r->m.solved)
                                v.push_back(r->m.power);
                        return v;
                    });
                bench::writeBarChart(stem + "-time.svg", "Median planning time", "planning time (s)", s, results, sc,
                                     bench::medianTime, [](const std::vector<const bench::RunResult *> &runs) {
                                         std::vector<double> v;
                                         for (const bench::RunResult *r : runs)
                                             v.push_back(r->m.planning_time_s);
                                         return v;
                                     });
                bench::writeBarChart(stem + "-success.svg", "Success rate (solved and replayed)", "runs (%)", s,
                                     results, sc, bench::successRate);
                bench::writePowerAlongPathChart(stem + "-power-along-path.svg", s, results, sc);
            }
            const std::string table = bench::summaryTable(s, results);
            std::ofstream(dir + "summary.md") << table;
            std::printf("%s", table.c_str());
            std::printf("%zu runs in %.1f s on %d threads%s; results in %s\n", results.size(), total, s.threads,
                        s.shards > 1 ? (", shard " + std::to_string(s.shard) + "/" + std::to_string(s.shards)).c_str()
                                     : "",
                        s.out.c_str());
            return failures;
        }

        /// The campaign's exit status (kpmp bench --help): 2 when a run failed with an error, 1
        /// when every run answered but some did not solve, 0 when every run solved.
        int exitCode(int failures, const std::vector<bench::RunResult> &results)
        {
            if (failures)
                return kExitBadInput;
            std::size_t unsolved = 0;
            for (const bench::RunResult &r : results)
                unsolved += !r.m.exact;
            if (unsolved)
                std::fprintf(stderr, "kpmp bench: %zu of %zu runs did not solve\n", unsolved, results.size());
            return unsolved ? kExitUnsolved : kExitSolved;
        }

        /// --merge: the shards' runs.json joined, in campaign order, into one set of reports.
        int mergeShards(bench::Settings s)
        {
            std::vector<bench::RunResult> results;
            double seconds = 0.0;
            bench::Settings merged;
            for (const std::string &dir : s.merge)
            {
                std::string error;
                if (!bench::readRuns(dir + "/runs.json", merged, results, seconds, error))
                    return usageError("--merge: " + error);
            }
            std::sort(results.begin(), results.end(),
                      [](const bench::RunResult &a, const bench::RunResult &b) { return a.index < b.index; });
            for (std::size_t k = 1; k < results.size(); ++k)
                if (results[k].index == results[k - 1].index)
                    return usageError("--merge: run " + std::to_string(results[k].index) + " is in two shards");
            const std::size_t expected = merged.sceneNames.size() * merged.modes.size() * merged.planners.size() *
                                         static_cast<std::size_t>(merged.runs);
            if (results.size() != expected)
            {
                // Name what is missing: the shards none of the folders holds (a shard's runs are
                // the campaign's indices k with k % N == K - 1), else the runs.
                std::vector<char> present(expected, 0), shardSeen(merged.shards + 1, 0);
                for (const bench::RunResult &r : results)
                    if (r.index < expected)
                        present[r.index] = 1;
                std::string missing;
                std::size_t absent = 0;
                for (std::size_t k = 0; k < expected; ++k)
                    if (present[k])
                        shardSeen[k % merged.shards + 1] = 1;
                    else
                        ++absent;
                for (std::size_t k = 1; k <= merged.shards; ++k)
                    if (!shardSeen[k])
                        missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(merged.shards);
                return usageError("--merge: " + std::to_string(absent) + " of the campaign's " +
                                  std::to_string(expected) + " runs are in none of the folders given" +
                                  (missing.empty() ? std::string(" (runs missing from a shard)")
                                                   : "; missing shard" + std::string(missing.find(',') == std::string::npos ? " " : "s ") + missing));
            }
            merged.out = s.out;
            merged.threads = s.threads;
            return exitCode(writeReports(merged, results, seconds), results);
        }
    }  // namespace

    int benchCommand(const std::vector<std::string> &args)
    {
        bench::Settings s;
        bool resume = false;
        s.planners = {"rrt", "kpiece", "sycloprrt"};
        s.modes = {"kappa", "plain", "plain-narrow"};
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            const bool hasValue = i + 1 < args.size();
            double d = 0.0;
            long long n = 0;
            if (a == "--planners" && hasValue)
                s.planners = splitList(args[++i]);
            else if (a == "--modes" && hasValue)
                s.modes = splitList(args[++i]);
            else if (a == "--runs" && hasValue && parseWhole(args[i + 1].c_str(), 1, 100000, n))
                s.runs = static_cast<int>(n), ++i;
            else if (a == "--time-limit" && hasValue && parseNumber(args[i + 1].c_str(), d) && d > 0.0 && d <= 86400)
                s.timeLimit = d, ++i;
            else if (a == "--max-propagations" && hasValue && parseWhole(args[i + 1].c_str(), 1, 1000000000000LL, n))
                s.maxPropagations = static_cast<std::size_t>(n), ++i;
            else if (a == "--param" && hasValue)
            {
                std::string key;
                if (!parseParam(args[++i], key, d))
                    return usageError("--param needs KEY=VALUE with a number (kpmp planners lists the keys)");
                s.params.emplace_back(key, d);
            }
            else if (a == "--seed" && hasValue && parseWhole(args[i + 1].c_str(), 1, 4294967295LL - 100000, n))
                s.seed = static_cast<std::uint32_t>(n), ++i;
            else if (a == "--threads" && hasValue && parseWhole(args[i + 1].c_str(), 1, 256, n))
                s.threads = static_cast<int>(n), ++i;
            else if (a == "--search-threads" && hasValue && parseWhole(args[i + 1].c_str(), 1, 256, n))
                s.searchThreads = static_cast<unsigned>(n), ++i;
            else if (a == "--shortcut-budget" && hasValue && parseWhole(args[i + 1].c_str(), 1, 1000000000000LL, n))
                s.shortcutBudget = n, ++i;
            else if (a == "--resume")
                resume = true;
            else if (a == "--no-shortcut")
                s.shortcutBudget = -1;
            else if (a == "--shortcut-cost" && hasValue)
            {
                if (!parseShortcutCost(args[++i], s.shortcutCost))
                    return usageError("--shortcut-cost needs duration, power or balanced");
            }
            else if (a == "--robustness" && hasValue && parseWhole(args[i + 1].c_str(), 1, 100000, n))
                s.robustnessWorlds = static_cast<std::size_t>(n), ++i;
            else if (a == "--uncertainty" && hasValue)
            {
                s.uncertainty = args[++i];
                if (!s.uncertainty.empty() && s.uncertainty[0] == '@' && !readFile(s.uncertainty.substr(1), s.uncertainty))
                    return usageError("--uncertainty: cannot open " + args[i].substr(1));
            }
            else if (a == "--out" && hasValue)
                s.out = args[++i];
            else if (a == "--shard" && hasValue)
            {
                const std::string v = args[++i];
                const std::size_t slash = v.find('/');
                long long k = 0, of = 0;
                if (slash == std::string::npos || !parseWhole(v.substr(0, slash).c_str(), 1, 100000, k) ||
                    !parseWhole(v.substr(slash + 1).c_str(), 1, 100000, of) || k > of)
                    return usageError("--shard needs K/N with 1 <= K <= N");
                s.shard = static_cast<std::size_t>(k);
                s.shards = static_cast<std::size_t>(of);
            }
            else if (a == "--merge")
            {
                while (i + 1 < args.size() && !(args[i + 1].size() > 1 && args[i + 1][0] == '-'))
                    s.merge.push_back(args[++i]);
                if (s.merge.empty())
                    return usageError("--merge needs the folders of the shards to join");
            }
            else if (!a.empty() && a[0] == '-')
                return usageError("bench: bad or incomplete option " + a);
            else
                s.scenePaths.push_back(a);
        }
        if (s.out.empty())
            return usageError("bench needs --out DIR");
        if (!s.merge.empty())
            return resume ? usageError("--resume goes on with a campaign; --merge joins finished shards") : mergeShards(s);
        if (s.scenePaths.empty())
            return usageError("bench needs at least one SCENE");
        for (const std::string &m : s.modes)
        {
            kpmp_mode mode;
            if (m == "scene" || kpmp_mode_from_name(m.c_str(), &mode) != KPMP_OK)
                return usageError("--modes: \"" + m + "\" is not kappa, plain, plain-narrow or kappa-first");
        }
        if (s.planners.empty() || s.modes.empty())
            return usageError("--planners and --modes need at least one name each");

        std::vector<kpmp_scene *> owned;
        std::vector<const kpmp_scene *> scenes;
        const auto release = [&owned] {
            for (kpmp_scene *sc : owned)
                kpmp_scene_destroy(sc);
        };
        for (const std::string &path : s.scenePaths)
        {
            kpmp_scene *scene = nullptr;
            const kpmp_status st = kpmp_scene_load_file(&scene, path.c_str());
            if (st != KPMP_OK)
            {
                release();
                return libraryError(st, path);
            }
            owned.push_back(scene);
            scenes.push_back(scene);
            const std::string name = kpmp_scene_name(scene);
            for (std::size_t k = 0; k < s.sceneNames.size(); ++k)
                if (fileStem(s.sceneNames[k]) == fileStem(name))
                {
                    release();
                    return usageError("two scenes are named \"" + name + "\" (" + s.scenePaths[k] + " and " + path +
                                      "): their logs and charts would overwrite each other; give one another "
                                      "\"name\" (kpmp generate --name NAME)");
                }
            s.sceneNames.push_back(name);
        }
        // A bad planner name fails here, before any run starts.
        for (const std::string &planner : s.planners)
        {
            kpmp_planner_def def;
            kpmp_planner_def_default(&def);
            def.planner = planner.c_str();
            kpmp_planner *p = nullptr;
            const kpmp_status st = kpmp_planner_create(&p, scenes[0], &def);
            kpmp_planner_destroy(p);
            if (st != KPMP_OK)
            {
                release();
                return libraryError(st);
            }
        }
        std::error_code ec;
        std::filesystem::create_directories(s.out, ec);
        if (ec)
        {
            release();
            return usageError("--out: cannot create " + s.out + ": " + ec.message());
        }

        std::vector<bench::RunSpec> specs;
        std::vector<std::size_t> indices;  // each spec's place in the whole campaign
        std::size_t index = 0;
        for (std::size_t sc = 0; sc < scenes.size(); ++sc)
            for (const std::string &mode : s.modes)
                for (const std::string &planner : s.planners)
                    for (int r = 0; r < s.runs; ++r, ++index)
                        if (s.shards <= 1 || index % s.shards == s.shard - 1)
                        {
                            specs.push_back({sc, planner, mode, s.seed + static_cast<std::uint32_t>(r)});
                            indices.push_back(index);
                        }
        // Every run goes into the journal as it ends; --resume takes the runs it holds and runs the rest.
        const std::string journalPath = s.out + "/runs.journal";
        std::vector<bench::RunResult> resumed;
        double before = 0.0;  // s the campaign ran before this session
        if (resume)
        {
            std::string error;
            if (!bench::readJournal(journalPath, s, resumed, before, error))
            {
                release();
                return usageError("--resume: " + error);
            }
            // A run of the journal counts once (a journal written twice over holds it twice).
            std::vector<char> have(index, 0);
            std::vector<bench::RunResult> unique;
            for (bench::RunResult &r : resumed)
                if (r.index < index && !have[r.index])
                {
                    have[r.index] = 1;
                    unique.push_back(std::move(r));
                }
            resumed.swap(unique);
            std::vector<bench::RunSpec> rest;
            std::vector<std::size_t> restIndices;
            for (std::size_t k = 0; k < specs.size(); ++k)
                if (!have[indices[k]])
                {
                    rest.push_back(specs[k]);
                    restIndices.push_back(indices[k]);
                }
            std::fprintf(stderr, "kpmp bench: %zu of %zu runs in the journal, %zu to run\n", specs.size() - rest.size(),
                         specs.size(), rest.size());
            specs.swap(rest);
            indices.swap(restIndices);
        }
        bench::Journal journal(journalPath, s, resume);
        if (!journal.open())
        {
            release();
            return usageError("--out: cannot write " + journalPath);
        }
        const auto t0 = std::chrono::steady_clock::now();
        const auto campaignSeconds = [&] {
            return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        };
        std::vector<bench::RunResult> results =
            bench::runAll(specs, scenes, s, [&](std::size_t k, bench::RunResult &r) {
                r.index = indices[k];
                journal.add(r, campaignSeconds());
            });
        const double total = campaignSeconds();
        if (resume)
        {
            for (bench::RunResult &r : resumed)  // none of them was run again
                results.push_back(std::move(r));
            std::sort(results.begin(), results.end(),
                      [](const bench::RunResult &a, const bench::RunResult &b) { return a.index < b.index; });
        }
        const int failures = writeReports(s, results, total);
        release();
        return exitCode(failures, results);
    }
}  // namespace cli
