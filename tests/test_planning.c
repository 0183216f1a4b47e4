/* End-to-end planning through the C ABI on the bundled holonomic scene. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

/* Robot force range, largest force and goal of scenes/holonomic-push.(json|ttl). */
static const double kForceMin = 0.0, kForceMax = 12.0, kAlpha = 0.5;
static const double kGoalX = 8.5, kGoalY = 3.0, kGoalTolerance = 0.3;

static kpmp_scene *load_holonomic(void)
{
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/holonomic-push.json")), KPMP_OK);
    return scene;
}

/* Solves `def` on `scene` with a planner of its own, freed at once. */
static kpmp_solution *solve_def(const kpmp_scene *scene, const kpmp_planner_def *def)
{
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, def), KPMP_OK);
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_planner_destroy(planner);
    return solution;
}

static kpmp_solution *plan(const kpmp_scene *scene, const char *planner_name, kpmp_mode mode, uint32_t seed)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = planner_name;
    def.mode = mode;
    def.seed = seed;
    def.time_limit_s = 60;
    return solve_def(scene, &def); /* the solution outlives its planner */
}

/* A KPIECE1 definition for `mode` and `seed` with a generous time limit. */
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

static kpmp_solution *plan_racing(const kpmp_scene *scene, uint32_t seed, unsigned threads)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.mode = KPMP_MODE_KAPPA;
    def.seed = seed;
    def.time_limit_s = 60;
    def.threads = threads;
    kpmp_planner *planner = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    kpmp_planner_destroy(planner);
    return solution;
}

static void assert_replays_to_goal(const kpmp_solution *s)
{
    const kpmp_metrics m = metrics_of(s);
    assert_true(m.solved);
    assert_true(m.exact);
    assert_true(m.replay_ok);
    assert_true(m.replay_max_error == 0.0);
    assert_int_equal(m.path_steps, kpmp_solution_step_count(s));
    kpmp_pose end;
    assert_int_equal(kpmp_solution_robot_pose(s, m.path_steps, &end), KPMP_OK);
    assert_true(hypot(end.x - kGoalX, end.y - kGoalY) <= kGoalTolerance);
    assert_int_equal(kpmp_solution_robot_pose(s, m.path_steps + 1, &end), KPMP_E_INDEX);
    /* The start of the replay is the scene's start. */
    kpmp_pose start;
    assert_int_equal(kpmp_solution_robot_pose(s, 0, &start), KPMP_OK);
    assert_true(start.x == 1.5 && start.y == 3.0);
}

static void test_kappa_kpiece_plan_replays_to_goal(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    kpmp_solution *s = plan(scene, "kpiece", KPMP_MODE_KAPPA, 1);
    assert_replays_to_goal(s);
    assert_string_equal(kpmp_solution_planner(s), "kpiece");
    assert_int_equal(kpmp_solution_mode(s), KPMP_MODE_KAPPA);
    kpmp_solution_destroy(s);
    kpmp_scene_destroy(scene);
}

static void test_plain_kpiece_plan_replays_to_goal(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    kpmp_solution *s = plan(scene, "kpiece", KPMP_MODE_PLAIN, 1);
    assert_replays_to_goal(s);
    /* The baseline does not reason, but its steps still say what the tool touches: it pushed a cube. */
    size_t touching = 0;
    for (size_t i = 0; i < kpmp_solution_step_count(s); ++i)
    {
        kpmp_step_info info;
        info.struct_size = sizeof info;
        assert_int_equal(kpmp_solution_step(s, i, &info), KPMP_OK);
        assert_int_equal(info.location, KPMP_LOCATION_PLAIN);
        touching += info.contact_object >= 0;
    }
    assert_true(touching > 0);
    kpmp_solution_destroy(s);
    kpmp_scene_destroy(scene);
}

static void test_a_blocked_gap_is_pushed_open(void **state)
{
    (void)state;
    /* No collision-free path exists: some cube must have moved by the end. */
    kpmp_scene *scene = load_holonomic();
    kpmp_solution *s = plan(scene, "kpiece", KPMP_MODE_KAPPA, 1);
    const size_t last = kpmp_solution_step_count(s);
    double moved = 0.0;
    for (size_t o = 0; o < kpmp_scene_object_count(scene); ++o)
    {
        kpmp_pose a, b;
        assert_int_equal(kpmp_solution_object_pose(s, 0, o, &a), KPMP_OK);
        assert_int_equal(kpmp_solution_object_pose(s, last, o, &b), KPMP_OK);
        moved = fmax(moved, hypot(b.x - a.x, b.y - a.y));
    }
    assert_true(moved > 0.3);
    kpmp_pose p;
    assert_int_equal(kpmp_solution_object_pose(s, 0, 2, &p), KPMP_E_INDEX);
    kpmp_solution_destroy(s);
    kpmp_scene_destroy(scene);
}

