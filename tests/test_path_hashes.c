/* Planned paths are pinned: every bundled scene, KPIECE1 and RRT, both modes,
 * seeds 1 to 3, each run ended by a work budget (so the result is the same on
 * any machine), hashed over every state of every body and every step's
 * force, range, location and power. A change that alters a path must change
 * the table below on purpose: run with KPMP_PRINT_HASHES=1 to print it. */
#include <inttypes.h>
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

static const size_t kBudget = 20000; /* propagation steps per plan */

typedef struct
{
    const char *scene, *planner;
    kpmp_mode mode;
    uint32_t seed;
    uint64_t hash;
} pinned;

static const pinned kPinned[] = {
#include "path_hashes.inc"
};

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; ++i)
        h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

static uint64_t plan_hash(const kpmp_scene *scene, const char *planner_name, kpmp_mode mode, uint32_t seed)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = planner_name;
    def.mode = mode;
    def.seed = seed;
    def.time_limit_s = 3600;
    def.max_propagations = kBudget;
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_metrics m = {.struct_size = sizeof m};
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    if (m.solved || m.approximate)
        assert_true(m.replay_ok);
    uint64_t h = 1469598103934665603ull;
    h = fnv1a(h, &m.exact, sizeof m.exact);
    const size_t bodies = kpmp_solution_robot_body_count(solution), objects = kpmp_scene_object_count(scene);
    for (size_t s = 0; s <= m.path_steps; ++s)
    {
        kpmp_pose p;
        for (size_t b = 0; b < bodies; ++b)
        {
            assert_int_equal(kpmp_solution_robot_body_pose(solution, s, b, &p), KPMP_OK);
            h = fnv1a(h, &p, sizeof p);
        }
        for (size_t o = 0; o < objects; ++o)
        {
            assert_int_equal(kpmp_solution_object_pose(solution, s, o, &p), KPMP_OK);
            h = fnv1a(h, &p, sizeof p);
        }
    }
    for (size_t s = 0; s < m.path_steps; ++s)
    {
        kpmp_step_info st = {.struct_size = sizeof st};
        assert_int_equal(kpmp_solution_step(solution, s, &st), KPMP_OK);
        const double values[] = {st.force_x, st.force_y, st.range_min, st.range_max, st.power};
        h = fnv1a(h, values, sizeof values);
        h = fnv1a(h, &st.location, sizeof st.location);
        h = fnv1a(h, &st.contact_object, sizeof st.contact_object);
    }
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    return h;
}

static void test_bundled_scene_paths_are_pinned(void **state)
{
    (void)state;
    static const char *scenes[] = {"holonomic-push", "car-push", "arm-push",
                                   "place/crate-plate", "place/cart-bay", "place/box-mark"};
    static const char *planners[] = {"kpiece", "rrt"};
    const int print = getenv("KPMP_PRINT_HASHES") != NULL;
    size_t next = 0, mismatches = 0;
    for (size_t sc = 0; sc < sizeof scenes / sizeof scenes[0]; ++sc)
    {
        char path[256];
        snprintf(path, sizeof path, "scenes/%s.json", scenes[sc]);
        kpmp_scene *scene = NULL;
        assert_int_equal(kpmp_scene_load_file(&scene, source_path(path)), KPMP_OK);
        for (size_t p = 0; p < 2; ++p)
            for (int mode = KPMP_MODE_KAPPA; mode <= KPMP_MODE_PLAIN; ++mode)
                for (uint32_t seed = 1; seed <= 3; ++seed)
                {
                    const uint64_t h = plan_hash(scene, planners[p], (kpmp_mode)mode, seed);
                    if (print)
                        printf("    {\"%s\", \"%s\", %s, %" PRIu32 ", 0x%016" PRIx64 "ull},\n", scenes[sc],
                               planners[p], mode == KPMP_MODE_KAPPA ? "KPMP_MODE_KAPPA" : "KPMP_MODE_PLAIN", seed, h);
                    else
                    {
                        assert_true(next < sizeof kPinned / sizeof kPinned[0]);
                        const pinned *e = &kPinned[next];
                        assert_string_equal(e->scene, scenes[sc]);
                        assert_string_equal(e->planner, planners[p]);
                        assert_int_equal(e->mode, mode);
                        assert_int_equal(e->seed, seed);
                        if (e->hash != h)
                        {
                            ++mismatches;
                            fprintf(stderr, "path changed: %s %s %s seed %" PRIu32 ": 0x%016" PRIx64 " is now 0x%016" PRIx64 "\n",
                                    e->scene, e->planner, mode == KPMP_MODE_KAPPA ? "kappa" : "plain", seed, e->hash, h);
                        }
                    }
                    ++next;
                }
        kpmp_scene_destroy(scene);
    }
    if (!print)
        assert_int_equal(next, sizeof kPinned / sizeof kPinned[0]);
    assert_int_equal(mismatches, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_scene_paths_are_pinned),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
