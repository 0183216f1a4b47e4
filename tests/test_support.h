#ifndef KPMP_TEST_SUPPORT_H
#define KPMP_TEST_SUPPORT_H
/* Shared helpers for the C ABI tests. */
#include <stddef.h>

#include "kpmp/kpmp.h"

/* A small valid scene with every value given (no ontology). */
extern const char *kMinimalScene;

/* `text` with the first `from` replaced by `to`; the caller frees it.
 * Fails the test when `from` is absent. */
char *replace_once(const char *text, const char *from, const char *to);

/* Path of a file in the source tree; static buffer. */
const char *source_path(const char *relative);

/* A solution's metrics (the call must succeed). */
kpmp_metrics metrics_of(const kpmp_solution *s);

/* The two solutions' paths are the same: every body of every state, bit for bit. */
void assert_same_path(const kpmp_solution *a, const kpmp_solution *b);

/* In a state of scenes/holonomic-push: blue_cube (0.6 m) at (5, 2) turned 45 degrees, and the
 * disc (0.2 m) touching its west corner from the north-west, off the line through the cube's
 * centre: no face's region and no stable corner push, so kappa's rules refuse it and plain's
 * accept it. */
void touch_turned_cube_outside_regions(kpmp_state *state);
#endif
