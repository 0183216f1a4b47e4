/* A host that exits with a query's search still running on kpmp's threads: one it destroyed a
 * moment before (the search unwinds in the background) or one it never destroyed. Exit must be
 * clean and prompt either way: the searches are stopped and awaited before OMPL's own statics
 * are destroyed (session/exit_drain.hpp). Each case runs in child processes, 12 times. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

/* In the child: plans one slice of car-push (of `propagations`, or of 0.2 ms when 0: the worker
 * may then be anywhere, a planner's setup included), then destroys the query (or not) and exits. */
static void plan_a_slice_and_exit(size_t propagations, int destroy)
{
    kpmp_scene *scene = NULL;
    if (kpmp_scene_load_file(&scene, source_path("scenes/car-push.json")) != KPMP_OK)
        _exit(3);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.seed = 1;
    def.time_limit_s = 600.0;
    kpmp_planner *planner = NULL;
    kpmp_query *query = NULL;
    kpmp_query_status status;
    if (kpmp_planner_create(&planner, scene, &def) != KPMP_OK || kpmp_query_begin(&query, planner, NULL, NULL) != KPMP_OK ||
        kpmp_query_advance(query, propagations, propagations ? 0.0 : 0.2, &status) != KPMP_OK)
        _exit(4);
    if (destroy)
        kpmp_query_destroy(query);
    exit(0); /* static destructors and atexit handlers run, the search still unwinding or running */
}

static void exits_cleanly(size_t propagations, int destroy)
{
    for (int k = 0; k < 12; ++k)
    {
        const time_t began = time(NULL);
        const pid_t child = fork();
        assert_true(child >= 0);
        if (child == 0)
            plan_a_slice_and_exit(propagations, destroy);
        int status = 0;
        assert_int_equal(waitpid(child, &status, 0), child);
        assert_true(WIFEXITED(status)); /* no crash at exit */
        assert_int_equal(WEXITSTATUS(status), 0);
        assert_true(time(NULL) - began < 30); /* a search of 600 s was stopped, not awaited */
    }
}

static void test_exit_after_destroying_a_running_query(void **state)
{
    (void)state;
    exits_cleanly(200, 1);
    exits_cleanly(0, 1);
}

static void test_exit_with_a_query_never_destroyed(void **state)
{
    (void)state;
    exits_cleanly(200, 0);
    exits_cleanly(0, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exit_after_destroying_a_running_query),
        cmocka_unit_test(test_exit_with_a_query_never_destroyed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
