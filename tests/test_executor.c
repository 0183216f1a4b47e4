/* The kernel's closed loop through the C ABI (kpmp_executor). The host's world here is an
 * ideal one, the plan's own states: each executed plan step takes it to the state the plan
 * has after that step, and while the loop waits for rest it stands still. Undisturbed, the
 * loop plans once and reaches the goal; with the robot carried back part-way, its check of the
 * rest of the plan fails, it waits for rest, plans again from the world as it is, and still
 * reaches the goal. */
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

/* A KPIECE1 planner, seed 1, on a bundled scene, under a work budget. */
static kpmp_planner *planner_on(const char *scene_file, size_t max_propagations, kpmp_scene **scene)
{
    assert_int_equal(kpmp_scene_load_file(scene, source_path(scene_file)), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.seed = 1;
    def.time_limit_s = 600.0;
    def.max_propagations = max_propagations;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, *scene, &def), KPMP_OK);
    return planner;
}

static kpmp_planner *holonomic_planner(kpmp_scene **scene)
{
    return planner_on("scenes/holonomic-push.json", 60000, scene);
}

/* A loop from `start` (NULL: the scene's) under a work budget: the same run on any machine. */
static kpmp_executor *work_budget_executor(const kpmp_planner *planner, const kpmp_state *start)
{
    kpmp_executor_def def;
    kpmp_executor_def_init(&def);
    def.budget_ms = 0.0;
    def.budget_propagations = 2000;
    kpmp_executor *executor = NULL;
    assert_int_equal(kpmp_executor_create(&executor, planner, start, NULL, &def), KPMP_OK);
    return executor;
}

/* One step of the loop from `world`: false once it has reached the goal or failed. */
static int step_on(kpmp_executor *executor, const kpmp_state *world, kpmp_command *c)
{
    c->struct_size = sizeof *c;
    assert_int_equal(kpmp_executor_step(executor, world, c), KPMP_OK);
    return c->phase != KPMP_EXECUTOR_REACHED && c->phase != KPMP_EXECUTOR_FAILED;
}

/* Runs the loop to its end in the ideal world; `kick_at` > 0: at that share of the first plan,
 * the robot is carried 1 m back (-x), at rest, and stays behind the plan until the loop plans again. Returns the final phase; `replans` the plans made again. */
static kpmp_executor_phase run(double kick_at, size_t *replans)
{
    kpmp_scene *scene = NULL;
    kpmp_planner *planner = holonomic_planner(&scene);
    kpmp_executor *executor = work_budget_executor(planner, NULL);
    kpmp_state *world = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &world), KPMP_OK);
    kpmp_solution *plan = NULL;
    size_t plan_replans = (size_t)-1, first_plan_steps = 0;
    int kicked = 0;
    double carried = 0.0;
    kpmp_command c = {.struct_size = sizeof c};
    for (int call = 0; call < 200000 && step_on(executor, world, &c); ++call)
    {
        if (c.phase == KPMP_EXECUTOR_WAITING)
        {
            /* The world comes to rest where it is. */
            kpmp_pose p;
            assert_int_equal(kpmp_state_robot(world, &p, NULL), KPMP_OK);
            assert_int_equal(kpmp_state_set_robot(world, &p, NULL), KPMP_OK);
            for (size_t i = 0; i < kpmp_state_object_count(world); ++i)
            {
                assert_int_equal(kpmp_state_object(world, i, &p, NULL, NULL), KPMP_OK);
                assert_int_equal(kpmp_state_set_object(world, i, &p, NULL), KPMP_OK);
            }
            continue;
        }
        if (c.phase != KPMP_EXECUTOR_EXECUTING)
            continue;
        if (c.replans != plan_replans)  /* a new plan: the world follows it from here */
        {
            carried = 0.0;
            kpmp_solution_destroy(plan);
            assert_int_equal(kpmp_executor_plan(executor, &plan), KPMP_OK);
            plan_replans = c.replans;
            if (!first_plan_steps)
                first_plan_steps = kpmp_solution_step_count(plan);
        }
        /* The command is the plan's step. */
        kpmp_step_info info = {.struct_size = sizeof info};
        assert_int_equal(kpmp_solution_step(plan, c.plan_step, &info), KPMP_OK);
        assert_true(c.force_x == info.force_x && c.force_y == info.force_y);
        /* The ideal world: at the end of this plan step it is where the plan says. */
        kpmp_state_destroy(world);
        world = NULL;
        assert_int_equal(kpmp_state_from_solution(plan, c.plan_step + 1, &world), KPMP_OK);
        if (kick_at > 0.0 && !kicked && c.plan_step >= (size_t)(kick_at * (double)first_plan_steps))
        {
            carried = 1.0;  /* from now on the robot is 1 m behind where the plan has it */
            kicked = 1;
        }
        if (carried > 0.0)
        {
            kpmp_pose r;
            assert_int_equal(kpmp_state_robot(world, &r, NULL), KPMP_OK);
            r.x -= carried;
            assert_int_equal(kpmp_state_set_robot(world, &r, NULL), KPMP_OK);
        }
    }
    *replans = c.replans;
    if (c.phase != KPMP_EXECUTOR_REACHED)
        fprintf(stderr, "the loop ended %d after %zu replans: %s\n", (int)c.phase, c.replans,
                kpmp_executor_problem(executor));
    kpmp_solution_destroy(plan);
    kpmp_state_destroy(world);
    kpmp_executor_destroy(executor);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
    return c.phase;
}

