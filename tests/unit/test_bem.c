/* test_bem.c -- lib/bem: the exact panel integral of 1/r against a fine
 * quadrature, the deep-water Green function against a direct numerical
 * evaluation of its integral, and the floating hemisphere in deep water
 * against Hulme (1982), with the identities every solution must satisfy. */
#define _XOPEN_SOURCE 700 /* j0, j1 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "bem.h"
#include "bem_testmesh.h"
#include "bem_internal.h"
#include "check.h"
#include "green.h"

/* ---- the Rankine panel integral ------------------------------------------------ */

static void make_panel(bem_panel *p, const double v[4][3], int nv)
{
    double vv[12];
    int64_t ix[4] = {0, 1, 2, nv == 4 ? 3 : -1};
    memcpy(vv, v, sizeof vv);
    hk_mesh m = {.nv = 4, .np = 1, .v = vv, .p = ix};
    bem_panel *out;
    hk_error err;
    double ref[3] = {0, 0, 0};
    int rc = bem_panels_from_mesh(&m, ref, &out, &err);
    CHECK(rc == HK_OK);
    if (rc == HK_OK) {
        *p = *out;
        free(out);
    }
}

/* int 1/|x - xi| by 3 x 3 Gauss on a fine grid of the bilinear panel. */
static double brute_rankine(const bem_panel *p, const double x[3], double g[3])
{
    static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    static const double gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    int nsub = 120;
    double phi = 0;
    g[0] = g[1] = g[2] = 0;
    const double(*V)[2] = p->vl;
    int nv = p->nv;
    for (int a = 0; a < nsub; a++)
        for (int b = 0; b < nsub; b++)
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    double s = -1 + (2.0 * a + 1 + gx[i]) / nsub, t = -1 + (2.0 * b + 1 + gx[j]) / nsub;
                    double w = gw[i] * gw[j] / ((double)nsub * nsub);
                    double N[4] = {(1 - s) * (1 - t) / 4, (1 + s) * (1 - t) / 4,
                                   (1 + s) * (1 + t) / 4, (1 - s) * (1 + t) / 4};
                    double dNs[4] = {-(1 - t) / 4, (1 - t) / 4, (1 + t) / 4, -(1 + t) / 4};
                    double dNt[4] = {-(1 - s) / 4, -(1 + s) / 4, (1 + s) / 4, (1 - s) / 4};
                    if (nv == 3) { /* collapse the fourth vertex onto the third */
                        N[2] += N[3], N[3] = 0, dNs[2] += dNs[3], dNs[3] = 0;
                        dNt[2] += dNt[3], dNt[3] = 0;
                    }
                    double u = 0, v = 0, us = 0, ut = 0, vs = 0, vt = 0;
                    for (int k = 0; k < nv; k++) {
                        u += N[k] * V[k][0], v += N[k] * V[k][1];
                        us += dNs[k] * V[k][0], vs += dNs[k] * V[k][1];
                        ut += dNt[k] * V[k][0], vt += dNt[k] * V[k][1];
                    }
                    double jac = fabs(us * vt - ut * vs);
                    double xi[3], d[3], rr = 0;
                    for (int c = 0; c < 3; c++) {
                        xi[c] = p->c[c] + u * p->e1[c] + v * p->e2[c];
                        d[c] = x[c] - xi[c];
                        rr += d[c] * d[c];
                    }
                    double r = sqrt(rr);
                    phi += w * jac / r;
                    for (int c = 0; c < 3; c++)
                        g[c] -= w * jac * d[c] / (rr * r);
                }
    return phi;
}

