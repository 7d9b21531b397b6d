/* fuzz_common.c -- helpers shared by every fuzz target. */
#include "fuzz.h"

#include <stdio.h>
#include <stdlib.h>

void fuzz_fail(const char *what, const uint8_t *data, size_t size)
{
    (void)data;
    fprintf(stderr, "fuzz: property violated: %s (input of %zu bytes)\n", what, size);
    abort();
}
