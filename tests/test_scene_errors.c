/* Malformed scenes: each fails with its own status and a message naming the
 * field (by its JSON path) and what is wrong with it. */
#define _GNU_SOURCE /* open_memstream */
#include <setjmp.h>
#include <stdio.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "kpmp/kpmp.h"
#include "test_support.h"

typedef struct
{
    const char *what;
    const char *from, *to; /* one replacement in kMinimalScene */
    kpmp_status status;
    const char *message; /* must appear in kpmp_last_error() */
} bad_scene;

static const bad_scene kCases[] = {
    {"not JSON", "{\"format\"", "{format", KPMP_E_PARSE, "scene is not valid JSON: parse error at line 1, column"},
    {"wrong format tag", "\"kpmp-scene\"", "\"other\"", KPMP_E_SCENE, "format: expected \"kpmp-scene\""},
    {"future version", "\"version\": 1", "\"version\": 2", KPMP_E_SCENE, "version: this library reads format version 1"},
    {"misspelt field", "\"goal\":", "\"gaol\":", KPMP_E_SCENE, "gaol: unknown field (did you mean \"goal\"?)"},
    {"a goal's field on a body", "\"pose\": [2, 2, 0]", "\"position\": [2, 2, 0]", KPMP_E_SCENE,
     "position: unknown field (did you mean \"pose\"?)"},
    {"missing start", ", \"start\": [1, 1]", "", KPMP_E_SCENE, "robot.start: missing"},
    {"negative mass", "\"mass\": 1.0, \"ground_friction\": 0.5", "\"mass\": -1.0, \"ground_friction\": 0.5",
     KPMP_E_SCENE, "movable[0].mass: must be in"},
    {"zero width", "\"width\": 0.4, \"depth\": 0.4}, \"pose\": [3, 1]", "\"width\": 0, \"depth\": 0.4}, \"pose\": [3, 1]",
     KPMP_E_SCENE, "fixed[0].shape.width: must be in"},
    {"string for a number", "\"tolerance\": 0.3", "\"tolerance\": \"big\"", KPMP_E_SCENE,
     "goal.tolerance: expected a number, found string"},
    {"polygon of 9 vertices", "\"shape\": {\"type\": \"box\", \"width\": 0.4, \"depth\": 0.4},   \"pose\": [2, 2, 0]",
     "\"shape\": {\"type\": \"polygon\", \"vertices\": [[0.3,0],[0.24,0.18],[0.09,0.29],[-0.09,0.29],[-0.24,0.18],"
     "[-0.3,0],[-0.24,-0.18],[0,-0.3],[0.24,-0.18]]}, \"pose\": [2, 2, 0]",
     KPMP_E_SCENE, "movable[0].shape.vertices: expected 3 to 8 elements, found 9"},
    {"reflex polygon", "\"shape\": {\"type\": \"box\", \"width\": 0.4, \"depth\": 0.4},   \"pose\": [2, 2, 0]",
     "\"shape\": {\"type\": \"polygon\", \"vertices\": [[0,0],[0.4,0],[0.1,0.1],[0,0.4]]}, \"pose\": [2, 2, 0]",
     KPMP_E_SCENE, "movable[0].shape.vertices[2]: polygon is not strictly convex"},
    {"collinear polygon", "\"shape\": {\"type\": \"box\", \"width\": 0.4, \"depth\": 0.4},   \"pose\": [2, 2, 0]",
     "\"shape\": {\"type\": \"polygon\", \"vertices\": [[0,0],[0.2,0],[0.4,0]]}, \"pose\": [2, 2, 0]",
     KPMP_E_SCENE, "movable[0].shape.vertices: polygon is degenerate"},
    {"object outside the workspace", "\"pose\": [2, 2, 0]", "\"pose\": [9, 9, 0]", KPMP_E_SCENE,
     "movable[0].pose: lies outside the workspace"},
    {"start inside a fixed object", "\"start\": [1, 1]", "\"start\": [3, 1]", KPMP_E_SCENE,
     "robot.start: the robot overlaps fixed object 'post'"},
    {"inverted force range", "\"force_range\": [0, 5]", "\"force_range\": [5, 0]", KPMP_E_SCENE,
     "robot.force_range: minimum must be below maximum"},
    {"duplicate name", "\"name\": \"box\"", "\"name\": \"post\"", KPMP_E_SCENE,
     "movable[0].name: \"post\" is used by another body"},
    {"unknown planner", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"name\": \"prm\"}", KPMP_E_SCENE,
     "planner.name: \"prm\" is not one of"},
    {"unknown planner parameter", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"grid_size\": 5}",
     KPMP_E_SCENE, "planner.grid_size: unknown field"},
    {"planner parameter out of range", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"grid_cells\": 1}",
     KPMP_E_SCENE, "planner.grid_cells: must be a whole number in [2, 200]"},
    {"goal outside", "\"position\": [3, 3]", "\"position\": [3, 30]", KPMP_E_SCENE, "goal.position: lies outside"},
    {"place of an unknown object", "\"goal\": {\"position\": [3, 3], \"tolerance\": 0.3}",
     "\"goal\": {\"place\": [{\"object\": \"crate\", \"position\": [3, 3], \"tolerance\": 0.2}]}", KPMP_E_SCENE,
     "goal.place[0].object: \"crate\" is not a movable object of the scene"},
    {"place inside a fixed object", "\"goal\": {\"position\": [3, 3], \"tolerance\": 0.3}",
     "\"goal\": {\"place\": [{\"object\": \"box\", \"position\": [3, 1], \"tolerance\": 0.2}]}", KPMP_E_SCENE,
     "goal.place[0].position: lies inside fixed object 'post'"},
    {"place outside", "\"goal\": {\"position\": [3, 3], \"tolerance\": 0.3}",
     "\"goal\": {\"place\": [{\"object\": \"box\", \"position\": [3, 9], \"tolerance\": 0.2}]}", KPMP_E_SCENE,
     "goal.place[0].position: lies outside the workspace"},
    {"two places for one object", "\"goal\": {\"position\": [3, 3], \"tolerance\": 0.3}",
     "\"goal\": {\"place\": [{\"object\": \"box\", \"position\": [3, 3], \"tolerance\": 0.2},"
     " {\"object\": \"box\", \"position\": [2, 3], \"tolerance\": 0.2}]}", KPMP_E_SCENE,
     "goal.place[1].object: \"box\" has a place goal already"},
    {"a tool tolerance without a position", "\"goal\": {\"position\": [3, 3], \"tolerance\": 0.3}",
     "\"goal\": {\"tolerance\": 0.3, \"place\": [{\"object\": \"box\", \"position\": [3, 3], \"tolerance\": 0.2}]}",
     KPMP_E_SCENE, "goal.tolerance: a goal for the tool needs goal.position"},
    {"goal inside a fixed object", "\"position\": [3, 3]", "\"position\": [3, 1]", KPMP_E_SCENE,
     "goal.position: lies inside fixed object 'post'"},
    {"goal inside an object too heavy to push", "\"pose\": [2, 2, 0], \"mass\": 1.0",
     "\"pose\": [3, 3, 0], \"mass\": 10.0", KPMP_E_SCENE,
     "goal.position: lies inside 'box', which is too heavy for the robot to push"},
    {"heading goal for a disc", "\"tolerance\": 0.3},", "\"tolerance\": 0.3, \"heading\": 1.0},", KPMP_E_SCENE,
     "goal.heading: the disc robot's tool keeps its heading"},
    {"object partly outside the workspace", "\"pose\": [2, 2, 0]", "\"pose\": [3.9, 2, 0]", KPMP_E_SCENE,
     "movable[0].pose: the body reaches outside the workspace"},
    {"robot partly outside the workspace", "\"start\": [1, 1]", "\"start\": [0.1, 1]", KPMP_E_SCENE,
     "robot.start: the robot reaches outside the workspace"},
    {"no uniform controls left", "\"planner\":", "\"reasoning\": {\"steer_share\": 0.95, \"target_share\": 0.5}, \"planner\":",
     KPMP_E_SCENE, "reasoning.target_share: with steer_share 0.950000 it leaves 0.025000 of the controls uniform"},
    {"no classification", ", \"class\": \"free\"", "", KPMP_E_SCENE, "movable[0].class: missing"},
    {"time step too large", "\"planner\":", "\"physics\": {\"time_step\": 5}, \"planner\":", KPMP_E_SCENE,
     "physics.time_step: must be in"},
    {"missing ontology file", "\"name\": \"minimal\",", "\"name\": \"minimal\", \"ontology\": \"nope.ttl\",", KPMP_E_IO,
     "nope.ttl"},
    {"number overflow", "\"tolerance\": 0.3", "\"tolerance\": 1e400", KPMP_E_PARSE, "scene is not valid JSON"},
    {"fractional iteration count", "\"planner\":", "\"physics\": {\"velocity_iterations\": 2.5}, \"planner\":",
     KPMP_E_SCENE, "physics.velocity_iterations: expected a whole number"},
    {"constrained without axis", "\"class\": \"free\"", "\"class\": \"constrained\"", KPMP_E_SCENE,
     "movable[0].axis: a constrained object needs a motion axis"},
    {"box far too large for Box2D", "\"width\": 0.4, \"depth\": 0.4}, \"pose\": [3, 1]",
     "\"width\": 100, \"depth\": 0.4}, \"pose\": [3, 1]", KPMP_E_SCENE, "fixed[0].shape.width: must be in [0.02, 50]"},
    {"box too small for Box2D", "\"width\": 0.4, \"depth\": 0.4}, \"pose\": [3, 1]",
     "\"width\": 0.001, \"depth\": 0.4}, \"pose\": [3, 1]", KPMP_E_SCENE, "fixed[0].shape.width: must be in"},
    {"negative robot radius", "\"radius\": 0.2", "\"radius\": -0.2", KPMP_E_SCENE, "robot.radius: must be in"},
    {"absurd friction", "\"ground_friction\": 0.5", "\"ground_friction\": 50", KPMP_E_SCENE,
     "movable[0].ground_friction: must be in [0, 10]"},
    {"NaN literal", "\"tolerance\": 0.3", "\"tolerance\": NaN", KPMP_E_PARSE, "scene is not valid JSON"},
    {"absurd control steps", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"max_control_steps\": 100000}",
     KPMP_E_SCENE, "planner.max_control_steps: must be in [1, 10000]"},
    {"absurd time limit", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"time_limit\": 1e9}", KPMP_E_SCENE,
     "planner.time_limit: must be in"},
    {"min steps above max steps", "\"planner\": {\"time_limit\": 5}",
     "\"planner\": {\"min_control_steps\": 8, \"max_control_steps\": 2}", KPMP_E_SCENE,
     "planner.min_control_steps: greater than max_control_steps"},
    {"seed zero", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"seed\": 0}", KPMP_E_SCENE,
     "planner.seed: must be in [1, 4294967295]"},
    {"unknown mode", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"mode\": \"narrow\"}", KPMP_E_SCENE,
     "planner.mode: \"narrow\" is not one of"},
    {"negative narrow margin", "\"planner\": {\"time_limit\": 5}", "\"planner\": {\"narrow_margin\": -0.1}",
     KPMP_E_SCENE, "planner.narrow_margin: must be in [0, 10]"},
    {"inverted workspace", "\"max\": [4, 4]", "\"max\": [-4, 4]", KPMP_E_SCENE, "workspace: min must be below max"},
    {"huge workspace", "\"max\": [4, 4]", "\"max\": [4000, 4]", KPMP_E_SCENE, "workspace: larger than 500 m"},
    {"object overlapping a wall", "\"pose\": [2, 2, 0]", "\"pose\": [3, 1.1, 0]", KPMP_E_SCENE,
     "movable[0].pose: 'box' overlaps fixed object 'post'"},
    {"start inside a movable object", "\"start\": [1, 1]", "\"start\": [2, 2]", KPMP_E_SCENE,
     "robot.start: the robot overlaps 'box'"},
    {"alpha not below one", "\"planner\":", "\"reasoning\": {\"alpha\": 1.5}, \"planner\":", KPMP_E_SCENE,
     "reasoning.alpha: must be in"},
    {"target share above one", "\"planner\":", "\"reasoning\": {\"target_share\": 1.2}, \"planner\":",
     KPMP_E_SCENE, "reasoning.target_share: must be in [0, 1]"},
    {"unknown robot type", "\"type\": \"disc\"", "\"type\": \"hovercraft\"", KPMP_E_SCENE,
     "robot.type: \"hovercraft\" is not one of \"disc\""},
    {"absurd heading", "\"pose\": [2, 2, 0]", "\"pose\": [2, 2, 1e6]", KPMP_E_SCENE,
     "movable[0].pose[2]: heading beyond +-1000 rad"},
    {"polygon vertex far away", "\"shape\": {\"type\": \"box\", \"width\": 0.4, \"depth\": 0.4},   \"pose\": [2, 2, 0]",
     "\"shape\": {\"type\": \"polygon\", \"vertices\": [[0,0],[1e9,0],[0,0.4]]}, \"pose\": [2, 2, 0]", KPMP_E_SCENE,
     "movable[0].shape.vertices[1]: coordinates must be finite and within"},
    {"empty name", "\"name\": \"box\"", "\"name\": \"\"", KPMP_E_SCENE, "movable[0].name: must not be empty"},
    {"zero goal tolerance", "\"tolerance\": 0.3", "\"tolerance\": 0", KPMP_E_SCENE, "goal.tolerance: must be in"},
    {"robot faster than the state bounds", "\"max_speed\": 3", "\"max_speed\": 50", KPMP_E_SCENE,
     "robot.max_speed: must be in"},
    {"force range above the largest force", "\"force_range\": [0, 5]", "\"force_range\": [0, 50]", KPMP_E_SCENE,
     "robot.force_range[1]: must be in [0"},
    {"negative steps per propagation", "\"planner\":", "\"physics\": {\"steps_per_propagation\": -3}, \"planner\":",
     KPMP_E_SCENE, "physics.steps_per_propagation: must be in [1, 1000]"},
    {"vertex given as a number", "\"shape\": {\"type\": \"box\", \"width\": 0.4, \"depth\": 0.4},   \"pose\": [2, 2, 0]",
     "\"shape\": {\"type\": \"polygon\", \"vertices\": [[0,0],7,[0,0.4]]}, \"pose\": [2, 2, 0]", KPMP_E_SCENE,
     "movable[0].shape.vertices[1]: expected [x, y]"},
    {"goal not an object", "\"goal\": {\"position\": [3, 3], \"tolerance\": 0.3}", "\"goal\": [3, 3]", KPMP_E_SCENE,
     "goal: expected an object, found array"},
};

