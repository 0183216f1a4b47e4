/*
 * kpmp: knowledge-oriented physics-based motion planning (kappa-PMP).
 *
 * The whole public interface of libkpmp, in C11 (also valid C++).
 *
 * Rules that hold for every function here:
 *  - Every function returns a kpmp_status (0 is success, negative is an error),
 *    except destroy functions, getters of plain values, and version queries.
 *    After an error, kpmp_last_error() gives a message for the calling thread
 *    that names what was wrong (for scene files: the JSON path of the field).
 *    Status numbers are never reused or renumbered.
 *  - Nothing aborts and no C++ exception crosses this boundary.
 *  - Handles are opaque. What a function returns through an `out` pointer to a
 *    handle is owned by the caller and released with the matching _destroy.
 *    _destroy(NULL) is a no-op. Strings returned by getters live as long as
 *    the handle they came from; strings returned through `char **out` are
 *    owned by the caller and released with kpmp_string_free().
 *  - Definition and result structs carry their own size in `struct_size`:
 *    fill a definition with its _default() function, then change fields, so
 *    that a program compiled against an older header keeps working. Fields
 *    are only ever added at the end ("since" marks when); a struct_size of
 *    any earlier layout is accepted, and only the fields it covers are read
 *    or written (a definition's later fields take their defaults).
 *  - Threads: a kpmp_scene is immutable once loaded and may be shared by any
 *    number of threads and planners. A kpmp_planner is used by one thread at
 *    a time, except kpmp_planner_cancel(), which any thread may call at any
 *    time. A kpmp_solution is immutable and may be read by any thread.
 *    Planners on different threads run concurrently. A kpmp_state and a
 *    kpmp_query are used by one thread at a time.
 */
#ifndef KPMP_KPMP_H
#define KPMP_KPMP_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(KPMP_BUILDING_LIBRARY)
#    define KPMP_API __declspec(dllexport)
#  else
#    define KPMP_API __declspec(dllimport)
#  endif
#else
#  define KPMP_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define KPMP_VERSION_MAJOR 0
#define KPMP_VERSION_MINOR 6
#define KPMP_VERSION_PATCH 0
/** MAJOR*1000000 + MINOR*1000 + PATCH, as kpmp_version_number() returns. */
#define KPMP_VERSION_NUMBER \
    (KPMP_VERSION_MAJOR * 1000000 + KPMP_VERSION_MINOR * 1000 + KPMP_VERSION_PATCH)
/** Changes only when an existing function changes signature or meaning. */
#define KPMP_ABI_VERSION 1

typedef enum kpmp_status {
    KPMP_OK = 0,
    KPMP_E_INVALID_ARGUMENT = -1, /**< NULL pointer, unknown name or out-of-range setting */
    KPMP_E_STRUCT_SIZE = -2,      /**< struct_size does not match any known layout */
    KPMP_E_IO = -3,               /**< a file could not be opened or read */
    KPMP_E_PARSE = -4,            /**< the text is not well-formed JSON or Turtle */
    KPMP_E_SCENE = -5,            /**< a scene field is missing, of the wrong type or out of range */
    KPMP_E_ONTOLOGY = -6,         /**< the ontology lacks or contradicts a value */
    KPMP_E_INDEX = -7,            /**< an index is past the end */
    KPMP_E_PLANNER = -8,          /**< the planner could not be set up or failed while solving */
    KPMP_E_NO_MEMORY = -9,        /**< an allocation failed */
    KPMP_E_INTERNAL = -10         /**< a bug in kpmp: please report it with the message */
} kpmp_status;

/** Planning modes. KAPPA: knowledge-oriented (state-dependent control range
 *  and knowledge-aware validity). The baselines have one fixed control range,
 *  and only contact with fixed objects is invalid: PLAIN as the paper has it,
 *  F + the heaviest pushable object's mu*m*g; PLAIN_NARROW the narrowest
 *  range that still pushes that object, (1 + planner.narrow_margin) * mu*m*g
 *  (docs/metrics.md, "Baselines"). KAPPA_FIRST is a search, not a set of rules: a
 *  kappa search and a plain one race on the query's threads (docs/metrics.md, "kappa-first"). */
typedef enum kpmp_mode {
    KPMP_MODE_SCENE_DEFAULT = 0, /**< what the scene's "planner.mode" says */
    KPMP_MODE_KAPPA = 1,
    KPMP_MODE_PLAIN = 2,
    KPMP_MODE_PLAIN_NARROW = 3,  /**< since 0.3 */
    KPMP_MODE_KAPPA_FIRST = 4    /**< since 0.6: a kappa search (`seed`) and a plain one (the same
                                      seed) side by side, each on a thread of its own; the first exact
                                      path wins and the other search stops. kpmp_solution_mode() says
                                      whose path it is (KAPPA or PLAIN): planning the seed alone in that
                                      mode gives the same path. A start kappa's rules refuse is planned
                                      by the plain search alone. Not for queries in slices. */
} kpmp_mode;

/** What shortcutting lowers (kpmp_planner_def.shortcut_cost). Since 0.3. */
typedef enum kpmp_shortcut_cost {
    KPMP_SHORTCUT_DURATION = 0, /**< the path's duration; an edit may not raise its power P (default) */
    KPMP_SHORTCUT_POWER = 1,    /**< its power P; an edit may not lengthen it */
    KPMP_SHORTCUT_BALANCED = 2  /**< the larger of duration and P, each as a share of the planned path's;
                                     an edit may trade one for the other (since 0.3) */
} kpmp_shortcut_cost;

/** Where the reasoning process placed the robot at the start of a step. */
typedef enum kpmp_location {
    KPMP_LOCATION_MOVE = 0,        /**< C_move: free space, range F */
    KPMP_LOCATION_INTERACTION = 1, /**< C_int: inside an active mRegion (closing on it, reasoning.approach_only), not touching: alpha*F */
    KPMP_LOCATION_CONTACT = 2,     /**< touching a manipulatable object: F + mu*m*g */
    KPMP_LOCATION_PLAIN = 3        /**< plain mode: no reasoning, the fixed range */
} kpmp_location;