static void test_rankine(void)
{
    const double quad[4][3] = {{0, 0, -1}, {1.2, 0.1, -1.1}, {1.0, 0.9, -1.05}, {-0.1, 0.8, -0.95}};
    const double tri[4][3] = {{0, 0, -1}, {1.0, 0.2, -1.2}, {0.3, 0.9, -1.0}, {0, 0, 0}};
    bem_panel pq, pt;
    make_panel(&pq, quad, 4);
    make_panel(&pt, tri, 3);
    CHECK(pq.nv == 4 && pt.nv == 3);
    double wsum = 0;
    for (int k = 0; k < pq.nq; k++)
        wsum += pq.qw[k];
    CHECK_NEAR(wsum, pq.area, 1e-12);
    const bem_panel *ps[2] = {&pq, &pt};
    /* points above, below, beside and far from the panel, in local terms */
    const double loc[][3] = {{0.1, 0.05, 0.3},  {0.0, 0.0, -0.2}, {0.9, 0.4, 0.15},
                             {1.3, -0.2, 0.1},  {0.2, 1.5, 0.0},  {-0.4, 0.1, -0.5},
                             {3.0, 2.0, 1.0},   {0.05, -0.1, 0.12}};
    double worst = 0;
    for (int k = 0; k < 2; k++)
        for (size_t m = 0; m < sizeof loc / sizeof loc[0]; m++) {
            const bem_panel *p = ps[k];
            double x[3];
            for (int c = 0; c < 3; c++)
                x[c] = p->c[c] + loc[m][0] * p->e1[c] + loc[m][1] * p->e2[c] + loc[m][2] * p->n[c];
            double g[3], gb[3];
            double phi = bem_rankine(p, x, 0, g), phib = brute_rankine(p, x, gb);
            double gn = sqrt(gb[0] * gb[0] + gb[1] * gb[1] + gb[2] * gb[2]);
            CHECK_NEAR(phi, phib, 1e-6);
            for (int c = 0; c < 3; c++)
                CHECK(fabs(g[c] - gb[c]) <= 1e-6 * gn);
            worst = fmax(worst, fabs(phi - phib) / phib);
        }
    printf("rankine: worst relative error against quadrature %.2e\n", worst);
    /* the self term is the limit from the fluid side */
    double g[3], gs[3], x[3];
    for (int c = 0; c < 3; c++)
        x[c] = pq.c[c] + 1e-9 * pq.n[c];
    double phi = bem_rankine(&pq, x, 0, g), phis = bem_rankine(&pq, pq.c, 1, gs);
    CHECK_NEAR(phis, phi, 1e-7);
    CHECK_NEAR(gs[0] * pq.n[0] + gs[1] * pq.n[1] + gs[2] * pq.n[2], -2 * M_PI, 1e-12);
    CHECK_NEAR(g[0] * pq.n[0] + g[1] * pq.n[1] + g[2] * pq.n[2], -2 * M_PI, 1e-7);
}

/* ---- the deep-water Green function -------------------------------------------------- */

static double bessel(int n, double x) { return n == 0 ? j0(x) : j1(x); }

/* PV int_0^inf t^m e^{-tY} J_n(tX) / (t - 1) dt by composite Gauss-Legendre,
 * the pole taken out by subtracting the integrand's value at t = 1. */
static double pv_integral(int m, int n, double X, double Y)
{
    static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                 -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                 0.7966664774136267,  0.9602898564975363};
    static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                 0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                 0.2223810344533745, 0.1012285362903763};
    double f1 = exp(-Y) * bessel(n, X), sum = 0;
    int nsub = 40;
    for (int a = 0; a < nsub; a++)
        for (int k = 0; k < 8; k++) {
            double h = 2.0 / nsub, t = h * (a + 0.5 + 0.5 * gx[k]);
            double f = pow(t, m) * exp(-t * Y) * bessel(n, t * X);
            sum += 0.5 * h * gw[k] * (f - f1) / (t - 1);
        }
    double T = 2 + (36 + 3 * log(1 + 1 / Y)) / Y, step = fmin(0.5, 1.0 / fmax(X, 1e-9));
    for (double a = 2; a < T; a += step)
        for (int k = 0; k < 8; k++) {
            double t = a + 0.5 * step * (1 + gx[k]);
            sum += 0.5 * step * gw[k] * pow(t, m) * exp(-t * Y) * bessel(n, t * X) / (t - 1);
        }
    return sum;
}

