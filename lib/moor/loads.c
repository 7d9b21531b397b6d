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
 * offset from the displaced reference point. */
static void body_point(const double R[9], const double ref[3], const double x[6],
                       const double p[3], double pos[3], double arm[3])
{
    double r[3] = {p[0] - ref[0], p[1] - ref[1], p[2] - ref[2]};
    for (int i = 0; i < 3; i++) {
        arm[i] = R[3 * i] * r[0] + R[3 * i + 1] * r[1] + R[3 * i + 2] * r[2];
        pos[i] = ref[i] + x[i] + arm[i];
    }
}

static void add_point_force(double f[6], const double arm[3], const double F[3])
{
    f[0] += F[0];
    f[1] += F[1];
    f[2] += F[2];
    f[3] += arm[1] * F[2] - arm[2] * F[1];
    f[4] += arm[2] * F[0] - arm[0] * F[2];
    f[5] += arm[0] * F[1] - arm[1] * F[0];
}

static double line_load(const moor_line *l, const double R[9], const double ref[3],
                        const double x[6], int fixed, double f[6])
{
    double pos[3], arm[3];
    body_point(R, ref, x, l->ship, pos, arm);
    double d[3] = {l->shore[0] - pos[0], l->shore[1] - pos[1], l->shore[2] - pos[2]};
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double T = len > 0 ? moor_curve_eval(&l->curve, len - l->length0, NULL) : 0;
    if (fixed && l->pretension > 0)
        T = l->pretension;
    if (T > 0) {
        double F[3] = {T * d[0] / len, T * d[1] / len, T * d[2] / len};
        add_point_force(f, arm, F);
    }
    return T;
}

static double fender_load(const moor_fender *fd, const double R[9], const double ref[3],
                          const double x[6], double f[6])
{
    double pos[3], arm[3];
    body_point(R, ref, x, fd->contact, pos, arm);
    double s = (pos[0] - fd->face[0]) * fd->normal[0] + (pos[1] - fd->face[1]) * fd->normal[1] +
               (pos[2] - fd->face[2]) * fd->normal[2];
    double N = moor_curve_eval(&fd->curve, -s, NULL);
    if (N > 0) {
        double F[3] = {N * fd->normal[0], N * fd->normal[1], N * fd->normal[2]};
        add_point_force(f, arm, F);
    }
    return N;
}

void moor_berth_loads(const moor_berth *b, const double ref[3], const double x[6],
                      double f[6], double *tension, double *fender_force)
{
    moor_berth_loads_fixed(b, ref, x, 0, f, tension, fender_force);
}

void moor_berth_loads_fixed(const moor_berth *b, const double ref[3], const double x[6],
                            int fixed, double f[6], double *tension, double *fender_force)
{
    double R[9];
    moor_rotation(x + 3, R);
    for (size_t i = 0; i < b->nlines; i++) {
        double T = line_load(&b->lines[i], R, ref, x, fixed, f);
        if (tension)
            tension[i] = T;
    }
    for (size_t i = 0; i < b->nfenders; i++) {
        double N = fender_load(&b->fenders[i], R, ref, x, f);
        if (fender_force)
            fender_force[i] = N;
    }
}

double moor_berth_retension(moor_berth *b, const double ref[3], const double x[6])
{
    double R[9], change = 0;
    moor_rotation(x + 3, R);
    for (size_t i = 0; i < b->nlines; i++) {
        moor_line *l = &b->lines[i];
        if (!(l->pretension > 0))
            continue;
        double pos[3], arm[3];
        body_point(R, ref, x, l->ship, pos, arm);
        double len = hypot(hypot(l->shore[0] - pos[0], l->shore[1] - pos[1]),
                           l->shore[2] - pos[2]);
        double l0 = len - moor_curve_inverse(&l->curve, l->pretension);
        change = fmax(change, fabs(l0 - l->length0));
        l->length0 = l0;
    }
    return change;
}
