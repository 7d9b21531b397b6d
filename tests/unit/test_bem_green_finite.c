/* test_bem_green_finite.c -- the finite-depth Green function of lib/bem
 * (green.h) against evaluations written here independently of it: the
 * integral form by adaptive Gauss-Kronrod quadrature with the pole removed
 * by subtraction, John's eigenfunction series with its own roots and K0,
 * the deep-water function by the same quadrature; plus the boundary
 * conditions, reciprocity, the gradient against central differences and
 * the far field.
 *
 * `test_bem_green_finite --eval` reads lines "nu h x y z xi eta zeta" and
 * prints "Re Im dRe/dx dRe/dy dRe/dz dIm/dx dIm/dy dIm/dz" of Gw per line
 * (for tests/python/bem_green_check.py). */
#define _DEFAULT_SOURCE /* j0, j1, y0, y1 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "green.h"

#define PI 3.14159265358979323846
#define H 22.68

/* ---- independent evaluations ----------------------------------------------- */

typedef double (*real_fn)(double k, const void *p);

/* 15-point Kronrod rule with its 7-point Gauss rule, by recursive bisection. */
static const double xk[8] = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073,
                             0.741531185599394440, 0.586087235467691130, 0.405845151377397167,
                             0.207784955007898468, 0.000000000000000000};
static const double wk[8] = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184,
                             0.140653259715525919, 0.169004726639267903, 0.190350578064785410,
                             0.204432940075298892, 0.209482141084727828};
static const double wg[4] = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945,
                             0.417959183673469388};

static double gk15(real_fn f, const void *p, double a, double b, double *errest)
{
    double c = 0.5 * (a + b), hw = 0.5 * (b - a);
    double fc = f(c, p);
    double sk = wk[7] * fc, sg = wg[3] * fc;
    for (int i = 0; i < 7; i++) {
        double v = f(c - hw * xk[i], p) + f(c + hw * xk[i], p);
        sk += wk[i] * v;
        if (i & 1)
            sg += wg[i / 2] * v;
    }
    *errest = fabs((sk - sg) * hw);
    return sk * hw;
}

/* tol is absolute; the estimate |K15 - G7| is pessimistic for smooth
 * integrands, so stopping at the rounding level ends the bisection */
static double adapt(real_fn f, const void *p, double a, double b, double tol, int depth)
{
    double e;
    double v = gk15(f, p, a, b, &e);
    if (e <= tol || e <= 1e-14 * fabs(v) || depth > 16)
        return v;
    double m = 0.5 * (a + b);
    return adapt(f, p, a, m, 0.5 * tol, depth + 1) + adapt(f, p, m, b, 0.5 * tol, depth + 1);
}

/* integral over [a, b] on panels of at most `width`, each adaptive */
static double integrate(real_fn f, const void *p, double a, double b, double width, double tol)
{
    int n = (int)ceil((b - a) / width);
    double s = 0;
    for (int i = 0; i < n; i++)
        s += adapt(f, p, a + (b - a) * i / n, a + (b - a) * (i + 1) / n, tol, 0);
    return s;
}

static double root_tanh(double a) /* x tanh x = a by bisection */
{
    double lo = 0, hi = a + 2.0;
    for (int i = 0; i < 200; i++) {
        double m = 0.5 * (lo + hi);
        if (m * tanh(m) > a)
            hi = m;
        else
            lo = m;
    }
    return 0.5 * (lo + hi);
}

static double root_tan(double a, int m) /* m-th x of x tan x = -a by bisection */
{
    double lo = (m - 0.5) * PI + 1e-14, hi = m * PI;
    for (int i = 0; i < 200; i++) {
        double x = 0.5 * (lo + hi);
        if (x * tan(x) + a < 0) /* x tan x + a increases across the interval */
            lo = x;
        else
            hi = x;
    }
    return 0.5 * (lo + hi);
}

typedef struct problem {
    double nu, h, k0, R, z, zeta, beta;
    int subtract;   /* remove the free-surface image terms analytically */
} problem;

/* A(k) = 2 (k + nu) e^{-kh} cosh k(z+h) cosh k(zeta+h) / D(k),
 * D = k sinh kh - nu cosh kh: by cosh and sinh directly while they stay
 * finite, by the decaying exponentials beyond. */
static double fd_integrand(double k, const problem *p)
{
    double h = p->h, nu = p->nu, z = p->z, zeta = p->zeta;
    if (k * h < 300.0) {
        double D = k * sinh(k * h) - nu * cosh(k * h);
        return 2.0 * (k + nu) * exp(-k * h) * cosh(k * (z + h)) * cosh(k * (zeta + h)) / D;
    }
    return (k + nu) / (k - nu) *
           (exp(k * (z + zeta)) + exp(-k * (z + zeta + 4 * h)) + exp(k * (z - zeta - 2 * h)) +
            exp(-k * (z - zeta + 2 * h)));
}

