/* filon.c -- Fourier integrals of piecewise-linear data, exact on each
 * interval.  The trigonometric weights depend only on the nodes and the
 * evaluation points, so they are built once per block of points and applied
 * to all functions at once by matrix products (all M x M entries, and every
 * integral of the same kind, share the table).
 *
 * The weights of one point y for node k come from the intervals on either
 * side: interval k (centre c, half width hh = h/2, theta = hh y) gives
 *   cos: hh (cos cy S + sin cy G) to node k, hh (cos cy S - sin cy G) to k+1,
 *   sin: hh (sin cy S - cos cy G) to node k, hh (sin cy S + cos cy G) to k+1,
 * with S = sin(theta)/theta, G = (sin theta - theta cos theta)/theta^2.
 * The angles are advanced by rotation rather than computed afresh: along
 * the points when they are uniform (vectorised over the intervals), else
 * along the nodes when those are uniform; either way re-anchored with exact
 * sines and cosines every RESEED steps, so rounding does not accumulate. */
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "irf.h"
#include "irf_internal.h"

/* Re-anchoring interval of the rotations.  A block of points holds at most
 * TABLE_BYTES per table (so that it stays in cache and its buffer is reused
 * rather than mapped afresh), and between MIN_BLOCK and MAX_BLOCK points;
 * the rotations run on across blocks. */
enum { RESEED = 64, MIN_BLOCK = 16, MAX_BLOCK = 256 };
#define TABLE_BYTES (96.0 * 1024)
/* Below this |theta| S and G come from their series. */
#define SERIES_BELOW 0.2
/* Relative deviation from a uniform spacing still treated as uniform. */
#define UNIFORM_TOL 1e-12

/* sin(th)/th and (sin th - th cos th)/th^2 for sin th = s, cos th = c, by
 * series for |th| < SERIES_BELOW where the closed forms cancel.  Both are
 * computed and blended with a 0/1 weight made without a comparison, so
 * that loops over intervals vectorise (a comparison would be a branch
 * under the default trapping-math rules). */
static inline void filon_factors(double th, double s, double c, double *S, double *G)
{
    double t2 = th * th;
    double ss = 1 - t2 * (1.0 / 6) * (1 - t2 * (1.0 / 20) * (1 - t2 * (1.0 / 42) *
                                                                  (1 - t2 * (1.0 / 72))));
    double gs = th * (1.0 / 3 - t2 * (1.0 / 30 - t2 * (1.0 / 840 - t2 * (1.0 / 45360 -
                                                                        t2 * (1.0 / 3991680)))));
    double m = 0.5 - copysign(0.5, fabs(th) - SERIES_BELOW);   /* 1: series, 0: closed */
    double inv = 1 / (th + m);   /* 1/th where used; finite where not */
    double sc = s * inv, gc = (s - th * c) * inv * inv;
    *S = m * ss + (1 - m) * sc;
    *G = m * gs + (1 - m) * gc;
}

static int is_uniform(const double *y, size_t ny)
{
    if (ny < 3)
        return 0;
    double d = (y[ny - 1] - y[0]) / (double)(ny - 1);
    double tol = UNIFORM_TOL * fmax(fabs(y[0]), fabs(y[ny - 1]));
    for (size_t j = 0; j < ny; j++)
        if (fabs(y[j] - (y[0] + (double)j * d)) > tol)
            return 0;
    return d != 0;
}

/* Scratch for the weight tables, allocated once per call. */
typedef struct filon_work {
    size_t nx, nb;             /* nodes, points per block */
    double *wc, *ws;           /* [nb][nx] tables, NULL when not needed */
    double *hh, *cen;          /* [nx-1] half widths, centres */
    double *cc, *sc, *ct, *st; /* [nx-1] rotating cos/sin of the centre and half-width angles */
    double *rc, *rs, *qc, *qs; /* [nx-1] their rotations per point step */
    double *lc, *ls;           /* [nx] contributions to the left (cos, sin) */
    double *a, *b;             /* [nx] hh S, hh G per interval */
} filon_work;

