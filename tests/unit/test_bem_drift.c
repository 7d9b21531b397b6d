/* test_bem_drift.c -- mean drift forces of lib/bem (drift.c): the
 * bottom-mounted vertical cylinder against MacCamy and Fuchs' closed-form
 * exciting force and the exact mean drift, the far field (momentum)
 * against the near field (pressure integration) on the floating hemisphere
 * in deep water and a truncated cylinder in finite depth, the free body
 * against the fixed one, the symmetry of head seas, the angle count of
 * the far-field integrals against the closed form of the integral of
 * |sum of plane waves|^2, and the near field's hydrostatic terms of a
 * moving body against the exact hydrostatics of a displaced ellipsoid. */
#define _DEFAULT_SOURCE /* j0 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bem.h"
#include "bem_internal.h"
#include "bem_testmesh.h"
#include "check.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double RHO = 1025.0, G = 9.81;

/* The options of every solve here: the frequencies and headings given, no
 * limits, the panel potentials kept for the drift. */
static void drift_options(bem_options *o, double depth, const double *omega, size_t nw,
                          const double *heading, size_t nb)
{
    bem_options_init(o);
    o->rho = RHO;
    o->g = G;
    o->depth = depth;
    o->omega = omega;
    o->nomega = nw;
    o->heading = heading;
    o->nheading = nb;
    o->limits = 0;
    o->lid = BEM_LID_AUTO;
    o->drift = 1;
}

/* Solves and computes the drift (mass and rao NULL: fixed body). */
static bem_results *solve(const hk_mesh *m, double depth, const double *omega, size_t nw,
                          const double *heading, size_t nb, const double mass[36],
                          const double stiff[36], double complex **rao_out)
{
    bem_options o;
    drift_options(&o, depth, omega, nw, heading, nb);
    hk_error err;
    bem_results *res = NULL;
    int rc = bem_solve(m, &o, &res, &err);
    if (rc)
        fprintf(stderr, "bem_solve: %s\n", err.msg);
    CHECK(rc == HK_OK);
    if (rc)
        return NULL;
    double complex *rao = NULL;
    if (mass) {
        rao = malloc(nb * nw * 6 * sizeof *rao);
        rc = bem_rao(res, mass, stiff, NULL, rao, NULL, &err);
        CHECK(rc == HK_OK);
    }
    bem_motion mo = {.rao = rao, .mass = mass};
    rc = bem_drift(m, &o, res, mass ? &mo : NULL, &err);
    if (rc)
        fprintf(stderr, "bem_drift: %s\n", err.msg);
    CHECK(rc == HK_OK);
    if (rao_out)
        *rao_out = rao;
    else
        free(rao);
    return res;
}

/* The floating hemisphere of radius 1: its mass matrix and restoring
 * matrix, centre of gravity 0.3 m below the waterplane, radii of gyration
 * 0.35 m (the origin is the reference point). */
static void hemisphere_mass(double M[36], double C[36])
{
    double V = 2.0 / 3 * M_PI, mass = RHO * V, zg = -0.3, kg = 0.35;
    memset(M, 0, 36 * sizeof *M);
    memset(C, 0, 36 * sizeof *C);
    for (int i = 0; i < 3; i++)
        M[i * 7] = mass;
    M[0 * 6 + 4] = M[4 * 6 + 0] = mass * zg;
    M[1 * 6 + 3] = M[3 * 6 + 1] = -mass * zg;
    M[21] = M[28] = mass * (kg * kg + zg * zg);
    M[35] = mass * kg * kg;
    C[14] = RHO * G * M_PI;
    C[21] = C[28] = RHO * G * (M_PI / 4 - V * 3.0 / 8) - mass * G * zg;
}

/* MacCamy-Fuchs: a = 1, h = 1.2, ka = 0.5 and 1; |Fx| / (rho g a h) and the
 * mean drift Fx / (rho g a) (share/doc/bem.md). */
