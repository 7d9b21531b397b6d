/* pattern.c -- record-name patterns: exact names, groups, globs. */
#include "hdb_pattern.h"

#include <fnmatch.h>
#include <string.h>

int hdb_pattern_match(const char *pattern, const char *name)
{
    size_t n = strlen(pattern);
    if (n > 0 && pattern[n - 1] == '/')
        return strncmp(pattern, name, n) == 0;
    if (strpbrk(pattern, "*?["))
        return fnmatch(pattern, name, 0) == 0;
    return strcmp(pattern, name) == 0;
}

int hdb_pattern_match_any(char *const *patterns, size_t n, const char *name,
                          unsigned char *hits)
{
    int any = 0;
    for (size_t i = 0; i < n; i++)
        if (hdb_pattern_match(patterns[i], name)) {
            any = 1;
            if (hits)
                hits[i] = 1;
        }
    return any;
}
