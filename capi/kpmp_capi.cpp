// The C ABI over the C++ kernel. Every entry point runs inside guard(), which
// turns each exception into a status code and the thread's last-error
// message: nothing thrown inside crosses this boundary.
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <string>

#include <ompl/util/Console.h>

#include "core/error.hpp"
#include "core/names.hpp"
#include "knowledge/reasoner.hpp"
#include "kpmp/kpmp.h"
#include "loading/loaded_scene.hpp"
#include "checks/replay_check.hpp"
#include "session/planner_session.hpp"
#include "planning/planner_table.hpp"
#include "report/reports.hpp"

#include "capi_support.hpp"

using namespace kpmp_capi;

namespace kpmp_capi
{
    std::string &lastError()
    {
        thread_local std::string message;
        return message;
    }

    kpmp_planner_def readDefinition(const kpmp_planner_def *def)
    {
        kpmp_planner_def full;
        kpmp_planner_def_init(&full, sizeof full);
        if (!def)
            return full;
        requireLayout<kpmp_planner_def>(def->struct_size, "kpmp_planner_def");
        std::memcpy(static_cast<void *>(&full), def, def->struct_size);
        full.struct_size = sizeof full;
        return full;
    }
}  // namespace kpmp_capi

extern "C" {

int kpmp_version_number(void)
{
    return KPMP_VERSION_NUMBER;
}

const char *kpmp_version_string(void)
{
#define KPMP_STRINGIFY(x) #x
#define KPMP_VERSION_TEXT(a, b, c) KPMP_STRINGIFY(a) "." KPMP_STRINGIFY(b) "." KPMP_STRINGIFY(c)
    return KPMP_VERSION_TEXT(KPMP_VERSION_MAJOR, KPMP_VERSION_MINOR, KPMP_VERSION_PATCH);
}

int kpmp_abi_version(void)
{
    return KPMP_ABI_VERSION;
}

const char *kpmp_last_error(void)
{
    return lastError().c_str();
}

const char *kpmp_status_name(int status)
{
    switch (status)
    {
        case KPMP_OK:
            return "KPMP_OK";
        case KPMP_E_INVALID_ARGUMENT:
            return "KPMP_E_INVALID_ARGUMENT";
        case KPMP_E_STRUCT_SIZE:
            return "KPMP_E_STRUCT_SIZE";
        case KPMP_E_IO:
            return "KPMP_E_IO";
        case KPMP_E_PARSE:
            return "KPMP_E_PARSE";
        case KPMP_E_SCENE:
            return "KPMP_E_SCENE";
        case KPMP_E_ONTOLOGY:
            return "KPMP_E_ONTOLOGY";
        case KPMP_E_INDEX:
            return "KPMP_E_INDEX";
        case KPMP_E_PLANNER:
            return "KPMP_E_PLANNER";
        case KPMP_E_NO_MEMORY:
            return "KPMP_E_NO_MEMORY";
        case KPMP_E_INTERNAL:
            return "KPMP_E_INTERNAL";
        default:
            return "KPMP_E_UNKNOWN";
    }
}

const char *kpmp_object_class_name(int object_class)
{
    return kpmp::objectClassName(object_class);
}

const char *kpmp_location_name(int location)
{
    return kpmp::locationName(location);
}

const char *kpmp_mode_name(int mode)
{
    return kpmp::modeName(mode);
}

const char *kpmp_shortcut_cost_name(int cost)
{
    return kpmp::shortcutCostName(cost);
}

kpmp_status kpmp_mode_from_name(const char *name, kpmp_mode *out)
{
    return guard([&] {
        require(name, "name");
        require(out, "out");
        std::string names;
        for (kpmp_mode m : kpmp::kModes)
        {
            if (std::strcmp(name, kpmp::modeName(m)) == 0)
            {
                *out = m;
                return;
            }
            names += std::string(names.empty() ? "" : ", ") + kpmp::modeName(m);
        }
        throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, std::string("name: \"") + name + "\" is not a mode (" + names + ")");
    });
}

void kpmp_string_free(char *text)
{
    std::free(text);
}

kpmp_status kpmp_scene_load_file(kpmp_scene **out, const char *path)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(path, "path");
        auto scene = std::make_unique<kpmp_scene>();
        scene->rep = kpmp::loadSceneFile(path);
        *out = scene.release();
    });
}

