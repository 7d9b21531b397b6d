/* Rigid-body kinematics and the loads of lines and fenders. */
#include <math.h>
#include <string.h>

#include "moor.h"
#include "moor_internal.h"

void moor_rotation(const double angle[3], double R[9])
{
    double cr = cos(angle[0]), sr = sin(angle[0]);
    double cp = cos(angle[1]), sp = sin(angle[1]);
    double cy = cos(angle[2]), sy = sin(angle[2]);
    R[0] = cy * cp;
    R[1] = cy * sp * sr - sy * cr;
    R[2] = cy * sp * cr + sy * sr;
    R[3] = sy * cp;
    R[4] = sy * sp * sr + cy * cr;
    R[5] = sy * sp * cr - cy * sr;
    R[6] = -sp;
    R[7] = cp * sr;
    R[8] = cp * cr;
}

/* Where the body point p (earth coordinates at zero motion) is; arm = its
 * offset from the displaced reference point; rx = ref + x. */
static inline void body_point(const double R[9], const double ref[3], const double rx[3],
                              const double p[3], double pos[3], double arm[3])
{
    double r[3] = {p[0] - ref[0], p[1] - ref[1], p[2] - ref[2]};
    for (int i = 0; i < 3; i++) {
        arm[i] = R[3 * i] * r[0] + R[3 * i + 1] * r[1] + R[3 * i + 2] * r[2];
        pos[i] = rx[i] + arm[i];
    }
}

static inline void add_point_force(double f[6], const double arm[3], const double F[3])
{
    f[0] += F[0];
    f[1] += F[1];
    f[2] += F[2];
    f[3] += arm[1] * F[2] - arm[2] * F[1];
    f[4] += arm[2] * F[0] - arm[0] * F[2];
    f[5] += arm[0] * F[1] - arm[1] * F[0];
}

/* The lines in batches of LINE_BATCH: the geometry of every line of a
 * batch, then their tensions, then their forces, so that the square roots
 * and divisions of different lines overlap (the same operations as
 * body_point and add_point_force, the forces added line by line). */
#define LINE_BATCH 8

typedef struct line_batch {
    double arm[LINE_BATCH][3], d[LINE_BATCH][3], len[LINE_BATCH], T[LINE_BATCH];
} line_batch;

/* Lines i0 .. i0 + n - 1 (n <= LINE_BATCH): tensions into tension (if not
 * NULL), forces and moments added into f. */
static void line_loads(const moor_berth *b, size_t i0, size_t n, const double R[9],
                       const double ref[3], const double rx[3], const unsigned char *broken,
                       int fixed, size_t *seg, double f[6], double *tension)
{
    line_batch lb;
    for (size_t k = 0; k < n; k++) {
        const moor_line *l = &b->lines[i0 + k];
        double r0 = l->ship[0] - ref[0], r1 = l->ship[1] - ref[1], r2 = l->ship[2] - ref[2];
        double *a = lb.arm[k], *d = lb.d[k];
        a[0] = R[0] * r0 + R[1] * r1 + R[2] * r2;
        a[1] = R[3] * r0 + R[4] * r1 + R[5] * r2;
        a[2] = R[6] * r0 + R[7] * r1 + R[8] * r2;
        d[0] = l->shore[0] - (rx[0] + a[0]);
        d[1] = l->shore[1] - (rx[1] + a[1]);
        d[2] = l->shore[2] - (rx[2] + a[2]);
        lb.len[k] = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    for (size_t k = 0; k < n; k++) {
        size_t i = i0 + k;
        const moor_line *l = &b->lines[i];
        double len = lb.len[k], T = 0;
        if (len > 0)
            T = seg ? moor_curve_eval_from(&l->curve, len - l->length0, seg + i)
                    : moor_curve_eval(&l->curve, len - l->length0, NULL);
        if (fixed && l->pretension > 0)
            T = l->pretension;
        if (broken && broken[i] && l->release_on_break)
            T = 0;
        lb.T[k] = T;
        if (tension)
            tension[i] = T;
    }
    for (size_t k = 0; k < n; k++) {
        double T = lb.T[k];
        if (T > 0) {
            const double *a = lb.arm[k], *d = lb.d[k];
            double q = T / lb.len[k], F0 = q * d[0], F1 = q * d[1], F2 = q * d[2];
            f[0] += F0;
            f[1] += F1;
            f[2] += F2;
            f[3] += a[1] * F2 - a[2] * F1;
            f[4] += a[2] * F0 - a[0] * F2;
            f[5] += a[0] * F1 - a[1] * F0;
        }
    }
}

/* The angular velocity of R = Rz(yaw) Ry(pitch) Rx(roll) in earth axes. */
static void angular_velocity(const double x[6], const double v[6], double w[3])
{
    double cp = cos(x[4]), sp = sin(x[4]), cy = cos(x[5]), sy = sin(x[5]);
    w[0] = v[3] * cy * cp - v[4] * sy;
    w[1] = v[3] * sy * cp + v[4] * cy;
    w[2] = v[5] - v[3] * sp;
}

/* Velocity of the body point at arm: x'_1..3 + omega x arm. */
static void point_velocity(const double v[6], const double w[3], const double arm[3],
                           double out[3])
{
    out[0] = v[0] + w[1] * arm[2] - w[2] * arm[1];
    out[1] = v[1] + w[2] * arm[0] - w[0] * arm[2];
    out[2] = v[2] + w[0] * arm[1] - w[1] * arm[0];
}

/* The normal force of fender fd; w: the angular velocity (read with v). */
static double fender_load(const moor_fender *fd, const double R[9], const double ref[3],
                          const double rx[3], const double *v, const double *w, double f[6],
                          double fric[3])
{
    double pos[3], arm[3];
    const double *n = fd->normal;
    body_point(R, ref, rx, fd->contact, pos, arm);
    double s = (pos[0] - fd->face[0]) * n[0] + (pos[1] - fd->face[1]) * n[1] +
               (pos[2] - fd->face[2]) * n[2];
    double N = moor_curve_eval(&fd->curve, -s, NULL);
    fric[0] = fric[1] = fric[2] = 0;
    if (!(N > 0))
        return N;
    double vp[3] = {0, 0, 0};
    if (v && (fd->friction > 0 || fd->hysteresis > 0))
        point_velocity(v, w, arm, vp);
    double vn = vp[0] * n[0] + vp[1] * n[1] + vp[2] * n[2];
    if (fd->hysteresis > 0 && vn > 0)   /* the ship moves away: unloading */
        N *= 1 - fd->hysteresis;
    double F[3] = {N * n[0], N * n[1], N * n[2]};
    if (v && fd->friction > 0) {
        double vt[3] = {vp[0] - vn * n[0], vp[1] - vn * n[1], vp[2] - vn * n[2]};
        if (fd->vertical_free) {
            /* e: the earth z projected on the face plane, unit */
            double e[3] = {-n[2] * n[0], -n[2] * n[1], 1 - n[2] * n[2]};
            double el = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            if (el > 1e-12) {
                double ve = (vt[0] * e[0] + vt[1] * e[1] + vt[2] * e[2]) / (el * el);
                for (int i = 0; i < 3; i++)
                    vt[i] -= ve * e[i];
                if (n[2] == 0)
                    vt[2] = 0;   /* exactly: e is the earth z */
            }
        }
        double q = fd->friction * N /
                   sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2] +
                        fd->slip_velocity * fd->slip_velocity);
        for (int i = 0; i < 3; i++) {
            fric[i] = -q * vt[i];
            F[i] += fric[i];
        }
    }
    add_point_force(f, arm, F);
    return N;
}

