/* solve.c -- assembly of the panel equations, their solution and the
 * forces (bem.h).
 *
 * With S_ij = int_panel j G(x_i; xi) dS and D_ij = int_panel j dG/dn_xi dS
 * (n into the fluid), the direct formulation solves Green's identity for
 * the potential, (2 pi I - D) phi = -S dphi/dn; the source formulation
 * solves for source strengths, (dS/dn_i) sigma = dphi/dn with the -2 pi self
 * term of the exact Rankine integral seen from the fluid side, and then
 * phi = S sigma.  The lid adds rows at interior waterplane points where the
 * identity's interior form, -D phi = -S dphi/dn, holds; the system is then
 * solved by least squares.  With symmetry planes the stored panels' images
 * carry the unknowns times the character chi_c(k) of symmetry class c, and
 * each class is an independent system over the stored panels.  Forces on
 * the body: F = -int p n dS, p = -i omega rho phi.
 */
#define _DEFAULT_SOURCE /* madvise */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef __linux__
#include <sys/mman.h>
#endif
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bem_internal.h"
#include "green.h"

/* Panel-distance thresholds, in panel radii: the exact Rankine integral
 * inside RANKINE_EXACT, the panel's quadrature points inside QUAD_POINTS,
 * one point beyond. */
#ifndef RANKINE_EXACT
#define RANKINE_EXACT 6.0
#endif
#ifndef QUAD_POINTS
#define QUAD_POINTS 12.0
#endif
/* the wave part (smooth but for the log of the image distance) by the
 * quadrature points inside WAVE_POINTS radii of the image, else the centroid */
#ifndef WAVE_POINTS
#define WAVE_POINTS 4.0
#endif

/* the smooth part of the finite-depth limits' G by the quadrature points of
 * panels whose radius exceeds LIMIT_POINTS sqrt(R^2 + h^2), else the centroid */
#ifndef LIMIT_POINTS
#define LIMIT_POINTS 0.1
#endif

typedef enum { KIND_WAVE, KIND_ZERO, KIND_INF } problem_kind;

enum { MAX_CLS = 4 };

typedef struct solver {
    const bem_panel *p;
    size_t n;                                 /* panels (unknowns per system) */
    size_t nl;                                /* lid points of this frequency (extra equations) */
    const double (*lid)[3];                   /* them: lid_fine or lid_coarse */
    /* the lid at its finest (the mesh's lid panels or the grid of the
     * waterline's edge length), which sets m, and a coarser grid for the
     * lower frequencies (choose_lid) */
    const hk_mesh *hull;
    size_t nl_fine, nl_coarse;
    const double (*lid_fine)[3];
    double (*lid_coarse)[3];                  /* owned */
    double grid_fine, grid;                   /* grid steps, m; 0: the mesh's panels */
    double grid_coarse, grid_used;            /* lid_coarse asked for, and its step */
    bem_dense_work *work;                     /* of the dense solves (dense.c) */
    double lid_weight;                        /* of the lid's equations: grid / grid_fine */
    int lid_fine_only;                        /* BEM_LID_FINE: no coarser grids */
    size_t m;                                 /* rows: n + nl, the leading dimension */
    size_t rows;                              /* rows of this frequency: m with the lid, else n */
    double lid_from;                          /* rad/s: the lid from this frequency up */
    int nimg, ncls;
    double img_fx[MAX_CLS], img_fy[MAX_CLS]; /* image k: x -> fx x, y -> fy y */
    double chi[MAX_CLS][MAX_CLS];             /* chi[c][k] */
    int mode_cls[6];
    double rho, g, depth;
    int threads;
    int direct;                               /* 1: Green's identity for phi; 0: sources */
    int finite_green;                         /* this frequency: finite-depth Green function */
    int finite_limit;                         /* limits in finite depth: lim below (limits.c) */
    bem_limit_green lim;
    const double *heading;
    size_t nb;
#ifdef BEM_HAVE_FINITE
    bem_green_fd *fd;
#endif
    bem_green_deep_tab *deep_tab;             /* built at the first deep-water frequency */
    double complex *K[MAX_CLS], *S[MAX_CLS];  /* column-major m x n */
    /* the direct formulation's frequency-independent part of K and S
     * (assemble_direct_wave), m x n, valid for rank_rows rows and the sea-bed
     * image present when rank_finite */
    double *rank_S[MAX_CLS], *rank_D[MAX_CLS];
    int rank_body, rank_finite;               /* panel rows built; with the sea-bed image */
    size_t rank_nl;                           /* lid rows built, on the grid rank_grid */
    double rank_grid;
    double complex *rhs, *phi;                /* m x (6 + nb) per class */
    size_t ncol[MAX_CLS];                     /* columns of class c: modes, then headings */
    int col_mode[MAX_CLS][6];
    int nmode[MAX_CLS];
} solver;

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void bem_options_init(bem_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->rho = 1025.0;
    opt->g = 9.81;
    opt->depth = INFINITY;
    opt->limits = 1;
}

void bem_results_free(bem_results *res)
{
    if (!res)
        return;
    free(res->omega);
    free(res->heading);
    free(res->added_mass);
    free(res->damping);
    free(res->excitation);
    free(res->haskind);
    free(res->damping_far);
    free(res->potentials);
    free(res->drift_pressure);
    free(res->drift_momentum);
    free(res->rcond);
    free(res);
}

/* ---- symmetry ----------------------------------------------------------------- */

static void setup_symmetry(solver *s, int isx, int isy)
{
    /* images and classes enumerate the same sign patterns */
    s->nimg = s->ncls = (1 + isx) * (1 + isy);
    double px[MAX_CLS], py[MAX_CLS];
    for (int k = 0; k < s->nimg; k++) {
        int bx = isx ? (k & 1) : 0, by = isy ? (isx ? (k >> 1) & 1 : k & 1) : 0;
        s->img_fx[k] = bx ? -1.0 : 1.0;
        s->img_fy[k] = by ? -1.0 : 1.0;
        px[k] = s->img_fx[k];
        py[k] = s->img_fy[k];
    }
    for (int c = 0; c < s->ncls; c++)
        for (int k = 0; k < s->nimg; k++)
            s->chi[c][k] = (s->img_fx[k] < 0 ? px[c] : 1.0) * (s->img_fy[k] < 0 ? py[c] : 1.0);
    /* parity of the generalised normal of each mode under x -> -x, y -> -y */
    static const double mode_px[6] = {-1, 1, 1, 1, -1, -1}, mode_py[6] = {1, -1, 1, -1, 1, -1};
    for (int j = 0; j < 6; j++)
        for (int c = 0; c < s->ncls; c++)
            if ((!isx || px[c] == mode_px[j]) && (!isy || py[c] == mode_py[j]))
                s->mode_cls[j] = c;
    for (int c = 0; c < s->ncls; c++) {
        s->nmode[c] = 0;
        for (int j = 0; j < 6; j++)
            if (s->mode_cls[j] == c)
                s->col_mode[c][s->nmode[c]++] = j;
    }
}

/* ---- influence of one panel ------------------------------------------------------ */

/* int 1/|x - xi| dS over panel p and its gradient: exact near, by the
 * panel's quadrature points farther, by its centroid far away. */
