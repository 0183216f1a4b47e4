/* A live world through the C ABI: states read and edited, goals set at run
 * time, scenes derived from them (the same plans as the scene file written
 * with that state and goal), queries in slices (the same path as one solve),
 * and the rest of a plan checked from a measured state. */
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

static kpmp_scene *load(const char *name)
{
    char path[256];
    snprintf(path, sizeof path, "scenes/%s.json", name);
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path(path)), KPMP_OK);
    return scene;
}

static kpmp_planner *planner_for(const kpmp_scene *scene, kpmp_mode mode, size_t budget)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.mode = mode;
    def.seed = 3;
    def.time_limit_s = 600.0; /* the work budget ends every solve: the same on any machine */
    def.max_propagations = budget;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    return planner;
}

static kpmp_solution *solve(const kpmp_scene *scene, kpmp_mode mode, size_t budget)
{
    kpmp_planner *planner = planner_for(scene, mode, budget);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_planner_destroy(planner);
    return solution;
}

static void move_object(kpmp_state *state, size_t index, double dx, double dy, double dtheta)
{
    kpmp_pose p;
    assert_int_equal(kpmp_state_object(state, index, &p, NULL, NULL), KPMP_OK);
    p.x += dx;
    p.y += dy;
    p.theta += dtheta;
    assert_int_equal(kpmp_state_set_object(state, index, &p, NULL), KPMP_OK);
}

/* Each bundled scene: the robot and two objects moved through the API, a new goal; the plan
 * from the derived scene equals the plan from the scene file written with that state and goal,
 * and a query from the same state and goal gives it too. */
static void plan_from_edited_state(const char *name, double robot_dx, double robot_dy, double goal_dx,
                                   double goal_dy)
{
    kpmp_scene *scene = load(name);
    kpmp_state *state = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &state), KPMP_OK);
    assert_int_equal(kpmp_state_object_count(state), kpmp_scene_object_count(scene));
    const size_t joints = kpmp_state_joint_count(state);
    kpmp_pose robot;
    assert_int_equal(kpmp_state_robot(state, &robot, NULL), KPMP_OK);
    if (strcmp(name, "arm-push") == 0)
    {
        /* An arm moves by its joints; its base is fixed. */
        double q[8], dq[8];
        size_t count = 0;
        assert_int_equal(kpmp_state_joints(state, q, dq, 8, &count), KPMP_OK);
        assert_int_equal(count, joints);
        q[0] += 0.1;
        q[1] -= 0.1;
        assert_int_equal(kpmp_state_set_joints(state, q, NULL, count), KPMP_OK);
        assert_int_equal(kpmp_state_set_robot(state, &robot, NULL), KPMP_E_INVALID_ARGUMENT);
        assert_non_null(strstr(kpmp_last_error(), "set its joints"));
    }
    else
    {
        robot.x += robot_dx;
        robot.y += robot_dy;
        const kpmp_twist v = {0.1, 0.0, 0.0};
        assert_int_equal(kpmp_state_set_robot(state, &robot, &v), KPMP_OK);
    }
    move_object(state, 0, 0.0, -0.05, 0.1);
    move_object(state, 1, 0.0, 0.05, -0.1);
    kpmp_goal goal = {.struct_size = sizeof goal};
    assert_int_equal(kpmp_scene_goal(scene, &goal), KPMP_OK);
    goal.x += goal_dx;
    goal.y += goal_dy;

    kpmp_scene *derived = NULL;
    assert_int_equal(kpmp_scene_derive(&derived, state, &goal), KPMP_OK);
    /* The derived scene starts where the state was set, as Box2D holds a body at rest there (on
     * its floats); a scene derived again from that start starts there, bit for bit. */
    kpmp_state *back = NULL, *again = NULL;
    assert_int_equal(kpmp_state_from_scene(derived, &back), KPMP_OK);
    kpmp_scene *rederived = NULL;
    assert_int_equal(kpmp_scene_derive(&rederived, back, &goal), KPMP_OK);
    assert_int_equal(kpmp_state_from_scene(rederived, &again), KPMP_OK);
    for (size_t i = 0; i < 2; ++i)
    {
        kpmp_pose set, got, got_again;
        assert_int_equal(kpmp_state_object(state, i, &set, NULL, NULL), KPMP_OK);
        assert_int_equal(kpmp_state_object(back, i, &got, NULL, NULL), KPMP_OK);
        assert_int_equal(kpmp_state_object(again, i, &got_again, NULL, NULL), KPMP_OK);
        assert_true(fabs(got.x - set.x) < 1e-6 && fabs(got.y - set.y) < 1e-6 && fabs(got.theta - set.theta) < 1e-6);
        assert_memory_equal(&got, &got_again, sizeof got);
    }
    kpmp_state_destroy(again);
    kpmp_scene_destroy(rederived);
    kpmp_goal derived_goal = {.struct_size = sizeof derived_goal};
    assert_int_equal(kpmp_scene_goal(derived, &derived_goal), KPMP_OK);
    assert_true(derived_goal.x == goal.x && derived_goal.y == goal.y);

    char *json = NULL;
    assert_int_equal(kpmp_scene_json(derived, &json), KPMP_OK);
    kpmp_scene *reloaded = NULL;
    assert_int_equal(kpmp_scene_load_string(&reloaded, json, strlen(json), NULL), KPMP_OK);
    kpmp_string_free(json);

    const size_t budget = 60000;
    kpmp_solution *from_state = solve(derived, KPMP_MODE_KAPPA, budget);
    kpmp_solution *from_file = solve(reloaded, KPMP_MODE_KAPPA, budget);
    kpmp_metrics m = {.struct_size = sizeof m};
    assert_int_equal(kpmp_solution_metrics(from_state, &m), KPMP_OK);
    assert_true(m.solved);
    assert_true(m.replay_ok);
    assert_same_path(from_state, from_file);

    /* A query on the scene's own planner, from the state to the goal. */
    kpmp_planner *planner = planner_for(scene, KPMP_MODE_KAPPA, budget);
    kpmp_query *query = NULL;
    assert_int_equal(kpmp_query_begin(&query, planner, state, &goal), KPMP_OK);
    kpmp_planner_destroy(planner); /* the query keeps what it needs */
    kpmp_solution *queried = NULL;
    assert_int_equal(kpmp_query_finish(query, &queried), KPMP_OK);
    assert_same_path(from_state, queried);

    kpmp_solution_destroy(queried);
    kpmp_query_destroy(query);
    kpmp_solution_destroy(from_state);
    kpmp_solution_destroy(from_file);
    kpmp_scene_destroy(reloaded);
    kpmp_state_destroy(back);
    kpmp_scene_destroy(derived);
    kpmp_state_destroy(state);
    kpmp_scene_destroy(scene);
}

