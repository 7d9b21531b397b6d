/* green_finite.c -- the finite-depth free-surface Green function and the
 * dispersion relation (green.h; methods and accuracy: share/doc/bem.md,
 * "Finite-depth Green function").
 *
 * With s1 = z + zeta + 2h and s2 = z - zeta, the product
 * cosh k(z+h) cosh k(zeta+h) is (cosh k s1 + cosh k s2) / 2, so the wave
 * part is a sum of one function of two variables taken twice:
 *
 *     Gw(x; xi) = W(R, s1) + W(R, |s2|),      0 <= s <= 2h,
 *     W(R, s) = PV int_0^inf Q(k) cosh(k s) J0(k R) dk - i pi cosh(k0 s) J0(k0 R) / (2 N0),
 *     Q(k) = (k + nu) e^{-kh} / (k sinh kh - nu cosh kh),
 *
 * N0 = h/2 + sinh(2 k0 h) / (4 k0).  The imaginary part is the closed form
 * everywhere.  The real part comes from two tables built per frequency:
 *
 *   R < h (near): a table in (R, d = 2h - s) of W minus five analytic terms
 *     that carry its singularity at the free-surface image (R, d) -> 0: the
 *     large-k expansion of the integrand, e^{-kd} (k+nu)/(k-nu) ~
 *     e^{-kd} (1 + 2 sum_n (nu/k)^n), with each (1/k)^n replaced by
 *     ((1 - e^{-kb}) / k)^n so that the terms integrate in closed form
 *     (finite differences of psi_n below).  The table holds the remainder,
 *     computed by Gauss-Legendre quadrature over k with the pole taken
 *     symmetrically, on grids graded towards the free-surface corner.  The
 *     |s2| term (d >= h) is smooth and comes from a table of W itself.
 *   R >= h (far): John's eigenfunction series.  The propagating mode is
 *     evaluated per call; each evanescent mode c_m K0(k_m R) cos k_m(z+h)
 *     cos k_m(zeta+h) from a table of c_m K0(k_m R) and its R-derivative
 *     (all modes on one R grid, one stencil for all) and the cosines and
 *     sines of the two points (bem_fd_point: computed once per point and
 *     frequency by a caller that evaluates many pairs), up to the distance
 *     where the first mode falls below 1e-10 / h, and dropped beyond.
 *
 * The near tables are interpolated with 6x6-point Lagrange stencils, the far
 * one with 6 points; each holds the value and its derivatives, so gradients
 * are interpolated, not differentiated.
 */
#define _DEFAULT_SOURCE /* j0, j1, y0, y1 */
#include <math.h>
#include <stdlib.h>

#include "green.h"

/* A complex number from its parts, exactly, infinities included (x + y I
 * would turn INFINITY * I into NaN).  C11's CMPLX does this, but glibc
 * defines it only for the compilers it recognises. */
static double complex complex_of(double re, double im)
{
    double complex z;
    double *part = (double *)&z;   /* C11 6.2.5: laid out as double[2] */
    part[0] = re;
    part[1] = im;
    return z;
}

#define PI 3.14159265358979323846

enum {
    GL_N = 16,          /* Gauss-Legendre points per quadrature panel */
    STENCIL = 6,        /* interpolation points per direction */
    MAX_MODES = BEM_FD_POINT_MODES, /* evanescent modes kept at most */
    MODEL_ORDER = 4     /* (nu/k)^n terms subtracted analytically, n = 1..4 */
};

/* Where the near table ends and John's series starts, in units of h. */
#define FAR_START 1.0
/* Evanescent modes are dropped where c_1 K0(k_1 R) < EVANESCENT_FLOOR / h,
 * and mode m (> 1) where c_m K0(k_m R) < MODE_FLOOR / h. */
#define EVANESCENT_FLOOR 1e-10
#define MODE_FLOOR 1e-14
/* Points may stand this far (times h) outside the fluid (round-off). */
#define DEPTH_SLACK 1e-9
/* Table sizes: the near grid has NEAR_R0 + NEAR_R1 nu h points in R and
 * NEAR_D0 + NEAR_D1 nu h in d (the waves shorten as nu h grows); the far
 * grid steps h / FAR_R_DIV in R.  share/doc/bem.md gives the accuracy they
 * reach. */
#ifndef NEAR_R0
#define NEAR_R0 48
#endif
#ifndef NEAR_R1
#define NEAR_R1 5.0
#endif
#ifndef NEAR_D0
#define NEAR_D0 48
#endif
#ifndef NEAR_D1
#define NEAR_D1 3.0
#endif
#ifndef FAR_R_DIV
#define FAR_R_DIV 64.0
#endif
/* The propagating mode's J0, J1, Y0, Y1 of k0 R: libm below BESSEL_LO, a
 * table of step 1 / BESSEL_DIV up to BESSEL_HI (6-point Lagrange, about
 * 3e-13), the Hankel expansion beyond (BESSEL_TERMS terms, about 1e-12),
 * one sine and cosine for all four instead of one each. */
#define BESSEL_LO 2.0
#define BESSEL_HI 30.0
#define BESSEL_DIV 64.0
enum { BESSEL_N = (30 - 2) * 64 + 1, BESSEL_TERMS = 10 }; /* (HI - LO) DIV + 1 */
/* nu h accepted by bem_green_fd_new. */
#define NUH_MIN 1e-8
#define NUH_MAX 40.0