static double rankine_part(const bem_panel *p, const double x[3], int self, double g[3])
{
    double d[3] = {x[0] - p->c[0], x[1] - p->c[1], x[2] - p->c[2]};
    double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double lim = RANKINE_EXACT * p->radius;
    if (self || r2 < lim * lim)
        return bem_rankine(p, x, self, g);
    int nq = r2 < QUAD_POINTS * QUAD_POINTS * p->radius * p->radius ? p->nq : 0;
    const double(*q)[3] = nq ? (const double(*)[3])p->q : (const double(*)[3])p->c;
    const double *w = nq ? p->qw : &p->area;
    if (!nq)
        nq = 1;
    double phi = 0;
    g[0] = g[1] = g[2] = 0;
    for (int m = 0; m < nq; m++) {
        double e[3] = {x[0] - q[m][0], x[1] - q[m][1], x[2] - q[m][2]};
        double rr = e[0] * e[0] + e[1] * e[1] + e[2] * e[2], r = sqrt(rr);
        phi += w[m] / r;
        for (int c = 0; c < 3; c++)
            g[c] -= w[m] * e[c] / (rr * r);
    }
    return phi;
}

/* The same for the image of the panel in the plane z = zp (the free surface
 * zp = 0, the sea bed zp = -h): the field point is mirrored instead. */
static double mirrored_part(const bem_panel *p, const double x[3], double zp, double g[3])
{
    double xm[3] = {x[0], x[1], 2.0 * zp - x[2]};
    double phi = rankine_part(p, xm, 0, g);
    g[2] = -g[2];
    return phi;
}

/* n . v with n mirrored in z: the source normal derivative of a function of
 * z + zeta is -(M n) . grad_x. */
static double complex mirrored_dot(const double n[3], const double complex g[3])
{
    return n[0] * g[0] + n[1] * g[1] - n[2] * g[2];
}

/* Wave part of G less the free-surface image, integrated over the panel:
 * its value, gradient in x and (want_dip) source-normal derivative; in
 * finite depth with want_dip the gradient in x is not computed (0). */
static void wave_part(const solver *s, const bem_panel *p, const double x[3], double nu,
                      int want_dip, double complex *sw, double complex gw[3],
                      double complex *dip)
{
    double dz = x[2] + p->c[2];
    double r2 = (x[0] - p->c[0]) * (x[0] - p->c[0]) + (x[1] - p->c[1]) * (x[1] - p->c[1]) +
                dz * dz;
    int near = r2 < WAVE_POINTS * WAVE_POINTS * p->radius * p->radius;
    int nq = near ? p->nq : 1;
    *sw = *dip = 0;
    gw[0] = gw[1] = gw[2] = 0;
    for (int m = 0; m < nq; m++) {
        const double *xi = near ? p->q[m] : p->c;
        double w = near ? p->qw[m] : p->area, g1[3];
        double v1 = bem_green_surface_image(x, xi, g1);
        double complex val, gr[3];
#ifdef BEM_HAVE_FINITE
        if (s->finite_green && want_dip) {
            /* Gw is symmetric: the swapped call alone gives its value and
             * its xi-gradient; the x-gradient (gw) is left at 0, since only
             * the source formulation (want_dip = 0) uses it */
            double complex gr2[3];
            double gs[3];
            bem_green_finite(s->fd, xi, x, &val, gr2);
            bem_green_surface_image(xi, x, gs);
            for (int c = 0; c < 3; c++) {
                *dip += w * p->n[c] * (gr2[c] - gs[c]);
                gr[c] = g1[c];
            }
        } else if (s->finite_green) {
            bem_green_finite(s->fd, x, xi, &val, gr);
        } else {
            bem_green_deep_tabulated(s->deep_tab, nu, x, xi, &val, gr);
        }
#else
        bem_green_deep_tabulated(s->deep_tab, nu, x, xi, &val, gr);
#endif
        double complex d[3];
        for (int c = 0; c < 3; c++)
            d[c] = gr[c] - g1[c];
        *sw += w * (val - v1);
        for (int c = 0; c < 3; c++)
            gw[c] += w * d[c];
        if (want_dip && !s->finite_green) /* deep: a function of R and z + zeta */
            *dip -= w * mirrored_dot(p->n, d);
    }
}

/* The finite-depth limit problems: the sea-bed image 1/r_b exactly (weight
 * +1 in both) and the smooth rest of G (limits.c) by the panel's quadrature
 * points when the panel is not small against the depth, added to S, g, dip. */
static void limit_part(const solver *s, const bem_panel *p, const double x[3],
                       double complex *S, double complex g[3], double complex *dip)
{
    double gb[3];
    *S += mirrored_part(p, x, -s->depth, gb);
    for (int c = 0; c < 3; c++)
        g[c] += gb[c];
    *dip -= p->n[0] * gb[0] + p->n[1] * gb[1] - p->n[2] * gb[2];
    /* the nearest image not integrated exactly is at least h away, about
     * sqrt(R^2 + h^2): the centroid serves for panels small against that */
    double dx = x[0] - p->c[0], dy = x[1] - p->c[1];
    int quad = p->radius * p->radius >
               LIMIT_POINTS * LIMIT_POINTS * (dx * dx + dy * dy + s->depth * s->depth);
    int nq = quad ? p->nq : 1;
    for (int m = 0; m < nq; m++) {
        const double *xi = quad ? p->q[m] : p->c;
        double w = quad ? p->qw[m] : p->area, gx[3], gxi[3];
        double v = bem_limit_green_eval(&s->lim, x, xi, -1, gx, gxi);
        *S += w * v;
        for (int c = 0; c < 3; c++) {
            g[c] += w * gx[c];
            *dip += w * p->n[c] * gxi[c];
        }
    }
}

/* Panel p seen from x: S = int G dS, its gradient in x, and the dipole
 * integral int dG/dn_xi dS (n of p; the principal value 0 on itself),
 * without the wave part (with_wave = 0) or with it. */
static void influence_part(const solver *s, const bem_panel *p, const double x[3], int self,
                           double nu, problem_kind kind, int with_wave, double complex *S,
                           double complex g[3], double complex *dip)
{
    double g0[3], g1[3];
    double phi0 = rankine_part(p, x, self, g0);
    double phi1 = mirrored_part(p, x, 0.0, g1);
    double sign = kind == KIND_INF ? -1.0 : 1.0;
    const double *n = p->n;
    *S = phi0 + sign * phi1;
    for (int c = 0; c < 3; c++)
        g[c] = g0[c] + sign * g1[c];
    /* d/dn_xi (1/r) = -n . grad_x; the image's source normal is mirrored */
    *dip = (self ? 0.0 : -(n[0] * g0[0] + n[1] * g0[1] + n[2] * g0[2])) -
           sign * (n[0] * g1[0] + n[1] * g1[1] - n[2] * g1[2]);
    if (kind != KIND_WAVE) {
        if (s->finite_limit)
            limit_part(s, p, x, S, g, dip);
        return;
    }
    if (s->finite_green) {
        double gb[3];
        *S += mirrored_part(p, x, -s->depth, gb);
        for (int c = 0; c < 3; c++)
            g[c] += gb[c];
        *dip -= n[0] * gb[0] + n[1] * gb[1] - n[2] * gb[2];
    }
    if (!with_wave)
        return;
    double complex sw, gw[3], dw;
    wave_part(s, p, x, nu, s->direct, &sw, gw, &dw);
    *S += sw;
    for (int c = 0; c < 3; c++)
        g[c] += gw[c];
    *dip += dw;
}

static void influence(const solver *s, const bem_panel *p, const double x[3], int self,
                      double nu, problem_kind kind, double complex *S, double complex g[3],
                      double complex *dip)
{
    influence_part(s, p, x, self, nu, kind, 1, S, g, dip);
}

/* The wave part at the centroids of a pair of panels far enough apart for
 * wave_part to take both by their centroids: Gw less the free-surface
 * image at x (the image k of centroid i) from xi (centroid j), with its
 * gradients in x and in xi.  Gw(x; xi) = Gw(M x_j; x_i) for the mirror M
 * of image k, which makes one evaluation serve both entries (i, j) and
 * (j, i) of the direct formulation. */
