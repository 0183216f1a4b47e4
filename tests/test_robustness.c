/* Robustness through the C ABI: a plan's forces played in drawn worlds. A world
 * without spreads is the plan's own; a shifted start shifts where a free-space
 * plan ends by the shift; the same seed gives the same worlds, sample k whatever
 * the count; the share's interval is Wilson's; bad spreads and results are
 * refused naming their field; robust planning's drawn worlds count against the
 * state limit. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

/* A disc alone in a room: its plan's motion is the same wherever it starts. */
static const char *kEmptyRoom =
    "{\"format\": \"kpmp-scene\", \"version\": 1, \"name\": \"empty-room\","
    " \"workspace\": {\"min\": [0, 0], \"max\": [12, 12]},"
    " \"robot\": {\"type\": \"disc\", \"radius\": 0.2, \"mass\": 1.0, \"ground_friction\": 0.1,"
    "   \"force_range\": [0, 5], \"max_force\": 20, \"max_speed\": 3, \"start\": [5, 5]},"
    " \"goal\": {\"position\": [8, 8], \"tolerance\": 0.3},"
    " \"planner\": {\"time_limit\": 20}}";

static kpmp_scene *load_text(const char *text)
{
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_string(&scene, text, strlen(text), NULL), KPMP_OK);
    return scene;
}

static kpmp_solution *plan(kpmp_scene *scene, kpmp_mode mode)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.mode = mode;
    def.seed = 3;
    def.max_propagations = 200000; /* a work budget: the same plan on any machine */
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_planner_destroy(planner);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_true(m.solved);
    return solution;
}

static kpmp_robustness robustness(const kpmp_solution *solution, const char *uncertainty, size_t samples,
                                  uint32_t seed)
{
    kpmp_robustness r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    assert_int_equal(kpmp_solution_robustness(solution, uncertainty, samples, seed, &r), KPMP_OK);
    return r;
}

static void test_without_spreads_every_world_is_the_plans(void **state)
{
    (void)state;
    kpmp_scene *scene = load_text(kEmptyRoom);
    kpmp_solution *solution = plan(scene, KPMP_MODE_PLAIN);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    const kpmp_robustness r = robustness(solution, NULL, 8, 1);
    assert_int_equal(r.samples, 8);
    assert_int_equal(r.uncertain, 0);
    assert_int_equal(r.nominal_succeeds, 1);
    assert_int_equal(r.succeeded, 8);
    assert_int_equal(r.broke_rule, 0);
    assert_true(r.success_share == 1.0);
    /* Played open loop in its own world, the plan ends where it ended: bit for bit. */
    assert_true(r.goal_distance_max == m.goal_distance);
    assert_true(r.goal_distance_median == m.goal_distance);
    /* Wilson's 95 % interval of 8 in 8: [0.6756, 1]. */
    assert_true(fabs(r.success_low - 0.67559) < 1e-4 && r.success_high == 1.0);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(scene);
}

static void test_a_shifted_start_shifts_the_end(void **state)
{
    (void)state;
    kpmp_scene *scene = load_text(kEmptyRoom);
    kpmp_solution *solution = plan(scene, KPMP_MODE_PLAIN);
    const size_t last = kpmp_solution_step_count(solution);
    kpmp_pose end;
    assert_int_equal(kpmp_solution_robot_pose(solution, last, &end), KPMP_OK);
    /* Every world starts the robot 1 m west and 1 m south: the same forces carry it the same way. */
    const char *shift = "{\"robot\": {\"position\": {\"uniform\": [-1, -1]}}}";
    char *report = NULL;
    char *result = NULL;
    assert_int_equal(kpmp_solution_json(solution, KPMP_JSON_PATH, &result), KPMP_OK);
    assert_int_equal(kpmp_robustness_json(scene, result, strlen(result), shift, 3, 1, &report), KPMP_OK);
    const double expected = hypot(end.x - 1.0 - 8.0, end.y - 1.0 - 8.0);
    const char *at = strstr(report, "\"worlds\"");
    assert_non_null(at);
    int worlds = 0;
    for (const char *d = strstr(at, "\"goal_distance\":"); d; d = strstr(d + 1, "\"goal_distance\":"))
    {
        const double got = strtod(d + strlen("\"goal_distance\":"), NULL);
        assert_true(fabs(got - expected) < 1e-3);
        ++worlds;
    }
    assert_int_equal(worlds, 3);
    assert_non_null(strstr(report, "\"uncertain\": true"));
    assert_non_null(strstr(report, "\"succeeded\": 0"));
    kpmp_string_free(report);
    kpmp_string_free(result);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(scene);
}