static double fd_residue(const problem *p) /* residue of A at k0 */
{
    double h = p->h, k0 = p->k0;
    double N0 = 0.5 * h + sinh(2.0 * k0 * h) / (4.0 * k0);
    return cosh(k0 * (p->z + h)) * cosh(k0 * (p->zeta + h)) / N0;
}

/* e^{-kd} [1 + 2 sum_{n=1}^{3} (nu q)^n], q = (1 - e^{-k beta}) / k: the
 * part of A that decays slowly when both points are close to the free
 * surface, integrated in closed form below */
static double surface_terms(double k, const problem *p)
{
    double d = -(p->z + p->zeta), q = -expm1(-k * p->beta) / k * p->nu;
    return exp(-k * d) * (1.0 + 2.0 * q * (1.0 + q * (1.0 + q)));
}

static double surface_terms_closed(const problem *p)
{
    double d = -(p->z + p->zeta), b = p->beta, R = p->R, nu = p->nu;
    double l[4], r[4], a[4];
    for (int j = 0; j < 4; j++) {
        a[j] = d + j * b;
        r[j] = sqrt(R * R + a[j] * a[j]);
        l[j] = log(a[j] + r[j]);
    }
    double s1 = l[1] - l[0], s2 = 0, s3 = 0;
    const double c2[3] = {1, -2, 1}, c3[4] = {1, -3, 3, -1};
    for (int j = 0; j < 3; j++)
        s2 += c2[j] * (a[j] * l[j] - r[j]);
    for (int j = 0; j < 4; j++)
        s3 += c3[j] * ((0.5 * a[j] * a[j] - 0.25 * R * R) * l[j] - 0.75 * a[j] * r[j]);
    return 1.0 / r[0] + 2.0 * nu * s1 + 2.0 * nu * nu * s2 - 2.0 * nu * nu * nu * s3;
}

static double f_pv(double k, const void *vp)
{
    const problem *p = vp;
    double v = fd_integrand(k, p);
    if (p->subtract)
        v -= surface_terms(k, p);
    return v * j0(k * p->R) - fd_residue(p) * j0(p->k0 * p->R) / (k - p->k0);
}

static double f_plain(double k, const void *vp)
{
    const problem *p = vp;
    double v = fd_integrand(k, p);
    if (p->subtract)
        v -= surface_terms(k, p);
    return v * j0(k * p->R);
}

/* Gw by the integral form: the pole term Res J0(k0 R)/(k - k0) subtracted on
 * [0, 2 k0] (its principal value there is 0) */
static double complex gw_integral(double nu, double h, double R, double z, double zeta)
{
    problem p = {nu, h, root_tanh(nu * h) / h, R, z, zeta, 0.37 * h, 0};
    double d = -(z + zeta);
    p.subtract = d < 0.3 * h;
    double kmax = p.subtract ? 4000.0 / h : 40.0 / fmin(d, 2.0 * h - fabs(z - zeta)) + 20.0 / h;
    double tol = 1e-12 / h;
    double a = integrate(f_pv, &p, 0.0, p.k0, 0.25 / h, tol) +
               integrate(f_pv, &p, p.k0, 2.0 * p.k0, 0.25 / h, tol);
    double b = integrate(f_plain, &p, 2.0 * p.k0, kmax, 0.5 / h, tol);
    double re = a + b + (p.subtract ? surface_terms_closed(&p) : 0.0);
    return CMPLX(re, -PI * fd_residue(&p) * j0(p.k0 * R));
}

static double f_k0(double t, const void *vx)
{
    return exp(-*(const double *)vx * cosh(t));
}

static double bessel_k0(double x)
{
    return adapt(f_k0, &x, 0.0, acosh(1.0 + 50.0 / x) + 0.1, 1e-17, 0);
}

/* the full G by John's series */
static double complex g_john(double nu, double h, double R, double z, double zeta)
{
    double k0 = root_tanh(nu * h) / h;
    double N0 = 0.5 * h + sinh(2.0 * k0 * h) / (4.0 * k0);
    double cc = cosh(k0 * (z + h)) * cosh(k0 * (zeta + h)) / N0;
    double complex g = -I * PI * cc * (j0(k0 * R) - I * y0(k0 * R));
    for (int m = 1; m < 400; m++) {
        double km = root_tan(nu * h, m) / h;
        if (km * R > 60)
            break;
        double cm = 4.0 / (h + sin(2.0 * km * h) / (2.0 * km));
        g += cm * bessel_k0(km * R) * cos(km * (z + h)) * cos(km * (zeta + h));
    }
    return g;
}