static void test_holonomic_from_state(void **unused)
{
    (void)unused;
    plan_from_edited_state("holonomic-push", 0.3, 0.4, 0.2, -0.3);
}

static void test_car_from_state(void **unused)
{
    (void)unused;
    plan_from_edited_state("car-push", 0.3, -0.2, -0.3, 0.2);
}

static void test_arm_from_state(void **unused)
{
    (void)unused;
    plan_from_edited_state("arm-push", 0.0, 0.0, 0.02, 0.0);
}

/* Slices of 500 propagations give the path of one solve, every bundled scene, both modes. */
static void test_slices_equal_one_solve(void **unused)
{
    (void)unused;
    const char *names[] = {"holonomic-push", "car-push", "arm-push"};
    const kpmp_mode modes[] = {KPMP_MODE_KAPPA, KPMP_MODE_PLAIN};
    for (size_t n = 0; n < 3; ++n)
        for (size_t m = 0; m < 2; ++m)
        {
            kpmp_scene *scene = load(names[n]);
            const size_t budget = 40000;
            kpmp_solution *whole = solve(scene, modes[m], budget);
            kpmp_planner *planner = planner_for(scene, modes[m], budget);
            kpmp_query *query = NULL;
            assert_int_equal(kpmp_query_begin(&query, planner, NULL, NULL), KPMP_OK);
            kpmp_query_status status = KPMP_QUERY_RUNNING;
            size_t slices = 0;
            while (status == KPMP_QUERY_RUNNING)
            {
                assert_int_equal(kpmp_query_advance(query, 500, 0.0, &status), KPMP_OK);
                ++slices;
                assert_true(slices < 100000);
            }
            kpmp_metrics mw = {.struct_size = sizeof mw};
            assert_int_equal(kpmp_solution_metrics(whole, &mw), KPMP_OK);
            assert_int_equal(status, mw.solved ? KPMP_QUERY_SOLVED : KPMP_QUERY_FAILED);
            assert_true(slices > 1);
            kpmp_solution *sliced = NULL;
            assert_int_equal(kpmp_query_finish(query, &sliced), KPMP_OK);
            assert_same_path(whole, sliced);
            kpmp_metrics ms = {.struct_size = sizeof ms};
            assert_int_equal(kpmp_solution_metrics(sliced, &ms), KPMP_OK);
            assert_int_equal(ms.propagations, mw.propagations);
            /* Advancing a finished query reports its end again. */
            assert_int_equal(kpmp_query_advance(query, 500, 0.0, &status), KPMP_OK);
            assert_int_equal(status, mw.solved ? KPMP_QUERY_SOLVED : KPMP_QUERY_FAILED);
            kpmp_solution_destroy(sliced);
            kpmp_query_destroy(query);
            kpmp_planner_destroy(planner);
            kpmp_solution_destroy(whole);
            kpmp_scene_destroy(scene);
        }
}