static void test_an_undisturbed_plan_reaches_the_goal_without_replanning(void **unused)
{
    (void)unused;
    size_t replans = 99;
    assert_int_equal(run(0.0, &replans), KPMP_EXECUTOR_REACHED);
    assert_int_equal(replans, 0);
}

static void test_a_robot_carried_back_plans_again_and_still_arrives(void **unused)
{
    (void)unused;
    size_t replans = 0;
    assert_int_equal(run(0.4, &replans), KPMP_EXECUTOR_REACHED);
    assert_true(replans >= 1);
}

/* A start no mode accepts, through the C ABI: the disc (radius 0.2 m) 4 mm from wall_west (x in
 * [0, 0.2]), inside the skins. The loop says BACKING_OFF, idle while it seeks a way out, then
 * pushes east; the ideal world here carries the disc 1 cm east for each Box2D step of that push.
 * Then it plans, executes and arrives, with one back-off counted. */
static void test_a_start_against_a_wall_is_backed_off(void **unused)
{
    (void)unused;
    kpmp_scene *scene = NULL;
    kpmp_planner *planner = holonomic_planner(&scene);
    kpmp_state *world = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &world), KPMP_OK);
    kpmp_pose p = {0.2 + 0.2 + 0.004, 3.0, 0.0};
    assert_int_equal(kpmp_state_set_robot(world, &p, NULL), KPMP_OK);
    kpmp_executor *executor = work_budget_executor(planner, world);
    kpmp_solution *plan = NULL;
    size_t plan_replans = (size_t)-1, idle_while_seeking = 0, pushes = 0;
    kpmp_command c = {.struct_size = sizeof c};
    for (int call = 0; call < 200000 && step_on(executor, world, &c); ++call)
    {
        if (c.phase == KPMP_EXECUTOR_BACKING_OFF)
        {
            if (c.force_x == 0.0 && c.force_y == 0.0)
                ++idle_while_seeking;
            else
            {
                assert_true(c.force_x > 0.0); /* away from the wall */
                ++pushes;
                assert_int_equal(kpmp_state_robot(world, &p, NULL), KPMP_OK);
                p.x += 0.01;
                assert_int_equal(kpmp_state_set_robot(world, &p, NULL), KPMP_OK);
            }
            continue;
        }
        if (c.phase != KPMP_EXECUTOR_EXECUTING)
            continue;
        if (c.replans != plan_replans)
        {
            kpmp_solution_destroy(plan);
            assert_int_equal(kpmp_executor_plan(executor, &plan), KPMP_OK);
            plan_replans = c.replans;
        }
        kpmp_state_destroy(world);
        world = NULL;
        assert_int_equal(kpmp_state_from_solution(plan, c.plan_step + 1, &world), KPMP_OK);
    }
    if (c.phase != KPMP_EXECUTOR_REACHED)
        fprintf(stderr, "the loop ended %d: %s\n", (int)c.phase, kpmp_executor_problem(executor));
    assert_int_equal(c.phase, KPMP_EXECUTOR_REACHED);
    assert_int_equal(c.back_offs, 1);
    assert_true(idle_while_seeking > 0 && pushes > 0);
    kpmp_solution_destroy(plan);
    kpmp_state_destroy(world);
    kpmp_executor_destroy(executor);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

/* Feedback about the plan's motion, for the arm (track_frequency): the command for the second Box2D
 * step of the plan's first step, from the plan's first state with the elbow (joint 1) moved by
 * `elbow_offset`. */
