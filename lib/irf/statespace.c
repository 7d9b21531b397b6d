/* statespace.c -- a state-space realisation of each K_ij (Kung 1978: SVD of
 * the Hankel matrix of the Markov parameters h_k = D K(k D), k >= 1, on a
 * grid D = a multiple of dt), converted to continuous time by the bilinear
 * (Tustin) map, so that
 *   x' = a x + b u,  y = c x,  c e^{a t} b ~ K_ij(t)
 * replaces the convolution.  The order is the smallest whose impulse
 * response fits K_ij within the tolerance (relative RMS over the time grid)
 * and is stable; b is scaled to unit 2-norm, so c carries K's units. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "irf_internal.h"

/* Rows (= columns) of the Hankel matrix. */
#define HANKEL_SIZE 60

/* E = expm(A h) for an n x n matrix, by scaling and squaring of the Taylor
 * series (the norm is at most 1/2 after scaling, 20 terms). */
static void expm(const double *a, size_t n, double h, double *e, double *w1, double *w2)
{
    double norm = 0;
    for (size_t j = 0; j < n; j++) {
        double s = 0;
        for (size_t i = 0; i < n; i++)
            s += fabs(a[i * n + j]) * h;
        norm = fmax(norm, s);
    }
    int sq = norm > 0.5 ? (int)ceil(log2(norm / 0.5)) : 0;
    double f = h / ldexp(1.0, sq);
    /* e = I + X + X^2/2! + ..., term in w1 */
    for (size_t i = 0; i < n * n; i++) {
        e[i] = (i % (n + 1) == 0) ? 1 : 0;
        w1[i] = e[i];
    }
    for (int k = 1; k <= 20; k++) {
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < n; j++) {
                double s = 0;
                for (size_t l = 0; l < n; l++)
                    s += w1[i * n + l] * a[l * n + j];
                w2[i * n + j] = s * f / k;
            }
        memcpy(w1, w2, n * n * sizeof *w1);
        for (size_t i = 0; i < n * n; i++)
            e[i] += w1[i];
    }
    for (int q = 0; q < sq; q++) {
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < n; j++) {
                double s = 0;
                for (size_t l = 0; l < n; l++)
                    s += e[i * n + l] * e[l * n + j];
                w2[i * n + j] = s;
            }
        memcpy(e, w2, n * n * sizeof *e);
    }
}

typedef struct fit_work {
    size_t r;                 /* Hankel size */
    double *u, *sv, *vt;      /* SVD of the Hankel matrix */
    double *o, *od, *ad, *ip, *ac, *bc, *cc, *e, *w1, *w2, *x, *x2, *wr, *wi;
    lapack_int *piv;
} fit_work;

static void work_free(fit_work *w)
{
    free(w->u);
    free(w->sv);
    free(w->vt);
    free(w->o);
    free(w->od);
    free(w->ad);
    free(w->ip);
    free(w->ac);
    free(w->bc);
    free(w->cc);
    free(w->e);
    free(w->w1);
    free(w->w2);
    free(w->x);
    free(w->x2);
    free(w->wr);
    free(w->wi);
    free(w->piv);
}

static int work_alloc(fit_work *w, size_t r, size_t nmax)
{
    memset(w, 0, sizeof *w);
    w->r = r;
    size_t nn = nmax * nmax;
    w->u = malloc(r * r * sizeof(double));
    w->sv = malloc(r * sizeof(double));
    w->vt = malloc(r * r * sizeof(double));
    w->o = malloc(r * nmax * sizeof(double));
    w->od = malloc(r * nmax * sizeof(double));
    w->ad = malloc(nn * sizeof(double));
    w->ip = malloc(nn * sizeof(double));
    w->ac = malloc(nn * sizeof(double));
    w->bc = malloc(nmax * sizeof(double));
    w->cc = malloc(nmax * sizeof(double));
    w->e = malloc(nn * sizeof(double));
    w->w1 = malloc(nn * sizeof(double));
    w->w2 = malloc(nn * sizeof(double));
    w->x = malloc(nmax * sizeof(double));
    w->x2 = malloc(nmax * sizeof(double));
    w->wr = malloc(nmax * sizeof(double));
    w->wi = malloc(nmax * sizeof(double));
    w->piv = malloc(nmax * sizeof(lapack_int));
    return w->u && w->sv && w->vt && w->o && w->od && w->ad && w->ip && w->ac && w->bc &&
           w->cc && w->e && w->w1 && w->w2 && w->x && w->x2 && w->wr && w->wi && w->piv;
}