/* Mid-search, the best path so far ends nearer the goal than the start and replays. */
static void test_best_path_so_far(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("car-push");
    kpmp_planner *planner = planner_for(scene, KPMP_MODE_KAPPA, 0);
    kpmp_query *query = NULL;
    kpmp_solution *best = NULL;
    assert_int_equal(kpmp_query_begin(&query, planner, NULL, NULL), KPMP_OK);
    assert_int_equal(kpmp_query_best(query, &best), KPMP_E_INVALID_ARGUMENT); /* nothing yet */
    kpmp_query_status status;
    assert_int_equal(kpmp_query_advance(query, 400, 0.0, &status), KPMP_OK);
    assert_int_equal(status, KPMP_QUERY_RUNNING);
    /* best never waits: a call asks the worker, which builds the path at its next pause (the one
     * before the first advance may have been answered at the end of that advance already). */
    if (kpmp_query_best(query, &best) == KPMP_OK)
        kpmp_solution_destroy(best);
    else
        assert_non_null(strstr(kpmp_last_error(), "ask again after the next advance"));
    assert_int_equal(kpmp_query_advance(query, 1, 0.0, &status), KPMP_OK);
    assert_int_equal(kpmp_query_best(query, &best), KPMP_OK);
    kpmp_metrics m = {.struct_size = sizeof m};
    assert_int_equal(kpmp_solution_metrics(best, &m), KPMP_OK);
    assert_false(m.solved);
    assert_true(m.approximate);
    assert_true(m.replay_ok);
    assert_true(kpmp_solution_step_count(best) > 0);
    kpmp_goal goal = {.struct_size = sizeof goal};
    assert_int_equal(kpmp_scene_goal(scene, &goal), KPMP_OK);
    kpmp_pose start;
    assert_int_equal(kpmp_solution_robot_pose(best, 0, &start), KPMP_OK);
    assert_true(m.goal_distance < hypot(goal.x - start.x, goal.y - start.y));
    kpmp_solution_destroy(best);
    /* Destroying a query mid-search stops it. */
    kpmp_query_destroy(query);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

static void expect_derive_error(kpmp_state *state, const kpmp_goal *goal, kpmp_status status, const char *field,
                                const char *words)
{
    kpmp_scene *derived = NULL;
    assert_int_equal(kpmp_scene_derive(&derived, state, goal), status);
    assert_null(derived);
    assert_non_null(strstr(kpmp_last_error(), field));
    assert_non_null(strstr(kpmp_last_error(), words));
    assert_int_equal(kpmp_state_validate(state, goal), status);
}

/* A state or goal a scene file could not have is refused with the scene file's field. */
static void test_bad_states_are_named(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("holonomic-push");
    kpmp_state *state = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &state), KPMP_OK);
    kpmp_state *s = NULL;

    assert_int_equal(kpmp_state_copy(state, &s), KPMP_OK);
    const kpmp_pose in_wall = {5.0, 3.0, 0.0}; /* barrier_middle */
    assert_int_equal(kpmp_state_set_object(s, 0, &in_wall, NULL), KPMP_OK);
    expect_derive_error(s, NULL, KPMP_E_SCENE, "movable[0].pose", "overlaps fixed object 'barrier_middle'");
    kpmp_state_destroy(s);

    assert_int_equal(kpmp_state_copy(state, &s), KPMP_OK);
    const kpmp_pose outside = {-3.0, 3.0, 0.0};
    assert_int_equal(kpmp_state_set_robot(s, &outside, NULL), KPMP_OK);
    expect_derive_error(s, NULL, KPMP_E_SCENE, "robot.start", "outside the workspace");
    const kpmp_pose nan_pose = {NAN, 3.0, 0.0};
    assert_int_equal(kpmp_state_set_robot(s, &nan_pose, NULL), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "pose->x"));
    const kpmp_twist spin = {0.0, 0.0, 1.0};
    const kpmp_pose fine = {1.5, 3.0, 0.0};
    assert_int_equal(kpmp_state_set_robot(s, &fine, &spin), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "does not rotate"));
    const kpmp_twist fast = {50.0, 0.0, 0.0};
    assert_int_equal(kpmp_state_set_robot(s, &fine, &fast), KPMP_OK);
    expect_derive_error(s, NULL, KPMP_E_SCENE, "robot.velocity", "must be in");
    kpmp_state_destroy(s);

    /* A goal attached to an object taken out of the world; a goal with no tolerance. */
    assert_int_equal(kpmp_state_copy(state, &s), KPMP_OK);
    assert_int_equal(kpmp_state_set_present(s, 0, 0), KPMP_OK);
    kpmp_goal goal = {.struct_size = sizeof goal};
    assert_int_equal(kpmp_scene_goal(scene, &goal), KPMP_OK);
    kpmp_object_info info = {.struct_size = sizeof info};
    assert_int_equal(kpmp_scene_object(scene, 0, &info), KPMP_OK);
    goal.object = info.name;
    goal.x = 0.4;
    goal.y = 0.0;
    expect_derive_error(s, &goal, KPMP_E_SCENE, "goal.object", "not a movable object in the world");
    goal.object = NULL;
    goal.x = 8.5;
    goal.y = 3.0;
    goal.tolerance = 0.0;
    expect_derive_error(s, &goal, KPMP_E_SCENE, "goal.tolerance", "must be in");
    kpmp_state_destroy(s);

    size_t count = 9;
    assert_int_equal(kpmp_state_joints(state, NULL, NULL, 0, &count), KPMP_OK);
    assert_int_equal(count, 0);
    const double q = 0.1;
    assert_int_equal(kpmp_state_set_joints(state, &q, NULL, 1), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "has 0 joints"));
    assert_int_equal(kpmp_state_set_present(state, 7, 0), KPMP_E_INDEX);

    /* A state of another scene (here another load of the same file) does not start a query of
     * this planner's scene: it would plan that other scene. */
    kpmp_scene *other = load("holonomic-push");
    kpmp_state *foreign = NULL;
    assert_int_equal(kpmp_state_from_scene(other, &foreign), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_query *query = NULL;
    assert_int_equal(kpmp_query_begin(&query, planner, foreign, NULL), KPMP_E_INVALID_ARGUMENT);
    assert_null(query);
    assert_non_null(strstr(kpmp_last_error(), "state: it belongs to scene 'holonomic-push' (another load), not to "
                                              "the planner's scene file"));
    assert_int_equal(kpmp_query_begin(&query, planner, state, NULL), KPMP_OK);
    kpmp_query_destroy(query);
    kpmp_planner_destroy(planner);
    kpmp_state_destroy(foreign);
    kpmp_scene_destroy(other);
    kpmp_state_destroy(state);
    kpmp_scene_destroy(scene);
}