static double rankine(double h, double R, double z, double zeta)
{
    return 1.0 / sqrt(R * R + (z - zeta) * (z - zeta)) +
           1.0 / sqrt(R * R + (z + zeta + 2 * h) * (z + zeta + 2 * h));
}

typedef struct deep_problem {
    double nu, R, Z;
} deep_problem;

static double f_deep_pv(double k, const void *vp)
{
    const deep_problem *p = vp;
    return 2.0 * p->nu * (exp(k * p->Z) * j0(k * p->R) - exp(p->nu * p->Z) * j0(p->nu * p->R)) /
           (k - p->nu);
}

static double f_deep(double k, const void *vp)
{
    const deep_problem *p = vp;
    return 2.0 * p->nu * exp(k * p->Z) * j0(k * p->R) / (k - p->nu);
}

/* deep-water G - 1/r */
static double complex gw_deep(double nu, double R, double z, double zeta)
{
    deep_problem p = {nu, R, z + zeta};
    double kmax = 40.0 / -(z + zeta) + 2.0 * nu;
    double re = integrate(f_deep_pv, &p, 0, 2 * nu, 0.25 * nu, 1e-13) +
                integrate(f_deep, &p, 2 * nu, kmax, 0.5 * nu, 1e-13);
    re += 1.0 / sqrt(R * R + (z + zeta) * (z + zeta));
    return CMPLX(re, -2.0 * PI * nu * exp(nu * (z + zeta)) * j0(nu * R));
}

/* ---- helpers ------------------------------------------------------------------- */

static bem_green_fd *context(double nuh)
{
    bem_green_fd *c = NULL;
    hk_error err;
    int rc = bem_green_fd_new(nuh / H, H, &c, &err);
    CHECK(rc == HK_OK && c);
    if (rc)
        fprintf(stderr, "%s\n", err.msg);
    return c;
}

static double complex lib_gw(const bem_green_fd *c, double R, double z, double zeta, double complex g[3])
{
    double x[3] = {0.6 * R, 0.8 * R, z}, xi[3] = {0, 0, zeta};
    double complex v, tmp[3];
    bem_green_finite(c, x, xi, &v, g ? g : tmp);
    return v;
}

static double rel_err(double complex a, double complex b, double scale)
{
    return cabs(a - b) / fmax(cabs(b), scale);
}

/* ---- checks ---------------------------------------------------------------------- */

static const double nuh_list[] = {1e-4, 0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 14.5};
enum { NNUH = sizeof nuh_list / sizeof nuh_list[0] };

static void check_john_vs_integral(void)
{
    double worst = 0;
    for (int n = 0; n < NNUH; n++) {
        double nu = nuh_list[n] / H;
        const double R[] = {0.6 * H, H, 1.5 * H};
        const double zz[][2] = {{-0.1 * H, -0.3 * H}, {-0.8 * H, -0.95 * H}, {-0.5 * H, -0.05 * H}};
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double complex a = g_john(nu, H, R[i], zz[j][0], zz[j][1]);
                double complex b = gw_integral(nu, H, R[i], zz[j][0], zz[j][1]) +
                                   rankine(H, R[i], zz[j][0], zz[j][1]);
                worst = fmax(worst, rel_err(a, b, 1.0 / H));
            }
    }
    printf("John's series against the integral form (R/h 0.6..1.5): max rel. error %.2e\n", worst);
    CHECK(worst < 1e-7);
}

static bem_green_fd *ctx_of[NNUH]; /* one context per nu h, shared by the checks */

/* the independent Gw: integral form below R = h, John's series above */
static double complex gw_reference(double nu, double R, double z, double zeta)
{
    if (R < H)
        return gw_integral(nu, H, R, z, zeta);
    return g_john(nu, H, R, z, zeta) - rankine(H, R, z, zeta);
}

