/* ssmodal.c -- least-squares residues of a real modal model and the
 * refinement of its poles (variable projection: the residues are always
 * the least-squares ones, only the poles are iterated on, by
 * Levenberg-Marquardt with a forward-difference Jacobian).  The poles are
 * parametrised as s = -exp(u), so they stay stable. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ssmodal.h"

/* The basis is re-anchored with exact exponentials this often. */
#define RESEED 64
/* Levenberg-Marquardt: first damping, stop when a step gains less than
 * this fraction, give up above this damping. */
#define LM_MU0 1e-3
#define LM_GAIN 1e-4
#define LM_MU_MAX 1e8

void ss_modal_free(ss_modal_work *w)
{
    double **arr[] = {&w->phi, &w->qr, &w->rhs, &w->res, &w->res2, &w->jac, &w->jtj,
                      &w->grad, &w->theta, &w->trial, &w->coef, &w->coef2, &w->re, &w->im,
                      &w->z};
    for (size_t i = 0; i < sizeof arr / sizeof *arr; i++) {
        free(*arr[i]);
        *arr[i] = NULL;
    }
    free(w->pair);
    w->pair = NULL;
}

int ss_modal_alloc(ss_modal_work *w, size_t nmax, size_t np)
{
    memset(w, 0, sizeof *w);
    w->nmax = nmax;
    w->np = np;
    size_t big = np * nmax;
    w->phi = malloc(big * sizeof(double));
    w->qr = malloc(big * sizeof(double));
    w->jac = malloc(big * sizeof(double));
    w->rhs = malloc(np * sizeof(double));
    w->res = malloc(np * sizeof(double));
    w->res2 = malloc(np * sizeof(double));
    w->jtj = malloc(nmax * nmax * sizeof(double));
    double **small[] = {&w->grad, &w->theta, &w->trial, &w->coef, &w->coef2, &w->re, &w->im};
    int ok = w->phi && w->qr && w->jac && w->rhs && w->res && w->res2 && w->jtj;
    for (size_t i = 0; i < sizeof small / sizeof *small; i++)
        ok = (*small[i] = malloc(nmax * sizeof(double))) != NULL && ok;
    w->z = malloc(4 * nmax * sizeof(double));
    w->pair = malloc(nmax);
    ok = ok && w->z && w->pair;
    if (!ok)
        ss_modal_free(w);
    return ok;
}

/* e^{lambda t} for pole k as (real, imaginary). */
static void pole_at(const ss_poles *p, size_t k, double t, double *za, double *zb)
{
    double g = exp(p->re[k] * t);
    *za = g * cos(p->im[k] * t);
    *zb = g * sin(p->im[k] * t);
}

/* phi[k][i] (column k of nb) at t = i h: e^{s t} for a real pole;
 * e^{s t} cos(w t) and -e^{s t} sin(w t) for a pair.  Advanced by complex
 * rotation. */
static void modal_basis(const ss_poles *p, double h, size_t nb, double *phi)
{
    size_t n = p->n;
    for (size_t k = 0; k < n; k++) {
        int pair = p->pair[k] && k + 1 < n;
        double qa, qb, za = 1, zb = 0, *c1 = phi + k * nb, *c2 = c1 + nb;
        pole_at(p, k, h, &qa, &qb);
        for (size_t i = 0; i < nb; i++) {
            if (i % RESEED == 0)
                pole_at(p, k, (double)i * h, &za, &zb);
            c1[i] = za;
            if (pair)
                c2[i] = -zb;
            double a2 = za * qa - zb * qb;
            zb = za * qb + zb * qa;
            za = a2;
        }
        k += (size_t)pair;
    }
}

/* Least squares min |a x - y| by Householder QR, a column-major [n][nb]
 * and y [nb] overwritten; x [n].  0 on success, 1 when a is numerically
 * rank deficient. */
