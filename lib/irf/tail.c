/* tail.c -- the ends of the frequency range.
 *
 * Low end: B falls linearly to 0 at w = 0 (so B / w is constant on
 * [0, w_0]) and A is held at A(w_0).
 * High end (IRF_TAIL_FIT): B ~ c / w^n with n from a least-squares line
 * through log |B| against log w over the last points and c matching the
 * last value, sampled on geometric nodes w_N r^k up to IRF_TAIL_REACH w_N
 * (the Filon rule then integrates its piecewise-linear interpolant like the
 * data).  An entry whose last points change sign, vanish or decay slower
 * than 1 / w^1.5 (not yet asymptotic, or irregular frequencies) falls to 0
 * over the first tail interval instead.  A - A_inf ~ -K(0) / w^2, the
 * asymptote of A - A_inf = -(1/w) int K sin(w t) dt, with K(0) from B and its
 * tail (not the last A, which irregular frequencies often spoil); the data
 * join it linearly over the first tail interval.
 * IRF_TAIL_CUT: everything stops at w_N, as in most time-domain codes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "irf_internal.h"

/* Slowest decay accepted as asymptotic, and a bound for a sane fit. */
#define TAIL_MIN_EXPONENT 1.5
#define TAIL_MAX_EXPONENT 30.0

int irf_grid_build(irf_grid *g, const irf_input *in, int tail, hk_error *err)
{
    double wn = in->w[in->nw - 1];
    size_t next = 0;
    if (tail == IRF_TAIL_FIT)
        next = (size_t)ceil(log(IRF_TAIL_REACH) / log(IRF_TAIL_RATIO));
    g->next = next;
    g->nx = in->nw + 1 + next;
    g->x = malloc(g->nx * sizeof *g->x);
    if (!g->x)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    g->x[0] = 0;
    memcpy(g->x + 1, in->w, in->nw * sizeof *g->x);
    for (size_t k = 0; k < next; k++)
        g->x[in->nw + 1 + k] = wn * pow(IRF_TAIL_RATIO, (double)(k + 1));
    return HK_OK;
}

void irf_grid_free(irf_grid *g)
{
    free(g->x);
    g->x = NULL;
    g->nx = g->next = 0;
}

/* Number of last frequencies the tail is fitted to. */
static size_t fit_points(size_t nw)
{
    size_t p = nw / 10;
    if (p < 4)
        p = 4;
    if (p > 10)
        p = 10;
    return p;
}

/* Exponent n of |B| ~ c / w^n over the last p points of entry e, or 0 when
 * they are not a clean power-law decay. */
static double fit_exponent(const irf_input *in, size_t e, size_t p)
{
    if (in->nw < p + 2)
        return 0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    double sign = in->B[(in->nw - 1) * in->mm + e];
    for (size_t k = in->nw - p; k < in->nw; k++) {
        double b = in->B[k * in->mm + e];
        if (b == 0 || (b > 0) != (sign > 0))
            return 0;
        double lx = log(in->w[k]), ly = log(fabs(b));
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    double np = (double)p, den = np * sxx - sx * sx;
    if (!(den > 0))
        return 0;
    double n = -(np * sxy - sx * sy) / den;
    return n >= TAIL_MIN_EXPONENT && n <= TAIL_MAX_EXPONENT ? n : 0;
}

int irf_tail_damping(const irf_grid *g, const irf_input *in, int tail, double *bx,
                     double *bw, irf_tail_info *info, hk_error *err)
{
    size_t mm = in->mm, nw = in->nw;
    memset(info, 0, sizeof *info);
    info->n = calloc(mm, sizeof *info->n);
    if (!info->n)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    info->npoints = fit_points(nw);
    info->nmin = INFINITY;
    info->nmax = 0;
    for (size_t e = 0; e < mm; e++) {
        bx[e] = 0;
        bw[e] = in->B[e] / in->w[0];
        for (size_t k = 0; k < nw; k++) {
            bx[(k + 1) * mm + e] = in->B[k * mm + e];
            bw[(k + 1) * mm + e] = in->B[k * mm + e] / in->w[k];
        }
        if (tail != IRF_TAIL_FIT)
            continue;
        double n = fit_exponent(in, e, info->npoints);
        info->n[e] = n;
        if (n > 0) {
            info->nfit++;
            info->nmin = fmin(info->nmin, n);
            info->nmax = fmax(info->nmax, n);
        } else {
            info->ncut++;
        }
        double wn = in->w[nw - 1], bn = in->B[(nw - 1) * mm + e];
        for (size_t k = 0; k < g->next; k++) {
            size_t node = nw + 1 + k;
            double x = g->x[node];
            double b = n > 0 ? bn * pow(wn / x, n) : 0;
            bx[node * mm + e] = b;
            bw[node * mm + e] = b / x;
        }
    }
    if (tail != IRF_TAIL_FIT)
        info->ncut = mm;
    if (info->nfit == 0)
        info->nmin = 0;
    return HK_OK;
}

void irf_tail_added_mass(const irf_grid *g, const irf_input *in, double *ax, double *shapes)
{
    size_t mm = in->mm, nw = in->nw;
    for (size_t e = 0; e < mm; e++) {
        ax[e] = in->A[e];
        for (size_t k = 0; k < nw; k++)
            ax[(k + 1) * mm + e] = in->A[k * mm + e];
        for (size_t k = 0; k < g->next; k++)
            ax[(nw + 1 + k) * mm + e] = 0;
    }
    for (size_t k = 0; k <= nw; k++) {
        shapes[2 * k] = 1;
        shapes[2 * k + 1] = 0;
    }
    for (size_t k = 0; k < g->next; k++) {
        double r = 1 / g->x[nw + 1 + k];
        shapes[2 * (nw + 1 + k)] = 0;
        shapes[2 * (nw + 1 + k) + 1] = -r * r;
    }
}