static kpmp_command arm_command_from(double elbow_offset, double track_frequency, int open_loop)
{
    kpmp_scene *scene = NULL;
    kpmp_planner *planner = planner_on("scenes/arm-push.json", 200000, &scene);
    kpmp_executor_def def;
    kpmp_executor_def_init(&def);
    def.budget_ms = 0.0;
    def.budget_propagations = 2000;
    def.track_frequency = track_frequency;
    def.open_loop = open_loop;
    kpmp_executor *executor = NULL;
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &def), KPMP_OK);
    kpmp_state *world = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &world), KPMP_OK);
    kpmp_command c = {.struct_size = sizeof c};
    for (int call = 0; call < 100000 && c.phase != KPMP_EXECUTOR_EXECUTING; ++call)
        assert_true(step_on(executor, world, &c));
    assert_int_equal(c.phase, KPMP_EXECUTOR_EXECUTING);
    /* The first Box2D step of plan step 0 is done; the next call is its second, from the plan's
     * state 0 with the elbow moved by `elbow_offset`. */
    kpmp_solution *plan = NULL;
    assert_int_equal(kpmp_executor_plan(executor, &plan), KPMP_OK);
    kpmp_state_destroy(world);
    world = NULL;
    assert_int_equal(kpmp_state_from_solution(plan, 0, &world), KPMP_OK);
    double q[8], dq[8];
    size_t n = 0;
    assert_int_equal(kpmp_state_joints(world, q, dq, 8, &n), KPMP_OK);
    assert_int_equal(n, 3);
    q[1] += elbow_offset;
    assert_int_equal(kpmp_state_set_joints(world, q, dq, n), KPMP_OK);
    assert_true(step_on(executor, world, &c));
    assert_int_equal(c.phase, KPMP_EXECUTOR_EXECUTING);
    assert_int_equal(c.plan_step, 0);
    kpmp_solution_destroy(plan);
    kpmp_state_destroy(world);
    kpmp_executor_destroy(executor);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
    return c;
}

static void test_the_arm_is_pulled_back_towards_its_plan(void **unused)
{
    (void)unused;
    kpmp_executor_def def;
    kpmp_executor_def_init(&def);
    assert_true(def.track_frequency > 0.0); /* on by default */
    /* With no feedback, and open loop whatever the setting, the offset changes nothing. */
    const kpmp_command plain = arm_command_from(0.0, 0.0, 0);
    const kpmp_command untracked = arm_command_from(0.02, 0.0, 0);
    const kpmp_command open = arm_command_from(0.02, def.track_frequency, 1);
    assert_int_equal(plain.torque_count, 3);
    for (size_t i = 0; i < 3; ++i)
        assert_true(untracked.torques[i] == plain.torques[i] && open.torques[i] == plain.torques[i]);
    const kpmp_command on_plan = arm_command_from(0.0, def.track_frequency, 0);
    const kpmp_command past = arm_command_from(0.02, def.track_frequency, 0);
    const kpmp_command short_of = arm_command_from(-0.02, def.track_frequency, 0);
    /* The elbow's correction is I (w^2 e + 2 w de/dt), and its inertia about its axis does not
     * depend on its own angle: moving it either way changes its torque by the same amount, opposite
     * in sign, against the offset. */
    const double pulled = past.torques[1] - on_plan.torques[1], pushed = short_of.torques[1] - on_plan.torques[1];
    assert_true(pulled < -0.01 && pushed > 0.01);
    assert_true(fabs(pulled + pushed) < 1e-9);
}

static void test_bad_settings_are_named(void **unused)
{
    (void)unused;
    kpmp_scene *scene = NULL;
    kpmp_planner *planner = holonomic_planner(&scene);
    kpmp_executor_def def;
    kpmp_executor_def_init(&def);
    assert_true(def.budget_ms == 4.0 && def.check_every == 1 && def.max_replans == 30 && def.aim == 1.0);
    kpmp_executor *executor = NULL;
    def.budget_ms = 0.0;
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "budget_ms, budget_propagations: both 0"));
    assert_null(executor);
    kpmp_executor_def_init(&def);
    def.aim = 1.5;
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "aim:"));
    kpmp_executor_def_init(&def);
    def.track_frequency = -1.0;
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "track_frequency:"));
    def.track_frequency = 31.0; /* above half of 60 Box2D steps a second */
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &def), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "half the scene's Box2D steps a second"));
    kpmp_executor_def_init(&def);
    def.struct_size = 3;
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &def), KPMP_E_STRUCT_SIZE);
    kpmp_executor_def_init(&def);
    assert_int_equal(kpmp_executor_create(&executor, planner, NULL, NULL, &def), KPMP_OK);
    kpmp_solution *plan = NULL;
    assert_int_equal(kpmp_executor_plan(executor, &plan), KPMP_E_INVALID_ARGUMENT); /* none yet */
    /* A state of another load is refused. */
    kpmp_scene *other = NULL;
    assert_int_equal(kpmp_scene_load_file(&other, source_path("scenes/holonomic-push.json")), KPMP_OK);
    kpmp_state *foreign = NULL;
    assert_int_equal(kpmp_state_from_scene(other, &foreign), KPMP_OK);
    kpmp_command c = {.struct_size = sizeof c};
    assert_int_equal(kpmp_executor_step(executor, foreign, &c), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "measured"));
    kpmp_state_destroy(foreign);
    kpmp_scene_destroy(other);
    kpmp_executor_destroy(executor); /* mid-planning: returns at once */
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_an_undisturbed_plan_reaches_the_goal_without_replanning),
        cmocka_unit_test(test_a_robot_carried_back_plans_again_and_still_arrives),
        cmocka_unit_test(test_a_start_against_a_wall_is_backed_off),
        cmocka_unit_test(test_the_arm_is_pulled_back_towards_its_plan),
        cmocka_unit_test(test_bad_settings_are_named),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