static void test_maccamy_fuchs(void)
{
    const double h = 1.2, ka[2] = {0.5, 1.0}, force[2] = {2.819904, 2.993555},
                 drift[2] = {0.513340, 0.956868};
    double omega[2], heading[1] = {0};
    for (int q = 0; q < 2; q++)
        omega[q] = sqrt(G * ka[q] * tanh(ka[q] * h));
    hk_mesh *m = bem_test_cylinder(h, 8, 12, 0, 0);
    CHECK(m != NULL);
    if (!m)
        return;
    bem_results *r = solve(m, h, omega, 2, heading, 1, NULL, NULL, NULL);
    for (int q = 0; r && q < 2; q++) {
        double fx = cabs(r->excitation[q * 6]) / (RHO * G * h);
        double dp = r->drift_pressure[q * 6] / (RHO * G), dm = r->drift_momentum[q * 6] / (RHO * G);
        printf("MacCamy-Fuchs ka %.2f: |Fx| %.6f (exact %.6f, %+.3f %%), drift near %.6f (%+.2f %%), "
               "far %.6f (%+.2f %%), exact %.6f; sway %.2g yaw %.2g\n", ka[q], fx, force[q],
               100 * (fx / force[q] - 1), dp, 100 * (dp / drift[q] - 1), dm,
               100 * (dm / drift[q] - 1), drift[q], r->drift_pressure[q * 6 + 1] / (RHO * G),
               r->drift_momentum[q * 6 + 5] / (RHO * G));
        CHECK(fabs(fx / force[q] - 1) < 0.01);
        CHECK(fabs(dp / drift[q] - 1) < 0.02);
        CHECK(fabs(dm / drift[q] - 1) < 0.02);
        /* head seas on a body symmetric about y = 0: no sway, no yaw */
        for (int j = 1; j < 6; j += 4) {
            CHECK(fabs(r->drift_pressure[q * 6 + j]) < 1e-8 * r->drift_pressure[q * 6]);
            CHECK(fabs(r->drift_momentum[q * 6 + j]) < 1e-8 * r->drift_momentum[q * 6]);
        }
    }
    bem_results_free(r);
    hk_mesh_free(m);
}

/* |near - far| <= tol max(|far|, floor) for surge and sway (and yaw, in
 * units of the body size 1 m) of every frequency and heading of r. */
static double far_near(const bem_results *r, int yaw, double floor)
{
    double worst = 0;
    for (size_t q = 0; q < r->nb * r->nw; q++)
        for (int j = 0; j < 6; j++) {
            if (j > 1 && !(yaw && j == 5))
                continue;
            double p = r->drift_pressure[6 * q + j], f = r->drift_momentum[6 * q + j];
            worst = fmax(worst, fabs(p - f) / fmax(fabs(f), floor));
        }
    return worst;
}

/* Far field against near field: the floating hemisphere (deep water),
 * fixed and free, a stretched one (yaw), and a truncated cylinder in
 * finite depth; the free body against the fixed one. */