/* kpmp_state_validate runs the planner's own start checks: a robot touching a cube outside its
 * mRegions (at its corner, turned across the touch) breaks kappa's rules, and validate says so and
 * that plain mode accepts it, as the first advance of a kappa query refuses it and a plain query
 * plans from it. */
static void test_validate_refuses_what_advance_would(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("holonomic-push");
    kpmp_state *state = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &state), KPMP_OK);
    touch_turned_cube_outside_regions(state);
    assert_int_equal(kpmp_state_validate(state, NULL), KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "robot.start: the start state is invalid in kappa mode: the robot "
                                              "touches 'blue_cube' outside its active mRegions (plain and "
                                              "plain-narrow modes accept it)"));
    for (int mode = KPMP_MODE_KAPPA; mode <= KPMP_MODE_PLAIN; ++mode)
    {
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        def.mode = (kpmp_mode)mode;
        def.max_propagations = 200;
        kpmp_planner *planner = NULL;
        assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
        kpmp_query *query = NULL;
        assert_int_equal(kpmp_query_begin(&query, planner, state, NULL), KPMP_OK);
        kpmp_query_status status = KPMP_QUERY_RUNNING;
        const kpmp_status st = kpmp_query_advance(query, 100, 0.0, &status);
        if (mode == KPMP_MODE_KAPPA)
        {
            assert_int_equal(st, KPMP_E_SCENE);
            assert_non_null(strstr(kpmp_last_error(), "invalid in kappa mode: the robot touches 'blue_cube' outside"));
        }
        else
            assert_int_equal(st, KPMP_OK);
        kpmp_query_destroy(query);
        kpmp_planner_destroy(planner);
    }
    kpmp_state_destroy(state);
    kpmp_scene_destroy(scene);
}