static void test_minimal_scene_loads(void **state)
{
    (void)state;
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_string(&scene, kMinimalScene, strlen(kMinimalScene), NULL), KPMP_OK);
    assert_non_null(scene);
    assert_string_equal(kpmp_scene_name(scene), "minimal");
    assert_int_equal(kpmp_scene_object_count(scene), 1);
    kpmp_scene_destroy(scene);
}

static void test_each_bad_scene_is_rejected_by_name(void **state)
{
    (void)state;
    const size_t n = sizeof kCases / sizeof kCases[0];
    assert_true(n >= 30);
    for (size_t i = 0; i < n; ++i)
    {
        const bad_scene *c = &kCases[i];
        char *text = replace_once(kMinimalScene, c->from, c->to);
        kpmp_scene *scene = (kpmp_scene *)0x1;
        const kpmp_status st = kpmp_scene_load_string(&scene, text, strlen(text), NULL);
        if (st != c->status || strstr(kpmp_last_error(), c->message) == NULL)
            fail_msg("case \"%s\": got %s \"%s\", expected %s containing \"%s\"", c->what, kpmp_status_name(st),
                     kpmp_last_error(), kpmp_status_name(c->status), c->message);
        assert_null(scene); /* out is cleared on failure */
        free(text);
    }
}