/** Object classes of the manipulation knowledge. */
typedef enum kpmp_object_class {
    KPMP_OBJECT_FIXED = 0,       /**< declared fixed: no contact allowed */
    KPMP_OBJECT_FREE = 1,        /**< free-mObject: mRegions all around */
    KPMP_OBJECT_CONSTRAINED = 2, /**< co-mObject: mRegions at the ends of its permitted axis */
    KPMP_OBJECT_TOO_HEAVY = 3    /**< declared manipulatable, reclassified fixed (mu*m*g > robot's largest force) */
} kpmp_object_class;

typedef struct kpmp_scene kpmp_scene;
typedef struct kpmp_planner kpmp_planner;
typedef struct kpmp_solution kpmp_solution;

typedef struct kpmp_pose {
    double x, y, theta; /**< metres, metres, radians in [-pi, pi] */
} kpmp_pose;

/** A body's velocity. Since 0.4. */
typedef struct kpmp_twist {
    double vx, vy; /**< m/s */
    double w;      /**< rad/s */
} kpmp_twist;

typedef struct kpmp_state kpmp_state;
typedef struct kpmp_query kpmp_query;

/* ---- version and errors ------------------------------------------------ */

/** Runtime version: compare with KPMP_VERSION_NUMBER to detect a mismatch. */
KPMP_API int kpmp_version_number(void);
KPMP_API const char *kpmp_version_string(void);
KPMP_API int kpmp_abi_version(void);
/** The message of the last error on this thread ("" if none). Valid until
 *  the next kpmp call on the same thread. */
KPMP_API const char *kpmp_last_error(void);
/** A constant name such as "KPMP_E_SCENE" for a status. */
KPMP_API const char *kpmp_status_name(int status);
/** The names every kpmp document uses for the enums below ("free",
 *  "contact", "kappa", ...); "unknown" for a value that is none of them.
 *  Since 0.2. */
KPMP_API const char *kpmp_object_class_name(int object_class);
KPMP_API const char *kpmp_location_name(int location);
KPMP_API const char *kpmp_mode_name(int mode);
/** The mode a name gives ("kappa", "plain", "plain-narrow", "scene"):
 *  KPMP_E_INVALID_ARGUMENT, listing the names, for any other. Since 0.3. */
KPMP_API kpmp_status kpmp_mode_from_name(const char *name, kpmp_mode *out);
/** "duration", "power" or "balanced" ("unknown" for another value). Since 0.3. */
KPMP_API const char *kpmp_shortcut_cost_name(int cost);
/** Releases a string returned through a `char **out` parameter. NULL is a no-op. */
KPMP_API void kpmp_string_free(char *text);

/* ---- scene --------------------------------------------------------------- */

/** Loads and validates a scene file (JSON, see docs/scene-format.md) and the
 *  ontology it names (resolved relative to the scene file). */
KPMP_API kpmp_status kpmp_scene_load_file(kpmp_scene **out, const char *path);
/** Same from memory. `base_dir` resolves a relative ontology path (NULL: the
 *  current directory). `json` need not be NUL-terminated. */
KPMP_API kpmp_status kpmp_scene_load_string(kpmp_scene **out, const char *json, size_t length,
                                            const char *base_dir);
KPMP_API void kpmp_scene_destroy(kpmp_scene *scene);

KPMP_API const char *kpmp_scene_name(const kpmp_scene *scene);
/** Number of movable (manipulatable) objects in the scene file. Every object index the API hands
 *  out or takes is the scene file's (its order of "movable"), for a derived scene and its
 *  solutions too: an object a state took out of the world keeps its index, marked absent. */
KPMP_API size_t kpmp_scene_object_count(const kpmp_scene *scene);

typedef struct kpmp_object_info {
    size_t struct_size;          /**< set to sizeof(kpmp_object_info) before the call */
    const char *name;            /**< lives as long as the scene */
    kpmp_object_class object_class; /**< as inferred by the manipulation knowledge */
    double mass;                 /**< kg */
    double ground_friction;      /**< mu against the floor */
    double push_force;           /**< mu*m*g, N */
    size_t region_count;         /**< mRegions the knowledge gives it */
    kpmp_pose start;             /**< initial pose (an absent object's: the scene file's) */
    /* since 0.6 */
    int present;                 /**< in the scene's world; 0: a derived scene's state took it out */
} kpmp_object_info;

KPMP_API kpmp_status kpmp_scene_object(const kpmp_scene *scene, size_t index, kpmp_object_info *out);

/** The manipulation knowledge K_M as a JSON document (classification,
 *  mRegions, object and robot properties). Free with kpmp_string_free(). */
KPMP_API kpmp_status kpmp_scene_knowledge_json(const kpmp_scene *scene, char **out);
/** The scene's geometry as JSON: the workspace, every body's outline in its
 *  own frame and start pose (the robot's bodies too), the goal. */
KPMP_API kpmp_status kpmp_scene_geometry_json(const kpmp_scene *scene, char **out);
/** Checks a plan independently: the controls of a planning result (`result`, `length`
 *  bytes of the JSON kpmp_solution_json(..., with the path) writes, as `kpmp plan --json
 *  --trace` does) re-simulated from `scene`'s start in full worlds (every body, no culling;
 *  the scene may differ from the one the plan was made in: other masses, friction, start
 *  poses), every state judged by the validity rules. Writes a JSON report to `*out`
 *  (free with kpmp_string_free()): per step whether the state is valid (and why not) and
 *  how far it departs from the result's path, the largest deviation, where it first
 *  departs by more than 1e-4 m, and whether the goal is reached (docs/metrics.md).
 *  KPMP_E_PARSE for text that is not JSON, KPMP_E_INVALID_ARGUMENT naming the result's bad
 *  field (controls of another robot, a missing mode). */
KPMP_API kpmp_status kpmp_replay_json(const kpmp_scene *scene, const char *result, size_t length, char **out);

/* ---- world state and goals at run time (since 0.4) ------------------------ */