/* Progress: every advance's work adds up to the query's, none exceeds its slice by more than one
 * expansion (max_control_steps), the search's propagations are counted, and the end says why.
 * A cancelled query winds down at its next advance and gives its best path as approximate. */
static void test_progress_and_cancel(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("holonomic-push");
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.seed = 2;
    def.max_propagations = 4000;
    def.time_limit_s = 600;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);

    kpmp_query *query = NULL;
    assert_int_equal(kpmp_query_begin(&query, planner, NULL, NULL), KPMP_OK);
    kpmp_query_info info = {.struct_size = sizeof info};
    assert_int_equal(kpmp_query_progress(query, &info), KPMP_OK);
    assert_int_equal(info.propagations, 0);
    assert_int_equal(info.end, KPMP_QUERY_END_NONE);
    kpmp_query_status status = KPMP_QUERY_RUNNING;
    size_t sum = 0, slices = 0;
    while (status == KPMP_QUERY_RUNNING)
    {
        assert_int_equal(kpmp_query_advance(query, 300, 0.0, &status), KPMP_OK);
        assert_int_equal(kpmp_query_progress(query, &info), KPMP_OK);
        assert_true(info.last_advance_propagations <= 300 + 10);
        sum += info.last_advance_propagations;
        ++slices;
        assert_int_equal(info.propagations, sum);
    }
    assert_true(slices > 1);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_query_finish(query, &solution), KPMP_OK);
    kpmp_metrics m = {.struct_size = sizeof m};
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_true(info.propagations >= m.propagations);
    assert_int_equal(info.end, m.solved ? KPMP_QUERY_END_SOLVED : KPMP_QUERY_END_WORK);
    kpmp_solution_destroy(solution);
    kpmp_query_destroy(query);

    /* Cancelled after one slice: the next advance ends it; the result is the best path so far. */
    assert_int_equal(kpmp_query_begin(&query, planner, NULL, NULL), KPMP_OK);
    assert_int_equal(kpmp_query_advance(query, 200, 0.0, &status), KPMP_OK);
    assert_int_equal(status, KPMP_QUERY_RUNNING);
    assert_int_equal(kpmp_query_cancel(query), KPMP_OK);
    /* The search stops at once; what is left is judging its best path (a replay), in slices too. */
    int after = 0;
    while (status == KPMP_QUERY_RUNNING && after < 10)
    {
        assert_int_equal(kpmp_query_advance(query, 200, 0.0, &status), KPMP_OK);
        ++after;
    }
    assert_int_equal(status, KPMP_QUERY_FAILED);
    assert_int_equal(kpmp_query_progress(query, &info), KPMP_OK);
    assert_int_equal(info.end, KPMP_QUERY_END_CANCELLED);
    assert_int_equal(kpmp_query_finish(query, &solution), KPMP_OK);
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_false(m.solved);
    assert_true(m.approximate);
    assert_true(m.path_steps > 0);
    kpmp_solution_destroy(solution);
    kpmp_query_destroy(query);

    /* Cancelled before it began: the first advance ends it, having searched nothing. */
    assert_int_equal(kpmp_query_begin(&query, planner, NULL, NULL), KPMP_OK);
    assert_int_equal(kpmp_query_cancel(query), KPMP_OK);
    status = KPMP_QUERY_RUNNING;
    for (int k = 0; k < 10 && status == KPMP_QUERY_RUNNING; ++k)
        assert_int_equal(kpmp_query_advance(query, 200, 0.0, &status), KPMP_OK);
    assert_int_equal(status, KPMP_QUERY_FAILED);
    assert_int_equal(kpmp_query_progress(query, &info), KPMP_OK);
    assert_int_equal(info.end, KPMP_QUERY_END_CANCELLED);
    assert_true(info.propagations < 200);
    kpmp_query_destroy(query);
    assert_int_equal(kpmp_query_cancel(NULL), KPMP_E_INVALID_ARGUMENT);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