kpmp_status kpmp_scene_load_string(kpmp_scene **out, const char *json, size_t length, const char *base_dir)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(json, "json");
        auto scene = std::make_unique<kpmp_scene>();
        scene->rep = kpmp::loadScene(std::string(json, length), base_dir ? base_dir : ".");
        *out = scene.release();
    });
}

void kpmp_scene_destroy(kpmp_scene *scene)
{
    delete scene;
}

const char *kpmp_scene_name(const kpmp_scene *scene)
{
    return scene ? scene->rep->scene.name.c_str() : "";
}

size_t kpmp_scene_object_count(const kpmp_scene *scene)
{
    return scene ? kpmp::fileObjectCount(*scene->rep) : 0;
}

kpmp_status kpmp_scene_object(const kpmp_scene *scene, size_t index, kpmp_object_info *out)
{
    return guard([&] {
        require(scene, "scene");
        const kpmp::LoadedScene &ls = *scene->rep;
        const std::size_t count = kpmp::fileObjectCount(ls);
        if (index >= count)
            throw kpmp::Error(KPMP_E_INDEX, "index: " + std::to_string(index) + " is past the last object (" +
                                                std::to_string(count) + " objects)");
        // The scene file's numbering: an object a derived scene's state took out is described as
        // the file has it, and marked absent.
        const int local = kpmp::objectOfFile(ls, index);
        const kpmp::LoadedScene &described = local >= 0 ? ls : *ls.root;
        const std::size_t at = local >= 0 ? static_cast<std::size_t>(local) : index;
        const kpmp::ObjectKnowledge &o = described.knowledge.objects[at];
        writeResult(out, "kpmp_object_info", [&](kpmp_object_info &i) {
            i.name = o.name.c_str();
            i.object_class = o.objectClass;
            i.mass = o.mass;
            i.ground_friction = o.groundFriction;
            i.push_force = o.pushForce;
            i.region_count = o.regions.size();
            i.start = toPose(described.scene.movable[at].pose);
            i.present = local >= 0 ? 1 : 0;
        });
    });
}

kpmp_status kpmp_scene_knowledge_json(const kpmp_scene *scene, char **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(scene, "scene");
        const kpmp::LoadedScene &ls = *scene->rep;
        *out = copyString(kpmp::knowledgeToJson(ls));
    });
}

kpmp_status kpmp_replay_json(const kpmp_scene *scene, const char *result, size_t length, char **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(scene, "scene");
        require(result, "result");
        *out = copyString(kpmp::replayReport(*scene->rep, std::string(result, length)));
    });
}

kpmp_status kpmp_scene_geometry_json(const kpmp_scene *scene, char **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(scene, "scene");
        *out = copyString(kpmp::sceneGeometryJson(*scene->rep));
    });
}

kpmp_status kpmp_planner_def_init(kpmp_planner_def *def, size_t struct_size)
{
    return guard([&] {
        require(def, "def");
        requireLayout<kpmp_planner_def>(struct_size, "kpmp_planner_def");
        kpmp_planner_def full;
        std::memset(&full, 0, sizeof full);
        full.struct_size = struct_size;
        full.mode = KPMP_MODE_SCENE_DEFAULT;
        full.goal_bias = -1.0;
        full.selection_radius = -1.0;
        full.pruning_radius = -1.0;
        std::memcpy(static_cast<void *>(def), &full, struct_size);
    });
}

void(kpmp_planner_def_default)(kpmp_planner_def *def)
{
    if (def)
        kpmp_planner_def_init(def, Layouts<kpmp_planner_def>::sizes[0]);
}

kpmp_status kpmp_planner_create(kpmp_planner **out, const kpmp_scene *scene, const kpmp_planner_def *def)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(scene, "scene");
        const kpmp_planner_def full = readDefinition(def);
        quietOmpl();
        auto planner = std::make_unique<kpmp_planner>();
        planner->session =
            std::make_unique<kpmp::PlannerSession>(scene->rep, kpmp::resolveSettings(scene->rep->scene, full));
        *out = planner.release();
    });
}

kpmp_status kpmp_planner_solve(kpmp_planner *planner, kpmp_solution **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(planner, "planner");
        *out = newSolution(planner->session->solve(), planner->session->scene());
    });
}

