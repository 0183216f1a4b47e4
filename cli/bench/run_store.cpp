// runs.json: every run of a campaign (or of one shard of it) with the
// campaign's settings, so shards run on other machines can be merged into one
// set of reports (kpmp bench --merge); runs.journal: the same runs, one line each
// as it ends, so a campaign cut short goes on (kpmp bench --resume).
#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "run_fields.hpp"
#include "run_store.hpp"

namespace cli::bench
{
    using nlohmann::json;

    namespace
    {
        json settingsJson(const Settings &s)
        {
            return {{"scenes", s.sceneNames}, {"scene_paths", s.scenePaths}, {"planners", s.planners},
                    {"modes", s.modes},       {"runs", s.runs},               {"time_limit", s.timeLimit},
                    {"seed", s.seed},         {"max_propagations", s.maxPropagations},
                    {"shortcut_cost", kpmp_shortcut_cost_name(s.shortcutCost)},
                    {"shortcut_budget", s.shortcutBudget},
                    {"robustness_worlds", s.robustnessWorlds},
                    {"uncertainty", s.uncertainty},
                    {"shard", s.shard},           {"shards", s.shards},
                    {"params", s.params},         {"search_threads", s.searchThreads}};
        }

        json runJson(const RunResult &r)
        {
            json j = {{"index", r.index},   {"scene", r.spec.scene}, {"planner", r.spec.planner},
                      {"mode", r.spec.mode}, {"seed", r.spec.seed},  {"ok", r.ok},
                      {"error", r.error},    {"step_power", r.stepPower}, {"step_duration_s", r.stepDuration}};
            for (const RunField &f : runFields())
                j[f.key] = f.value(r);
            return j;
        }

        RunResult runFrom(const json &j)
        {
            RunResult r;
            r.index = j.at("index").get<std::size_t>();
            r.spec = {j.at("scene").get<std::size_t>(), j.at("planner").get<std::string>(),
                      j.at("mode").get<std::string>(), j.at("seed").get<std::uint32_t>()};
            r.ok = j.at("ok");
            r.error = j.at("error");
            r.m.struct_size = sizeof r.m;
            for (const RunField &f : runFields())
                if (j.contains(f.key) || std::string(f.key).rfind("robust_", 0) != 0)  // 0.5's runs have none
                    f.set(r, j.at(f.key).get<double>());
            r.stepPower = j.at("step_power").get<std::vector<double>>();
            r.stepDuration = j.at("step_duration_s").get<std::vector<double>>();
            return r;
        }

        /// Reads `g` (a runs file's settings) into `s`; when `s` has scenes already, checks that
        /// `g` is of the same campaign and names what differs (`what`: "a shard", "a journal").
        bool settingsFrom(const json &g, Settings &s, const std::string &path, const char *what, std::string &error)
        {
            Settings read = s;
            read.sceneNames = g.at("scenes").get<std::vector<std::string>>();
            read.scenePaths = g.at("scene_paths").get<std::vector<std::string>>();
            read.planners = g.at("planners").get<std::vector<std::string>>();
            read.modes = g.at("modes").get<std::vector<std::string>>();
            read.runs = g.at("runs").get<int>();
            read.timeLimit = g.at("time_limit").get<double>();
            read.seed = g.at("seed").get<std::uint32_t>();
            read.maxPropagations = g.at("max_propagations").get<std::size_t>();
            const std::string cost = g.value("shortcut_cost", "duration");  // 0.2's runs.json has none
            if (!parseShortcutCost(cost, read.shortcutCost))
            {
                error = path + ": settings.shortcut_cost \"" + cost + "\" is not duration, power or balanced";
                return false;
            }
            read.shortcutBudget = g.value("shortcut_budget", 0LL);
            read.robustnessWorlds = g.value("robustness_worlds", std::size_t{0});
            read.uncertainty = g.value("uncertainty", std::string());
            read.shards = g.value("shards", std::size_t{1});  // 0.6's runs.json has none
            read.shard = g.value("shard", std::size_t{0});
            // 0.6's first runs.json have neither: no --param, one search a run.
            read.params = g.value("params", std::vector<std::pair<std::string, double>>{});
            read.searchThreads = g.value("search_threads", 1u);
            if (!s.sceneNames.empty())
            {
                // Name every setting that differs from the campaign's.
                std::string differ;
                const auto compare = [&differ](bool same, const char *name) {
                    if (!same)
                        differ += (differ.empty() ? "" : ", ") + std::string(name);
                };
                compare(read.sceneNames == s.sceneNames, "scenes");
                compare(read.planners == s.planners, "planners");
                compare(read.modes == s.modes, "modes");
                compare(read.runs == s.runs, "runs");
                compare(read.seed == s.seed, "seed");
                compare(read.timeLimit == s.timeLimit && read.maxPropagations == s.maxPropagations, "limits");
                compare(read.shortcutCost == s.shortcutCost && read.shortcutBudget == s.shortcutBudget,
                        "shortcutting");
                compare(read.robustnessWorlds == s.robustnessWorlds && read.uncertainty == s.uncertainty,
                        "robustness");
                compare(read.shards == s.shards && (std::string(what) != "a journal" || read.shard == s.shard),
                        "the shards");
                compare(read.params == s.params, "planner parameters");
                compare(read.searchThreads == s.searchThreads, "search threads");
                if (!differ.empty())
                {
                    error = path + ": " + what + " of another campaign (" + differ + " differ)";
                    return false;
                }
            }
            s = read;
            return true;
        }
    }  // namespace