/* The report without its timing (the one thing that differs between two runs). */
static char *without_seconds(char *report)
{
    char *s = strstr(report, "\"seconds\":");
    assert_non_null(s);
    char *end = strchr(s, ',');
    memmove(s, end + 1, strlen(end + 1) + 1);
    return report;
}

static void test_the_same_seed_draws_the_same_worlds(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_solution *solution = plan(scene, KPMP_MODE_KAPPA);
    char *result = NULL;
    assert_int_equal(kpmp_solution_json(solution, KPMP_JSON_PATH, &result), KPMP_OK);
    const char *spreads = "{\"objects\": {\"mass\": {\"uniform\": [0.8, 1.2], \"relative\": true},"
                          " \"ground_friction\": {\"gaussian\": 0.2, \"relative\": true},"
                          " \"position\": {\"gaussian\": 0.01}}}";
    char *a = NULL, *b = NULL, *c = NULL, *few = NULL;
    assert_int_equal(kpmp_robustness_json(scene, result, strlen(result), spreads, 6, 7, &a), KPMP_OK);
    assert_int_equal(kpmp_robustness_json(scene, result, strlen(result), spreads, 6, 7, &b), KPMP_OK);
    assert_int_equal(kpmp_robustness_json(scene, result, strlen(result), spreads, 6, 8, &c), KPMP_OK);
    assert_int_equal(kpmp_robustness_json(scene, result, strlen(result), spreads, 3, 7, &few), KPMP_OK);
    assert_string_equal(without_seconds(a), without_seconds(b));
    /* Another seed, other worlds: their distances differ. */
    assert_string_not_equal(strstr(a, "\"worlds\""), strstr(without_seconds(c), "\"worlds\""));
    /* The first 3 worlds of 6 are the 3 worlds of 3. */
    const char *w6 = strstr(a, "\"worlds\""), *w3 = strstr(without_seconds(few), "\"worlds\"");
    const char *third = w3;
    for (int k = 0; k < 4; ++k)
        third = strstr(third + 1, "\"settled\"");
    assert_null(third); /* three worlds in it */
    const size_t prefix = (size_t)(strrchr(w3, '}') - w3) - 4; /* up to the third world's end */
    assert_memory_equal(w6, w3, prefix);
    /* Identity spreads draw the scene's own world. */
    kpmp_robustness same = robustness(solution, "{\"objects\": {\"mass\": {\"uniform\": [1, 1], \"relative\": true}}}", 4, 1);
    kpmp_robustness nominal = robustness(solution, NULL, 1, 1);
    assert_int_equal(same.uncertain, 1);
    assert_int_equal(same.succeeded, 4);
    assert_true(same.goal_distance_max == nominal.goal_distance_max);
    kpmp_string_free(a);
    kpmp_string_free(b);
    kpmp_string_free(c);
    kpmp_string_free(few);
    kpmp_string_free(result);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(scene);
}

static void expect_refused(const kpmp_solution *solution, const char *uncertainty, size_t samples, kpmp_status status,
                           const char *message)
{
    kpmp_robustness r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    assert_int_equal(kpmp_solution_robustness(solution, uncertainty, samples, 1, &r), status);
    if (!strstr(kpmp_last_error(), message))
        fail_msg("expected \"%s\" in \"%s\"", message, kpmp_last_error());
}

