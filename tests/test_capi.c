/* C ABI contract: versions, NULL handles, struct sizes, indices, ownership. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

static void test_version_matches_header(void **state)
{
    (void)state;
    assert_int_equal(kpmp_version_number(), KPMP_VERSION_NUMBER);
    assert_int_equal(kpmp_abi_version(), KPMP_ABI_VERSION);
    assert_string_equal(kpmp_version_string(), "0.6.0");
    assert_string_equal(kpmp_status_name(KPMP_E_SCENE), "KPMP_E_SCENE");
    assert_string_equal(kpmp_status_name(12345), "KPMP_E_UNKNOWN");
}

static void test_destroy_null_is_a_no_op(void **state)
{
    (void)state;
    kpmp_scene_destroy(NULL);
    kpmp_planner_destroy(NULL);
    kpmp_solution_destroy(NULL);
    kpmp_string_free(NULL);
    kpmp_planner_cancel(NULL);
}

static void test_null_arguments_are_errors(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(NULL, "x"), KPMP_E_INVALID_ARGUMENT);
    assert_string_equal(kpmp_last_error(), "out: must not be NULL");
    assert_int_equal(kpmp_scene_load_file(&scene, NULL), KPMP_E_INVALID_ARGUMENT);
    assert_string_equal(kpmp_last_error(), "path: must not be NULL");
    assert_int_equal(kpmp_scene_load_string(&scene, NULL, 0, NULL), KPMP_E_INVALID_ARGUMENT);

    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, NULL, NULL), KPMP_E_INVALID_ARGUMENT);
    assert_string_equal(kpmp_last_error(), "scene: must not be NULL");
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(NULL, &solution), KPMP_E_INVALID_ARGUMENT);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(NULL, &m), KPMP_E_INVALID_ARGUMENT);
    char *json = NULL;
    assert_int_equal(kpmp_scene_knowledge_json(NULL, &json), KPMP_E_INVALID_ARGUMENT);
    assert_null(json);
    assert_string_equal(kpmp_scene_name(NULL), "");
    assert_int_equal(kpmp_scene_object_count(NULL), 0);
}

static void test_missing_file_names_the_path(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, "/nonexistent/scene.json"), KPMP_E_IO);
    assert_non_null(strstr(kpmp_last_error(), "/nonexistent/scene.json"));
    assert_null(scene);
}

static void test_wrong_struct_sizes_are_rejected(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_string(&scene, kMinimalScene, strlen(kMinimalScene), NULL), KPMP_OK);

    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    assert_int_equal(def.struct_size, sizeof def);
    def.struct_size = sizeof def - 4; /* no released layout has this size */
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_E_STRUCT_SIZE);
    assert_non_null(strstr(kpmp_last_error(), "kpmp_planner_def->struct_size"));
    assert_null(planner);

    kpmp_object_info info;
    info.struct_size = 3;
    assert_int_equal(kpmp_scene_object(scene, 0, &info), KPMP_E_STRUCT_SIZE);
    info.struct_size = sizeof info;
    assert_int_equal(kpmp_scene_object(scene, 0, &info), KPMP_OK);
    assert_string_equal(info.name, "box");
    assert_int_equal(info.object_class, KPMP_OBJECT_FREE);
    assert_int_equal(info.region_count, 4);
    assert_int_equal(kpmp_scene_object(scene, 1, &info), KPMP_E_INDEX);
    assert_non_null(strstr(kpmp_last_error(), "index: 1 is past the last object"));
    kpmp_scene_destroy(scene);
}

static void test_bad_planner_settings_name_the_field(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_string(&scene, kMinimalScene, strlen(kMinimalScene), NULL), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner *planner = NULL;

    kpmp_planner_def_default(&def);
    def.planner = "prm";
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "unknown planner \"prm\""));

    kpmp_planner_def_default(&def);
    def.mode = (kpmp_mode)7;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "mode"));

    kpmp_planner_def_default(&def);
    def.min_control_steps = 20;
    def.max_control_steps = 5;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "min_control_steps"));

    kpmp_planner_def_default(&def);
    def.grid_cells = 500;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "grid_cells"));

    kpmp_planner_def_default(&def);
    def.goal_bias = 2.0;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "goal_bias"));
    assert_null(planner);
    kpmp_scene_destroy(scene);
}

