/* A user's program: plans a scene through the installed libkpmp, using only
 * the public header. Build it with find_package(kpmp) (CMakeLists.txt here)
 * or: cc plan.c $(pkg-config --cflags --libs kpmp) */
#include <stdio.h>

#include <kpmp/kpmp.h>

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        fprintf(stderr, "usage: %s SCENE.json\n", argv[0]);
        return 2;
    }
    kpmp_scene *scene = NULL;
    if (kpmp_scene_load_file(&scene, argv[1]) != KPMP_OK)
    {
        fprintf(stderr, "%s\n", kpmp_last_error());
        return 2;
    }
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.mode = KPMP_MODE_KAPPA;
    def.seed = 1;
    def.time_limit_s = 30;
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    int code = 2;
    if (kpmp_planner_create(&planner, scene, &def) == KPMP_OK && kpmp_planner_solve(planner, &solution) == KPMP_OK)
    {
        kpmp_metrics m = {.struct_size = sizeof m};
        kpmp_solution_metrics(solution, &m);
        printf("%s: %s, %zu steps, power %.1f W, replay %s\n", kpmp_scene_name(scene),
               m.exact ? "solved" : "not solved", m.path_steps, m.power, m.replay_ok ? "ok" : "FAILED");
        code = m.exact ? 0 : 1;
    }
    else
        fprintf(stderr, "%s\n", kpmp_last_error());
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
    return code;
}