static void test_bad_spreads_and_results_are_named(void **state)
{
    (void)state;
    kpmp_scene *scene = load_text(kEmptyRoom);
    kpmp_solution *solution = plan(scene, KPMP_MODE_PLAIN);
    expect_refused(solution, "{\"objects\": {\"position\": {\"gaussian\": 0.01, \"relative\": true}}}", 4,
                   KPMP_E_SCENE, "uncertainty.objects.position.relative");
    expect_refused(solution, "{\"objects\": {\"mass\": {\"uniform\": [2, 1]}}}", 4, KPMP_E_SCENE,
                   "uncertainty.objects.mass.uniform: low is above high");
    expect_refused(solution, "{\"objects\": {\"mass\": {\"uniform\": [0, 1], \"relative\": true}}}", 4, KPMP_E_SCENE,
                   "uncertainty.objects.mass.uniform: factors");
    expect_refused(solution, "{\"objects\": {\"mass\": {}}}", 4, KPMP_E_SCENE, "uncertainty.objects.mass: give one of");
    expect_refused(solution, "{\"robot\": {\"heading\": {\"gaussian\": -1}}}", 4, KPMP_E_SCENE,
                   "uncertainty.robot.heading.gaussian");
    expect_refused(solution, "{\"obects\": {}}", 4, KPMP_E_SCENE, "uncertainty.obects: unknown field");
    expect_refused(solution, "{\"objects\": ", 4, KPMP_E_PARSE, "uncertainty is not valid JSON");
    expect_refused(solution, NULL, 0, KPMP_E_INVALID_ARGUMENT, "samples: at least 1");
    expect_refused(solution, NULL, 100001, KPMP_E_INVALID_ARGUMENT, "samples: at most 100000");

    /* An arm stands on a fixed base: its pose is not drawn. */
    kpmp_scene *arm = NULL;
    assert_int_equal(kpmp_scene_load_file(&arm, source_path("scenes/arm-push.json")), KPMP_OK);
    char *report = NULL;
    const char *result = "{\"mode\": \"kappa\", \"path\": [{\"t\": 0}]}";
    assert_int_equal(kpmp_robustness_json(arm, result, strlen(result), "{\"robot\": {\"position\": {\"gaussian\": 0.01}}}",
                                          4, 1, &report),
                     KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "uncertainty.robot.position: a robot of kind \"arm\" stands on a fixed base"));
    /* A result whose step lacks its torques, or lasts no whole number of Box2D steps. */
    const char *noTorques = "{\"mode\": \"kappa\", \"path\": [{\"t\": 0, \"force\": [0, 0]}, {\"t\": 0.1}]}";
    assert_int_equal(kpmp_robustness_json(arm, noTorques, strlen(noTorques), NULL, 4, 1, &report),
                     KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "result.path[0].torques: missing"));
    kpmp_scene *disc = load_text(kEmptyRoom);
    const char *oddTime = "{\"mode\": \"plain\", \"path\": [{\"t\": 0, \"force\": [1, 0]}, {\"t\": 0.01}]}";
    assert_int_equal(kpmp_robustness_json(disc, oddTime, strlen(oddTime), NULL, 4, 1, &report), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "result.path[1].t"));
    const char *bigForce = "{\"mode\": \"plain\", \"path\": [{\"t\": 0, \"force\": [1e9, 0]}, {\"t\": 0.1}]}";
    assert_int_equal(kpmp_robustness_json(disc, bigForce, strlen(bigForce), NULL, 4, 1, &report), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "result.path[0].force"));
    assert_null(report);

    /* A scene file's own spread is checked at load, naming its object. */
    char *text = replace_once(kMinimalScene, "\"class\": \"free\"",
                              "\"class\": \"free\", \"uncertainty\": {\"ground_friction\": {\"uniform\": [0.6, 0.4]}}");
    kpmp_scene *bad = NULL;
    assert_int_equal(kpmp_scene_load_string(&bad, text, strlen(text), NULL), KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "movable[0].uncertainty.ground_friction.uniform: low is above high"));
    free(text);
    kpmp_scene_destroy(disc);
    kpmp_scene_destroy(arm);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(scene);
}

static const char *kSpreads = "{\"objects\": {\"mass\": {\"uniform\": [0.8, 1.2], \"relative\": true},"
                              " \"ground_friction\": {\"uniform\": [0.8, 1.2], \"relative\": true},"
                              " \"position\": {\"gaussian\": 0.01}}}";

