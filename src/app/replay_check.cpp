#include "app/replay_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/replay.hpp"
#include "app/result_json.hpp"
#include "core/names.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        /// How far replayed state `w` lies from the result's path entry `e`: the
        /// tool and every object the entry names (a missing one does not count).
        double departure(const Scene &scene, const WorldState &w, const json &e)
        {
            const auto off = [](const Pose &p, const json &q) {
                if (!q.is_array() || q.size() < 2 || !q[0].is_number() || !q[1].is_number())
                    return 0.0;
                return std::hypot(p.x - q[0].get<double>(), p.y - q[1].get<double>());
            };
            double worst = e.contains("robot") ? off(w.robot().pose, e["robot"]) : 0.0;
            if (e.contains("objects") && e["objects"].is_object())
                for (std::size_t i = 0; i < scene.movable.size(); ++i)
                    if (e["objects"].contains(scene.movable[i].name))
                        worst = std::max(worst, off(w.object(i).pose, e["objects"][scene.movable[i].name]));
            return worst;
        }
    }  // namespace

    std::string replayReport(const LoadedScene &ls, const std::string &resultJson)
    {
        const json doc = parseResult(resultJson);
        const kpmp_mode mode = resultMode(doc);
        const Problem problem(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1);
        const std::vector<Segment> segments = resultControls(doc, problem.controlDimension());
        const json *path = doc.contains("path") && doc["path"].is_array() ? &doc["path"] : nullptr;
        const auto *checker = static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        const Scene &scene = ls.scene;

        const Replay r = replayPath(problem, segments, true);
        json steps = json::array();
        std::size_t invalid = 0;
        double worst = path && !path->empty() ? departure(scene, r.states[0], (*path)[0]) : 0.0;
        json departsAt = worst > kDepartureTolerance ? json(0) : json(), firstInvalid = json(), firstWhy = json();
        bool reached = goalReached(scene.goal, r.states[0]);
        for (std::size_t k = 0; k < r.steps.size(); ++k)
        {
            const WorldState &next = r.states[k + 1];
            std::string why = checker->whyInvalid(next);
            if (why.empty() && r.steps[k].forbiddenOnTheWay)
                why = "a rule was broken part-way through the step";
            const double dev = path && k + 1 < path->size() ? departure(scene, next, (*path)[k + 1]) : 0.0;
            worst = std::max(worst, dev);
            if (dev > kDepartureTolerance && departsAt.is_null())
                departsAt = k + 1;
            if (!why.empty())
            {
                ++invalid;
                if (firstInvalid.is_null())
                {
                    firstInvalid = k + 1;
                    firstWhy = why;
                }
            }
            reached = reached || goalReached(scene.goal, next);
            json entry = {{"step", k + 1}, {"valid", why.empty()}, {"deviation_m", dev}};
            if (!why.empty())
                entry["why"] = why;
            steps.push_back(entry);
        }
        const WorldState &w = r.states.back();
        const std::size_t k = r.steps.size();
        const json report = {{"scene", scene.name},
                             {"mode", modeName(mode)},
                             {"steps", k},
                             {"reaches_goal", reached},
                             {"goal_distance", goalDistance(scene.goal, w)},
                             {"invalid_steps", invalid},
                             {"first_invalid_step", firstInvalid},
                             {"first_invalid_why", firstWhy},
                             {"max_deviation_m", worst},
                             {"departs_at_step", departsAt},
                             {"compared_with_path", path != nullptr},
                             {"per_step", steps}};
        return report.dump(1);
    }
}  // namespace kpmp
