/* Forward compatibility of the C ABI: a program compiled against an older
 * header passes structs of an older layout. Here such a program is imitated
 * with copies of the released layouts, each followed by guard bytes: the
 * library must accept them, read and write only the fields they have, and
 * never touch a byte past their struct_size. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

/* kpmp_planner_def as released in 0.1 (include/kpmp/kpmp.h of that version). */
typedef struct planner_def_0_1 {
    size_t struct_size;
    const char *planner;
    kpmp_mode mode;
    uint32_t seed;
    double time_limit_s;
    int min_control_steps;
    int max_control_steps;
    double goal_bias;
    kpmp_progress_fn progress;
    void *progress_user;
    double progress_interval_s;
    size_t max_tree_states;
    int grid_cells;
    double selection_radius;
    double pruning_radius;
} planner_def_0_1;

typedef struct
{
    planner_def_0_1 def;
    unsigned char guard[64];
} guarded_def_0_1;

static void fill_guard(unsigned char *g, size_t n)
{
    memset(g, 0xA5, n);
}

static void assert_guard_intact(const unsigned char *g, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        assert_int_equal(g[i], 0xA5);
}

static void test_the_0_1_entry_point_fills_the_0_1_layout_only(void **state)
{
    (void)state;
    guarded_def_0_1 old;
    fill_guard((unsigned char *)&old, sizeof old);
    (kpmp_planner_def_default)((kpmp_planner_def *)&old.def); /* the exported 0.1 function, not the macro */
    assert_int_equal(old.def.struct_size, sizeof(planner_def_0_1));
    assert_null(old.def.planner);
    assert_true(old.def.goal_bias < 0.0);
    assert_guard_intact(old.guard, sizeof old.guard);

    fill_guard((unsigned char *)&old, sizeof old);
    assert_int_equal(kpmp_planner_def_init((kpmp_planner_def *)&old.def, sizeof old.def), KPMP_OK);
    assert_int_equal(old.def.struct_size, sizeof(planner_def_0_1));
    assert_guard_intact(old.guard, sizeof old.guard);
}

static void test_a_0_1_definition_plans_and_later_fields_take_defaults(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    guarded_def_0_1 old;
    (kpmp_planner_def_default)((kpmp_planner_def *)&old.def);
    /* Bytes where today's layout has max_propagations: an old program knows
     * nothing of them, so they must not be read as a work budget. */
    memset(old.guard, 0x01, sizeof old.guard);
    old.def.planner = "kpiece";
    old.def.mode = KPMP_MODE_KAPPA;
    old.def.seed = 1;
    old.def.time_limit_s = 60;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, (const kpmp_planner_def *)&old.def), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_metrics m = {.struct_size = sizeof m};
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_true(m.exact && m.replay_ok);
    assert_true(m.propagations > 0x0101); /* not stopped by the guard bytes read as a budget */

    /* The same plan through today's layout is the same plan. */
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.mode = KPMP_MODE_KAPPA;
    def.seed = 1;
    def.time_limit_s = 60;
    kpmp_planner *planner2 = NULL;
    kpmp_solution *solution2 = NULL;
    assert_int_equal(kpmp_planner_create(&planner2, scene, &def), KPMP_OK);
    assert_int_equal(kpmp_planner_solve(planner2, &solution2), KPMP_OK);
    kpmp_metrics m2 = {.struct_size = sizeof m2};
    kpmp_solution_metrics(solution2, &m2);
    assert_int_equal(m.path_steps, m2.path_steps);
    assert_memory_equal(&m.power, &m2.power, sizeof m.power);

    kpmp_solution_destroy(solution2);
    kpmp_planner_destroy(planner2);
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

/* A small solution of the holonomic scene (RRT, seed 1, 2,000 propagations) to read metrics from. */
static kpmp_solution *small_solution(void)
{
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "rrt";
    def.seed = 1;
    def.max_propagations = 2000;
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_planner_destroy(planner);  /* a solution outlives its planner and scene */
    kpmp_scene_destroy(scene);
    return solution;
}

/* kpmp_metrics as released in 0.1. */
typedef struct metrics_0_1 {
    size_t struct_size;
    int solved, exact;
    double goal_distance, planning_time_s, power, energy_j, path_duration_s;
    size_t path_steps;
    int replay_ok;
    double replay_max_error;
    size_t tree_states, propagations;
} metrics_0_1;

static void test_a_0_1_metrics_struct_gets_its_fields_only(void **state)
{
    (void)state;
    kpmp_solution *solution = small_solution();
    struct
    {
        metrics_0_1 m;
        unsigned char guard[64];
    } old;
    fill_guard((unsigned char *)&old, sizeof old);
    old.m.struct_size = sizeof old.m;
    assert_int_equal(kpmp_solution_metrics(solution, (kpmp_metrics *)&old.m), KPMP_OK);
    assert_guard_intact(old.guard, sizeof old.guard);
    kpmp_metrics now = {.struct_size = sizeof now};
    assert_int_equal(kpmp_solution_metrics(solution, &now), KPMP_OK);
    assert_int_equal(old.m.struct_size, sizeof old.m);
    assert_int_equal(old.m.path_steps, now.path_steps);
    assert_int_equal(old.m.propagations, now.propagations);
    assert_memory_equal(&old.m.power, &now.power, sizeof now.power);
    assert_int_equal(now.propagations_move + now.propagations_interaction + now.propagations_contact,
                     now.propagations);
    kpmp_solution_destroy(solution);
}

