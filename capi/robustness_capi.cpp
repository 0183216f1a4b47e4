// The C ABI of robustness: a plan played in worlds drawn from a scene's
// uncertainty (kpmp.h, "since 0.6").
#include <algorithm>
#include <optional>
#include <thread>

#include "session/planner_session.hpp"
#include "checks/result_json.hpp"
#include "robustness/robustness.hpp"
#include "capi_support.hpp"
#include "report/reports.hpp"
#include "robot/robot_kind.hpp"
#include "scene/uncertainty_json.hpp"

using namespace kpmp_capi;

namespace
{
    /// Up to the machine's cores: the report is the same for any number of threads.
    unsigned threads()
    {
        return std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
    }

    /// The scene to draw from: `scene`'s own, or with the caller's spreads laid on it.
    std::optional<kpmp::Scene> whatIf(const kpmp::LoadedScene &scene, const char *uncertainty)
    {
        if (!uncertainty)
            return std::nullopt;
        kpmp::Scene s = scene.scene;
        kpmp::applyUncertaintyText(s, uncertainty);
        kpmp::validateRobot(s);  // the robot's spreads are its kind's to allow
        return s;
    }

    kpmp::RobustnessReport check(const kpmp::LoadedScene &scene, kpmp_mode mode,
                                 const std::vector<kpmp::PlayedStep> &plan, const char *uncertainty, size_t samples,
                                 uint32_t seed)
    {
        const std::optional<kpmp::Scene> drawFrom = whatIf(scene, uncertainty);
        return kpmp::checkRobustness(scene, mode, plan, samples, seed, threads(), drawFrom ? &*drawFrom : nullptr);
    }
}  // namespace

extern "C" {

kpmp_status kpmp_solution_robustness(const kpmp_solution *solution, const char *uncertainty, size_t samples,
                                     uint32_t seed, kpmp_robustness *out)
{
    return guard([&] {
        require(solution, "solution");
        require(out, "out");
        if (!solution->scene)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "solution: it holds no path of a scene");
        const kpmp::LoadedScene &scene = *solution->scene;
        const kpmp::RobustnessReport r = check(scene, solution->rep.mode, kpmp::playedSteps(scene.scene, solution->rep.steps),
                                               uncertainty, samples, seed);
        writeResult(out, "kpmp_robustness", [&](kpmp_robustness &o) {
            o.samples = r.worlds.size();
            o.succeeded = r.succeeded;
            o.reached_goal = r.reached;
            o.broke_rule = r.brokeRule;
            o.unsettled = r.unsettled;
            o.success_share = r.share;
            o.success_low = r.shareLow;
            o.success_high = r.shareHigh;
            o.nominal_succeeds = r.nominal.succeeded();
            o.uncertain = r.uncertain;
            o.goal_distance_median = r.goalDistance.median;
            o.goal_distance_max = r.goalDistance.max;
            o.place_error_max = r.placeErrorMax;
            o.seconds = r.seconds;
        });
    });
}

kpmp_status kpmp_planner_set_uncertainty(kpmp_planner *planner, const char *uncertainty)
{
    return guard([&] {
        require(planner, "planner");
        planner->session->setUncertainty(uncertainty ? uncertainty : "");
    });
}

kpmp_status kpmp_robustness_json(const kpmp_scene *scene, const char *result, size_t length,
                                 const char *uncertainty, size_t samples, uint32_t seed, char **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(scene, "scene");
        require(result, "result");
        const kpmp::LoadedScene &ls = *scene->rep;
        const nlohmann::json doc = kpmp::parseResult(std::string(result, length));
        const kpmp_mode mode = kpmp::resultMode(doc);
        const kpmp::Problem problem(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1);
        const std::vector<kpmp::PlayedStep> plan = kpmp::resultPlayedSteps(doc, problem);
        *out = copyString(kpmp::robustnessToJson(ls, mode, check(ls, mode, plan, uncertainty, samples, seed)));
    });
}

}  // extern "C"