/* A kpmp_state is a moment of a scene's world as a value: the robot's pose and
 * velocity (a disc's or a car chassis's; an arm's follows from its joints), its
 * joints (an arm's link angles, a car's steering angle) and their rates, and
 * every object's pose and velocity and whether it is in the world. Objects are
 * indexed as in the scene file the scene was loaded from, whether or not they
 * are in the world. Setters check numbers only; kpmp_scene_derive (and
 * kpmp_state_validate) check the whole state as a scene file's start is checked
 * (overlaps, the workspace, speeds, joint limits), with the same messages. */

/** The start of `scene` as a state to edit. */
KPMP_API kpmp_status kpmp_state_from_scene(const kpmp_scene *scene, kpmp_state **out);
/** State `state_index` (0 .. step count) of a solution's path: where a plan had the world. */
KPMP_API kpmp_status kpmp_state_from_solution(const kpmp_solution *solution, size_t state_index, kpmp_state **out);
KPMP_API kpmp_status kpmp_state_copy(const kpmp_state *state, kpmp_state **out);
KPMP_API void kpmp_state_destroy(kpmp_state *state);
/** The objects of the state's scene file (in the world or not). */
KPMP_API size_t kpmp_state_object_count(const kpmp_state *state);
/** Joints the robot has: 0 for a disc, 1 for a car (its steering), the links of an arm. */
KPMP_API size_t kpmp_state_joint_count(const kpmp_state *state);
/** The robot's tool pose and velocity (either pointer may be NULL). */
KPMP_API kpmp_status kpmp_state_robot(const kpmp_state *state, kpmp_pose *pose, kpmp_twist *velocity);
/** Moves a disc or a car (`velocity` NULL: at rest; a disc keeps heading 0 and w 0).
 *  KPMP_E_INVALID_ARGUMENT for an arm: its base is fixed, set its joints. */
KPMP_API kpmp_status kpmp_state_set_robot(kpmp_state *state, const kpmp_pose *pose, const kpmp_twist *velocity);
/** Writes at most `capacity` joint angles and rates (either array may be NULL) and the
 *  number of joints to `*count`. */
KPMP_API kpmp_status kpmp_state_joints(const kpmp_state *state, double *angles, double *rates, size_t capacity,
                                       size_t *count);
/** Sets all `count` joints (kpmp_state_joint_count); `rates` NULL: at rest. */
KPMP_API kpmp_status kpmp_state_set_joints(kpmp_state *state, const double *angles, const double *rates, size_t count);
/** Object `index`'s pose, velocity and whether it is in the world (any pointer may be NULL). */
KPMP_API kpmp_status kpmp_state_object(const kpmp_state *state, size_t index, kpmp_pose *pose, kpmp_twist *velocity,
                                       int *present);
/** Places object `index` (`velocity` NULL: at rest); it is put in the world if it was not. */
KPMP_API kpmp_status kpmp_state_set_object(kpmp_state *state, size_t index, const kpmp_pose *pose,
                                           const kpmp_twist *velocity);
/** Takes object `index` out of the world (`present` 0) or puts it back where it was. */
KPMP_API kpmp_status kpmp_state_set_present(kpmp_state *state, size_t index, int present);

/** A goal for the robot's tool, as a scene file's "goal" states it. */
typedef struct kpmp_goal {
    size_t struct_size;       /**< set by kpmp_scene_goal, or to sizeof(kpmp_goal) */
    double x, y;              /**< the tool's goal position, m: in the world, or in `object`'s frame */
    double tolerance;         /**< m, at least 0.001 */
    int has_heading;          /**< non-zero: the tool's heading must be within heading_tolerance of heading */
    double heading;           /**< rad in [-pi, pi] */
    double heading_tolerance; /**< rad */
    const char *object;       /**< NULL: a goal in the world; else the object the goal is attached to */
} kpmp_goal;

/** The tool's goal of `scene` (`out->struct_size` set first); `object` lives as long as the scene.
 *  KPMP_E_INVALID_ARGUMENT for a scene whose goal is for objects alone (goal.place: see
 *  kpmp_scene_place). */
KPMP_API kpmp_status kpmp_scene_goal(const kpmp_scene *scene, kpmp_goal *out);
/** A new scene: the scene `state` belongs to with `state` as its start and `goal` as its goal
 *  (NULL: the goal of the scene the state was taken from), checked, settled at rest when nothing
 *  moves, and its manipulation knowledge inferred for that state, without reading any file
 *  (docs/live-world.md). Its world holds the objects the state has in it; each keeps the scene file's
 *  index (kpmp_scene_object says which are absent). KPMP_E_SCENE naming
 *  the scene file's field for a state or goal a scene file could not have. */
KPMP_API kpmp_status kpmp_scene_derive(kpmp_scene **out, const kpmp_state *state, const kpmp_goal *goal);
/** An object to put in its place, as a scene file's "goal.place" entry states it: met when the
 *  object's centre rests (below 0.05 m/s) within `tolerance` of (x, y), and within
 *  heading_tolerance of `heading` when has_heading (docs/scene-format.md, "Objects to place"). */
typedef struct kpmp_place {
    size_t struct_size;       /**< set by kpmp_scene_place, or to sizeof(kpmp_place) */
    const char *object;       /**< the object's name */
    double x, y;              /**< where its centre must come to rest, m */
    double tolerance;         /**< m, above 0 */
    int has_heading;          /**< non-zero: its heading must be within heading_tolerance of heading */
    double heading;           /**< rad in [-pi, pi] */
    double heading_tolerance; /**< rad */
} kpmp_place;

/** How many objects `scene`'s goal places (0: a goal for the tool alone). */
KPMP_API size_t kpmp_scene_place_count(const kpmp_scene *scene);
/** Object goal `index` of `scene` (`out->struct_size` set first); `object` lives as long as the scene. */
KPMP_API kpmp_status kpmp_scene_place(const kpmp_scene *scene, size_t index, kpmp_place *out);
/** kpmp_scene_derive with objects to place: the goal holds when each of the `count` places does
 *  and, when `goal` is not NULL, the tool is at `goal` too. `goal` NULL and `count` 0: the goal of
 *  the scene the state was taken from. Checked as a scene file's goal.place is (the object is in the
 *  world, movable and not too heavy, listed once; the place in the workspace and clear of fixed
 *  bodies), KPMP_E_SCENE naming the field ("goal.place[1].tolerance"). */