static void test_absurd_object_count_is_rejected(void **state)
{
    (void)state;
    /* 129 movable objects: one more than the limit. */
    char *text = NULL;
    size_t length = 0;
    FILE *out = open_memstream(&text, &length);
    fputs("{\"format\": \"kpmp-scene\", \"version\": 1, \"name\": \"crowd\","
          " \"workspace\": {\"min\": [0, 0], \"max\": [100, 100]},"
          " \"robot\": {\"radius\": 0.2, \"mass\": 1, \"ground_friction\": 0.1, \"force_range\": [0, 5],"
          " \"max_force\": 20, \"max_speed\": 3, \"start\": [99, 99]}, \"movable\": [", out);
    for (int i = 0; i < 1025; ++i)
        fprintf(out, "%s{\"name\": \"b%d\", \"shape\": {\"type\": \"box\", \"width\": 0.2, \"depth\": 0.2},"
                     " \"pose\": [%d, %d], \"mass\": 1, \"ground_friction\": 0.5, \"class\": \"free\"}",
                i ? ", " : "", i, 1 + 2 * (i % 40), 1 + 2 * (i / 40));
    fputs("], \"goal\": {\"position\": [50, 50], \"tolerance\": 1}}", out);
    fclose(out);
    kpmp_scene *scene = NULL;
    assert_int_equal(kpmp_scene_load_string(&scene, text, length, NULL), KPMP_E_SCENE);
    assert_non_null(strstr(kpmp_last_error(), "movable: expected 0 to 1024 elements, found 1025"));
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_minimal_scene_loads),
        cmocka_unit_test(test_each_bad_scene_is_rejected_by_name),
        cmocka_unit_test(test_absurd_object_count_is_rejected),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