static int qr_solve(double *a, size_t nb, size_t n, double *y, double *x)
{
    double rmax = 0;
    for (size_t k = 0; k < n; k++) {
        double *ak = a + k * nb, norm = 0;
        for (size_t i = k; i < nb; i++)
            norm += ak[i] * ak[i];
        norm = sqrt(norm);
        if (!(norm > 0) || norm <= 1e-13 * rmax)
            return 1;
        rmax = fmax(rmax, norm);
        double alpha = ak[k] > 0 ? -norm : norm;   /* v = a_k - alpha e_k */
        double vv = 2 * norm * (norm + fabs(ak[k]));   /* |v|^2 */
        ak[k] -= alpha;
        for (size_t j = k + 1; j < n; j++) {
            double *aj = a + j * nb, d = 0;
            for (size_t i = k; i < nb; i++)
                d += ak[i] * aj[i];
            d *= 2 / vv;
            for (size_t i = k; i < nb; i++)
                aj[i] -= d * ak[i];
        }
        double d = 0;
        for (size_t i = k; i < nb; i++)
            d += ak[i] * y[i];
        d *= 2 / vv;
        for (size_t i = k; i < nb; i++)
            y[i] -= d * ak[i];
        ak[k] = alpha;   /* R's diagonal */
    }
    for (size_t k = n; k-- > 0;) {
        double v = y[k];
        for (size_t j = k + 1; j < n; j++)
            v -= a[j * nb + k] * x[j];
        x[k] = v / a[k * nb + k];
    }
    return 0;
}

/* Least-squares residues into coef and, when res is given, the residual
 * vector phi coef - y; returns its sum of squares. */
static double project(ss_modal_work *w, const ss_poles *p, const ss_samples *y, double *coef,
                      double *res)
{
    size_t n = p->n, nb = y->n;
    modal_basis(p, y->h, nb, w->phi);
    memcpy(w->qr, w->phi, nb * n * sizeof *w->qr);
    for (size_t i = 0; i < nb; i++)
        w->rhs[i] = y->k[i * y->stride];
    if (qr_solve(w->qr, nb, n, w->rhs, coef))
        return INFINITY;
    double ss = 0;
    for (size_t i = 0; i < nb; i++) {
        double v = -y->k[i * y->stride];
        for (size_t k = 0; k < n; k++)
            v += w->phi[k * nb + i] * coef[k];
        if (res)
            res[i] = v;
        ss += v * v;
    }
    return isfinite(ss) ? ss : INFINITY;
}

double ss_fit_residues(ss_modal_work *w, const ss_poles *p, const ss_samples *y, double *coef)
{
    return project(w, p, y, coef, NULL);
}

double ss_model_misfit(ss_modal_work *w, const ss_poles *p, const double *coef,
                       const ss_samples *y)
{
    size_t n = p->n;
    double *za = w->z, *zb = za + n, *qa = zb + n, *qb = qa + n;
    for (size_t k = 0; k < n; k++)
        pole_at(p, k, y->h, &qa[k], &qb[k]);
    double ss = 0;
    for (size_t i = 0; i < y->n; i++) {
        double v = -y->k[i * y->stride];
        for (size_t k = 0; k < n; k++) {
            if (i % RESEED == 0)
                pole_at(p, k, (double)i * y->h, &za[k], &zb[k]);
            int pair = p->pair[k] && k + 1 < n;
            v += coef[k] * za[k] - (pair ? coef[k + 1] * zb[k] : 0);
            double a2 = za[k] * qa[k] - zb[k] * qb[k];
            zb[k] = za[k] * qb[k] + zb[k] * qa[k];
            za[k] = a2;
            k += (size_t)pair;
        }
        ss += v * v;
    }
    return isfinite(ss) ? ss : INFINITY;
}

/* ---- refinement ------------------------------------------------------------ */

/* Parameters theta from poles: u = ln(-s) per block, then w for a pair. */
static void to_theta(const ss_poles *p, double *theta)
{
    for (size_t k = 0; k < p->n; k++) {
        theta[k] = log(-p->re[k]);
        if (p->pair[k] && k + 1 < p->n) {
            theta[k + 1] = p->im[k];
            k++;
        }
    }
}

/* Poles q (structure of p) from theta, u kept within [ulo, uhi]. */
static void from_theta(const ss_poles *p, const double *theta, double ulo, double uhi,
                       ss_poles *q)
{
    q->n = p->n;
    for (size_t k = 0; k < p->n; k++) {
        double u = fmin(fmax(theta[k], ulo), uhi);
        q->re[k] = -exp(u);
        q->im[k] = 0;
        q->pair[k] = p->pair[k];
        if (p->pair[k] && k + 1 < p->n) {
            double om = fabs(theta[k + 1]);
            q->re[k + 1] = q->re[k];
            q->im[k] = om;
            q->im[k + 1] = -om;
            q->pair[k + 1] = 0;
            k++;
        }
    }
}