static void test_far_near(void)
{
    double omega[2] = {sqrt(0.6 * G), sqrt(1.2 * G)}, heading[2] = {0, 30}, s = RHO * G;
    hk_mesh *m = bem_test_hemisphere(8, 8);
    CHECK(m != NULL);
    if (!m)
        return;
    double V = 2.0 / 3 * M_PI, zg = -0.3, M[36], C[36];
    hemisphere_mass(M, C);
    bem_results *fixed = solve(m, INFINITY, omega, 2, heading, 2, NULL, NULL, NULL);
    bem_results *fr = solve(m, INFINITY, omega, 2, heading, 2, M, C, NULL);
    if (fixed && fr) {
        double dfix = far_near(fixed, 0, 0.02 * s), dfree = far_near(fr, 0, 0.02 * s);
        printf("hemisphere: far against near field, fixed %.2f %%, free %.2f %%\n", 100 * dfix,
               100 * dfree);
        for (size_t q = 0; q < 2; q++)
            printf("hemisphere Ka %.1f, head seas: surge drift / (rho g a) fixed near %.4f far "
                   "%.4f, free near %.4f far %.4f\n", omega[q] * omega[q] / G,
                   fixed->drift_pressure[6 * q] / s, fixed->drift_momentum[6 * q] / s,
                   fr->drift_pressure[6 * q] / s, fr->drift_momentum[6 * q] / s);
        CHECK(dfix < 0.03);
        CHECK(dfree < 0.03);
        /* in long waves the free body moves with the wave and scatters
         * little; near its heave resonance (Ka about 1) it radiates */
        CHECK(fr->drift_momentum[0] < 0.1 * fixed->drift_momentum[0]);
        CHECK(fr->drift_pressure[0] < 0.1 * fixed->drift_pressure[0]);
        CHECK(fr->drift_momentum[6] > fixed->drift_momentum[6]);
        CHECK(fixed->drift_momentum[0] > 0 && fixed->drift_momentum[6] > 0);
        CHECK(fr->drift_free == 1 && fixed->drift_free == 0 && fr->nwaterline == 32);
    }
    bem_results_free(fixed);
    bem_results_free(fr);
    /* stretched to 1.6 x 0.7: a yaw moment in oblique waves */
    for (size_t v = 0; v < m->nv; v++) {
        m->v[3 * v] *= 1.6;
        m->v[3 * v + 1] *= 0.7;
    }
    bem_results *st = solve(m, INFINITY, omega, 2, heading + 1, 1, NULL, NULL, NULL);
    if (st) {
        double d = far_near(st, 1, 0.02 * s);
        printf("stretched hemisphere, 30 deg: yaw drift near %.4f far %.4f; far against near "
               "%.2f %%\n", st->drift_pressure[5] / s, st->drift_momentum[5] / s, 100 * d);
        CHECK(d < 0.05);
        CHECK(st->drift_momentum[5] < -0.1 * s); /* turns the long axis across the waves */
    }
    bem_results_free(st);
    /* and floating freely (yaw, roll and pitch too), Ka = 1 and 1.4 */
    double sx = 1.6, sy = 0.7, Vs = V * sx * sy, ms = RHO * Vs, k2 = 0.45 * 0.45;
    double Ms[36] = {0}, Cs[36] = {0}, oms[2] = {sqrt(1.0 * G), sqrt(1.4 * G)};
    for (int i = 0; i < 3; i++)
        Ms[i * 7] = ms;
    Ms[4] = Ms[24] = ms * zg;
    Ms[9] = Ms[19] = -ms * zg;
    Ms[21] = Ms[28] = ms * (k2 + zg * zg);
    Ms[35] = 2 * ms * k2;
    Cs[14] = RHO * G * M_PI * sx * sy;
    Cs[21] = RHO * G * (M_PI / 4 * sx * sy * sy * sy - Vs * 3.0 / 8) - ms * G * zg;
    Cs[28] = RHO * G * (M_PI / 4 * sx * sx * sx * sy - Vs * 3.0 / 8) - ms * G * zg;
    bem_results *sf = solve(m, INFINITY, oms, 2, heading + 1, 1, Ms, Cs, NULL);
    if (sf) {
        double d = far_near(sf, 0, 0.02 * s), dy = 0;
        for (int q = 5; q < 12; q += 6)
            dy = fmax(dy, fabs(sf->drift_pressure[q] / sf->drift_momentum[q] - 1));
        printf("stretched hemisphere, free, 30 deg, Ka 1 and 1.4: yaw drift near %.4f %.4f far "
               "%.4f %.4f; far against near: yaw %.2f %%, surge and sway %.2f %%\n",
               sf->drift_pressure[5] / s, sf->drift_pressure[11] / s, sf->drift_momentum[5] / s,
               sf->drift_momentum[11] / s, 100 * dy, 100 * d);
        CHECK(dy < 0.05);
        CHECK(d < 0.12); /* coarse: 8 sectors a quarter, waves 4.5 m long at Ka 1.4 */
    }
    bem_results_free(sf);
    hk_mesh_free(m);
    double hd = 1.5, om2[2] = {sqrt(G * 0.8 * tanh(0.8 * hd)), sqrt(G * 1.5 * tanh(1.5 * hd))};
    hk_mesh *c = bem_test_cylinder(0.5, 12, 12, 1, 10);
    CHECK(c != NULL);
    bem_results *rc = c ? solve(c, hd, om2, 2, heading, 1, NULL, NULL, NULL) : NULL;
    if (rc) {
        double d = far_near(rc, 0, 0.02 * s);
        printf("truncated cylinder T/a 0.5, h/a 1.5, ka 0.8 and 1.5: near %.4f %.4f far %.4f "
               "%.4f; far against near %.2f %%\n", rc->drift_pressure[0] / s,
               rc->drift_pressure[6] / s, rc->drift_momentum[0] / s, rc->drift_momentum[6] / s,
               100 * d);
        CHECK(d < 0.05);
    }
    bem_results_free(rc);
    hk_mesh_free(c);
}

