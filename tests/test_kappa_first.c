/* Mode kappa-first through the C ABI: a kappa search and a plain one race on the query's
 * threads, and the path that wins is reproduced by its own mode and seed alone; a start that
 * kappa's rules alone refuse is planned by the plain search; the calls that run one search (a
 * query in slices, a closed loop) refuse the mode, naming it. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

static kpmp_scene *load_holonomic(void)
{
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    return scene;
}

static kpmp_planner_def kpiece_def(kpmp_mode mode, uint32_t seed)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.mode = mode;
    def.seed = seed;
    def.time_limit_s = 60;
    return def;
}

/* Solves `def` on `scene`: the solution, or NULL with the status in `status`. */
static kpmp_solution *solve(const kpmp_scene *scene, const kpmp_planner_def *def, kpmp_status *status)
{
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, def), KPMP_OK);
    kpmp_solution *solution = NULL;
    *status = kpmp_planner_solve(planner, &solution);
    kpmp_planner_destroy(planner);
    return solution;
}

static void test_the_winner_is_its_own_mode_and_seed_alone(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load_holonomic();
    for (uint32_t seed = 1; seed <= 3; ++seed)
    {
        kpmp_status st = KPMP_OK;
        const kpmp_planner_def def = kpiece_def(KPMP_MODE_KAPPA_FIRST, seed);
        kpmp_solution *raced = solve(scene, &def, &st);
        assert_int_equal(st, KPMP_OK);
        const kpmp_metrics r = metrics_of(raced);
        assert_true(r.exact && r.replay_ok);
        /* The solution names the rules its path keeps: kappa's or plain's, never kappa-first. */
        const kpmp_mode won = kpmp_solution_mode(raced);
        assert_true(won == KPMP_MODE_KAPPA || won == KPMP_MODE_PLAIN);
        assert_int_equal(kpmp_solution_seed(raced), seed); /* each mode's first search has the seed itself */
        /* kappa's figures come from kappa's location classes; plain counts none. */
        if (won == KPMP_MODE_PLAIN)
            assert_int_equal(r.propagations_move + r.propagations_interaction + r.propagations_contact, 0);
        else
            assert_int_equal(r.propagations_move + r.propagations_interaction + r.propagations_contact,
                             r.propagations);
        const kpmp_planner_def again = kpiece_def(won, seed);
        kpmp_solution *alone = solve(scene, &again, &st);
        assert_int_equal(st, KPMP_OK);
        assert_same_path(alone, raced);
        kpmp_solution_destroy(alone);
        kpmp_solution_destroy(raced);
    }
    kpmp_scene_destroy(scene);
}

static void test_a_start_kappa_refuses_is_planned_in_plain_mode(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load_holonomic();
    kpmp_state *state = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &state), KPMP_OK);
    touch_turned_cube_outside_regions(state);
    kpmp_scene *derived = NULL;
    assert_int_equal(kpmp_scene_derive(&derived, state, NULL), KPMP_OK);

    kpmp_status st = KPMP_OK;
    const kpmp_planner_def kappa = kpiece_def(KPMP_MODE_KAPPA, 1);
    assert_null(solve(derived, &kappa, &st));
    assert_int_equal(st, KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "invalid in kappa mode"));

    const kpmp_planner_def first = kpiece_def(KPMP_MODE_KAPPA_FIRST, 1);
    kpmp_solution *s = solve(derived, &first, &st);
    assert_int_equal(st, KPMP_OK);
    assert_int_equal(kpmp_solution_mode(s), KPMP_MODE_PLAIN);
    const kpmp_metrics m = metrics_of(s);
    assert_true(m.exact && m.replay_ok);
    const kpmp_planner_def plain = kpiece_def(KPMP_MODE_PLAIN, 1);
    kpmp_solution *alone = solve(derived, &plain, &st);
    assert_int_equal(st, KPMP_OK);
    assert_same_path(alone, s);
    kpmp_solution_destroy(alone);
    kpmp_solution_destroy(s);

    kpmp_scene_destroy(derived);
    kpmp_state_destroy(state);
    kpmp_scene_destroy(scene);
}

static void test_one_search_calls_refuse_it(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load_holonomic();
    const kpmp_planner_def def = kpiece_def(KPMP_MODE_KAPPA_FIRST, 1);
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_state *state = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &state), KPMP_OK);
    kpmp_query *query = NULL;
    assert_int_equal(kpmp_query_begin(&query, planner, state, NULL), KPMP_E_INVALID_ARGUMENT);
    assert_null(query);
    assert_non_null(strstr(kpmp_last_error(), "mode: kappa-first races two searches, and a query in slices runs one"));
    kpmp_executor_def ed;
    kpmp_executor_def_init(&ed);
    kpmp_executor *executor = NULL;
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &ed), KPMP_E_INVALID_ARGUMENT);
    assert_null(executor);
    assert_non_null(strstr(kpmp_last_error(), "mode: kappa-first races two searches, and a closed loop plans"));
    /* Its name goes both ways. */
    assert_string_equal(kpmp_mode_name(KPMP_MODE_KAPPA_FIRST), "kappa-first");
    kpmp_mode back = KPMP_MODE_KAPPA;
    assert_int_equal(kpmp_mode_from_name("kappa-first", &back), KPMP_OK);
    assert_int_equal(back, KPMP_MODE_KAPPA_FIRST);
    kpmp_state_destroy(state);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_winner_is_its_own_mode_and_seed_alone),
        cmocka_unit_test(test_a_start_kappa_refuses_is_planned_in_plain_mode),
        cmocka_unit_test(test_one_search_calls_refuse_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