/* Finishing within a budget: a look (0 ms) at a running query neither advances it nor gives a
 * result; a finish called every frame with a few milliseconds gives, once over, the result one
 * kpmp_query_finish gives; bad budgets are named. */
static void test_finish_within_a_budget(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("holonomic-push");
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.seed = 3;
    def.max_propagations = 6000;
    def.time_limit_s = 600;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);

    kpmp_query *whole = NULL;
    kpmp_solution *expected = NULL;
    assert_int_equal(kpmp_query_begin(&whole, planner, NULL, NULL), KPMP_OK);
    assert_int_equal(kpmp_query_finish(whole, &expected), KPMP_OK);
    kpmp_metrics want = {.struct_size = sizeof want};
    assert_int_equal(kpmp_solution_metrics(expected, &want), KPMP_OK);
    kpmp_query_destroy(whole);

    kpmp_query *query = NULL;
    assert_int_equal(kpmp_query_begin(&query, planner, NULL, NULL), KPMP_OK);
    kpmp_query_status status = KPMP_QUERY_SOLVED;
    kpmp_solution *solution = (kpmp_solution *)&status; /* set to NULL by the call */
    assert_int_equal(kpmp_query_finish_within(query, 0.0, &status, &solution), KPMP_OK);
    assert_int_equal(status, KPMP_QUERY_RUNNING);
    assert_null(solution);
    kpmp_query_info info = {.struct_size = sizeof info};
    assert_int_equal(kpmp_query_progress(query, &info), KPMP_OK);
    assert_int_equal(info.propagations, 0); /* a look does no work */

    assert_int_equal(kpmp_query_finish_within(query, -1.0, &status, &solution), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "milliseconds"));
    assert_int_equal(kpmp_query_finish_within(query, 2.0, NULL, &solution), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "status"));

    int frames = 0;
    while (!solution)
    {
        assert_int_equal(kpmp_query_finish_within(query, 2.0, &status, &solution), KPMP_OK);
        assert_true(solution ? status != KPMP_QUERY_RUNNING : status == KPMP_QUERY_RUNNING);
        ++frames;
    }
    assert_true(frames > 1);
    kpmp_metrics got = {.struct_size = sizeof got};
    assert_int_equal(kpmp_solution_metrics(solution, &got), KPMP_OK);
    assert_int_equal(status, got.solved ? KPMP_QUERY_SOLVED : KPMP_QUERY_FAILED);
    assert_int_equal(got.solved, want.solved);
    assert_int_equal(got.path_steps, want.path_steps);
    assert_int_equal(got.propagations, want.propagations);
    assert_true(got.power == want.power); /* the same path, bit for bit */
    kpmp_solution_destroy(solution);
    /* Over: a look gives the result again. */
    assert_int_equal(kpmp_query_finish_within(query, 0.0, &status, &solution), KPMP_OK);
    assert_non_null(solution);
    kpmp_solution_destroy(solution);
    kpmp_query_destroy(query);
    /* An infinite budget bounds nothing: it runs to the end, as kpmp_query_finish does. */
    assert_int_equal(kpmp_query_begin(&query, planner, NULL, NULL), KPMP_OK);
    assert_int_equal(kpmp_query_finish_within(query, INFINITY, &status, &solution), KPMP_OK);
    assert_non_null(solution);
    assert_int_equal(kpmp_solution_metrics(solution, &got), KPMP_OK);
    assert_int_equal(got.path_steps, want.path_steps);
    kpmp_solution_destroy(solution);
    kpmp_solution_destroy(expected);
    kpmp_query_destroy(query);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