static void wave_pair(const solver *s, double nu, const double x[3], const double xi[3],
                      double complex *val, double complex gx[3], double complex gxi[3])
{
    double g1[3];
    double v1 = bem_green_surface_image(x, xi, g1);
#ifdef BEM_HAVE_FINITE
    if (s->finite_green) {
        bem_green_finite_pair(s->fd, x, xi, val, gx, gxi);
    } else
#endif
    {
        bem_green_deep_tabulated(s->deep_tab, nu, x, xi, val, gx);
        /* deep: a function of R and z + zeta */
        gxi[0] = -gx[0];
        gxi[1] = -gx[1];
        gxi[2] = gx[2];
    }
    *val -= v1;
    gx[0] -= g1[0];
    gx[1] -= g1[1];
    gx[2] -= g1[2];
    gxi[0] += g1[0];
    gxi[1] += g1[1];
    gxi[2] -= g1[2];
}

/* The frequency-independent part of an entry of the direct formulation:
 * 1/r, its free-surface image and, in finite depth, its sea-bed image over
 * panel p seen from x, as {S, -dip} (the wave part's 2 pi delta_ij is the
 * caller's). */
static void rankine_entry(const solver *s, const bem_panel *p, const double x[3], int self,
                          double out[2])
{
    double complex S, g[3], dip;
    influence_part(s, p, x, self, 0.0, KIND_WAVE, 0, &S, g, &dip);
    out[0] = creal(S);
    out[1] = -creal(dip);
}

/* The wave part of entry (i, j) for image k, {S, -dip}, and with both of
 * entry (j, i) too (i < j, both panels): one wave_pair for the two when the
 * pair is far (wave_part's test, symmetric in i and j), else wave_part for
 * each. */
static void wave_entries(const solver *s, size_t i, size_t j, int k, double nu, int both,
                         double complex out[4])
{
    const bem_panel *pj = s->p + j;
    double fx = s->img_fx[k], fy = s->img_fy[k];
    const double *ci = i < s->n ? s->p[i].c : s->lid[i - s->n];
    double xi_[3] = {fx * ci[0], fy * ci[1], ci[2]};
    if (both) {
        const bem_panel *pi = s->p + i;
        double dx = xi_[0] - pj->c[0], dy = xi_[1] - pj->c[1], dz = xi_[2] + pj->c[2];
        double rmax = fmax(pi->radius, pj->radius);
        if (dx * dx + dy * dy + dz * dz >= WAVE_POINTS * WAVE_POINTS * rmax * rmax) {
            double complex v, gx[3], gxi[3];
            wave_pair(s, nu, xi_, pj->c, &v, gx, gxi);
            double ni[3] = {fx * pi->n[0], fy * pi->n[1], pi->n[2]};
            out[0] = pj->area * v;
            out[1] = -pj->area * (pj->n[0] * gxi[0] + pj->n[1] * gxi[1] + pj->n[2] * gxi[2]);
            out[2] = pi->area * v;
            out[3] = -pi->area * (ni[0] * gx[0] + ni[1] * gx[1] + ni[2] * gx[2]);
            return;
        }
    }
    double complex gw[3], dip;
    wave_part(s, pj, xi_, nu, 1, &out[0], gw, &dip);
    out[1] = -dip;
    if (!both)
        return;
    const bem_panel *pi = s->p + i;
    double xj_[3] = {fx * pj->c[0], fy * pj->c[1], pj->c[2]};
    wave_part(s, pi, xj_, nu, 1, &out[2], gw, &dip);
    out[3] = -dip;
}

/* Far apart (beyond QUAD_POINTS radii of both panels, and so of the
 * images too: they are farther), everything of an entry is taken at the
 * centroids, and the Rankine parts that the cache holds and the wave part
 * subtracts cancel: such entries come from G itself, with nothing cached. */
static int whole_at_centroids(const solver *s, size_t i, size_t j, int k, int both)
{
    if (i == j)
        return 0;
    const bem_panel *pj = s->p + j;
    const double *ci = i < s->n ? s->p[i].c : s->lid[i - s->n];
    double rad = both ? fmax(s->p[i].radius, pj->radius) : pj->radius;
    double dx = s->img_fx[k] * ci[0] - pj->c[0], dy = s->img_fy[k] * ci[1] - pj->c[1],
           dz = ci[2] - pj->c[2];
    return dx * dx + dy * dy + dz * dz >= QUAD_POINTS * QUAD_POINTS * rad * rad;
}

/* G at (x; xi) with its gradients in both points: in finite depth John's
 * series as it is, in deep water the tabulated G_w plus 1/r. */
static void green_whole(const solver *s, double nu, const double x[3], const double xi[3],
                        double complex *val, double complex gx[3], double complex gxi[3])
{
#ifdef BEM_HAVE_FINITE
    if (s->finite_green) {
        bem_green_finite_whole_pair(s->fd, x, xi, val, gx, gxi);
        return;
    }
#endif
    bem_green_deep_tabulated(s->deep_tab, nu, x, xi, val, gx);
    double d[3] = {x[0] - xi[0], x[1] - xi[1], x[2] - xi[2]};
    double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], r = sqrt(r2), r3 = r * r2;
    *val += 1.0 / r;
    /* G_w of R and z + zeta: its xi-gradient mirrors the horizontal part */
    gxi[0] = -gx[0] + d[0] / r3;
    gxi[1] = -gx[1] + d[1] / r3;
    gxi[2] = gx[2] + d[2] / r3;
    for (int c = 0; c < 3; c++)
        gx[c] -= d[c] / r3;
}

/* The entries of whole_at_centroids, {S, -dip} of (i, j) and with both of
 * (j, i). */
static void whole_entries(const solver *s, size_t i, size_t j, int k, double nu, int both,
                          double complex out[4])
{
    const bem_panel *pj = s->p + j;
    double fx = s->img_fx[k], fy = s->img_fy[k];
    const double *ci = i < s->n ? s->p[i].c : s->lid[i - s->n];
    double x[3] = {fx * ci[0], fy * ci[1], ci[2]};
    double complex v, gx[3], gxi[3];
    green_whole(s, nu, x, pj->c, &v, gx, gxi);
    out[0] = pj->area * v;
    out[1] = -pj->area * (pj->n[0] * gxi[0] + pj->n[1] * gxi[1] + pj->n[2] * gxi[2]);
    if (!both)
        return;
    const bem_panel *pi = s->p + i;
    double ni[3] = {fx * pi->n[0], fy * pi->n[1], pi->n[2]};
    out[2] = pi->area * v;
    out[3] = -pi->area * (ni[0] * gx[0] + ni[1] * gx[1] + ni[2] * gx[2]);
}

/* Tiles of TILE x TILE entries: a thread writes whole tiles, so that no two
 * share a cache line but at a tile's edge, and the mirrored entries (j, i)
 * of a tile go to nearby memory. */
enum { TILE = 32 };

/* The entries of rows [i0, i1) and columns [j0, j1) of the direct
 * formulation, and of panel rows (lid = 0) their mirror (j, i) too, only
 * j >= i then: the wave part, plus the frequency-independent part from the
 * cache, which build = 1 fills first. */
