#include "test_support.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

const char *kMinimalScene =
    "{\"format\": \"kpmp-scene\", \"version\": 1, \"name\": \"minimal\","
    " \"workspace\": {\"min\": [0, 0], \"max\": [4, 4]},"
    " \"robot\": {\"type\": \"disc\", \"radius\": 0.2, \"mass\": 1.0, \"ground_friction\": 0.1,"
    "   \"force_range\": [0, 5], \"max_force\": 20, \"max_speed\": 3, \"start\": [1, 1]},"
    " \"fixed\": [{\"name\": \"post\", \"shape\": {\"type\": \"box\", \"width\": 0.4, \"depth\": 0.4}, \"pose\": [3, 1]}],"
    " \"movable\": [{\"name\": \"box\", \"shape\": {\"type\": \"box\", \"width\": 0.4, \"depth\": 0.4},"
    "   \"pose\": [2, 2, 0], \"mass\": 1.0, \"ground_friction\": 0.5, \"class\": \"free\"}],"
    " \"goal\": {\"position\": [3, 3], \"tolerance\": 0.3},"
    " \"planner\": {\"time_limit\": 5}}";

char *replace_once(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    if (!at)
        fail_msg("replace_once: \"%s\" not in the text", from);
    const size_t head = (size_t)(at - text), fl = strlen(from), tl = strlen(to), total = strlen(text) - fl + tl;
    char *out = malloc(total + 1);
    memcpy(out, text, head);
    memcpy(out + head, to, tl);
    strcpy(out + head + tl, at + fl);
    return out;
}

const char *source_path(const char *relative)
{
    static char buffer[4096];
    snprintf(buffer, sizeof buffer, "%s/%s", KPMP_SOURCE_DIR, relative);
    return buffer;
}

kpmp_metrics metrics_of(const kpmp_solution *s)
{
    kpmp_metrics m;
    m.struct_size = sizeof m;
    assert_int_equal(kpmp_solution_metrics(s, &m), KPMP_OK);
    return m;
}

void touch_turned_cube_outside_regions(kpmp_state *state)
{
    const kpmp_pose turned = {5.0, 2.0, M_PI / 4.0};
    assert_int_equal(kpmp_state_set_object(state, 0, &turned, NULL), KPMP_OK);
    const double corner = 5.0 - 0.3 * sqrt(2.0), reach = 0.2 + 0.005; /* the corner at x = 5 - 0.3 sqrt 2 */
    const kpmp_pose touching = {corner + reach * cos(0.75 * M_PI), 2.0 + reach * sin(0.75 * M_PI), 0.0};
    assert_int_equal(kpmp_state_set_robot(state, &touching, NULL), KPMP_OK);
}

void assert_same_path(const kpmp_solution *a, const kpmp_solution *b)
{
    const size_t n = kpmp_solution_step_count(a);
    assert_int_equal(n, kpmp_solution_step_count(b));
    const size_t bodies = kpmp_solution_robot_body_count(a), bodies_b = kpmp_solution_robot_body_count(b);
    assert_int_equal(bodies, bodies_b);
    for (size_t s = 0; s <= n; ++s)
    {
        for (size_t k = 0; k < bodies; ++k)
        {
            kpmp_pose p, q;
            assert_int_equal(kpmp_solution_robot_body_pose(a, s, k, &p), KPMP_OK);
            assert_int_equal(kpmp_solution_robot_body_pose(b, s, k, &q), KPMP_OK);
            assert_memory_equal(&p, &q, sizeof p);
        }
        for (size_t i = 0;; ++i)
        {
            kpmp_pose p, q;
            const kpmp_status sa = kpmp_solution_object_pose(a, s, i, &p);
            assert_int_equal(sa, kpmp_solution_object_pose(b, s, i, &q));
            if (sa != KPMP_OK)
                break;
            assert_memory_equal(&p, &q, sizeof p);
        }
    }
    kpmp_metrics ma = {.struct_size = sizeof ma}, mb = {.struct_size = sizeof mb};
    assert_int_equal(kpmp_solution_metrics(a, &ma), KPMP_OK);
    assert_int_equal(kpmp_solution_metrics(b, &mb), KPMP_OK);
    assert_int_equal(ma.solved, mb.solved);
    assert_memory_equal(&ma.power, &mb.power, sizeof ma.power);
}
