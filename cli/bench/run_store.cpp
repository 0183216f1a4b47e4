// runs.json: every run of a campaign (or of one shard of it) with the
// campaign's settings, so shards run on other machines can be merged into one
// set of reports (kpmp bench --merge).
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
                    {"shard", s.shard},           {"shards", s.shards}};
        }
    }  // namespace

    void writeRuns(const std::string &path, const Settings &s, const std::vector<RunResult> &results, double seconds)
    {
        json runs = json::array();
        for (const RunResult &r : results)
        {
            json j = {{"index", r.index},   {"scene", r.spec.scene}, {"planner", r.spec.planner},
                      {"mode", r.spec.mode}, {"seed", r.spec.seed},  {"ok", r.ok},
                      {"error", r.error},    {"step_power", r.stepPower}, {"step_duration_s", r.stepDuration}};
            for (const RunField &f : runFields())
                j[f.key] = f.value(r);
            runs.push_back(std::move(j));
        }
        std::ofstream(path) << json{{"settings", settingsJson(s)}, {"seconds", seconds}, {"runs", runs}}.dump(1);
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
            const json &g = doc["settings"];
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
            if (!s.sceneNames.empty())
            {
                // Name every setting that differs from the first shard's.
                std::string differ;
                const auto compare = [&differ](bool same, const char *what) {
                    if (!same)
                        differ += (differ.empty() ? "" : ", ") + std::string(what);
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
                compare(read.shards == s.shards, "the number of shards");
                if (!differ.empty())
                {
                    error = path + ": a shard of another campaign (" + differ + " differ)";
                    return false;
                }
            }
            s = read;
            seconds += doc.value("seconds", 0.0);
            for (const json &j : doc["runs"])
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
                results.push_back(std::move(r));
            }
        }
        catch (const json::exception &e)
        {
            error = path + ": " + e.what();
            return false;
        }
        return true;
    }
}  // namespace cli::bench