static void direct_tile(solver *s, double nu, size_t i0, size_t i1, size_t j0, size_t j1,
                        int lid, int build)
{
    size_t n = s->n, m = s->m;
    double wl = lid ? s->lid_weight : 1.0;
    for (size_t j = j0; j < j1; j++)
        for (size_t i = i0; i < i1; i++) {
            if (!lid && j < i)
                continue;
            int both = !lid && j > i;
            const double *ci = i < n ? s->p[i].c : s->lid[i - n], *cj = s->p[j].c;
            double complex kc[2][MAX_CLS] = {{0}}, sc[2][MAX_CLS] = {{0}};
            double rs[2][MAX_CLS] = {{0}}, rd[2][MAX_CLS] = {{0}};
            for (int k = 0; k < s->nimg; k++) {
                double complex e[4] = {0, 0, 0, 0};
                double r[2] = {0, 0}, q[2] = {0, 0};
                int whole = whole_at_centroids(s, i, j, k, both);
                if (whole)
                    whole_entries(s, i, j, k, nu, both, e);
                else
                    wave_entries(s, i, j, k, nu, both, e);
                if (build && !whole) {
                    double fx = s->img_fx[k], fy = s->img_fy[k];
                    double x[3] = {fx * ci[0], fy * ci[1], ci[2]};
                    rankine_entry(s, s->p + j, x, k == 0 && i == j, r);
                    if (both) {
                        double y[3] = {fx * cj[0], fy * cj[1], cj[2]};
                        rankine_entry(s, s->p + i, y, 0, q);
                    }
                }
                for (int c = 0; c < s->ncls; c++) {
                    double chi = s->chi[c][k];
                    sc[0][c] += chi * e[0];
                    kc[0][c] += chi * e[1];
                    sc[1][c] += chi * e[2];
                    kc[1][c] += chi * e[3];
                    rs[0][c] += chi * r[0];
                    rd[0][c] += chi * r[1];
                    rs[1][c] += chi * q[0];
                    rd[1][c] += chi * q[1];
                }
            }
            for (int c = 0; c < s->ncls; c++) {
                size_t a = i + j * m, b = j + i * m;
                if (build) {
                    s->rank_S[c][a] = rs[0][c];
                    s->rank_D[c][a] = rd[0][c] + (i == j ? 2.0 * M_PI : 0.0);
                    if (both) {
                        s->rank_S[c][b] = rs[1][c];
                        s->rank_D[c][b] = rd[1][c];
                    }
                }
                s->K[c][a] = wl * (s->rank_D[c][a] + kc[0][c]);
                s->S[c][a] = wl * (s->rank_S[c][a] + sc[0][c]);
                if (both) {
                    s->K[c][b] = s->rank_D[c][b] + kc[1][c];
                    s->S[c][b] = s->rank_S[c][b] + sc[1][c];
                }
            }
        }
}

/* The direct formulation at a frequency: the frequency-independent part
 * from the cache (built at the first frequency, again when the sea-bed
 * image comes or goes, and for the lid's rows when its points change),
 * plus the wave part.  The panel rows go over the upper triangle of tiles,
 * each pair of panels filling (i, j) and (j, i); the lid's rows whole.
 * A thread takes a row of tiles at a time. */
static void assemble_direct_wave(solver *s, double nu)
{
    size_t n = s->n, nt = (n + TILE - 1) / TILE, nlt = (s->rows - n + TILE - 1) / TILE;
    int same = s->rank_body && s->rank_finite == s->finite_green;
    int build_body = !same, build_lid = !same || s->rank_nl != s->nl || s->rank_grid != s->grid;
    long long items = (long long)(nt + nlt);
#ifdef _OPENMP
    int nthr = s->threads > 0 ? s->threads : omp_get_max_threads();
#pragma omp parallel for num_threads(nthr) schedule(dynamic, 1)
#endif
    for (long long it = 0; it < items; it++) {
        size_t t = (size_t)it;
        if (t < nt) {
            size_t i0 = t * TILE, i1 = i0 + TILE < n ? i0 + TILE : n;
            for (size_t jt = t; jt < nt; jt++)
                direct_tile(s, nu, i0, i1, jt * TILE, jt * TILE + TILE < n ? jt * TILE + TILE : n,
                            0, build_body);
        } else {
            size_t i0 = n + (t - nt) * TILE, i1 = i0 + TILE < s->rows ? i0 + TILE : s->rows;
            for (size_t jt = 0; jt < nt; jt++)
                direct_tile(s, nu, i0, i1, jt * TILE, jt * TILE + TILE < n ? jt * TILE + TILE : n,
                            1, build_lid);
        }
    }
    s->rank_body = 1;
    s->rank_finite = s->finite_green;
    if (s->rows > n) {
        s->rank_nl = s->nl;
        s->rank_grid = s->grid;
    }
}

/* Fills the class matrices S (potential) and K: for the source
 * formulation the normal velocity dS/dn_i (with the -2 pi self term), for
 * the direct one 2 pi delta_ij - int dG/dn_xi dS. */
static void assemble(solver *s, double nu, problem_kind kind)
{
    size_t n = s->n, m = s->m;
    long long nn = (long long)s->rows;
    static const double up[3] = {0, 0, 1};
    if (s->direct && kind == KIND_WAVE) {
        assemble_direct_wave(s, nu);
        return;
    }
#ifdef _OPENMP
    int nthr = s->threads > 0 ? s->threads : omp_get_max_threads();
#pragma omp parallel for num_threads(nthr) schedule(dynamic, 4)
#endif
    for (long long ii = 0; ii < nn; ii++) {
        size_t i = (size_t)ii;
        /* rows below n: collocation points; then the lid points, where the
         * interior form of Green's identity (no 2 pi term) holds */
        const double *ci = i < n ? s->p[i].c : s->lid[i - n], *ni = i < n ? s->p[i].n : up;
        for (size_t j = 0; j < n; j++) {
            double complex kc[MAX_CLS] = {0}, sc[MAX_CLS] = {0};
            for (int k = 0; k < s->nimg; k++) {
                double x[3] = {s->img_fx[k] * ci[0], s->img_fy[k] * ci[1], ci[2]};
                double nrm[3] = {s->img_fx[k] * ni[0], s->img_fy[k] * ni[1], ni[2]};
                double complex S, g[3], dip;
                influence(s, s->p + j, x, k == 0 && i == j, nu, kind, &S, g, &dip);
                double complex D = s->direct ? -dip : nrm[0] * g[0] + nrm[1] * g[1] + nrm[2] * g[2];
                for (int c = 0; c < s->ncls; c++) {
                    kc[c] += s->chi[c][k] * D;
                    sc[c] += s->chi[c][k] * S;
                }
            }
            for (int c = 0; s->direct && i == j && c < s->ncls; c++)
                kc[c] += 2.0 * M_PI;
            for (int c = 0; c < s->ncls; c++) {
                s->K[c][i + j * m] = kc[c];
                s->S[c][i + j * m] = sc[c];
            }
        }
    }
}

/* ---- incident wave ------------------------------------------------------------------ */

/* phi_I per unit amplitude and its normal derivative at x with normal nrm. */
static void incident(const solver *s, double omega, double k, double beta_deg,
                     const double x[3], const double nrm[3], double complex *phi,
                     double complex *dn)
{
    double b = beta_deg * M_PI / 180.0, cb = cos(b), sb = sin(b);
    double vert, dvert; /* depth profile and its z-derivative over k */
    if (isfinite(s->depth)) {
        double h = s->depth, zh = x[2] + h;
        /* cosh k(z+h) / cosh kh and sinh k(z+h) / cosh kh without overflow */
        double e2h = exp(-2.0 * k * h), e2z = exp(-2.0 * k * zh), ez = exp(k * x[2]);
        vert = ez * (1.0 + e2z) / (1.0 + e2h);
        dvert = ez * (1.0 - e2z) / (1.0 + e2h);
    } else {
        vert = dvert = exp(k * x[2]);
    }
    double complex ph = cexp(-I * k * (x[0] * cb + x[1] * sb));
    *phi = I * s->g / omega * vert * ph;
    *dn = I * s->g / omega * ph * k * (-I * (cb * nrm[0] + sb * nrm[1]) * vert + nrm[2] * dvert);
}

