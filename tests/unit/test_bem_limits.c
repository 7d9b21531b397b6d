/* test_bem_limits.c -- the zero- and infinite-frequency limits in finite
 * depth (lib/bem/limits.c, share/doc/bem.md "Limits in finite depth"): the
 * two forms of the limit Green functions against each other and against a
 * long image sum, their boundary conditions and symmetry; on the floating
 * hemisphere the limits against deep water for a deep sea bed, and against
 * the finite-depth solver at small and large nu h. */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bem.h"
#include "bem_testmesh.h"
#include "bem_internal.h"
#include "check.h"
#include "green.h"

/* ---- the Green functions ------------------------------------------------------ */

/* G - 1/r - s/r1 - 1/r_b by the plain image sum over |m| <= N (zero
 * frequency: each image m != 0 less 1/(2h|m|)); for the alternating sum the
 * mean of the partial sums to N and N + 1. */
static double image_sum(int infinite, double h, const double x[3], const double xi[3], int N)
{
    double R2 = (x[0] - xi[0]) * (x[0] - xi[0]) + (x[1] - xi[1]) * (x[1] - xi[1]);
    double s = infinite ? -1.0 : 1.0, sum = 0, last = 0;
    for (int m = -N - 1; m <= N + 1; m++) {
        double w = (m % 2) && infinite ? -1.0 : 1.0, t = 0;
        double d1 = x[2] - xi[2] - 2 * h * m, d2 = x[2] + xi[2] - 2 * h * m;
        if (m != 0)
            t += w / sqrt(R2 + d1 * d1) - (infinite ? 0 : 1.0 / (2 * h * abs(m)));
        if (m != 0 && m != -1)
            t += s * w / sqrt(R2 + d2 * d2);
        if (m != 0 && !infinite)
            t -= s / (2 * h * abs(m));
        if (abs(m) <= N)
            sum += t;
        else
            last += t;
    }
    return infinite ? sum + 0.5 * last : sum;
}

static void test_green(void)
{
    const double h = 2.0;
    double worst_forms = 0, worst_grad = 0, worst_images = 0, worst_bc = 0, worst_sym = 0;
    static const double pts[][6] = {
        {0.3, -0.2, -0.1, 0.0, 0.0, -0.4},  {1.0, 0.5, -1.9, 0.2, 0.1, -0.05},
        {1.6, -0.9, -1.0, 0.0, 0.0, -1.0},  {-2.5, 0.4, -0.01, 0.1, 0.0, -1.99},
        {0.9, 1.3, -0.6, -0.3, 0.2, -1.5},  {3.0, 1.0, -1.2, 0.0, 0.0, -0.7},
    };
    for (int inf = 0; inf <= 1; inf++) {
        bem_limit_green g;
        bem_limit_green_init(&g, inf, h);
        for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
            const double *x = pts[k], *xi = pts[k] + 3;
            double gx0[3], gi0[3], gx1[3], gi1[3];
            double v0 = bem_limit_green_eval(&g, x, xi, 0, gx0, gi0);
            double v1 = bem_limit_green_eval(&g, x, xi, 1, gx1, gi1);
            double R = hypot(x[0] - xi[0], x[1] - xi[1]);
            if (R < 2.2 * h) { /* the multipole form holds where rho < 12 h */
                worst_forms = fmax(worst_forms, fabs(v0 - v1) * h);
                for (int c = 0; c < 3; c++)
                    worst_grad = fmax(worst_grad, fmax(fabs(gx0[c] - gx1[c]),
                                                       fabs(gi0[c] - gi1[c])) * h * h);
            }
            double vi = image_sum(inf, h, x, xi, 20000);
            double vd = bem_limit_green_eval(&g, x, xi, -1, gx0, gi0);
            worst_images = fmax(worst_images, fabs(vd - vi) * h);
            /* symmetry: G(x; xi) = G(xi; x), grad_xi from the swapped call */
            double gs[3], gsi[3];
            double vs = bem_limit_green_eval(&g, xi, x, -1, gs, gsi);
            worst_sym = fmax(worst_sym, fabs(vs - vd) * h);
            for (int c = 0; c < 3; c++)
                worst_sym = fmax(worst_sym, fabs(gs[c] - gi0[c]) * h * h);
        }
        /* boundary conditions of the whole G at z = 0 and z = -h */
        for (int k = 0; k < 5; k++) {
            double xi[3] = {0.1 * k, -0.2, -0.3 - 0.35 * k}, gx[3], gi[3];
            for (int wall = 0; wall < 2; wall++) {
                double x[3] = {0.4 + 0.7 * k, 0.3, wall ? -h : 0.0};
                double v = bem_limit_green_eval(&g, x, xi, -1, gx, gi);
                double R2 = (x[0] - xi[0]) * (x[0] - xi[0]) + (x[1] - xi[1]) * (x[1] - xi[1]);
                double z[3] = {x[2] - xi[2], x[2] + xi[2], x[2] + xi[2] + 2 * h};
                double w[3] = {1.0, inf ? -1.0 : 1.0, 1.0}, gv = v, gz = gx[2];
                for (int q = 0; q < 3; q++) {
                    double r = sqrt(R2 + z[q] * z[q]);
                    gv += w[q] / r;
                    gz -= w[q] * z[q] / (r * r * r);
                }
                /* phi = 0 on z = 0 at infinity, else dG/dz = 0 */
                worst_bc = fmax(worst_bc, (inf && !wall ? fabs(gv) * h : fabs(gz) * h * h));
            }
        }
    }
    printf("limit Green functions (h = %g): forms %.1e, gradients %.1e, image sum %.1e, "
           "walls %.1e, symmetry %.1e\n", h, worst_forms, worst_grad, worst_images, worst_bc,
           worst_sym);
    CHECK(worst_forms < 1e-12);
    CHECK(worst_grad < 1e-12);
    CHECK(worst_images < 1e-8);
    CHECK(worst_bc < 1e-12);
    CHECK(worst_sym < 1e-13);
}