/* the library against the independent evaluations, by region and nu h */
static void check_accuracy(void)
{
    printf("library against the independent evaluation, max relative error\n"
           "   nu h      near (R<h)  corner      far (R>=h)\n");
    double all_near = 0, all_corner = 0, all_far = 0;
    for (int n = 0; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        if (!c)
            continue;
        double nu = nuh_list[n] / H;
        double en = 0, ec = 0, ef = 0;
        const double Rn[] = {0.0, 0.013 * H, 0.11 * H, 0.37 * H, 0.74 * H, 0.97 * H};
        const double zn[][2] = {{-0.03 * H, -0.17 * H}, {-0.6 * H, -0.83 * H}, {-0.99 * H, -0.92 * H},
                                {-0.4 * H, -0.4 * H}, {-0.95 * H, -0.05 * H}, {-0.35 * H, -1.0 * H}};
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                double complex ref = gw_integral(nu, H, Rn[i], zn[j][0], zn[j][1]);
                en = fmax(en, rel_err(lib_gw(c, Rn[i], zn[j][0], zn[j][1], NULL), ref, 1.0 / H));
            }
        /* both points at or close to the free surface */
        const double Rc[] = {0.0021 * H, 0.03 * H, 0.2 * H, 0.6 * H};
        const double zc[][2] = {{0.0, 0.0}, {0.0, -0.004 * H}, {-0.01 * H, -0.02 * H}};
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 3; j++) {
                double complex ref = gw_integral(nu, H, Rc[i], zc[j][0], zc[j][1]);
                ec = fmax(ec, rel_err(lib_gw(c, Rc[i], zc[j][0], zc[j][1], NULL), ref, 1.0 / H));
            }
        const double Rf[] = {1.0 * H, 1.3 * H, 2.2 * H, 4.7 * H, 9.1 * H, 15.0 * H};
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                double complex ref = gw_reference(nu, Rf[i], zn[j][0], zn[j][1]);
                ef = fmax(ef, rel_err(lib_gw(c, Rf[i], zn[j][0], zn[j][1], NULL), ref, 1.0 / H));
            }
        printf("  %8.1e   %.2e    %.2e    %.2e\n", nuh_list[n], en, ec, ef);
        all_near = fmax(all_near, en);
        all_corner = fmax(all_corner, ec);
        all_far = fmax(all_far, ef);
    }
    CHECK(all_near < 1e-6);
    CHECK(all_corner < 2e-6);
    CHECK(all_far < 1e-6);
}

/* the full G = Gw + 1/r + 1/r_b */
static double complex full_g(const bem_green_fd *c, const double x[3], const double xi[3])
{
    double complex v, g[3];
    bem_green_finite(c, x, xi, &v, g);
    double dx = x[0] - xi[0], dy = x[1] - xi[1];
    double zb = -2.0 * H - xi[2];
    return v + 1.0 / sqrt(dx * dx + dy * dy + (x[2] - xi[2]) * (x[2] - xi[2])) +
           1.0 / sqrt(dx * dx + dy * dy + (x[2] - zb) * (x[2] - zb));
}

/* one-sided fourth-order derivative in z at x (dir = -1: points below) */
static double complex dz_one_sided(const bem_green_fd *c, const double x[3], const double xi[3], double dir,
                                   double e)
{
    static const double w[5] = {-25.0 / 12, 4.0, -3.0, 4.0 / 3, -0.25};
    double complex s = 0;
    for (int i = 0; i < 5; i++) {
        double y[3] = {x[0], x[1], x[2] + dir * i * e};
        s += w[i] * full_g(c, y, xi);
    }
    return dir * s / e;
}

/* dG/dz - nu G = 0 on z = 0 and dG/dz = 0 on z = -h, by differences of the
 * full G (limited by the tables' interpolation, whose error differences
 * amplify) and by the gradient returned */
static void check_boundary_conditions(void)
{
    double fd_s = 0, fd_b = 0, an_s = 0, an_b = 0;
    for (int n = 0; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        if (!c)
            continue;
        double nu = nuh_list[n] / H;
        const double pts[][3] = {{0.3 * H, 0.1 * H, -0.4 * H}, {1.7 * H, -0.4 * H, -0.8 * H},
                                 {0.05 * H, 0.0, -0.93 * H}, {3.0 * H, 1.0 * H, -0.2 * H}};
        for (int i = 0; i < 4; i++) {
            double zeta = pts[i][2], R2 = pts[i][0] * pts[i][0] + pts[i][1] * pts[i][1];
            double xi[3] = {0, 0, zeta};
            double xs[3] = {pts[i][0], pts[i][1], 0.0}, xb[3] = {pts[i][0], pts[i][1], -H};
            /* steps small against the wavelength and the distance to the source */
            double dist_s = sqrt(R2 + zeta * zeta), dist_b = sqrt(R2 + (H + zeta) * (H + zeta));
            double e = fmin(2e-3 * H / fmax(1.0, nuh_list[n]), 0.01 * dist_s);
            double complex g = full_g(c, xs, xi);
            double scale = fmax(nu, 1.0 / H) * cabs(g) + 1.0 / (H * H);
            fd_s = fmax(fd_s, cabs(dz_one_sided(c, xs, xi, -1.0, e) - nu * g) / scale);
            fd_b = fmax(fd_b, cabs(dz_one_sided(c, xb, xi, 1.0, fmin(2e-3 * H, 0.01 * dist_b))) / scale);
            double complex v, gr[3];
            bem_green_finite(c, xs, xi, &v, gr);
            double complex dz = gr[2] + zeta / pow(R2 + zeta * zeta, 1.5) -
                                (2.0 * H + zeta) / pow(R2 + (2.0 * H + zeta) * (2.0 * H + zeta), 1.5);
            an_s = fmax(an_s, cabs(dz - nu * g) / scale);
            bem_green_finite(c, xb, xi, &v, gr); /* the Rankine pair has dz = 0 there */
            an_b = fmax(an_b, cabs(gr[2]) / scale);
        }
    }
    printf("free-surface condition residual: differences %.2e, gradient %.2e; sea bed: %.2e, %.2e\n", fd_s,
           an_s, fd_b, an_b);
    CHECK(fd_s < 1e-6);
    CHECK(fd_b < 1e-5);
    CHECK(an_s < 1e-7);
    CHECK(an_b < 1e-7);
}

