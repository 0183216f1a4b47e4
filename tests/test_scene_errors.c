/* Malformed scenes: each fails with its own status and a message naming the
 * field (by its JSON path) and what is wrong with it. */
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
    const char *what;
    const char *from, *to; /* one replacement in kMinimalScene */
    kpmp_status status;
    const char *message; /* must appear in kpmp_last_error() */
} bad_scene;

static const bad_scene kCases[] = {
    {"not JSON", "{\"format\"", "{format", KPMP_E_PARSE, "scene is not valid JSON: parse error at line 1, column"},
    {"wrong format tag", "\"kpmp-scene\"", "\"other\"", KPMP_E_SCENE, "format: expected \"kpmp-scene\""},
    {"future version", "\"version\": 1", "\"version\": 2", KPMP_E_SCENE, "version: this library reads format version 1"},
    {"misspelt field", "\"goal\":", "\"gaol\":", KPMP_E_SCENE, "gaol: unknown field"},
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
    {"goal outside", "\"position\": [3, 3]", "\"position\": [3, 30]", KPMP_E_SCENE, "goal.position: lies outside"},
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
    assert_true(n >= 10);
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_minimal_scene_loads),
        cmocka_unit_test(test_each_bad_scene_is_rejected_by_name),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
