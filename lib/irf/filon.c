/* filon.c -- Fourier integrals of piecewise-linear data, exact on each
 * interval.  The trigonometric weights depend only on the nodes and the
 * evaluation points, so they are built once per block of points and applied
 * to all functions at once by one matrix product (all M x M entries share
 * the table). */
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "irf.h"
#include "irf_internal.h"

/* Evaluation points per block: bounds the weight tables to 2 * 64 * nx
 * doubles whatever ny is. */
enum { BLOCK = 64, RESEED = 32 };

/* sin(th)/th and (sin th - th cos th)/th^2, by series near 0 where the
 * closed forms cancel. */
static void filon_factors(double th, double s, double c, double *S, double *G)
{
    if (fabs(th) < 0.2) {
        double t2 = th * th;
        *S = 1 - t2 / 6 * (1 - t2 / 20 * (1 - t2 / 42 * (1 - t2 / 72)));
        *G = th * (1.0 / 3 - t2 * (1.0 / 30 - t2 * (1.0 / 840 - t2 * (1.0 / 45360 -
                                                                       t2 / 3991680))));
    } else {
        *S = s / th;
        *G = (s - th * c) / (th * th);
    }
}

/* Adds interval k's contribution to the weight rows wc, ws (length nx) for
 * one point: the interval's centre angle has cosine cc, sine sc; its half
 * width angle th has cosine ct, sine st. */
static void add_interval(double *wc, double *ws, size_t k, double h, double th, double st,
                         double ct, double cc, double sc)
{
    double S, G;
    filon_factors(th, st, ct, &S, &G);
    double hh = 0.5 * h;
    if (wc) {
        wc[k] += hh * (cc * S + sc * G);
        wc[k + 1] += hh * (cc * S - sc * G);
    }
    if (ws) {
        ws[k] += hh * (sc * S - cc * G);
        ws[k + 1] += hh * (sc * S + cc * G);
    }
}

static int is_uniform(const double *y, size_t ny)
{
    if (ny < 3)
        return 0;
    double d = (y[ny - 1] - y[0]) / (double)(ny - 1);
    double tol = 1e-10 * fmax(fabs(y[0]), fabs(y[ny - 1]));
    for (size_t j = 0; j < ny; j++)
        if (fabs(y[j] - (y[0] + (double)j * d)) > tol)
            return 0;
    return d != 0;
}

/* Weights for points y[j0 .. j0+nj) with the angles advanced by rotation
 * along j (uniform points), re-seeded from sincos every RESEED points so that
 * rounding does not accumulate. */
static void weights_uniform(const double *x, size_t nx, double y0, double dy, size_t j0,
                            size_t nj, double *wc, double *ws)
{
    for (size_t k = 0; k + 1 < nx; k++) {
        double h = x[k + 1] - x[k], c = 0.5 * (x[k] + x[k + 1]);
        double rc = cos(c * dy), rs = sin(c * dy);
        double qc = cos(0.5 * h * dy), qs = sin(0.5 * h * dy);
        double cc = 0, sc = 0, ct = 0, st = 0;
        for (size_t j = 0; j < nj; j++) {
            double y = y0 + (double)(j0 + j) * dy;
            if (j % RESEED == 0) {
                cc = cos(c * y), sc = sin(c * y);
                ct = cos(0.5 * h * y), st = sin(0.5 * h * y);
            }
            add_interval(wc ? wc + j * nx : NULL, ws ? ws + j * nx : NULL, k, h, 0.5 * h * y,
                         st, ct, cc, sc);
            double c2 = cc * rc - sc * rs, s2 = sc * rc + cc * rs;
            double t2 = ct * qc - st * qs, u2 = st * qc + ct * qs;
            cc = c2, sc = s2, ct = t2, st = u2;
        }
    }
}

static void weights_general(const double *x, size_t nx, const double *y, size_t nj,
                            double *wc, double *ws)
{
    for (size_t j = 0; j < nj; j++)
        for (size_t k = 0; k + 1 < nx; k++) {
            double h = x[k + 1] - x[k], c = 0.5 * (x[k] + x[k + 1]);
            double th = 0.5 * h * y[j];
            add_interval(wc ? wc + j * nx : NULL, ws ? ws + j * nx : NULL, k, h, th,
                         sin(th), cos(th), cos(c * y[j]), sin(c * y[j]));
        }
}

int irf_filon(const double *x, size_t nx, const double *f, size_t nf, const double *y,
              size_t ny, double *cos_out, double *sin_out, hk_error *err)
{
    return irf_filon_pair(x, nx, f, f, nf, y, ny, cos_out, sin_out, err);
}

int irf_filon_pair(const double *x, size_t nx, const double *fc, const double *fs, size_t nf,
                   const double *y, size_t ny, double *cos_out, double *sin_out, hk_error *err)
{
    if (nx < 2)
        return hk_fail(err, HK_EINVAL, "Filon quadrature needs at least 2 nodes, got %zu", nx);
    for (size_t k = 0; k + 1 < nx; k++)
        if (!(x[k + 1] > x[k]))
            return hk_fail(err, HK_EINVAL, "Filon quadrature: nodes not ascending at %zu "
                           "(%.17g after %.17g)", k + 1, x[k + 1], x[k]);
    if (ny == 0 || nf == 0 || (!cos_out && !sin_out))
        return HK_OK;
    size_t nb = ny < BLOCK ? ny : BLOCK;
    double *wc = cos_out ? malloc(nb * nx * sizeof *wc) : NULL;
    double *ws = sin_out ? malloc(nb * nx * sizeof *ws) : NULL;
    if ((cos_out && !wc) || (sin_out && !ws)) {
        free(wc);
        free(ws);
        return hk_fail(err, HK_ENOMEM, "out of memory for %zu x %zu Filon weights", nb, nx);
    }
    int uniform = is_uniform(y, ny);
    double dy = uniform ? (y[ny - 1] - y[0]) / (double)(ny - 1) : 0;
    for (size_t j0 = 0; j0 < ny; j0 += nb) {
        size_t nj = ny - j0 < nb ? ny - j0 : nb;
        if (wc)
            memset(wc, 0, nj * nx * sizeof *wc);
        if (ws)
            memset(ws, 0, nj * nx * sizeof *ws);
        if (uniform)
            weights_uniform(x, nx, y[0], dy, j0, nj, wc, ws);
        else
            weights_general(x, nx, y + j0, nj, wc, ws);
        if (wc)
            cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)nj, (int)nf, (int)nx,
                        1.0, wc, (int)nx, fc, (int)nf, 0.0, cos_out + j0 * nf, (int)nf);
        if (ws)
            cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)nj, (int)nf, (int)nx,
                        1.0, ws, (int)nx, fs, (int)nf, 0.0, sin_out + j0 * nf, (int)nf);
    }
    free(wc);
    free(ws);
    return HK_OK;
}