static void test_green_deep(void)
{
    const double Xs[] = {0, 1e-4, 0.2, 1, 4, 12, 19.5, 30};
    const double Ys[] = {0.05, 0.3, 1, 3, 10, 19, 25};
    double worst_f = 0, worst_g = 0;
    for (size_t a = 0; a < sizeof Xs / sizeof Xs[0]; a++)
        for (size_t b = 0; b < sizeof Ys / sizeof Ys[0]; b++) {
            double X = Xs[a], Y = Ys[b], nu = 0.7;
            double xi[3] = {0.3, -0.2, -0.4 * Y / nu};
            double x[3] = {xi[0] + X / nu, xi[1], -0.6 * Y / nu};
            double complex gw, gr[3];
            double g1[3];
            bem_green_deep(nu, x, xi, &gw, gr);
            double s1 = bem_green_surface_image(x, xi, g1);
            double F = (creal(gw) - s1) / (2 * nu);
            double Fx = (creal(gr[0]) - g1[0]) / (2 * nu * nu);
            double Fy = -(creal(gr[2]) - g1[2]) / (2 * nu * nu);
            double Fr = pv_integral(0, 0, X, Y);
            double Fxr = -pv_integral(1, 1, X, Y), Fyr = -pv_integral(1, 0, X, Y);
            double scale = fmax(fabs(Fr), 1e-2);
            double ef = fabs(F - Fr) / scale;
            double eg = fmax(fabs(Fx - Fxr), fabs(Fy - Fyr)) / fmax(fmax(fabs(Fxr), fabs(Fyr)), 1e-3);
            CHECK(ef < 1e-6);
            CHECK(eg < 1e-6);
            if (!(ef < 1e-6) || !(eg < 1e-6))
                fprintf(stderr, "X %g Y %g: F %.10g ref %.10g, Fx %.10g ref %.10g, Fy %.10g ref "
                        "%.10g\n", X, Y, F, Fr, Fx, Fxr, Fy, Fyr);
            worst_f = fmax(worst_f, ef);
            worst_g = fmax(worst_g, eg);
            /* the imaginary part is -2 pi nu e^{-Y} J0(X) exactly */
            CHECK_NEAR(cimag(gw), -2 * M_PI * nu * exp(-Y) * j0(X), 1e-12);
            CHECK(fabs(cimag(gr[1])) < 1e-15 && fabs(creal(gr[1]) - g1[1]) < 1e-12);
            /* reciprocity G(x, xi) = G(xi, x) */
            double complex gw2;
            bem_green_deep(nu, xi, x, &gw2, NULL);
            CHECK(cabs(gw2 - gw) <= 1e-13 * cabs(gw));
        }
    printf("green_deep: worst relative error of F %.2e, of its gradient %.2e\n", worst_f,
           worst_g);
}

/* ---- the floating hemisphere ---------------------------------------------------------- */

typedef struct hulme_row {
    double ka, mu33, lam33, mu11, lam11;
} hulme_row;

/* Hulme (1982) Tables 1 and 2: mu = A / (rho V), lambda = B / (rho omega V). */
static const hulme_row hulme[] = {
    {0.5, 0.5861, 0.3391, 0.6439, 0.0987},
    {1.0, 0.4284, 0.2484, 0.5740, 0.3535},
    {2.0, 0.3884, 0.1031, 0.2493, 0.3424},
};
enum { NHULME = sizeof hulme / sizeof hulme[0] };

static int solve_hemisphere(hk_mesh *m, const double ref[3], const double *heading, size_t nb,
                            int limits, bem_results **res)
{
    double omega[NHULME];
    for (int k = 0; k < NHULME; k++)
        omega[k] = sqrt(hulme[k].ka * 9.81);
    bem_options o;
    bem_options_init(&o);
    o.omega = omega;
    o.nomega = NHULME;
    o.heading = heading;
    o.nheading = nb;
    o.limits = limits ? BEM_LIMITS : 0;
    memcpy(o.reference, ref, sizeof o.reference);
    hk_error err;
    int rc = bem_solve(m, &o, res, &err);
    if (rc)
        fprintf(stderr, "bem_solve: %s\n", err.msg);
    CHECK(rc == HK_OK);
    return rc;
}

static double hulme_errors(const bem_results *r, double err[NHULME][4], int print, int np)
{
    double rv = 1025 * 2.0 / 3 * M_PI, worst = 0;
    for (int k = 0; k < NHULME; k++) {
        double om = r->omega[k];
        const double *A = r->added_mass + 36 * k, *B = r->damping + 36 * k;
        double v[4] = {A[14] / rv, B[14] / (rv * om), A[0] / rv, B[0] / (rv * om)};
        double ref[4] = {hulme[k].mu33, hulme[k].lam33, hulme[k].mu11, hulme[k].lam11};
        for (int q = 0; q < 4; q++) {
            err[k][q] = fabs(v[q] - ref[q]) / ref[q];
            worst = fmax(worst, err[k][q]);
        }
        if (print)
            printf("hemisphere %4d panels Ka %.1f: mu33 %.4f (%.2f %%) lam33 %.4f (%.2f %%) "
                   "mu11 %.4f (%.2f %%) lam11 %.4f (%.2f %%)\n", np, hulme[k].ka, v[0],
                   100 * err[k][0], v[1], 100 * err[k][1], v[2], 100 * err[k][2], v[3],
                   100 * err[k][3]);
    }
    return worst;
}

