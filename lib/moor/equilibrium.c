/* The static equilibrium in calm water (with the constant wind/current
 * load): Newton with a central-difference
 * Jacobian and a backtracking line search. */
#include <math.h>
#include <string.h>

#include "moor.h"
#include "moor_internal.h"

/* G(x) = F_const + F_lines + F_fenders - C x. */
static void residual(const moor_model *m, int fixed, const double x[6], double g[6])
{
    memcpy(g, m->constant_force, 6 * sizeof *g);
    if (m->berth)
        moor_berth_loads_fixed(m->berth, m->reference, x, fixed, g, NULL, NULL);
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            g[i] -= m->stiffness[6 * i + j] * x[j];
}

static double norm(const double g[6], double scale)
{
    double r = 0;
    for (int i = 0; i < 6; i++)
        r = fmax(r, fabs(g[i]) / (i < 3 ? 1 : scale));
    return r;
}

/* A length to make moments comparable with forces: the largest distance
 * of a line or fender point from the reference point (1 m at least). */
static double length_scale(const moor_model *m)
{
    double s = 1;
    const moor_berth *b = m->berth;
    for (size_t i = 0; b && i < b->nlines + b->nfenders; i++) {
        const double *p = i < b->nlines ? b->lines[i].ship : b->fenders[i - b->nlines].contact;
        double d = hypot(hypot(p[0] - m->reference[0], p[1] - m->reference[1]),
                         p[2] - m->reference[2]);
        s = fmax(s, d);
    }
    return s;
}

static int jacobian(const moor_model *m, int fixed, const double x[6], double J[36])
{
    for (int j = 0; j < 6; j++) {
        double h = 1e-6, xp[6], xm[6], gp[6], gm[6];
        memcpy(xp, x, sizeof xp);
        memcpy(xm, x, sizeof xm);
        xp[j] += h;
        xm[j] -= h;
        residual(m, fixed, xp, gp);
        residual(m, fixed, xm, gm);
        for (int i = 0; i < 6; i++)
            J[6 * i + j] = (gp[i] - gm[i]) / (2 * h);
    }
    return 0;
}

int moor_equilibrium(const moor_model *m, int pretension_here, double x[6], double *res,
                     int *iterations, hk_error *err)
{
    double scale = length_scale(m), g[6];
    memset(x, 0, 6 * sizeof *x);
    residual(m, pretension_here, x, g);
    double r = norm(g, scale);
    int it = 0;
    for (; it < 100 && r > 1e-6; it++) {
        double J[36], dx[6];
        int piv[6];
        jacobian(m, pretension_here, x, J);
        if (moor_lu(J, piv))
            return hk_fail(err, HK_EINVAL, "no static equilibrium: the restoring matrix "
                           "(hydrostatics, springs, lines, fenders) is singular at it. "
                           "Add lines or springs in surge, sway and yaw");
        for (int i = 0; i < 6; i++)
            dx[i] = -g[i];
        moor_lu_solve(J, piv, dx);
        double step = 1, xn[6], gn[6], rn = r;
        for (int k = 0; k < 30; k++, step *= 0.5) {
            for (int i = 0; i < 6; i++)
                xn[i] = x[i] + step * dx[i];
            residual(m, pretension_here, xn, gn);
            rn = norm(gn, scale);
            if (rn < r)
                break;
        }
        if (!(rn < r))
            break;
        memcpy(x, xn, sizeof xn);
        memcpy(g, gn, sizeof gn);
        r = rn;
    }
    *res = r;
    *iterations = it;
    if (!isfinite(r) || r > 1)
        return hk_fail(err, HK_EINVAL, "no static equilibrium: Newton stopped at a residual "
                       "of %g N after %d iterations", r, it);
    return HK_OK;
}
