// Fuzzes a whole C ABI session: load a scene from the input, create a planner
// with settings taken from the input's first bytes, solve briefly, read the
// whole solution, check it with kpmp_replay_json and from its own states with
// kpmp_solution_check_from, edit a state with values from the input (hostile
// numbers among them) and derive a scene from it, run a query a slice and
// drop it mid-search, check the input itself as a result, play the plan in drawn
// worlds (the input as spreads and as a result among them), destroy everything.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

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
        // The rest of the plan from its own middle state is the plan itself (for a disc, whose
        // state is its body's: a car's tyres and an arm's links are rebuilt from its joints).
        kpmp_state *state = nullptr;
        if (kpmp_state_from_solution(s, steps / 2, &state) != KPMP_OK)
            std::abort();
        kpmp_execution_check c;
        c.struct_size = sizeof c;
        if (kpmp_solution_check_from(s, steps / 2, state, 0.0, &c) != KPMP_OK || c.start_deviation != 0.0)
            std::abort();
        if (m.solved && !pdst && kpmp_state_joint_count(state) == 0 && (!c.reaches_goal || c.departs_at != -1))
            std::abort();
        kpmp_state_destroy(state);
        // Played back open loop in its own world, a solved plan succeeds (docs/robustness.md).
        kpmp_robustness rb;
        rb.struct_size = sizeof rb;
        if (kpmp_solution_robustness(s, nullptr, 2, 1, &rb) != KPMP_OK || rb.samples != 2)
            std::abort();
        if (m.solved && !pdst && !rb.nominal_succeeds)
            std::abort();
    }

    /// A number from one input byte: ordinary ones, and every kind of hostile one.
    double hostile(uint8_t b)
    {
        switch (b % 8)
        {
            case 0: return NAN;
            case 1: return INFINITY;
            case 2: return -1e300;
            case 3: return 0.0;
            default: return (static_cast<int>(b) - 128) / 16.0;
        }
    }

    /// Edits the scene's start with values from the input and derives a scene from it:
    /// refused with a message, or a scene that writes itself as a file that loads.
    void deriveFrom(const kpmp_scene *scene, const uint8_t *h)
    {
        kpmp_state *state = nullptr;
        if (kpmp_state_from_scene(scene, &state) != KPMP_OK)
            std::abort();
        const kpmp_pose p = {hostile(h[0]), hostile(h[1]), hostile(h[2])};
        const kpmp_twist v = {hostile(h[3]), hostile(h[4]), hostile(h[5])};
        const auto refusedWithMessage = [](kpmp_status st) { return st == KPMP_OK || kpmp_last_error()[0] != '\0'; };
        if (!refusedWithMessage(kpmp_state_set_robot(state, &p, &v)) ||
            !refusedWithMessage(kpmp_state_set_object(state, h[6] % 4, &p, &v)) ||
            !refusedWithMessage(kpmp_state_set_present(state, h[7] % 4, h[0] & 1)))
            std::abort();
        const double q[8] = {hostile(h[1]), hostile(h[2]), hostile(h[3]), hostile(h[4]),
                             hostile(h[5]), hostile(h[6]), hostile(h[7]), hostile(h[0])};
        if (!refusedWithMessage(kpmp_state_set_joints(state, q, q, kpmp_state_joint_count(state))))
            std::abort();
        kpmp_goal goal;
        goal.struct_size = sizeof goal;
        const bool toolGoal = kpmp_scene_goal(scene, &goal) == KPMP_OK;
        if (!toolGoal && kpmp_scene_place_count(scene) == 0)
            std::abort();  // a goal is for the tool, for objects to place, or both
        goal.x += hostile(h[4]) / 8.0;
        goal.tolerance = h[5] & 1 ? goal.tolerance : hostile(h[5]);
        // Objects to place: the scene's first, or the first object's, moved by hostile numbers.
        kpmp_place place{};
        place.struct_size = sizeof place;
        kpmp_object_info info{};
        info.struct_size = sizeof info;
        const bool hasPlace = kpmp_scene_place(scene, 0, &place) == KPMP_OK;
        if (!hasPlace && kpmp_scene_object(scene, 0, &info) == KPMP_OK)
            place = kpmp_place{sizeof place, info.name, 1.0, 1.0, 0.3, 0, 0.0, 0.3};
        place.x += hostile(h[6]) / 4.0;
        place.tolerance = h[7] & 2 ? place.tolerance : hostile(h[7]);
        place.has_heading = h[3] & 1;
        place.heading = hostile(h[2]);
        const bool withPlace = (hasPlace || kpmp_scene_object_count(scene) > 0) && (h[1] & 1 || !toolGoal);
        kpmp_scene *derived = nullptr;
        const kpmp_status st = withPlace ? kpmp_scene_derive_places(&derived, state, toolGoal && h[2] & 1 ? &goal : nullptr,
                                                                    &place, 1)
                                         : kpmp_scene_derive(&derived, state, &goal);
        if (st != KPMP_OK && (derived != nullptr || kpmp_last_error()[0] == '\0'))
            std::abort();
        // A state with an object taken out writes a scene file its ontology no longer matches (it
        // names the missing object: a known limit of kpmp_scene_json, docs/live-world.md); with
        // every object present the file must load.
        bool allPresent = true;
        for (size_t i = 0; i < kpmp_state_object_count(state); ++i)
        {
            int present = 1;
            if (kpmp_state_object(state, i, nullptr, nullptr, &present) != KPMP_OK)
                std::abort();
            allPresent = allPresent && present;
        }
        if (derived)
        {
            char *json = nullptr;
            kpmp_scene *again = nullptr;
            if (kpmp_scene_json(derived, &json) != KPMP_OK)
                std::abort();
            if (kpmp_scene_load_string(&again, json, std::strlen(json), nullptr) != KPMP_OK && allPresent)
                std::abort();
            kpmp_string_free(json);
            kpmp_scene_destroy(again);
        }
        kpmp_scene_destroy(derived);
        kpmp_state_destroy(state);
    }

    /// A query advanced one slice and dropped mid-search.
    void sliceOnce(const kpmp_planner *planner)
    {
        kpmp_query *query = nullptr;
        if (kpmp_query_begin(&query, planner, nullptr, nullptr) != KPMP_OK)
            return;  // a planner racing searches is refused
        kpmp_query_status status;
        if (kpmp_query_advance(query, 50, 0.0, &status) == KPMP_OK && status == KPMP_QUERY_RUNNING)
        {
            kpmp_solution *best = nullptr;
            if (kpmp_query_best(query, &best) != KPMP_OK && kpmp_last_error()[0] == '\0')
                std::abort();
            kpmp_solution_destroy(best);
        }
        kpmp_query_destroy(query);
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
    deriveFrom(scene, data);
    kpmp_planner *planner = nullptr;
    if (kpmp_planner_create(&planner, scene, &def) == KPMP_OK)
    {
        sliceOnce(planner);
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
    // The input as spreads to draw worlds from, and as a result to play in them: refused with a
    // message, or played, never a crash.
    const std::string text(reinterpret_cast<const char *>(data), size);
    report = nullptr;
    const char *plan = "{\"mode\": \"plain\", \"path\": [{\"t\": 0, \"force\": [1, 0], \"torques\": []}, {\"t\": 0.1}]}";
    if (kpmp_robustness_json(scene, plan, std::strlen(plan), text.c_str(), 2, 1, &report) != KPMP_OK &&
        (report != nullptr || kpmp_last_error()[0] == '\0'))
        std::abort();
    kpmp_string_free(report);
    report = nullptr;
    if (kpmp_robustness_json(scene, text.data(), text.size(), nullptr, 1, 1, &report) != KPMP_OK &&
        (report != nullptr || kpmp_last_error()[0] == '\0'))
        std::abort();
    kpmp_string_free(report);
    kpmp_scene_destroy(scene);
    return 0;
}
