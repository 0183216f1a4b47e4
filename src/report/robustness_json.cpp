#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/names.hpp"
#include "report/reports.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        /// The spread of `v` (worlds that were played): least, median, 90th percentile, largest.
        json spread(std::vector<double> v)
        {
            if (v.empty())
                return json();
            std::sort(v.begin(), v.end());
            const auto at = [&v](double q) {
                // The nearest-rank percentile: a value some world had.
                const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
                return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
            };
            return {{"min", v.front()}, {"median", at(0.5)}, {"p90", at(0.9)}, {"max", v.back()}};
        }

        json outcomeJson(const WorldOutcome &o)
        {
            json j = {{"settled", o.settled},
                      {"reaches_goal", o.reachesGoal},
                      {"succeeded", o.succeeded()},
                      {"first_invalid_step", o.firstInvalid >= 0 ? json(o.firstInvalid) : json()},
                      {"why", o.why.empty() ? json() : json(o.why)},
                      {"goal_distance", o.settled ? json(o.goalDistance) : json()},
                      {"steps", o.steps}};
            if (!o.placeErrors.empty())
                j["place_errors_m"] = o.placeErrors;
            return j;
        }
    }  // namespace

    std::string robustnessToJson(const LoadedScene &ls, kpmp_mode mode, const RobustnessReport &r)
    {
        const Scene &scene = ls.scene;
        std::vector<double> distances;
        std::vector<std::vector<double>> errors(scene.goal.place.size());
        std::vector<std::size_t> inPlace(scene.goal.place.size(), 0);
        json worlds = json::array();
        for (const WorldOutcome &o : r.worlds)
        {
            worlds.push_back(outcomeJson(o));
            if (!o.settled)
                continue;
            distances.push_back(o.goalDistance);
            for (std::size_t k = 0; k < o.placeErrors.size() && k < errors.size(); ++k)
            {
                errors[k].push_back(o.placeErrors[k]);
                inPlace[k] += o.placeErrors[k] <= scene.goal.place[k].tolerance ? 1 : 0;
            }
        }
        json objects = json::array();
        for (std::size_t k = 0; k < scene.goal.place.size(); ++k)
            objects.push_back({{"object", scene.goal.place[k].object},
                               {"tolerance_m", scene.goal.place[k].tolerance},
                               {"within_tolerance", inPlace[k]},
                               {"error_m", spread(errors[k])}});
        const json doc = {{"scene", scene.name},
                          {"mode", modeName(mode)},
                          {"uncertain", r.uncertain},
                          {"samples", r.worlds.size()},
                          {"seed", r.seed},
                          {"nominal", outcomeJson(r.nominal)},
                          {"succeeded", r.succeeded},
                          {"reached_goal", r.reached},
                          {"broke_rule", r.brokeRule},
                          {"unsettled", r.unsettled},
                          {"success_share", r.share},
                          {"success_interval_95", {r.shareLow, r.shareHigh}},
                          {"goal_distance", spread(distances)},
                          {"objects", objects},
                          {"seconds", r.seconds},
                          {"worlds", worlds}};
        return doc.dump(1);
    }
}  // namespace kpmp