static void test_planner_parameters_by_key(void **state)
{
    (void)state;
    char *table = NULL;
    assert_int_equal(kpmp_planners_json(&table), KPMP_OK);
    assert_non_null(strstr(table, "\"grid_cells\""));
    assert_non_null(strstr(table, "\"selection_radius\""));
    kpmp_string_free(table);

    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_string(&scene, kMinimalScene, strlen(kMinimalScene), NULL), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "sycloprrt";
    def.max_propagations = 500;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    assert_int_equal(kpmp_planner_set_param(planner, "grid_cells", 6), KPMP_OK);
    assert_int_equal(kpmp_planner_set_param(planner, "grid_cells", 6.5), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "grid_cells: must be a whole number in [2, 200]"));
    assert_int_equal(kpmp_planner_set_param(planner, "grid_cells", 1000), KPMP_E_INVALID_ARGUMENT);
    assert_int_equal(kpmp_planner_set_param(planner, "goal_bias", 0.1), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "sycloprrt has no parameter \"goal_bias\""));
    assert_int_equal(kpmp_planner_set_param(planner, NULL, 1), KPMP_E_INVALID_ARGUMENT);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);

    /* A scene's planner object sets parameters by the same keys, checked the same way. */
    assert_string_equal(kpmp_object_class_name(KPMP_OBJECT_FREE), "free");
    assert_string_equal(kpmp_location_name(KPMP_LOCATION_CONTACT), "contact");
    assert_string_equal(kpmp_mode_name(KPMP_MODE_PLAIN), "plain");
    assert_string_equal(kpmp_mode_name(42), "unknown");
    assert_string_equal(kpmp_mode_name(KPMP_MODE_PLAIN_NARROW), "plain-narrow");
    assert_string_equal(kpmp_shortcut_cost_name(KPMP_SHORTCUT_POWER), "power");
    assert_string_equal(kpmp_shortcut_cost_name(KPMP_SHORTCUT_BALANCED), "balanced");
    assert_string_equal(kpmp_shortcut_cost_name(7), "unknown");
    {
        /* An enum field holding a value no cost has is an error naming the field. */
        kpmp_planner_def bad;
        kpmp_planner_def_default(&bad);
        const int seven = 7;
        memcpy(&bad.shortcut_cost, &seven, sizeof seven);
        kpmp_planner *p = NULL;
        assert_int_equal(kpmp_planner_create(&p, scene, &bad), KPMP_E_INVALID_ARGUMENT);
        assert_non_null(strstr(kpmp_last_error(), "shortcut_cost: unknown cost 7"));
        assert_null(p);
    }
    /* Names back to modes, each way round; an unknown name lists the known ones. */
    for (int m = KPMP_MODE_SCENE_DEFAULT; m <= KPMP_MODE_KAPPA_FIRST; ++m)
    {
        kpmp_mode back = (kpmp_mode)-1;
        assert_int_equal(kpmp_mode_from_name(kpmp_mode_name(m), &back), KPMP_OK);
        assert_int_equal(back, m);
    }
    kpmp_mode none = KPMP_MODE_KAPPA;
    assert_int_equal(kpmp_mode_from_name("narrow", &none), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "\"narrow\" is not a mode"));
    assert_non_null(strstr(kpmp_last_error(), "plain-narrow"));
    assert_int_equal(none, KPMP_MODE_KAPPA);
    assert_int_equal(kpmp_mode_from_name(NULL, &none), KPMP_E_INVALID_ARGUMENT);
    assert_int_equal(kpmp_mode_from_name("kappa", NULL), KPMP_E_INVALID_ARGUMENT);
    kpmp_scene_destroy(scene);
}

static int stop_at_once(void *user, double elapsed, size_t propagations, size_t tree_states)
{
    (void)elapsed;
    (void)propagations;
    (void)tree_states;
    ++*(int *)user;
    return 1;
}