KPMP_API kpmp_status kpmp_scene_derive_places(kpmp_scene **out, const kpmp_state *state, const kpmp_goal *goal,
                                              const kpmp_place *places, size_t count);

/** Checks `state` (with `goal`, NULL as for kpmp_scene_derive) as kpmp_scene_derive does, and then
 *  as a planner checks its start: KPMP_E_SCENE naming robot.start when the start breaks the rules
 *  of every mode (a fixed object touched, a limit exceeded), or kappa's alone ("... invalid in
 *  kappa mode: the robot touches 'box' outside its active mRegions (plain and plain-narrow modes
 *  accept it)"), as the first kpmp_query_advance of a query in that mode would. */
KPMP_API kpmp_status kpmp_state_validate(const kpmp_state *state, const kpmp_goal *goal);
/** The scene file `scene` is (for a derived scene: its file with the derived start and goal, the
 *  ontology path absolute). Loading it gives the same scene and the same plans. */
KPMP_API kpmp_status kpmp_scene_json(const kpmp_scene *scene, char **out);

/* ---- planner ------------------------------------------------------------- */

/** Called from the solving thread about every `progress_interval_s` with the
 *  time spent, the propagation steps simulated and the states alive in the
 *  planner's tree; while an exact path is shortcut (after the search), with
 *  the time and steps of search and shortcutting together and the final tree's
 *  size. Return non-zero to stop the solve (it returns what it has: stopped
 *  while shortcutting, the path as shortened so far). kpmp_planner_cancel()
 *  stops shortcutting the same way. */
typedef int (*kpmp_progress_fn)(void *user, double elapsed_s, size_t propagations, size_t tree_states);

typedef struct kpmp_planner_def {
    size_t struct_size;        /**< sizeof(kpmp_planner_def), set by kpmp_planner_def_default / _init */
    const char *planner;       /**< "kpiece", "rrt", "sycloprrt", "syclopest", "est", "pdst", "sst"; NULL: scene default */
    kpmp_mode mode;            /**< KPMP_MODE_SCENE_DEFAULT: the scene's */
    uint32_t seed;             /**< 0: the scene's seed */
    double time_limit_s;       /**< <= 0: the scene's */
    int min_control_steps;     /**< <= 0: the scene's */
    int max_control_steps;     /**< <= 0: the scene's */
    double goal_bias;          /**< < 0: the scene's (or the planner's own default) */
    kpmp_progress_fn progress; /**< optional */
    void *progress_user;
    double progress_interval_s; /**< <= 0: 0.5 s */
    size_t max_tree_states;    /**< stop when this many states are alive (bounds memory; in robust planning
                                    every drawn world's state kept counts too); 0: no limit */
    /* The planner parameters below are the 0.1 fields, kept for programs
     * built against 0.1; kpmp_planner_set_param() sets these and every other. */
    int grid_cells;            /**< SyCLoP: cells per side of the workspace grid; <= 0: the scene's (default 12) */
    double selection_radius;   /**< SST: selection radius; < 0: the scene's (default OMPL's, 0.2) */
    double pruning_radius;     /**< SST: pruning radius; < 0: the scene's (default OMPL's, 0.1) */
    /* since 0.2 */
    size_t max_propagations;   /**< work budget: stop after this many propagation steps; 0: no limit.
                                    A solve ended by it gives the same result on any machine. */
    long long shortcut_budget; /**< shortcutting of an exact path by re-simulation (kpmp_metrics tells the
                                    figures before and after): at most this many re-simulated propagation
                                    steps; 0: as many as the search propagated, and at least twice what re-simulating
                                    the rest of the path from each of its controls costs; < 0: off */
    unsigned threads;          /**< searches racing on the query, each on a thread of its own with a
                                    derived seed; the first exact solution wins and the others stop.
                                    kpmp_solution_seed() tells the winning seed: planning it alone
                                    gives the same path. 0 or 1: one search, with `seed`. */
    /* since 0.3 */
    unsigned reserved_0_2_padding;    /**< never read: the 0.2 layout's tail padding, which programs
                                           built against 0.2 may leave unset */
    kpmp_shortcut_cost shortcut_cost; /**< what shortcutting lowers; KPMP_SHORTCUT_DURATION by default */
} kpmp_planner_def;

/** Fills `def` with defaults ("use the scene's") for the layout of
 *  `struct_size` bytes, which must be the size of a released layout of
 *  kpmp_planner_def; nothing past it is written. */
KPMP_API kpmp_status kpmp_planner_def_init(kpmp_planner_def *def, size_t struct_size);
/** The 0.1 entry point, kept for programs built against 0.1: it fills the 0.1
 *  layout only. Source code gets the macro below, which fills this header's. */
KPMP_API void kpmp_planner_def_default(kpmp_planner_def *def);
#define kpmp_planner_def_default(def) ((void)kpmp_planner_def_init((def), sizeof *(def)))
/** Creates a planner for `scene`, which must outlive it. */
KPMP_API kpmp_status kpmp_planner_create(kpmp_planner **out, const kpmp_scene *scene,
                                         const kpmp_planner_def *def);
/** Sets a parameter of the planner's algorithm by key (see kpmp_planners_json
 *  for every planner's keys, types, ranges and defaults; docs/planners.md
 *  lists them too). KPMP_E_INVALID_ARGUMENT, naming the key, when the planner
 *  has no such parameter or the value is out of range. Takes effect at the
 *  next solve. Since 0.2. */
KPMP_API kpmp_status kpmp_planner_set_param(kpmp_planner *planner, const char *key, double value);
/** Every planner and its parameters as JSON: {"planners": [{"name", "doc",
 *  "parameters": [{"key", "type", "min", "max", "default", "doc"}]}]}; a null
 *  default is the planner's own. Free with kpmp_string_free(). Since 0.2. */
