/* Every OMPL control planner gets the kappa control range: each one samples
 * controls through a different call (SST with no state at all), and each
 * must plan with it, in both modes, through the C ABI. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

typedef struct
{
    const char *name;
    int must_solve; /* within the limit below, with seed 1 */
} planner_case;

static const planner_case kPlanners[] = {
    {"kpiece", 1}, {"rrt", 1}, {"sycloprrt", 1}, {"syclopest", 0}, {"est", 0}, {"pdst", 0}, {"sst", 0},
};

static kpmp_scene *scene;

static int load(void **state)
{
    (void)state;
    return kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")) == KPMP_OK ? 0 : -1;
}

static int unload(void **state)
{
    (void)state;
    kpmp_scene_destroy(scene);
    return 0;
}

static void run_planner(const planner_case *c, kpmp_mode mode)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = c->name;
    def.mode = mode;
    def.seed = 1;
    def.time_limit_s = c->must_solve ? 30.0 : 3.0;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_solution *s = NULL;
    if (kpmp_planner_solve(planner, &s) != KPMP_OK)
        fail_msg("%s: %s", c->name, kpmp_last_error());
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(s, &m), KPMP_OK);
    assert_string_equal(kpmp_solution_planner(s), c->name);
    assert_true(m.propagations > 0);
    assert_true(m.tree_states > 0);
    if (c->must_solve && !(m.exact && m.replay_ok))
        fail_msg("%s in %s mode: exact %d, replay_ok %d", c->name, mode == KPMP_MODE_KAPPA ? "kappa" : "plain",
                 m.exact, m.replay_ok);
    /* Whatever it returned replays exactly, and every step's force lies in
     * the range the reasoning gave for that step. */
    if (m.solved || m.approximate)
    {
        assert_true(m.replay_max_error == 0.0);
        for (size_t i = 0; i < m.path_steps; ++i)
        {
            kpmp_step_info st;
            st.struct_size = sizeof st;
            assert_int_equal(kpmp_solution_step(s, i, &st), KPMP_OK);
            const double f = hypot(st.force_x, st.force_y);
            assert_true(f >= st.range_min - 1e-9 && f <= st.range_max + 1e-9);
            assert_true(mode == KPMP_MODE_KAPPA ? st.location != KPMP_LOCATION_PLAIN
                                                : st.location == KPMP_LOCATION_PLAIN);
        }
    }
    kpmp_solution_destroy(s);
    kpmp_planner_destroy(planner);
}

static void test_every_planner_in_kappa_mode(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof kPlanners / sizeof kPlanners[0]; ++i)
        run_planner(&kPlanners[i], KPMP_MODE_KAPPA);
}

static void test_every_planner_in_plain_mode(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof kPlanners / sizeof kPlanners[0]; ++i)
        run_planner(&kPlanners[i], KPMP_MODE_PLAIN);
}

static void test_a_search_stopped_short_is_never_solved(void **state)
{
    (void)state;
    /* 40 propagation steps reach nowhere near the goal, 7 m away: every planner must
     * say so (approximate, or nothing), whatever status OMPL returns (SyCLoP
     * returns EXACT_SOLUTION for its best-so-far path). */
    for (size_t i = 0; i < sizeof kPlanners / sizeof kPlanners[0]; ++i)
    {
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        def.planner = kPlanners[i].name;
        def.seed = 1;
        def.time_limit_s = 30.0;
        def.max_propagations = 40;
        kpmp_planner *planner = NULL;
        kpmp_solution *s = NULL;
        assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
        assert_int_equal(kpmp_planner_solve(planner, &s), KPMP_OK);
        kpmp_metrics m;
        m.struct_size = sizeof m;
        assert_int_equal(kpmp_solution_metrics(s, &m), KPMP_OK);
        if (m.solved || m.exact)
            fail_msg("%s: solved %d, exact %d with the goal %.2f m away", kPlanners[i].name, m.solved, m.exact,
                     m.goal_distance);
        if (m.path_steps > 0)
            assert_true(m.approximate && m.goal_distance > 0.3);
        kpmp_solution_destroy(s);
        kpmp_planner_destroy(planner);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_planner_in_kappa_mode),
        cmocka_unit_test(test_every_planner_in_plain_mode),
        cmocka_unit_test(test_a_search_stopped_short_is_never_solved),
    };
    return cmocka_run_group_tests(tests, load, unload);
}