static void test_progress_callback_can_stop_a_solve(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    int calls = 0;
    def.progress = stop_at_once;
    def.progress_user = &calls;
    def.progress_interval_s = 0.001;
    def.time_limit_s = 60;
    def.max_control_steps = 1; /* tiny steps: far from solved after 1 ms */
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_int_equal(calls, 1);
    assert_true(m.planning_time_s < 10.0); /* stopped long before the 60 s limit */
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

static void test_state_limit_bounds_the_tree(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.time_limit_s = 60;
    def.max_control_steps = 1;
    def.max_tree_states = 300;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_false(m.exact);
    assert_true(m.tree_states <= 300 + 10);
    assert_true(m.planning_time_s < 30.0);
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

/* A result replayed through the ABI: its own scene reproduces it exactly; a scene
 * whose cubes are a kilogram heavier departs from it; a result
 * that is not a plan is refused naming the field. */
static void test_replay_checks_a_result_in_another_world(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.mode = KPMP_MODE_KAPPA;
    def.seed = 1;
    def.time_limit_s = 60;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    char *result = NULL, *report = NULL;
    assert_int_equal(kpmp_solution_json(solution, KPMP_JSON_PATH, &result), KPMP_OK);

    assert_int_equal(kpmp_replay_json(scene, result, strlen(result), &report), KPMP_OK);
    assert_non_null(strstr(report, "\"reaches_goal\": true"));
    assert_non_null(strstr(report, "\"invalid_steps\": 0"));
    assert_non_null(strstr(report, "\"departs_at_step\": null"));
    assert_non_null(strstr(report, "\"max_deviation_m\": 0.0"));
    kpmp_string_free(report);

    /* The same scene with the ontology's cubes a kilogram heavier (blue 2 kg, purple 5 kg):
     * whichever the path pushes, it departs. */
    FILE *in = fopen(source_path("scenes/holonomic-push.ttl"), "rb");
    assert_non_null(in);
    char ttl[16384];
    const size_t n = fread(ttl, 1, sizeof ttl - 1, in);
    fclose(in);
    ttl[n] = '\0';
    char *heavierBlue = replace_once(ttl, "kp:hasMass \"1.0\"", "kp:hasMass \"2.0\"");
    char *heavier = replace_once(heavierBlue, "kp:hasMass \"4.0\"", "kp:hasMass \"5.0\"");
    char *base = replace_once(heavier, "<ontology/kpmp.ttl>", "<file://" KPMP_SOURCE_DIR "/scenes/ontology/kpmp.ttl>");
    FILE *out = fopen("test_capi_heavier.ttl", "wb");
    fputs(base, out);
    fclose(out);
    in = fopen(source_path("scenes/holonomic-push.json"), "rb");
    char json[16384];
    const size_t m = fread(json, 1, sizeof json - 1, in);
    fclose(in);
    json[m] = '\0';
    char *other = replace_once(json, "\"holonomic-push.ttl\"", "\"test_capi_heavier.ttl\"");
    kpmp_scene *heavy = NULL;
    assert_int_equal(kpmp_scene_load_string(&heavy, other, strlen(other), "."), KPMP_OK);
    assert_int_equal(kpmp_replay_json(heavy, result, strlen(result), &report), KPMP_OK);
    assert_null(strstr(report, "\"departs_at_step\": null"));
    assert_null(strstr(report, "\"max_deviation_m\": 0.0"));
    kpmp_string_free(report);
    remove("test_capi_heavier.ttl");
    free(heavierBlue);
    free(heavier);
    free(base);
    free(other);
    kpmp_scene_destroy(heavy);

    const char *notAPlan = "{\"mode\": \"kappa\"}";
    assert_int_equal(kpmp_replay_json(scene, notAPlan, strlen(notAPlan), &report), KPMP_E_INVALID_ARGUMENT);
    assert_null(report);
    assert_non_null(strstr(kpmp_last_error(), "result.controls: missing"));
    assert_int_equal(kpmp_replay_json(scene, "{", 1, &report), KPMP_E_PARSE);
    assert_int_equal(kpmp_replay_json(NULL, notAPlan, strlen(notAPlan), &report), KPMP_E_INVALID_ARGUMENT);

    kpmp_string_free(result);
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_version_matches_header),
        cmocka_unit_test(test_destroy_null_is_a_no_op),
        cmocka_unit_test(test_null_arguments_are_errors),
        cmocka_unit_test(test_missing_file_names_the_path),
        cmocka_unit_test(test_wrong_struct_sizes_are_rejected),
        cmocka_unit_test(test_bad_planner_settings_name_the_field),
        cmocka_unit_test(test_planner_parameters_by_key),
        cmocka_unit_test(test_progress_callback_can_stop_a_solve),
        cmocka_unit_test(test_state_limit_bounds_the_tree),
        cmocka_unit_test(test_replay_checks_a_result_in_another_world),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
