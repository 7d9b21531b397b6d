/* force.c -- the slow-drift force of a set of wave components: the O(n)
 * Newman forms, the O(n^2) double sum and its exact long-time statistics.
 * The derivation is in share/doc/waves.md. */
#include <math.h>
#include <stdlib.h>

#include "waves.h"
#include "waves_internal.h"

/* Adds component m (amplitude a, diagonal d, phasor c + i s) to the sums
 * acc = {P re, P im, Q re, Q im}: arithmetic P, Q; standing P+ and P-. */
static void add_component(hk_qtf_form form, double a, double d, double c, double s,
                          double acc[4])
{
    if (form == HK_QTF_ARITHMETIC) {
        acc[0] += a * d * c;
        acc[1] += a * d * s;
        acc[2] += a * c;
        acc[3] += a * s;
    } else if (d > 0) {
        double r = a * sqrt(d);
        acc[0] += r * c;
        acc[1] += r * s;
    } else if (d < 0) {
        double r = a * sqrt(-d);
        acc[2] += r * c;
        acc[3] += r * s;
    }
}

static double combine(hk_qtf_form form, const double acc[4])
{
    if (form == HK_QTF_ARITHMETIC)
        return acc[0] * acc[2] + acc[1] * acc[3];   /* Re[P conj(Q)] */
    return acc[0] * acc[0] + acc[1] * acc[1] - (acc[2] * acc[2] + acc[3] * acc[3]);
}

double hk_slow_drift_force(hk_qtf_form form, size_t n, const double *a, const double *omega,
                           const double *phase, const double *diag, size_t stride, double t)
{
    double acc[4] = {0, 0, 0, 0};
    for (size_t m = 0; m < n; m++) {
        double th = omega[m] * t + phase[m];
        add_component(form, a[m], diag[m * stride], cos(th), sin(th), acc);
    }
    return combine(form, acc);
}

double hk_slow_drift_force_phasors(hk_qtf_form form, size_t n, const double *a,
                                   const double *cs, const double *diag, size_t stride)
{
    double acc[4] = {0, 0, 0, 0};
    for (size_t m = 0; m < n; m++)
        add_component(form, a[m], diag[m * stride], cs[2 * m], cs[2 * m + 1], acc);
    return combine(form, acc);
}

void hk_slow_drift_weights(hk_qtf_form form, size_t n, const double *a, const double *diag,
                           size_t stride, double *wp, double *wq)
{
    for (size_t m = 0; m < n; m++) {
        double d = diag[m * stride];
        if (form == HK_QTF_ARITHMETIC) {
            wp[m] = a[m] * d;
            wq[m] = a[m];
        } else {
            wp[m] = d > 0 ? a[m] * sqrt(d) : 0;
            wq[m] = d < 0 ? a[m] * sqrt(-d) : 0;
        }
    }
}

double hk_slow_drift_force_weighted(hk_qtf_form form, size_t n, const double *wp,
                                    const double *wq, const double *cs)
{
    double acc[4] = {0, 0, 0, 0};
    for (size_t m = 0; m < n; m++) {
        acc[0] += wp[m] * cs[2 * m];
        acc[1] += wp[m] * cs[2 * m + 1];
        acc[2] += wq[m] * cs[2 * m];
        acc[3] += wq[m] * cs[2 * m + 1];
    }
    return combine(form, acc);
}

void hk_slow_drift_factors(size_t n, const double *wq, const double *cs, double *r)
{
    double qc = 0, qs = 0;
    for (size_t i = 0; i < n; i++) {
        qc += wq[i] * cs[2 * i];
        qs += wq[i] * cs[2 * i + 1];
    }
    for (size_t i = 0; i < n; i++)
        r[i] = cs[2 * i] * qc + cs[2 * i + 1] * qs;
}