static void work_free(filon_work *w)
{
    free(w->wc);
    free(w->ws);
    free(w->hh);   /* one block holds all the [nx] arrays */
    memset(w, 0, sizeof *w);
}

static int work_alloc(filon_work *w, size_t nx, size_t ny, int want_cos, int want_sin)
{
    memset(w, 0, sizeof *w);
    size_t nb = (size_t)(TABLE_BYTES / (8.0 * (double)nx));
    nb = nb < MIN_BLOCK ? MIN_BLOCK : nb > MAX_BLOCK ? MAX_BLOCK : nb;
    w->nx = nx;
    w->nb = ny < nb ? ny : nb;
    w->wc = want_cos ? malloc(w->nb * nx * sizeof *w->wc) : NULL;
    w->ws = want_sin ? malloc(w->nb * nx * sizeof *w->ws) : NULL;
    w->hh = malloc(14 * nx * sizeof *w->hh);
    if ((want_cos && !w->wc) || (want_sin && !w->ws) || !w->hh) {
        work_free(w);
        return 0;
    }
    double *p = w->hh;
    double **arr[] = {&w->hh, &w->cen, &w->cc, &w->sc, &w->ct, &w->st,
                      &w->rc, &w->rs, &w->qc, &w->qs, &w->lc, &w->ls, &w->a, &w->b};
    for (size_t i = 0; i < sizeof arr / sizeof *arr; i++)
        *arr[i] = p + i * nx;
    return 1;
}

/* Row of weights from the per-interval left (l) and right (r) parts:
 * w[0] = l[0], w[k] = l[k] + r[k-1], w[n-1] = r[n-2]; r[k-1] is already
 * in w[k]. */
static void join_row(double *restrict w, const double *restrict l, size_t nx)
{
    w[0] = l[0];
    for (size_t k = 1; k + 1 < nx; k++)
        w[k] += l[k];
}

/* a = hh S, b = hh G for every interval at point y. */
static void interval_factors(size_t ni, const double *restrict hh, const double *restrict ct,
                             const double *restrict st, double y, double *restrict a,
                             double *restrict b)
{
    for (size_t k = 0; k < ni; k++) {
        double S, G;
        filon_factors(hh[k] * y, st[k], ct[k], &S, &G);
        a[k] = hh[k] * S;
        b[k] = hh[k] * G;
    }
}

/* Left parts into l, right parts into r[k] = w[k + 1] (sign -1: the cosine
 * row from p = cos cy, q = sin cy; sign +1 with p, q swapped and b negated
 * gives the sine row, below). */
static void parts(size_t ni, const double *restrict a, const double *restrict b,
                  const double *restrict p, const double *restrict q, double sb,
                  double *restrict l, double *restrict r)
{
    for (size_t k = 0; k < ni; k++) {
        double u = a[k] * p[k], v = sb * b[k] * q[k];
        l[k] = u + v;
        r[k] = u - v;
    }
}

/* Rows (cos into wc, sin into ws, either NULL) from the factors in a, b
 * and the centre angles' cosines and sines. */
static void rows_from_factors(filon_work *w, double *wc, double *ws)
{
    size_t nx = w->nx;
    if (wc) {   /* l = a cos + b sin, r = a cos - b sin */
        parts(nx - 1, w->a, w->b, w->cc, w->sc, 1.0, w->lc, wc + 1);
        join_row(wc, w->lc, nx);
    }
    if (ws) {   /* l = a sin - b cos, r = a sin + b cos */
        parts(nx - 1, w->a, w->b, w->sc, w->cc, -1.0, w->ls, ws + 1);
        join_row(ws, w->ls, nx);
    }
}

/* One row for point y from the current centre and half-width angles. */
static void row_from_angles(filon_work *w, double y, double *wc, double *ws)
{
    interval_factors(w->nx - 1, w->hh, w->ct, w->st, y, w->a, w->b);
    rows_from_factors(w, wc, ws);
}

