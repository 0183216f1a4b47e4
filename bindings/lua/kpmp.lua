-- LuaJIT FFI binding of libkpmp, the kappa-PMP planning kernel.
--
--   local kpmp = require("kpmp")
--   local scene = assert(kpmp.load_scene("scenes/holonomic-push.json"))
--   local solution = assert(kpmp.plan(scene, {planner = "kpiece", mode = "kappa", seed = 1, time_limit = 30}))
--   for i, p in ipairs(solution.robot) do print(p.x, p.y) end
--
-- Functions return a value, or nil and the library's message (Lua style);
-- handles are released by ffi.gc. The library is found through KPMP_LIBRARY,
-- then beside this file's checkout (build/capi/libkpmp.so), then the system.
local ffi = require("ffi")

-- The declarations of include/kpmp/kpmp.h, without its preprocessor lines.
ffi.cdef [[
typedef enum kpmp_status {
    KPMP_OK = 0, KPMP_E_INVALID_ARGUMENT = -1, KPMP_E_STRUCT_SIZE = -2, KPMP_E_IO = -3, KPMP_E_PARSE = -4,
    KPMP_E_SCENE = -5, KPMP_E_ONTOLOGY = -6, KPMP_E_INDEX = -7, KPMP_E_PLANNER = -8, KPMP_E_NO_MEMORY = -9,
    KPMP_E_INTERNAL = -10
} kpmp_status;
typedef enum kpmp_mode {
    KPMP_MODE_SCENE_DEFAULT = 0, KPMP_MODE_KAPPA = 1, KPMP_MODE_PLAIN = 2, KPMP_MODE_PLAIN_NARROW = 3,
    KPMP_MODE_KAPPA_FIRST = 4
} kpmp_mode;
typedef enum kpmp_location {
    KPMP_LOCATION_MOVE = 0, KPMP_LOCATION_INTERACTION = 1, KPMP_LOCATION_CONTACT = 2, KPMP_LOCATION_PLAIN = 3
} kpmp_location;
typedef enum kpmp_object_class {
    KPMP_OBJECT_FIXED = 0, KPMP_OBJECT_FREE = 1, KPMP_OBJECT_CONSTRAINED = 2, KPMP_OBJECT_TOO_HEAVY = 3
} kpmp_object_class;
typedef struct kpmp_scene kpmp_scene;
typedef struct kpmp_planner kpmp_planner;
typedef struct kpmp_solution kpmp_solution;
typedef struct kpmp_pose { double x, y, theta; } kpmp_pose;
int kpmp_version_number(void);
const char *kpmp_version_string(void);
int kpmp_abi_version(void);
const char *kpmp_last_error(void);
const char *kpmp_status_name(int status);
const char *kpmp_object_class_name(int object_class);
const char *kpmp_location_name(int location);
const char *kpmp_mode_name(int mode);
kpmp_status kpmp_mode_from_name(const char *name, kpmp_mode *out);
const char *kpmp_shortcut_cost_name(int cost);
void kpmp_string_free(char *text);
kpmp_status kpmp_scene_load_file(kpmp_scene **out, const char *path);
kpmp_status kpmp_scene_load_string(kpmp_scene **out, const char *json, size_t length, const char *base_dir);
void kpmp_scene_destroy(kpmp_scene *scene);
const char *kpmp_scene_name(const kpmp_scene *scene);
size_t kpmp_scene_object_count(const kpmp_scene *scene);
typedef struct kpmp_object_info {
    size_t struct_size; const char *name; kpmp_object_class object_class; double mass; double ground_friction;
    double push_force; size_t region_count; kpmp_pose start; int present;
} kpmp_object_info;
kpmp_status kpmp_scene_object(const kpmp_scene *scene, size_t index, kpmp_object_info *out);
kpmp_status kpmp_scene_knowledge_json(const kpmp_scene *scene, char **out);
kpmp_status kpmp_replay_json(const kpmp_scene *scene, const char *result, size_t length, char **out);
kpmp_status kpmp_scene_geometry_json(const kpmp_scene *scene, char **out);
typedef int (*kpmp_progress_fn)(void *user, double elapsed_s, size_t propagations, size_t tree_states);
typedef struct kpmp_planner_def {
    size_t struct_size; const char *planner; kpmp_mode mode; uint32_t seed; double time_limit_s;
    int min_control_steps; int max_control_steps; double goal_bias; kpmp_progress_fn progress; void *progress_user;
    double progress_interval_s; size_t max_tree_states; int grid_cells; double selection_radius;
    double pruning_radius; size_t max_propagations; long long shortcut_budget; unsigned threads;
    unsigned reserved_0_2_padding; int shortcut_cost;
} kpmp_planner_def;
kpmp_status kpmp_planner_def_init(kpmp_planner_def *def, size_t struct_size);
void kpmp_planner_def_default(kpmp_planner_def *def);
kpmp_status kpmp_planner_create(kpmp_planner **out, const kpmp_scene *scene, const kpmp_planner_def *def);
kpmp_status kpmp_planner_solve(kpmp_planner *planner, kpmp_solution **out);
kpmp_status kpmp_planner_set_param(kpmp_planner *planner, const char *key, double value);
kpmp_status kpmp_planners_json(char **out);
void kpmp_planner_cancel(kpmp_planner *planner);
void kpmp_planner_destroy(kpmp_planner *planner);
typedef struct kpmp_metrics {
    size_t struct_size; int solved; int exact; double goal_distance; double planning_time_s; double power;
    double energy_j; double path_duration_s; size_t path_steps; int replay_ok; double replay_max_error;
    size_t tree_states; size_t propagations;
    size_t propagations_move; size_t propagations_interaction; size_t propagations_contact; int approximate;
    double power_before; double path_duration_before_s; size_t path_steps_before; double shortcut_time_s;
    size_t shortcut_edits;
    double mean_power_w; double peak_step_power_w; double object_travel_m; double peak_object_speed_m_s;
    double contact_time_s;
    double energy_before_j; double mean_power_before_w; double peak_step_power_before_w;
    double object_travel_before_m; double peak_object_speed_before_m_s; double contact_time_before_s;
    size_t objects_to_place; size_t objects_placed; double place_error_max_m; size_t tree_bytes;
} kpmp_metrics;
kpmp_status kpmp_solution_metrics(const kpmp_solution *solution, kpmp_metrics *out);
const char *kpmp_solution_planner(const kpmp_solution *solution);
kpmp_mode kpmp_solution_mode(const kpmp_solution *solution);
uint32_t kpmp_solution_seed(const kpmp_solution *solution);
size_t kpmp_solution_step_count(const kpmp_solution *solution);
kpmp_status kpmp_solution_robot_pose(const kpmp_solution *solution, size_t state_index, kpmp_pose *out);
kpmp_status kpmp_solution_object_pose(const kpmp_solution *solution, size_t state_index, size_t object_index,
                                      kpmp_pose *out);
typedef struct kpmp_step_info {
    size_t struct_size; double force_x, force_y; double duration_s; double range_min, range_max;
    kpmp_location location; int contact_object; double power;
} kpmp_step_info;
kpmp_status kpmp_solution_step(const kpmp_solution *solution, size_t step_index, kpmp_step_info *out);
size_t kpmp_solution_robot_body_count(const kpmp_solution *solution);
kpmp_status kpmp_solution_robot_body_pose(const kpmp_solution *solution, size_t state_index, size_t body_index,
                                          kpmp_pose *out);
kpmp_status kpmp_solution_step_torques(const kpmp_solution *solution, size_t step_index, double *out,
                                       size_t capacity, size_t *count);
kpmp_status kpmp_solution_json(const kpmp_solution *solution, int include, char **out);
void kpmp_solution_destroy(kpmp_solution *solution);
typedef struct kpmp_twist { double vx, vy, w; } kpmp_twist;
typedef struct kpmp_state kpmp_state;
typedef struct kpmp_query kpmp_query;
kpmp_status kpmp_state_from_scene(const kpmp_scene *scene, kpmp_state **out);
kpmp_status kpmp_state_from_solution(const kpmp_solution *solution, size_t state_index, kpmp_state **out);
kpmp_status kpmp_state_copy(const kpmp_state *state, kpmp_state **out);
void kpmp_state_destroy(kpmp_state *state);
size_t kpmp_state_object_count(const kpmp_state *state);
size_t kpmp_state_joint_count(const kpmp_state *state);
kpmp_status kpmp_state_robot(const kpmp_state *state, kpmp_pose *pose, kpmp_twist *velocity);
kpmp_status kpmp_state_set_robot(kpmp_state *state, const kpmp_pose *pose, const kpmp_twist *velocity);
kpmp_status kpmp_state_joints(const kpmp_state *state, double *angles, double *rates, size_t capacity, size_t *count);
kpmp_status kpmp_state_set_joints(kpmp_state *state, const double *angles, const double *rates, size_t count);
kpmp_status kpmp_state_object(const kpmp_state *state, size_t index, kpmp_pose *pose, kpmp_twist *velocity,
                              int *present);
kpmp_status kpmp_state_set_object(kpmp_state *state, size_t index, const kpmp_pose *pose, const kpmp_twist *velocity);
kpmp_status kpmp_state_set_present(kpmp_state *state, size_t index, int present);
typedef struct kpmp_goal {
    size_t struct_size; double x, y; double tolerance; int has_heading; double heading; double heading_tolerance;
    const char *object;
} kpmp_goal;
kpmp_status kpmp_scene_goal(const kpmp_scene *scene, kpmp_goal *out);
kpmp_status kpmp_scene_derive(kpmp_scene **out, const kpmp_state *state, const kpmp_goal *goal);
kpmp_status kpmp_state_validate(const kpmp_state *state, const kpmp_goal *goal);
kpmp_status kpmp_scene_json(const kpmp_scene *scene, char **out);
typedef struct kpmp_place {
    size_t struct_size; const char *object; double x, y; double tolerance; int has_heading; double heading;
    double heading_tolerance;
} kpmp_place;
size_t kpmp_scene_place_count(const kpmp_scene *scene);
kpmp_status kpmp_scene_place(const kpmp_scene *scene, size_t index, kpmp_place *out);
kpmp_status kpmp_scene_derive_places(kpmp_scene **out, const kpmp_state *state, const kpmp_goal *goal,
                                     const kpmp_place *places, size_t count);
typedef struct kpmp_place_outcome {
    size_t struct_size; size_t object; double error_m; double heading_error; double speed_m_s; int in_place;
} kpmp_place_outcome;
size_t kpmp_solution_place_count(const kpmp_solution *solution);
kpmp_status kpmp_solution_place_outcome(const kpmp_solution *solution, size_t index, kpmp_place_outcome *out);
typedef enum kpmp_query_status { KPMP_QUERY_RUNNING = 0, KPMP_QUERY_SOLVED = 1, KPMP_QUERY_FAILED = 2 } kpmp_query_status;
kpmp_status kpmp_query_begin(kpmp_query **out, const kpmp_planner *planner, const kpmp_state *state,
                             const kpmp_goal *goal);
kpmp_status kpmp_query_advance(kpmp_query *query, size_t propagations, double milliseconds, kpmp_query_status *status);
kpmp_status kpmp_query_best(kpmp_query *query, kpmp_solution **out);
kpmp_status kpmp_query_finish(kpmp_query *query, kpmp_solution **out);
kpmp_status kpmp_query_finish_within(kpmp_query *query, double milliseconds, kpmp_query_status *status,
                                     kpmp_solution **out);
void kpmp_query_destroy(kpmp_query *query);
typedef struct kpmp_query_info { size_t struct_size; size_t propagations; size_t last_advance_propagations; int end; } kpmp_query_info;
kpmp_status kpmp_query_cancel(kpmp_query *query);
kpmp_status kpmp_query_progress(const kpmp_query *query, kpmp_query_info *out);
typedef struct kpmp_executor kpmp_executor;
typedef struct kpmp_executor_def {
    size_t struct_size; double budget_ms; size_t budget_propagations; unsigned check_every; unsigned max_replans;
    double tolerance; double aim; double rest_speed; unsigned max_rest_steps; int open_loop;
    double track_frequency;
} kpmp_executor_def;
typedef struct kpmp_command {
    size_t struct_size; int phase; double force_x, force_y; size_t torque_count; double torques[8];
    size_t plan_step; size_t replans; size_t plain_fallbacks; size_t back_offs;
} kpmp_command;
void kpmp_executor_def_init(kpmp_executor_def *def);
kpmp_status kpmp_executor_create(kpmp_executor **out, const kpmp_planner *planner, const kpmp_state *start,
                                 const kpmp_goal *goal, const kpmp_executor_def *def);
kpmp_status kpmp_executor_step(kpmp_executor *executor, const kpmp_state *measured, kpmp_command *out);
kpmp_status kpmp_executor_plan(const kpmp_executor *executor, kpmp_solution **out);
const char *kpmp_executor_problem(const kpmp_executor *executor);
void kpmp_executor_destroy(kpmp_executor *executor);
typedef struct kpmp_execution_check {
    size_t struct_size; int reaches_goal; int valid; long long first_invalid; long long departs_at;
    double start_deviation; double max_deviation; double goal_distance; size_t steps;
} kpmp_execution_check;
kpmp_status kpmp_solution_check_from(const kpmp_solution *solution, size_t step_index, const kpmp_state *measured,
                                     double tolerance, kpmp_execution_check *out);
typedef struct kpmp_robustness {
    size_t struct_size; size_t samples; size_t succeeded; size_t reached_goal; size_t broke_rule; size_t unsettled;
    double success_share; double success_low; double success_high; int nominal_succeeds; int uncertain;
    double goal_distance_median; double goal_distance_max; double place_error_max; double seconds;
} kpmp_robustness;
kpmp_status kpmp_solution_robustness(const kpmp_solution *solution, const char *uncertainty, size_t samples,
                                     uint32_t seed, kpmp_robustness *out);
kpmp_status kpmp_planner_set_uncertainty(kpmp_planner *planner, const char *uncertainty);
kpmp_status kpmp_robustness_json(const kpmp_scene *scene, const char *result, size_t length, const char *uncertainty,
                                 size_t samples, uint32_t seed, char **out);
]]

