// kpmp robustness: how likely a plan is to work in a world that differs from
// its model. Plays a result's forces and torques (`kpmp plan --json --trace`)
// in worlds drawn from the scene's uncertainty and reports the share that
// reach the goal breaking no rule.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"

namespace cli
{
    namespace
    {
        /// "min / median / p90 / max" of a spread in the report, or "-".
        std::string spread(const nlohmann::json &s, double scale, const char *unit)
        {
            if (s.is_null())
                return "-";
            char text[160];
            std::snprintf(text, sizeof text, "%.3g / %.3g / %.3g / %.3g %s", scale * s["min"].get<double>(),
                          scale * s["median"].get<double>(), scale * s["p90"].get<double>(),
                          scale * s["max"].get<double>(), unit);
            return text;
        }
    }  // namespace

    int robustnessCommand(const std::vector<std::string> &args)
    {
        std::vector<std::string> files;
        bool json = false;
        long long samples = 100, seed = 1;
        std::string uncertainty;
        bool haveUncertainty = false;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            const bool hasValue = i + 1 < args.size();
            if (a == "--json")
                json = true;
            else if (a == "--samples")
            {
                if (!hasValue || !parseWhole(args[++i].c_str(), 1, 100000, samples))
                    return usageError("robustness: --samples needs a whole number from 1 to 100000");
            }
            else if (a == "--seed")
            {
                if (!hasValue || !parseWhole(args[++i].c_str(), 1, 4294967295LL, seed))
                    return usageError("robustness: --seed needs a whole number from 1 to 4294967295");
            }
            else if (a == "--uncertainty")
            {
                if (!hasValue)
                    return usageError("robustness: --uncertainty needs JSON text or @FILE");
                uncertainty = args[++i];
                if (!uncertainty.empty() && uncertainty[0] == '@' && !readFile(uncertainty.substr(1), uncertainty))
                    return usageError("robustness: cannot open " + args[i].substr(1));
                haveUncertainty = true;
            }
            else if (!a.empty() && a[0] == '-')
                return usageError("robustness: unknown option " + a);
            else
                files.push_back(a);
        }
        std::string report;
        const int code = reportOnPlan(
            "robustness", files,
            [&](const kpmp_scene *scene, const std::string &result, char **out) {
                return kpmp_robustness_json(scene, result.data(), result.size(),
                                            haveUncertainty ? uncertainty.c_str() : nullptr,
                                            static_cast<size_t>(samples), static_cast<uint32_t>(seed), out);
            },
            report);
        if (code != kExitSolved)
            return code;
        const nlohmann::json r = nlohmann::json::parse(report);
        if (json)
            std::printf("%s\n", report.c_str());
        else
        {
            const auto n = r["samples"].get<std::size_t>();
            std::printf("%s, %s: the plan's forces played in %zu drawn worlds (seed %u, %.1f s)%s\n",
                        r["scene"].get<std::string>().c_str(), r["mode"].get<std::string>().c_str(), n,
                        r["seed"].get<unsigned>(), r["seconds"].get<double>(),
                        r["uncertain"].get<bool>() ? "" : " -- the scene states no uncertainty: every world is its own");
            std::printf("  in the scene's own world: %s\n",
                        r["nominal"]["succeeded"].get<bool>() ? "succeeds" : "FAILS");
            std::printf("  succeeded %zu of %zu: %.1f %% (95 %% interval %.1f-%.1f %%)\n",
                        r["succeeded"].get<std::size_t>(), n, 100.0 * r["success_share"].get<double>(),
                        100.0 * r["success_interval_95"][0].get<double>(),
                        100.0 * r["success_interval_95"][1].get<double>());
            std::printf("  reached the goal %zu, broke a rule before it %zu, start never at rest %zu\n",
                        r["reached_goal"].get<std::size_t>(), r["broke_rule"].get<std::size_t>(),
                        r["unsettled"].get<std::size_t>());
            std::printf("  final goal distance (min / median / p90 / max): %s\n",
                        spread(r["goal_distance"], 100.0, "cm").c_str());
            for (const nlohmann::json &o : r["objects"])
                std::printf("  %s: within its %.3g cm in %zu worlds; error %s\n", o["object"].get<std::string>().c_str(),
                            100.0 * o["tolerance_m"].get<double>(), o["within_tolerance"].get<std::size_t>(),
                            spread(o["error_m"], 100.0, "cm").c_str());
        }
        return kExitSolved;
    }
}  // namespace cli
