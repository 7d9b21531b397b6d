/* test_bem_verify.c -- lib/bem against closed forms that are not in
 * test_bem.c:
 *
 * - the irregular frequencies of a rectangular box barge (L x B x T): the
 *   interior Dirichlet problem under the waterplane has the eigenvalues
 *   nu = omega^2 / g = kappa coth(kappa T), kappa^2 = (m pi / L)^2 + (n pi / B)^2,
 *   m, n >= 1 (the mode sin(m pi x / L) sin(n pi y / B) of the interior);
 *   the (1, 1) mode is even about both midplanes, so it shows in heave.
 *   Without the lid A33 and B33 have a narrow spike next to it; with the
 *   lid they are smooth there.  The measure: the largest second difference
 *   of A33 and of B33 over a uniform scan of omega, relative to their mean
 *   size.
 * - the deep-water Green function by its table against the direct
 *   evaluation (bem_green_deep_tabulated against bem_green_deep), and a
 *   hemisphere solved with it against Hulme (1982). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bem.h"
#include "bem_testmesh.h"
#include "bem_internal.h"
#include "check.h"
#include "green.h"
#include "mesh.h"

/* ---- a quarter box barge ------------------------------------------------------- */

/* Largest second difference of v[stride * k] over k, relative to the mean |v|. */
static double roughness(const double *v, size_t stride, size_t n)
{
    double worst = 0, mean = 0;
    for (size_t k = 0; k < n; k++)
        mean += fabs(v[stride * k]) / (double)n;
    for (size_t k = 1; k + 1 < n; k++)
        worst = fmax(worst, fabs(v[stride * (k - 1)] - 2 * v[stride * k] + v[stride * (k + 1)]));
    return worst / mean;
}

static void test_box_irregular(void)
{
    const double L = 2.0, B = 1.0, T = 0.5, g = 9.81;
    double kappa = M_PI * sqrt(1 / (L * L) + 1 / (B * B));
    double w_irr = sqrt(g * kappa / tanh(kappa * T));
    hk_mesh *m = bem_test_box(L, B, T, 10, 5, 5);
    CHECK(m != NULL);
    if (!m)
        return;
    enum { NW = 17 };
    double omega[NW];
    for (int k = 0; k < NW; k++)
        omega[k] = w_irr - 0.2 + 0.025 * k;
    const double heading[1] = {0}, origin[3] = {0, 0, 0};
    bem_options o;
    bem_options_init(&o);
    o.g = g;
    o.omega = omega;
    o.nomega = NW;
    o.heading = heading;
    o.nheading = 1;
    o.limits = 0;
    memcpy(o.reference, origin, sizeof o.reference);
    bem_results *plain = NULL, *lid = NULL;
    hk_error err;
    int rc = bem_solve(m, &o, &plain, &err);
    if (rc)
        fprintf(stderr, "bem_solve: %s\n", err.msg);
    CHECK(rc == HK_OK);
    o.lid = BEM_LID_AUTO;
    rc = bem_solve(m, &o, &lid, &err);
    if (rc)
        fprintf(stderr, "bem_solve (lid): %s\n", err.msg);
    CHECK(rc == HK_OK);
    if (plain && lid) {
        double ra_p = roughness(plain->added_mass + 14, 36, NW);
        double rb_p = roughness(plain->damping + 14, 36, NW);
        double ra_l = roughness(lid->added_mass + 14, 36, NW);
        double rb_l = roughness(lid->damping + 14, 36, NW);
        /* where the spike is: the frequency of the largest |A33 - its lid value| */
        int at = 0;
        for (int k = 0; k < NW; k++)
            if (fabs(plain->added_mass[36 * k + 14] - lid->added_mass[36 * k + 14]) >
                fabs(plain->added_mass[36 * at + 14] - lid->added_mass[36 * at + 14]))
                at = k;
        printf("box %g x %g x %g (%zu stored panels), first irregular frequency %.4f rad/s:\n"
               "  second differences of A33, B33 / mean: %.3g, %.3g without the lid, %.3g, %.3g "
               "with it (%zu points); largest lid effect at %.4f rad/s\n",
               L, B, T, plain->npanels, w_irr, ra_p, rb_p, ra_l, rb_l, lid->nlid, omega[at]);
        CHECK(lid->nlid > 10);
        CHECK(lid->lid_from == BEM_LID_MARGIN * lid->irregular_bound);
        CHECK(lid->lid_from < omega[0] && lid->nlid_used == NW);
        CHECK(plain->nlid_used == 0 && isinf(plain->lid_from));
        CHECK(fmax(ra_p, rb_p) > 0.5);      /* a spike without the lid */
        CHECK(ra_l < 0.01 && rb_l < 0.01);  /* none with it */
        CHECK(fmax(ra_l, rb_l) < 0.01 * fmax(ra_p, rb_p));
        CHECK(fabs(omega[at] - w_irr) < 0.1); /* the spike is where the closed form says */
        for (int k = 0; k < NW; k++) {
            CHECK(lid->added_mass[36 * k + 14] > 0);
            CHECK(lid->damping[36 * k + 14] > 0);
        }
    }
    bem_results_free(plain);
    bem_results_free(lid);
    hk_mesh_free(m);
}

