/* Objects to place through the C ABI: a scene's places read back, a scene derived
 * from a state with new places, planned until the crate rests in its place, and
 * the errors that name a bad place's field. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

static kpmp_scene *load(const char *relative)
{
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path(relative)), KPMP_OK);
    return scene;
}

static void test_a_scene_files_places_read_back(void **state)
{
    (void)state;
    kpmp_scene *scene = load("scenes/place/crate-plate.json");
    assert_int_equal(kpmp_scene_place_count(scene), 1);
    kpmp_place p;
    p.struct_size = sizeof p;
    assert_int_equal(kpmp_scene_place(scene, 0, &p), KPMP_OK);
    assert_string_equal(p.object, "crate");
    assert_true(p.x == 7.5 && p.y == 3.8 && p.tolerance == 0.25);
    assert_int_equal(p.has_heading, 0);
    assert_int_equal(kpmp_scene_place(scene, 1, &p), KPMP_E_INDEX);
    assert_non_null(strstr(kpmp_last_error(), "index: 1"));
    /* Its goal is for the crate alone: no tool goal to read. */
    kpmp_goal g;
    g.struct_size = sizeof g;
    assert_int_equal(kpmp_scene_goal(scene, &g), KPMP_E_INVALID_ARGUMENT);
    kpmp_scene_destroy(scene);
}

static kpmp_place place_of(const char *object, double x, double y, double tolerance)
{
    kpmp_place p;
    memset(&p, 0, sizeof p);
    p.struct_size = sizeof p;
    p.object = object;
    p.x = x;
    p.y = y;
    p.tolerance = tolerance;
    return p;
}

static void test_a_derived_goal_places_the_box(void **state)
{
    (void)state;
    kpmp_scene *scene = load("scenes/holonomic-push.json");
    kpmp_object_info info;
    info.struct_size = sizeof info;
    assert_int_equal(kpmp_scene_object(scene, 0, &info), KPMP_OK);
    kpmp_state *start = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &start), KPMP_OK);
    kpmp_pose pose;
    assert_int_equal(kpmp_state_object(start, 0, &pose, NULL, NULL), KPMP_OK);
    /* The first object, 0.6 m along x from where it stands. */
    const kpmp_place place = place_of(info.name, pose.x + 0.6, pose.y, 0.2);
    kpmp_scene *derived = NULL;
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, &place, 1), KPMP_OK);
    assert_int_equal(kpmp_scene_place_count(derived), 1);

    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.time_limit_s = 600.0;
    def.max_propagations = 400000; /* a work budget: the same result on any machine */
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, derived, &def), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_true(m.solved);
    assert_true(m.replay_ok);
    assert_int_equal(m.objects_to_place, 1);
    assert_int_equal(m.objects_placed, 1);
    assert_int_equal(kpmp_solution_place_count(solution), 1);
    kpmp_place_outcome out;
    out.struct_size = sizeof out;
    assert_int_equal(kpmp_solution_place_outcome(solution, 0, &out), KPMP_OK);
    assert_int_equal(out.object, 0);
    assert_int_equal(out.in_place, 1);
    assert_true(out.error_m <= 0.2 && out.speed_m_s <= 0.05);
    assert_true(isnan(out.heading_error));
    assert_true(m.place_error_max_m == out.error_m);
    /* The outcome follows from the last state: the object's pose there. */
    const size_t last = kpmp_solution_step_count(solution);
    kpmp_pose end;
    assert_int_equal(kpmp_solution_object_pose(solution, last, 0, &end), KPMP_OK);
    assert_true(fabs(hypot(end.x - place.x, end.y - place.y) - out.error_m) < 1e-9);

    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(derived);
    kpmp_state_destroy(start);
    kpmp_scene_destroy(scene);
}

static void test_a_bad_place_names_its_field(void **state)
{
    (void)state;
    kpmp_scene *scene = load("scenes/holonomic-push.json");
    kpmp_state *start = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &start), KPMP_OK);
    kpmp_scene *derived = NULL;

    kpmp_place p = place_of("no_such_box", 2.0, 2.0, 0.2);
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, &p, 1), KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "goal.place[0].object"));
    assert_null(derived);

    kpmp_object_info info;
    info.struct_size = sizeof info;
    assert_int_equal(kpmp_scene_object(scene, 0, &info), KPMP_OK);
    p = place_of(info.name, 2.0, 2.0, NAN);
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, &p, 1), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "places[0].tolerance"));

    p = place_of(info.name, 2.0, 2.0, -1.0);
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, &p, 1), KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "goal.place[0].tolerance"));

    p = place_of(info.name, 1000.0, 2.0, 0.2);
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, &p, 1), KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "goal.place[0]"));

    p = place_of(NULL, 2.0, 2.0, 0.2);
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, &p, 1), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "places[0].object"));

    p = place_of(info.name, 2.0, 2.0, 0.2);
    p.struct_size = 3;
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, &p, 1), KPMP_E_STRUCT_SIZE);
    assert_int_equal(kpmp_scene_derive_places(&derived, start, NULL, NULL, 1), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "places"));

    kpmp_state_destroy(start);
    kpmp_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_scene_files_places_read_back),
        cmocka_unit_test(test_a_derived_goal_places_the_box),
        cmocka_unit_test(test_a_bad_place_names_its_field),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