/* A car measured at full lock: Box2D holds its steering joint at the limit only to within its
 * angular slop (2 degrees), so a state a little past it derives a scene; far past it, it does not. */
static void test_car_at_full_lock(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("car-push");
    kpmp_state *state = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &state), KPMP_OK);
    const double past = 0.5 + 0.01; /* max_steer_angle 0.5 rad */
    assert_int_equal(kpmp_state_set_joints(state, &past, NULL, 1), KPMP_OK);
    kpmp_scene *derived = NULL;
    assert_int_equal(kpmp_scene_derive(&derived, state, NULL), KPMP_OK);
    kpmp_scene_destroy(derived);
    const double far = 0.5 + 0.1;
    assert_int_equal(kpmp_state_set_joints(state, &far, NULL, 1), KPMP_OK);
    expect_derive_error(state, NULL, KPMP_E_SCENE, "robot.steer", "must be in");
    kpmp_state_destroy(state);
    kpmp_scene_destroy(scene);
}

/* An object taken out of the world is not in the derived scene; a plan's state names it absent. */
static void test_object_taken_out(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("holonomic-push");
    kpmp_state *state = NULL;
    assert_int_equal(kpmp_state_from_scene(scene, &state), KPMP_OK);
    assert_int_equal(kpmp_state_set_present(state, 0, 0), KPMP_OK);
    /* purple_cube to be pushed through its doorway, so the plan touches it and places it. */
    const kpmp_place place = {.struct_size = sizeof place, .object = "purple_cube", .x = 6.0, .y = 4.0,
                              .tolerance = 0.3};
    kpmp_scene *derived = NULL;
    assert_int_equal(kpmp_scene_derive_places(&derived, state, NULL, &place, 1), KPMP_OK);
    /* Every object keeps the scene file's index: the one taken out is there, marked absent. */
    assert_int_equal(kpmp_scene_object_count(derived), 2);
    kpmp_object_info info = {.struct_size = sizeof info};
    assert_int_equal(kpmp_scene_object(derived, 0, &info), KPMP_OK);
    assert_string_equal(info.name, "blue_cube");
    assert_int_equal(info.present, 0);
    assert_int_equal(kpmp_scene_object(derived, 1, &info), KPMP_OK);
    assert_string_equal(info.name, "purple_cube");
    assert_int_equal(info.present, 1);
    assert_int_equal(kpmp_scene_object(scene, 0, &info), KPMP_OK);
    assert_int_equal(info.present, 1);
    kpmp_solution *solution = solve(derived, KPMP_MODE_KAPPA, 60000);
    kpmp_metrics m = {.struct_size = sizeof m};
    assert_int_equal(kpmp_solution_metrics(solution, &m), KPMP_OK);
    assert_true(m.solved);
    /* The plan's poses and contacts use the same numbering: object 1 is purple_cube, pushed. */
    kpmp_pose at;
    assert_int_equal(kpmp_solution_object_pose(solution, 0, 0, &at), KPMP_E_INVALID_ARGUMENT);
    assert_non_null(strstr(kpmp_last_error(), "object_index: object 0 ('blue_cube') is not in this solution's world"));
    assert_int_equal(kpmp_solution_object_pose(solution, 0, 1, &at), KPMP_OK);
    assert_true(fabs(at.x - 5.0) < 1e-6 && fabs(at.y - 4.0) < 1e-6); /* purple_cube, where the file has it */
    assert_int_equal(kpmp_solution_object_pose(solution, 0, 2, &at), KPMP_E_INDEX);
    int touched = 0;
    for (size_t i = 0; i < kpmp_solution_step_count(solution); ++i)
    {
        kpmp_step_info step = {.struct_size = sizeof step};
        assert_int_equal(kpmp_solution_step(solution, i, &step), KPMP_OK);
        assert_true(step.contact_object == -1 || step.contact_object == 1);
        touched |= step.contact_object == 1;
    }
    assert_true(touched);
    kpmp_place_outcome outcome = {.struct_size = sizeof outcome};
    assert_int_equal(kpmp_solution_place_outcome(solution, 0, &outcome), KPMP_OK);
    assert_int_equal(outcome.object, 1);
    assert_true(outcome.in_place);
    kpmp_state *end = NULL;
    assert_int_equal(kpmp_state_from_solution(solution, kpmp_solution_step_count(solution), &end), KPMP_OK);
    assert_int_equal(kpmp_state_object_count(end), 2);
    int present = -1;
    assert_int_equal(kpmp_state_object(end, 0, NULL, NULL, &present), KPMP_OK);
    assert_int_equal(present, 0);
    assert_int_equal(kpmp_state_object(end, 1, NULL, NULL, &present), KPMP_OK);
    assert_int_equal(present, 1);
    /* Put back, it is where the scene had it. */
    assert_int_equal(kpmp_state_set_present(end, 0, 1), KPMP_OK);
    kpmp_pose p;
    assert_int_equal(kpmp_state_object(end, 0, &p, NULL, NULL), KPMP_OK);
    assert_true(p.x == 5.0 && p.y == 2.0);
    kpmp_state_destroy(end);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(derived);
    kpmp_state_destroy(state);
    kpmp_scene_destroy(scene);
}