/* One row of the double sum: sum_j a_j Re[T_ij e^{i(theta_i - theta_j)}]. */
static double direct_row(size_t n, const double *a, const double *cs, const double *qtf,
                         size_t stride, size_t i)
{
    double ci = cs[2 * i], si = cs[2 * i + 1], row = 0.0;
    for (size_t j = 0; j < n; j++) {
        double cj = cs[2 * j], sj = cs[2 * j + 1];
        const double *e = qtf + 2 * ((i * n + j) * stride);
        row += a[j] * (e[0] * (ci * cj + si * sj) - e[1] * (si * cj - ci * sj));
    }
    return row;
}

double hk_qtf_force_direct(size_t n, const double *a, const double *omega,
                           const double *phase, const double *qtf, size_t stride, double t)
{
    /* cos and sin of every theta once; without the memory, one at a time */
    double *cs = malloc(2 * (n ? n : 1) * sizeof *cs), sum = 0.0;
    if (!cs) {
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < n; j++) {
                double d = (omega[i] - omega[j]) * t + phase[i] - phase[j];
                const double *e = qtf + 2 * ((i * n + j) * stride);
                sum += a[i] * a[j] * (e[0] * cos(d) - e[1] * sin(d));
            }
        return sum;
    }
    for (size_t i = 0; i < n; i++) {
        double th = omega[i] * t + phase[i];
        cs[2 * i] = cos(th);
        cs[2 * i + 1] = sin(th);
    }
    for (size_t i = 0; i < n; i++)
        sum += a[i] * direct_row(n, a, cs, qtf, stride, i);
    free(cs);
    return sum;
}

typedef struct pair_term {
    double dw, re, im;
} pair_term;

static int by_frequency(const void *x, const void *y)
{
    double a = ((const pair_term *)x)->dw, b = ((const pair_term *)y)->dw;
    return (a > b) - (a < b);
}

/* B_ij = A_i conj(A_j) T_ij with A = a e^{i phase}. */
static void pair_value(size_t n, const double *a, const double *phase, const double *qtf,
                       hk_qtf_form form, const double *diag, size_t stride, size_t i,
                       size_t j, double *re, double *im)
{
    double tr, ti = 0.0;
    if (qtf) {
        const double *e = qtf + 2 * ((i * n + j) * stride);
        tr = e[0];
        ti = e[1];
    } else {
        tr = hk_newman_value(form, diag[i * stride], diag[j * stride]);
    }
    double dphi = phase[i] - phase[j], c = cos(dphi), s = sin(dphi), aa = a[i] * a[j];
    *re = aa * (tr * c - ti * s);
    *im = aa * (tr * s + ti * c);
}

int hk_qtf_force_stats(size_t n, const double *a, const double *omega, const double *phase,
                       const double *qtf, hk_qtf_form form, const double *diag, size_t stride,
                       double *mean, double *std, hk_error *err)
{
    double wmax = 0.0;
    for (size_t i = 0; i < n; i++)
        wmax = fmax(wmax, fabs(omega[i]));
    double tol = 1e-9 * wmax;
    size_t cap = n > 1 ? n * (n - 1) / 2 : 1, np = 0;
    pair_term *p = malloc(cap * sizeof *p);
    if (!p)
        return hk_fail(err, HK_ENOMEM, "out of memory for %zu frequency pairs", cap);
    double c0 = 0.0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            double dw = omega[i] - omega[j], re, im;
            if (dw < -tol)   /* the conjugate of a term with dw > 0 */
                continue;
            pair_value(n, a, phase, qtf, form, diag, stride, i, j, &re, &im);
            if (dw <= tol)
                c0 += re;
            else
                p[np++] = (pair_term){dw, re, im};
        }
    qsort(p, np, sizeof *p, by_frequency);
    double var = 0.0;
    for (size_t k = 0; k < np;) {
        double start = p[k].dw, cr = 0.0, ci = 0.0;
        for (; k < np && p[k].dw - start <= tol; k++) {
            cr += p[k].re;
            ci += p[k].im;
        }
        var += 2.0 * (cr * cr + ci * ci);
    }
    free(p);
    *mean = c0;
    *std = sqrt(var);
    return HK_OK;
}