static void set_angles(filon_work *w, double y)
{
    for (size_t k = 0; k + 1 < w->nx; k++) {
        w->cc[k] = cos(w->cen[k] * y), w->sc[k] = sin(w->cen[k] * y);
        w->ct[k] = cos(w->hh[k] * y), w->st[k] = sin(w->hh[k] * y);
    }
}

/* (c, s) <- (c, s) rotated by (rc, rs), elementwise. */
static void rotate(size_t n, double *restrict c, double *restrict s, const double *restrict rc,
                   const double *restrict rs)
{
    for (size_t k = 0; k < n; k++) {
        double c2 = c[k] * rc[k] - s[k] * rs[k], s2 = s[k] * rc[k] + c[k] * rs[k];
        c[k] = c2, s[k] = s2;
    }
}

static void rotate_angles(filon_work *w)
{
    rotate(w->nx - 1, w->cc, w->sc, w->rc, w->rs);
    rotate(w->nx - 1, w->ct, w->st, w->qc, w->qs);
}

static void setup_intervals(filon_work *w, const double *x, double dy)
{
    for (size_t k = 0; k + 1 < w->nx; k++) {
        w->hh[k] = 0.5 * (x[k + 1] - x[k]);
        w->cen[k] = 0.5 * (x[k] + x[k + 1]);
        w->rc[k] = cos(w->cen[k] * dy), w->rs[k] = sin(w->cen[k] * dy);
        w->qc[k] = cos(w->hh[k] * dy), w->qs[k] = sin(w->hh[k] * dy);
    }
}

/* Uniform points y0 + j dy: the angles of every interval advance by
 * rotation from point to point (contiguous over the intervals), carried
 * from one block to the next. */
static void rows_uniform_points(filon_work *w, double y0, double dy, size_t j0, size_t nj)
{
    size_t nx = w->nx;
    for (size_t j = 0; j < nj; j++) {
        double y = y0 + (double)(j0 + j) * dy;
        if ((j0 + j) % RESEED == 0)   /* always at the first point */
            set_angles(w, y);
        row_from_angles(w, y, w->wc ? w->wc + j * nx : NULL, w->ws ? w->ws + j * nx : NULL);
        rotate_angles(w);
    }
}

/* Uniform nodes x0 + k h and any point y: theta, S and G are the same for
 * every interval, the centre angle advances by h y from one to the next. */
static void row_uniform_nodes(filon_work *w, double x0, double h, double y, double *wc,
                              double *ws)
{
    size_t ni = w->nx - 1;
    double *cc = w->cc, *sc = w->sc;
    double rc = cos(h * y), rs = sin(h * y), th = 0.5 * h * y, S, G;
    for (size_t k = 0; k < ni; k++) {
        if (k % RESEED == 0) {
            double a = (x0 + ((double)k + 0.5) * h) * y;
            cc[k] = cos(a), sc[k] = sin(a);
        } else {
            cc[k] = cc[k - 1] * rc - sc[k - 1] * rs;
            sc[k] = sc[k - 1] * rc + cc[k - 1] * rs;
        }
    }
    filon_factors(th, sin(th), cos(th), &S, &G);
    for (size_t k = 0; k < ni; k++) {
        w->a[k] = 0.5 * h * S;
        w->b[k] = 0.5 * h * G;
    }
    rows_from_factors(w, wc, ws);
}

/* Anything else: the angles afresh for every interval and point. */
static void row_general(filon_work *w, double y, double *wc, double *ws)
{
    set_angles(w, y);
    row_from_angles(w, y, wc, ws);
}

typedef enum { POINTS_UNIFORM, NODES_UNIFORM, GENERAL } filon_kind;