/* A robust solve under kSpreads with `particles` drawn worlds and the share `share` of them. */
static kpmp_solution *robust_solve(kpmp_scene *scene, const kpmp_planner_def *def, int particles, double share)
{
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, def), KPMP_OK);
    assert_int_equal(kpmp_planner_set_uncertainty(planner, kSpreads), KPMP_OK);
    assert_int_equal(kpmp_planner_set_param(planner, "robust.particles", particles), KPMP_OK);
    assert_int_equal(kpmp_planner_set_param(planner, "robust.success_share", share), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_planner_destroy(planner);
    return solution;
}

static kpmp_solution *robust_plan(kpmp_scene *scene, uint32_t seed, char **json)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.seed = seed;
    def.max_propagations = 60000; /* a work budget: the same plan on any machine */
    kpmp_solution *solution = robust_solve(scene, &def, 4, 1.0);
    assert_int_equal(kpmp_solution_json(solution, KPMP_JSON_PATH, json), KPMP_OK);
    return solution;
}

static void test_a_robust_plan_holds_in_its_planning_worlds(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    char *json = NULL, *again = NULL;
    kpmp_solution *solution = robust_plan(scene, 2, &json);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_true(m.solved && m.replay_ok);
    /* Played back in the nominal world and the 4 drawn ones it planned with, it succeeds in all 5. */
    assert_non_null(strstr(json, "\"particles\": 4"));
    assert_non_null(strstr(json, "\"planned_share\": 1.0"));
    assert_non_null(strstr(json, "\"unknown_states\": 0"));
    /* In its own world, as any plan. */
    const kpmp_robustness own = robustness(solution, NULL, 1, 1);
    assert_int_equal(own.nominal_succeeds, 1);
    /* The same seed plans the same path, worlds and all. */
    kpmp_solution *same = robust_plan(scene, 2, &again);
    const char *a = strstr(json, "\"controls\""), *b = strstr(again, "\"controls\"");
    const char *end = strstr(a, "\n \""); /* the next member of the document (dumped with one space per level) */
    assert_non_null(end);
    assert_memory_equal(a, b, (size_t)(end - a));
    assert_true(b[end - a] == '\n');
    kpmp_string_free(json);
    kpmp_string_free(again);
    kpmp_solution_destroy(same);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(scene);
}

/* max_tree_states bounds a robust search's memory: the drawn worlds' states it keeps (K for each
 * propagation's end, taken into the tree or not) count with the tree's. */
static void test_the_state_limit_counts_the_drawn_worlds_states(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.seed = 1;
    def.max_propagations = 100000; /* far more than the limit lets it make */
    def.max_tree_states = 450;
    kpmp_solution *solution = robust_solve(scene, &def, 8, 0.9);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    /* Every propagation's end keeps 8 drawn states, taken into the tree or not, so they fill the
     * 450 before the tree has a ninth of them (the nominal plan alone needs more than twice that),
     * give or take one last expansion; and the limit, not the budget, ended the search. */
    assert_false(m.solved);
    assert_true(m.tree_states <= 450 / 9 + 12);
    assert_true(m.propagations < def.max_propagations);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(scene);
}

static void test_robust_planning_needs_spreads(void **state)
{
    (void)state;
    kpmp_scene *scene = load_text(kEmptyRoom);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    assert_int_equal(kpmp_planner_set_param(planner, "robust.particles", 4), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "robust.particles: the scene states no uncertainty"));
    assert_int_equal(kpmp_planner_set_param(planner, "robust.particles", 65), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "robust.particles"));
    assert_int_equal(kpmp_planner_set_uncertainty(planner, "{\"robot\": {\"mass\": {\"uniform\": [-1, 2]}}}"),
                     KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "uncertainty.robot.mass.uniform"));
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_without_spreads_every_world_is_the_plans),
        cmocka_unit_test(test_a_shifted_start_shifts_the_end),
        cmocka_unit_test(test_the_same_seed_draws_the_same_worlds),
        cmocka_unit_test(test_bad_spreads_and_results_are_named),
        cmocka_unit_test(test_a_robust_plan_holds_in_its_planning_worlds),
        cmocka_unit_test(test_the_state_limit_counts_the_drawn_worlds_states),
        cmocka_unit_test(test_robust_planning_needs_spreads),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