KPMP_API kpmp_status kpmp_planners_json(char **out);
/** Plans until solved, the time limit, cancellation or a progress stop. The
 *  solution is returned whether or not the goal was reached (see
 *  kpmp_solution_metrics: solved, exact). Each call starts a fresh search
 *  with the planner's seed, so repeated calls give the same result. */
KPMP_API kpmp_status kpmp_planner_solve(kpmp_planner *planner, kpmp_solution **out);
/** Asks a running solve to stop soon; safe from any thread. The request is
 *  cleared when the next solve starts. */
KPMP_API void kpmp_planner_cancel(kpmp_planner *planner);
KPMP_API void kpmp_planner_destroy(kpmp_planner *planner);

/* ---- queries in slices (since 0.4) ---------------------------------------- */

/** Where a query stands after kpmp_query_advance. */
typedef enum kpmp_query_status {
    KPMP_QUERY_RUNNING = 0, /**< more to do: advance again */
    KPMP_QUERY_SOLVED = 1,  /**< over, a path reaches the goal: kpmp_query_finish gives it */
    KPMP_QUERY_FAILED = 2   /**< over without reaching the goal (time limit, work budget, state limit,
                                 cancellation): kpmp_query_finish gives the approximate result */
} kpmp_query_status;

/** Begins a query with `planner`'s settings (copied: the planner may be changed or destroyed
 *  after), from `state` (NULL: the planner's scene's start) to `goal` (NULL: the goal of the
 *  scene the state was taken from, or the planner's scene's). No work is done until advanced.
 *  One search: a planner with `threads` > 1 is refused. A state of another scene (another load,
 *  even of the same file) is refused, KPMP_E_INVALID_ARGUMENT naming `state`. */
KPMP_API kpmp_status kpmp_query_begin(kpmp_query **out, const kpmp_planner *planner, const kpmp_state *state,
                                      const kpmp_goal *goal);
/** Works on the query until `propagations` more propagation steps are simulated (the search's,
 *  then shortcutting's) or `milliseconds` have passed, whichever comes first (0: no bound of that
 *  kind, as is an infinite time or one of 1e12 ms or more; at least one must be given). With a time budget the call returns within it, whatever
 *  the work: a part kpmp's worker cannot pause in (reading or freeing a large tree) goes on in
 *  the background and the worker pauses at its next checkpoint; with a work budget alone it
 *  returns once the worker has paused, within one expansion. The work is a solve's, paused:
 *  advancing by any slices gives the same path as one kpmp_planner_solve with the same seed and
 *  total budget. The progress callback, if any, is called from kpmp's worker thread. The time
 *  limit counts working time only. */
KPMP_API kpmp_status kpmp_query_advance(kpmp_query *query, size_t propagations, double milliseconds,
                                        kpmp_query_status *status);
/** The best path so far as a solution, without waiting: while searching, the newest path kpmp's
 *  worker built (the tree's path that ends nearest the goal, approximate, not shortcut), at a
 *  pause after an earlier call asked for it; this call asks for a newer one. KPMP_E_INVALID_ARGUMENT
 *  when none is built yet (ask again after the next advance). Once over, the result. */
KPMP_API kpmp_status kpmp_query_best(kpmp_query *query, kpmp_solution **out);
/** Advances the query to its end and returns its result, as kpmp_planner_solve does: once
 *  kpmp_query_advance has reported the end it returns at once; on a running query it runs the
 *  rest of the solve (not for a frame: kpmp_query_finish_within takes a budget). */
KPMP_API kpmp_status kpmp_query_finish(kpmp_query *query, kpmp_solution **out);
/** kpmp_query_finish within a time budget (since 0.6): a running query is advanced for at most
 *  `milliseconds` (0: not at all, a look only); if it is then over, *status is KPMP_QUERY_SOLVED
 *  or KPMP_QUERY_FAILED and *out its result, as kpmp_query_finish gives it; if not, *status is
 *  KPMP_QUERY_RUNNING and *out NULL, and the call has returned within the budget (kpmp's worker
 *  pauses at its next checkpoint, as after kpmp_query_advance): call again next frame, or
 *  kpmp_query_cancel first to have the best path so far as an approximate result. */
KPMP_API kpmp_status kpmp_query_finish_within(kpmp_query *query, double milliseconds, kpmp_query_status *status,
                                              kpmp_solution **out);
/** Stops a query's work and releases it, returning at once: a running search is cancelled, and
 *  it unwinds and frees its tree on kpmp's release thread (the program's exit waits for that). */
KPMP_API void kpmp_query_destroy(kpmp_query *query);

/** Why a query's search ended (since 0.6). */
typedef enum kpmp_query_end {
    KPMP_QUERY_END_NONE = 0,      /**< not over: advance again */
    KPMP_QUERY_END_SOLVED = 1,    /**< a path reaches the goal */
    KPMP_QUERY_END_TIME = 2,      /**< the planner's time limit (working time) */
    KPMP_QUERY_END_WORK = 3,      /**< the work budget (max_propagations) */
    KPMP_QUERY_END_STATES = 4,    /**< the tree-state limit (max_tree_states) */
    KPMP_QUERY_END_CANCELLED = 5  /**< kpmp_query_cancel, or the progress callback */
} kpmp_query_end;

/** A query's work so far (since 0.6). */
typedef struct kpmp_query_info {
    size_t struct_size;                /**< set to sizeof(kpmp_query_info) before the call */
    size_t propagations;               /**< propagation steps simulated so far: the search's, then those that judge
                                            and shortcut its path (more than kpmp_metrics.propagations) */
    size_t last_advance_propagations;  /**< of those, the ones the last kpmp_query_advance simulated */
    kpmp_query_end end;                /**< why the search ended, once it has (kpmp_query_advance said so) */
} kpmp_query_info;

