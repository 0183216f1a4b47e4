#include "test_support.h"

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