/* ---- one frequency ---------------------------------------------------------------------- */

/* Right-hand sides of class c: the modes' normals, then the diffraction
 * problems' symmetric parts. */
static void fill_rhs(solver *s, int c, double omega, double k, size_t nb, double complex *B)
{
    size_t n = s->n, ld = s->m;
    for (int m = 0; m < s->nmode[c]; m++)
        for (size_t i = 0; i < n; i++)
            B[i + (size_t)m * ld] = s->p[i].gn[s->col_mode[c][m]];
    for (size_t b = 0; b < nb; b++)
        for (size_t i = 0; i < n; i++) {
            const bem_panel *p = s->p + i;
            double complex sum = 0;
            for (int kk = 0; kk < s->nimg; kk++) {
                double x[3] = {s->img_fx[kk] * p->c[0], s->img_fy[kk] * p->c[1], p->c[2]};
                double nrm[3] = {s->img_fx[kk] * p->n[0], s->img_fy[kk] * p->n[1], p->n[2]};
                double complex phi, dn;
                incident(s, omega, k, s->heading[b], x, nrm, &phi, &dn);
                sum += s->chi[c][kk] * -dn;
            }
            B[i + (size_t)(s->nmode[c] + (int)b) * ld] = sum / s->nimg;
        }
}

/* Potentials phi = S sigma of class c for its ncol columns (rows in use;
 * the rest of phi is 0). */
static void potentials(const solver *s, int c, size_t ncol, const double complex *sigma,
                       double complex *phi)
{
    size_t ld = s->m;
    const double complex one = 1, zero = 0;
    memset(phi, 0, ld * ncol * sizeof *phi);
    if (ncol)
        cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)s->rows, (int)ncol, (int)s->n,
                    &one, s->S[c], (int)ld, sigma, (int)ld, &zero, phi, (int)ld);
}

/* Radiation force coefficients F[m][j] = -rho int phi_j n_m dS (full body). */
static void radiation_forces(const solver *s, double complex F[36])
{
    size_t n = s->n;
    for (int m = 0; m < 6; m++)
        for (int j = 0; j < 6; j++) {
            F[m * 6 + j] = 0;
            int c = s->mode_cls[j];
            if (s->mode_cls[m] != c)
                continue;
            int col = 0;
            while (s->col_mode[c][col] != j)
                col++;
            const double complex *phi = s->phi + (size_t)c * s->m * (6 + s->nb) + (size_t)col * s->m;
            double complex sum = 0;
            for (size_t i = 0; i < n; i++)
                sum += s->p[i].area * phi[i] * s->p[i].gn[m];
            F[m * 6 + j] = -s->rho * s->nimg * sum;
        }
}

/* Exciting forces of heading b by pressure integration and by Haskind. */
static void exciting_forces(const solver *s, double omega, double k, size_t b,
                            double complex X[6], double complex H[6])
{
    size_t n = s->n, ld = s->m, stride = ld * (6 + s->nb);
    for (int m = 0; m < 6; m++) {
        int c = s->mode_cls[m], col = 0;
        while (s->col_mode[c][col] != m)
            col++;
        const double complex *phis = s->phi + c * stride + (size_t)(s->nmode[c] + (int)b) * ld;
        const double complex *phim = s->phi + c * stride + (size_t)col * ld;
        double complex sx = 0, sh = 0;
        for (size_t i = 0; i < n; i++) {
            const bem_panel *p = s->p + i;
            double complex inc = 0, hk = 0;
            for (int kk = 0; kk < s->nimg; kk++) {
                double x[3] = {s->img_fx[kk] * p->c[0], s->img_fy[kk] * p->c[1], p->c[2]};
                double nrm[3] = {s->img_fx[kk] * p->n[0], s->img_fy[kk] * p->n[1], p->n[2]};
                double complex phi, dn;
                incident(s, omega, k, s->heading[b], x, nrm, &phi, &dn);
                inc += s->chi[c][kk] * phi;
                hk += s->chi[c][kk] * (phi * p->gn[m] - phim[i] * dn);
            }
            sx += p->area * p->gn[m] * (inc + s->nimg * phis[i]);
            sh += p->area * hk;
        }
        X[m] = I * omega * s->rho * sx;
        H[m] = I * omega * s->rho * sh;
    }
}

/* Haskind forces of all modes for a wave of heading beta_deg (radiation
 * potentials only, no diffraction solve). */
static void haskind_forces(const solver *s, double omega, double k, double beta_deg,
                           double complex H[6])
{
    size_t n = s->n, ld = s->m, stride = ld * (6 + s->nb);
    const double complex *phim[6];
    for (int m = 0; m < 6; m++) {
        int c = s->mode_cls[m], col = 0;
        while (s->col_mode[c][col] != m)
            col++;
        phim[m] = s->phi + c * stride + (size_t)col * ld;
        H[m] = 0;
    }
    for (size_t i = 0; i < n; i++) {
        const bem_panel *p = s->p + i;
        for (int kk = 0; kk < s->nimg; kk++) {
            double x[3] = {s->img_fx[kk] * p->c[0], s->img_fy[kk] * p->c[1], p->c[2]};
            double nrm[3] = {s->img_fx[kk] * p->n[0], s->img_fy[kk] * p->n[1], p->n[2]};
            double complex phi, dn;
            incident(s, omega, k, beta_deg, x, nrm, &phi, &dn);
            for (int m = 0; m < 6; m++)
                H[m] += p->area * s->chi[s->mode_cls[m]][kk] *
                        (phi * p->gn[m] - phim[m][i] * dn);
        }
    }
    for (int m = 0; m < 6; m++)
        H[m] *= I * omega * s->rho;
}

/* The damping from the energy the body radiates to infinity, by Newman's
 * relation with the Haskind forces over all headings:
 * B_jj = k / (8 pi rho g c_g) int_0^2pi |X_j(beta)|^2 dbeta (trapezoidal
 * rule, spectrally accurate for the periodic integrand). */
enum { FAR_HEADINGS = 72 };

static void far_field_damping(const solver *s, double omega, double k, double out[6])
{
    double cg = isfinite(s->depth)
                    ? 0.5 * omega / k * (1.0 + 2.0 * k * s->depth / sinh(2.0 * k * s->depth))
                    : 0.5 * s->g / omega;
    double sum[6] = {0, 0, 0, 0, 0, 0};
    for (int q = 0; q < FAR_HEADINGS; q++) {
        double complex h[6];
        haskind_forces(s, omega, k, 360.0 * q / FAR_HEADINGS, h);
        for (int m = 0; m < 6; m++)
            sum[m] += creal(h[m]) * creal(h[m]) + cimag(h[m]) * cimag(h[m]);
    }
    for (int m = 0; m < 6; m++)
        out[m] = k / (8.0 * M_PI * s->rho * s->g * cg) * sum[m] * (2.0 * M_PI / FAR_HEADINGS);
}

/* With opt.drift: the potentials of frequency iw on the whole body (the
 * stored panels' images carry chi_c(k) times each class part). */