/** Asks the query to stop (from the thread that advances it, between advances); returns at
 *  once. The search stops at the next advance; what is left is judging the path it has (a
 *  replay, in slices as well, no shortcutting), after which kpmp_query_advance reports
 *  KPMP_QUERY_FAILED (KPMP_QUERY_SOLVED if it had solved) and kpmp_query_finish gives the best
 *  path the search had, as an approximate result; kpmp_query_progress says
 *  KPMP_QUERY_END_CANCELLED. */
KPMP_API kpmp_status kpmp_query_cancel(kpmp_query *query);
/** The query's work so far and, once over, why it ended. */
KPMP_API kpmp_status kpmp_query_progress(const kpmp_query *query, kpmp_query_info *out);

/* ---- solution ------------------------------------------------------------ */

typedef struct kpmp_metrics {
    size_t struct_size;        /**< set to sizeof(kpmp_metrics) before the call */
    int solved;                /**< the path reaches the goal region (since 0.2; 0.1: any path was returned) */
    int exact;                 /**< the path ends inside the goal region (the same as solved) */
    double goal_distance;      /**< how far the path's end is from the goal, m: the tool's distance to its goal
                                    (heading errors scaled by the tolerances); with objects to place, how far
                                    each lies beyond its tolerance and the tool beyond its own, summed (0 in) */
    double planning_time_s;
    double power;              /**< sum over steps of |f.d| / dt (|tau.omega| per motor), W (paper, eq. power) */
    double energy_j;           /**< sum over steps of |f.d| (|tau.omega| dt per motor), J */
    double path_duration_s;
    size_t path_steps;         /**< propagation steps along the path */
    int replay_ok;             /**< the controls re-simulated in fresh worlds reach the same states and the goal, and
                                    every propagation agrees with full physics (a world of every body) */
    double replay_max_error;   /**< largest deviation between planned and replayed states, and between each
                                    propagation and the same one in a world of every body */
    size_t tree_states;        /**< states in the planner's tree */
    size_t propagations;       /**< propagation steps simulated while planning */
    /* since 0.2 */
    size_t propagations_move;        /**< of them, steps that started in free space (C_move); 0 in plain mode */
    size_t propagations_interaction; /**< started inside an active mRegion, not touching (C_int; see reasoning.approach_only) */
    size_t propagations_contact;     /**< started touching an object */
    int approximate;           /**< a path was returned that ends short of the goal, goal_distance from it */
    double power_before;       /**< power of the path as the planner found it, before shortcutting, W */
    double path_duration_before_s; /**< its duration, s */
    size_t path_steps_before;  /**< its propagation steps */
    double shortcut_time_s;    /**< time spent shortcutting, s (0 when off) */
    size_t shortcut_edits;     /**< edits kept */
    /* since 0.3 (docs/metrics.md defines each) */
    double mean_power_w;       /**< energy_j / path_duration_s, W */
    double peak_step_power_w;  /**< the largest step power along the path, W */
    double object_travel_m;    /**< distance the objects' centres travel along the path, summed over the objects, m */
    double peak_object_speed_m_s; /**< largest linear speed of any object after any Box2D step of the path, m/s */
    double contact_time_s;     /**< time the robot touches an object along the path, s */
    /* since 0.3: the same figures of the path as the planner found it, before shortcutting
       (equal to the ones above when shortcutting is off or keeps no edit) */
    double energy_before_j;
    double mean_power_before_w;
    double peak_step_power_before_w;
    double object_travel_before_m;
    double peak_object_speed_before_m_s;
    double contact_time_before_s;
    /* since 0.5: objects to place (goal.place; all 0 without) */
    size_t objects_to_place;   /**< how many the goal places */
    size_t objects_placed;     /**< of them, at rest in their places at the path's end */
    double place_error_max_m;  /**< the largest distance of an object to place from its place at the end, m */
    /* since 0.6 */
    size_t tree_bytes;         /**< memory the tree's states held at the end of the search, bytes: each state's
                                    robot part and block pointers, and each objects' block once however many
                                    states share it (docs/metrics.md) */
} kpmp_metrics;

KPMP_API kpmp_status kpmp_solution_metrics(const kpmp_solution *solution, kpmp_metrics *out);
/** The planner name and mode used, lives as long as the solution. */
KPMP_API const char *kpmp_solution_planner(const kpmp_solution *solution);
KPMP_API kpmp_mode kpmp_solution_mode(const kpmp_solution *solution);
/** The seed whose search gave this solution: the planner's, or with `threads` > 1 the winning
 *  search's derived seed (a planner with that seed and one thread gives the same path). */
KPMP_API uint32_t kpmp_solution_seed(const kpmp_solution *solution);

/** How one object to place ends up at the end of a solution's path (since 0.5). */
typedef struct kpmp_place_outcome {
    size_t struct_size;   /**< set to sizeof(kpmp_place_outcome) before the call */
    size_t object;        /**< the object's index in the scene file (kpmp_scene_object) */
    double error_m;       /**< its centre's distance from its place */
    double heading_error; /**< |heading - wanted| in rad; NAN when any heading will do */
    double speed_m_s;
    int in_place;         /**< within its tolerances and at rest */
} kpmp_place_outcome;

/** How many objects the solution's goal places (kpmp_scene_place_count of its scene). */
KPMP_API size_t kpmp_solution_place_count(const kpmp_solution *solution);
/** Object goal `index`'s outcome at the path's end (the approximate path's, when not solved). */
KPMP_API kpmp_status kpmp_solution_place_outcome(const kpmp_solution *solution, size_t index,
                                                 kpmp_place_outcome *out);

/** Number of propagation steps; there is one more state than steps. */
KPMP_API size_t kpmp_solution_step_count(const kpmp_solution *solution);
KPMP_API kpmp_status kpmp_solution_robot_pose(const kpmp_solution *solution, size_t state_index,
                                              kpmp_pose *out);
/** Object `object_index` (the scene file's index) at state `state_index`; KPMP_E_INVALID_ARGUMENT
 *  naming it for an object the solution's state took out of the world. */
KPMP_API kpmp_status kpmp_solution_object_pose(const kpmp_solution *solution, size_t state_index,
                                               size_t object_index, kpmp_pose *out);