/* Misuse: no potentials kept, RAOs without the mass matrix. */
static void test_bad_input(void)
{
    hk_mesh *m = bem_test_hemisphere(4, 4);
    CHECK(m != NULL);
    if (!m)
        return;
    double omega[1] = {2.0}, heading[1] = {0};
    bem_options o;
    bem_options_init(&o);
    o.omega = omega;
    o.nomega = 1;
    o.heading = heading;
    o.nheading = 1;
    o.limits = 0;
    bem_results *r = NULL;
    hk_error err;
    CHECK(bem_solve(m, &o, &r, &err) == HK_OK);
    CHECK(r && bem_drift(m, &o, r, NULL, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "drift = 1") != NULL);
    bem_results_free(r);
    r = NULL;
    o.drift = 1;
    double complex rao[6] = {0};
    CHECK(bem_solve(m, &o, &r, &err) == HK_OK);
    bem_motion no_mass = {.rao = rao};
    CHECK(r && bem_drift(m, &o, r, &no_mass, &err) == HK_EINVAL);
    CHECK(r && r->drift_pressure == NULL);
    bem_results_free(r);
    hk_mesh_free(m);
}

/* The drift of a body with external springs and dampers, whose forces are
 * not pressure.  Springs: rotational springs k in roll and pitch at one
 * frequency move the body as inertia lighter by k / omega^2 does (the
 * rotational inertia enters nothing else), so the two drifts must agree;
 * counting the springs' force as pressure must change it.  Dampers in
 * heave and pitch near the heave resonance: the near field against the
 * far field (which needs only the motions) within the tolerance of the
 * free body without them, and further apart when the dampers' force is
 * counted as pressure. */
/* bem_drift of r with motion mo, the near field's n numbers copied to out. */
static int near_drift(const hk_mesh *m, const bem_options *o, bem_results *r,
                      const bem_motion *mo, double *out, size_t n)
{
    hk_error err;
    int ok = bem_drift(m, o, r, mo, &err) == HK_OK;
    if (ok)
        memcpy(out, r->drift_pressure, n * sizeof *out);
    return ok;
}