/* A graded grid: x = len * t (t + c) / (1 + c) at n points t = i / (n - 1);
 * small c clusters the points near x = 0. */
typedef struct graded_grid {
    int n;
    double len, c;
} graded_grid;

struct bem_green_fd {
    double nu, h, k0;
    double b;                 /* length scale of the regularised model terms */
    double prop_den;          /* 1 - e^{-4 k0 h} + 4 k0 h e^{-2 k0 h} */
    double far_start, far_end;
    /* near table: nr x nd points of {F, dF/dR, dF/ds}, R-major; near_deep
     * holds Re W itself (F plus the model, smooth there) on the rows from
     * deep_first on, d >= h, for the term in |s2| <= h */
    graded_grid gr, gd;
    double *near, *near_deep;
    int deep_first;
    double lden[STENCIL];
    /* far table: uniform in R from far_start, fr_n rows of MAX_MODES pairs
     * {c_m K0(k_m R), d/dR of it}; far_nm[i] modes matter from row i on */
    int fr_n;
    double fr_step;
    double *far;
    unsigned char *far_nm;
    int nmodes;
    double km[MAX_MODES], cm[MAX_MODES];
    double prop_c;            /* 2 pi k0 / prop_den: P = prop_c a(z) a(zeta) */
    double bessel[BESSEL_N][4];   /* J0, J1, Y0, Y1 at BESSEL_LO + i / BESSEL_DIV */
    /* Hankel's P and Q of orders 0 and 1 as polynomials in 1/x^2 (Q less a
     * factor 1/x), highest power first */
    double hank_p[2][BESSEL_TERMS / 2], hank_q[2][BESSEL_TERMS / 2];
};

/* ---- dispersion relation -------------------------------------------------- */

/* Root x > 0 of x tanh x = a (a > 0), by Newton's method safeguarded by a
 * bracket: x tanh x < min(x, x^2) puts the root above max(a, sqrt(a)), and
 * x tanh x > x - 1 (x >= 1), x tanh x >= x^2 / (1 + x) put it below. */
static double propagating_root(double a)
{
    double lo = fmax(a, sqrt(a)), hi = a + sqrt(a) + 1.0;
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 200; it++) {
        double t = tanh(x);
        double f = x * t - a;
        if (f > 0)
            hi = x;
        else
            lo = x;
        double df = t + x * (1.0 - t * t);
        double xn = x - f / df;
        if (!(xn > lo && xn < hi))
            xn = 0.5 * (lo + hi);
        if (fabs(xn - x) <= 1e-15 * x) {
            x = xn;
            break;
        }
        x = xn;
    }
    return x;
}

/* m-th root x of x tan x = -a (a > 0), in ((m - 1/2) pi, m pi): a zero of
 * f(x) = x sin x + a cos x, which changes sign across that interval. */
static double evanescent_root(double a, int m)
{
    double lo = (m - 0.5) * PI, hi = m * PI;
    double flo = lo * sin(lo) + a * cos(lo);
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 200; it++) {
        double f = x * sin(x) + a * cos(x);
        if ((f > 0) == (flo > 0))
            lo = x;
        else
            hi = x;
        double df = sin(x) + x * cos(x) - a * sin(x);
        double xn = df != 0 ? x - f / df : 0.5 * (lo + hi);
        if (!(xn > lo && xn < hi))
            xn = 0.5 * (lo + hi);
        if (fabs(xn - x) <= 1e-15 * x) {
            x = xn;
            break;
        }
        x = xn;
    }
    return x;
}

double bem_wavenumber(double omega, double g, double h)
{
    if (!(omega >= 0) || !isfinite(omega) || !(g > 0) || !isfinite(g) || !(h > 0))
        return NAN;
    double nu = omega * omega / g;
    if (isinf(h) || nu == 0)
        return nu;
    return propagating_root(nu * h) / h;
}

/* ---- special functions ------------------------------------------------------ */

/* K0(x) and K1(x) for x >= 1 from K_n(x) = int_0^inf cosh(n t) e^{-x cosh t} dt
 * by the trapezoidal rule, which converges geometrically here (the integrand
 * is analytic in a strip); used while building tables only. */
static void bessel_k01(double x, double *k0, double *k1)
{
    const double step = 0.05;
    double s0 = 0.5, s1 = 0.5;
    for (int j = 1;; j++) {
        double t = j * step;
        double sh = sinh(0.5 * t);
        double e = 2.0 * x * sh * sh; /* x (cosh t - 1) */
        if (e > 60.0)
            break;
        double v = exp(-e);
        s0 += v;
        s1 += v * cosh(t);
    }
    double scale = step * exp(-x);
    *k0 = s0 * scale;
    *k1 = s1 * scale;
}