/* The lower bound on the first irregular frequency (lid.c) against the
 * closed form of boxes, omega^2 = g kappa coth(kappa T), kappa = pi
 * sqrt(1/L^2 + 1/B^2): below it always; within 3 % for a deep square box,
 * where the Faber-Krahn inequality is nearly an equality; and the lid
 * of the automatic choice at every frequency of the box barge's sweep. */
static double box_bound(double L, double B, double T, double g)
{
    hk_mesh *m = bem_test_box(L, B, T, 8, 4, 4);
    bem_panel *p = NULL;
    hk_error err;
    const double origin[3] = {0, 0, 0};
    double bound = -1;
    if (m && bem_panels_from_mesh(m, origin, &p, &err) == HK_OK)
        bound = bem_irregular_bound(p, m->np, (1 + (m->isx != 0)) * (1 + (m->isy != 0)), g);
    free(p);
    hk_mesh_free(m);
    return bound;
}

static void test_irregular_bound(void)
{
    const double g = 9.81, j01 = 2.404825557695773;
    const double box[][3] = {{2, 1, 0.5}, {1, 1, 3}, {10, 1, 0.2}, {310, 47, 19}};
    for (int b = 0; b < 4; b++) {
        double L = box[b][0], B = box[b][1], T = box[b][2];
        double kappa = M_PI * sqrt(1 / (L * L) + 1 / (B * B));
        double w_irr = sqrt(g * kappa / tanh(kappa * T));
        double bound = box_bound(L, B, T, g);
        printf("box %g x %g x %g: first irregular frequency %.4f rad/s, bound %.4f (%.3f of it)\n",
               L, B, T, w_irr, bound, bound / w_irr);
        CHECK(bound > 0 && bound < w_irr);
        CHECK_NEAR(bound, sqrt(g * j01 * sqrt(M_PI / (L * B))), 1e-9 * bound);
        if (b == 1)
            CHECK(bound > 0.97 * w_irr);
    }
}

/* ---- the deep-water table ------------------------------------------------------ */