/* The rest of a plan from its own state reaches the goal without departing; from a kicked
 * object it departs; from a robot carried away at the end it does not reach the goal. */
static void test_check_rest_of_plan(void **unused)
{
    (void)unused;
    kpmp_scene *scene = load("holonomic-push");
    kpmp_solution *solution = solve(scene, KPMP_MODE_KAPPA, 60000);
    const size_t n = kpmp_solution_step_count(solution);
    assert_true(n > 4);
    const size_t k = n / 2;
    kpmp_state *measured = NULL;
    assert_int_equal(kpmp_state_from_solution(solution, k, &measured), KPMP_OK);
    kpmp_execution_check c = {.struct_size = sizeof c};
    assert_int_equal(kpmp_solution_check_from(solution, k, measured, 0.0, &c), KPMP_OK);
    assert_true(c.reaches_goal);
    assert_true(c.valid);
    assert_int_equal(c.departs_at, -1);
    assert_true(c.max_deviation == 0.0);
    assert_int_equal(c.steps, n - k);

    move_object(measured, 0, 0.0, 0.4, 0.0);
    assert_int_equal(kpmp_solution_check_from(solution, k, measured, 0.01, &c), KPMP_OK);
    assert_int_equal(c.departs_at, (long long)k);
    assert_true(c.start_deviation > 0.39 && c.start_deviation < 0.41);
    kpmp_state_destroy(measured);

    assert_int_equal(kpmp_state_from_solution(solution, n, &measured), KPMP_OK);
    kpmp_pose robot;
    assert_int_equal(kpmp_state_robot(measured, &robot, NULL), KPMP_OK);
    robot.x -= 2.0;
    assert_int_equal(kpmp_state_set_robot(measured, &robot, NULL), KPMP_OK);
    assert_int_equal(kpmp_solution_check_from(solution, n, measured, 0.0, &c), KPMP_OK);
    assert_false(c.reaches_goal);
    assert_int_equal(c.steps, 0);
    assert_true(c.goal_distance > 1.5);
    assert_int_equal(kpmp_solution_check_from(solution, n + 1, measured, 0.0, &c), KPMP_E_INDEX);
    kpmp_state_destroy(measured);
    kpmp_solution_destroy(solution);
    kpmp_scene_destroy(scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_holonomic_from_state), cmocka_unit_test(test_car_from_state),
        cmocka_unit_test(test_arm_from_state),       cmocka_unit_test(test_slices_equal_one_solve),
        cmocka_unit_test(test_best_path_so_far),     cmocka_unit_test(test_bad_states_are_named),
        cmocka_unit_test(test_car_at_full_lock),      cmocka_unit_test(test_validate_refuses_what_advance_would),
        cmocka_unit_test(test_progress_and_cancel),  cmocka_unit_test(test_finish_within_a_budget),
        cmocka_unit_test(test_object_taken_out),     cmocka_unit_test(test_check_rest_of_plan),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