static void test_external_forces(void)
{
    hk_mesh *m = bem_test_hemisphere(8, 8);
    CHECK(m != NULL);
    if (!m)
        return;
    double M[36], C[36], om = sqrt(1.0 * G), heading[2] = {0, 30}, s = RHO * G;
    hemisphere_mass(M, C);
    bem_results *r = solve(m, INFINITY, &om, 1, heading, 2, NULL, NULL, NULL);
    bem_options o;
    drift_options(&o, INFINITY, &om, 1, heading, 2);
    double complex rao_a[12], rao_b[12];
    double Ks[36] = {0}, Ct[36], Ml[36], da[12] = {0}, db[12] = {0}, dc[12] = {0};
    Ks[21] = 0.4 * C[21];
    Ks[28] = 0.7 * C[28];
    memcpy(Ml, M, sizeof Ml);
    for (int q = 0; q < 36; q++)
        Ct[q] = C[q] + Ks[q];
    Ml[21] -= Ks[21] / (om * om);
    Ml[28] -= Ks[28] / (om * om);
    hk_error err;
    int ok = r && bem_rao(r, M, Ct, NULL, rao_a, NULL, &err) == HK_OK &&
             bem_rao(r, Ml, C, NULL, rao_b, NULL, &err) == HK_OK;
    bem_motion springs = {.rao = rao_a, .mass = M, .ext_stiffness = Ks};
    bem_motion lighter = {.rao = rao_b, .mass = Ml};
    bem_motion as_pressure = {.rao = rao_a, .mass = M};
    ok = ok && near_drift(m, &o, r, &springs, da, 12) && near_drift(m, &o, r, &lighter, db, 12) &&
         near_drift(m, &o, r, &as_pressure, dc, 12);
    CHECK(ok);
    double big = 0, dsame = 0, dwrong = 0, drao = 0;
    for (int q = 0; ok && q < 12; q++) { /* a = 1 m: moments as they are */
        big = fmax(big, fabs(db[q]));
        drao = fmax(drao, cabs(rao_a[q] - rao_b[q]));
    }
    for (int q = 0; ok && q < 12; q++) {
        dsame = fmax(dsame, fabs(da[q] - db[q]) / big);
        dwrong = fmax(dwrong, fabs(dc[q] - db[q]) / big);
    }
    printf("rotational springs against lighter inertia: RAOs %.1e, drift %.1e of the largest "
           "(%.1e with the springs' force as pressure)\n", drao, dsame, dwrong);
    CHECK(ok && drao < 1e-12 && dsame < 1e-10);
    CHECK(ok && dwrong > 1e-2);

    /* dampers in heave and pitch, head seas, Ka = 1 and 1.2 */
    bem_results_free(r);
    double oms[2] = {sqrt(1.0 * G), sqrt(1.2 * G)}, Bs[36] = {0};
    r = solve(m, INFINITY, oms, 2, heading, 1, NULL, NULL, NULL);
    drift_options(&o, INFINITY, oms, 2, heading, 1);
    Bs[14] = 0.5 * RHO * M_PI * sqrt(G); /* of the order of the heave radiation damping */
    Bs[28] = 0.2 * Bs[14];
    double complex rao[12];
    ok = r && bem_rao(r, M, C, Bs, rao, NULL, &err) == HK_OK;
    bem_motion damped = {.rao = rao, .mass = M, .ext_damping = Bs};
    bem_motion damped_as_pressure = {.rao = rao, .mass = M};
    double near[12] = {0}, dfar = 0, dfar_wrong = 0;
    ok = ok && near_drift(m, &o, r, &damped, near, 12);
    if (ok)
        dfar = far_near(r, 0, 0.02 * s);
    ok = ok && bem_drift(m, &o, r, &damped_as_pressure, &err) == HK_OK;
    if (ok)
        dfar_wrong = far_near(r, 0, 0.02 * s);
    CHECK(ok);
    printf("hemisphere with dampers, head seas, Ka 1 and 1.2: surge drift near %.4f %.4f far "
           "%.4f %.4f; far against near %.2f %% (%.2f %% with the dampers' force as pressure)\n",
           near[0] / s, near[6] / s, r ? r->drift_momentum[0] / s : 0,
           r ? r->drift_momentum[6] / s : 0, 100 * dfar, 100 * dfar_wrong);
    CHECK(ok && dfar < 0.03);
    CHECK(ok && dfar_wrong > 2 * dfar);
    bem_results_free(r);
    hk_mesh_free(m);
}

/* ---- the hydrostatic terms against the exact hydrostatics -------------------------------- */

/* The closed ellipsoid of semi-axes ax, ay, az about the origin: nlat rings
 * between the poles, nlon sectors (triangles at the poles), normals out. */