static void test_same_seed_same_path_bit_for_bit(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    kpmp_solution *a = plan(scene, "kpiece", KPMP_MODE_KAPPA, 3);
    kpmp_solution *b = plan(scene, "kpiece", KPMP_MODE_KAPPA, 3);
    assert_same_path(a, b);
    kpmp_solution_destroy(a);
    kpmp_solution_destroy(b);
    kpmp_scene_destroy(scene);
}

static void test_racing_searches_report_a_reproducible_winner(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    for (uint32_t seed = 1; seed <= 3; ++seed)
    {
        kpmp_solution *raced = plan_racing(scene, seed, 3);
        const kpmp_metrics r = metrics_of(raced);
        assert_true(r.exact && r.replay_ok);
        const uint32_t winner = kpmp_solution_seed(raced);
        /* The winning seed alone plans the same path, bit for bit. */
        kpmp_solution *alone = plan_racing(scene, winner, 1);
        assert_int_equal(kpmp_solution_seed(alone), winner);
        assert_same_path(alone, raced);
        kpmp_solution_destroy(alone);
        kpmp_solution_destroy(raced);
    }
    kpmp_scene_destroy(scene);
}

typedef struct
{
    size_t search_propagations; /* the search's count: beyond it, shortcutting reports */
    int calls_while_shortcutting;
} shortcut_watch;

static int stop_while_shortcutting(void *user, double elapsed, size_t propagations, size_t tree_states)
{
    (void)elapsed;
    (void)tree_states;
    shortcut_watch *w = user;
    if (propagations <= w->search_propagations)
        return 0;
    ++w->calls_while_shortcutting;
    return 1;
}

static void test_shortcutting_reports_progress_and_stops_on_request(void **state)
{
    (void)state;
    /* The same solve twice: once whole, once with a progress callback that stops
     * it as soon as shortcutting reports (propagations beyond the search's). */
    kpmp_scene *scene = load_holonomic();
    kpmp_planner_def def = kpiece_def(KPMP_MODE_KAPPA, 1);
    kpmp_solution *whole = solve_def(scene, &def);
    const kpmp_metrics w = metrics_of(whole);
    assert_true(w.solved && w.shortcut_edits > 0);

    shortcut_watch watch = {w.propagations, 0};
    def.progress = stop_while_shortcutting;
    def.progress_user = &watch;
    def.progress_interval_s = 1e-6;
    kpmp_solution *stopped = solve_def(scene, &def);
    const kpmp_metrics s = metrics_of(stopped);
    assert_int_equal(watch.calls_while_shortcutting, 1); /* reported, and stopped at once */
    assert_true(s.solved && s.replay_ok);                /* the path found, whole and replayed */
    assert_int_equal(s.propagations, w.propagations);
    assert_int_equal(s.shortcut_edits, 0);
    assert_int_equal(s.path_steps, s.path_steps_before);
    assert_int_equal(s.path_steps_before, w.path_steps_before);
    kpmp_solution_destroy(whole);
    kpmp_solution_destroy(stopped);
    kpmp_scene_destroy(scene);
}

/* The solution's JSON says which cost shortcutting lowered. */
static void assert_json_names_cost(const kpmp_solution *s, const char *cost)
{
    char *json = NULL, expected[64];
    assert_int_equal(kpmp_solution_json(s, 0, &json), KPMP_OK);
    snprintf(expected, sizeof expected, "\"shortcut_cost\": \"%s\"", cost);
    assert_non_null(strstr(json, expected));
    kpmp_string_free(json);
}

static void test_shortcutting_for_power_lowers_p_without_lengthening(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    size_t lowered = 0;
    for (uint32_t seed = 1; seed <= 3; ++seed)
    {
        kpmp_planner_def def = kpiece_def(KPMP_MODE_PLAIN, seed);
        def.shortcut_cost = KPMP_SHORTCUT_POWER;
        kpmp_solution *s = solve_def(scene, &def);
        const kpmp_metrics m = metrics_of(s);
        assert_true(m.solved && m.replay_ok);
        assert_true(m.path_duration_s <= m.path_duration_before_s + 1e-9);
        assert_true(m.power <= m.power_before * (1.0 + 1e-12));
        if (m.shortcut_edits > 0)
        {
            assert_true(m.power < m.power_before);
            ++lowered;
        }
        assert_json_names_cost(s, "power");
        kpmp_solution_destroy(s);
    }
    assert_true(lowered > 0);
    kpmp_scene_destroy(scene);
}