static void test_hemisphere(void)
{
    const double origin[3] = {0, 0, 0};
    const double heading[1] = {0};
    hk_mesh *coarse = bem_test_hemisphere(8, 8), *fine = bem_test_hemisphere(16, 16);
    CHECK(coarse && fine);
    if (!coarse || !fine) {
        hk_mesh_free(coarse), hk_mesh_free(fine);
        return;
    }
    bem_panel *pan = NULL;
    hk_error perr;
    CHECK(bem_panels_from_mesh(coarse, origin, &pan, &perr) == HK_OK);
    for (size_t k = 0; pan && k < coarse->np; k++) /* normals out of the body */
        CHECK(pan[k].n[0] * pan[k].c[0] + pan[k].n[1] * pan[k].c[1] + pan[k].n[2] * pan[k].c[2] > 0);
    free(pan);
    bem_results *rc = NULL, *rf = NULL;
    double ec[NHULME][4], ef[NHULME][4];
    if (solve_hemisphere(coarse, origin, heading, 1, 0, &rc) == HK_OK &&
        solve_hemisphere(fine, origin, heading, 1, 1, &rf) == HK_OK) {
        hulme_errors(rc, ec, 1, 4 * 64);
        double worst = hulme_errors(rf, ef, 1, 4 * 256);
        CHECK(worst < 0.02);
        /* the error falls with refinement (heave and surge added mass) */
        for (int k = 0; k < NHULME; k++) {
            CHECK(ef[k][0] < ec[k][0]);
            CHECK(ef[k][2] < ec[k][2]);
        }
        /* limits: surge A(0) = heave A(inf) = M/2 (images), surge A(inf) Hulme 0.2732 */
        double rv = 1025 * 2.0 / 3 * M_PI;
        printf("limits: mu11(0) %.4f mu33(inf) %.4f mu11(inf) %.4f mu33(0) %.4f\n",
               rf->added_mass_zero[0] / rv, rf->added_mass_inf[14] / rv,
               rf->added_mass_inf[0] / rv, rf->added_mass_zero[14] / rv);
        CHECK(rf->has_limits == BEM_LIMITS);
        CHECK_NEAR(rf->added_mass_zero[0] / rv, 0.5, 0.02);
        CHECK_NEAR(rf->added_mass_inf[14] / rv, 0.5, 0.02);
        CHECK_NEAR(rf->added_mass_inf[0] / rv, 0.2732, 0.02);
        /* Haskind = diffraction; energy: B33 = k w |X3|^2 / (2 rho g^2),
         * B11 = k w |X1(0)|^2 / (4 rho g^2) for an axisymmetric body */
        double worst_h = 0, worst_e = 0;
        for (int k = 0; k < NHULME; k++) {
            double om = rf->omega[k], kk = om * om / 9.81, g2 = 9.81 * 9.81;
            const double complex *X = rf->excitation + 6 * k, *H = rf->haskind + 6 * k;
            for (int m = 0; m < 3; m += 2)
                worst_h = fmax(worst_h, cabs(X[m] - H[m]) / cabs(X[m]));
            double b33 = kk * om * pow(cabs(H[2]), 2) / (2 * 1025 * g2);
            double b11 = kk * om * pow(cabs(H[0]), 2) / (4 * 1025 * g2);
            const double *B = rf->damping + 36 * k;
            worst_e = fmax(worst_e, fmax(fabs(b33 - B[14]) / B[14], fabs(b11 - B[0]) / B[0]));
        }
        /* the library's own far-field damping (all headings) */
        double worst_f = 0;
        for (int k = 0; k < NHULME; k++)
            for (int m = 0; m < 3; m++) {
                double b = rf->damping[36 * k + 7 * m];
                worst_f = fmax(worst_f, fabs(rf->damping_far[6 * k + m] - b) / b);
            }
        printf("hemisphere 1024 panels: Haskind vs pressure %.3f %%, energy flux vs B %.3f %% "
               "(the solver's far-field damping %.3f %%)\n", 100 * worst_h, 100 * worst_e,
               100 * worst_f);
        CHECK(worst_f < 0.01);
        CHECK(worst_h < 0.01);
        CHECK(worst_e < 0.01);
    }
    bem_results_free(rc);
    bem_results_free(rf);
    hk_mesh_free(fine);

    /* the whole mesh with no symmetry gives what the quarter gives, at an
     * oblique heading and about a reference point off z = 0 (couplings) */
    const double ref[3] = {0, 0, -0.4};
    const double obl[2] = {30, 120};
    hk_mesh *whole = NULL;
    hk_error err;
    CHECK(hk_mesh_expand(coarse, &whole, &err) == HK_OK);
    bem_results *rq = NULL, *rw = NULL;
    if (whole && solve_hemisphere(coarse, ref, obl, 2, 0, &rq) == HK_OK &&
        solve_hemisphere(whole, ref, obl, 2, 0, &rw) == HK_OK) {
        double dA = 0, dX = 0, asym = 0, scaleA = 0, neg = 0;
        for (int q = 0; q < 36 * NHULME; q++) {
            scaleA = fmax(scaleA, fabs(rq->added_mass[q]));
            dA = fmax(dA, fabs(rq->added_mass[q] - rw->added_mass[q]));
            dA = fmax(dA, fabs(rq->damping[q] - rw->damping[q]));
        }
        for (int q = 0; q < 2 * 6 * NHULME; q++)
            dX = fmax(dX, cabs(rq->excitation[q] - rw->excitation[q]) /
                              fmax(cabs(rw->excitation[q]), 1e3));
        for (int k = 0; k < NHULME; k++) {
            const double *A = rw->added_mass + 36 * k, *B = rw->damping + 36 * k;
            for (int i = 0; i < 6; i++)
                for (int j = 0; j < i; j++) {
                    asym = fmax(asym, fabs(A[i * 6 + j] - A[j * 6 + i]) / scaleA);
                    asym = fmax(asym, fabs(B[i * 6 + j] - B[j * 6 + i]) / scaleA);
                }
            /* B positive semi-definite: the diagonal and the 2 x 2 minors of
             * the coupled pairs (a sphere's are singular: rotation about a
             * point below the centre is a translation, so only noise may be
             * negative) */
            for (int pr = 0; pr < 2; pr++) {
                int a = pr ? 1 : 0, b = pr ? 3 : 4;
                double det = B[a * 7] * B[b * 7] - B[a * 6 + b] * B[b * 6 + a];
                neg = fmin(neg, fmin(B[a * 7], B[b * 7]));
                neg = fmin(neg, det / (B[a * 7] * B[b * 7]) + 1e-6);
            }
        }
        /* far-field damping of every mode with damping, couplings included */
        double worst_ff = 0;
        for (int k = 0; k < NHULME; k++)
            for (int m = 0; m < 5; m++) {
                double b = rw->damping[36 * k + 7 * m], f = rw->damping_far[6 * k + m];
                double fq = rq->damping_far[6 * k + m];
                CHECK(fabs(fq - f) <= 1e-8 * fabs(f) + 1e-12);
                if (b > 1e-3 * rw->damping[36 * k + 14])
                    worst_ff = fmax(worst_ff, fabs(f - b) / b);
            }
        printf("far-field damping (256 panels, reference z = -0.4): largest difference %.3f %%\n",
               100 * worst_ff);
        CHECK(worst_ff < 0.03);
        printf("symmetry: quarter vs whole |dA|,|dB| %.2e (of %.3g), |dX| %.2e; asymmetry of A, B "
               "%.2e; A15 %.4g A51 %.4g\n", dA, scaleA, dX, asym, rw->added_mass[4],
               rw->added_mass[24]);
        CHECK(dA < 1e-8 * scaleA);
        CHECK(dX < 1e-8);
        CHECK(asym < 2e-3);
        CHECK(neg >= 0);
        CHECK(fabs(rw->added_mass[4]) > 1e-3 * scaleA); /* the coupling is really there */
    }
    bem_results_free(rq);
    bem_results_free(rw);
    hk_mesh_free(whole);
    hk_mesh_free(coarse);
}