/** Bodies of the robot: 1 for a disc; 5 for a car (chassis, then front left,
 *  front right, rear left, rear right tyre); links + 1 for an arm (the links
 *  from the base out, then the end effector). kpmp_solution_robot_pose()
 *  gives the tool: the disc, the chassis, the end effector. */
KPMP_API size_t kpmp_solution_robot_body_count(const kpmp_solution *solution);
KPMP_API kpmp_status kpmp_solution_robot_body_pose(const kpmp_solution *solution, size_t state_index,
                                                   size_t body_index, kpmp_pose *out);

typedef struct kpmp_step_info {
    size_t struct_size;     /**< set to sizeof(kpmp_step_info) before the call */
    double force_x, force_y; /**< the tool's force during the step, N (a car's: its drive as a push along its heading) */
    double duration_s;      /**< kappa mode holds free-space steps longer (reasoning.free_space_hold) */
    double range_min, range_max; /**< control range in force for this step, N */
    kpmp_location location; /**< where the reasoning placed the robot */
    int contact_object;     /**< the scene file's index of the object the tool touches at the step's start (every mode), -1 if none */
    double power;           /**< this step's |f.d| / dt (|tau.omega| per motor), W */
} kpmp_step_info;

KPMP_API kpmp_status kpmp_solution_step(const kpmp_solution *solution, size_t step_index,
                                        kpmp_step_info *out);
/** The torques of a step (car: drive torque per tyre in body order, then the
 *  steering torque; arm: one per joint; disc: none). Writes at most
 *  `capacity` values to `out` and the number there are to `*count`. */
KPMP_API kpmp_status kpmp_solution_step_torques(const kpmp_solution *solution, size_t step_index, double *out,
                                                size_t capacity, size_t *count);
#define KPMP_JSON_PATH 1 /**< kpmp_solution_json: add the path, per step */
#define KPMP_JSON_TREE 2 /**< kpmp_solution_json: add the search tree projected on the workspace */
/** The whole solution as JSON: metrics, and what `include` (a bitwise or of
 *  KPMP_JSON_PATH and KPMP_JSON_TREE, or 0) asks for. */
KPMP_API kpmp_status kpmp_solution_json(const kpmp_solution *solution, int include, char **out);
KPMP_API void kpmp_solution_destroy(kpmp_solution *solution);

/* ---- executing a plan (since 0.4) ------------------------------------------ */

/** What the rest of a plan does from a measured state. */
typedef struct kpmp_execution_check {
    size_t struct_size;       /**< set to sizeof(kpmp_execution_check) before the call */
    int reaches_goal;         /**< the rest of the plan, re-simulated from the measured state, ends in the goal */
    int valid;                /**< every state on the way obeys the validity rules of the plan's mode */
    long long first_invalid;  /**< the first step (solution index) ending in an invalid state; -1: none */
    long long departs_at;     /**< the first step (solution index) after which the world is farther than
                                   `tolerance` from the plan's state; -1: it never departs */
    double start_deviation;   /**< how far the measured state is from the plan's at `step_index` */
    double max_deviation;     /**< the largest such distance along the rest of the plan */
    double goal_distance;     /**< the tool's distance to the goal at the end, m */
    size_t steps;             /**< steps re-simulated */
} kpmp_execution_check;

/** Re-simulates the plan's controls from step `step_index` (0 .. step count) on, from `measured`
 *  (a state of the plan's scene: the world as an executor measures it), in full worlds, and says
 *  whether they still reach the goal and where the world departs from the plan: the largest
 *  coordinate difference of any body (m, rad, m/s) above `tolerance` (<= 0: 0.01). */
KPMP_API kpmp_status kpmp_solution_check_from(const kpmp_solution *solution, size_t step_index,
                                              const kpmp_state *measured, double tolerance,
                                              kpmp_execution_check *out);

/* ---- a plan carried out closed loop (since 0.6) ----------------------------- */

/** Where a closed loop stands. */
typedef enum kpmp_executor_phase {
    KPMP_EXECUTOR_PLANNING = 0,  /**< a plan is being made (a query, within the budget per step); the robot idles */
    KPMP_EXECUTOR_EXECUTING = 1, /**< the command is the plan's: apply it for this step */
    KPMP_EXECUTOR_WAITING = 2,   /**< the robot idles until the world is at rest, then a plan is made again */
    KPMP_EXECUTOR_REACHED = 3,   /**< the measured world meets the goal */
    KPMP_EXECUTOR_FAILED = 4,    /**< the replans are spent, or (open loop) the plan ended short */
    KPMP_EXECUTOR_BACKING_OFF = 5 /**< the measured start is one no mode accepts (a robot body pressed into a
                                       fixed one, an arm past the workspace): a way out is sought, the robot idling
                                       (no force, no torques), then applied: apply the command; then waiting */
} kpmp_executor_phase;

/** How a closed loop runs (kpmp_executor_def_init gives the defaults). */
typedef struct kpmp_executor_def {
    size_t struct_size;          /**< sizeof(kpmp_executor_def) */
    double budget_ms;            /**< planning time per kpmp_executor_step, ms (default 4; 0: none) */
    size_t budget_propagations;  /**< planning work per step (default 0: none; a work budget makes a run the same on
                                      any machine; at least one of the two budgets) */
    unsigned check_every;        /**< plan steps between checks of the rest of the plan (default 1) */
    unsigned max_replans;        /**< default 30 */
    double tolerance;            /**< how far the world may depart from the plan, m (default 0.05) */
    double aim;                  /**< the share of the goal's tolerance plans aim within, (0, 1] (default 1) */
    double rest_speed;           /**< at rest, for planning again: no body faster, m/s (default 0.001) */
    unsigned max_rest_steps;     /**< Box2D steps to wait for rest at most (default 180) */
    int open_loop;               /**< non-zero: the first plan played as it is, no checks, no replans */
    double track_frequency;      /**< closed loop only: feedback about the plan's motion while it is executed,
                                      rad/s, the frequency that sets a correction towards where the plan has the
                                      robot (an arm's joints; a disc's and a car's plans are played as they are);
                                      0: none; at most 0.5 / physics.time_step (default 2.5; docs/live-world.md) */
} kpmp_executor_def;