/* The larger of a final path's duration and P, each as a share of the planned path's. */
static double worst_share(const kpmp_metrics *m)
{
    const double t = m->path_duration_s / m->path_duration_before_s, p = m->power / m->power_before;
    return t > p ? t : p;
}

static void test_balanced_shortcutting_trades_time_for_power(void **state)
{
    (void)state;
    /* On the car scene the duration cost keeps full-effort runs, which barely
     * lower P; the balanced cost may give back some of that time for power. */
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/car-push.json")), KPMP_OK);
    size_t traded = 0;
    /* Six seeds: with the touch rules held at every Box2D step and chains followed, seeds 1-3 make no edit. */
    for (uint32_t seed = 1; seed <= 6; ++seed)
    {
        kpmp_planner_def def = kpiece_def(KPMP_MODE_KAPPA, seed);
        def.planner = "rrt";
        kpmp_solution *fast = solve_def(scene, &def);
        def.shortcut_cost = KPMP_SHORTCUT_BALANCED;
        kpmp_solution *balanced = solve_def(scene, &def);
        const kpmp_metrics f = metrics_of(fast), b = metrics_of(balanced);
        assert_true(f.solved && f.replay_ok && b.solved && b.replay_ok);
        assert_int_equal(b.path_steps_before, f.path_steps_before); /* the same search */
        /* The balanced rule: the worse of the two shares never rises, and an edit lowers it, or
         * keeps it and lowers the other share (the tie-break: their sum falls). */
        assert_true(worst_share(&b) <= 1.0);
        if (b.shortcut_edits > 0)
            assert_true(worst_share(&b) < 1.0 ||
                        b.path_duration_s / b.path_duration_before_s + b.power / b.power_before < 2.0);
        assert_true(worst_share(&b) <= worst_share(&f) + 1e-12);
        if (b.power < f.power && b.path_duration_s > f.path_duration_s)
            ++traded;
        assert_json_names_cost(balanced, "balanced");
        kpmp_solution_destroy(fast);
        kpmp_solution_destroy(balanced);
    }
    assert_true(traded > 0);
    kpmp_scene_destroy(scene);
}

static void test_shortcutting_shortens_and_replays(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    size_t shortened = 0;
    for (uint32_t seed = 1; seed <= 3; ++seed)
    {
        kpmp_planner_def def = kpiece_def(KPMP_MODE_KAPPA, seed);
        kpmp_solution *cut = solve_def(scene, &def);
        def.shortcut_budget = -1; /* off */
        kpmp_solution *raw = solve_def(scene, &def);
        const kpmp_metrics c = metrics_of(cut), r = metrics_of(raw);
        assert_true(c.solved && c.replay_ok && r.solved && r.replay_ok); /* replayed exactly, PathControl::check() too */
        /* The same search; the shortcut path is never longer, and says what it started from. */
        assert_int_equal(c.path_steps_before, r.path_steps);
        assert_memory_equal(&c.power_before, &r.power, sizeof r.power);
        /* Every figure of the path as planned is the unshortened path's, bit for bit
         * (and with shortcutting off, the final path is the planned one). */
        const double planned[][3] = {
            {c.energy_before_j, r.energy_j, r.energy_before_j},
            {c.mean_power_before_w, r.mean_power_w, r.mean_power_before_w},
            {c.peak_step_power_before_w, r.peak_step_power_w, r.peak_step_power_before_w},
            {c.object_travel_before_m, r.object_travel_m, r.object_travel_before_m},
            {c.peak_object_speed_before_m_s, r.peak_object_speed_m_s, r.peak_object_speed_before_m_s},
            {c.contact_time_before_s, r.contact_time_s, r.contact_time_before_s},
        };
        for (size_t f = 0; f < sizeof planned / sizeof planned[0]; ++f)
        {
            assert_memory_equal(&planned[f][0], &planned[f][1], sizeof(double));
            assert_memory_equal(&planned[f][2], &planned[f][1], sizeof(double));
        }
        assert_true(r.energy_j > 0.0 && r.peak_object_speed_m_s > 0.0); /* the figures are not left at zero */
        assert_true(c.path_duration_s <= r.path_duration_s);
        /* The edit rule: shorter and no more power (P summed over the final path's steps). */
        assert_true(c.power <= r.power * (1.0 + 1e-12));
        assert_int_equal(r.shortcut_edits, 0);
        assert_true(r.shortcut_time_s == 0.0);
        if (c.shortcut_edits > 0)
        {
            assert_true(c.path_duration_s < r.path_duration_s);
            ++shortened;
        }
        kpmp_solution_destroy(cut);
        kpmp_solution_destroy(raw);
    }
    assert_true(shortened > 0);
    kpmp_scene_destroy(scene);
}