/* ---- irregular frequencies ------------------------------------------------------- */

/* The first irregular frequencies of the hemisphere without a lid are near
 * Ka = 2.57 (heave) and 3.9 (surge) on this mesh; the interior waterplane
 * equations remove them.  Hulme's values there, interpolated linearly:
 * mu33(2.57) = 0.4005, mu11(3.9) = 0.1622. */
static void test_lid(void)
{
    hk_mesh *m = bem_test_hemisphere(10, 10);
    CHECK(m != NULL);
    if (!m)
        return;
    const double origin[3] = {0, 0, 0}, heading[1] = {0};
    double omega[2] = {sqrt(9.81 * 2.57), sqrt(9.81 * 3.9)};
    bem_results *plain = NULL, *lid = NULL;
    bem_options o;
    bem_options_init(&o);
    o.omega = omega;
    o.nomega = 2;
    o.heading = heading;
    o.nheading = 1;
    o.limits = 0;
    memcpy(o.reference, origin, sizeof o.reference);
    hk_error err;
    CHECK(bem_solve(m, &o, &plain, &err) == HK_OK);
    o.lid = BEM_LID_AUTO;
    CHECK(bem_solve(m, &o, &lid, &err) == HK_OK);
    if (plain && lid) {
        double rv = 1025 * 2.0 / 3 * M_PI;
        double p33 = plain->added_mass[14] / rv, l33 = lid->added_mass[14] / rv;
        double p11 = plain->added_mass[36] / rv, l11 = lid->added_mass[36] / rv;
        printf("lid (%zu points): Ka 2.57 mu33 %.4f (without %.4f, Hulme 0.4005); Ka 3.9 mu11 "
               "%.4f (without %.4f, Hulme 0.1622)\n", lid->nlid, l33, p33, l11, p11);
        CHECK(lid->nlid > 10);
        CHECK_NEAR(l33, 0.4005, 0.02);
        CHECK_NEAR(l11, 0.1622, 0.02);
        CHECK(fabs(p33 - 0.4005) > 0.03 * 0.4005 || fabs(p11 - 0.1622) > 0.03 * 0.1622);
        /* Haskind still agrees (the potential is right, not only the forces) */
        for (int k = 0; k < 2; k++)
            for (int q = 0; q < 3; q += 2) {
                const double complex X = lid->excitation[6 * k + q], H = lid->haskind[6 * k + q];
                CHECK(cabs(X - H) < 0.05 * cabs(X));
            }
    }
    bem_results_free(plain);
    bem_results_free(lid);
    hk_mesh_free(m);
}