/* Continuous (ac, bc, cc) of order n from the SVD in w; 0 on success, 1
 * when a step is singular or the result unstable. */
static int realise(fit_work *w, size_t n, double step)
{
    size_t r = w->r;
    for (size_t i = 0; i < r; i++)
        for (size_t k = 0; k < n; k++)
            w->o[i * n + k] = w->u[i * r + k] * sqrt(w->sv[k]);
    /* ad = pinv(o[0:r-1]) o[1:r], by least squares */
    double *up = w->od;   /* r-1 x n copy, overwritten by dgels */
    memcpy(up, w->o, (r - 1) * n * sizeof *up);
    double *rhs = malloc(r * n * sizeof *rhs);
    if (!rhs)
        return 1;
    memcpy(rhs, w->o + n, (r - 1) * n * sizeof *rhs);
    lapack_int info = LAPACKE_dgels(LAPACK_ROW_MAJOR, 'N', (lapack_int)(r - 1), (lapack_int)n,
                                    (lapack_int)n, up, (lapack_int)n, rhs, (lapack_int)n);
    if (info == 0)
        memcpy(w->ad, rhs, n * n * sizeof *w->ad);
    free(rhs);
    if (info != 0)
        return 1;
    /* Tustin: ac = (2/D)(I + ad)^-1 (ad - I), bc = (4/D)(I + ad)^-1 bd,
     * cc = cd (I + ad)^-1 */
    for (size_t i = 0; i < n * n; i++)
        w->ip[i] = w->ad[i] + (i % (n + 1) == 0);
    if (LAPACKE_dgetrf(LAPACK_ROW_MAJOR, (lapack_int)n, (lapack_int)n, w->ip, (lapack_int)n,
                       w->piv) != 0)
        return 1;
    for (size_t i = 0; i < n * n; i++)
        w->ac[i] = (w->ad[i] - (i % (n + 1) == 0)) * 2 / step;
    for (size_t k = 0; k < n; k++)
        w->bc[k] = 4 / step * sqrt(w->sv[k]) * w->vt[k * r];   /* bd = (S^1/2 V^T)[:, 0] */
    if (LAPACKE_dgetrs(LAPACK_ROW_MAJOR, 'N', (lapack_int)n, (lapack_int)n, w->ip,
                       (lapack_int)n, w->piv, w->ac, (lapack_int)n) != 0 ||
        LAPACKE_dgetrs(LAPACK_ROW_MAJOR, 'N', (lapack_int)n, 1, w->ip, (lapack_int)n, w->piv,
                       w->bc, 1) != 0)
        return 1;
    /* cc = cd (I + ad)^-1: solve (I + ad)^T cc^T = cd^T */
    for (size_t k = 0; k < n; k++)
        w->cc[k] = w->o[k];
    if (LAPACKE_dgetrs(LAPACK_ROW_MAJOR, 'T', (lapack_int)n, 1, w->ip, (lapack_int)n, w->piv,
                       w->cc, 1) != 0)
        return 1;
    memcpy(w->e, w->ac, n * n * sizeof *w->e);
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)n, w->e, (lapack_int)n, w->wr,
                      w->wi, NULL, 1, NULL, 1) != 0)
        return 1;
    for (size_t k = 0; k < n; k++)
        if (!(w->wr[k] < 0))
            return 1;
    return 0;
}

/* Relative RMS error of c e^{a t} b against K on the time grid. */
static double fit_error(fit_work *w, size_t n, const irf_result *r, size_t e)
{
    expm(w->ac, n, r->dt, w->e, w->w1, w->w2);
    memcpy(w->x, w->bc, n * sizeof *w->x);
    double num = 0, den = 0;
    for (size_t j = 0; j < r->nt; j++) {
        double y = 0;
        for (size_t k = 0; k < n; k++)
            y += w->cc[k] * w->x[k];
        double kv = r->K[j * r->mm + e];
        num += (y - kv) * (y - kv);
        den += kv * kv;
        for (size_t i = 0; i < n; i++) {
            double s = 0;
            for (size_t k = 0; k < n; k++)
                s += w->e[i * n + k] * w->x[k];
            w->x2[i] = s;
        }
        memcpy(w->x, w->x2, n * sizeof *w->x);
    }
    return den > 0 && isfinite(num) ? sqrt(num / den) : INFINITY;
}

