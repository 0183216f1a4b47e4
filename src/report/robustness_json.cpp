#include <nlohmann/json.hpp>

#include "core/names.hpp"
#include "report/reports.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        json spread(const Quantiles &q)
        {
            if (!q.any)
                return json();
            return {{"min", q.min}, {"median", q.median}, {"p90", q.p90}, {"max", q.max}};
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
        json worlds = json::array();
        for (const WorldOutcome &o : r.worlds)
            worlds.push_back(outcomeJson(o));
        json objects = json::array();
        for (std::size_t k = 0; k < scene.goal.place.size() && k < r.placed.size(); ++k)
            objects.push_back({{"object", scene.goal.place[k].object},
                               {"tolerance_m", scene.goal.place[k].tolerance},
                               {"within_tolerance", r.placed[k].withinTolerance},
                               {"error_m", spread(r.placed[k].error)}});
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
                          {"goal_distance", spread(r.goalDistance)},
                          {"objects", objects},
                          {"seconds", r.seconds},
                          {"worlds", worlds}};
        return doc.dump(1);
    }
}  // namespace kpmp