/* A mesh that carries its interior waterplane (panels in z = 0, as WAMIT's
 * IRR = 1 meshes do): those panels are not hull, and their centroids serve
 * as the lid points. */
static void test_lid_panels(void)
{
    int nt = 4, np = 4;
    hk_mesh *plain = bem_test_hemisphere(nt, np), *with = bem_test_hemisphere(nt, np);
    CHECK(plain && with);
    if (!plain || !with) {
        hk_mesh_free(plain), hk_mesh_free(with);
        return;
    }
    size_t nv = with->nv, npan = with->np;
    with->v = realloc(with->v, 3 * (nv + 1) * sizeof *with->v);
    with->p = realloc(with->p, 4 * (npan + (size_t)np) * sizeof *with->p);
    CHECK(with->v && with->p);
    if (!with->v || !with->p)
        return;
    with->v[3 * nv] = with->v[3 * nv + 1] = with->v[3 * nv + 2] = 0;
    for (int j = 0; j < np; j++) { /* a fan from the centre to the waterline */
        int64_t *p = with->p + 4 * (npan + (size_t)j);
        int64_t w0 = 1 + (int64_t)(nt - 1) * (np + 1) + j;
        p[0] = (int64_t)nv, p[1] = w0, p[2] = w0 + 1, p[3] = -1;
    }
    with->nv = nv + 1;
    with->np = npan + (size_t)np;
    double omega[1] = {sqrt(9.81)}, heading[1] = {30};
    bem_options o;
    bem_options_init(&o);
    o.omega = omega;
    o.nomega = 1;
    o.heading = heading;
    o.nheading = 1;
    o.limits = 0;
    bem_results *a = NULL, *b = NULL, *c = NULL;
    hk_error err;
    CHECK(bem_solve(plain, &o, &a, &err) == HK_OK);
    CHECK(bem_solve(with, &o, &b, &err) == HK_OK);
    o.lid = BEM_LID_AUTO;
    CHECK(bem_solve(with, &o, &c, &err) == HK_OK);
    if (a && b && c) {
        CHECK(b->npanels == a->npanels && b->nlid_panels == (size_t)np && b->nlid == 0);
        CHECK(c->nlid == (size_t)np);
        double d = 0;
        for (int q = 0; q < 36; q++)
            d = fmax(d, fabs(a->added_mass[q] - b->added_mass[q]));
        CHECK(d == 0);
        CHECK(fabs(c->added_mass[14] - a->added_mass[14]) < 0.01 * a->added_mass[14]);
    }
    bem_results_free(a);
    bem_results_free(b);
    bem_results_free(c);
    hk_mesh_free(plain);
    hk_mesh_free(with);
}

/* ---- finite depth ------------------------------------------------------------------ */
#ifdef BEM_HAVE_FINITE

/* The solver's finite-depth path (sea-bed image, depth profile of the
 * incident wave) with the finite-depth Green function: deep enough water
 * gives the deep-water result; in shallow water the identities hold. */
