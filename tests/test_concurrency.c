/* Concurrent planning: several planners started at the same instant on
 * several threads, again and again, on one shared scene and on different
 * scenes. Each result must equal, bit for bit, the same plan made alone: every
 * random stream a planner uses is seeded from its own seed, whatever other
 * threads construct. Runs are ended by the work budget (a propagation count),
 * not by time, so the comparison holds on any machine and under
 * ThreadSanitizer (scripts/sanitize.sh thread runs this test there). */
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

enum { kThreads = 4, kRounds = 3 };
static const size_t kBudget = 3000; /* propagation steps per run */

typedef struct
{
    const kpmp_scene *scene;
    const char *planner;
    kpmp_mode mode;
    uint32_t seed;
    pthread_barrier_t *start; /* NULL: run at once */
    int ok;
    kpmp_metrics metrics;
    uint64_t path_hash; /* every robot and object pose along the path */
} job;

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; ++i)
        h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

static void *plan_job(void *arg)
{
    job *j = arg;
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = j->planner;
    def.mode = j->mode;
    def.seed = j->seed;
    def.time_limit_s = 3600; /* the budget ends every run long before */
    def.max_propagations = kBudget;
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    j->ok = kpmp_planner_create(&planner, j->scene, &def) == KPMP_OK;
    if (j->start)
        pthread_barrier_wait(j->start); /* construction and search start together */
    j->ok = j->ok && kpmp_planner_solve(planner, &solution) == KPMP_OK;
    if (j->ok)
    {
        j->metrics.struct_size = sizeof j->metrics;
        kpmp_solution_metrics(solution, &j->metrics);
        uint64_t h = 1469598103934665603ull;
        const size_t objects = kpmp_scene_object_count(j->scene);
        for (size_t s = 0; s <= j->metrics.path_steps; ++s)
        {
            kpmp_pose p;
            kpmp_solution_robot_pose(solution, s, &p);
            h = fnv1a(h, &p, sizeof p);
            for (size_t o = 0; o < objects; ++o)
            {
                kpmp_solution_object_pose(solution, s, o, &p);
                h = fnv1a(h, &p, sizeof p);
            }
        }
        j->path_hash = h;
    }
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    return NULL;
}

static void run_together(job *jobs, int n)
{
    pthread_barrier_t start;
    assert_int_equal(pthread_barrier_init(&start, NULL, (unsigned)n), 0);
    pthread_t threads[kThreads];
    for (int i = 0; i < n; ++i)
    {
        jobs[i].start = &start;
        assert_int_equal(pthread_create(&threads[i], NULL, plan_job, &jobs[i]), 0);
    }
    for (int i = 0; i < n; ++i)
        pthread_join(threads[i], NULL);
    pthread_barrier_destroy(&start);
}

static void assert_same(const job *together, const job *alone)
{
    assert_true(together->ok && alone->ok);
    assert_int_equal(together->metrics.exact, alone->metrics.exact);
    assert_int_equal(together->metrics.path_steps, alone->metrics.path_steps);
    assert_int_equal(together->metrics.tree_states, alone->metrics.tree_states);
    assert_int_equal(together->metrics.propagations, alone->metrics.propagations);
    assert_memory_equal(&together->metrics.power, &alone->metrics.power, sizeof(double));
    assert_true(together->path_hash == alone->path_hash);
}

/* Each of `n` jobs alone first, then all of them together, kRounds times. */
static void check_against_alone(job *jobs, int n)
{
    job alone[kThreads];
    for (int i = 0; i < n; ++i)
    {
        alone[i] = jobs[i];
        alone[i].start = NULL;
        plan_job(&alone[i]);
        assert_true(alone[i].ok);
        assert_int_equal(alone[i].metrics.propagations >= kBudget || alone[i].metrics.exact, 1);
    }
    for (int round = 0; round < kRounds; ++round)
    {
        job together[kThreads];
        memcpy(together, jobs, sizeof(job) * (size_t)n);
        run_together(together, n);
        for (int i = 0; i < n; ++i)
            assert_same(&together[i], &alone[i]);
    }
}

static void test_planners_started_together_on_one_scene(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    /* Different planners draw different OMPL streams (planner, samplers, goal,
     * SyCLoP's region picker): each kind must be independent of the others. */
    job jobs[kThreads] = {
        {scene, "kpiece", KPMP_MODE_KAPPA, 1, NULL, 0, {0}, 0},
        {scene, "rrt", KPMP_MODE_PLAIN, 1, NULL, 0, {0}, 0},
        {scene, "sycloprrt", KPMP_MODE_KAPPA, 2, NULL, 0, {0}, 0},
        {scene, "kpiece", KPMP_MODE_KAPPA, 2, NULL, 0, {0}, 0},
    };
    check_against_alone(jobs, kThreads);
    kpmp_scene_destroy(scene);
}

static void test_planners_started_together_on_different_scenes(void **state)
{
    (void)state;
    kpmp_scene *holonomic = NULL, *minimal = NULL;
    assert_int_equal(kpmp_scene_load_file(&holonomic, source_path("scenes/holonomic-push.json")), KPMP_OK);
    assert_int_equal(kpmp_scene_load_string(&minimal, kMinimalScene, strlen(kMinimalScene), NULL), KPMP_OK);
    job jobs[2] = {
        {holonomic, "est", KPMP_MODE_KAPPA, 3, NULL, 0, {0}, 0},
        {minimal, "sst", KPMP_MODE_KAPPA, 3, NULL, 0, {0}, 0},
    };
    check_against_alone(jobs, 2);
    kpmp_scene_destroy(holonomic);
    kpmp_scene_destroy(minimal);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_planners_started_together_on_one_scene),
        cmocka_unit_test(test_planners_started_together_on_different_scenes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