static void keep_potentials(const solver *s, bem_results *res, size_t iw)
{
    size_t n = s->n, ld = s->m, stride = ld * (6 + s->nb), nf = n * (size_t)s->nimg;
    double complex *out = res->potentials + iw * (6 + s->nb) * nf;
    memset(out, 0, (6 + s->nb) * nf * sizeof *out);
    for (int c = 0; c < s->ncls; c++)
        for (size_t col = 0; col < (size_t)s->nmode[c] + s->nb; col++) {
            int mode = col < (size_t)s->nmode[c] ? s->col_mode[c][col] : -1;
            const double complex *ph = s->phi + (size_t)c * stride + col * ld;
            double complex *o = out + (mode >= 0 ? (size_t)mode : 6 + col - (size_t)s->nmode[c]) * nf;
            for (int k = 0; k < s->nimg; k++)
                for (size_t i = 0; i < n; i++)
                    o[(size_t)k * n + i] += s->chi[c][k] * ph[i];
        }
}

/* The lid points of a frequency: a grid of a quarter of the shortest
 * interior wave an irregular frequency up to omega can have (its
 * horizontal wavenumber is at most nu = omega^2 / g, lid.c), when that is
 * coarser than the finest grid, else the finest; the mesh's own lid
 * panels and the limits always have the finest. */
static int choose_lid(solver *s, double omega, problem_kind kind, hk_error *err)
{
    double nu = omega * omega / s->g, step = 0.25 * 2.0 * M_PI / nu;
    s->lid = s->lid_fine;
    s->nl = s->nl_fine;
    s->grid = s->grid_fine;
    if (kind != KIND_WAVE || s->lid_fine_only || s->grid_fine == 0 || !(step > s->grid_fine))
        return HK_OK;
    if (!s->lid_coarse || step != s->grid_coarse) {
        free(s->lid_coarse);
        s->lid_coarse = NULL;
        s->nl_coarse = 0;
        double used = 0;
        int rc = bem_lid_points(s->hull, step, &s->lid_coarse, &s->nl_coarse, &used, err);
        if (rc)
            return rc;
        s->grid_coarse = step;
        s->grid_used = used;
    }
    if (s->nl_coarse > 0 && s->nl_coarse <= s->nl_fine) {
        s->lid = (const double(*)[3])s->lid_coarse;
        s->nl = s->nl_coarse;
        s->grid = s->grid_used;
    }
    return HK_OK;
}

static int solve_one(solver *s, double omega, problem_kind kind, double complex F[36],
                     bem_results *res, size_t iw, hk_error *err)
{
    double k = 0, nu = 0;
    if (kind == KIND_WAVE) {
        nu = omega * omega / s->g;
#ifdef BEM_HAVE_FINITE
        k = isfinite(s->depth) ? bem_wavenumber(omega, s->g, s->depth) : nu;
        /* beyond nu h = 40 the sea bed is invisible to the Green function
         * (its effect is below 1e-3 and the finite-depth tables stop): the
         * deep-water one serves, the incident wave keeps its depth profile */
        bem_green_fd_free(s->fd);
        s->fd = NULL;
        s->finite_green = isfinite(s->depth) && nu * s->depth <= 40.0;
        if (s->finite_green) {
            int rc = bem_green_fd_new(nu, s->depth, &s->fd, err);
            if (rc)
                return hk_fail_prefix(err, rc, "omega = %g rad/s", omega);
        }
#else
        k = nu;
#endif
    }
    size_t nb = kind == KIND_WAVE ? s->nb : 0, n = s->n, ld = s->m;
    /* the lid's rows only where an irregular frequency may be */
    s->rows = n;
    if (s->nl_fine && omega >= s->lid_from) {
        int rc = choose_lid(s, omega, kind, err);
        if (rc)
            return hk_fail_prefix(err, rc, "omega = %g rad/s: the lid", omega);
        s->rows = n + s->nl;
        /* each point stands for the area grid^2 of the lid */
        s->lid_weight = s->grid > 0 && s->grid_fine > 0 ? s->grid / s->grid_fine : 1.0;
        res->nlid_used++;
        if (!res->nlid_fewest || s->nl < res->nlid_fewest)
            res->nlid_fewest = s->nl;
    }
    double t0 = now_seconds();
    /* the deep-water table, once a run (counted in the first assembly):
     * it costs about as much as 4e5 direct evaluations, so small meshes
     * go without */
    if (kind == KIND_WAVE && !s->finite_green && !s->deep_tab &&
        (double)s->m * (double)s->n * s->nimg > 4e5) {
        int rc = bem_green_deep_tab_new(&s->deep_tab, err);
        if (rc)
            return rc;
    }
    assemble(s, nu, kind);
    double t1 = now_seconds();
    for (int c = 0; c < s->ncls; c++) {
        size_t ncol = (size_t)s->nmode[c] + nb;
        double complex *B = s->rhs + (size_t)c * s->m * (6 + s->nb);
        double complex *P = s->phi + (size_t)c * s->m * (6 + s->nb);
        fill_rhs(s, c, omega, k, nb, B);
        if (s->direct) { /* (2 pi - D) phi = -S dphi/dn */
            potentials(s, c, ncol, B, P);
            for (size_t q = 0; q < s->m * ncol; q++)
                P[q] = -P[q];
        }
        /* the lid's extra equations: least squares (QR), else an LU */
        double rcond = 0;
        int refined = 0;
        double complex *X = s->direct ? P : B;
        int rc = s->rows > n ? bem_dense_lsq(s->rows, n, ncol, s->K[c], ld, X, ld, s->work,
                                             &rcond, &refined, err)
                             : bem_dense_lu(n, ncol, s->K[c], ld, X, ld, s->work, &rcond,
                                            &refined, err);
        if (rc)
            return hk_fail_prefix(err, rc, "omega = %g rad/s", omega);
        res->nrefined += (size_t)refined;
        res->nfactored++;
        rc = bem_note_rcond(res, omega, iw, c, rcond, err);
        if (rc) /* condition.c */
            return rc;
        if (ncol == 0)
            continue;
        if (!s->direct)
            potentials(s, c, ncol, B, P);
    }
    radiation_forces(s, F);
    if (kind == KIND_WAVE)
        far_field_damping(s, omega, k, res->damping_far + 6 * iw);
    for (size_t b = 0; b < nb; b++)
        exciting_forces(s, omega, k, b, res->excitation + (b * res->nw + iw) * 6,
                        res->haskind + (b * res->nw + iw) * 6);
    if (kind == KIND_WAVE && res->potentials)
        keep_potentials(s, res, iw);
    /* a Green function outside its range or a singular system must not pass
     * as numbers */
    int finite = 1;
    for (int q = 0; q < 36; q++)
        finite &= isfinite(creal(F[q])) && isfinite(cimag(F[q]));
    for (size_t b = 0; b < nb; b++)
        for (int q = 0; q < 6; q++) {
            double complex x = res->excitation[(b * res->nw + iw) * 6 + q];
            double complex h = res->haskind[(b * res->nw + iw) * 6 + q];
            finite &= isfinite(creal(x)) && isfinite(cimag(x)) && isfinite(creal(h)) &&
                      isfinite(cimag(h));
        }
    if (!finite)
        return hk_fail(err, HK_EINVAL, "omega = %g rad/s: the solution is not finite (a "
                       "panel too close to the sea bed or to another panel?)", omega);
    double t2 = now_seconds();
    res->assembly_seconds += t1 - t0;
    res->solve_seconds += t2 - t1;
    return HK_OK;
}

/* ---- driver ------------------------------------------------------------------------------ */

