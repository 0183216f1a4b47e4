#ifndef KPMP_TEST_SUPPORT_H
#define KPMP_TEST_SUPPORT_H
/* Shared helpers for the C ABI tests. */
#include <stddef.h>

/* A small valid scene with every value given (no ontology). */
extern const char *kMinimalScene;

/* `text` with the first `from` replaced by `to`; the caller frees it.
 * Fails the test when `from` is absent. */
char *replace_once(const char *text, const char *from, const char *to);

/* Path of a file in the source tree; static buffer. */
const char *source_path(const char *relative);
#endif
