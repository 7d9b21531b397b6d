/* assemble.c -- the matrices of the panel equations (solver.h): panel
 * integrals of the Rankine part and of its free-surface and sea-bed images
 * (exact near, quadrature points farther, centroids far), the wave part of
 * the Green function, the symmetry images summed into the classes; for the
 * direct formulation over the upper triangle of 32 x 32 tiles, with the
 * frequency-independent parts cached from one frequency to the next
 * (share/doc/bem.md, "Green function"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "solver.h"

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
static void wave_pair(const solver *s, double nu, const double x[3], size_t ix,
                      const double xi[3], size_t ixi, double complex *val, double complex gx[3],
                      double complex gxi[3])
{
    double g1[3];
    double v1 = bem_green_surface_image(x, xi, g1);
#ifdef BEM_HAVE_FINITE
    if (s->finite_green) {
        bem_green_finite_pair_at(s->fd, x, s->fd_pt + ix, xi, s->fd_pt + ixi, val, gx, gxi);
    } else
#else
    (void)ix;
    (void)ixi;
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
            wave_pair(s, nu, xi_, i, pj->c, j, &v, gx, gxi);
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

/* G at (x; xi), the points of rows ix and ixi (their depth factors), with
 * its gradients in both points: in finite depth John's series as it is, in
 * deep water the tabulated G_w plus 1/r. */
static void green_whole(const solver *s, double nu, const double x[3], size_t ix,
                        const double xi[3], size_t ixi, double complex *val, double complex gx[3],
                        double complex gxi[3])
{
#ifdef BEM_HAVE_FINITE
    if (s->finite_green) {
        bem_green_finite_whole_pair_at(s->fd, x, s->fd_pt + ix, xi, s->fd_pt + ixi, val, gx, gxi);
        return;
    }
#else
    (void)ix;
    (void)ixi;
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
    green_whole(s, nu, x, i, pj->c, j, &v, gx, gxi);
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
            int all_whole = 1; /* then the cache holds nothing for the entry */
            for (int k = 0; k < s->nimg; k++) {
                double complex e[4] = {0, 0, 0, 0};
                double r[2] = {0, 0}, q[2] = {0, 0};
                int whole = whole_at_centroids(s, i, j, k, both);
                all_whole &= whole;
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
            size_t a = i + j * m, b = j + i * m;
            for (int c = 0; c < s->ncls; c++) {
                double complex ka = kc[0][c], sa = sc[0][c], kb = kc[1][c], sb = sc[1][c];
                if (!all_whole) { /* else the cache holds nothing for the entry */
                    if (build) {
                        s->rank_S[c][a] = rs[0][c];
                        s->rank_D[c][a] = rd[0][c] + (i == j ? 2.0 * M_PI : 0.0);
                        if (both) {
                            s->rank_S[c][b] = rs[1][c];
                            s->rank_D[c][b] = rd[1][c];
                        }
                    }
                    ka += s->rank_D[c][a];
                    sa += s->rank_S[c][a];
                    if (both) {
                        kb += s->rank_D[c][b];
                        sb += s->rank_S[c][b];
                    }
                }
                s->K[c][a] = wl * ka;
                s->S[c][a] = wl * sa;
                if (both) {
                    s->K[c][b] = kb;
                    s->S[c][b] = sb;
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
void bem_assemble(solver *s, double nu, problem_kind kind)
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
