/* qtf.c -- drift and QTF tables: checks, interpolation to wave components,
 * Newman's approximation of the off-diagonal terms. */
#include <math.h>
#include <stdlib.h>

#include "waves.h"
#include "waves_internal.h"

static const char *or_default(const char *s, const char *d) { return s ? s : d; }

/* what and whats: the singular and plural of the axis's quantity. */
static int check_axis(const double *x, size_t n, const char *name, const char *what,
                      const char *whats, int need_two, hk_error *err)
{
    if (n < 1 || (need_two && n < 2))
        return hk_fail(err, HK_EINVAL, "record '%s': %zu %s; interpolation needs at least two",
                       name, n, n == 1 ? what : whats);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]))
            return hk_fail(err, HK_EINVAL, "record '%s': %s %zu is not finite", name, what, i);
        if (i > 0 && !(x[i] > x[i - 1]))
            return hk_fail(err, HK_EINVAL, "record '%s': %s not ascending (%g after %g at "
                           "index %zu)", name, whats, x[i], x[i - 1], i);
    }
    return HK_OK;
}

/* The first non-finite value of a drift table data[nb][nw][nm], named by its
 * heading, frequency and mode (1-based). */
static int check_drift_finite(const hk_drift_table *t, hk_error *err)
{
    for (size_t b = 0; b < t->nb; b++)
        for (size_t w = 0; w < t->nw; w++)
            for (size_t k = 0; k < t->nm; k++) {
                double v = t->data[(b * t->nw + w) * t->nm + k];
                if (!isfinite(v))
                    return hk_fail(err, HK_EINVAL, "record '%s': the value at heading %g deg, "
                                   "frequency %g rad/s, mode %zu is not finite (%g)", t->name,
                                   t->heading[b], t->omega[w], k + 1, v);
            }
    return HK_OK;
}

/* The same for a QTF table data[nh][nq][nq][nm] (re, im). */
static int check_qtf_finite(const hk_qtf_table *t, hk_error *err)
{
    size_t nq = t->nq, nm = t->nm;
    for (size_t h = 0; h < t->nh; h++)
        for (size_t i = 0; i < nq; i++)
            for (size_t j = 0; j < nq; j++)
                for (size_t k = 0; k < nm; k++) {
                    const double *e = t->data + 2 * (((h * nq + i) * nq + j) * nm + k);
                    if (!isfinite(e[0]) || !isfinite(e[1]))
                        return hk_fail(err, HK_EINVAL, "record '%s': the value at heading %g "
                                       "deg, frequencies (%g, %g) rad/s, mode %zu is not "
                                       "finite (%g%+gi)", t->name, t->heading[h], t->omega[i],
                                       t->omega[j], k + 1, e[0], e[1]);
                }
    return HK_OK;
}

int hk_drift_table_check(const hk_drift_table *t, hk_error *err)
{
    int rc = check_axis(t->omega, t->nw, or_default(t->omega_name, t->name), "frequency",
                        "frequencies", 1, err);
    if (!rc)
        rc = check_axis(t->heading, t->nb, or_default(t->heading_name, t->name), "heading",
                        "headings", 0, err);
    if (!rc && t->nm < 1)
        rc = hk_fail(err, HK_EINVAL, "record '%s': no modes", t->name);
    if (!rc)
        rc = check_drift_finite(t, err);
    return rc;
}

int hk_qtf_table_check(const hk_qtf_table *t, hk_error *err)
{
    int rc = check_axis(t->omega, t->nq, or_default(t->omega_name, t->name), "frequency",
                        "frequencies", 1, err);
    if (!rc)
        rc = check_axis(t->heading, t->nh, or_default(t->heading_name, t->name), "heading",
                        "headings", 0, err);
    if (!rc && t->nm < 1)
        rc = hk_fail(err, HK_EINVAL, "record '%s': no modes", t->name);
    if (!rc)
        rc = check_qtf_finite(t, err);
    return rc;
}

/* The bracket [i, i+1] and weight t of x on an ascending axis; a point
 * within 1e-12 (relative) of an end counts as the end. */