/* d/dR and d/dz of the independent Gw by five-point central differences */
static void reference_gradient(double nu, double R, double z, double zeta, double e, double complex *dr,
                               double complex *dz)
{
    static const double w[4] = {1.0 / 12, -2.0 / 3, 2.0 / 3, -1.0 / 12};
    static const double o[4] = {-2, -1, 1, 2};
    *dr = *dz = 0;
    for (int i = 0; i < 4; i++) {
        *dr += w[i] * gw_reference(nu, R + o[i] * e, z, zeta) / e;
        *dz += w[i] * gw_reference(nu, R, z + o[i] * e, zeta) / e;
    }
}

/* the gradient against central differences of the independent Gw, and of
 * the library's own values (looser: interpolation error over the step);
 * reciprocity G(x; xi) = G(xi; x) */
static void check_gradient_and_symmetry(void)
{
    double worst_ref = 0, worst_own = 0, worst_r = 0;
    for (int n = 0; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        if (!c)
            continue;
        double nu = nuh_list[n] / H;
        const double pts[][3] = {{0.2 * H, -0.5 * H, -0.7 * H}, {0.8 * H, -0.1 * H, -0.6 * H},
                                 {1.3 * H, -0.3 * H, -0.95 * H}, {6.0 * H, -0.5 * H, -0.2 * H}};
        for (int i = 0; i < 4; i++) {
            double R = pts[i][0], z = pts[i][1], zeta = pts[i][2];
            double complex g[3], dr, dz;
            lib_gw(c, R, z, zeta, g);
            reference_gradient(nu, R, z, zeta, 2e-3 * H / fmax(1.0, nuh_list[n]), &dr, &dz);
            double scale = cabs(dr) + cabs(dz) + 0.1 / (H * H);
            worst_ref = fmax(worst_ref, (cabs(g[0] - 0.6 * dr) + cabs(g[1] - 0.8 * dr) + cabs(g[2] - dz)) / scale);
        }
        const double p2[][6] = {{3.1, -2.2, -1.0, 0.4, 0.9, -4.0},  {10.0, 4.0, -20.0, -3.0, 1.0, -21.5},
                                {25.0, 3.0, -8.0, 0.0, 0.0, -18.9}, {80.0, -40.0, -0.5, 1.0, 2.0, -0.7},
                                {0.2, 0.1, -0.3, 0.0, 0.0, -0.2},   {5.0, 6.0, -12.0, 0.0, -1.0, -12.0},
                                {22.0, 1.0, -3.0, 0.5, 0.2, -19.0}, {300.0, 100.0, -10.0, 0.0, 0.0, -2.0}};
        for (int i = 0; i < 8; i++) {
            const double *x = p2[i], *xi = p2[i] + 3;
            double complex v, g[3], w, gw[3];
            bem_green_finite(c, x, xi, &v, g);
            bem_green_finite(c, xi, x, &w, gw);
            worst_r = fmax(worst_r, rel_err(w, v, 1.0 / H));
            double scale = cabs(v) / H + cabs(g[0]) + cabs(g[1]) + cabs(g[2]);
            double dist = sqrt((x[0] - xi[0]) * (x[0] - xi[0]) + (x[1] - xi[1]) * (x[1] - xi[1]) +
                               (x[2] - xi[2]) * (x[2] - xi[2]));
            double dist1 = sqrt(dist * dist - (x[2] - xi[2]) * (x[2] - xi[2]) + (x[2] + xi[2]) * (x[2] + xi[2]));
            double e = fmin(1e-3 * H / fmax(1.0, nuh_list[n]), 0.01 * fmin(dist, dist1));
            for (int a = 0; a < 3; a++) {
                double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
                xp[a] += e;
                xm[a] -= e;
                double complex vp, vm, t[3];
                bem_green_finite(c, xp, xi, &vp, t);
                bem_green_finite(c, xm, xi, &vm, t);
                worst_own = fmax(worst_own, cabs((vp - vm) / (2 * e) - g[a]) / scale);
            }
        }
    }
    printf("gradient against differences of the independent evaluation %.2e, of its own values %.2e; "
           "reciprocity %.2e\n", worst_ref, worst_own, worst_r);
    CHECK(worst_ref < 1e-6);
    CHECK(worst_own < 1e-4);
    CHECK(worst_r < 1e-12);
}

