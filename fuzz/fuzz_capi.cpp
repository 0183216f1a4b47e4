// Fuzzes a whole C ABI session: load a scene from the input, create a planner
// with settings taken from the input's first bytes, solve briefly, read the
// whole solution, check it with kpmp_replay_json, check the input itself as a
// result, destroy everything.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "kpmp/kpmp.h"

namespace
{
    const char *const kPlanners[] = {"kpiece", "rrt", "sycloprrt", "syclopest", "est", "pdst", "sst", "bogus"};
    constexpr size_t kHeader = 8;

    void readEverything(const kpmp_scene *scene, const kpmp_solution *s, size_t objects, bool pdst)
    {
        kpmp_metrics m;
        m.struct_size = sizeof m;
        if (kpmp_solution_metrics(s, &m) != KPMP_OK)
            std::abort();
        // A returned path must replay exactly: to its own planned states but for
        // PDST, whose path may start a control a step off along a resting robot
        // (docs/metrics.md, "Replay figures"), and then within 1e-9.
        if (m.solved && !(m.replay_ok && (m.replay_max_error == 0.0 || (pdst && m.replay_max_error <= 1e-9))))
            std::abort();
        const size_t steps = kpmp_solution_step_count(s);
        for (size_t i = 0; i <= steps; ++i)
        {
            kpmp_pose p;
            if (kpmp_solution_robot_pose(s, i, &p) != KPMP_OK || !std::isfinite(p.x))
                std::abort();
            for (size_t o = 0; o < objects; ++o)
                if (kpmp_solution_object_pose(s, i, o, &p) != KPMP_OK)
                    std::abort();
            kpmp_step_info st;
            st.struct_size = sizeof st;
            if (i < steps && kpmp_solution_step(s, i, &st) != KPMP_OK)
                std::abort();
        }
        char *json = nullptr;
        if (kpmp_solution_json(s, 1, &json) != KPMP_OK)
            std::abort();
        // Checked independently in its own scene, in full worlds, the path is the same path.
        char *report = nullptr;
        if (kpmp_replay_json(scene, json, std::strlen(json), &report) != KPMP_OK)
            std::abort();
        if (m.solved && !pdst && (!std::strstr(report, "\"reaches_goal\": true") ||
                                  !std::strstr(report, "\"departs_at_step\": null")))
            std::abort();
        kpmp_string_free(report);
        kpmp_string_free(json);
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < kHeader)
        return 0;
    kpmp_scene *scene = nullptr;
    if (kpmp_scene_load_string(&scene, reinterpret_cast<const char *>(data + kHeader), size - kHeader,
                               KPMP_SOURCE_DIR "/scenes") != KPMP_OK)
        return 0;
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = kPlanners[data[0] % 8];
    def.mode = static_cast<kpmp_mode>(data[1] % 5);  // 4 is invalid on purpose
    def.seed = data[2];
    def.time_limit_s = 0.005 + (data[3] % 16) * 0.005;
    def.min_control_steps = data[4] % 4;
    def.max_control_steps = data[5] % 12;
    def.goal_bias = (static_cast<int>(data[6]) - 32) / 128.0;
    def.max_tree_states = 200 + data[7] * 8;
    kpmp_planner *planner = nullptr;
    if (kpmp_planner_create(&planner, scene, &def) == KPMP_OK)
    {
        kpmp_solution *solution = nullptr;
        if (kpmp_planner_solve(planner, &solution) == KPMP_OK)
            readEverything(scene, solution, kpmp_scene_object_count(scene), std::strcmp(def.planner, "pdst") == 0);
        else if (solution != nullptr || kpmp_last_error()[0] == '\0')
            std::abort();
        kpmp_solution_destroy(solution);
    }
    else if (planner != nullptr || kpmp_last_error()[0] == '\0')
        std::abort();
    kpmp_planner_destroy(planner);
    // The input itself as a result to check: hostile JSON is refused with a message, never a crash.
    char *report = nullptr;
    if (kpmp_replay_json(scene, reinterpret_cast<const char *>(data), size, &report) != KPMP_OK &&
        (report != nullptr || kpmp_last_error()[0] == '\0'))
        std::abort();
    kpmp_string_free(report);
    kpmp_scene_destroy(scene);
    return 0;
}