kpmp_status kpmp_planner_set_param(kpmp_planner *planner, const char *key, double value)
{
    return guard([&] {
        require(planner, "planner");
        require(key, "key");
        planner->session->setParameter(key, value);
    });
}

kpmp_status kpmp_planners_json(char **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        *out = copyString(kpmp::plannerTableJson());
    });
}

void kpmp_planner_cancel(kpmp_planner *planner)
{
    if (planner)
        planner->session->cancel();
}

void kpmp_planner_destroy(kpmp_planner *planner)
{
    delete planner;
}

size_t kpmp_solution_place_count(const kpmp_solution *solution)
{
    return solution ? solution->rep.placed.size() : 0;
}

kpmp_status kpmp_solution_place_outcome(const kpmp_solution *solution, size_t index, kpmp_place_outcome *out)
{
    return guard([&] {
        require(solution, "solution");
        const auto &placed = solution->rep.placed;
        if (index >= placed.size())
            throw kpmp::Error(KPMP_E_INDEX, "index: " + std::to_string(index) + " is past the last object to place (" +
                                                std::to_string(placed.size()) + ")");
        const kpmp::PlaceOutcome &p = placed[index];
        writeResult(out, "kpmp_place_outcome", [&](kpmp_place_outcome &o) {
            o.object = solution->scene->rootObjects[static_cast<std::size_t>(p.object)];
            o.error_m = p.error;
            o.heading_error = p.headingError;
            o.speed_m_s = p.speed;
            o.in_place = p.inPlace ? 1 : 0;
        });
    });
}

kpmp_status kpmp_solution_metrics(const kpmp_solution *solution, kpmp_metrics *out)
{
    return guard([&] {
        require(solution, "solution");
        const kpmp::Solution &s = solution->rep;
        writeResult(out, "kpmp_metrics", [&](kpmp_metrics &m) {
            m.solved = s.solved;
            m.exact = s.exact;
            m.goal_distance = s.goalDistance;
            m.planning_time_s = s.planningTime;
            m.power = s.figures.power;
            m.energy_j = s.figures.energy;
            m.path_duration_s = s.figures.duration;
            m.path_steps = s.figures.steps;
            m.replay_ok = s.replayOk;
            m.replay_max_error = s.replayMaxError;
            m.tree_states = s.treeStates;
            m.tree_bytes = s.treeBytes;
            m.propagations = s.propagations;
            m.propagations_move = s.propagationsMove;
            m.propagations_interaction = s.propagationsInteraction;
            m.propagations_contact = s.propagationsContact;
            m.objects_to_place = s.placed.size();
            for (const kpmp::PlaceOutcome &p : s.placed)
            {
                m.objects_placed += p.inPlace ? 1 : 0;
                m.place_error_max_m = std::max(m.place_error_max_m, p.error);
            }
            m.approximate = s.approximate;
            m.power_before = s.before.power;
            m.path_duration_before_s = s.before.duration;
            m.path_steps_before = s.before.steps;
            m.shortcut_time_s = s.shortcutTime;
            m.shortcut_edits = s.shortcutEdits;
            m.mean_power_w = s.figures.meanPower;
            m.peak_step_power_w = s.figures.peakStepPower;
            m.object_travel_m = s.figures.objectTravel;
            m.peak_object_speed_m_s = s.figures.peakObjectSpeed;
            m.contact_time_s = s.figures.contactTime;
            m.energy_before_j = s.before.energy;
            m.mean_power_before_w = s.before.meanPower;
            m.peak_step_power_before_w = s.before.peakStepPower;
            m.object_travel_before_m = s.before.objectTravel;
            m.peak_object_speed_before_m_s = s.before.peakObjectSpeed;
            m.contact_time_before_s = s.before.contactTime;
        });
    });
}

const char *kpmp_solution_planner(const kpmp_solution *solution)
{
    return solution ? solution->rep.planner.c_str() : "";
}

kpmp_mode kpmp_solution_mode(const kpmp_solution *solution)
{
    return solution ? solution->rep.mode : KPMP_MODE_SCENE_DEFAULT;
}

uint32_t kpmp_solution_seed(const kpmp_solution *solution)
{
    return solution ? solution->rep.seed : 0;
}

size_t kpmp_solution_step_count(const kpmp_solution *solution)
{
    return solution ? solution->rep.steps.size() : 0;
}