static void block_rows(filon_work *w, filon_kind kind, const double *x, const double *y,
                       size_t ny, size_t j0, size_t nj)
{
    size_t nx = w->nx;
    if (kind == POINTS_UNIFORM) {
        rows_uniform_points(w, y[0], (y[ny - 1] - y[0]) / (double)(ny - 1), j0, nj);
        return;
    }
    double h = (x[nx - 1] - x[0]) / (double)(nx - 1);
    for (size_t j = 0; j < nj; j++) {
        double *wc = w->wc ? w->wc + j * nx : NULL, *ws = w->ws ? w->ws + j * nx : NULL;
        if (kind == NODES_UNIFORM)
            row_uniform_nodes(w, x[0], h, y[j0 + j], wc, ws);
        else
            row_general(w, y[j0 + j], wc, ws);
    }
}

static int check_nodes(const double *x, size_t nx, hk_error *err)
{
    if (nx < 2)
        return hk_fail(err, HK_EINVAL, "Filon quadrature needs at least 2 nodes, got %zu", nx);
    for (size_t k = 0; k + 1 < nx; k++)
        if (!(x[k + 1] > x[k]))
            return hk_fail(err, HK_EINVAL, "Filon quadrature: nodes not ascending at %zu "
                           "(%.17g after %.17g)", k + 1, x[k + 1], x[k]);
    return HK_OK;
}

static void apply_jobs(const filon_work *w, const irf_filon_job *jobs, size_t njobs,
                       size_t j0, size_t nj)
{
    for (size_t i = 0; i < njobs; i++) {
        const irf_filon_job *jb = &jobs[i];
        if (jb->nf == 0)
            continue;
        cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)nj, (int)jb->nf,
                    (int)w->nx, jb->alpha, jb->sine ? w->ws : w->wc, (int)w->nx, jb->f,
                    (int)jb->nf, 0.0, jb->out + j0 * jb->nf, (int)jb->nf);
    }
}

int irf_filon_jobs(const double *x, size_t nx, const double *y, size_t ny,
                   const irf_filon_job *jobs, size_t njobs, hk_error *err)
{
    int rc = check_nodes(x, nx, err);
    if (rc || ny == 0)
        return rc;
    int want_cos = 0, want_sin = 0;
    for (size_t i = 0; i < njobs; i++) {
        want_cos |= jobs[i].nf > 0 && !jobs[i].sine;
        want_sin |= jobs[i].nf > 0 && jobs[i].sine;
    }
    if (!want_cos && !want_sin)
        return HK_OK;
    filon_work w;
    if (!work_alloc(&w, nx, ny, want_cos, want_sin))
        return hk_fail(err, HK_ENOMEM, "out of memory for the Filon weights (%zu nodes)", nx);
    filon_kind kind = is_uniform(y, ny) ? POINTS_UNIFORM : is_uniform(x, nx) ? NODES_UNIFORM
                                                                            : GENERAL;
    setup_intervals(&w, x, kind == POINTS_UNIFORM ? (y[ny - 1] - y[0]) / (double)(ny - 1) : 0);
    for (size_t j0 = 0; j0 < ny; j0 += w.nb) {
        size_t nj = ny - j0 < w.nb ? ny - j0 : w.nb;
        block_rows(&w, kind, x, y, ny, j0, nj);
        apply_jobs(&w, jobs, njobs, j0, nj);
    }
    work_free(&w);
    return HK_OK;
}

int irf_filon_pair(const double *x, size_t nx, const double *fc, const double *fs, size_t nf,
                   const double *y, size_t ny, double *cos_out, double *sin_out, hk_error *err)
{
    irf_filon_job jobs[2] = {{0, fc, cos_out ? nf : 0, cos_out, 1.0},
                             {1, fs, sin_out ? nf : 0, sin_out, 1.0}};
    return irf_filon_jobs(x, nx, y, ny, jobs, 2, err);
}

int irf_filon(const double *x, size_t nx, const double *f, size_t nf, const double *y,
              size_t ny, double *cos_out, double *sin_out, hk_error *err)
{
    return irf_filon_pair(x, nx, f, f, nf, y, ny, cos_out, sin_out, err);
}
