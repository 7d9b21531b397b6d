/* table.c -- a tabulated spectrum S(w): reading, interpolation, integral. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "waves.h"
#include "waves_internal.h"

static int push_point(hk_spectrum *sp, size_t *cap, double w, double s, hk_error *err)
{
    if (sp->n == *cap) {
        size_t ncap = *cap ? 2 * *cap : 64;
        double *nw = realloc(sp->w, ncap * sizeof *nw);
        if (nw)
            sp->w = nw;
        double *ns = nw ? realloc(sp->s, ncap * sizeof *ns) : NULL;
        if (!ns)
            return hk_fail(err, HK_ENOMEM, "out of memory");
        sp->s = ns;
        *cap = ncap;
    }
    sp->w[sp->n] = w;
    sp->s[sp->n] = s;
    sp->n++;
    return HK_OK;
}

/* Parses "w S" with nothing else on the line but a comment. */
static int parse_line(char *line, const char *label, long lineno, double *w, double *s,
                      hk_error *err)
{
    char *hash = strchr(line, '#');
    if (hash)
        *hash = 0;
    double v[2];
    char *p = line, *end;
    for (int k = 0; k < 2; k++) {
        errno = 0;
        v[k] = strtod(p, &end);
        if (end == p)
            return hk_fail(err, HK_EINVAL, "%s:%ld: expected two numbers, w [rad/s] and "
                           "S [m^2 s/rad], found %d", label, lineno, k);
        if (!isfinite(v[k]) || errno == ERANGE)
            return hk_fail(err, HK_EINVAL, "%s:%ld: column %d is not a finite number",
                           label, lineno, k + 1);
        p = end;
    }
    p += strspn(p, " \t\r\n,;");
    if (*p) {
        size_t len = strlen(p);
        while (len > 0 && strchr(" \t\r\n", p[len - 1]))
            p[--len] = 0;
        return hk_fail(err, HK_EINVAL, "%s:%ld: expected two numbers, found more: '%s'",
                       label, lineno, p);
    }
    *w = v[0];
    *s = v[1];
    return HK_OK;
}

static int blank(const char *line)
{
    line += strspn(line, " \t\r\n");
    return *line == 0 || *line == '#';
}

static int check_point(const hk_spectrum *sp, const char *label, long lineno, double w,
                       double s, hk_error *err)
{
    if (w < 0)
        return hk_fail(err, HK_EINVAL, "%s:%ld: negative frequency %g rad/s", label, lineno, w);
    if (s < 0)
        return hk_fail(err, HK_EINVAL, "%s:%ld: negative spectral density %g m^2 s/rad",
                       label, lineno, s);
    if (sp->n > 0 && !(w > sp->w[sp->n - 1]))
        return hk_fail(err, HK_EINVAL, "%s:%ld: frequency %g rad/s is not above the one "
                       "before (%g): w must ascend", label, lineno, w, sp->w[sp->n - 1]);
    return HK_OK;
}

int hk_spectrum_read_table(hk_spectrum *sp, FILE *fp, const char *label, hk_error *err)
{
    char *line = NULL;
    size_t len = 0, cap = 0;
    long lineno = 0;
    int rc = HK_OK;
    ssize_t got;
    hk_spectrum_free(sp);
    sp->kind = HK_SPECTRUM_TABLE;
    while (!rc && (errno = 0, got = getline(&line, &len, fp)) >= 0) {
        lineno++;
        if (memchr(line, 0, (size_t)got)) {
            rc = hk_fail(err, HK_EINVAL, "%s:%ld: a NUL byte: not a text table", label, lineno);
            break;
        }
        if (blank(line))
            continue;
        double w = 0.0, s = 0.0;
        rc = parse_line(line, label, lineno, &w, &s, err);
        if (!rc)
            rc = check_point(sp, label, lineno, w, s, err);
        if (!rc)
            rc = push_point(sp, &cap, w, s, err);
    }
    if (!rc && ferror(fp))
        rc = hk_fail(err, HK_EIO, "%s: read error: %s", label,
                     strerror(errno ? errno : EIO));
    if (!rc && sp->n < 2)
        rc = hk_fail(err, HK_EINVAL, "%s: %zu data line%s; a spectrum table needs at least 2",
                     label, sp->n, sp->n == 1 ? "" : "s");
    if (!rc && !(hk_table_integral(sp, 0.0, INFINITY) > 0))
        rc = hk_fail(err, HK_EINVAL, "%s: the spectrum table holds no energy (its integral "
                     "is 0)", label);
    free(line);
    if (rc)
        hk_spectrum_free(sp);
    return rc;
}

/* Index of the segment [w_i, w_i+1] holding w (w inside the table). */
static size_t segment(const hk_spectrum *sp, double w)
{
    size_t lo = 0, hi = sp->n - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (sp->w[mid] <= w)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

double hk_table_eval(const hk_spectrum *sp, double w)
{
    if (sp->n < 2 || w < sp->w[0] || w > sp->w[sp->n - 1])
        return 0.0;
    size_t i = segment(sp, w);
    double t = (w - sp->w[i]) / (sp->w[i + 1] - sp->w[i]);
    return sp->s[i] + t * (sp->s[i + 1] - sp->s[i]);
}

double hk_table_integral(const hk_spectrum *sp, double w1, double w2)
{
    double sum = 0.0;
    for (size_t i = 0; i + 1 < sp->n; i++) {
        double a = fmax(w1, sp->w[i]), b = fmin(w2, sp->w[i + 1]);
        if (b > a)   /* the trapezoid is exact for a linear piece */
            sum += 0.5 * (b - a) * (hk_table_eval(sp, a) + hk_table_eval(sp, b));
    }
    return sum;
}
