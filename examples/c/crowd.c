/* A crowd of queries in one frame budget, as a game's path planner serves its
 * agents: several goals for one scene, each a kpmp query, advanced round-robin
 * within a shared work budget per frame until every query has ended.
 *
 *   crowd SCENE.json [QUERIES] [PROPAGATIONS_PER_FRAME]
 *
 * A work budget (propagation steps) keeps the run the same on any machine; a
 * game would give kpmp_query_advance milliseconds instead. */
#include <stdio.h>
#include <stdlib.h>

#include <kpmp/kpmp.h>

#define MAX_QUERIES 16

static int fail(const char *what)
{
    fprintf(stderr, "crowd: %s: %s\n", what, kpmp_last_error());
    return 2;
}

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        fprintf(stderr, "usage: crowd SCENE.json [QUERIES] [PROPAGATIONS_PER_FRAME]\n");
        return 2;
    }
    const int n = argc > 2 ? atoi(argv[2]) : 4;
    const size_t per_frame = argc > 3 ? (size_t)atoll(argv[3]) : 2000;
    if (n < 1 || n > MAX_QUERIES || per_frame < (size_t)n)
    {
        fprintf(stderr, "crowd: 1 to %d queries, and at least one propagation each a frame\n", MAX_QUERIES);
        return 2;
    }
    kpmp_scene *scene = NULL;
    if (kpmp_scene_load_file(&scene, argv[1]) != KPMP_OK)
        return fail("scene");
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.max_propagations = 200000; /* each query's own work budget */
    kpmp_planner *planner = NULL;
    if (kpmp_planner_create(&planner, scene, &def) != KPMP_OK)
        return fail("planner");

    /* The scene's goal moved a little for each agent, from the scene's start. */
    kpmp_goal base = {.struct_size = sizeof base};
    kpmp_scene_goal(scene, &base);
    kpmp_query *queries[MAX_QUERIES] = {0};
    kpmp_query_status status[MAX_QUERIES];
    for (int q = 0; q < n; ++q)
    {
        kpmp_goal goal = base;
        goal.y += 0.1 * (q - n / 2);
        if (kpmp_query_begin(&queries[q], planner, NULL, &goal) != KPMP_OK)
            return fail("query");
        status[q] = KPMP_QUERY_RUNNING;
    }
    kpmp_planner_destroy(planner); /* each query keeps what it needs */

    int frames = 0, running = n, next = 0;
    while (running > 0)
    {
        /* One frame: the budget shared by the queries still running, starting where the last frame stopped. */
        const size_t share = per_frame / (size_t)running;
        for (int served = 0, seen = 0; seen < n && served < running; ++seen, next = (next + 1) % n)
        {
            if (status[next] != KPMP_QUERY_RUNNING)
                continue;
            if (kpmp_query_advance(queries[next], share, 0.0, &status[next]) != KPMP_OK)
                return fail("advance");
            ++served;
        }
        running = 0;
        for (int q = 0; q < n; ++q)
            running += status[q] == KPMP_QUERY_RUNNING;
        ++frames;
    }
    int solved = 0;
    for (int q = 0; q < n; ++q)
    {
        kpmp_solution *s = NULL;
        if (kpmp_query_finish(queries[q], &s) != KPMP_OK)
            return fail("finish");
        kpmp_metrics m = {.struct_size = sizeof m};
        kpmp_solution_metrics(s, &m);
        printf("query %d: %s, %zu steps, %zu propagations, power %.2f W\n", q, m.solved ? "solved" : "not solved",
               m.path_steps, m.propagations, m.power);
        solved += m.solved;
        kpmp_solution_destroy(s);
        kpmp_query_destroy(queries[q]);
    }
    printf("%d of %d queries solved in %d frames of %zu propagations\n", solved, n, frames, per_frame);
    kpmp_scene_destroy(scene);
    return solved == n ? 0 : 1;
}