/* Hankel matrix of h_k = D K(k D) over the first 2r - 1 steps of D =
 * stride dt, then its SVD into w. */
static int hankel_svd(fit_work *w, const irf_result *r, size_t e, size_t stride)
{
    size_t n = w->r;
    double *h = malloc(n * n * sizeof *h), *sup = malloc(n * sizeof *sup);
    if (!h || !sup) {
        free(h);
        free(sup);
        return 1;
    }
    double step = (double)stride * r->dt;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            size_t idx = (i + j + 1) * stride;
            h[i * n + j] = idx < r->nt ? step * r->K[idx * r->mm + e] : 0;
        }
    lapack_int info = LAPACKE_dgesvd(LAPACK_ROW_MAJOR, 'S', 'S', (lapack_int)n, (lapack_int)n,
                                     h, (lapack_int)n, w->sv, w->u, (lapack_int)n, w->vt,
                                     (lapack_int)n, sup);
    free(h);
    free(sup);
    return info != 0;
}

/* Fits entry e; writes order, matrices (padded to nmax) and error. */
static void fit_entry(fit_work *w, irf_result *r, size_t e, double tol, size_t nmax)
{
    size_t nn = nmax * nmax;
    double window = fmin(r->t[r->nt - 1], fmax(2 * r->memory[e], 10 * r->dt));
    size_t stride = (size_t)ceil(window / r->dt / (double)(2 * w->r - 1));
    if (stride < 1)
        stride = 1;
    r->ss_err[e] = INFINITY;
    if (hankel_svd(w, r, e, stride))
        return;
    double best = INFINITY;
    size_t best_n = 0;
    for (size_t n = 1; n <= nmax && n < w->r; n++) {
        if (!(w->sv[n - 1] > 0) || realise(w, n, (double)stride * r->dt))
            continue;
        double err = fit_error(w, n, r, e);
        if (err < best) {
            best = err;
            best_n = n;
            double beta = 0;
            for (size_t k = 0; k < n; k++)
                beta += w->bc[k] * w->bc[k];
            beta = sqrt(beta);
            memset(r->ss_a + e * nn, 0, nn * sizeof *r->ss_a);
            memset(r->ss_b + e * nmax, 0, nmax * sizeof *r->ss_b);
            memset(r->ss_c + e * nmax, 0, nmax * sizeof *r->ss_c);
            for (size_t i = 0; i < n; i++) {
                for (size_t k = 0; k < n; k++)
                    r->ss_a[e * nn + i * nmax + k] = w->ac[i * n + k];
                r->ss_b[e * nmax + i] = w->bc[i] / beta;
                r->ss_c[e * nmax + i] = w->cc[i] * beta;
            }
        }
        if (best <= tol)
            break;
    }
    r->ss_order[e] = (long long)best_n;
    r->ss_err[e] = best;
}

int irf_state_space(irf_result *r, double tol, int max_order, hk_error *err)
{
    size_t nmax = max_order > 0 ? (size_t)max_order : 20, mm = r->mm;
    size_t hs = HANKEL_SIZE;
    if (2 * hs > r->nt)
        hs = r->nt / 2;
    if (hs < 3)
        return hk_fail(err, HK_EINVAL, "state-space fit: %zu time steps are too few", r->nt);
    if (nmax >= hs)
        nmax = hs - 1;
    r->ss_nmax = nmax;
    r->ss_order = calloc(mm, sizeof *r->ss_order);
    r->ss_a = calloc(mm * nmax * nmax, sizeof *r->ss_a);
    r->ss_b = calloc(mm * nmax, sizeof *r->ss_b);
    r->ss_c = calloc(mm * nmax, sizeof *r->ss_c);
    r->ss_err = calloc(mm, sizeof *r->ss_err);
    fit_work w;
    int ok = work_alloc(&w, hs, nmax);
    if (!ok || !r->ss_order || !r->ss_a || !r->ss_b || !r->ss_c || !r->ss_err) {
        work_free(&w);
        return hk_fail(err, HK_ENOMEM, "out of memory for the state-space fit");
    }
    for (size_t e = 0; e < mm; e++)
        if (!r->negligible[e])
            fit_entry(&w, r, e, tol, nmax);
    work_free(&w);
    return HK_OK;
}