static void check_far_field(void)
{
    double worst = 0;
    for (int n = 0; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        if (!c)
            continue;
        double nu = nuh_list[n] / H, k0 = root_tanh(nu * H) / H;
        for (int i = 0; i < 4; i++) {
            double R = (20.0 + 7.3 * i) * H, z = -0.2 * H * (i + 1), zeta = -0.9 * H + 0.1 * i * H;
            double N0 = 0.5 * H + sinh(2.0 * k0 * H) / (4.0 * k0);
            double cc = cosh(k0 * (z + H)) * cosh(k0 * (zeta + H)) / N0;
            double complex prop = -I * PI * cc * (j0(k0 * R) - I * y0(k0 * R)) - rankine(H, R, z, zeta);
            worst = fmax(worst, rel_err(lib_gw(c, R, z, zeta, NULL), prop, 1e-3 / H));
        }
    }
    printf("far field (R/h >= 20) against the propagating mode alone: %.2e\n", worst);
    CHECK(worst < 1e-9);
}

/* nu h = 15, points in the upper few metres: the finite-depth G against the
 * independent finite-depth integral, and against the deep-water G, from
 * which it differs by O((nu h)^-2) (the integrands differ by
 * (k/nu)(1 - e^{-2kh}) for k of order 1/h) */
static void check_deep_limit(void)
{
    double nuh = 15.0, nu = nuh / H;
    bem_green_fd *c = context(nuh);
    if (!c)
        return;
    double worst_deep = 0, worst_fd = 0;
    const double pts[][3] = {{0.5, -0.5, -1.0}, {3.0, -2.0, -0.3}, {8.0, -4.0, -5.0}, {15.0, -1.0, -2.0}};
    for (int i = 0; i < 4; i++) {
        double R = pts[i][0], z = pts[i][1], zeta = pts[i][2];
        double complex lib = lib_gw(c, R, z, zeta, NULL);
        worst_fd = fmax(worst_fd, rel_err(lib, gw_integral(nu, H, R, z, zeta), 1.0 / H));
        /* deep Gw = G - 1/r; finite Gw = G - 1/r - 1/r_b */
        double complex fd = lib + 1.0 / sqrt(R * R + (z + zeta + 2 * H) * (z + zeta + 2 * H));
        worst_deep = fmax(worst_deep, rel_err(fd, gw_deep(nu, R, z, zeta), 0));
    }
    printf("nu h = 15, points near the surface: against the finite-depth integral %.2e, against deep "
           "water %.2e (1/(nu h)^2 = %.2e)\n", worst_fd, worst_deep, 1.0 / (nuh * nuh));
    CHECK(worst_fd < 1e-6);
    CHECK(worst_deep < 2.0 / (nuh * nuh));
    CHECK(worst_deep > 1e-5); /* the sea bed is still felt */
    bem_green_fd_free(c);
}

static void check_wavenumber_and_errors(void)
{
    const double om[] = {0.005, 0.1, 0.5, 1.0, 2.5};
    for (int i = 0; i < 5; i++) {
        double k = bem_wavenumber(om[i], 9.81, H);
        CHECK_NEAR(k * tanh(k * H), om[i] * om[i] / 9.81, 1e-13);
        CHECK(k > 0);
    }
    CHECK_NEAR(bem_wavenumber(1.5, 9.81, H), 0.22937, 2e-4); /* share/doc notes' table */
    CHECK_NEAR(bem_wavenumber(1.0, 9.81, INFINITY), 1.0 / 9.81, 1e-15);
    CHECK(bem_wavenumber(0.0, 9.81, H) == 0.0);
    CHECK(isnan(bem_wavenumber(-1.0, 9.81, H)));
    CHECK(isnan(bem_wavenumber(1.0, 0.0, H)));
    CHECK(isnan(bem_wavenumber(1.0, 9.81, -3.0)));
    CHECK(isnan(bem_wavenumber(NAN, 9.81, H)));

    bem_green_fd *c = NULL;
    hk_error err;
    CHECK(bem_green_fd_new(-1.0, H, &c, &err) == HK_EINVAL && !c && strstr(err.msg, "nu"));
    CHECK(bem_green_fd_new(0.1, 0.0, &c, &err) == HK_EINVAL && !c && strstr(err.msg, "depth"));
    CHECK(bem_green_fd_new(0.1, INFINITY, &c, &err) == HK_EINVAL && !c);
    CHECK(bem_green_fd_new(NAN, H, &c, &err) == HK_EINVAL && !c);
    CHECK(bem_green_fd_new(1e3, H, &c, &err) == HK_EINVAL && !c && strstr(err.msg, "deep"));
    CHECK(bem_green_fd_new(0.1, H, NULL, &err) == HK_EINVAL);
    bem_green_fd_free(NULL);

    c = context(1.0);
    if (c) { /* a point above the free surface: NaN, not a number */
        double x[3] = {1, 2, 0.5}, xi[3] = {0, 0, -1};
        double complex v, g[3];
        bem_green_finite(c, x, xi, &v, g);
        CHECK(isnan(creal(v)) && isnan(cimag(g[2])));
        double on[3] = {1, 2, 0}, same[3] = {1, 2, 0}; /* the free-surface image point */
        bem_green_finite(c, on, same, &v, g);
        CHECK(isinf(creal(v)) && creal(v) > 0 && isfinite(cimag(v)) && isnan(creal(g[0])));
        x[2] = 1e-12; /* round-off above z = 0 is accepted */
        bem_green_finite(c, x, xi, &v, g);
        CHECK(isfinite(creal(v)) && isfinite(cimag(v)));
        bem_green_fd_free(c);
    }
}