/* kpmp_metrics as released in 0.2. */
typedef struct metrics_0_2 {
    metrics_0_1 v0_1;
    size_t propagations_move, propagations_interaction, propagations_contact;
    int approximate;
    double power_before, path_duration_before_s;
    size_t path_steps_before;
    double shortcut_time_s;
    size_t shortcut_edits;
} metrics_0_2;

static void test_a_0_2_metrics_struct_gets_its_fields_only(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.seed = 1;
    def.max_propagations = 20000;
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    struct
    {
        metrics_0_2 m;
        unsigned char guard[64];
    } old;
    fill_guard((unsigned char *)&old, sizeof old);
    old.m.v0_1.struct_size = sizeof old.m;
    assert_int_equal(kpmp_solution_metrics(solution, (kpmp_metrics *)&old.m), KPMP_OK);
    assert_guard_intact(old.guard, sizeof old.guard);
    kpmp_metrics now = {.struct_size = sizeof now};
    assert_int_equal(kpmp_solution_metrics(solution, &now), KPMP_OK);
    assert_int_equal(old.m.shortcut_edits, now.shortcut_edits);
    assert_int_equal(old.m.path_steps_before, now.path_steps_before);
    assert_memory_equal(&old.m.power_before, &now.power_before, sizeof now.power_before);
    assert_true(now.mean_power_w > 0.0);
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

/* kpmp_metrics as released in 0.5: today's up to tree_bytes (0.6). */
static void test_a_0_5_metrics_struct_gets_its_fields_only(void **state)
{
    (void)state;
    kpmp_solution *solution = small_solution();
    const size_t size_0_5 = offsetof(kpmp_metrics, tree_bytes);
    struct
    {
        _Alignas(kpmp_metrics) unsigned char m[offsetof(kpmp_metrics, tree_bytes)];
        unsigned char guard[64];
    } old;
    fill_guard((unsigned char *)&old, sizeof old);
    memcpy(old.m, &size_0_5, sizeof size_0_5);
    assert_int_equal(kpmp_solution_metrics(solution, (kpmp_metrics *)(void *)old.m), KPMP_OK);
    assert_guard_intact(old.guard, sizeof old.guard);
    kpmp_metrics now = {.struct_size = sizeof now};
    assert_int_equal(kpmp_solution_metrics(solution, &now), KPMP_OK);
    assert_true(now.tree_bytes > 0);
    now.struct_size = size_0_5;
    assert_memory_equal(old.m, &now, size_0_5);  /* the same fields, the same values */
    kpmp_solution_destroy(solution);
}

/* kpmp_planner_def as released in 0.2: 0.1's, then three fields. */
typedef struct planner_def_0_2 {
    planner_def_0_1 v0_1;
    size_t max_propagations;
    long long shortcut_budget;
    unsigned threads;
} planner_def_0_2;

static void test_a_0_2_definition_leaves_the_0_3_fields_unread(void **state)
{
    (void)state;
    /* 0.3's fields start where a 0.2 struct ends, tail padding included: a 0.2
     * program's padding is never read as a shortcut cost. */
    assert_int_equal(sizeof(planner_def_0_2), offsetof(kpmp_planner_def, shortcut_cost));
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    struct
    {
        planner_def_0_2 def;
        unsigned char guard[64];
    } old;
    assert_int_equal(kpmp_planner_def_init((kpmp_planner_def *)&old.def, sizeof old.def), KPMP_OK);
    memset(old.guard, 0x07, sizeof old.guard); /* where 0.3 has shortcut_cost: no cost has this value */
    memset((unsigned char *)&old.def + offsetof(planner_def_0_2, threads) + sizeof(unsigned), 0x07,
           sizeof old.def - offsetof(planner_def_0_2, threads) - sizeof(unsigned)); /* the 0.2 tail padding */
    old.def.v0_1.planner = "kpiece";
    old.def.v0_1.seed = 1;
    old.def.max_propagations = 20000;
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, (const kpmp_planner_def *)&old.def), KPMP_OK);
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    char *json = NULL;
    assert_int_equal(kpmp_solution_json(solution, 0, &json), KPMP_OK);
    assert_non_null(strstr(json, "\"shortcut_cost\": \"duration\""));
    kpmp_string_free(json);
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

static void test_unknown_sizes_are_rejected_with_the_known_ones(void **state)
{
    (void)state;
    kpmp_planner_def def;
    assert_int_equal(kpmp_planner_def_init(&def, sizeof def + 8), KPMP_E_STRUCT_SIZE);
    assert_non_null(strstr(kpmp_last_error(), "kpmp_planner_def->struct_size"));
    assert_int_equal(kpmp_planner_def_init(NULL, sizeof def), KPMP_E_INVALID_ARGUMENT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_0_1_entry_point_fills_the_0_1_layout_only),
        cmocka_unit_test(test_a_0_1_definition_plans_and_later_fields_take_defaults),
        cmocka_unit_test(test_a_0_1_metrics_struct_gets_its_fields_only),
        cmocka_unit_test(test_a_0_2_metrics_struct_gets_its_fields_only),
        cmocka_unit_test(test_a_0_5_metrics_struct_gets_its_fields_only),
        cmocka_unit_test(test_a_0_2_definition_leaves_the_0_3_fields_unread),
        cmocka_unit_test(test_unknown_sizes_are_rejected_with_the_known_ones),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