local ABI_VERSION = 1

local function here()
  local source = debug.getinfo(1, "S").source
  return source:match("^@(.*)/[^/]*$") or "."
end

local function load_library()
  local tried = {}
  local candidates = {}
  if os.getenv("KPMP_LIBRARY") then
    candidates = {os.getenv("KPMP_LIBRARY")}
  else
    candidates = {here() .. "/libkpmp.so", here() .. "/../../build/capi/libkpmp.so", "kpmp"}
  end
  for _, path in ipairs(candidates) do
    local ok, lib = pcall(ffi.load, path)
    if ok then return lib end
    tried[#tried + 1] = path .. ": " .. tostring(lib)
  end
  error("libkpmp not found (set KPMP_LIBRARY); tried " .. table.concat(tried, "; "))
end

local C = load_library()
if C.kpmp_abi_version() ~= ABI_VERSION then
  error(("libkpmp has ABI %d, this binding needs %d"):format(C.kpmp_abi_version(), ABI_VERSION))
end

local M = {lib = C}
-- Enum names come from the library, the one place that names them.
local MODES, LOCATIONS, CLASSES = {}, {}, {}
for v = 0, 4 do MODES[ffi.string(C.kpmp_mode_name(v))] = v end
for v = 0, 3 do LOCATIONS[v] = ffi.string(C.kpmp_location_name(v)) end
for v = 0, 3 do CLASSES[v] = ffi.string(C.kpmp_object_class_name(v)) end

local function failure(status)
  return nil, ffi.string(C.kpmp_status_name(status)) .. ": " .. ffi.string(C.kpmp_last_error())
end

-- The FFI turns a negative Lua number into a huge unsigned one without a word (a count of -1
-- becomes "no limit", an index of -1 becomes 18446744073709551615): counts and indices are
-- checked first. Returns nil when `v` is a whole number of 0 or more, else the message.
local function not_whole(what, v)
  if v == nil then return nil end
  if type(v) ~= "number" or v ~= math.floor(v) or v < 0 then
    return "KPMP_E_INVALID_ARGUMENT: " .. what .. " must be a whole number of 0 or more, got " .. tostring(v)
  end
  return nil
end

function M.version() return ffi.string(C.kpmp_version_string()) end

--- Loads and validates a scene file; returns the scene, or nil and the message.
function M.load_scene(path)
  local out = ffi.new("kpmp_scene*[1]")
  local st = C.kpmp_scene_load_file(out, path)
  if st ~= 0 then return failure(st) end
  return ffi.gc(out[0], C.kpmp_scene_destroy)
end

function M.scene_from_string(text, base_dir)
  local out = ffi.new("kpmp_scene*[1]")
  local st = C.kpmp_scene_load_string(out, text, #text, base_dir)
  if st ~= 0 then return failure(st) end
  return ffi.gc(out[0], C.kpmp_scene_destroy)
end

--- The scene's movable objects with their inferred class.
function M.objects(scene)
  local list = {}
  for i = 0, tonumber(C.kpmp_scene_object_count(scene)) - 1 do
    local info = ffi.new("kpmp_object_info")
    info.struct_size = ffi.sizeof(info)
    assert(C.kpmp_scene_object(scene, i, info) == 0)
    list[#list + 1] = {name = ffi.string(info.name), class = CLASSES[tonumber(info.object_class)],
                       mass = info.mass, push_force = info.push_force, regions = tonumber(info.region_count),
                       present = info.present ~= 0}
  end
  return list
end

--- The text a C function returns through `char **out` (call(out) gives its status),
--- or nil and the message.
local function text_from(call)
  local out = ffi.new("char*[1]")
  local st = call(out)
  if st ~= 0 then return failure(st) end
  local text = ffi.string(out[0])
  C.kpmp_string_free(out[0])
  return text
end

--- The scene's geometry (outlines, start poses, goal) as a JSON string.
function M.geometry_json(scene)
  return text_from(function(out) return C.kpmp_scene_geometry_json(scene, out) end)
end

--- The manipulation knowledge (classes, mRegions, kappa at the start) as a JSON string.
function M.knowledge_json(scene)
  return text_from(function(out) return C.kpmp_scene_knowledge_json(scene, out) end)
end

--- Checks a plan in `scene`: a result's JSON text (solution_json with the path) re-simulated
--- in full worlds; the report as a JSON string (reaches_goal, invalid_steps, max_deviation_m, ...).
function M.replay_json(scene, result)
  return text_from(function(out) return C.kpmp_replay_json(scene, result, #result, out) end)
end

--- How robust a plan is in `scene`: a result's JSON text (solution_json with the path), its forces played in
--- `samples` worlds drawn with `seed` from the scene's uncertainty, or from `uncertainty` (JSON text laid on
--- it; nil: the scene's); the report as a JSON string (success_share, success_interval_95, worlds, ...).
function M.robustness_json(scene, result, samples, seed, uncertainty)
  return text_from(function(out)
    return C.kpmp_robustness_json(scene, result, #result, uncertainty, samples or 100, seed or 1, out)
  end)
end

--- Every planner and its parameters, as the library's JSON document.
function M.planners_json()
  return text_from(C.kpmp_planners_json)
end

--- Plans on `scene`. options: planner, mode ("kappa"|"plain"|"plain-narrow"|"kappa-first"), seed, time_limit,
--- min_control_steps, max_control_steps, goal_bias, max_tree_states, max_propagations,
--- progress (function(elapsed, propagations, tree_states), true to stop), progress_interval
--- (the work budget: a solve it ends is the same on any machine), threads (searches racing on
--- the query; the result's seed is the winner's), params (a table of planner
--- parameters by key: see M.planners_json()), shortcut_budget, shortcut_cost ("duration",
--- "power" or "balanced": what shortcutting lowers). Returns a plain Lua table
--- (metrics, robot and object poses per state, steps), or nil and the message.
-- A planner with the options of M.plan; the progress callback (if any) is returned to be freed.
local function make_planner(scene, options)
  options = options or {}
  for _, key in ipairs({"seed", "min_control_steps", "max_control_steps", "max_tree_states", "max_propagations",
                        "threads"}) do
    local bad = not_whole(key, options[key])
    if bad then return nil, bad end
  end
  local def = ffi.new("kpmp_planner_def")
  assert(C.kpmp_planner_def_init(def, ffi.sizeof(def)) == 0)
  if options.planner then def.planner = options.planner end
  if options.mode then
    local chosen = ffi.new("kpmp_mode[1]")
    local st = C.kpmp_mode_from_name(tostring(options.mode), chosen)
    if st ~= 0 then return failure(st) end  -- the library's message lists the modes
    def.mode = chosen[0]
  end
  def.seed = options.seed or 0
  def.time_limit_s = options.time_limit or 0
  def.min_control_steps = options.min_control_steps or 0
  def.max_control_steps = options.max_control_steps or 0
  def.goal_bias = options.goal_bias or -1
  def.max_tree_states = options.max_tree_states or 0
  def.max_propagations = options.max_propagations or 0
  def.threads = options.threads or 1
  def.shortcut_budget = options.shortcut_budget or 0
  if options.shortcut_cost then
    local cost
    for v = 0, 2 do
      if ffi.string(C.kpmp_shortcut_cost_name(v)) == options.shortcut_cost then cost = v end
    end
    if not cost then return nil, "shortcut_cost: " .. tostring(options.shortcut_cost) .. " is not duration, power or balanced" end
    def.shortcut_cost = cost
  end
  -- progress(elapsed_s, propagations, tree_states) -> true to stop; called on this thread.
  local callback
  if options.progress then
    callback = ffi.cast("kpmp_progress_fn", function(_, elapsed, propagations, states)
      return options.progress(elapsed, tonumber(propagations), tonumber(states)) and 1 or 0
    end)
    def.progress = callback
    def.progress_interval_s = options.progress_interval or 0.1
  end
  local po = ffi.new("kpmp_planner*[1]")
  local st = C.kpmp_planner_create(po, scene, def)
  if st ~= 0 then return failure(st) end
  local planner = ffi.gc(po[0], C.kpmp_planner_destroy)
  for key, value in pairs(options.params or {}) do
    st = C.kpmp_planner_set_param(planner, key, value)
    if st ~= 0 then return failure(st) end
  end
  -- Spreads (JSON text) for robust planning's drawn worlds (docs/robustness.md).
  if options.uncertainty then
    st = C.kpmp_planner_set_uncertainty(planner, options.uncertainty)
    if st ~= 0 then return failure(st) end
  end
  return planner, nil, callback
end

-- kpmp_metrics' fields: the numbers, and the flags (true or false here).
local METRIC_FIELDS = {"goal_distance", "planning_time_s", "power", "energy_j", "path_duration_s", "path_steps",
  "replay_max_error", "tree_states", "propagations", "propagations_move", "propagations_interaction",
  "propagations_contact", "power_before", "path_duration_before_s", "path_steps_before", "shortcut_time_s",
  "shortcut_edits", "mean_power_w", "peak_step_power_w", "object_travel_m", "peak_object_speed_m_s",
  "contact_time_s", "energy_before_j", "mean_power_before_w", "peak_step_power_before_w", "object_travel_before_m",
  "peak_object_speed_before_m_s", "contact_time_before_s", "objects_to_place", "objects_placed",
  "place_error_max_m", "tree_bytes"}
local METRIC_FLAGS = {"solved", "exact", "replay_ok", "approximate"}

-- A solution handle as a plain Lua table (metrics, poses per state and per robot body, steps with
-- torques); `handle` keeps the solution for M.state_from_solution and M.check_from.
local function solution_table(sol, scene)
  local m = ffi.new("kpmp_metrics")
  m.struct_size = ffi.sizeof(m)
  assert(C.kpmp_solution_metrics(sol, m) == 0)
  -- One vocabulary (docs/metrics.md, "Result fields"): every kpmp_metrics field by its C name.
  local result = {planner = ffi.string(C.kpmp_solution_planner(sol)),
                  mode = ffi.string(C.kpmp_mode_name(C.kpmp_solution_mode(sol))),
                  seed = tonumber(C.kpmp_solution_seed(sol)), step_count = tonumber(C.kpmp_solution_step_count(sol)),
                  robot = {}, robot_bodies = {}, objects = {}, steps = {}, placed = {}}
  for _, name in ipairs(METRIC_FIELDS) do result[name] = tonumber(m[name]) end
  for _, name in ipairs(METRIC_FLAGS) do result[name] = m[name] ~= 0 end
  -- objects to place: how each ends up at the path's end (object is a 0-based index, as in the C ABI)
  local outcome = ffi.new("kpmp_place_outcome")
  for k = 0, tonumber(C.kpmp_solution_place_count(sol)) - 1 do
    outcome.struct_size = ffi.sizeof(outcome)
    assert(C.kpmp_solution_place_outcome(sol, k, outcome) == 0)
    result.placed[k + 1] = {object = tonumber(outcome.object), error = outcome.error_m,
                            heading_error = outcome.heading_error == outcome.heading_error and outcome.heading_error or nil,
                            speed = outcome.speed_m_s, in_place = outcome.in_place ~= 0}
  end
  -- every robot body per state (a car's chassis and tyres, an arm's links and effector)
  for b = 1, tonumber(C.kpmp_solution_robot_body_count(sol)) do result.robot_bodies[b] = {} end
  local pose = ffi.new("kpmp_pose")
  -- objects by the scene file's index (1-based here); one a state took out of the world has no trail
  local count = tonumber(C.kpmp_scene_object_count(scene))
  for o = 1, count do result.objects[o] = C.kpmp_solution_object_pose(sol, 0, o - 1, pose) == 0 and {} or false end
  for i = 0, result.path_steps do
    assert(C.kpmp_solution_robot_pose(sol, i, pose) == 0)
    result.robot[#result.robot + 1] = {x = pose.x, y = pose.y, theta = pose.theta}
    for b, trail in ipairs(result.robot_bodies) do
      assert(C.kpmp_solution_robot_body_pose(sol, i, b - 1, pose) == 0)
      trail[#trail + 1] = {x = pose.x, y = pose.y, theta = pose.theta}
    end
    for o = 1, count do
      local trail = result.objects[o]
      if trail then
        assert(C.kpmp_solution_object_pose(sol, i, o - 1, pose) == 0)
        trail[#trail + 1] = {x = pose.x, y = pose.y, theta = pose.theta}
      end
    end
  end
  local step = ffi.new("kpmp_step_info")
  step.struct_size = ffi.sizeof(step)
  local torques, count = ffi.new("double[16]"), ffi.new("size_t[1]")
  for i = 0, result.path_steps - 1 do
    assert(C.kpmp_solution_step(sol, i, step) == 0)
    assert(C.kpmp_solution_step_torques(sol, i, torques, 16, count) == 0)
    local tau = {}
    for k = 0, math.min(tonumber(count[0]), 16) - 1 do tau[#tau + 1] = torques[k] end
    result.steps[#result.steps + 1] = {fx = step.force_x, fy = step.force_y, duration = step.duration_s,
                                       range = {step.range_min, step.range_max},
                                       location = LOCATIONS[tonumber(step.location)], power = step.power,
                                       contact_object = step.contact_object, torques = tau}
  end
  result.handle = sol
  return result
end


function M.plan(scene, options)
  local planner, err, callback = make_planner(scene, options or {})
  if not planner then return nil, err end
  local result, message = M.solve(planner, scene)
  if callback then callback:free() end
  return result, message
end

--- A planner handle with M.plan's options (a progress callback, if given, lives as long as the handle),
--- for M.solve and M.cancel.
function M.planner(scene, options)
  local planner, err, callback = make_planner(scene, options or {})
  if not planner then return nil, err end
  if callback then ffi.gc(planner, function(p) C.kpmp_planner_destroy(p); callback:free() end) end
  return planner
end

--- Solves with a planner of M.planner; the result table as M.plan gives it.
function M.solve(planner, scene)
  local so = ffi.new("kpmp_solution*[1]")
  local st = C.kpmp_planner_solve(planner, so)
  if st ~= 0 then return failure(st) end
  return solution_table(ffi.gc(so[0], C.kpmp_solution_destroy), scene)
end


--- The whole result as JSON (with the path).
function M.solution_json(result)
  return text_from(function(out) return C.kpmp_solution_json(result.handle, 1, out) end)
end

-- ---- a live world (docs/live-world.md) ----------------------------------------------------

local State = {}
State.__index = State

local function wrap_state(handle, owner)
  return setmetatable({handle = ffi.gc(handle, C.kpmp_state_destroy), owner = owner}, State)
end

--- The start of `scene` as a state to edit.
function M.state_from_scene(scene)
  local out = ffi.new("kpmp_state*[1]")
  local st = C.kpmp_state_from_scene(scene, out)
  if st ~= 0 then return failure(st) end
  return wrap_state(out[0], scene)
end

--- State `index` (0 .. step_count) of a result of M.plan or a query.
function M.state_from_solution(result, index)
  local bad = not_whole("index", index)
  if bad then return nil, bad end
  local out = ffi.new("kpmp_state*[1]")
  local st = C.kpmp_state_from_solution(result.handle, index, out)
  if st ~= 0 then return failure(st) end
  return wrap_state(out[0], result)
end

function State:copy()
  local out = ffi.new("kpmp_state*[1]")
  local st = C.kpmp_state_copy(self.handle, out)
  if st ~= 0 then return failure(st) end
  return wrap_state(out[0], self.owner)
end
function State:object_count() return tonumber(C.kpmp_state_object_count(self.handle)) end
function State:joint_count() return tonumber(C.kpmp_state_joint_count(self.handle)) end
--- The tool's pose {x, y, theta} and velocity {vx, vy, w}.
function State:robot()
  local p, v = ffi.new("kpmp_pose"), ffi.new("kpmp_twist")
  local st = C.kpmp_state_robot(self.handle, p, v)
  if st ~= 0 then return failure(st) end
  return {x = p.x, y = p.y, theta = p.theta}, {vx = v.vx, vy = v.vy, w = v.w}
end
--- Moves a disc or a car: pose {x, y, theta}, velocity {vx, vy, w} or nil (at rest). True, or nil and the message.
function State:set_robot(pose, velocity)
  local v = velocity and ffi.new("kpmp_twist", velocity.vx or 0, velocity.vy or 0, velocity.w or 0) or nil
  local st = C.kpmp_state_set_robot(self.handle, ffi.new("kpmp_pose", pose.x, pose.y, pose.theta or 0), v)
  if st ~= 0 then return failure(st) end
  return true
end
--- Joint angles and rates (an arm's links, a car's steering), as two arrays.
function State:joints()
  local n = self:joint_count()
  local q, dq, count = ffi.new("double[?]", n + 1), ffi.new("double[?]", n + 1), ffi.new("size_t[1]")
  assert(C.kpmp_state_joints(self.handle, q, dq, n, count) == 0)
  local angles, rates = {}, {}
  for i = 0, n - 1 do angles[i + 1], rates[i + 1] = q[i], dq[i] end
  return angles, rates
end
function State:set_joints(angles, rates)
  local n = #angles
  local q = ffi.new("double[?]", n + 1, angles)
  local dq = rates and ffi.new("double[?]", n + 1, rates) or nil
  local st = C.kpmp_state_set_joints(self.handle, q, dq, n)
  if st ~= 0 then return failure(st) end
  return true
end
--- Object `index` (0-based, as in the scene file): pose, velocity, whether it is in the world.
function State:object(index)
  local bad = not_whole("index", index)
  if bad then return nil, bad end
  local p, v, present = ffi.new("kpmp_pose"), ffi.new("kpmp_twist"), ffi.new("int[1]")
  local st = C.kpmp_state_object(self.handle, index, p, v, present)
  if st ~= 0 then return failure(st) end
  return {x = p.x, y = p.y, theta = p.theta}, {vx = v.vx, vy = v.vy, w = v.w}, present[0] ~= 0
end
function State:set_object(index, pose, velocity)
  local bad = not_whole("index", index)
  if bad then return nil, bad end
  local v = velocity and ffi.new("kpmp_twist", velocity.vx or 0, velocity.vy or 0, velocity.w or 0) or nil
  local st = C.kpmp_state_set_object(self.handle, index, ffi.new("kpmp_pose", pose.x, pose.y, pose.theta or 0), v)
  if st ~= 0 then return failure(st) end
  return true
end
function State:set_present(index, present)
  local bad = not_whole("index", index)
  if bad then return nil, bad end
  local st = C.kpmp_state_set_present(self.handle, index, present and 1 or 0)
  if st ~= 0 then return failure(st) end
  return true
end

-- A goal table {x, y, tolerance, heading (optional), heading_tolerance, object (optional)} as the C struct.
local function goal_struct(goal)
  if not goal then return nil end
  local g = ffi.new("kpmp_goal")
  g.struct_size = ffi.sizeof(g)
  g.x, g.y, g.tolerance = goal.x, goal.y, goal.tolerance
  g.has_heading = goal.heading and 1 or 0
  g.heading = goal.heading or 0
  g.heading_tolerance = goal.heading_tolerance or 0.3
  g.object = goal.object  -- the Lua string outlives the call: the goal table holds it
  return g
end

--- Checks the state (with `goal`; nil: its scene's) as a scene file's start is checked.
function State:validate(goal)
  local st = C.kpmp_state_validate(self.handle, goal_struct(goal))
  if st ~= 0 then return failure(st) end
  return true
end

--- The scene's goal for the tool as a table; nil and the message when its goal is for objects alone.
function M.goal(scene)
  local g = ffi.new("kpmp_goal")
  g.struct_size = ffi.sizeof(g)
  local st = C.kpmp_scene_goal(scene, g)
  if st ~= 0 then return failure(st) end
  return {x = g.x, y = g.y, tolerance = g.tolerance, heading = g.has_heading ~= 0 and g.heading or nil,
          heading_tolerance = g.heading_tolerance, object = g.object ~= nil and ffi.string(g.object) or nil}
end

--- The scene name.
function M.scene_name(scene) return ffi.string(C.kpmp_scene_name(scene)) end

--- A scene with `state` as its start and `goal` as its goal (nil: the state's scene's), without file I/O.
function M.derive(state, goal)
  local out = ffi.new("kpmp_scene*[1]")
  local st = C.kpmp_scene_derive(out, state.handle, goal_struct(goal))
  if st ~= 0 then return failure(st) end
  return ffi.gc(out[0], C.kpmp_scene_destroy)
end

--- The objects the scene's goal places, as tables {object, x, y, tolerance, heading (optional), heading_tolerance}.
function M.places(scene)
  local out, p = {}, ffi.new("kpmp_place")
  for k = 0, tonumber(C.kpmp_scene_place_count(scene)) - 1 do
    p.struct_size = ffi.sizeof(p)
    assert(C.kpmp_scene_place(scene, k, p) == 0)
    out[k + 1] = {object = ffi.string(p.object), x = p.x, y = p.y, tolerance = p.tolerance,
                  heading = p.has_heading ~= 0 and p.heading or nil, heading_tolerance = p.heading_tolerance}
  end
  return out
end

--- As M.derive, with objects to place (a list of M.places' tables) beside `goal` (nil: the objects alone).
function M.derive_places(state, places, goal)
  local n = #places
  local c = ffi.new("kpmp_place[?]", math.max(n, 1))
  for k, p in ipairs(places) do
    local e = c[k - 1]
    e.struct_size = ffi.sizeof("kpmp_place")
    e.object = p.object  -- the Lua strings outlive the call: the places table holds them
    e.x, e.y, e.tolerance = p.x, p.y, p.tolerance
    e.has_heading = p.heading and 1 or 0
    e.heading = p.heading or 0
    e.heading_tolerance = p.heading_tolerance or 0.3
  end
  local out = ffi.new("kpmp_scene*[1]")
  local st = C.kpmp_scene_derive_places(out, state.handle, goal_struct(goal), c, n)
  if st ~= 0 then return failure(st) end
  return ffi.gc(out[0], C.kpmp_scene_destroy)
end

--- The scene file `scene` is (a derived one's with its start and goal).
function M.scene_json(scene)
  return text_from(function(out) return C.kpmp_scene_json(scene, out) end)
end

local Query = {}
Query.__index = Query
local QUERY_STATUS = {[0] = "running", [1] = "solved", [2] = "failed"}

--- A query in slices with M.plan's options, from `state` (nil: the start) to `goal` (nil: the scene's).
function M.query(scene, options, state, goal)
  local planner, err = make_planner(scene, options or {})
  if not planner then return nil, err end
  local g = goal_struct(goal)
  local out = ffi.new("kpmp_query*[1]")
  local st = C.kpmp_query_begin(out, planner, state and state.handle or nil, g)
  if st ~= 0 then return failure(st) end
  -- the query keeps what it needs of the planner; the scene of its results is its own
  return setmetatable({handle = ffi.gc(out[0], C.kpmp_query_destroy), scene = scene}, Query)
end

--- At most `propagations` more steps or `milliseconds` (0: no bound of that kind): "running", "solved", "failed".
function Query:advance(propagations, milliseconds)
  local bad = not_whole("propagations", propagations)
  if bad then return nil, bad end
  if milliseconds and not (milliseconds >= 0) then
    return nil, "KPMP_E_INVALID_ARGUMENT: milliseconds must be 0 (no limit) or more, got " .. tostring(milliseconds)
  end
  local status = ffi.new("kpmp_query_status[1]")
  local st = C.kpmp_query_advance(self.handle, propagations or 0, milliseconds or 0, status)
  if st ~= 0 then return failure(st) end
  return QUERY_STATUS[tonumber(status[0])]
end
function Query:best()
  local so = ffi.new("kpmp_solution*[1]")
  local st = C.kpmp_query_best(self.handle, so)
  if st ~= 0 then return failure(st) end
  return solution_table(ffi.gc(so[0], C.kpmp_solution_destroy), self.scene)
end
--- Asks the query to stop: the following advances wind it down (kpmp_query_cancel).
function Query:cancel()
  local st = C.kpmp_query_cancel(self.handle)
  if st ~= 0 then return failure(st) end
  return true
end
local QUERY_END = {[0] = nil, "solved", "time", "work", "states", "cancelled"}
--- {propagations, last_advance_propagations, end}: the work so far, the last advance's, and why the
--- search ended (nil while it runs; "solved", "time", "work", "states", "cancelled").
function Query:progress()
  local info = ffi.new("kpmp_query_info")
  info.struct_size = ffi.sizeof(info)
  local st = C.kpmp_query_progress(self.handle, info)
  if st ~= 0 then return failure(st) end
  return {propagations = tonumber(info.propagations),
          last_advance_propagations = tonumber(info.last_advance_propagations), ["end"] = QUERY_END[tonumber(info["end"])]}
end
--- The result (kpmp_query_finish): with no budget the query is run to its end; with `milliseconds`
--- it is advanced for at most that long (0: a look only) and `false` is returned while it still
--- runs, so a frame is never held past its budget (kpmp_query_finish_within).
function Query:finish(milliseconds)
  local so = ffi.new("kpmp_solution*[1]")
  local st
  if milliseconds == nil then
    st = C.kpmp_query_finish(self.handle, so)
  else
    if type(milliseconds) ~= "number" or not (milliseconds >= 0) then
      return nil, "finish: milliseconds must be 0 (a look only) or more"
    end
    local status = ffi.new("kpmp_query_status[1]")
    st = C.kpmp_query_finish_within(self.handle, milliseconds, status, so)
    if st == 0 and so[0] == nil then return false end
  end
  if st ~= 0 then return failure(st) end
  return solution_table(ffi.gc(so[0], C.kpmp_solution_destroy), self.scene)
end

--- The rest of a result's plan from step `index`, re-simulated from `measured` (a State):
--- {reaches_goal, valid, first_invalid, departs_at, start_deviation, max_deviation, goal_distance, steps}.
local Executor = {}
Executor.__index = Executor
local EXECUTOR_PHASE = {[0] = "planning", [1] = "executing", [2] = "waiting", [3] = "reached", [4] = "failed",
                        [5] = "backing-off"}
local EXECUTOR_WHOLE = {budget_propagations = true, check_every = true, max_replans = true, max_rest_steps = true}

--- The kernel's closed loop (kpmp_executor) with M.plan's options, from `state` (nil: the start) to `goal` (nil:
--- the scene's); `settings` are kpmp_executor_def's fields (budget_ms, budget_propagations, check_every, max_replans,
--- tolerance, aim, rest_speed, max_rest_steps, open_loop, track_frequency). Call executor:step(measured) once per Box2D step.
function M.executor(scene, options, settings, state, goal)
  local planner, err = make_planner(scene, options or {})
  if not planner then return nil, err end
  local def = ffi.new("kpmp_executor_def")
  C.kpmp_executor_def_init(def)
  for key, value in pairs(settings or {}) do
    if key == "struct_size" or not pcall(function() return def[key] end) then
      return nil, "KPMP_E_INVALID_ARGUMENT: executor: no setting " .. tostring(key)
    end
    if EXECUTOR_WHOLE[key] then
      local bad = not_whole(key, value)
      if bad then return nil, bad end
    end
    if key == "open_loop" then value = value and 1 or 0 end
    def[key] = value
  end
  local out = ffi.new("kpmp_executor*[1]")
  local st = C.kpmp_executor_create(out, planner, state and state.handle or nil, goal_struct(goal), def)
  if st ~= 0 then return failure(st) end
  return setmetatable({handle = ffi.gc(out[0], C.kpmp_executor_destroy), scene = scene,
                       command = ffi.new("kpmp_command")}, Executor)
end

--- One Box2D step from the measured state: {phase, force = {x, y}, torques = {...}, plan_step, replans,
--- plain_fallbacks, back_offs}; apply force and torques for this step (while "planning" and "waiting" they are
--- none; "backing-off" gives a way out of a start no mode accepts, or none while it is sought).
function Executor:step(measured)
  local c = self.command
  c.struct_size = ffi.sizeof(c)
  local st = C.kpmp_executor_step(self.handle, measured.handle, c)
  if st ~= 0 then return failure(st) end
  local torques = {}
  for k = 0, tonumber(c.torque_count) - 1 do torques[k + 1] = c.torques[k] end
  return {phase = EXECUTOR_PHASE[tonumber(c.phase)], force = {c.force_x, c.force_y}, torques = torques,
          plan_step = tonumber(c.plan_step), replans = tonumber(c.replans),
          plain_fallbacks = tonumber(c.plain_fallbacks), back_offs = tonumber(c.back_offs)}
end

--- The plan being executed, as M.plan gives a result.
function Executor:plan()
  local so = ffi.new("kpmp_solution*[1]")
  local st = C.kpmp_executor_plan(self.handle, so)
  if st ~= 0 then return failure(st) end
  return solution_table(ffi.gc(so[0], C.kpmp_solution_destroy), self.scene)
end

--- Why the last plan could not begin, or its check failed ("" if none did).
function Executor:problem()
  return ffi.string(C.kpmp_executor_problem(self.handle))
end

function M.check_from(result, index, measured, tolerance)
  local bad = not_whole("index", index)
  if bad then return nil, bad end
  local c = ffi.new("kpmp_execution_check")
  c.struct_size = ffi.sizeof(c)
  local st = C.kpmp_solution_check_from(result.handle, index, measured.handle, tolerance or 0, c)
  if st ~= 0 then return failure(st) end
  return {reaches_goal = c.reaches_goal ~= 0, valid = c.valid ~= 0, first_invalid = tonumber(c.first_invalid),
          departs_at = tonumber(c.departs_at), start_deviation = c.start_deviation, max_deviation = c.max_deviation,
          goal_distance = c.goal_distance, steps = tonumber(c.steps)}
end

--- A result's plan played in `samples` worlds drawn from its scene's uncertainty (or `uncertainty`, JSON
--- text laid on it): {samples, succeeded, reached_goal, broke_rule, unsettled, success_share, success_low,
--- success_high, nominal_succeeds, uncertain, goal_distance_median, goal_distance_max, place_error_max, seconds}.
function M.robustness(result, samples, seed, uncertainty)
  local bad = not_whole("samples", samples) or not_whole("seed", seed)
  if bad then return nil, bad end
  local r = ffi.new("kpmp_robustness")
  r.struct_size = ffi.sizeof(r)
  local st = C.kpmp_solution_robustness(result.handle, uncertainty, samples or 100, seed or 1, r)
  if st ~= 0 then return failure(st) end
  return {samples = tonumber(r.samples), succeeded = tonumber(r.succeeded), reached_goal = tonumber(r.reached_goal),
          broke_rule = tonumber(r.broke_rule), unsettled = tonumber(r.unsettled), success_share = r.success_share,
          success_low = r.success_low, success_high = r.success_high, nominal_succeeds = r.nominal_succeeds ~= 0,
          uncertain = r.uncertain ~= 0, goal_distance_median = r.goal_distance_median,
          goal_distance_max = r.goal_distance_max, place_error_max = r.place_error_max, seconds = r.seconds}
end

--- Asks a planner's running solve to stop (a progress callback may call it; any thread may).
function M.cancel(planner) C.kpmp_planner_cancel(planner) end

--- MAJOR*1000000 + MINOR*1000 + PATCH.
function M.version_number() return C.kpmp_version_number() end

return M