static void test_power_follows_from_the_formula(void **state)
{
    (void)state;
    /* P = sum_i |f_i . d_i| / dt_i and E = sum_i |f_i . d_i|, from the path's own poses and
     * forces (a motor spends energy braking too), in both modes: kappa's steps last longer
     * in free space, so each step's own duration counts. */
    kpmp_scene *scene = load_holonomic();
    for (int mode = KPMP_MODE_KAPPA; mode <= KPMP_MODE_PLAIN; ++mode)
    {
    kpmp_solution *s = plan(scene, "kpiece", (kpmp_mode)mode, 2);
    const kpmp_metrics m = metrics_of(s);
    double power = 0.0, energy = 0.0, duration = 0.0;
    for (size_t i = 0; i < m.path_steps; ++i)
    {
        kpmp_step_info step;
        step.struct_size = sizeof step;
        assert_int_equal(kpmp_solution_step(s, i, &step), KPMP_OK);
        kpmp_pose a, b;
        kpmp_solution_robot_pose(s, i, &a);
        kpmp_solution_robot_pose(s, i + 1, &b);
        const double work = step.force_x * (b.x - a.x) + step.force_y * (b.y - a.y);
        assert_true(fabs(step.power - fabs(work) / step.duration_s) <= 1e-9 * (1.0 + fabs(step.power)));
        power += fabs(work) / step.duration_s;
        energy += fabs(work);
        duration += step.duration_s;
    }
    assert_true(m.power > 0.0);
    assert_true(fabs(m.power - power) <= 1e-9 * m.power);
    assert_true(fabs(m.energy_j - energy) <= 1e-9 * m.energy_j);
    assert_true(fabs(m.path_duration_s - duration) <= 1e-9);
    kpmp_step_info step;
    step.struct_size = sizeof step;
    assert_int_equal(kpmp_solution_step(s, m.path_steps, &step), KPMP_E_INDEX);
    kpmp_solution_destroy(s);
    }
    kpmp_scene_destroy(scene);
}

static void test_path_figures_follow_from_the_path(void **state)
{
    (void)state;
    /* docs/metrics.md: mean power = E / duration, peak step power = the largest step power,
     * object travel = the summed distance the objects' centres move from state to state, the
     * peak object speed is at least every step's mean object speed, and the robot touches
     * an object for a while whenever one moves. In every mode. */
    kpmp_scene *scene = load_holonomic();
    const size_t objects = kpmp_scene_object_count(scene);
    for (int mode = KPMP_MODE_KAPPA; mode <= KPMP_MODE_PLAIN_NARROW; ++mode)
    {
        kpmp_solution *s = plan(scene, "kpiece", (kpmp_mode)mode, 1);
        const kpmp_metrics m = metrics_of(s);
        assert_true(m.exact);
        double peak = 0.0, travel = 0.0, fastest = 0.0;
        for (size_t i = 0; i < m.path_steps; ++i)
        {
            kpmp_step_info step;
            step.struct_size = sizeof step;
            assert_int_equal(kpmp_solution_step(s, i, &step), KPMP_OK);
            peak = fmax(peak, step.power);
            for (size_t o = 0; o < objects; ++o)
            {
                kpmp_pose a, b;
                kpmp_solution_object_pose(s, i, o, &a);
                kpmp_solution_object_pose(s, i + 1, o, &b);
                const double d = hypot(b.x - a.x, b.y - a.y);
                travel += d;
                fastest = fmax(fastest, d / step.duration_s);
            }
        }
        assert_true(fabs(m.mean_power_w - m.energy_j / m.path_duration_s) <= 1e-9 * m.mean_power_w);
        assert_true(m.peak_step_power_w == peak);
        assert_true(fabs(m.object_travel_m - travel) <= 1e-9 * (1.0 + travel));
        assert_true(m.peak_object_speed_m_s >= fastest * (1.0 - 1e-5));
        assert_true(m.contact_time_s >= 0.0 && m.contact_time_s <= m.path_duration_s + 1e-9);
        if (travel > 1e-3)
            assert_true(m.contact_time_s > 0.0);
        kpmp_solution_destroy(s);
    }
    kpmp_scene_destroy(scene);
}