/* ---- the floating hemisphere -------------------------------------------------- */

static bem_results *solve(const hk_mesh *m, double depth, const double *omega, size_t nw,
                          int limits, double layer[36], double flux[6])
{
    bem_options o;
    bem_options_init(&o);
    o.g = 9.81;
    o.depth = depth;
    o.omega = omega;
    o.nomega = nw;
    o.limits = limits;
    o.lid = BEM_LID_OFF;
    bem_results *r = NULL;
    hk_error err;
    int rc = layer ? bem_solve_layer(m, &o, &r, layer, flux, &err) : bem_solve(m, &o, &r, &err);
    if (rc)
        fprintf(stderr, "bem_solve: %s\n", err.msg);
    CHECK(rc == HK_OK);
    return rc ? NULL : r;
}

static const double rho_v = 1025 * 2.0 / 3 * M_PI; /* rho V of the unit hemisphere */

/* h = 20 a: the limits of deep water (surge at 0, surge and heave at
 * infinity); heave at 0 is infinite, its layer value near the deep one. */
static void test_deep_bed(const hk_mesh *m)
{
    double layer[36], q[6];
    bem_results *deep = solve(m, INFINITY, NULL, 0, BEM_LIMITS, NULL, NULL);
    bem_results *fd = solve(m, 20.0, NULL, 0, BEM_LIMITS, layer, q);
    if (!deep || !fd)
        goto done;
    printf("h = 20a: mu11(0) %.5f (deep %.5f), mu11(inf) %.5f (%.5f), mu33(inf) %.5f (%.5f), "
           "layer mu33(0) %.5f (deep %.5f), Q3 %.5f\n", fd->added_mass_zero[0] / rho_v,
           deep->added_mass_zero[0] / rho_v, fd->added_mass_inf[0] / rho_v,
           deep->added_mass_inf[0] / rho_v, fd->added_mass_inf[14] / rho_v,
           deep->added_mass_inf[14] / rho_v, layer[14] / rho_v,
           deep->added_mass_zero[14] / rho_v, q[2]);
    CHECK(fd->has_limits == BEM_LIMITS);
    CHECK_NEAR(fd->added_mass_zero[0], deep->added_mass_zero[0], 1e-3);
    CHECK_NEAR(fd->added_mass_inf[0], deep->added_mass_inf[0], 1e-3);
    CHECK_NEAR(fd->added_mass_inf[14], deep->added_mass_inf[14], 1e-3);
    CHECK_NEAR(layer[14], deep->added_mass_zero[14], 0.05);
    CHECK(isinf(fd->added_mass_zero[14]) && fd->added_mass_zero[14] > 0);
    CHECK(isfinite(fd->added_mass_zero[0]) && isfinite(fd->added_mass_zero[28]));
    /* the waterplane: pi a^2 drawn in by heave (n3 = -1 on the bottom) */
    CHECK_NEAR(q[2], -M_PI, 0.03);
    CHECK(q[0] == 0 && q[1] == 0 && q[3] == 0 && q[4] == 0 && q[5] == 0);
    /* the layer's values need a finite depth */
    bem_options o;
    bem_options_init(&o);
    bem_results *r = NULL;
    hk_error err;
    CHECK(bem_solve_layer(m, &o, &r, layer, q, &err) == HK_EINVAL && r == NULL);
done:
    bem_results_free(deep);
    bem_results_free(fd);
}

/* h = 1.5 a: the finite-depth solver at small nu h against the layer
 * (surge directly; heave through its logarithm), and at large nu h the
 * depth effect on A against that of the limit at infinity. */
