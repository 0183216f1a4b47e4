// kpmp replay: checks a plan independently. Re-simulates a result's controls
// (`kpmp plan --json --trace`) in a scene, which may differ from the one it was
// planned in, in full worlds, and reports per step whether the state is valid
// and where it departs from the result's path.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"

namespace cli
{
    int replayCommand(const std::vector<std::string> &args)
    {
        std::vector<std::string> files;
        bool json = false;
        for (const std::string &a : args)
        {
            if (a == "--json")
                json = true;
            else if (!a.empty() && a[0] == '-')
                return usageError("replay: unknown option " + a);
            else
                files.push_back(a);
        }
        std::string report;
        const int code = reportOnPlan(
            "replay", files,
            [](const kpmp_scene *scene, const std::string &result, char **out) {
                return kpmp_replay_json(scene, result.data(), result.size(), out);
            },
            report);
        if (code != kExitSolved)
            return code;
        const nlohmann::json r = nlohmann::json::parse(report);
        if (json)
            std::printf("%s\n", report.c_str());
        else
        {
            std::printf("%s, %s: %zu steps replayed in full worlds\n", r["scene"].get<std::string>().c_str(),
                        r["mode"].get<std::string>().c_str(), r["steps"].get<std::size_t>());
            std::printf("  goal %s (%.3f m from it at the end)\n", r["reaches_goal"].get<bool>() ? "reached" : "NOT reached",
                        r["goal_distance"].get<double>());
            if (r["invalid_steps"].get<std::size_t>() == 0)
                std::printf("  every state valid\n");
            else
                std::printf("  %zu invalid states, the first after step %zu: %s\n", r["invalid_steps"].get<std::size_t>(),
                            r["first_invalid_step"].get<std::size_t>(), r["first_invalid_why"].get<std::string>().c_str());
            if (r["compared_with_path"].get<bool>())
            {
                std::printf("  largest deviation from the result's path %.3g m, %.3g rad",
                            r["max_deviation_m"].get<double>(), r["max_heading_deviation_rad"].get<double>());
                if (r["departs_at_step"].is_null())
                    std::printf(" (it never departs by more than 1e-4 m or 1e-4 rad)\n");
                else
                    std::printf(", first above 1e-4 m or 1e-4 rad after step %zu\n",
                                r["departs_at_step"].get<std::size_t>());
            }
        }
        // 0: the plan holds in this scene (goal reached, every state valid, never departing from
        // the result's path); 1: it does not; 2: bad input (docs/metrics.md, "Checking a plan").
        const bool holds = r["reaches_goal"].get<bool>() && r["invalid_steps"].get<std::size_t>() == 0 &&
                           r["departs_at_step"].is_null();
        return holds ? kExitSolved : kExitUnsolved;
    }
}  // namespace cli
