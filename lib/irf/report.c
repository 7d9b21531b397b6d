/* report.c -- the lines irf_compute leaves for the user. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "irf_internal.h"

void irf_report_init(irf_report *rep)
{
    rep->n = rep->cap = 0;
    rep->lines = NULL;
}

void irf_report_free(irf_report *rep)
{
    for (size_t i = 0; i < rep->n; i++)
        free(rep->lines[i]);
    free(rep->lines);
    irf_report_init(rep);
}

int irf_report_add(irf_report *rep, const char *fmt, ...)
{
    if (!rep)
        return HK_OK;
    if (rep->n == rep->cap) {
        size_t cap = rep->cap ? 2 * rep->cap : 16;
        char **lines = realloc(rep->lines, cap * sizeof *lines);
        if (!lines)
            return HK_ENOMEM;
        rep->lines = lines;
        rep->cap = cap;
    }
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (!s)
        return HK_ENOMEM;
    va_start(ap, fmt);
    vsnprintf(s, (size_t)n + 1, fmt, ap);
    va_end(ap);
    rep->lines[rep->n++] = s;
    return HK_OK;
}