static void test_deep_table(void)
{
    bem_green_deep_tab *t = NULL;
    hk_error err;
    CHECK(bem_green_deep_tab_new(&t, &err) == HK_OK);
    if (!t)
        return;
    /* points spread over 0.005 < rho0 < 30, uniformly in log rho0 (the
     * table's levels and both sides of them), with nu = 0.3; the errors
     * relative to 1 + |ln rho0| (F) and 1 + 1/rho0 (its gradient), the
     * sizes of the singular terms */
    double nu = 0.3, worst_g = 0, worst_d = 0;
    unsigned s = 12345;
    for (int k = 0; k < 4000; k++) {
        s = s * 1103515245u + 12345u;
        double r0 = 0.005 * pow(6000.0, ((s >> 8) & 0xffff) / 65536.0);
        s = s * 1103515245u + 12345u;
        double th = 0.5 * M_PI * ((s >> 8) & 0xffff) / 65536.0;
        double X = r0 * sin(th), Y = r0 * cos(th);
        double x[3] = {X / nu, 0.3 * X / nu, -0.4 * Y / nu}, xi[3] = {0, 0.3 * X / nu, -0.6 * Y / nu};
        x[0] = X / nu; /* R = X / nu along x */
        double complex ga, gb, da[3], db[3];
        bem_green_deep(nu, x, xi, &ga, da);
        bem_green_deep_tabulated(t, nu, x, xi, &gb, db);
        /* in units of the wave term's scale 2 nu (and 2 nu^2 for the gradient) */
        worst_g = fmax(worst_g, cabs(ga - gb) / (2 * nu) / (1 + fabs(log(r0))));
        for (int c = 0; c < 3; c++)
            worst_d = fmax(worst_d, cabs(da[c] - db[c]) / (2 * nu * nu) / (1 + 1 / r0));
    }
    printf("deep-water table against the direct evaluation: F within %.2g, gradient %.2g\n",
           worst_g, worst_d);
    CHECK(worst_g < 1e-7);
    CHECK(worst_d < 1.5e-6);
    double complex gn, dn[3], gd, dd[3];
    const double x[3] = {3, 1, -0.5}, xi[3] = {-1, 0, -1};
    bem_green_deep_tabulated(NULL, nu, x, xi, &gn, dn); /* no table: the direct one */
    bem_green_deep(nu, x, xi, &gd, dd);
    CHECK(gn == gd && dn[2] == dd[2]);
    bem_green_deep_tab_free(t);
    bem_green_deep_tab_free(NULL);
}

/* ---- the solver with the table --------------------------------------------------- */

/* A hemisphere big enough (336 stored panels, 4.5e5 pairs per image) that
 * the solver takes the deep-water table: Hulme (1982) at Ka = 1 and 2,
 * mu33 = 0.4284, 0.3884 and mu11 = 0.5740, 0.2493, within 1 % (the
 * direct evaluation gives 0.1-0.4 % on the 256-panel mesh of test_bem). */
static void test_table_hemisphere(void)
{
    hk_mesh *m = bem_test_hemisphere(14, 24);
    CHECK(m != NULL);
    if (!m)
        return;
    double omega[2] = {sqrt(9.81 * 1.0), sqrt(9.81 * 2.0)}, heading[1] = {0}, origin[3] = {0};
    const double mu33[2] = {0.4284, 0.3884}, mu11[2] = {0.5740, 0.2493};
    bem_options o;
    bem_options_init(&o);
    o.omega = omega;
    o.nomega = 2;
    o.heading = heading;
    o.nheading = 1;
    o.limits = 0;
    o.lid = BEM_LID_AUTO;
    memcpy(o.reference, origin, sizeof o.reference);
    bem_results *r = NULL;
    hk_error err;
    int rc = bem_solve(m, &o, &r, &err);
    if (rc)
        fprintf(stderr, "bem_solve: %s\n", err.msg);
    CHECK(rc == HK_OK);
    if (r) {
        double rv = 1025 * 2.0 / 3 * M_PI;
        CHECK(r->npanels == 336);
        for (int k = 0; k < 2; k++) {
            double a33 = r->added_mass[36 * k + 14] / rv, a11 = r->added_mass[36 * k] / rv;
            printf("hemisphere 336 stored panels (the table), Ka %.0f: mu33 %.4f (Hulme %.4f), "
                   "mu11 %.4f (Hulme %.4f)\n", omega[k] * omega[k] / 9.81, a33, mu33[k], a11,
                   mu11[k]);
            CHECK(fabs(a33 - mu33[k]) < 0.01 * mu33[k]);
            CHECK(fabs(a11 - mu11[k]) < 0.01 * mu11[k]);
            for (int q = 0; q < 3; q += 2) /* Haskind against pressure */
                CHECK(cabs(r->excitation[6 * k + q] - r->haskind[6 * k + q]) <
                      0.01 * cabs(r->excitation[6 * k + q]));
        }
    }
    bem_results_free(r);
    hk_mesh_free(m);
}

int main(void)
{
    test_deep_table();
    test_table_hemisphere();
    test_box_irregular();
    test_irregular_bound();
    return check_summary("test_bem_verify");
}