kpmp_status kpmp_solution_robot_pose(const kpmp_solution *solution, size_t state_index, kpmp_pose *out)
{
    return guard([&] {
        require(solution, "solution");
        require(out, "out");
        *out = toPose(stateAt(solution, state_index).robot().pose);
    });
}

kpmp_status kpmp_solution_object_pose(const kpmp_solution *solution, size_t state_index, size_t object_index,
                                      kpmp_pose *out)
{
    return guard([&] {
        require(solution, "solution");
        require(out, "out");
        const kpmp::WorldState &w = stateAt(solution, state_index);
        const kpmp::LoadedScene &ls = *solution->scene;
        const std::size_t count = kpmp::fileObjectCount(ls);
        if (object_index >= count)
            throw kpmp::Error(KPMP_E_INDEX, "object_index: " + std::to_string(object_index) +
                                                " is past the last object (" + std::to_string(count) + " objects)");
        const int local = kpmp::objectOfFile(ls, object_index);
        if (local < 0)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT,
                              "object_index: object " + std::to_string(object_index) + " ('" +
                                  ls.root->scene.movable[object_index].name +
                                  "') is not in this solution's world (its state took it out)");
        *out = toPose(w.object(static_cast<std::size_t>(local)).pose);
    });
}

size_t kpmp_solution_robot_body_count(const kpmp_solution *solution)
{
    return solution && !solution->rep.states.empty() ? solution->rep.states[0].robotBodies : 0;
}

kpmp_status kpmp_solution_robot_body_pose(const kpmp_solution *solution, size_t state_index, size_t body_index,
                                          kpmp_pose *out)
{
    return guard([&] {
        require(solution, "solution");
        require(out, "out");
        const kpmp::WorldState &w = stateAt(solution, state_index);
        if (body_index >= w.robotBodies)
            throw kpmp::Error(KPMP_E_INDEX, "body_index: " + std::to_string(body_index) + " is past the robot's " +
                                                std::to_string(w.robotBodies) + " bodies");
        *out = toPose(w.bodies[body_index].pose);
    });
}

kpmp_status kpmp_solution_step_torques(const kpmp_solution *solution, size_t step_index, double *out,
                                       size_t capacity, size_t *count)
{
    return guard([&] {
        require(solution, "solution");
        require(count, "count");
        const auto &steps = solution->rep.steps;
        if (step_index >= steps.size())
            throw kpmp::Error(KPMP_E_INDEX, "step_index: " + std::to_string(step_index) + " is past the last step (" +
                                                std::to_string(steps.size()) + " steps)");
        const std::vector<double> &t = steps[step_index].actuation.torques;
        *count = t.size();
        if (capacity > 0)
            require(out, "out");
        for (std::size_t i = 0; i < std::min(capacity, t.size()); ++i)
            out[i] = t[i];
    });
}

kpmp_status kpmp_solution_step(const kpmp_solution *solution, size_t step_index, kpmp_step_info *out)
{
    return guard([&] {
        require(solution, "solution");
        const auto &steps = solution->rep.steps;
        if (step_index >= steps.size())
            throw kpmp::Error(KPMP_E_INDEX, "step_index: " + std::to_string(step_index) + " is past the last step (" +
                                                std::to_string(steps.size()) + " steps)");
        const kpmp::StepRecord &r = steps[step_index];
        writeResult(out, "kpmp_step_info", [&](kpmp_step_info &i) {
            i.force_x = r.actuation.force.x;
            i.force_y = r.actuation.force.y;
            i.duration_s = r.duration;
            i.range_min = r.kappa.range.min;
            i.range_max = r.kappa.range.max;
            i.location = r.kappa.location;
            i.contact_object = r.kappa.contactObject >= 0
                                   ? static_cast<int>(solution->scene->rootObjects[static_cast<std::size_t>(r.kappa.contactObject)])
                                   : -1;
            i.power = r.power;
        });
    });
}

kpmp_status kpmp_solution_json(const kpmp_solution *solution, int include, char **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(solution, "solution");
        *out = copyString(kpmp::solutionToJson(solution->rep, (include & KPMP_JSON_PATH) != 0,
                                               (include & KPMP_JSON_TREE) != 0));
    });
}

void kpmp_solution_destroy(kpmp_solution *solution)
{
    delete solution;
}

}  // extern "C"