static void test_shallow(const hk_mesh *m)
{
    const double h = 1.5, g = 9.81;
    double layer[36], q[6];
    static const double nuh_low[] = {1e-6, 1e-5, 1e-4}, nuh_high[] = {5, 10, 20};
    double om_low[3], om_high[3];
    for (int k = 0; k < 3; k++) {
        om_low[k] = sqrt(nuh_low[k] * g / h);
        om_high[k] = sqrt(nuh_high[k] * g / h);
    }
    bem_results *lo = solve(m, h, om_low, 3, BEM_LIMITS, layer, q);
    bem_results *hi = solve(m, h, om_high, 3, 0, NULL, NULL);
    bem_results *hid = solve(m, INFINITY, om_high, 3, BEM_LIMITS, NULL, NULL);
    if (!lo || !hi || !hid)
        goto done;
    double a_log = 1025 * q[2] * q[2] / (2 * M_PI * h), e11 = 0, e33 = 0, eb = 0;
    for (int k = 0; k < 3; k++) {
        double w = om_low[k], kk = bem_wavenumber(w, g, h);
        const double *A = lo->added_mass + 36 * k, *B = lo->damping + 36 * k;
        double a33 = layer[14] - a_log * log(2 * kk * h), b33 = 1025 * w * q[2] * q[2] / (4 * h);
        printf("h = 1.5a, nu h %.0e: mu11 %.5f (layer %.5f), mu33 %.5f (asymptote %.5f), "
               "B33 / (rho V omega) %.5f (%.5f)\n", nuh_low[k], A[0] / rho_v,
               layer[0] / rho_v, A[14] / rho_v, a33 / rho_v, B[14] / (rho_v * w),
               b33 / (rho_v * w));
        e11 = fmax(e11, fabs(A[0] - layer[0]) / layer[0]);
        e33 = fmax(e33, fabs(A[14] - a33) / a33);
        eb = fmax(eb, fabs(B[14] - b33) / b33);
    }
    CHECK(e11 < 1e-3);
    CHECK(e33 < 1e-3);
    CHECK(eb < 1e-3);
    /* A(omega) - A(inf) falls like 1/nu in both depths, so the sea bed's
     * effect does too: extrapolated from nu h = 10 and 20 it must be the
     * limits' (within the 1/nu^2 rest and the panels' resolution of the
     * short waves) */
    for (int j = 0; j <= 14; j += 14) { /* surge, heave */
        double d10 = hi->added_mass[36 + j] - hid->added_mass[36 + j];
        double d20 = hi->added_mass[72 + j] - hid->added_mass[72 + j];
        double dinf = lo->added_mass_inf[j] - hid->added_mass_inf[j];
        CHECK(fabs(d20 - dinf) < fabs(d10 - dinf)); /* approaches */
        CHECK(fabs(2 * d20 - d10 - dinf) < 0.1 * fabs(dinf));
    }
    for (int k = 0; k < 3; k++) {
        const double *A = hi->added_mass + 36 * k, *Ad = hid->added_mass + 36 * k;
        printf("h = 1.5a, nu h %g: sea-bed effect mu11 %.5f mu33 %.5f; at infinity %.5f %.5f\n",
               nuh_high[k], (A[0] - Ad[0]) / rho_v, (A[14] - Ad[14]) / rho_v,
               (lo->added_mass_inf[0] - hid->added_mass_inf[0]) / rho_v,
               (lo->added_mass_inf[14] - hid->added_mass_inf[14]) / rho_v);
    }
done:
    bem_results_free(lo);
    bem_results_free(hi);
    bem_results_free(hid);
}

/* One limit asked for, one solved: the same numbers as with both, the
 * other limit neither solved nor written; an unknown bit refused. */
static void test_one_limit(const hk_mesh *m)
{
    bem_results *both = solve(m, 20.0, NULL, 0, BEM_LIMITS, NULL, NULL);
    bem_results *inf = solve(m, 20.0, NULL, 0, BEM_LIMIT_INF, NULL, NULL);
    bem_results *zero = solve(m, 20.0, NULL, 0, BEM_LIMIT_ZERO, NULL, NULL);
    if (both && inf && zero) {
        CHECK(inf->has_limits == BEM_LIMIT_INF && zero->has_limits == BEM_LIMIT_ZERO);
        CHECK(inf->nfactored == inf->nsystems && zero->nfactored == zero->nsystems);
        CHECK(both->nfactored == 2 * both->nsystems);
        CHECK(memcmp(inf->added_mass_inf, both->added_mass_inf, sizeof inf->added_mass_inf) == 0);
        CHECK(memcmp(zero->added_mass_zero, both->added_mass_zero,
                     sizeof zero->added_mass_zero) == 0);
        hdb_set *set = NULL;
        hk_error err;
        bem_options o;
        bem_options_init(&o);
        CHECK(hdb_set_new(&set, &err) == HK_OK);
        CHECK(set && bem_put_records(set, inf, &o, NULL, &err) == HK_OK);
        CHECK(set && hdb_set_find(set, "hydro/added_mass_inf") != NULL);
        CHECK(set && hdb_set_find(set, "hydro/added_mass_zero") == NULL);
        hdb_set_free(set);
        o.limits = 4;
        o.depth = 20.0;
        bem_results *r = NULL;
        CHECK(bem_solve(m, &o, &r, &err) == HK_EINVAL && strstr(err.msg, "limits = 4"));
        bem_results_free(r);
    }
    bem_results_free(both);
    bem_results_free(inf);
    bem_results_free(zero);
}

int main(void)
{
    test_green();
    hk_mesh *m = bem_test_hemisphere(8, 8);
    CHECK(m != NULL);
    if (m) {
        test_deep_bed(m);
        test_shallow(m);
        test_one_limit(m);
    }
    hk_mesh_free(m);
    return check_summary("test_bem_limits");
}
