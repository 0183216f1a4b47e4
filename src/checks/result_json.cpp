#include "checks/result_json.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/names.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        /// A planning result's limits: a path longer than this is not one kpmp wrote.
        constexpr std::size_t kMaxSteps = 100000;
        /// Larger forces and torques than any robot's (limits::kMaxForce) are not a plan's.
        constexpr double kMaxActuation = 1.0e6;

        Error bad(const std::string &path, const std::string &why)
        {
            return Error(KPMP_E_INVALID_ARGUMENT, "result." + path + ": " + why);
        }

        /// `n` finite numbers of magnitude at most `most` at `v`.
        std::vector<double> numbers(const json &v, std::size_t n, double most, const char *mostText,
                                    const std::string &path)
        {
            if (!v.is_array() || v.size() != n)
                throw bad(path, "expected " + std::to_string(n) + " numbers (this scene's robot)");
            std::vector<double> out;
            for (const json &x : v)
            {
                if (!x.is_number() || !std::isfinite(x.get<double>()) || std::fabs(x.get<double>()) > most)
                    throw bad(path, std::string("expected finite numbers of magnitude at most ") + mostText);
                out.push_back(x.get<double>());
            }
            return out;
        }
    }  // namespace

    json parseResult(const std::string &text)
    {
        json doc;
        try
        {
            doc = json::parse(text);
        }
        catch (const json::exception &e)
        {
            throw Error(KPMP_E_PARSE, std::string("result is not valid JSON: ") + e.what());
        }
        if (!doc.is_object())
            throw bad("", "expected a JSON object (a planning result)");
        return doc;
    }

    kpmp_mode resultMode(const json &doc)
    {
        if (!doc.contains("mode") || !doc["mode"].is_string())
            throw bad("mode", "missing (\"kappa\", \"plain\" or \"plain-narrow\")");
        const std::string name = doc["mode"].get<std::string>();
        for (kpmp_mode m : kModes)
            if (isRulesMode(m) && name == modeName(m))
                return m;
        throw bad("mode", "\"" + name + "\" is not the mode of a path (\"kappa\", \"plain\" or \"plain-narrow\")");
    }

    std::vector<Segment> resultControls(const json &doc, unsigned dims)
    {
        if (!doc.contains("controls") || !doc["controls"].is_array())
            throw bad("controls", "missing: the result must be written with its path (kpmp plan --json --trace)");
        std::vector<Segment> segments;
        std::size_t total = 0;
        for (std::size_t i = 0; i < doc["controls"].size(); ++i)
        {
            const json &c = doc["controls"][i];
            const std::string path = "controls[" + std::to_string(i) + "]";
            if (!c.is_object() || !c.contains("control"))
                throw bad(path + ".control", "missing");
            Segment s;
            s.control = numbers(c["control"], dims, 1e3, "1e3", path + ".control");
            if (!c.contains("steps") || !c["steps"].is_number_unsigned() || c["steps"].get<std::size_t>() == 0)
                throw bad(path + ".steps", "expected a whole number of propagation steps, at least 1");
            if (c["steps"].get<std::size_t>() > kMaxSteps)
                throw bad(path + ".steps", "more than " + std::to_string(kMaxSteps) + " propagation steps");
            s.steps = c["steps"].get<unsigned>();
            total += s.steps;
            if (total > kMaxSteps)
                throw bad("controls", "more than " + std::to_string(kMaxSteps) + " propagation steps");
            segments.push_back(std::move(s));
        }
        return segments;
    }

    std::vector<PlayedStep> resultPlayedSteps(const json &doc, const Problem &problem)
    {
        if (!doc.contains("path") || !doc["path"].is_array() || doc["path"].empty())
            throw bad("path", "missing: the result must be written with its path (kpmp plan --json --trace)");
        const json &path = doc["path"];
        if (path.size() > kMaxSteps + 1)
            throw bad("path", "more than " + std::to_string(kMaxSteps) + " propagation steps");
        // How many torques this robot's steps carry: as many as its actuation of any control has.
        WorldState start;
        problem.startState(start);
        double zero[kMaxControlDimension] = {};
        const std::size_t torques = problem.robot().actuation(start, ControlRange{0.0, 0.0}, zero).torques.size();
        const double dt = problem.scene().physics.timeStep;
        const int longest = problem.scene().physics.stepsPerPropagation * std::max(1, problem.scene().reasoning.freeSpaceHold);
        std::vector<PlayedStep> plan;
        for (std::size_t k = 0; k + 1 < path.size(); ++k)
        {
            const json &e = path[k], &n = path[k + 1];
            const std::string at = "path[" + std::to_string(k) + "]";
            if (!e.is_object() || !e.contains("force"))
                throw bad(at + ".force", "missing: every step but the last carries its force");
            PlayedStep s;
            const std::vector<double> f = numbers(e["force"], 2, kMaxActuation, "1e6 N", at + ".force");
            s.actuation.force = {f[0], f[1]};
            if (torques > 0)
            {
                if (!e.contains("torques"))
                    throw bad(at + ".torques", "missing: this scene's robot is driven by " + std::to_string(torques) +
                                                   " torques");
                s.actuation.torques = numbers(e["torques"], torques, kMaxActuation, "1e6 N m", at + ".torques");
            }
            const auto time = [&](const json &x, const std::string &p) {
                if (!x.is_object() || !x.contains("t") || !x["t"].is_number() || !std::isfinite(x["t"].get<double>()))
                    throw bad(p + ".t", "expected the step's start time, s");
                return x["t"].get<double>();
            };
            const double duration = time(n, "path[" + std::to_string(k + 1) + "]") - time(e, at);
            s.boxSteps = static_cast<int>(std::lround(duration / dt));
            if (s.boxSteps < 1 || s.boxSteps > longest || std::fabs(s.boxSteps * dt - duration) > 1e-6)
                throw bad("path[" + std::to_string(k + 1) + "].t",
                          "the step from path[" + std::to_string(k) + "] lasts " + std::to_string(duration) +
                              " s: not a whole number of this scene's Box2D steps, 1 to " + std::to_string(longest));
            plan.push_back(std::move(s));
        }
        return plan;
    }
}  // namespace kpmp