static double push_force_of(const kpmp_scene *scene, int object)
{
    kpmp_object_info info;
    info.struct_size = sizeof info;
    assert_int_equal(kpmp_scene_object(scene, (size_t)object, &info), KPMP_OK);
    return info.push_force;
}

static void test_each_step_uses_the_range_its_location_calls_for(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    kpmp_solution *s = plan(scene, "kpiece", KPMP_MODE_KAPPA, 1);
    int seen[3] = {0, 0, 0};
    for (size_t i = 0; i < kpmp_solution_step_count(s); ++i)
    {
        kpmp_step_info st;
        st.struct_size = sizeof st;
        assert_int_equal(kpmp_solution_step(s, i, &st), KPMP_OK);
        const double f = hypot(st.force_x, st.force_y);
        assert_true(f >= st.range_min - 1e-9 && f <= st.range_max + 1e-9);
        switch (st.location)
        {
            case KPMP_LOCATION_MOVE:
                assert_true(st.range_min == kForceMin && st.range_max == kForceMax);
                break;
            case KPMP_LOCATION_INTERACTION:
                assert_true(st.range_min == kAlpha * kForceMin && st.range_max == kAlpha * kForceMax);
                break;
            case KPMP_LOCATION_CONTACT:
            {
                assert_true(st.contact_object >= 0);
                const double push = push_force_of(scene, st.contact_object);
                /* F + mu*m*g of the touched object (at least: two touched cubes add up). */
                assert_true(st.range_min >= kForceMin + push - 1e-9);
                assert_true(fabs((st.range_max - st.range_min) - (kForceMax - kForceMin)) < 1e-9);
                break;
            }
            default:
                fail_msg("step %zu: location %d in kappa mode", i, (int)st.location);
        }
        ++seen[st.location];
    }
    assert_true(seen[KPMP_LOCATION_MOVE] > 0);
    assert_true(seen[KPMP_LOCATION_CONTACT] > 0); /* the gap is blocked: it must push */
    kpmp_solution_destroy(s);
    kpmp_scene_destroy(scene);
}

static void test_plain_mode_uses_one_range_wide_enough_for_the_heaviest(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    const double heaviest = fmax(push_force_of(scene, 0), push_force_of(scene, 1));
    kpmp_solution *s = plan(scene, "kpiece", KPMP_MODE_PLAIN, 1);
    for (size_t i = 0; i < kpmp_solution_step_count(s); ++i)
    {
        kpmp_step_info st;
        st.struct_size = sizeof st;
        kpmp_solution_step(s, i, &st);
        assert_int_equal(st.location, KPMP_LOCATION_PLAIN);
        assert_true(st.range_min == kForceMin);
        assert_true(fabs(st.range_max - (kForceMax + heaviest)) < 1e-9);
    }
    kpmp_solution_destroy(s);
    kpmp_scene_destroy(scene);
}

static void test_solution_json_has_the_documented_keys(void **state)
{
    (void)state;
    kpmp_scene *scene = load_holonomic();
    kpmp_solution *s = plan(scene, "kpiece", KPMP_MODE_KAPPA, 1);
    char *json = NULL;
    assert_int_equal(kpmp_solution_json(s, 1, &json), KPMP_OK);
    const char *keys[] = {"\"scene\"", "\"planner\"", "\"mode\"", "\"seed\"", "\"solved\"", "\"exact\"",
                          "\"planning_time_s\"", "\"power\"", "\"energy_j\"", "\"path_duration_s\"",
                          "\"path_steps\"", "\"replay_ok\"", "\"replay_max_error\"", "\"tree_states\"", "\"tree_bytes\"",
                          "\"path\"", "\"location\"", "\"range\"", "\"mean_power_w\"",
                          "\"peak_step_power_w\"", "\"object_travel_m\"", "\"peak_object_speed_m_s\"",
                          "\"contact_time_s\""};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; ++i)
        if (!strstr(json, keys[i]))
            fail_msg("key %s missing from the solution JSON", keys[i]);
    kpmp_string_free(json);
    kpmp_solution_destroy(s);
    kpmp_scene_destroy(scene);
}

