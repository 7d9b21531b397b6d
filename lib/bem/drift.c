/* drift.c -- mean drift forces from the first-order solution (bem.h,
 * share/doc/bem.md "Mean drift").
 *
 * Two methods, both per unit wave amplitude squared:
 *
 * - far field (momentum conservation, Maruo for surge and sway, Newman for
 *   yaw): from the Kochin function of the disturbance potential (scattered
 *   plus radiated with the RAOs), by Green's identity over the panels with
 *   the propagating mode Z(z) e^{ik(x cos t + y sin t)};
 * - near field (direct pressure integration, Pinkster): the velocity
 *   squared over the mean wetted surface, the relative wave elevation
 *   squared along the waterline, the motion times pressure gradient, the
 *   rotation of the first-order pressure force and what the second-order
 *   part of the rotation does to the buoyancy and the waterplane; moments
 *   about the mean position of the reference point.
 *
 * The panels' tangential velocity comes from a least-squares fit of the
 * potential over each panel's neighbours (panels whose centroids are within
 * the sum of the two panel radii, not across an edge sharper than about
 * 70 degrees), corrected by the known normal derivative for the offset of
 * the neighbour's centroid off the panel plane.  Everything is done on the
 * whole body: the stored part and its mirror images.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bem_internal.h"
#include "green.h"

double bem_plan_radius(const bem_panel *p, size_t n)
{
    double r = 0;
    for (size_t i = 0; i < n; i++)
        r = fmax(r, hypot(p[i].c[0], p[i].c[1]) + p[i].radius);
    return r;
}

/* A function of theta that sums plane waves e^{ik x.e_theta} from points
 * within r of the origin has Fourier harmonics J_m(kr), negligible (below
 * about 1e-12 of the largest) for m > kr + 9 (kr)^{1/3} (the Airy
 * transition of J_m); a product of two such functions twice that.  The
 * trapezoidal rule with N points integrates every harmonic below N exactly. */
size_t bem_far_angles(double k, double r)
{
    double kr = k * r;
    if (!(kr >= 0) || !isfinite(kr))
        kr = 0;
    double n = 2.0 * (kr + 9.0 * cbrt(kr)) + 16.0;
    if (n > 1e5) /* no body and frequency of this solver gets near */
        n = 1e5;
    return 8 * (size_t)ceil(n / 8.0);
}

/* neighbours of a panel: centroids within this times the sum of the radii */
#ifndef NEIGHBOUR_REACH
#define NEIGHBOUR_REACH 1.05
#endif

typedef struct wl_segment {
    size_t panel;  /* whole-body panel it bounds */
    double x[3];   /* midpoint (z = 0), m */
    double len;    /* m */
} wl_segment;

typedef struct drift_body {
    size_t n;                  /* whole-body panels: image k of stored panel i is k n0 + i */
    bem_panel *p;
    size_t *nb_first, *nb_idx; /* neighbours of panel i: nb_idx[nb_first[i] .. nb_first[i+1]) */
    double (*nb_w)[3];         /* tangential gradient = sum w (phi_j - phi_i - dn_i (n_i . d)) */
    wl_segment *wl;
    size_t nwl;
    double plan_radius;        /* bem_plan_radius of the whole body, m */
    /* hydrostatics of the wetted hull, about the reference point r0:
     * for the second-order rotation of the buoyancy and the waterplane */
    double volume;             /* m^3 */
    double rb[3];              /* centre of buoyancy - r0, m */
    double awp;                /* waterplane area, m^2 */
    double wp1[2];             /* int (x - x0), (y - y0) over the waterplane, m^3 */
    double wz;                 /* the waterplane's height above r0, -z0, m */
} drift_body;

static void body_free(drift_body *b)
{
    free(b->p);
    free(b->nb_first);
    free(b->nb_idx);
    free(b->nb_w);
    free(b->wl);
}

/* Image k's signs, in the order of the solver's symmetry images. */
static void image_signs(int isx, int isy, int k, double *fx, double *fy)
{
    int bx = isx ? (k & 1) : 0, by = isy ? (isx ? (k >> 1) & 1 : k & 1) : 0;
    *fx = bx ? -1.0 : 1.0;
    *fy = by ? -1.0 : 1.0;
}

/* The whole hull (the stored part and its mirror images, each mirrored
 * panel turned round to keep facing the fluid). */