/* Gauss-Legendre points and weights on [-1, 1] (Newton on P_n). */
static void gauss_legendre(int n, double *x, double *w)
{
    for (int i = 0; i < n; i++) {
        double t = cos(PI * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = t;
            for (int k = 2; k <= n; k++) {
                double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (t * p1 - p0) / (t * t - 1.0);
            double dt = p1 / dp;
            t -= dt;
            if (fabs(dt) < 1e-16)
                break;
        }
        x[i] = t;
        w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
}

/* ---- graded grids and interpolation --------------------------------------- */

static double grid_x(const graded_grid *g, int i)
{
    double t = (double)i / (g->n - 1);
    return g->len * t * (t + g->c) / (1.0 + g->c);
}

/* Position of x in index units (inverse of grid_x). */
static double grid_pos(const graded_grid *g, double x)
{
    double c = g->c;
    double y = x / g->len * (1.0 + c);
    double t = 2.0 * y / (c + sqrt(c * c + 4.0 * y));
    return t * (g->n - 1);
}

/* 1 / prod_{b != a} (a - b) for the Lagrange weights on 0..STENCIL-1 */
static double lagrange_denominator(int a)
{
    double v = 1.0;
    for (int b = 0; b < STENCIL; b++)
        if (b != a)
            v *= (double)(a - b);
    return 1.0 / v;
}

/* First point and Lagrange weights of the STENCIL-point interpolation at
 * position p (index units) on n points (products from both ends). */
typedef struct stencil_w {
    int first;
    double w[STENCIL];
} stencil_w;

static void stencil(double p, int n, const double *den, stencil_w *st)
{
    int i = (int)floor(p) - (STENCIL / 2 - 1);
    if (i < 0)
        i = 0;
    if (i > n - STENCIL)
        i = n - STENCIL;
    double u = p - i, left[STENCIL], right = 1.0;
    left[0] = 1.0;
    for (int a = 1; a < STENCIL; a++)
        left[a] = left[a - 1] * (u - (a - 1));
    for (int a = STENCIL - 1; a >= 0; a--) {
        st->w[a] = left[a] * right * den[a];
        right *= u - a;
    }
    st->first = i;
}

/* {F, F_1, F_2} from a table of n1 x n2 triples, rows of stride n2s */
static void interpolate(const double *tab, int n2s, const stencil_w *s1, const stencil_w *s2, double out[3])
{
    double f = 0, f1 = 0, f2 = 0;
    for (int a = 0; a < STENCIL; a++) {
        const double *row = tab + ((size_t)(s1->first + a) * (size_t)n2s + (size_t)s2->first) * 3;
        double r0 = 0, r1 = 0, r2 = 0;
        for (int b = 0; b < STENCIL; b++) {
            r0 += s2->w[b] * row[3 * b];
            r1 += s2->w[b] * row[3 * b + 1];
            r2 += s2->w[b] * row[3 * b + 2];
        }
        f += s1->w[a] * r0;
        f1 += s1->w[a] * r1;
        f2 += s1->w[a] * r2;
    }
    out[0] = f;
    out[1] = f1;
    out[2] = f2;
}

/* ---- the propagating mode's Bessel functions ------------------------------- */

/* The table, and Hankel's coefficients: J_n = sqrt(2/(pi x)) (P cos chi
 * - Q sin chi), Y_n = sqrt(2/(pi x)) (P sin chi + Q cos chi), chi = x -
 * (n/2 + 1/4) pi, with P and Q the even and odd terms of sum_k i^-k a_k(n)
 * / x^k, a_k = a_{k-1} (4n^2 - (2k-1)^2) / (8k), k < BESSEL_TERMS. */
static void bessel_table(bem_green_fd *c)
{
    for (int i = 0; i < BESSEL_N; i++) {
        double x = BESSEL_LO + i / BESSEL_DIV;
        c->bessel[i][0] = j0(x);
        c->bessel[i][1] = j1(x);
        c->bessel[i][2] = y0(x);
        c->bessel[i][3] = y1(x);
    }
    enum { H = BESSEL_TERMS / 2 };
    for (int n = 0; n < 2; n++) {
        double mu = 4.0 * n * n, a = 1.0;
        c->hank_p[n][H - 1] = 1.0;
        for (int k = 1; k < BESSEL_TERMS; k++) {
            a *= (mu - (2.0 * k - 1.0) * (2.0 * k - 1.0)) / (8.0 * k);
            double sign = (k & 3) == 2 || (k & 3) == 3 ? -1.0 : 1.0; /* i^-k */
            if (k & 1)
                c->hank_q[n][H - 1 - k / 2] = sign * a;
            else
                c->hank_p[n][H - 1 - k / 2] = sign * a;
        }
    }
}

/* Hankel's expansion for x >= BESSEL_HI: about 1e-12 */
static void bessel_large(const bem_green_fd *c, double x, double out[4])
{
    enum { H = BESSEL_TERMS / 2 };
    double sx = sin(x), cx = cos(x); /* one sincos call with -O2 */
    /* chi_0 = x - pi/4, chi_1 = chi_0 - pi/2 */
    const double r2 = 0.70710678118654752440;
    double c0 = r2 * (cx + sx), s0 = r2 * (sx - cx);
    double y = 1.0 / x, y2 = y * y;
    double amp = sqrt(2.0 / PI * y);
    for (int n = 0; n < 2; n++) {
        double p = c->hank_p[n][0], q = c->hank_q[n][0];
        for (int k = 1; k < H; k++) {
            p = p * y2 + c->hank_p[n][k];
            q = q * y2 + c->hank_q[n][k];
        }
        q *= y;
        double cc = n ? s0 : c0, ss = n ? -c0 : s0;
        out[n] = amp * (p * cc - q * ss);
        out[2 + n] = amp * (p * ss + q * cc);
    }
}

/* J0, J1 and (with_y) Y0, Y1 of x >= 0 */
static void bessel01(const bem_green_fd *c, double x, int with_y, double out[4])
{
    if (x < BESSEL_LO) {
        out[0] = j0(x);
        out[1] = j1(x);
        out[2] = with_y ? y0(x) : 0.0;
        out[3] = with_y ? y1(x) : 0.0;
        return;
    }
    if (x >= BESSEL_HI) {
        bessel_large(c, x, out);
        return;
    }
    stencil_w st;
    stencil((x - BESSEL_LO) * BESSEL_DIV, BESSEL_N, c->lden, &st);
    for (int f = 0; f < 4; f++) {
        double v = 0;
        for (int a = 0; a < STENCIL; a++)
            v += st.w[a] * c->bessel[st.first + a][f];
        out[f] = v;
    }
}

/* ---- the analytic model of the free-surface singularity ------------------- */

static const double binom[MODEL_ORDER + 1][MODEL_ORDER + 1] = {
    {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};

/* psi_n(a) with psi_0 = 1 / rho, psi_n' = psi_{n-1} (rho = sqrt(R^2 + a^2)),
 * and their R-derivatives, for n = 0..4. */
static void psi_terms(double R, double a, double psi[MODEL_ORDER + 1], double dpsi[MODEL_ORDER + 1])
{
    double R2 = R * R;
    double rho = sqrt(R2 + a * a);
    double L = log(a + rho);
    double q = R / (rho * (a + rho)); /* dL/dR */
    psi[0] = 1.0 / rho;
    psi[1] = L;
    psi[2] = a * L - rho;
    psi[3] = (0.5 * a * a - 0.25 * R2) * L - 0.75 * a * rho;
    psi[4] = (a * a * a / 6.0 - 0.25 * a * R2) * L + 5.0 / 12.0 * R2 * rho - 11.0 / 36.0 * rho * rho * rho;
    dpsi[0] = -R / (rho * rho * rho);
    dpsi[1] = q;
    dpsi[2] = -R / (a + rho);
    dpsi[3] = -0.5 * R * L + (0.5 * a * a - 0.25 * R2) * q - 0.75 * a * R / rho;
    dpsi[4] = -0.5 * a * R * L + (a * a * a / 6.0 - 0.25 * a * R2) * q + 5.0 / 6.0 * R * rho +
              5.0 / 12.0 * R2 * R / rho - 11.0 / 12.0 * rho * R;
}

/* The model M(R, d) = int_0^inf e^{-kd} [1 + sum_n 2 nu^n ((1 - e^{-kb})/k)^n]
 * J0(kR) dk and its derivatives in R and d.  With R = d = 0 (both points
 * at the same place on the free surface) it is infinite. */
static void model(const bem_green_fd *c, double R, double d, double out[3])
{
    double psi[MODEL_ORDER + 1][MODEL_ORDER + 1], dpsi[MODEL_ORDER + 1][MODEL_ORDER + 1];
    for (int j = 0; j <= MODEL_ORDER; j++)
        psi_terms(R, d + j * c->b, psi[j], dpsi[j]);
    double rho = sqrt(R * R + d * d);
    double f = psi[0][0], fr = dpsi[0][0], fd = -d / (rho * rho * rho);
    double coef = 2.0;
    for (int n = 1; n <= MODEL_ORDER; n++) {
        coef *= -c->nu; /* 2 (-nu)^n: the (-1)^n of the n-th antiderivative */
        double v = 0, vr = 0, vd = 0;
        for (int j = 0; j <= n; j++) {
            double sgn = (j & 1) ? -binom[n][j] : binom[n][j];
            v += sgn * psi[j][n];
            vr += sgn * dpsi[j][n];
            vd += sgn * psi[j][n - 1];
        }
        f += coef * v;
        fr += coef * vr;
        fd += coef * vd;
    }
    out[0] = f;
    out[1] = fr;
    out[2] = fd;
}

/* ---- table construction ------------------------------------------------------ */

typedef struct node_list {
    double *k, *w;
    size_t n, cap;
} node_list;

static int nodes_add(node_list *nl, double k, double w)
{
    if (nl->n == nl->cap) {
        size_t cap = nl->cap ? 2 * nl->cap : 1024;
        double *nk = realloc(nl->k, cap * sizeof *nk);
        if (!nk)
            return -1;
        nl->k = nk;
        double *nw = realloc(nl->w, cap * sizeof *nw);
        if (!nw)
            return -1;
        nl->w = nw;
        nl->cap = cap;
    }
    nl->k[nl->n] = k;
    nl->w[nl->n] = w;
    nl->n++;
    return 0;
}

static int nodes_panel(node_list *nl, const double *gx, const double *gw, double a, double b)
{
    double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int i = 0; i < GL_N; i++)
        if (nodes_add(nl, mid + half * gx[i], half * gw[i]))
            return -1;
    return 0;
}

/* Quadrature points over k in [0, kmax] for the principal-value integral
 * with its pole at k0: the interval [k0 - a, k0 + a] by points placed in
 * pairs k0 +- t (the 1/(k - k0) parts cancel pairwise), panels no wider
 * than their distance to the pole nearby, pi/h far away (J0(kR) with
 * R <= h oscillates on that scale, and the roots i k_m of the dispersion
 * function lie pi/(2h) or more off the real axis). */
static int build_nodes(double k0, double h, double kmax, node_list *nl)
{
    double gx[GL_N], gw[GL_N];
    gauss_legendre(GL_N, gx, gw);
    double a = fmin(k0, 0.5 / h), wmax = PI / h;
    double left = k0 - a;
    if (left > 0) {
        int np = (int)ceil(left / fmin(a, 0.5 / h));
        for (int p = 0; p < np; p++)
            if (nodes_panel(nl, gx, gw, left * p / np, left * (p + 1) / np))
                return -1;
    }
    for (int i = 0; i < GL_N; i++) {
        double t = 0.5 * a * (gx[i] + 1.0), w = 0.5 * a * gw[i];
        if (nodes_add(nl, k0 + t, w) || nodes_add(nl, k0 - t, w))
            return -1;
    }
    for (double x = k0 + a; x < kmax;) {
        double width = fmin(wmax, fmax(a, 0.5 * (x - k0)));
        if (nodes_panel(nl, gx, gw, x, x + width))
            return -1;
        x += width;
    }
    return 0;
}

/* The near table: F = Re W - M(R, 2h - s), dF/dR and dF/ds on the graded
 * grids, by quadrature over k of
 *     g(k, s) J0(kR),  -k g(k, s) J1(kR),  g_s(k, s) J0(kR),
 *     g = Q cosh(ks) - m(k, d),  g_s = k (Q sinh(ks) - m(k, d)),
 * with m the model's integrand.  Q cosh(ks) is written with decaying
 * exponentials only: (k + nu) (e^{-kd} + e^{-k(4h - d)}) / den(k),
 * den = k (1 - e^{-2kh}) - nu (1 + e^{-2kh}). */
static int build_near(bem_green_fd *c)
{
    const double h = c->h, nu = c->nu;
    int nr = c->gr.n, nd = c->gd.n;
    double kmax = (200.0 + 50.0 * nu * h) / h;
    node_list nl = {0};
    double *rv = malloc((size_t)nr * sizeof *rv), *dv = malloc((size_t)nd * sizeof *dv);
    double *jr = malloc((size_t)nr * 2 * sizeof *jr), *gv = malloc((size_t)nd * 2 * sizeof *gv);
    c->near = calloc((size_t)nr * (size_t)nd * 3, sizeof *c->near);
    int rc = -1;
    if (!rv || !dv || !jr || !gv || !c->near || build_nodes(c->k0, h, kmax, &nl))
        goto done;
    for (int i = 0; i < nr; i++)
        rv[i] = grid_x(&c->gr, i);
    for (int l = 0; l < nd; l++)
        dv[l] = grid_x(&c->gd, l);
    for (size_t j = 0; j < nl.n; j++) {
        double k = nl.k[j], w = nl.w[j];
        double e2 = exp(-2.0 * k * h);
        double den = -k * expm1(-2.0 * k * h) - nu * (1.0 + e2);
        double qk = (k + nu) / den;
        double qb = -expm1(-k * c->b) / k * nu, poly = 1.0, term = 1.0;
        for (int n = 1; n <= MODEL_ORDER; n++) {
            term *= qb;
            poly += 2.0 * term;
        }
        int lmax = 0;
        while (lmax < nd && k * dv[lmax] < 45.0)
            lmax++;
        if (lmax == 0)
            continue;
        for (int l = 0; l < lmax; l++) {
            double ed = exp(-k * dv[l]), ef = exp(-k * (4.0 * h - dv[l]));
            double m = ed * poly;
            gv[2 * l] = w * (qk * (ed + ef) - m);
            gv[2 * l + 1] = w * k * (qk * (ed - ef) - m);
        }
        for (int i = 0; i < nr; i++) {
            jr[2 * i] = j0(k * rv[i]);
            jr[2 * i + 1] = -k * j1(k * rv[i]);
        }
        for (int i = 0; i < nr; i++) {
            double a0 = jr[2 * i], a1 = jr[2 * i + 1];
            double *row = c->near + (size_t)i * (size_t)nd * 3;
            for (int l = 0; l < lmax; l++) {
                row[3 * l] += a0 * gv[2 * l];
                row[3 * l + 1] += a1 * gv[2 * l];
                row[3 * l + 2] += a0 * gv[2 * l + 1];
            }
        }
    }
    rc = 0;
done:
    free(nl.k);
    free(nl.w);
    free(rv);
    free(dv);
    free(jr);
    free(gv);
    return rc;
}

/* near_deep: Re W = F + M on the rows d >= h of the near grid (and the
 * STENCIL rows below, for the stencils there). */
static int build_near_deep(bem_green_fd *c)
{
    int nr = c->gr.n, nd = c->gd.n, l = 0;
    while (l < nd && grid_x(&c->gd, l) < c->h)
        l++;
    c->deep_first = l > STENCIL ? l - STENCIL : 0;
    int nde = nd - c->deep_first;
    c->near_deep = malloc((size_t)nr * (size_t)nde * 3 * sizeof *c->near_deep);
    if (!c->near_deep)
        return -1;
    for (int i = 0; i < nr; i++)
        for (int j = 0; j < nde; j++) {
            double m[3];
            model(c, grid_x(&c->gr, i), grid_x(&c->gd, c->deep_first + j), m);
            const double *f = c->near + ((size_t)i * (size_t)nd + (size_t)(c->deep_first + j)) * 3;
            double *o = c->near_deep + ((size_t)i * (size_t)nde + (size_t)j) * 3;
            o[0] = f[0] + m[0];
            o[1] = f[1] + m[1];
            o[2] = f[2] - m[2];
        }
    return 0;
}

/* The far table: c_m K0(k_m R) and -c_m k_m K1(k_m R) of every mode at R
 * from far_start to far_end, and the number of modes above MODE_FLOOR / h
 * at each R (the largest of a stencil is its first row's). */
static int build_far(bem_green_fd *c)
{
    int nr = c->fr_n;
    c->far = calloc((size_t)nr * MAX_MODES * 2, sizeof *c->far);
    c->far_nm = calloc((size_t)nr, 1);
    if (!c->far || !c->far_nm)
        return -1;
    for (int i = 0; i < nr; i++) {
        double R = c->far_start + i * c->fr_step;
        double *row = c->far + (size_t)i * MAX_MODES * 2;
        int nm = 1;
        for (int m = 0; m < c->nmodes && c->km[m] * R < 50.0; m++) {
            double k0v, k1v;
            bessel_k01(c->km[m] * R, &k0v, &k1v);
            row[2 * m] = c->cm[m] * k0v;
            row[2 * m + 1] = -c->cm[m] * c->km[m] * k1v;
            if (row[2 * m] * c->h >= MODE_FLOOR)
                nm = m + 1;
        }
        c->far_nm[i] = (unsigned char)nm;
    }
    return 0;
}

int bem_green_fd_new(double nu, double h, bem_green_fd **out, hk_error *err)
{
    if (!out)
        return hk_fail(err, HK_EINVAL, "bem_green_fd_new: no place for the result");
    *out = NULL;
    if (!(h > 0) || !isfinite(h))
        return hk_fail(err, HK_EINVAL, "bem_green_fd_new: depth h = %g is not a finite positive number", h);
    if (!(nu > 0) || !isfinite(nu))
        return hk_fail(err, HK_EINVAL, "bem_green_fd_new: nu = omega^2/g = %g is not a finite positive number", nu);
    if (nu * h < NUH_MIN || nu * h > NUH_MAX)
        return hk_fail(err, HK_EINVAL,
                       "bem_green_fd_new: nu h = %g is outside [%g, %g] (deep water: use bem_green_deep)",
                       nu * h, NUH_MIN, NUH_MAX);
    bem_green_fd *c = calloc(1, sizeof *c);
    if (!c)
        return hk_fail(err, HK_ENOMEM, "bem_green_fd_new: out of memory");
    c->nu = nu;
    c->h = h;
    c->k0 = propagating_root(nu * h) / h;
    double x = c->k0 * h;
    c->prop_den = -expm1(-4.0 * x) + 4.0 * x * exp(-2.0 * x);
    c->prop_c = 2.0 * PI * c->k0 / c->prop_den;
    c->b = fmin(1.0 / nu, h);
    c->far_start = FAR_START * h;

    /* evanescent roots: enough that K0(k_m far_start) is negligible (mode
     * MAX_MODES + 1 has k h > (MAX_MODES + 1/2) pi: below 1e-17 / h) */
    c->nmodes = 0;
    for (int m = 1; m <= MAX_MODES; m++) {
        double km = evanescent_root(nu * h, m) / h;
        c->km[c->nmodes] = km;
        c->cm[c->nmodes] = 4.0 / (h + sin(2.0 * km * h) / (2.0 * km));
        c->nmodes++;
        if (km * c->far_start > 50.0)
            break;
    }
    /* beyond far_end the first evanescent mode is below EVANESCENT_FLOOR / h */
    double R = c->far_start;
    for (;;) {
        double k0v, k1v;
        bessel_k01(c->km[0] * R, &k0v, &k1v);
        if (c->cm[0] * h * k0v < EVANESCENT_FLOOR)
            break;
        R += 0.25 * h;
    }
    c->far_end = R;
    c->fr_step = h / FAR_R_DIV;
    c->fr_n = (int)ceil((c->far_end - c->far_start) / c->fr_step) + 1;

    double grow = nu * h;
    c->gr = (graded_grid){.n = NEAR_R0 + (int)ceil(NEAR_R1 * grow), .len = c->far_start, .c = 0.1};
    c->gd = (graded_grid){.n = NEAR_D0 + (int)ceil(NEAR_D1 * grow), .len = 2.0 * h, .c = 0.1};
    for (int a = 0; a < STENCIL; a++)
        c->lden[a] = lagrange_denominator(a);
    bessel_table(c);
    if (build_near(c) || build_near_deep(c) || build_far(c)) {
        bem_green_fd_free(c);
        return hk_fail(err, HK_ENOMEM, "bem_green_fd_new: out of memory for the tables");
    }
    *out = c;
    return HK_OK;
}

void bem_green_fd_free(bem_green_fd *ctx)
{
    if (!ctx)
        return;
    free(ctx->near);
    free(ctx->near_deep);
    free(ctx->far);
    free(ctx->far_nm);
    free(ctx);
}

/* ---- evaluation --------------------------------------------------------------- */

/* Re W(R, s1) + Re W(R, |s2|) for R < far_start, out = {value, d/dR,
 * d/ds1 of the s1 term, d/ds2 of the |s2| term} (d/dz is their sum,
 * d/dzeta their difference): the s1 term from the table plus the model,
 * the |s2| term (d >= h) from near_deep. */
static void near_real(const bem_green_fd *c, double R, double s1, double as2, double sg2, double out[4])
{
    double d1 = 2.0 * c->h - s1, d2 = 2.0 * c->h - as2;
    d1 = d1 > 0.0 ? d1 : 0.0;
    stencil_w sr, sd1, sd2;
    stencil(grid_pos(&c->gr, R), c->gr.n, c->lden, &sr);
    stencil(grid_pos(&c->gd, d1), c->gd.n, c->lden, &sd1);
    int nde = c->gd.n - c->deep_first;
    stencil(grid_pos(&c->gd, d2) - c->deep_first, nde, c->lden, &sd2);
    double t1[3], t2[3], m[3];
    interpolate(c->near, c->gd.n, &sr, &sd1, t1);
    interpolate(c->near_deep, nde, &sr, &sd2, t2);
    model(c, R, d1, m);
    out[0] = t1[0] + m[0] + t2[0];
    out[1] = t1[1] + m[1] + t2[1];
    out[2] = t1[2] - m[2];
    out[3] = as2 > 0 ? sg2 * t2[2] : 0.0; /* W is even in s2: 0 at s2 = 0, not the table's 1e-9 */
}

/* The evanescent modes at R >= far_start between the points p and q:
 * out = {value, d/dR, d/dz, d/dzeta}. */
static void far_evanescent(const bem_green_fd *c, double R, const bem_fd_point *p,
                           const bem_fd_point *q, double out[4])
{
    out[0] = out[1] = out[2] = out[3] = 0;
    if (R >= c->far_end)
        return;
    stencil_w sr;
    stencil((R - c->far_start) / c->fr_step, c->fr_n, c->lden, &sr);
    int nm = c->far_nm[sr.first];
    const double *tab = c->far + (size_t)sr.first * MAX_MODES * 2;
    for (int m = 0; m < nm; m++) {
        double k0v = 0, k1v = 0;
        for (int a = 0; a < STENCIL; a++) {
            k0v += sr.w[a] * tab[a * MAX_MODES * 2 + 2 * m];
            k1v += sr.w[a] * tab[a * MAX_MODES * 2 + 2 * m + 1];
        }
        double cp = p->cs[m][0], sp = p->cs[m][1], cq = q->cs[m][0], sq = q->cs[m][1];
        double cc = cp * cq, km = c->km[m] * k0v;
        out[0] += k0v * cc;
        out[1] += k1v * cc;
        out[2] -= km * sp * cq;
        out[3] -= km * cp * sq;
    }
}

/* z within the fluid (callers check the slack first) */
static double clamp_depth(const bem_green_fd *c, double z)
{
    return z < -c->h ? -c->h : z > 0.0 ? 0.0 : z; /* not fmin, fmax: calls at -O2 */
}

/* the propagating mode's factors of a point: a = e^{k0 z}(1 + e^{-2 k0 (z+h)})
 * (2 e^{-k0 h} cosh k0(z+h), without overflow), az = (da/dz) / a */
static void point_propagating(const bem_green_fd *c, double z, bem_fd_point *out)
{
    double e = exp(-2.0 * c->k0 * (z + c->h));
    out->a = exp(c->k0 * z) * (1.0 + e);
    out->az = c->k0 * (1.0 - e) / (1.0 + e);
}

static void point_modes(const bem_green_fd *c, double z, bem_fd_point *out)
{
    for (int m = 0; m < c->nmodes; m++) {
        double t = c->km[m] * (z + c->h);
        out->cs[m][0] = cos(t);
        out->cs[m][1] = sin(t);
    }
    out->nm = c->nmodes;
}

void bem_green_fd_point(const bem_green_fd *ctx, double z, bem_fd_point *out)
{
    if (!ctx || !out)
        return;
    z = clamp_depth(ctx, z);
    point_propagating(ctx, z, out);
    point_modes(ctx, z, out);
}

static void set_nan(double complex *gw, double complex grad[3])
{
    *gw = complex_of(NAN, NAN);
    if (grad)
        for (int i = 0; i < 3; i++)
            grad[i] = complex_of(NAN, NAN);
}

/* Gw (whole = 0) or G itself (whole = 1: Gw + 1/r + 1/r_b, what John's
 * series gives without subtractions) and its gradients in x (gx) and in
 * xi (gxi, may be NULL). */
static void evaluate(const bem_green_fd *ctx, const double x[3], const double xi[3],
                     const bem_fd_point *px, const bem_fd_point *pxi, int whole,
                     double complex *gw, double complex gx[3], double complex gxi[3])
{
    const double h = ctx->h, k0 = ctx->k0;
    double z = x[2], zeta = xi[2], slack = DEPTH_SLACK * h;
    if (!(z <= slack && z >= -h - slack && zeta <= slack && zeta >= -h - slack) ||
        !isfinite(x[0]) || !isfinite(x[1]) || !isfinite(xi[0]) || !isfinite(xi[1])) {
        set_nan(gw, gx);
        if (gxi)
            set_nan(gw, gxi);
        return;
    }
    z = clamp_depth(ctx, z);
    zeta = clamp_depth(ctx, zeta);
    double dx = x[0] - xi[0], dy = x[1] - xi[1];
    double R = sqrt(dx * dx + dy * dy); /* finite points within the fluid: no overflow */
    double s1 = z + zeta + 2.0 * h, s2 = z - zeta, as2 = fabs(s2), sg2 = s2 < 0 ? -1.0 : 1.0;

    /* the points' depth factors: the caller's, else computed here (the
     * modes only where they are used) */
    bem_fd_point own_x, own_xi;
    int need_modes = R >= ctx->far_start && R < ctx->far_end;
    if (!px) {
        point_propagating(ctx, z, &own_x);
        if (need_modes)
            point_modes(ctx, z, &own_x);
        px = &own_x;
    }
    if (!pxi) {
        point_propagating(ctx, zeta, &own_xi);
        if (need_modes)
            point_modes(ctx, zeta, &own_xi);
        pxi = &own_xi;
    }
    /* propagating mode: P = pi cosh k0(z+h) cosh k0(zeta+h) / N0 */
    double P = ctx->prop_c * px->a * pxi->a;
    double Pz = px->az, Pzeta = pxi->az; /* (dP/dz) / P, (dP/dzeta) / P */
    double kr = k0 * R, bes[4];
    bessel01(ctx, kr, R >= ctx->far_start, bes);
    double J0 = bes[0], J1 = bes[1];

    /* the real part's value, R-derivative, and z-derivatives of the terms
     * in s1 (a) and in s2 (b): d/dz = a + b, d/dzeta = a - b */
    double re, re_r, re_a, re_b, re_pz, re_pzeta;
    if (R == 0 && s1 == 2.0 * h) {
        /* x is the free-surface image of xi: 1/r_1 and the logarithm are
         * infinite, the gradient has no value */
        *gw = complex_of(INFINITY, -P);
        for (int i = 0; i < 3; i++) {
            gx[i] = complex_of(NAN, NAN);
            if (gxi)
                gxi[i] = complex_of(NAN, NAN);
        }
        return;
    }
    if (R < ctx->far_start) {
        double w[4];
        near_real(ctx, R, s1, as2, sg2, w);
        re = w[0];
        re_r = w[1];
        re_a = w[2];
        re_b = w[3];
        re_pz = re_pzeta = 0;
        if (whole) {
            double r = sqrt(R * R + s2 * s2), rb = sqrt(R * R + s1 * s1);
            double r3 = 1.0 / (r * r * r), rb3 = 1.0 / (rb * rb * rb);
            re += 1.0 / r + 1.0 / rb;
            re_r -= R * (r3 + rb3);
            re_a -= s1 * rb3;
            re_b -= s2 * r3;
        }
    } else {
        double Y0 = bes[2], Y1 = bes[3];
        double e[4];
        far_evanescent(ctx, R, px, pxi, e);
        re = -P * Y0 + e[0];
        re_r = P * k0 * Y1 + e[1];
        /* as the terms in s1 and s2: d/dz = a + b, d/dzeta = a - b */
        re_a = 0.5 * (e[2] + e[3]);
        re_b = 0.5 * (e[2] - e[3]);
        if (!whole) {
            double r = sqrt(R * R + s2 * s2), rb = sqrt(R * R + s1 * s1);
            double r3 = 1.0 / (r * r * r), rb3 = 1.0 / (rb * rb * rb);
            re -= 1.0 / r + 1.0 / rb;
            re_r += R * (r3 + rb3);
            re_a += s1 * rb3;
            re_b += s2 * r3;
        }
        re_pz = -P * Pz * Y0;
        re_pzeta = -P * Pzeta * Y0;
    }
    *gw = complex_of(re, -P * J0);
    double im_r = P * k0 * J1;
    double cx = R > 0 ? dx / R : 0.0, cy = R > 0 ? dy / R : 0.0;
    gx[0] = complex_of(re_r * cx, im_r * cx);
    gx[1] = complex_of(re_r * cy, im_r * cy);
    gx[2] = complex_of(re_pz + re_a + re_b, -P * Pz * J0);
    if (gxi) {
        gxi[0] = -gx[0];
        gxi[1] = -gx[1];
        gxi[2] = complex_of(re_pzeta + re_a - re_b, -P * Pzeta * J0);
    }
}

void bem_green_finite(const bem_green_fd *ctx, const double x[3], const double xi[3],
                      double complex *gw, double complex grad[3])
{
    if (!gw)
        return;
    double complex g[3];
    if (!ctx || !x || !xi) {
        set_nan(gw, grad);
        return;
    }
    evaluate(ctx, x, xi, NULL, NULL, 0, gw, grad ? grad : g, NULL);
}

/* The pair forms: both gradients, NaN for a null argument */
static void pair(const bem_green_fd *ctx, const double x[3], const bem_fd_point *px,
                 const double xi[3], const bem_fd_point *pxi, int whole, double complex *g,
                 double complex gx[3], double complex gxi[3])
{
    if (!ctx || !x || !xi) {
        set_nan(g, gx);
        set_nan(g, gxi);
        return;
    }
    evaluate(ctx, x, xi, px, pxi, whole, g, gx, gxi);
}

void bem_green_finite_pair(const bem_green_fd *ctx, const double x[3], const double xi[3],
                           double complex *gw, double complex gx[3], double complex gxi[3])
{
    pair(ctx, x, NULL, xi, NULL, 0, gw, gx, gxi);
}

void bem_green_finite_whole_pair(const bem_green_fd *ctx, const double x[3], const double xi[3],
                                 double complex *g, double complex gx[3], double complex gxi[3])
{
    pair(ctx, x, NULL, xi, NULL, 1, g, gx, gxi);
}

void bem_green_finite_pair_at(const bem_green_fd *ctx, const double x[3], const bem_fd_point *px,
                              const double xi[3], const bem_fd_point *pxi, double complex *gw,
                              double complex gx[3], double complex gxi[3])
{
    pair(ctx, x, px, xi, pxi, 0, gw, gx, gxi);
}

void bem_green_finite_whole_pair_at(const bem_green_fd *ctx, const double x[3],
                                    const bem_fd_point *px, const double xi[3],
                                    const bem_fd_point *pxi, double complex *g,
                                    double complex gx[3], double complex gxi[3])
{
    pair(ctx, x, px, xi, pxi, 1, g, gx, gxi);
}