/* bem_green_finite_pair: its x-gradient is bem_green_finite's, its
 * xi-gradient that of the swapped call (Gw is symmetric), near (R < h, the
 * table) and far (John's series), for points above, below and level. */
static void check_pair(void)
{
    double worst = 0;
    for (int n = 0; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        if (!c)
            continue;
        const double R[] = {0.05 * H, 0.4 * H, 0.99 * H, 1.01 * H, 3 * H, 20 * H};
        const double zz[][2] = {{-0.1 * H, -0.3 * H}, {-0.9 * H, -0.2 * H}, {-0.5 * H, -0.5 * H},
                                {0.0, -0.7 * H}};
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 4; j++) {
                double x[3] = {0.6 * R[i] + 1, 0.8 * R[i] - 2, zz[j][0]}, xi[3] = {1, -2, zz[j][1]};
                double complex v, gx[3], gxi[3], v1, g1[3], v2, g2[3];
                bem_green_finite_pair(c, x, xi, &v, gx, gxi);
                bem_green_finite(c, x, xi, &v1, g1);
                bem_green_finite(c, xi, x, &v2, g2);
                double scale = cabs(v1) + 1.0 / H;
                worst = fmax(worst, cabs(v - v1) / scale);
                for (int k = 0; k < 3; k++) {
                    double gs = cabs(g1[0]) + cabs(g1[1]) + cabs(g1[2]) + cabs(g2[0]) +
                                cabs(g2[1]) + cabs(g2[2]) + 1.0 / (H * H);
                    worst = fmax(worst, cabs(gx[k] - g1[k]) / gs);
                    worst = fmax(worst, cabs(gxi[k] - g2[k]) / gs);
                }
            }
    }
    printf("pair evaluation against the single and the swapped call: max rel. difference %.2e\n",
           worst);
    CHECK(worst < 1e-9);
    /* G itself = Gw + 1/r + 1/r_b, gradients included, near and far */
    double wworst = 0;
    for (int n = 0; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        for (int i = 0; c && i < 6; i++) {
            const double R = (0.3 + 1.7 * i) * H;
            double x[3] = {R, 0.5, -0.2 * H}, xi[3] = {0, 0.5, -0.7 * H};
            double complex v, gx[3], gxi[3], w, wx[3], wxi[3];
            bem_green_finite_pair(c, x, xi, &v, gx, gxi);
            bem_green_finite_whole_pair(c, x, xi, &w, wx, wxi);
            double s2 = x[2] - xi[2], s1 = x[2] + xi[2] + 2 * H;
            double r = sqrt(R * R + s2 * s2), rb = sqrt(R * R + s1 * s1);
            double scale = cabs(w) + 1.0 / r;
            wworst = fmax(wworst, cabs(w - (v + 1 / r + 1 / rb)) / scale);
            double dr[3] = {R / (r * r * r), 0, s2 / (r * r * r)}, db[3] = {R / (rb * rb * rb), 0, s1 / (rb * rb * rb)};
            for (int k = 0; k < 3; k++) {
                double gs = cabs(wx[0]) + cabs(wx[2]) + 1 / (r * r);
                wworst = fmax(wworst, cabs(wx[k] - (gx[k] - dr[k] - db[k])) / gs);
                double sx = k == 0 ? -1 : 1; /* d/dxi of 1/r: the horizontal part mirrored, s2 flips */
                double dxr = k == 2 ? -dr[2] : sx * dr[k], dxb = sx * db[k];
                wworst = fmax(wworst, cabs(wxi[k] - (gxi[k] - dxr - dxb)) / gs);
            }
        }
    }
    printf("whole G against Gw + 1/r + 1/r_b: max rel. difference %.2e\n", wworst);
    CHECK(wworst < 1e-12);
    /* the _at forms with the points' depth factors: the same bits, near,
     * among the evanescent modes and beyond them; a point a hair above the
     * surface or below the bed is clamped as the plain forms clamp it */
    int same = 1;
    for (int n = 0; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        for (int i = 0; c && i < 7; i++) {
            const double R = (0.2 + 2.3 * i) * H;
            double x[3] = {R, 0.5, i == 6 ? 1e-12 * H : -0.2 * H};
            double xi[3] = {0, 0.5, i == 5 ? -H - 1e-12 * H : -0.7 * H};
            bem_fd_point px, pxi;
            bem_green_fd_point(c, x[2], &px);
            bem_green_fd_point(c, xi[2], &pxi);
            double complex v[2], gx[2][3], gxi[2][3];
            for (int whole = 0; whole < 2; whole++) {
                if (whole) {
                    bem_green_finite_whole_pair(c, x, xi, &v[0], gx[0], gxi[0]);
                    bem_green_finite_whole_pair_at(c, x, &px, xi, &pxi, &v[1], gx[1], gxi[1]);
                } else {
                    bem_green_finite_pair(c, x, xi, &v[0], gx[0], gxi[0]);
                    bem_green_finite_pair_at(c, x, &px, xi, &pxi, &v[1], gx[1], gxi[1]);
                }
                same &= memcmp(&v[0], &v[1], sizeof v[0]) == 0 &&
                        memcmp(gx[0], gx[1], sizeof gx[0]) == 0 &&
                        memcmp(gxi[0], gxi[1], sizeof gxi[0]) == 0 && isfinite(creal(v[0]));
            }
        }
    }
    printf("the forms with the points' depth factors against those without: %s\n",
           same ? "identical" : "DIFFERENT");
    CHECK(same);
    double out[3] = {1, 2, 0.5}, xi[3] = {0, 0, -1};
    double complex v, gx[3], gxi[3];
    if (ctx_of[0]) {
        bem_green_finite_pair(ctx_of[0], out, xi, &v, gx, gxi);
        CHECK(isnan(creal(v)) && isnan(creal(gxi[2])));
    }
}