    void writeRuns(const std::string &path, const Settings &s, const std::vector<RunResult> &results, double seconds)
    {
        json runs = json::array();
        for (const RunResult &r : results)
            runs.push_back(runJson(r));
        std::ofstream(path) << json{{"settings", settingsJson(s)}, {"seconds", seconds}, {"runs", runs}}.dump(1);
    }

    Journal::Journal(const std::string &path, const Settings &s, bool append) : out_(path, append ? std::ios::app : std::ios::trunc)
    {
        if (!append)
            out_ << json{{"settings", settingsJson(s)}}.dump() << '\n' << std::flush;
        else
        {
            // A line cut short ends the journal of a campaign stopped while writing it: the next
            // run starts a line of its own.
            std::ifstream in(path, std::ios::binary | std::ios::ate);
            char last = '\n';
            if (in.tellg() > 0 && in.seekg(-1, std::ios::end) && in.get(last) && last != '\n')
                out_ << '\n';
        }
    }

    void Journal::add(const RunResult &r, double elapsed)
    {
        json j = runJson(r);
        j["campaign_s"] = elapsed;
        // An error message's bytes need not be UTF-8: replaced, never thrown in a run's thread.
        out_ << j.dump(-1, ' ', false, json::error_handler_t::replace) << '\n' << std::flush;
    }

    bool readJournal(const std::string &path, const Settings &s, std::vector<RunResult> &done, double &seconds,
                     std::string &error)
    {
        seconds = 0.0;
        std::ifstream in(path);
        if (!in.is_open())
        {
            error = path + ": cannot open it (--resume needs the folder of a campaign cut short)";
            return false;
        }
        std::string line;
        std::getline(in, line);
        const json head = json::parse(line, nullptr, false);
        if (head.is_discarded() || !head.is_object() || !head.contains("settings"))
        {
            error = path + ": not the journal of a kpmp bench run";
            return false;
        }
        try
        {
            Settings campaign = s;
            if (!settingsFrom(head["settings"], campaign, path, "a journal", error))
                return false;
            // A line cut short (the campaign was stopped while writing it) is the last one, and
            // its run is simply run again.
            while (std::getline(in, line))
            {
                const json j = json::parse(line, nullptr, false);
                if (j.is_discarded())
                    continue;
                done.push_back(runFrom(j));
                seconds = std::max(seconds, j.value("campaign_s", 0.0));
            }
        }
        catch (const json::exception &e)
        {
            error = path + ": " + e.what();
            return false;
        }
        return true;
    }

    bool readRuns(const std::string &path, Settings &s, std::vector<RunResult> &results, double &seconds,
                  std::string &error)
    {
        std::ifstream in(path);
        if (!in.is_open())
        {
            error = path + ": cannot open it (is the folder a kpmp bench --out folder?)";
            return false;
        }
        const json doc = json::parse(in, nullptr, false);
        if (doc.is_discarded() || !doc.contains("settings") || !doc.contains("runs"))
        {
            error = path + ": not the runs.json of a kpmp bench run";
            return false;
        }
        try
        {
            if (!settingsFrom(doc["settings"], s, path, "a shard", error))
                return false;
            seconds += doc.value("seconds", 0.0);
            for (const json &j : doc["runs"])
                results.push_back(runFrom(j));
        }
        catch (const json::exception &e)
        {
            error = path + ": " + e.what();
            return false;
        }
        return true;
    }
}  // namespace cli::bench