static void test_finite_depth(void)
{
    hk_mesh *m = bem_test_hemisphere(8, 8);
    CHECK(m != NULL);
    if (!m)
        return;
    const double origin[3] = {0, 0, 0}, heading[1] = {0};
    double omega[2] = {sqrt(9.81 * 0.5), sqrt(9.81 * 1.0)};
    bem_results *deep = NULL, *h20 = NULL, *h15 = NULL;
    bem_options o;
    bem_options_init(&o);
    o.omega = omega;
    o.nomega = 2;
    o.heading = heading;
    o.nheading = 1;
    o.limits = 0;
    memcpy(o.reference, origin, sizeof o.reference);
    hk_error err;
    CHECK(bem_solve(m, &o, &deep, &err) == HK_OK);
    o.depth = 20;
    int rc = bem_solve(m, &o, &h20, &err);
    if (rc)
        fprintf(stderr, "depth 20: %s\n", err.msg);
    CHECK(rc == HK_OK);
    o.depth = 1.5;
    rc = bem_solve(m, &o, &h15, &err);
    if (rc)
        fprintf(stderr, "depth 1.5: %s\n", err.msg);
    CHECK(rc == HK_OK);
    if (deep && h20 && h15) {
        double d = 0, worst_h = 0, worst_e = 0;
        for (int k = 0; k < 2; k++) {
            for (int q = 0; q < 36; q += 7) {
                double a = deep->added_mass[36 * k + q], b = deep->damping[36 * k + q];
                if (fabs(a) > 1e3)
                    d = fmax(d, fabs(h20->added_mass[36 * k + q] - a) / fabs(a));
                if (fabs(b) > 1e3)
                    d = fmax(d, fabs(h20->damping[36 * k + q] - b) / fabs(b));
            }
            /* shallow: Haskind, and B33 = k |X3|^2 / (4 rho g cg) */
            double om = omega[k], h = 1.5, kk = bem_wavenumber(om, 9.81, h);
            double cg = 0.5 * om / kk * (1 + 2 * kk * h / sinh(2 * kk * h));
            const double complex *X = h15->excitation + 6 * k, *H = h15->haskind + 6 * k;
            for (int q = 0; q < 3; q += 2)
                worst_h = fmax(worst_h, cabs(X[q] - H[q]) / cabs(X[q]));
            double b33 = kk * pow(cabs(H[2]), 2) / (4 * 1025 * 9.81 * cg);
            worst_e = fmax(worst_e, fabs(b33 - h15->damping[36 * k + 14]) / h15->damping[36 * k + 14]);
        }
        printf("finite depth: h = 20 a against deep water %.2e; h = 1.5 a: Haskind %.3f %%, "
               "energy %.3f %%; mu33(Ka 1) %.4f\n", d, 100 * worst_h, 100 * worst_e,
               h15->added_mass[36 + 14] / (1025 * 2.0 / 3 * M_PI));
        CHECK(d < 2e-3);
        CHECK(worst_h < 0.02);
        CHECK(worst_e < 0.02);
    }
    bem_results_free(deep);
    bem_results_free(h20);
    bem_results_free(h15);
    /* below the sea bed */
    o.depth = 0.5;
    CHECK(bem_solve(m, &o, &deep, &err) == HK_EINVAL && strstr(err.msg, "below the sea bed"));
    hk_mesh_free(m);
}
#endif

/* ---- bad input ------------------------------------------------------------------------- */

static void test_bad_input(void)
{
    hk_mesh *m = bem_test_hemisphere(2, 2);
    CHECK(m != NULL);
    if (!m)
        return;
    double omega[1] = {1.0};
    bem_options o;
    bem_options_init(&o);
    o.omega = omega;
    o.nomega = 1;
    bem_results *r = NULL;
    hk_error err;
    m->v[3 * 2 + 2] = 0.5; /* a vertex above water */
    CHECK(bem_solve(m, &o, &r, &err) == HK_EINVAL && strstr(err.msg, "above the free surface"));
    m->v[3 * 2 + 2] = -0.5;
    omega[0] = -1;
    CHECK(bem_solve(m, &o, &r, &err) == HK_EINVAL && strstr(err.msg, "frequenc"));
    omega[0] = 1;
    o.reference[1] = 0.5; /* off the symmetry plane y = 0 */
    CHECK(bem_solve(m, &o, &r, &err) == HK_EINVAL && strstr(err.msg, "symmetry plane"));
    o.reference[1] = 0;
    o.lid = 7; /* not a lid mode */
    CHECK(bem_solve(m, &o, &r, &err) == HK_EINVAL && strstr(err.msg, "lid 7"));
    o.lid = BEM_LID_OFF;
    m->p[4] = m->p[5]; /* a panel of zero area */
    m->p[6] = m->p[5];
    CHECK(bem_solve(m, &o, &r, &err) == HK_EINVAL && strstr(err.msg, "zero area"));
    CHECK(r == NULL);
    hk_mesh_free(m);
}

