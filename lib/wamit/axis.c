/* axis.c -- frequency and heading axes: the sorted unique values of a
 * column, their conversion to rad/s, lookup, and comparison across files. */
#include "wamit_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double WI_PI = 3.14159265358979323846;

double wi_to_omega(const wi_freqconv *fc, double raw)
{
    switch (fc->column) {
    case 1:
        return 2 * WI_PI / raw;
    case 3:
        return sqrt(raw * fc->g / fc->ulen);
    case 4: {
        double nu = raw / fc->ulen;
        double t = isinf(fc->depth) ? 1.0 : tanh(nu * fc->depth);
        return sqrt(fc->g * nu * t);
    }
    default:
        return raw;
    }
}

void wi_freq_label(const wi_freqconv *fc, double raw, char *buf, size_t n)
{
    char v[32];
    wi_fmt(v, sizeof v, raw);
    if (!fc)
        snprintf(buf, n, "heading %s deg", v);
    else if (fc->column == 1)
        snprintf(buf, n, "period %s s", v);
    else if (fc->column == 2)
        snprintf(buf, n, "frequency %s rad/s", v);
    else if (fc->column == 3)
        snprintf(buf, n, "wavenumber KL %s", v);
    else
        snprintf(buf, n, "wavenumber nuL %s", v);
}

void wi_axis_init(wi_axis *a) { memset(a, 0, sizeof *a); }

void wi_axis_free(wi_axis *a)
{
    free(a->raw);
    free(a->value);
    wi_axis_init(a);
}

static int cmp_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

int wi_axis_build(wi_axis *a, const double *raw, size_t n, const wi_freqconv *fc,
                  const char *file, hk_error *err)
{
    wi_axis_init(a);
    a->file = file;
    a->raw = malloc((n ? n : 1) * sizeof *a->raw);
    a->value = malloc((n ? n : 1) * sizeof *a->value);
    if (!a->raw || !a->value) {
        wi_axis_free(a);
        return hk_fail(err, HK_ENOMEM, "%s: out of memory", file);
    }
    if (n)
        memcpy(a->raw, raw, n * sizeof *raw);
    qsort(a->raw, n, sizeof *a->raw, cmp_double);
    size_t u = 0;
    for (size_t i = 0; i < n; i++)
        if (u == 0 || a->raw[i] != a->raw[u - 1])
            a->raw[u++] = a->raw[i];
    a->n = u;
    a->reversed = fc && fc->column == 1;
    for (size_t i = 0; i < u; i++) {
        double r = a->raw[a->reversed ? u - 1 - i : i];
        a->value[i] = fc ? wi_to_omega(fc, r) : r;
    }
    return HK_OK;
}

size_t wi_axis_index(wi_axis *a, double raw)
{
    size_t pos;
    if (a->n && a->hit < a->n && a->raw[a->hit] == raw) {
        pos = a->hit;
    } else {
        size_t lo = 0, hi = a->n;
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (a->raw[mid] < raw)
                lo = mid + 1;
            else
                hi = mid;
        }
        if (lo == a->n || a->raw[lo] != raw)
            return (size_t)-1;
        pos = a->hit = lo;
    }
    return a->reversed ? a->n - 1 - pos : pos;
}

/* Print precision: frequencies are printed with 5 to 7 digits, so two
 * prints of one value agree within 1e-4 relative; headings in degrees. */
static int close_enough(double a, double b, int is_freq)
{
    if (is_freq)
        return fabs(a - b) <= 1e-4 * fmax(fabs(a), fabs(b));
    return fabs(a - b) <= 1e-4 * fmax(1.0, fmax(fabs(a), fabs(b)));
}

static int contains(const wi_axis *a, double v, int is_freq)
{
    size_t lo = 0, hi = a->n;
    while (lo < hi) {          /* values ascending */
        size_t mid = lo + (hi - lo) / 2;
        if (a->value[mid] < v)
            lo = mid + 1;
        else
            hi = mid;
    }
    return (lo < a->n && close_enough(a->value[lo], v, is_freq)) ||
           (lo > 0 && close_enough(a->value[lo - 1], v, is_freq));
}

static double raw_of(const wi_axis *a, size_t i)
{
    return a->raw[a->reversed ? a->n - 1 - i : i];
}

static long line_with(const wi_table *tab, size_t col, double raw)
{
    for (size_t r = 0; tab && r < tab->nrows; r++)
        if (wi_at(tab, r, col) == raw)
            return tab->line[r];
    return 0;
}

int wi_axis_same(const wi_axis *a, const wi_axis *b, const wi_freqconv *fc,
                 const wi_table *tab, size_t col, hk_error *err)
{
    int is_freq = fc != NULL;
    const char *plural = !fc ? "headings" : fc->column == 1 ? "periods"
                                          : fc->column == 2 ? "frequencies" : "wavenumbers";
    char what[64];
    for (size_t i = 0; i < b->n; i++)
        if (!contains(a, b->value[i], is_freq)) {
            wi_freq_label(fc, raw_of(b, i), what, sizeof what);
            return wi_fail_at(err, HK_EINVAL, b->file, line_with(tab, col, raw_of(b, i)),
                              "%s is not among the %s of %s", what, plural, a->file);
        }
    for (size_t i = 0; i < a->n; i++)
        if (!contains(b, a->value[i], is_freq)) {
            wi_freq_label(fc, raw_of(a, i), what, sizeof what);
            return wi_fail_at(err, HK_EINVAL, b->file, 0, "has no rows for %s, which %s has",
                              what, a->file);
        }
    if (a->n != b->n)   /* values close enough to merge: ambiguous */
        return wi_fail_at(err, HK_EINVAL, b->file, 0,
                          "has %zu %s where %s has %zu that agree within print precision",
                          b->n, plural, a->file, a->n);
    return HK_OK;
}