static int whole_hull(const hk_mesh *hull, int nimg, hk_mesh *out, hk_error *err)
{
    memset(out, 0, sizeof *out);
    out->nv = (size_t)nimg * hull->nv;
    out->np = (size_t)nimg * hull->np;
    out->ulen = 1;
    out->v = malloc(3 * out->nv * sizeof *out->v);
    out->p = malloc(4 * out->np * sizeof *out->p);
    if (!out->v || !out->p) {
        free(out->v);
        free(out->p);
        return hk_fail(err, HK_ENOMEM, "drift: out of memory for the whole hull");
    }
    for (int k = 0; k < nimg; k++) {
        double fx, fy;
        image_signs(hull->isx, hull->isy, k, &fx, &fy);
        for (size_t v = 0; v < hull->nv; v++) {
            double *o = out->v + 3 * ((size_t)k * hull->nv + v);
            o[0] = fx * hull->v[3 * v];
            o[1] = fy * hull->v[3 * v + 1];
            o[2] = hull->v[3 * v + 2];
        }
        for (size_t q = 0; q < hull->np; q++) {
            const int64_t *s = hull->p + 4 * q;
            int64_t *o = out->p + 4 * ((size_t)k * hull->np + q);
            int nv = s[3] < 0 ? 3 : 4;
            int64_t off = (int64_t)((size_t)k * hull->nv);
            for (int a = 0; a < nv; a++) /* reversed when mirrored an odd number of times */
                o[a] = s[fx * fy < 0 ? nv - 1 - a : a] + off;
            if (nv == 3)
                o[3] = -1;
        }
    }
    return HK_OK;
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Solves the symmetric positive definite m x m system A x = b (Cholesky,
 * A overwritten); 0 when A is not positive definite to working accuracy. */
static int spd_solve(int m, double *A, double *b)
{
    for (int j = 0; j < m; j++) {
        double d = A[j * m + j];
        for (int k = 0; k < j; k++)
            d -= A[j * m + k] * A[j * m + k];
        if (!(d > 1e-10 * A[j * m + j]))
            return 0;
        A[j * m + j] = sqrt(d);
        for (int i = j + 1; i < m; i++) {
            double v = A[i * m + j];
            for (int k = 0; k < j; k++)
                v -= A[i * m + k] * A[j * m + k];
            A[i * m + j] = v / A[j * m + j];
        }
    }
    for (int i = 0; i < m; i++) {
        for (int k = 0; k < i; k++)
            b[i] -= A[i * m + k] * b[k];
        b[i] /= A[i * m + i];
    }
    for (int i = m - 1; i >= 0; i--) {
        for (int k = i + 1; k < m; k++)
            b[i] -= A[k * m + i] * b[k];
        b[i] /= A[i * m + i];
    }
    return 1;
}

/* The fit's basis at the in-plane offset (u, v): the gradient, then (with
 * nbasis 5) the second derivatives, so that a one-sided neighbourhood (a
 * waterline or a corner) still gives the gradient at the centroid to
 * second order. */
static void basis(double u, double v, double f[5])
{
    f[0] = u;
    f[1] = v;
    f[2] = 0.5 * u * u;
    f[3] = u * v;
    f[4] = 0.5 * v * v;
}

/* Weights of panel i's gradient fit over its neighbours first .. used:
 * rows 0 and 1 of the weighted pseudo-inverse, as global vectors. */
static int fit_weights(drift_body *b, size_t i, size_t first, size_t used, const double (*uv)[2])
{
    const bem_panel *pi = b->p + i;
    for (int nbasis = 5; nbasis >= 2; nbasis -= 3) {
        if (used - first < (size_t)nbasis + (nbasis == 5 ? 1 : 0))
            continue;
        double A[25] = {0}, r0[5], r1[5];
        for (size_t q = first; q < used; q++) {
            double f[5], w = 1.0 / (uv[q][0] * uv[q][0] + uv[q][1] * uv[q][1]);
            basis(uv[q][0], uv[q][1], f);
            for (int a = 0; a < nbasis; a++)
                for (int c = 0; c < nbasis; c++)
                    A[a * nbasis + c] += w * f[a] * f[c];
        }
        double A1[25];
        memcpy(A1, A, sizeof A);
        for (int a = 0; a < 5; a++)
            r0[a] = r1[a] = 0;
        r0[0] = 1;
        r1[1] = 1;
        if (!spd_solve(nbasis, A, r0) || !spd_solve(nbasis, A1, r1))
            continue;
        for (size_t q = first; q < used; q++) { /* gradient = (A^-1 F^T W)_{0,1} d */
            double f[5], w = 1.0 / (uv[q][0] * uv[q][0] + uv[q][1] * uv[q][1]), gu = 0, gv = 0;
            basis(uv[q][0], uv[q][1], f);
            for (int a = 0; a < nbasis; a++) {
                gu += r0[a] * f[a] * w;
                gv += r1[a] * f[a] * w;
            }
            for (int c = 0; c < 3; c++)
                b->nb_w[q][c] = gu * pi->e1[c] + gv * pi->e2[c];
        }
        return 1;
    }
    return 0;
}

/* Least-squares tangential-gradient weights of every panel. */
static int neighbours(drift_body *b, hk_error *err)
{
    size_t n = b->n, cap = 16 * n, used = 0;
    b->nb_first = malloc((n + 1) * sizeof *b->nb_first);
    b->nb_idx = malloc(cap * sizeof *b->nb_idx);
    b->nb_w = malloc(cap * sizeof *b->nb_w);
    double(*uv)[2] = malloc(cap * sizeof *uv);
    if (!b->nb_first || !b->nb_idx || !b->nb_w || !uv) {
        free(uv);
        return hk_fail(err, HK_ENOMEM, "drift: out of memory for the neighbour lists");
    }
    for (size_t i = 0; i < n; i++) {
        const bem_panel *pi = b->p + i;
        b->nb_first[i] = used;
        size_t first = used;
        for (size_t j = 0; j < n; j++) {
            const bem_panel *pj = b->p + j;
            double d[3] = {pj->c[0] - pi->c[0], pj->c[1] - pi->c[1], pj->c[2] - pi->c[2]};
            double r = NEIGHBOUR_REACH * (pi->radius + pj->radius);
            if (j == i || dot3(d, d) > r * r || dot3(pi->n, pj->n) < 0.35)
                continue;
            if (used == cap) {
                cap *= 2;
                size_t *ni = realloc(b->nb_idx, cap * sizeof *ni);
                if (ni)
                    b->nb_idx = ni;
                double(*nw)[3] = ni ? realloc(b->nb_w, cap * sizeof *nw) : NULL;
                if (nw)
                    b->nb_w = nw;
                double(*nuv)[2] = nw ? realloc(uv, cap * sizeof *nuv) : NULL;
                if (!nuv) {
                    free(uv);
                    return hk_fail(err, HK_ENOMEM, "drift: out of memory for the neighbour lists");
                }
                uv = nuv;
            }
            b->nb_idx[used] = j;
            uv[used][0] = dot3(d, pi->e1);
            uv[used][1] = dot3(d, pi->e2);
            used++;
        }
        if (!fit_weights(b, i, first, used, (const double(*)[2])uv))
            used = first; /* no two independent directions: no tangential velocity */
    }
    b->nb_first[n] = used;
    free(uv);
    return HK_OK;
}

/* Waterline segments: panel edges with both ends in z = 0. */
static int waterline(drift_body *b, const hk_mesh *whole, hk_error *err)
{
    double size = 0;
    for (size_t i = 0; i < b->n; i++)
        size = fmax(size, b->p[i].radius);
    double tol = 1e-6 * size;
    b->wl = malloc(4 * b->n * sizeof *b->wl);
    if (!b->wl)
        return hk_fail(err, HK_ENOMEM, "drift: out of memory for the waterline");
    for (size_t i = 0; i < b->n; i++) {
        const int64_t *ix = whole->p + 4 * i;
        int nv = ix[3] < 0 ? 3 : 4;
        for (int a = 0; a < nv; a++) {
            const double *va = whole->v + 3 * ix[a], *vb = whole->v + 3 * ix[(a + 1) % nv];
            if (fabs(va[2]) > tol || fabs(vb[2]) > tol)
                continue;
            wl_segment *s = b->wl + b->nwl;
            s->panel = i;
            for (int c = 0; c < 3; c++)
                s->x[c] = 0.5 * (va[c] + vb[c]);
            s->x[2] = 0;
            s->len = hypot(va[0] - vb[0], va[1] - vb[1]);
            if (s->len > 0)
                b->nwl++;
        }
    }
    return HK_OK;
}

/* The hull's volume, centre of buoyancy and waterplane moments about the
 * reference point (hk_mesh_hydrostatics gives them about the origin). */
static int body_hydrostatics(drift_body *b, const hk_mesh *whole, const bem_options *opt,
                             hk_error *err)
{
    hk_hydro_input in = {.rho = opt->rho, .g = opt->g};
    hk_hydrostatics h;
    int rc = hk_mesh_hydrostatics(whole, &in, &h, err);
    if (rc)
        return hk_fail_prefix(err, rc, "drift: the moving body's hydrostatics");
    const double *r0 = opt->reference;
    double A = h.awp, mx = A * h.cof[0], my = A * h.cof[1];
    b->volume = h.volume;
    for (int c = 0; c < 3; c++)
        b->rb[c] = h.cob[c] - r0[c];
    b->awp = A;
    b->wp1[0] = mx - r0[0] * A;
    b->wp1[1] = my - r0[1] * A;
    b->wz = -r0[2];
    return HK_OK;
}

/* free_body: with the hydrostatics the moving body needs (a body held
 * fixed may stand on the sea bed, open there). */
static int body_new(const hk_mesh *mesh, const bem_options *opt, int free_body, drift_body *b,
                    hk_error *err)
{
    memset(b, 0, sizeof *b);
    hk_mesh hull, whole;
    double(*lid)[3] = NULL;
    size_t nlid = 0;
    int rc = bem_split_lid(mesh, &hull, &lid, &nlid, err);
    free(lid);
    if (rc)
        return rc;
    int nimg = (1 + (mesh->isx != 0)) * (1 + (mesh->isy != 0));
    rc = whole_hull(&hull, nimg, &whole, err);
    free(hull.p);
    if (rc)
        return rc;
    b->n = whole.np;
    rc = bem_panels_from_mesh(&whole, opt->reference, &b->p, err);
    if (!rc)
        b->plan_radius = bem_plan_radius(b->p, b->n);
    if (!rc)
        rc = neighbours(b, err);
    if (!rc)
        rc = waterline(b, &whole, err);
    if (!rc && free_body)
        rc = body_hydrostatics(b, &whole, opt, err);
    free(whole.v);
    free(whole.p);
    if (rc)
        body_free(b);
    return rc;
}

/* ---- waves ------------------------------------------------------------------------------ */

typedef struct wave {
    double omega, k, h, g;  /* h INFINITY: deep */
} wave;

/* Z(z) = cosh k(z+h)/cosh kh and Z'(z)/k without overflow. */
static void profile(const wave *w, double z, double *Z, double *dZ)
{
    if (isfinite(w->h)) {
        double e2h = exp(-2.0 * w->k * w->h), e2z = exp(-2.0 * w->k * (z + w->h));
        double ez = exp(w->k * z);
        *Z = ez * (1.0 + e2z) / (1.0 + e2h);
        *dZ = ez * (1.0 - e2z) / (1.0 + e2h);
    } else {
        *Z = *dZ = exp(w->k * z);
    }
}

/* The incident potential of unit amplitude, heading beta (rad), and its gradient. */
static double complex incident(const wave *w, double beta, const double x[3],
                               double complex grad[3])
{
    double cb = cos(beta), sb = sin(beta), Z, dZ;
    profile(w, x[2], &Z, &dZ);
    double complex e = I * w->g / w->omega * cexp(-I * w->k * (x[0] * cb + x[1] * sb));
    grad[0] = -I * w->k * cb * Z * e;
    grad[1] = -I * w->k * sb * Z * e;
    grad[2] = w->k * dZ * e;
    return Z * e;
}

/* int Z^2 dz over the depth (1/(2k) in deep water) and tanh kh. */
static void depth_factors(const wave *w, double *Ic, double *t)
{
    if (!isfinite(w->h)) {
        *Ic = 0.5 / w->k;
        *t = 1;
        return;
    }
    double e = exp(-2.0 * w->k * w->h), sech2 = 4.0 * e / ((1.0 + e) * (1.0 + e));
    *t = tanh(w->k * w->h);
    *Ic = 0.5 * w->h * sech2 + *t / (2.0 * w->k);
}

/* ---- the solution of one frequency and heading ------------------------------------------- */

typedef struct state {
    const drift_body *b;
    const double complex *pot; /* [6 + nb][n]: radiation modes, then scattered waves */
    const double complex *dnsc; /* [nb][n]: their normal derivative, -dphi_I/dn */
    const double *Z, *dZ;       /* [n]: the wave's depth profile Z and Z'/k at the centroids */
    size_t nb;
    wave w;
    double rho;
    int threads;                /* OpenMP threads; 0 the default */
} state;

/* Disturbance potential, its normal derivative and the incident wave at
 * every panel for heading b and body velocities u (NULL: fixed). */
static void disturbance(const state *s, size_t hb, double beta, const double complex u[6],
                        double complex *phid, double complex *dnd)
{
    size_t n = s->b->n;
    const double complex *ps = s->pot + (6 + hb) * n;
    for (size_t i = 0; i < n; i++) {
        const bem_panel *p = s->b->p + i;
        double complex gi[3];
        incident(&s->w, beta, p->c, gi);
        phid[i] = ps[i];
        dnd[i] = -(p->n[0] * gi[0] + p->n[1] * gi[1] + p->n[2] * gi[2]);
        for (int j = 0; u && j < 6; j++) {
            phid[i] += u[j] * s->pot[(size_t)j * n + i];
            dnd[i] += u[j] * p->gn[j];
        }
    }
}

/* The gradient of phi at panel i: least-squares tangential part, known normal part. */
static void gradient(const drift_body *b, size_t i, const double complex *phi,
                     const double complex *dn, double complex g[3])
{
    const bem_panel *p = b->p + i;
    for (int c = 0; c < 3; c++)
        g[c] = dn[i] * p->n[c];
    for (size_t q = b->nb_first[i]; q < b->nb_first[i + 1]; q++) {
        size_t j = b->nb_idx[q];
        double d[3] = {b->p[j].c[0] - p->c[0], b->p[j].c[1] - p->c[1], b->p[j].c[2] - p->c[2]};
        double complex diff = phi[j] - phi[i] - dn[i] * dot3(p->n, d);
        for (int c = 0; c < 3; c++)
            g[c] += diff * b->nb_w[q][c];
    }
}

static void cross_c(const double complex a[3], const double complex b[3], double complex o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* out[0..2] += scale Re(a x b*) / 2: the mean of a cross product of two
 * harmonic vectors. */
static void add_mean_cross(const double complex a[3], const double complex b[3], double scale,
                           double out[3])
{
    double complex bc[3] = {conj(b[0]), conj(b[1]), conj(b[2])}, o[3];
    cross_c(a, bc, o);
    for (int c = 0; c < 3; c++)
        out[c] += 0.5 * scale * creal(o[c]);
}

/* v x e_z */
static void cross_ez(const double complex v[3], double complex o[3])
{
    o[0] = v[1];
    o[1] = -v[0];
    o[2] = 0;
}

/* The relative wave elevation squared along the waterline: -1/4 rho g
 * |zeta_r|^2 over the strip between z = 0 and zeta_r, along the panel's
 * slope (n / |n_h|); zeta[q] is zeta_r at the middle of segment q. */
static void waterline_term(const drift_body *b, const double complex *zeta,
                           const double ref[3], double rho, double g, double out[6])
{
    for (size_t q = 0; q < b->nwl; q++) {
        const wl_segment *w = b->wl + q;
        const bem_panel *p = b->p + w->panel;
        double nh = hypot(p->n[0], p->n[1]);
        if (!(nh > 1e-3))
            continue;
        double r[3] = {w->x[0] - ref[0], w->x[1] - ref[1], w->x[2] - ref[2]};
        double gn[6] = {p->n[0], p->n[1], p->n[2], r[1] * p->n[2] - r[2] * p->n[1],
                        r[2] * p->n[0] - r[0] * p->n[2], r[0] * p->n[1] - r[1] * p->n[0]};
        double z2 = creal(zeta[q]) * creal(zeta[q]) + cimag(zeta[q]) * cimag(zeta[q]);
        for (int m = 0; m < 6; m++)
            out[m] -= 0.25 * rho * g * z2 * w->len / nh * gn[m];
    }
}

/* The rise of a waterline point x with the body: xi_3 + (alpha x r)_3. */
static double complex waterline_rise(const double complex *xi, const double x[3],
                                     const double ref[3])
{
    return xi[2] + xi[3] * (x[1] - ref[1]) - xi[4] * (x[0] - ref[0]);
}

/* The mean of the terms quadratic in the motions xi (complex amplitudes
 * about the reference point ref) that act on the first-order pressure
 * force and moment F1 (about the fixed point ref) and on the buoyancy:
 *
 *   - the rotation of F1 with the body, alpha x F1 and alpha x M1, and the
 *     moment of F1 about the moved point, xi x F1 (moments about the mean
 *     position of the reference point, as the far field's);
 *   - what the second-order part H of the rotation does to the hull's
 *     buoyancy and waterplane, less the share of that already in alpha x M1
 *     (M1 holds the first-order moment of the buoyancy, rho g V (xi + alpha
 *     x rb) x e_z, rotated as a whole; the buoyancy itself stays vertical):
 *
 *       F += -rho g int z2 dA e_z,
 *       M += rho g V [(H rb) x e_z - alpha x ((xi + alpha x rb) x e_z)]
 *            - rho g int z2 (w x e_z) dA,
 *
 *     w = (x - x0, y - y0, -z0) on the waterplane, z2 = e_z . H w its
 *     second-order rise (share/doc/bem.md, "Near field").
 *
 * H is that of R = Rz(yaw) Ry(pitch) Rx(roll) (share/doc/conventions.md):
 *
 *     H = | -(a5^2 + a6^2)/2      a4 a5            a4 a6        |
 *         |        0        -(a4^2 + a6^2)/2       a5 a6        |
 *         |        0               0         -(a4^2 + a5^2)/2   |
 *
 * its mean with a_i a_j -> Re(a_i a_j*)/2. */
static void motion_terms(const drift_body *b, const double complex xi[6],
                         const double complex F1[6], double rho, double g, double out[6])
{
    const double complex *a = xi + 3;
    add_mean_cross(a, F1, 1, out);
    add_mean_cross(a, F1 + 3, 1, out + 3);
    add_mean_cross(xi, F1, 1, out + 3);

    double P[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            P[i][j] = 0.5 * creal(a[i] * conj(a[j]));
    double H[3][3] = {{-0.5 * (P[1][1] + P[2][2]), P[0][1], P[0][2]},
                      {0, -0.5 * (P[0][0] + P[2][2]), P[1][2]},
                      {0, 0, -0.5 * (P[0][0] + P[1][1])}};
    double rhog = rho * g;
    /* the waterplane's second-order rise z2 = H[2] . w: with H's last row
     * (0, 0, H33) the same over the waterplane, H33 times its height wz */
    double z2 = H[2][2] * b->wz;
    out[2] -= rhog * z2 * b->awp;
    out[3] -= rhog * z2 * b->wp1[1];
    out[4] += rhog * z2 * b->wp1[0];
    /* the buoyancy rho g V e_z, its centre moved by H */
    double hb[3];
    for (int i = 0; i < 3; i++)
        hb[i] = H[i][0] * b->rb[0] + H[i][1] * b->rb[1] + H[i][2] * b->rb[2];
    double bv = rhog * b->volume;
    out[3] += bv * hb[1];
    out[4] -= bv * hb[0];
    /* less alpha x (first-order moment of the buoyancy) */
    double complex rb[3] = {b->rb[0], b->rb[1], b->rb[2]}, arb[3], v[3], vz[3];
    cross_c(a, rb, arb);
    for (int c = 0; c < 3; c++)
        v[c] = xi[c] + arb[c];
    cross_ez(v, vz);
    add_mean_cross(a, vz, -bv, out + 3);
}

/* The first-order pressure force and moment (about the fixed reference
 * point) of the body moving with xi at omega, from its equations of
 * motion: M x'' less the first-order force of the weight and of the
 * external springs and dampers (ks, bs; NULL: none), which are not
 * pressure.  Those equations (the restoring matrix WAMIT's way, without
 * couplings of translation to roll and pitch) take moments about the
 * reference point moving with the body: the weight's is
 * (alpha x rg) x (-m g e_z), rg from the mass matrix's couplings, and the
 * pressure's about the fixed point adds xi x (bv e_z), the buoyancy
 * bv = rho g V moved with the body, whatever m is.  motion_terms takes the
 * same moment off again (the buoyancy stays vertical). */
static void first_order_pressure(const double complex xi[6], const double *mass,
                                 const double *ks, const double *bs, double om, double g,
                                 double bv, double complex F1[6])
{
    for (int r = 0; r < 6; r++) {
        F1[r] = 0;
        for (int c = 0; c < 6; c++)
            F1[r] += (-om * om * mass[r * 6 + c] + (ks ? ks[r * 6 + c] : 0) +
                      I * om * (bs ? bs[r * 6 + c] : 0)) * xi[c];
    }
    double m = mass[0], rgc[3] = {0, 0, 0};
    if (m > 0) {
        rgc[0] = mass[1 * 6 + 5] / m;
        rgc[1] = mass[2 * 6 + 3] / m;
        rgc[2] = mass[0 * 6 + 4] / m;
    }
    double complex arg[3] = {xi[4] * rgc[2] - xi[5] * rgc[1], xi[5] * rgc[0] - xi[3] * rgc[2],
                             xi[3] * rgc[1] - xi[4] * rgc[0]};
    /* - (arg x (-m g e_z)) = m g (arg_y, -arg_x, 0) */
    F1[3] += m * g * arg[1] + bv * xi[1];
    F1[4] -= m * g * arg[0] + bv * xi[0];
}

/* Near-field (pressure integration) mean force and moment of one heading;
 * xi NULL: the fixed body. zeta [nwl] is scratch. */
static void near_field(const state *s, size_t hb, double beta, const double complex *xi,
                       const bem_motion *mo, const double ref[3], double complex *phid,
                       double complex *dnd, double complex *zeta, double out[6])
{
    const drift_body *b = s->b;
    double om = s->w.omega, rho = s->rho, g = s->w.g;
    double complex u[6];
    for (int j = 0; xi && j < 6; j++)
        u[j] = I * om * xi[j];
    disturbance(s, hb, beta, xi ? u : NULL, phid, dnd);
    memset(out, 0, 6 * sizeof *out);
    for (size_t i = 0; i < b->n; i++) {
        const bem_panel *p = b->p + i;
        double complex gd[3], gi[3], gr[3];
        gradient(b, i, phid, dnd, gd);
        incident(&s->w, beta, p->c, gi);
        double v2 = 0;
        for (int c = 0; c < 3; c++) {
            gr[c] = gd[c] + gi[c];
            v2 += creal(gr[c]) * creal(gr[c]) + cimag(gr[c]) * cimag(gr[c]);
        }
        double term = 0.25 * rho * v2;
        if (xi) { /* motion of the panel times the first-order pressure gradient */
            double complex r[3] = {p->c[0] - ref[0], p->c[1] - ref[1], p->c[2] - ref[2]};
            double complex X[3];
            cross_c(xi + 3, r, X);
            double complex xg = 0;
            for (int c = 0; c < 3; c++)
                xg += (xi[c] + X[c]) * conj(gr[c]);
            term += 0.5 * rho * om * cimag(xg);
        }
        for (int m = 0; m < 6; m++)
            out[m] += term * p->area * p->gn[m];
    }
    for (size_t q = 0; q < b->nwl; q++) { /* the relative wave elevation */
        const wl_segment *w = b->wl + q;
        const bem_panel *p = b->p + w->panel;
        double complex gd[3], gi[3];
        gradient(b, w->panel, phid, dnd, gd);
        double complex phi = incident(&s->w, beta, w->x, gi) + phid[w->panel];
        for (int c = 0; c < 3; c++)
            phi += gd[c] * (w->x[c] - p->c[c]);
        zeta[q] = -I * om / g * phi - (xi ? waterline_rise(xi, w->x, ref) : 0);
    }
    waterline_term(b, zeta, ref, rho, g, out);
    if (xi && mo && mo->mass) {
        double complex F1[6];
        first_order_pressure(xi, mo->mass, mo->ext_stiffness, mo->ext_damping, om, g,
                             rho * g * b->volume, F1);
        motion_terms(b, xi, F1, rho, g, out);
    }
}

/* Kochin functions K(theta) = int (phi dpsi/dn - psi dphi/dn) dS of the six
 * radiation modes and the nb scattered waves, and dK/dtheta, at the angle
 * theta (psi = Z(z) e^{ik(x cos theta + y sin theta)}). */
static void kochin(const state *s, double th, double complex *K, double complex *dK)
{
    const drift_body *b = s->b;
    size_t ncol = 6 + s->nb, n = b->n;
    double ct = cos(th), st = sin(th), k = s->w.k;
    memset(K, 0, ncol * sizeof *K);
    memset(dK, 0, ncol * sizeof *dK);
    for (size_t i = 0; i < n; i++) {
        const bem_panel *p = b->p + i;
        double Z = s->Z[i], dZ = s->dZ[i];
        double ph = k * (p->c[0] * ct + p->c[1] * st), dph = k * (-p->c[0] * st + p->c[1] * ct);
        double complex e = cexp(I * ph) * p->area;
        double complex psi = Z * e, dpsi = I * dph * psi;
        double complex psin = e * (I * k * (ct * p->n[0] + st * p->n[1]) * Z + k * p->n[2] * dZ);
        double complex dpsin = I * dph * psin + e * I * k * (-st * p->n[0] + ct * p->n[1]) * Z;
        for (size_t c = 0; c < ncol; c++) {
            double complex phi = s->pot[c * n + i];
            double complex dn = c < 6 ? p->gn[c] : s->dnsc[(c - 6) * n + i];
            K[c] += phi * psin - psi * dn;
            dK[c] += phi * dpsin - dpsi * dn;
        }
    }
}

/* Far-field (momentum) surge and sway force and yaw moment about the
 * origin of all headings.  With the far-field elevation of the disturbance
 * A(theta) (kR)^{-1/2} e^{-ikR} and P = rho g Ic / (2 tanh kh):
 *   F = -P [2 sqrt(2 pi) (cos b, sin b) Re(A*(b) e^{i pi/4}) + int |A|^2 (cos t, sin t) dt],
 *   Mz = -(P/k) [2 sqrt(2 pi) Re(e^{i pi/4} A'(b)) - int Im(A' A*) dt]. */
static int far_field(const state *s, const double *heading, const double complex *xi_all,
                     size_t nw, size_t iw, double *out, hk_error *err)
{
    size_t ncol = 6 + s->nb, nt = bem_far_angles(s->w.k, s->b->plan_radius);
    double complex *K = malloc((nt + s->nb) * ncol * sizeof *K);
    double complex *dK = malloc((nt + s->nb) * ncol * sizeof *dK);
    if (!K || !dK) {
        free(K);
        free(dK);
        return hk_fail(err, HK_ENOMEM, "drift: out of memory for the Kochin functions");
    }
    long long nq = (long long)(nt + s->nb);
#ifdef _OPENMP
    int nthr = s->threads > 0 ? s->threads : omp_get_max_threads();
#pragma omp parallel for num_threads(nthr) schedule(static)
#endif
    for (long long qq = 0; qq < nq; qq++) {
        size_t q = (size_t)qq;
        kochin(s, q < nt ? 2.0 * M_PI * (double)q / (double)nt : heading[q - nt] * M_PI / 180.0,
               K + q * ncol, dK + q * ncol);
    }
    double Ic, t, om = s->w.omega, k = s->w.k;
    depth_factors(&s->w, &Ic, &t);
    double complex CA = -om / (4.0 * s->w.g * Ic) * sqrt(2.0 / M_PI) * cexp(I * M_PI / 4);
    double P = s->rho * s->w.g * Ic / (2.0 * t), sq = 2.0 * sqrt(2.0 * M_PI);
    for (size_t hb = 0; hb < s->nb; hb++) {
        const double complex *xi = xi_all ? xi_all + (hb * nw + iw) * 6 : NULL;
        double complex u[6] = {0, 0, 0, 0, 0, 0};
        for (int j = 0; xi && j < 6; j++)
            u[j] = I * om * xi[j];
        double sx = 0, sy = 0, sz = 0;
        double complex A = 0, dA = 0;
        for (size_t q = 0; q <= nt; q++) {
            size_t at = q < nt ? q : nt + hb;
            double complex a = K[at * ncol + 6 + hb], da = dK[at * ncol + 6 + hb];
            for (int j = 0; j < 6; j++) {
                a += u[j] * K[at * ncol + (size_t)j];
                da += u[j] * dK[at * ncol + (size_t)j];
            }
            a *= CA;
            da *= CA;
            if (q == nt) {
                A = a;
                dA = da;
                break;
            }
            double th = 2.0 * M_PI * (double)q / (double)nt, a2 = creal(a * conj(a));
            sx += a2 * cos(th);
            sy += a2 * sin(th);
            sz += cimag(da * conj(a));
        }
        double w8 = 2.0 * M_PI / (double)nt, b = heading[hb] * M_PI / 180.0;
        double cross = creal(conj(A) * cexp(I * M_PI / 4));
        double *o = out + (hb * nw + iw) * 6;
        memset(o, 0, 6 * sizeof *o);
        o[0] = -P * (sq * cos(b) * cross + w8 * sx);
        o[1] = -P * (sq * sin(b) * cross + w8 * sy);
        o[5] = -P / k * (sq * creal(cexp(I * M_PI / 4) * dA) - w8 * sz);
    }
    free(K);
    free(dK);
    return HK_OK;
}

/* ---- driver ------------------------------------------------------------------------------- */

int bem_drift_static(const hk_mesh *mesh, const bem_options *opt, const double complex xi[6],
                     const double complex F1[6], double out[6], hk_error *err)
{
    drift_body b;
    int rc = body_new(mesh, opt, 1, &b, err);
    if (rc)
        return rc;
    double complex *zeta = malloc(b.nwl * sizeof *zeta + 1);
    if (!zeta) {
        body_free(&b);
        return hk_fail(err, HK_ENOMEM, "drift: out of memory");
    }
    for (size_t q = 0; q < b.nwl; q++)
        zeta[q] = -waterline_rise(xi, b.wl[q].x, opt->reference);
    memset(out, 0, 6 * sizeof *out);
    waterline_term(&b, zeta, opt->reference, opt->rho, opt->g, out);
    motion_terms(&b, xi, F1, opt->rho, opt->g, out);
    free(zeta);
    body_free(&b);
    return HK_OK;
}

int bem_drift(const hk_mesh *mesh, const bem_options *opt, bem_results *res,
              const bem_motion *motion, hk_error *err)
{
    if (!res->potentials)
        return hk_fail(err, HK_EINVAL, "drift: the solution has no panel potentials (solve "
                       "with bem_options.drift = 1)");
    const double complex *rao = motion ? motion->rao : NULL;
    if (rao && !motion->mass)
        return hk_fail(err, HK_EINVAL, "drift: RAOs without the mass matrix");
    drift_body b;
    int rc = body_new(mesh, opt, rao != NULL, &b, err);
    if (rc)
        return rc;
    if (b.n != res->npanels * res->nsystems) {
        body_free(&b);
        return hk_fail(err, HK_EINVAL, "drift: the mesh (%zu panels) is not the one solved "
                       "(%zu)", b.n, res->npanels * res->nsystems);
    }
    size_t nw = res->nw, nb = res->nb, n = b.n, ncol = 6 + nb;
    free(res->drift_pressure);
    free(res->drift_momentum);
    res->drift_pressure = calloc(nb * nw * 6 + 1, sizeof(double));
    res->drift_momentum = calloc(nb * nw * 6 + 1, sizeof(double));
    double complex *phid = malloc(n * sizeof *phid), *dnd = malloc(n * sizeof *dnd);
    double complex *dnsc = malloc(nb * n * sizeof *dnsc + 1);
    double complex *zeta = malloc(b.nwl * sizeof *zeta + 1);
    double *Z = malloc(2 * n * sizeof *Z);
    if (!res->drift_pressure || !res->drift_momentum || !phid || !dnd || !dnsc || !Z || !zeta)
        rc = hk_fail(err, HK_ENOMEM, "drift: out of memory");
    for (size_t iw = 0; !rc && iw < nw; iw++) {
        state s = {.b = &b, .pot = res->potentials + iw * ncol * n, .dnsc = dnsc, .nb = nb,
                   .Z = Z, .dZ = Z ? Z + n : NULL, .rho = opt->rho, .threads = opt->threads};
        s.w.omega = res->omega[iw];
        s.w.g = opt->g;
        s.w.h = opt->depth;
#ifdef BEM_HAVE_FINITE
        s.w.k = isfinite(opt->depth) ? bem_wavenumber(s.w.omega, opt->g, opt->depth)
                                     : s.w.omega * s.w.omega / opt->g;
#else
        s.w.k = s.w.omega * s.w.omega / opt->g;
#endif
        for (size_t i = 0; i < n; i++)
            profile(&s.w, b.p[i].c[2], Z + i, Z + n + i);
        for (size_t hb = 0; hb < nb; hb++)
            for (size_t i = 0; i < n; i++) {
                double complex gi[3];
                incident(&s.w, res->heading[hb] * M_PI / 180.0, b.p[i].c, gi);
                dnsc[hb * n + i] = -(b.p[i].n[0] * gi[0] + b.p[i].n[1] * gi[1] +
                                     b.p[i].n[2] * gi[2]);
            }
        rc = far_field(&s, res->heading, rao, nw, iw, res->drift_momentum, err);
        for (size_t hb = 0; !rc && hb < nb; hb++) {
            double *o = res->drift_pressure + (hb * nw + iw) * 6;
            near_field(&s, hb, res->heading[hb] * M_PI / 180.0,
                       rao ? rao + (hb * nw + iw) * 6 : NULL, motion, opt->reference, phid, dnd,
                       zeta, o);
            /* the far-field yaw moment is about the origin: move it */
            double *f = res->drift_momentum + (hb * nw + iw) * 6;
            f[5] -= opt->reference[0] * f[1] - opt->reference[1] * f[0];
        }
    }
    for (size_t q = 0; !rc && q < 2 * nb * nw * 6; q++) {
        double v = q < nb * nw * 6 ? res->drift_pressure[q] : res->drift_momentum[q - nb * nw * 6];
        if (!isfinite(v))
            rc = hk_fail(err, HK_EINVAL, "drift: a mean drift force is not finite");
    }
    res->drift_free = rao != NULL;
    res->nwaterline = b.nwl;
    free(phid);
    free(dnd);
    free(dnsc);
    free(zeta);
    free(Z);
    body_free(&b);
    if (rc) {
        free(res->drift_pressure);
        free(res->drift_momentum);
        res->drift_pressure = res->drift_momentum = NULL;
    }
    return rc;
}

/* ---- records ------------------------------------------------------------------------------ */

static int put_drift(hdb_set *set, const char *name, const bem_results *res,
                     const double *data, const char *method, const char *desc, hk_error *err)
{
    uint64_t dims[3] = {res->nb, res->nw, 6};
    hdb_record *rec;
    int rc = hdb_record_new(&rec, name, HDB_F64, 3, dims, err);
    if (rc)
        return rc;
    memcpy(rec->data, data, res->nb * res->nw * 6 * sizeof(double));
    rc = hdb_record_describe(rec, "N/m^2, N*m/m^2", desc, err);
    if (!rc)
        rc = hdb_record_set_attr(rec, "source", "bem", err);
    if (!rc)
        rc = hdb_record_set_attr(rec, "method", method, err);
    if (!rc)
        rc = hdb_record_set_attr(rec, "motions", res->drift_free ? "free" : "fixed", err);
    if (!rc && strcmp(method, "momentum") == 0)
        rc = hdb_record_set_attr(rec, "modes", "1 2 6", err);
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    return hdb_set_put(set, rec, err);
}

int bem_put_drift_records(hdb_set *set, const bem_results *res, hk_error *err)
{
    if (!res->drift_pressure || !res->nw || !res->nb)
        return HK_OK;
    const char *dp = "mean drift force per unit amplitude squared by pressure integration "
                     "(near field, all modes); panel method (bem)";
    int rc = put_drift(set, "hydro/drift_pressure", res, res->drift_pressure, "pressure", dp,
                       err);
    if (!rc)
        rc = put_drift(set, "hydro/drift_momentum", res, res->drift_momentum, "momentum",
                       "mean drift force per unit amplitude squared by momentum conservation "
                       "(far field: surge, sway and yaw only, others 0); panel method (bem)",
                       err);
    if (!rc) /* the preferred method, as wamit2db names it */
        rc = put_drift(set, "hydro/drift", res, res->drift_pressure, "pressure", dp, err);
    return rc;
}