static double theta_step(const double *theta, size_t i)
{
    return 1e-6 * fmax(fabs(theta[i]), 1.0);
}

/* Forward-difference Jacobian of the residual vector (res at theta) into
 * jac [nb][n]; 0 on success. */
static int jacobian(ss_modal_work *w, const ss_poles *p, const ss_samples *y, double ulo,
                    double uhi, ss_poles *q)
{
    size_t n = p->n, nb = y->n;
    memcpy(w->trial, w->theta, n * sizeof *w->trial);
    for (size_t i = 0; i < n; i++) {
        double h = theta_step(w->theta, i);
        w->trial[i] = w->theta[i] + h;
        from_theta(p, w->trial, ulo, uhi, q);
        if (!isfinite(project(w, q, y, w->coef2, w->res2)))
            return 1;
        for (size_t j = 0; j < nb; j++)
            w->jac[j * n + i] = (w->res2[j] - w->res[j]) / h;
        w->trial[i] = w->theta[i];
    }
    return 0;
}

/* Normal equations J^T J, J^T r. */
static void normal_equations(ss_modal_work *w, size_t n, size_t nb)
{
    memset(w->jtj, 0, n * n * sizeof *w->jtj);
    memset(w->grad, 0, n * sizeof *w->grad);
    for (size_t j = 0; j < nb; j++) {
        const double *row = w->jac + j * n;
        for (size_t a = 0; a < n; a++) {
            w->grad[a] += row[a] * w->res[j];
            for (size_t b = 0; b <= a; b++)
                w->jtj[a * n + b] += row[a] * row[b];
        }
    }
    for (size_t a = 0; a < n; a++)
        for (size_t b = 0; b < a; b++)
            w->jtj[b * n + a] = w->jtj[a * n + b];
}

/* One damped step: trial = theta - (J^T J + mu diag)^-1 J^T r; 0 on
 * success.  Uses qr as the n x n scratch. */
static int damped_step(ss_modal_work *w, size_t n, double mu)
{
    double *m = w->qr;
    for (size_t a = 0; a < n; a++) {
        for (size_t b = 0; b < n; b++)
            m[a * n + b] = w->jtj[a * n + b];
        m[a * n + a] += mu * (w->jtj[a * n + a] + 1e-12);
        w->trial[a] = -w->grad[a];
    }
    if (LAPACKE_dposv(LAPACK_ROW_MAJOR, 'L', (lapack_int)n, 1, m, (lapack_int)n, w->trial, 1) !=
        0)
        return 1;
    for (size_t a = 0; a < n; a++)
        w->trial[a] += w->theta[a];
    return 0;
}

double ss_refine_poles(ss_modal_work *w, ss_poles *p, const ss_samples *y, int max_iter)
{
    size_t n = p->n, nb = y->n;
    /* decay rates between 1e-3 / (span) and 20 / h */
    double ulo = log(1e-3 / ((double)nb * y->h)), uhi = log(20 / y->h);
    ss_poles q = {n, w->re, w->im, w->pair};
    to_theta(p, w->theta);
    double f = project(w, p, y, w->coef, w->res), mu = LM_MU0;
    for (int it = 0; it < max_iter && isfinite(f) && f > 0; it++) {
        if (jacobian(w, p, y, ulo, uhi, &q))
            break;
        normal_equations(w, n, nb);
        double ft = INFINITY;
        while (mu < LM_MU_MAX) {
            if (!damped_step(w, n, mu)) {
                from_theta(p, w->trial, ulo, uhi, &q);
                ft = project(w, &q, y, w->coef2, w->res2);
                if (ft < f)
                    break;
            }
            mu *= 4;
        }
        if (!(ft < f))
            break;
        double gain = (f - ft) / f;
        f = ft;
        memcpy(w->theta, w->trial, n * sizeof *w->theta);
        memcpy(w->res, w->res2, nb * sizeof *w->res);
        mu = fmax(mu / 3, 1e-12);
        if (gain < LM_GAIN)
            break;
    }
    from_theta(p, w->theta, ulo, uhi, &q);
    memcpy(p->re, q.re, n * sizeof *p->re);
    memcpy(p->im, q.im, n * sizeof *p->im);
    memcpy(p->pair, q.pair, n);
    return f;
}