static hk_mesh *ellipsoid(double ax, double ay, double az, int nlat, int nlon)
{
    hk_mesh *m = calloc(1, sizeof *m);
    if (!m)
        return NULL;
    m->nv = 2 + (size_t)(nlat - 1) * nlon;
    m->np = (size_t)nlat * nlon;
    m->ulen = 1;
    m->v = malloc(3 * m->nv * sizeof *m->v);
    m->p = malloc(4 * m->np * sizeof *m->p);
    if (!m->v || !m->p) {
        hk_mesh_free(m);
        return NULL;
    }
    double *v = m->v;
    v[0] = v[1] = 0, v[2] = -az;                 /* vertex 0: the bottom pole */
    for (int i = 1; i < nlat; i++)
        for (int j = 0; j < nlon; j++) {
            double t = M_PI * i / nlat, f = 2 * M_PI * j / nlon;
            double *o = v + 3 * (1 + (size_t)(i - 1) * nlon + j);
            o[0] = ax * sin(t) * cos(f), o[1] = ay * sin(t) * sin(f), o[2] = -az * cos(t);
        }
    size_t top = m->nv - 1;
    v[3 * top] = v[3 * top + 1] = 0, v[3 * top + 2] = az;
    int64_t *p = m->p;
    for (int i = 0; i < nlat; i++)
        for (int j = 0; j < nlon; j++, p += 4) {
            int jn = (j + 1) % nlon;
            int64_t lo = 1 + (int64_t)(i - 1) * nlon, hi = 1 + (int64_t)i * nlon;
            if (i == 0)
                p[0] = 0, p[1] = hi + jn, p[2] = hi + j, p[3] = -1;
            else if (i == nlat - 1)
                p[0] = lo + j, p[1] = lo + jn, p[2] = (int64_t)top, p[3] = -1;
            else
                p[0] = lo + j, p[1] = lo + jn, p[2] = hi + jn, p[3] = hi + j;
        }
    return m;
}

/* R = Rz(yaw) Ry(pitch) Rx(roll) (conventions.md) of the angles a[0..2]. */
static void rotation(const double a[3], double R[9])
{
    double cr = cos(a[0]), sr = sin(a[0]), cp = cos(a[1]), sp = sin(a[1]);
    double cy = cos(a[2]), sy = sin(a[2]);
    double Rm[9] = {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                    sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                    -sp,     cp * sr,                cp * cr};
    memcpy(R, Rm, sizeof Rm);
}

/* The hydrostatic force and moment (about r0) on the closed body m moved
 * rigidly by s xi about r0: rho g V e_z at the centre of buoyancy. */
static int displaced_force(const hk_mesh *m, const double r0[3], const double xi[6], double s,
                           double out[6])
{
    hk_mesh d = *m;
    d.v = malloc(3 * m->nv * sizeof *d.v);
    if (!d.v)
        return HK_ENOMEM;
    double a[3] = {s * xi[3], s * xi[4], s * xi[5]}, R[9];
    rotation(a, R);
    for (size_t k = 0; k < m->nv; k++) {
        const double *x = m->v + 3 * k;
        double r[3] = {x[0] - r0[0], x[1] - r0[1], x[2] - r0[2]};
        for (int c = 0; c < 3; c++)
            d.v[3 * k + c] = r0[c] + s * xi[c] + R[3 * c] * r[0] + R[3 * c + 1] * r[1] +
                             R[3 * c + 2] * r[2];
    }
    hk_hydro_input in = {.rho = RHO, .g = G};
    hk_hydrostatics h;
    hk_error err;
    int rc = hk_mesh_hydrostatics(&d, &in, &h, &err);
    free(d.v);
    if (rc)
        return rc;
    double B = RHO * G * h.volume;
    double out6[6] = {0, 0, B, B * (h.cob[1] - r0[1]), -B * (h.cob[0] - r0[0]), 0};
    memcpy(out, out6, sizeof out6);
    return HK_OK;
}

/* A body held displaced by xi: the near field's waterline and motion terms
 * (bem_drift_static) are the mean of the second-order hydrostatic force
 * over a cycle of xi cos(omega t): half the second-order part of the force,
 * a quarter of its second derivative along xi, here by central differences
 * of the exact hydrostatics of the displaced polyhedron.  An ellipsoid
 * (nlon sectors) tilted and set off the origin, so that its waterline is
 * flared and off-centre, the reference point neither on the centreline nor
 * in the waterplane; heave, roll, pitch, yaw and their products, alone and
 * together.  A complex amplitude a + i b (phases apart) must give the sum
 * of a's and b's, to round-off.  Returns the largest difference from the
 * exact force relative to the largest term, -1 when something failed. */