/* The propagating mode's J0 and J1 across libm's range, the table and
 * the large-argument expansion (k0 R from 0.05 to 200): Im Gw(R) / Im Gw(0)
 * = J0(k0 R), and the imaginary part of the horizontal gradient over that
 * of Gw(0) is -k0 J1(k0 R). */
static void check_bessel(void)
{
    double worst = 0;
    for (int n = 3; n < NNUH; n++) {
        const bem_green_fd *c = ctx_of[n];
        if (!c)
            continue;
        double k0 = bem_wavenumber(sqrt(nuh_list[n] / H * 9.81), 9.81, H);
        double complex g[3];
        double P = -cimag(lib_gw(c, 0.0, -0.3 * H, -0.6 * H, g));
        for (double x = 0.05; x < 200; x *= 1.013) {
            double R = x / k0;
            double complex v = lib_gw(c, R, -0.3 * H, -0.6 * H, g);
            double gr = hypot(cimag(g[0]), cimag(g[1]));
            worst = fmax(worst, fabs(-cimag(v) / P - j0(x)));
            worst = fmax(worst, fabs(gr / (P * k0) - fabs(j1(x))));
        }
    }
    printf("propagating mode's J0, J1 (k0 R 0.05..200): max abs. error %.2e\n", worst);
    CHECK(worst < 1e-11);
}

static int eval_lines(void)
{
    double nu, h, p[6];
    bem_green_fd *c = NULL;
    double cnu = -1, ch = -1;
    while (scanf("%lf %lf %lf %lf %lf %lf %lf %lf", &nu, &h, p, p + 1, p + 2, p + 3, p + 4, p + 5) == 8) {
        if (nu != cnu || h != ch) {
            bem_green_fd_free(c);
            hk_error err;
            if (bem_green_fd_new(nu, h, &c, &err)) {
                fprintf(stderr, "%s\n", err.msg);
                return 1;
            }
            cnu = nu;
            ch = h;
        }
        double complex v, g[3];
        bem_green_finite(c, p, p + 3, &v, g);
        printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", creal(v), cimag(v), creal(g[0]),
               creal(g[1]), creal(g[2]), cimag(g[0]), cimag(g[1]), cimag(g[2]));
    }
    bem_green_fd_free(c);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "--eval") == 0)
        return eval_lines();
    check_wavenumber_and_errors();
    check_john_vs_integral();
    for (int n = 0; n < NNUH; n++)
        ctx_of[n] = context(nuh_list[n]);
    check_accuracy();
    check_boundary_conditions();
    check_gradient_and_symmetry();
    check_far_field();
    check_deep_limit();
    check_pair();
    check_bessel();
    for (int n = 0; n < NNUH; n++)
        bem_green_fd_free(ctx_of[n]);
    return check_summary("test_bem_green_finite");
}