static int check_options(const bem_options *o, hk_error *err)
{
    if (!(o->rho > 0 && isfinite(o->rho)) || !(o->g > 0 && isfinite(o->g)))
        return hk_fail(err, HK_EINVAL, "rho and g must be positive and finite (%g, %g)",
                       o->rho, o->g);
    if (!(o->depth > 0))
        return hk_fail(err, HK_EINVAL, "depth %g m: must be positive (or infinite)", o->depth);
#ifndef BEM_HAVE_FINITE
    if (isfinite(o->depth))
        return hk_fail(err, HK_EINVAL, "finite depth (%g m) is not available in this build "
                       "(no finite-depth Green function); use deep water", o->depth);
#endif
    for (size_t k = 0; k < o->nomega; k++)
        if (!(o->omega[k] > 0 && isfinite(o->omega[k])) || (k && !(o->omega[k] > o->omega[k - 1])))
            return hk_fail(err, HK_EINVAL, "frequency %zu (%g rad/s): frequencies must be "
                           "positive, finite and ascending", k + 1, o->omega[k]);
    for (size_t k = 0; k < o->nheading; k++)
        if (!isfinite(o->heading[k]) || (k && !(o->heading[k] > o->heading[k - 1])))
            return hk_fail(err, HK_EINVAL, "heading %zu (%g deg): headings must be finite and "
                           "ascending", k + 1, o->heading[k]);
    for (int c = 0; c < 3; c++)
        if (!isfinite(o->reference[c]))
            return hk_fail(err, HK_EINVAL, "the reference point is not finite");
    if (o->nomega == 0 && !o->limits)
        return hk_fail(err, HK_EINVAL, "nothing to compute: no frequencies and no limits");
    return HK_OK;
}

/* The frequencies the Green functions can take for a body of size L (the
 * diagonal of its panels' box): nu L from 1e-10 to 1e6 (far beyond
 * either end the limits are the answer, and the wave terms lose their
 * digits or overflow), and in finite depth nu h >= 1e-8 (green_finite.c). */
#define NU_SIZE_MIN 1e-10
#define NU_SIZE_MAX 1e6
#define NU_DEPTH_MIN 1e-8

static int check_frequency_range(const bem_options *o, const bem_panel *p, size_t n,
                                 hk_error *err)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++) {
            lo[c] = fmin(lo[c], p[i].c[c]);
            hi[c] = fmax(hi[c], p[i].c[c]);
        }
    double L = fmax(hypot(hypot(hi[0] - lo[0], hi[1] - lo[1]), hi[2] - lo[2]), p[0].radius);
    for (size_t k = 0; k < o->nomega; k++) {
        double w = o->omega[k], nu = w * w / o->g;
        if (nu * L < NU_SIZE_MIN)
            return hk_fail(err, HK_EINVAL, "omega = %g rad/s: too low for the Green function "
                           "(nu L = %g < %g, L = %g m the body's size); the zero-frequency "
                           "limit, omega = 0, is what it tends to", w, nu * L, NU_SIZE_MIN, L);
        if (isfinite(o->depth) && nu * o->depth < NU_DEPTH_MIN)
            return hk_fail(err, HK_EINVAL, "omega = %g rad/s: too low for the finite-depth Green "
                           "function (nu h = %g < %g, omega < %g rad/s in %g m); the "
                           "zero-frequency limit, omega = 0, is what it tends to", w,
                           nu * o->depth, NU_DEPTH_MIN, sqrt(NU_DEPTH_MIN * o->g / o->depth),
                           o->depth);
        if (nu * L > NU_SIZE_MAX)
            return hk_fail(err, HK_EINVAL, "omega = %g rad/s: too high for the Green function "
                           "(nu L = %g > %g, L = %g m the body's size); the infinite-frequency "
                           "limit, omega = inf, is what it tends to", w, nu * L, NU_SIZE_MAX, L);
    }
    return HK_OK;
}

static int alloc_results(bem_results **out, const bem_options *o, hk_error *err)
{
    bem_results *r = calloc(1, sizeof *r);
    if (!r)
        return hk_fail(err, HK_ENOMEM, "out of memory for the results");
    r->nw = o->nomega;
    r->nb = o->nheading;
    size_t nw = r->nw ? r->nw : 1, nb = r->nb ? r->nb : 1;
    r->omega = malloc(nw * sizeof *r->omega);
    r->heading = malloc(nb * sizeof *r->heading);
    r->added_mass = calloc(nw * 36, sizeof *r->added_mass);
    r->damping = calloc(nw * 36, sizeof *r->damping);
    r->excitation = calloc(nb * nw * 6, sizeof *r->excitation);
    r->haskind = calloc(nb * nw * 6, sizeof *r->haskind);
    r->damping_far = calloc(nw * 6, sizeof *r->damping_far);
    if (!r->omega || !r->heading || !r->added_mass || !r->damping || !r->excitation ||
        !r->haskind || !r->damping_far) {
        bem_results_free(r);
        return hk_fail(err, HK_ENOMEM, "out of memory for the results");
    }
    if (r->nw)
        memcpy(r->omega, o->omega, r->nw * sizeof *r->omega);
    if (r->nb)
        memcpy(r->heading, o->heading, r->nb * sizeof *r->heading);
    *out = r;
    return HK_OK;
}

static void free_solver(solver *s)
{
    for (int c = 0; c < MAX_CLS; c++) {
        free(s->K[c]);
        free(s->S[c]);
        free(s->rank_S[c]);
        free(s->rank_D[c]);
    }
    free(s->rhs);
    free(s->phi);
    bem_green_deep_tab_free(s->deep_tab);
    free(s->lid_coarse);
    bem_dense_work_free(s->work);
#ifdef BEM_HAVE_FINITE
    bem_green_fd_free(s->fd);
#endif
}

/* The big matrices: on Linux in huge pages where the kernel offers them
 * (transparent_hugepage "madvise"): first touching some 100 MB in 4 kB
 * pages costs a second of system time per run.  free() releases them. */
static void *alloc_matrix(size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const size_t huge = (size_t)2 << 20;
    if (bytes >= 4 * huge) {
        void *p = NULL;
        if (posix_memalign(&p, huge, bytes) != 0)
            return NULL;
        madvise(p, bytes, MADV_HUGEPAGE); /* advice only: its failure changes nothing */
        return p;
    }
#endif
    return malloc(bytes);
}

static int alloc_solver(solver *s, size_t n, hk_error *err)
{
    if (s->m > 46000)
        return hk_fail(err, HK_EINVAL, "%zu panels: too many for a dense solve", n);
    for (int c = 0; c < s->ncls; c++) {
        s->K[c] = alloc_matrix(s->m * n * sizeof(double complex));
        s->S[c] = alloc_matrix(s->m * n * sizeof(double complex));
        if (!s->K[c] || !s->S[c])
            return hk_fail(err, HK_ENOMEM, "out of memory for %d matrices of %zu x %zu",
                           2 * s->ncls, n, n);
        if (!s->direct)
            continue;
        s->rank_S[c] = alloc_matrix(s->m * n * sizeof(double));
        s->rank_D[c] = alloc_matrix(s->m * n * sizeof(double));
        if (!s->rank_S[c] || !s->rank_D[c])
            return hk_fail(err, HK_ENOMEM, "out of memory for %d matrices of %zu x %zu",
                           4 * s->ncls, s->m, n);
    }
    size_t cols = (size_t)s->ncls * s->m * (6 + s->nb);
    s->rhs = malloc(cols * sizeof *s->rhs);
    s->phi = malloc(cols * sizeof *s->phi);
    if (!s->rhs || !s->phi)
        return hk_fail(err, HK_ENOMEM, "out of memory for the right-hand sides");
    return bem_dense_work_new(s->m, n, 6 + s->nb, &s->work, err);
}

static void store_radiation(const double complex F[36], double omega, double *a, double *b)
{
    for (int q = 0; q < 36; q++) {
        a[q] = creal(F[q]);
        if (b)
            b[q] = -omega * cimag(F[q]);
    }
}