static double static_hydrostatics(int nlon, int verbose)
{
    hk_mesh *e = ellipsoid(6, 3, 2, 24, nlon);
    CHECK(e != NULL);
    if (!e)
        return -1;
    hk_error err;
    double tilt[3] = {7, -5, 20};
    CHECK(hk_mesh_rotate(e, tilt, &err) == HK_OK);
    double shift[3] = {0.8, 0.4, 0.53};
    hk_mesh_transform(e, 1, shift);
    hk_mesh *wet = NULL;
    size_t ncut = 0;
    int ok = hk_mesh_clip_waterline(e, &wet, &ncut, &err) == HK_OK;
    CHECK(ok);
    bem_options o;
    bem_options_init(&o);
    o.rho = RHO;
    o.g = G;
    double r0[3] = {-1.1, 0.6, 0.9}, zgap = INFINITY, rmax = 0;
    memcpy(o.reference, r0, sizeof r0);
    for (size_t k = 0; k < e->nv; k++) { /* the vertices' distance from z = 0 and from r0 */
        const double *x = e->v + 3 * k;
        zgap = fmin(zgap, fabs(x[2]));
        rmax = fmax(rmax, sqrt(pow(x[0] - r0[0], 2) + pow(x[1] - r0[1], 2) + pow(x[2] - r0[2], 2)));
    }
    static const double motions[][6] = {
        {0, 0, 1, 0, 0, 0},     {0, 0, 0, 1, 0, 0},         {0, 0, 0, 0, 1, 0},
        {0, 0, 0, 0, 0, 1},     {0, 0, 0, 1, 0, 1},         {0, 0, 0, 0, 1, 1},
        {0, 0, 0, 1, 1, 0},     {0.3, -0.2, 0.25, 0.5, -0.4, 0.7}};
    enum { NM = sizeof motions / sizeof motions[0] };
    double worst = 0, h = 3e-5, scale = RHO * G * 50 * 1e-2, L = 6, near[NM][6];
    double complex F1[NM][6];
    for (size_t c = 0; ok && c < NM; c++) {
        const double *xi = motions[c];
        /* the differences' step: no vertex crosses the waterline, where
         * the force of the polyhedron has a kink */
        double disp = h * (hypot(hypot(xi[0], xi[1]), xi[2]) +
                           hypot(hypot(xi[3], xi[4]), xi[5]) * rmax);
        CHECK(disp < 0.5 * zgap);
        double gp[6], gm[6], g0[6], Q[6];
        int rc = displaced_force(e, r0, xi, h, gp) | displaced_force(e, r0, xi, -h, gm) |
                 displaced_force(e, r0, xi, 0, g0);
        double complex x[6];
        for (int j = 0; j < 6; j++) {
            x[j] = xi[j];
            F1[c][j] = (gp[j] - gm[j]) / (2 * h);
            Q[j] = 0.5 * (gp[j] + gm[j] - 2 * g0[j]) / (2 * h * h);
        }
        if (!rc)
            rc = bem_drift_static(wet, &o, x, F1[c], near[c], &err);
        CHECK(rc == HK_OK);
        if (rc) {
            ok = 0;
            break;
        }
        /* the scale: the largest term, moments over the half length */
        for (int j = 0; j < 6; j++)
            scale = fmax(scale, fabs(Q[j]) / (j < 3 ? 1 : L));
        double d = 0;
        for (int j = 0; j < 6; j++)
            d = fmax(d, fabs(near[c][j] - Q[j]) / (j < 3 ? 1 : L) / scale);
        worst = fmax(worst, d);
        if (verbose)
            printf("static %zu: Q %10.4g %10.4g %10.4g %10.4g %10.4g %10.4g\n"
                   "   near-field %10.4g %10.4g %10.4g %10.4g %10.4g %10.4g  (%.2e)\n", c, Q[0],
                   Q[1], Q[2], Q[3], Q[4], Q[5], near[c][0], near[c][1], near[c][2], near[c][3],
                   near[c][4], near[c][5], d);
    }
    /* a + i b against a and b: the means of products, Re(a b*) / 2 */
    double dc = 0;
    for (size_t c = 1; ok && c < NM; c++) {
        double complex x[6], f[6];
        double both[6];
        for (int j = 0; j < 6; j++) {
            x[j] = motions[c][j] + I * motions[c - 1][j];
            f[j] = F1[c][j] + I * F1[c - 1][j];
        }
        ok = bem_drift_static(wet, &o, x, f, both, &err) == HK_OK;
        CHECK(ok);
        for (int j = 0; ok && j < 6; j++)
            dc = fmax(dc, fabs(both[j] - near[c][j] - near[c - 1][j]) / (j < 3 ? 1 : L) / scale);
    }
    if (verbose)
        printf("complex amplitudes against their parts: %.1e of the largest term\n", dc);
    CHECK(dc < 1e-12);
    hk_mesh_free(wet);
    hk_mesh_free(e);
    return ok ? worst : -1;
}