/** What to apply for one Box2D step of the host's world. */
typedef struct kpmp_command {
    size_t struct_size;          /**< sizeof(kpmp_command) before the call */
    kpmp_executor_phase phase;
    double force_x, force_y;     /**< the tool's force, N (a disc's on its centre; an arm's effector force, as reported) */
    size_t torque_count;         /**< the torques to apply (car: drive per tyre in body order, then steering; arm:
                                      one per joint; disc: none); 0 while idle */
    double torques[8];
    size_t plan_step;            /**< the plan's step this command belongs to */
    size_t replans;              /**< plans made again so far */
    size_t plain_fallbacks;      /**< of the plans, those made in plain mode from a start kappa's rules refuse */
    size_t back_offs;            /**< ways out applied from a start no mode accepts (each counted in replans) */
} kpmp_command;

typedef struct kpmp_executor kpmp_executor;

KPMP_API void kpmp_executor_def_init(kpmp_executor_def *def);
/** A closed loop that brings `planner`'s plans home in a world the host owns, from `start` (NULL: the
 *  planner's scene's start) to `goal` (NULL: the scene's): the kernel's policy (docs/live-world.md,
 *  "A closed loop"). It begins planning at once. KPMP_E_INVALID_ARGUMENT naming a bad field. */
KPMP_API kpmp_status kpmp_executor_create(kpmp_executor **out, const kpmp_planner *planner, const kpmp_state *start,
                                          const kpmp_goal *goal, const kpmp_executor_def *def);
/** One Box2D step of the host's world (the scene's physics.time_step): `measured` is its state now (a state of the
 *  planner's scene); `out` says what to apply for this step and where the loop stands. Planning work happens in this
 *  call within the budget; checking the rest of the plan re-simulates it (once per check_every plan steps). */
KPMP_API kpmp_status kpmp_executor_step(kpmp_executor *executor, const kpmp_state *measured, kpmp_command *out);
/** The plan being executed (KPMP_E_INVALID_ARGUMENT before the first is made). */
KPMP_API kpmp_status kpmp_executor_plan(const kpmp_executor *executor, kpmp_solution **out);
/** Why the last plan could not begin, or its check failed ("" if none did); lives until the next step. */
KPMP_API const char *kpmp_executor_problem(const kpmp_executor *executor);
/** Returns at once; a running query is stopped and freed on kpmp's release thread. */
KPMP_API void kpmp_executor_destroy(kpmp_executor *executor);

/* ---- robustness: a plan in worlds that differ from the model (since 0.6) ---- */

/** Spreads laid on the scene's (JSON text {"objects": {...}, "robot": {...}} as
 *  kpmp_solution_robustness takes it; NULL: the scene's own) for the worlds robust planning
 *  draws (the planner parameters robust.particles and robust.success_share; docs/robustness.md).
 *  KPMP_E_SCENE naming a bad spread, KPMP_E_PARSE for text that is not JSON. */
KPMP_API kpmp_status kpmp_planner_set_uncertainty(kpmp_planner *planner, const char *uncertainty);

/** How a plan fared in worlds drawn from a scene's uncertainty (docs/metrics.md, "Robustness"). */
typedef struct kpmp_robustness {
    size_t struct_size;       /**< set to sizeof(kpmp_robustness) before the call */
    size_t samples;           /**< worlds drawn */
    size_t succeeded;         /**< worlds where the plan reached the goal and broke no rule before it */
    size_t reached_goal;      /**< worlds where it reached the goal, rules broken or not */
    size_t broke_rule;        /**< worlds where a state broke a validity rule before the goal */
    size_t unsettled;         /**< worlds whose drawn start never came to rest (counted as failed) */
    double success_share;     /**< succeeded / samples */
    double success_low, success_high; /**< the share's 95 % interval (Wilson score) */
    int nominal_succeeds;     /**< the plan, played the same way in the scene's own world, succeeds */
    int uncertain;            /**< the scene (with `uncertainty` laid on it) states any spread */
    double goal_distance_median; /**< final distance from the goal over the worlds played, m */
    double goal_distance_max;
    double place_error_max;   /**< the largest final error of any object to place in any world, m (0: none) */
    double seconds;           /**< wall-clock time of the check */
} kpmp_robustness;

/** Plays a plan's forces and torques, step by step as it applied them (open loop), in `samples`
 *  worlds drawn with `seed` from the scene's uncertainty (masses, floor frictions, start poses;
 *  docs/scene-format.md, "Uncertainty"), each start settled at rest, in full physics, every
 *  state judged by the rules of the plan's mode. `uncertainty`: NULL for the scene's own, or
 *  JSON text {"objects": {...}, "robot": {...}} whose spreads replace the scene's where given.
 *  The same scene, plan, uncertainty and seed give the same report, on any number of threads
 *  (it uses up to the machine's cores). KPMP_E_SCENE naming a bad spread, KPMP_E_PARSE for
 *  text that is not JSON, KPMP_E_INVALID_ARGUMENT for 0 samples or more than 100000. */
KPMP_API kpmp_status kpmp_solution_robustness(const kpmp_solution *solution, const char *uncertainty,
                                              size_t samples, uint32_t seed, kpmp_robustness *out);
/** The same for a planning result's JSON (`kpmp plan --json --trace`: its path carries each
 *  step's force and torques) on `scene`, as a JSON report to `*out` (free with
 *  kpmp_string_free()): the counts above, the final goal distances' and each placed object's
 *  error's spread (min, median, p90, max), and every world's outcome. KPMP_E_INVALID_ARGUMENT
 *  naming the result's bad field. */
KPMP_API kpmp_status kpmp_robustness_json(const kpmp_scene *scene, const char *result, size_t length,
                                          const char *uncertainty, size_t samples, uint32_t seed, char **out);

#ifdef __cplusplus
}
#endif

#endif /* KPMP_KPMP_H */