/* The tree's memory is reported, and follows what the search moved: among 40 boxes most states
 * share the blocks of the boxes they did not push, so the tree holds under half of what every state's
 * own copy of every box would (six doubles a box), and at least each state's own values. */
static void test_tree_memory_follows_what_moved(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path("scenes/clutter/corridor-40.json")), KPMP_OK);
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    def.planner = "kpiece";
    def.mode = KPMP_MODE_PLAIN;
    def.seed = 1;
    def.max_propagations = 3000;
    def.shortcut_budget = -1;
    kpmp_planner *planner = NULL;
    kpmp_solution *solution = NULL;
    assert_int_equal(kpmp_planner_create(&planner, scene, &def), KPMP_OK);
    assert_int_equal(kpmp_planner_solve(planner, &solution), KPMP_OK);
    const kpmp_metrics m = metrics_of(solution);
    const size_t objects = kpmp_scene_object_count(scene);
    assert_true(objects >= 40);
    assert_true(m.tree_states > 100);
    const size_t dense = m.tree_states * objects * 6 * sizeof(double);
    if (!(m.tree_bytes < dense / 2 && m.tree_bytes >= m.tree_states * 6 * sizeof(double)))
        fail_msg("tree_bytes %zu for %zu states (every box in every state: %zu)", m.tree_bytes, m.tree_states, dense);
    kpmp_solution_destroy(solution);
    kpmp_planner_destroy(planner);
    kpmp_scene_destroy(scene);
}

static void plan_scene_replays_in_kappa(const char *file, size_t robot_bodies)
{
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_file(&scene, source_path(file)), KPMP_OK);
    kpmp_solution *s = plan(scene, "kpiece", KPMP_MODE_KAPPA, 1);
    const kpmp_metrics m = metrics_of(s);
    if (!(m.exact && m.replay_ok && m.replay_max_error == 0.0))
        fail_msg("%s: exact %d replay_ok %d error %g", file, m.exact, m.replay_ok, m.replay_max_error);
    assert_int_equal(kpmp_solution_robot_body_count(s), robot_bodies);
    kpmp_pose p;
    assert_int_equal(kpmp_solution_robot_body_pose(s, m.path_steps, robot_bodies - 1, &p), KPMP_OK);
    assert_int_equal(kpmp_solution_robot_body_pose(s, 0, robot_bodies, &p), KPMP_E_INDEX);
    size_t count = 0;
    double torques[8];
    assert_int_equal(kpmp_solution_step_torques(s, 0, torques, 8, &count), KPMP_OK);
    assert_true(count > 0);
    kpmp_solution_destroy(s);
    kpmp_scene_destroy(scene);
}

static void test_car_scene_is_solved_and_replays(void **state)
{
    (void)state;
    plan_scene_replays_in_kappa("scenes/car-push.json", 5); /* chassis and four tyres */
}

static void test_arm_scene_is_solved_and_replays(void **state)
{
    (void)state;
    plan_scene_replays_in_kappa("scenes/arm-push.json", 4); /* three links and the end effector */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kappa_kpiece_plan_replays_to_goal),
        cmocka_unit_test(test_plain_kpiece_plan_replays_to_goal),
        cmocka_unit_test(test_a_blocked_gap_is_pushed_open),
        cmocka_unit_test(test_same_seed_same_path_bit_for_bit),
        cmocka_unit_test(test_power_follows_from_the_formula),
        cmocka_unit_test(test_shortcutting_reports_progress_and_stops_on_request),
        cmocka_unit_test(test_shortcutting_for_power_lowers_p_without_lengthening),
        cmocka_unit_test(test_balanced_shortcutting_trades_time_for_power),
        cmocka_unit_test(test_path_figures_follow_from_the_path),
        cmocka_unit_test(test_racing_searches_report_a_reproducible_winner),
        cmocka_unit_test(test_shortcutting_shortens_and_replays),
        cmocka_unit_test(test_each_step_uses_the_range_its_location_calls_for),
        cmocka_unit_test(test_plain_mode_uses_one_range_wide_enough_for_the_heaviest),
        cmocka_unit_test(test_solution_json_has_the_documented_keys),
        cmocka_unit_test(test_tree_memory_follows_what_moved),
        cmocka_unit_test(test_car_scene_is_solved_and_replays),
        cmocka_unit_test(test_arm_scene_is_solved_and_replays),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
