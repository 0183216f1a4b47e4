#include "app/replay_check.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/replay.hpp"
#include "core/error.hpp"
#include "core/names.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/validity_checker.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        /// A planning result's limits: a path longer than this is not one kpmp wrote.
        constexpr std::size_t kMaxSteps = 100000;

        Error bad(const std::string &path, const std::string &why)
        {
            return Error(KPMP_E_INVALID_ARGUMENT, "result." + path + ": " + why);
        }

        kpmp_mode modeOf(const json &doc)
        {
            if (!doc.contains("mode") || !doc["mode"].is_string())
                throw bad("mode", "missing (\"kappa\", \"plain\" or \"plain-narrow\")");
            const std::string name = doc["mode"].get<std::string>();
            for (kpmp_mode m : kModes)
                if (m != KPMP_MODE_SCENE_DEFAULT && name == modeName(m))
                    return m;
            throw bad("mode", "\"" + name + "\" is not a mode");
        }

        std::vector<Segment> controlsOf(const json &doc, unsigned dims)
        {
            if (!doc.contains("controls") || !doc["controls"].is_array())
                throw bad("controls", "missing: the result must be written with its path (kpmp plan --json --trace)");
            std::vector<Segment> segments;
            std::size_t total = 0;
            for (std::size_t i = 0; i < doc["controls"].size(); ++i)
            {
                const json &c = doc["controls"][i];
                const std::string path = "controls[" + std::to_string(i) + "]";
                if (!c.is_object() || !c.contains("control") || !c["control"].is_array() ||
                    c["control"].size() != dims)
                    throw bad(path + ".control", "expected " + std::to_string(dims) + " numbers (this scene's robot)");
                Segment s;
                for (const json &v : c["control"])
                {
                    if (!v.is_number() || !std::isfinite(v.get<double>()) || std::fabs(v.get<double>()) > 1e3)
                        throw bad(path + ".control", "expected finite numbers");
                    s.control.push_back(v.get<double>());
                }
                if (!c.contains("steps") || !c["steps"].is_number_unsigned() || c["steps"].get<std::size_t>() == 0)
                    throw bad(path + ".steps", "expected a whole number of propagation steps, at least 1");
                s.steps = c["steps"].get<unsigned>();
                total += s.steps;
                if (total > kMaxSteps)
                    throw bad("controls", "more than " + std::to_string(kMaxSteps) + " propagation steps");
                segments.push_back(std::move(s));
            }
            return segments;
        }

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
        json doc;
        try
        {
            doc = json::parse(resultJson);
        }
        catch (const json::exception &e)
        {
            throw Error(KPMP_E_PARSE, std::string("result is not valid JSON: ") + e.what());
        }
        if (!doc.is_object())
            throw bad("", "expected a JSON object (a planning result)");
        const kpmp_mode mode = modeOf(doc);
        const Problem problem(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1);
        const std::vector<Segment> segments = controlsOf(doc, problem.controlDimension());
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