void moor_berth_loads(const moor_berth *b, const double ref[3], const double x[6],
                      double f[6], double *tension, double *fender_force)
{
    moor_berth_loads_fixed(b, ref, x, 0, f, tension, fender_force);
}

static void loads_rotated(const moor_berth *b, const double ref[3], const double x[6],
                          const double R[9], const double *v, const unsigned char *broken,
                          int fixed, size_t *seg, double f[6], double *tension,
                          double *fender_force, double *friction)
{
    double rx[3] = {ref[0] + x[0], ref[1] + x[1], ref[2] + x[2]}, g[6];
    memcpy(g, f, sizeof g);   /* in registers over the lines and fenders */
    for (size_t i = 0; i < b->nlines; i += LINE_BATCH)
        line_loads(b, i, b->nlines - i < LINE_BATCH ? b->nlines - i : LINE_BATCH, R, ref, rx,
                   broken, fixed, seg, g, tension);
    /* the angular velocity, once, when a fender's friction or hysteresis
     * needs the contact points' velocity */
    double w[3] = {0, 0, 0};
    int need_w = 0;
    for (size_t i = 0; v && i < b->nfenders; i++)
        need_w |= b->fenders[i].friction > 0 || b->fenders[i].hysteresis > 0;
    if (need_w)
        angular_velocity(x, v, w);
    for (size_t i = 0; i < b->nfenders; i++) {
        double fr[3];
        double N = fender_load(&b->fenders[i], R, ref, rx, v, w, g, fr);
        if (fender_force)
            fender_force[i] = N;
        if (friction)
            memcpy(friction + 3 * i, fr, sizeof fr);
    }
    memcpy(f, g, sizeof g);
}

static void loads(const moor_berth *b, const double ref[3], const double x[6],
                  const double *v, const unsigned char *broken, int fixed, double f[6],
                  double *tension, double *fender_force, double *friction)
{
    double R[9];
    moor_rotation(x + 3, R);
    loads_rotated(b, ref, x, R, v, broken, fixed, NULL, f, tension, fender_force, friction);
}

void moor_berth_loads_rotated(const moor_berth *b, const double ref[3], const double x[6],
                              const double R[9], const double v[6],
                              const unsigned char *broken, size_t *seg, double f[6],
                              double *tension, double *fender_force, double *friction)
{
    loads_rotated(b, ref, x, R, v, broken, 0, seg, f, tension, fender_force, friction);
}

void moor_berth_loads_fixed(const moor_berth *b, const double ref[3], const double x[6],
                            int fixed, double f[6], double *tension, double *fender_force)
{
    loads(b, ref, x, NULL, NULL, fixed, f, tension, fender_force, NULL);
}

void moor_berth_loads_state(const moor_berth *b, const double ref[3], const double x[6],
                            const double v[6], const unsigned char *broken, double f[6],
                            double *tension, double *fender_force, double *friction)
{
    loads(b, ref, x, v, broken, 0, f, tension, fender_force, friction);
}

double moor_berth_retension(moor_berth *b, const double ref[3], const double x[6])
{
    double R[9], change = 0;
    moor_rotation(x + 3, R);
    for (size_t i = 0; i < b->nlines; i++) {
        moor_line *l = &b->lines[i];
        if (!(l->pretension > 0))
            continue;
        double pos[3], arm[3], rx[3] = {ref[0] + x[0], ref[1] + x[1], ref[2] + x[2]};
        body_point(R, ref, rx, l->ship, pos, arm);
        double len = hypot(hypot(l->shore[0] - pos[0], l->shore[1] - pos[1]),
                           l->shore[2] - pos[2]);
        double l0 = len - moor_curve_inverse(&l->curve, l->pretension);
        change = fmax(change, fabs(l0 - l->length0));
        l->length0 = l0;
    }
    return change;
}