/* The near field's waterline integral takes zeta_r at the middle of each
 * segment, an error of (segment / waterline length)^2 of that term: 1.2 %
 * of the largest term at 24 sectors, 0.09 % at 96; nothing else may be
 * left. */
static void test_static_hydrostatics(void)
{
    double w48 = static_hydrostatics(48, 0), w96 = static_hydrostatics(96, 1);
    printf("held body, exact hydrostatics against the near field's terms: largest difference "
           "%.2e (48 sectors), %.2e (96) of the largest term\n", w48, w96);
    CHECK(w96 >= 0 && w96 < 2e-3);
    CHECK(w48 > 3 * w96); /* falling as the square of the segment */
}

/* The trapezoidal rule over bem_far_angles(k, r) angles against
 * int_0^2pi |sum_j a_j e^{ik x_j . e}|^2 dtheta = 2 pi sum_jl a_j a_l* J0(k |x_j - x_l|),
 * for points spread over a disc of radius r (the farthest on its rim,
 * where the harmonics reach highest), kr from 0.5 to 400; with a quarter
 * of the angles the rule must fail, so the count is not generous by
 * accident. */
static void test_far_angles(void)
{
    enum { NP = 24 };
    double x[NP][2], a[NP];
    const double r = 150.0;
    for (int j = 0; j < NP; j++) {
        double t = 2.39996 * j, rad = j == 0 ? r : r * sqrt((j + 0.5) / NP);
        x[j][0] = rad * cos(t);
        x[j][1] = rad * sin(t);
        a[j] = 1.0 + 0.3 * sin(3.0 * j);
    }
    const double krs[] = {0.5, 5.0, 40.0, 100.0, 400.0};
    for (size_t q = 0; q < sizeof krs / sizeof *krs; q++) {
        double k = krs[q] / r, exact = 0;
        for (int j = 0; j < NP; j++)
            for (int l = 0; l < NP; l++)
                exact += a[j] * a[l] * j0(k * hypot(x[j][0] - x[l][0], x[j][1] - x[l][1]));
        exact *= 2.0 * M_PI;
        size_t nt = bem_far_angles(k, r);
        double sum[2] = {0, 0};
        for (int pass = 0; pass < 2; pass++) {
            size_t n = pass ? nt / 4 : nt;
            for (size_t i = 0; i < n; i++) {
                double th = 2.0 * M_PI * (double)i / (double)n, c = cos(th), s = sin(th);
                double complex f = 0;
                for (int j = 0; j < NP; j++)
                    f += a[j] * cexp(I * k * (x[j][0] * c + x[j][1] * s));
                sum[pass] += creal(f * conj(f)) * 2.0 * M_PI / (double)n;
            }
        }
        CHECK(nt % 8 == 0 && nt >= 16);
        CHECK(fabs(sum[0] - exact) < 1e-10 * exact);
        if (krs[q] >= 40.0)
            CHECK(fabs(sum[1] - exact) > 1e-3 * exact);
    }
    CHECK(bem_far_angles(NAN, r) == 16 && bem_far_angles(0.0, r) == 16);
}

int main(void)
{
    test_far_angles();
    test_static_hydrostatics();
    test_maccamy_fuchs();
    test_far_near();
    test_external_forces();
    test_bad_input();
    return check_summary("test_bem_drift");
}
