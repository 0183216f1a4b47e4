#include "checks/replay_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "paths/replay.hpp"
#include "checks/result_json.hpp"
#include "core/names.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        /// How far replayed state `w` lies from the result's path entry `e`: the tool and every
        /// object the entry names (a missing one does not count), in position and in heading.
        struct Departure
        {
            double position = 0.0, heading = 0.0;
            bool departs() const
            {
                return position > kDepartureTolerance || heading > kHeadingDepartureTolerance;
            }
        };
        Departure departure(const Scene &scene, const WorldState &w, const json &e)
        {
            Departure d;
            const auto off = [&d](const Pose &p, const json &q) {
                if (!q.is_array() || q.size() < 2 || !q[0].is_number() || !q[1].is_number())
                    return;
                d.position = std::max(d.position, std::hypot(p.x - q[0].get<double>(), p.y - q[1].get<double>()));
                if (q.size() >= 3 && q[2].is_number())
                    d.heading = std::max(d.heading, std::fabs(std::remainder(p.theta - q[2].get<double>(), 2.0 * M_PI)));
            };
            if (e.contains("robot"))
                off(w.robot().pose, e["robot"]);
            if (e.contains("objects") && e["objects"].is_object())
                for (std::size_t i = 0; i < scene.movable.size(); ++i)
                    if (e["objects"].contains(scene.movable[i].name))
                        off(w.object(i).pose, e["objects"][scene.movable[i].name]);
            return d;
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
        const Departure first = path && !path->empty() ? departure(scene, r.states[0], (*path)[0]) : Departure{};
        double worst = first.position, worstHeading = first.heading;
        json departsAt = first.departs() ? json(0) : json(), firstInvalid = json(), firstWhy = json();
        bool reached = goalReached(scene.goal, r.states[0]);
        for (std::size_t k = 0; k < r.steps.size(); ++k)
        {
            const WorldState &next = r.states[k + 1];
            std::string why = checker->whyInvalid(next);
            if (why.empty() && r.steps[k].forbiddenOnTheWay)
                why = "a rule was broken part-way through the step";
            const Departure dev = path && k + 1 < path->size() ? departure(scene, next, (*path)[k + 1]) : Departure{};
            worst = std::max(worst, dev.position);
            worstHeading = std::max(worstHeading, dev.heading);
            if (dev.departs() && departsAt.is_null())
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
            json entry = {{"step", k + 1}, {"valid", why.empty()}, {"deviation_m", dev.position},
                          {"heading_deviation_rad", dev.heading}};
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
                             {"max_heading_deviation_rad", worstHeading},
                             {"departs_at_step", departsAt},
                             {"compared_with_path", path != nullptr},
                             {"per_step", steps}};
        return report.dump(1);
    }
}  // namespace kpmp
