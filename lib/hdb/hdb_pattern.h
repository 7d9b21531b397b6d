/*
 * hdb_pattern.h -- patterns that pick records by name, as `hdb rm` takes
 * them:
 *
 *   "hydro/"        ends in '/': a group, every record whose name starts
 *                   with the pattern
 *   "hydro/qtf_*"   has '*', '?' or '[': a shell glob (fnmatch(3) without
 *                   flags, so '*' also matches '/')
 *   anything else   the exact record name
 *
 * Pure functions: nothing is allocated, printed or kept between calls.
 * Strings are borrowed.
 */
#ifndef HYDROKIT_HDB_PATTERN_H
#define HYDROKIT_HDB_PATTERN_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* 1 when pattern matches name, else 0. */
int hdb_pattern_match(const char *pattern, const char *name);

/* 1 when any of patterns[0..n) matches name, else 0.  When hits is not
 * NULL, hits[i] is set to 1 for every pattern i that matches (and left as
 * it is otherwise), so that a caller can tell which patterns matched
 * nothing over a whole stream. */
int hdb_pattern_match_any(char *const *patterns, size_t n, const char *name,
                          unsigned char *hits);

#ifdef __cplusplus
}
#endif

#endif /* HYDROKIT_HDB_PATTERN_H */