static int bracket(const double *axis, size_t n, double x, size_t *i, double *t)
{
    double tol = 1e-12 * fmax(fabs(axis[0]), fabs(axis[n - 1]));
    if (n == 1) {
        *i = 0;
        *t = 0.0;
        return fabs(x - axis[0]) <= fmax(tol, 1e-9) ? 0 : -1;
    }
    if (x < axis[0] - tol || x > axis[n - 1] + tol)
        return -1;
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (axis[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    *i = lo;
    *t = fmin(fmax((x - axis[lo]) / (axis[lo + 1] - axis[lo]), 0.0), 1.0);
    return 0;
}

/* A heading on the axis, tried as given, then normalised to [0, 360) and
 * shifted by one turn either way: headings are equal modulo 360 deg. */
static int heading_bracket(const double *axis, size_t n, double heading, const char *name,
                           size_t *i, double *t, hk_error *err)
{
    double h = hk_heading_normalise(heading);
    const double tries[4] = {heading, h, h - 360.0, h + 360.0};
    for (int k = 0; isfinite(heading) && k < 4; k++)
        if (bracket(axis, n, tries[k], i, t) == 0)
            return HK_OK;
    if (n == 1)
        return hk_fail(err, HK_EINVAL, "record '%s': heading %g deg is not in the data, which "
                       "has the one heading %g deg", name, heading, axis[0]);
    return hk_fail(err, HK_EINVAL, "record '%s': heading %g deg is outside the data range "
                   "%g..%g deg", name, heading, axis[0], axis[n - 1]);
}

static int omega_bracket(const double *axis, size_t n, double w, const char *name,
                         size_t *i, double *t, hk_error *err)
{
    if (bracket(axis, n, w, i, t) == 0)
        return HK_OK;
    return hk_fail(err, HK_EINVAL, "record '%s': frequency %.10g rad/s is outside the data "
                   "range %.10g..%.10g rad/s", name, w, axis[0], axis[n - 1]);
}

int hk_drift_interp(const hk_drift_table *t, double heading, size_t n, const double *omega,
                    double *out, hk_error *err)
{
    size_t ib, iw, nm = t->nm;
    double tb, tw;
    int rc = heading_bracket(t->heading, t->nb, heading, t->name, &ib, &tb, err);
    size_t ib1 = t->nb > 1 ? ib + 1 : ib;
    for (size_t m = 0; !rc && m < n; m++) {
        rc = omega_bracket(t->omega, t->nw, omega[m], t->name, &iw, &tw, err);
        if (rc)
            break;
        const double *d00 = t->data + (ib * t->nw + iw) * nm, *d01 = d00 + nm;
        const double *d10 = t->data + (ib1 * t->nw + iw) * nm, *d11 = d10 + nm;
        for (size_t k = 0; k < nm; k++)
            out[m * nm + k] = (1 - tb) * ((1 - tw) * d00[k] + tw * d01[k])
                              + tb * ((1 - tw) * d10[k] + tw * d11[k]);
    }
    return rc;
}

/* Brackets of every component frequency on the QTF axis. */
static int qtf_brackets(const hk_qtf_table *t, size_t n, const double *omega, size_t *idx,
                        double *wt, hk_error *err)
{
    for (size_t m = 0; m < n; m++) {
        int rc = omega_bracket(t->omega, t->nq, omega[m], t->name, &idx[m], &wt[m], err);
        if (rc)
            return rc;
    }
    return HK_OK;
}

/* The bilinear value in (w_i, w_j) on heading slice b, mode k, into v[2]. */
static void qtf_bilinear(const hk_qtf_table *t, size_t b, size_t ii, double ti, size_t jj,
                         double tj, size_t k, double v[2])
{
    size_t nq = t->nq, nm = t->nm;
    const double *s = t->data + 2 * (b * nq * nq * nm);
    double w[4] = {(1 - ti) * (1 - tj), (1 - ti) * tj, ti * (1 - tj), ti * tj};
    size_t r[4] = {ii, ii, ii + 1, ii + 1}, c[4] = {jj, jj + 1, jj, jj + 1};
    v[0] = v[1] = 0.0;
    for (int q = 0; q < 4; q++) {
        if (w[q] == 0.0)   /* also keeps the index inside the table at its edge */
            continue;
        const double *e = s + 2 * ((r[q] * nq + c[q]) * nm + k);
        v[0] += w[q] * e[0];
        v[1] += w[q] * e[1];
    }
}

/* One matrix entry, linear in heading between slices b and b1. */
static void qtf_value(const hk_qtf_table *t, size_t b, size_t b1, double tb, size_t ii,
                      double ti, size_t jj, double tj, size_t k, double v[2])
{
    qtf_bilinear(t, b, ii, ti, jj, tj, k, v);
    if (b1 != b && tb > 0) {
        double u[2];
        qtf_bilinear(t, b1, ii, ti, jj, tj, k, u);
        v[0] = (1 - tb) * v[0] + tb * u[0];
        v[1] = (1 - tb) * v[1] + tb * u[1];
    }
}

typedef struct qtf_setup {
    size_t b, b1, *idx;
    double tb, *wt;
} qtf_setup;

static int qtf_prepare(const hk_qtf_table *t, double heading, size_t n, const double *omega,
                       qtf_setup *q, hk_error *err)
{
    q->idx = malloc((n ? n : 1) * sizeof *q->idx);
    q->wt = malloc((n ? n : 1) * sizeof *q->wt);
    if (!q->idx || !q->wt)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    int rc = heading_bracket(t->heading, t->nh, heading, t->name, &q->b, &q->tb, err);
    q->b1 = t->nh > 1 ? q->b + 1 : q->b;
    if (!rc)
        rc = qtf_brackets(t, n, omega, q->idx, q->wt, err);
    return rc;
}

static void qtf_release(qtf_setup *q)
{
    free(q->idx);
    free(q->wt);
}

int hk_qtf_interp(const hk_qtf_table *t, double heading, size_t n, const double *omega,
                  double *out, hk_error *err)
{
    qtf_setup q = {0};
    int rc = qtf_prepare(t, heading, n, omega, &q, err);
    for (size_t i = 0; !rc && i < n; i++)
        for (size_t j = 0; j < n; j++)
            for (size_t k = 0; k < t->nm; k++)
                qtf_value(t, q.b, q.b1, q.tb, q.idx[i], q.wt[i], q.idx[j], q.wt[j], k,
                          out + 2 * ((i * n + j) * t->nm + k));
    qtf_release(&q);
    return rc;
}

int hk_qtf_interp_diagonal(const hk_qtf_table *t, double heading, size_t n,
                           const double *omega, double *out, hk_error *err)
{
    qtf_setup q = {0};
    int rc = qtf_prepare(t, heading, n, omega, &q, err);
    for (size_t i = 0; !rc && i < n; i++)
        for (size_t k = 0; k < t->nm; k++) {
            double v[2];
            qtf_value(t, q.b, q.b1, q.tb, q.idx[i], q.wt[i], q.idx[i], q.wt[i], k, v);
            out[i * t->nm + k] = v[0];
        }
    qtf_release(&q);
    return rc;
}

double hk_newman_value(hk_qtf_form form, double tii, double tjj)
{
    if (form == HK_QTF_ARITHMETIC)
        return 0.5 * (tii + tjj);
    if (tii > 0 && tjj > 0)
        return sqrt(tii * tjj);
    if (tii < 0 && tjj < 0)
        return -sqrt(tii * tjj);
    return 0.0;
}

void hk_newman_matrix(hk_qtf_form form, size_t n, size_t nm, const double *diag, double *out)
{
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            for (size_t k = 0; k < nm; k++) {
                double *e = out + 2 * ((i * n + j) * nm + k);
                e[0] = hk_newman_value(form, diag[i * nm + k], diag[j * nm + k]);
                e[1] = 0.0;
            }
}