/* Net flux Q_j = int_S n_j dS of each mode over the whole body: only the
 * class even in x and y (0) has any; below 1e-8 of int |n_j| dS it is 0. */
static void mode_flux(const solver *s, double q[6])
{
    for (int j = 0; j < 6; j++) {
        double sum = 0, mag = 0;
        for (size_t i = 0; i < s->n; i++) {
            sum += s->p[i].area * s->p[i].gn[j];
            mag += s->p[i].area * fabs(s->p[i].gn[j]);
        }
        q[j] = s->mode_cls[j] == 0 && fabs(sum) > 1e-8 * mag ? s->nimg * sum : 0.0;
    }
}

/* In finite depth the zero-frequency entries of modes i, j that both move
 * water across the layer's far boundary (Q_i Q_j != 0: heave, and roll or
 * pitch whose waterplane moment about the reference is not zero) grow like
 * -rho Q_i Q_j ln(2kh) / (2 pi h) as omega -> 0: infinite in the limit.
 * share/doc/bem.md, "Limits in finite depth". */
static void layer_infinities(const double q[6], double a[36])
{
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            if (q[i] * q[j] != 0)
                a[6 * i + j] = copysign(INFINITY, q[i] * q[j]);
}

static int solve_all(const hk_mesh *mesh, const bem_options *opt, bem_results **out,
                     double layer_a[36], double layer_q[6], hk_error *err);

int bem_solve(const hk_mesh *mesh, const bem_options *opt, bem_results **out, hk_error *err)
{
    return solve_all(mesh, opt, out, NULL, NULL, err);
}

int bem_solve_layer(const hk_mesh *mesh, const bem_options *opt, bem_results **out,
                    double layer_a[36], double flux[6], hk_error *err)
{
    if (!isfinite(opt->depth) || !opt->limits)
        return hk_fail(err, HK_EINVAL, "bem_solve_layer: needs a finite depth and the limits");
    return solve_all(mesh, opt, out, layer_a, flux, err);
}

static int solve_all(const hk_mesh *mesh, const bem_options *opt, bem_results **out,
                     double layer_a[36], double layer_q[6], hk_error *err)
{
    int rc = check_options(opt, err);
    if (rc)
        return rc;
    solver s;
    memset(&s, 0, sizeof s);
    bem_panel *panels = NULL;
    bem_results *res = NULL;
    if ((mesh->isx && opt->reference[0] != 0) || (mesh->isy && opt->reference[1] != 0))
        return hk_fail(err, HK_EINVAL, "the reference point (%g, %g, %g) m is off a symmetry "
                       "plane of the mesh (ISX %d, ISY %d)", opt->reference[0],
                       opt->reference[1], opt->reference[2], mesh->isx, mesh->isy);
    /* panels lying in z = 0 are a lid: left out of the hull, their
     * centroids are lid points */
    hk_mesh hull;
    double(*lid)[3] = NULL;
    size_t nlid_panels = 0;
    rc = bem_split_lid(mesh, &hull, &lid, &nlid_panels, err);
    if (rc)
        return rc;
    rc = bem_panels_from_mesh(&hull, opt->reference, &panels, err);
    for (size_t i = 0; !rc && isfinite(opt->depth) && i < mesh->nv; i++)
        if (mesh->v[3 * i + 2] < -opt->depth)
            rc = hk_fail(err, HK_EINVAL, "vertex %zu: below the sea bed (z = %g m, depth %g m)",
                         i + 1, mesh->v[3 * i + 2], opt->depth);
    if (!rc)
        rc = check_frequency_range(opt, panels, hull.np, err);
    s.p = panels;
    s.n = s.m = hull.np;
    int use_lid = opt->lid && opt->formulation == BEM_DIRECT;
    if (!rc && use_lid && nlid_panels) {
        s.nl = nlid_panels;
    } else if (!rc && use_lid) {
        free(lid);
        lid = NULL;
        rc = bem_lid_points(&hull, 0.0, &lid, &s.nl, &s.grid_fine, err);
    }
    if (rc) {
        free(hull.p);
        free(lid);
        free(panels);
        return rc;
    }
    s.lid = s.lid_fine = (const double(*)[3])lid;
    s.nl_fine = s.nl;
    s.hull = &hull;
    s.m = s.n + s.nl;
    s.rho = opt->rho;
    s.g = opt->g;
    s.depth = opt->depth;
    s.threads = opt->threads;
    s.direct = opt->formulation == BEM_DIRECT;
    s.heading = opt->heading;
    s.nb = opt->nheading;
    setup_symmetry(&s, mesh->isx != 0, mesh->isy != 0);
    double bound = bem_irregular_bound(panels, s.n, s.nimg, s.g);
    s.lid_from = !s.nl_fine                ? INFINITY
                 : opt->lid == BEM_LID_AUTO ? BEM_LID_MARGIN * bound
                                            : 0.0;
    s.lid_fine_only = opt->lid == BEM_LID_FINE;
    rc = alloc_solver(&s, s.n, err);
    if (!rc)
        rc = alloc_results(&res, opt, err);
    if (!rc) {
        res->npanels = s.n;
        res->nlid = s.nl;
        res->nlid_panels = nlid_panels;
        res->irregular_bound = bound;
        res->lid_from = s.lid_from;
        for (size_t i = 0; i < s.n; i++) {
            double d[3];
            for (int c = 0; c < 3; c++)
                d[c] = panels[i].c[c] - opt->reference[c];
            res->size = fmax(res->size, sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
        }
        res->nsystems = (size_t)s.ncls;
        if (opt->drift && opt->nomega) {
            res->potentials = malloc(opt->nomega * (6 + s.nb) * s.n * (size_t)s.nimg *
                                     sizeof *res->potentials);
            if (!res->potentials)
                rc = hk_fail(err, HK_ENOMEM, "out of memory for the panel potentials (drift)");
        }
    }
    double complex F[36];
    size_t total = opt->nomega + (opt->limits ? 2 : 0), step = 0;
    if (!rc && opt->limits) {
        s.finite_limit = isfinite(opt->depth);
        if (opt->progress)
            opt->progress(opt->progress_ctx, step++, total, 0.0);
        bem_limit_green_init(&s.lim, 0, opt->depth);
        rc = solve_one(&s, 0.0, KIND_ZERO, F, res, 0, err);
        if (!rc)
            store_radiation(F, 0, res->added_mass_zero, NULL);
        if (!rc && s.finite_limit) {
            double q[6];
            mode_flux(&s, q);
            if (layer_a)
                memcpy(layer_a, res->added_mass_zero, sizeof res->added_mass_zero);
            if (layer_q)
                memcpy(layer_q, q, sizeof q);
            layer_infinities(q, res->added_mass_zero);
        }
        if (!rc && opt->progress)
            opt->progress(opt->progress_ctx, step++, total, INFINITY);
        bem_limit_green_init(&s.lim, 1, opt->depth);
        if (!rc)
            rc = solve_one(&s, INFINITY, KIND_INF, F, res, 0, err);
        if (!rc) {
            store_radiation(F, 0, res->added_mass_inf, NULL);
            res->has_limits = 1;
        }
    }
    for (size_t w = 0; !rc && w < opt->nomega; w++) {
        if (opt->progress)
            opt->progress(opt->progress_ctx, step++, total, opt->omega[w]);
        rc = solve_one(&s, opt->omega[w], KIND_WAVE, F, res, w, err);
        if (!rc)
            store_radiation(F, opt->omega[w], res->added_mass + 36 * w, res->damping + 36 * w);
    }
    free_solver(&s);
    free(lid);
    free(hull.p);
    free(panels);
    if (rc) {
        bem_results_free(res);
        return rc;
    }
    *out = res;
    return HK_OK;
}