/* ---- the dense solves (dense.c) ------------------------------------------------- */

static double complex random_entry(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    double a = (*state >> 8) / 16777216.0 - 0.5;
    *state = *state * 1103515245u + 12345u;
    double b = (*state >> 8) / 16777216.0 - 0.5;
    return a + I * b;
}

/* max |x - y| / max |y| over n x ncol (leading dimensions ldx, ldy) */
static double max_rel(const double complex *x, size_t ldx, const double complex *y, size_t ldy,
                      size_t n, size_t ncol)
{
    double d = 0, m = 0;
    for (size_t c = 0; c < ncol; c++)
        for (size_t i = 0; i < n; i++) {
            d = fmax(d, cabs(x[i + c * ldx] - y[i + c * ldy]));
            m = fmax(m, cabs(y[i + c * ldy]));
        }
    return d / m;
}

/* m x n matrix (m >= n): random, plus 4 on the diagonal; with near = 1 its
 * column 1 is column 0 plus 1e-10 of noise (condition about 1e10, beyond
 * single precision's refinement) */
static double complex *dense_matrix(size_t m, size_t n, int near, unsigned seed)
{
    double complex *a = malloc(m * n * sizeof *a);
    if (!a)
        return NULL;
    for (size_t i = 0; i < m * n; i++)
        a[i] = random_entry(&seed);
    for (size_t i = 0; i < n; i++)
        a[i + i * m] += 4.0;
    for (size_t i = 0; near && i < m; i++)
        a[i + m] = a[i] + 1e-10 * random_entry(&seed);
    return a;
}

static void test_dense_one(size_t m, size_t n, int near)
{
    const size_t ncol = 3;
    double complex *a = dense_matrix(m, n, near, 7u + (unsigned)m), *a2 = dense_matrix(m, n, near, 7u + (unsigned)m);
    double complex *b = malloc(m * ncol * sizeof *b), *b2 = malloc(m * ncol * sizeof *b2);
    CHECK(a && a2 && b && b2);
    if (!a || !a2 || !b || !b2)
        goto done;
    unsigned seed = 99;
    for (size_t i = 0; i < m * ncol; i++)
        b[i] = b2[i] = random_entry(&seed);
    double rcond = -1;
    int refined = -1;
    hk_error err;
    bem_dense_work *w = NULL;
    CHECK(bem_dense_work_new(m, n, ncol, &w, &err) == HK_OK);
    int rc = m > n ? bem_dense_lsq(m, n, ncol, a, m, b, m, w, &rcond, &refined, &err)
                   : bem_dense_lu(n, ncol, a, m, b, m, w, &rcond, &refined, &err);
    CHECK(rc == HK_OK);
    /* a system bigger than the workspace is refused, not overrun */
    double rc2 = -1;
    int ref2 = -1;
    CHECK(bem_dense_lu(n + 1, ncol, a, m, b, m, w, &rc2, &ref2, &err) == HK_EINVAL && rc2 == 0);
    bem_dense_work_free(w);
    /* the reference: LAPACK in double precision */
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    CHECK(ipiv != NULL);
    if (!ipiv)
        goto done;
    if (m > n)
        CHECK(LAPACKE_zgels(LAPACK_COL_MAJOR, 'N', (lapack_int)m, (lapack_int)n, (lapack_int)ncol,
                            a2, (lapack_int)m, b2, (lapack_int)m) == 0);
    else
        CHECK(LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)ncol, a2, (lapack_int)m,
                            ipiv, b2, (lapack_int)m) == 0);
    free(ipiv);
    double d = max_rel(b, m, b2, m, n, ncol);
    printf("dense %s %zu x %zu%s: refined %d, rcond %.2g, against double precision %.2g\n",
           m > n ? "least squares" : "LU", m, n, near ? " (condition ~1e10)" : "", refined, rcond,
           d);
    CHECK(refined == !near);
    CHECK(near ? rcond < 1e-8 : rcond > 1e-4);
    CHECK(d < (near ? 1e-4 : 1e-12));
done:
    free(a);
    free(a2);
    free(b);
    free(b2);
}

static void test_dense(void)
{
    test_dense_one(120, 120, 0);
    test_dense_one(150, 120, 0);
    test_dense_one(120, 120, 1);
    test_dense_one(150, 120, 1);
}

int main(void)
{
    test_rankine();
    test_green_deep();
    test_bad_input();
    test_hemisphere();
    test_lid();
    test_lid_panels();
    test_dense();
#ifdef BEM_HAVE_FINITE
    test_finite_depth();
#endif
    return check_summary("test_bem");
}
