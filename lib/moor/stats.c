/* Statistics of the channels after the ramp, and the free-decay analysis
 * (share/doc/moor.md, "Statistics", "Free decay"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "moor.h"

/* Statistics of one channel x[n * stride], n = n0 .. nt-1, dt apart. */
static void channel_stats(const double *x, size_t stride, size_t n0, size_t nt, double dt,
                          double out[MOOR_NSTATS])
{
    double mx = -INFINITY, mn = INFINITY, sum = 0, ss = 0;
    size_t n = nt - n0, ups = 0;
    for (size_t i = n0; i < nt; i++) {
        double v = x[i * stride];
        mx = v > mx ? v : mx;   /* fmax and fmin (a NaN sample is skipped), inline */
        mn = v < mn ? v : mn;
        sum += v;
    }
    double mean = sum / (double)n;
    for (size_t i = n0; i < nt; i++) {
        double d = x[i * stride] - mean;
        ss += d * d;
        if (i > n0 && x[(i - 1) * stride] < mean && x[i * stride] >= mean)
            ups++;
    }
    double sd = sqrt(ss / (double)n);
    /* Rayleigh maxima: the most probable largest of N cycles is
     * mean + sigma sqrt(2 ln N), N = the mean up-crossings (at least 1) */
    double cycles = ups > 1 ? (double)ups : 1;
    (void)dt;
    out[0] = mx;
    out[1] = mn;
    out[2] = mean;
    out[3] = sd;
    out[4] = 2 * sd;
    out[5] = mean + sd * sqrt(2 * log(cycles));
}

int moor_stats(const double *data, size_t nt, size_t nch, double dt, double ramp,
               double *out, hk_error *err)
{
    size_t n0 = (size_t)ceil(ramp / dt - 1e-9);
    if (n0 + 2 > nt)
        return hk_fail(err, HK_EINVAL, "no samples after the %g s ramp for statistics", ramp);
    for (size_t c = 0; c < nch; c++)
        channel_stats(data + c, nch, n0, nt, dt, out + MOOR_NSTATS * c);
    return HK_OK;
}

/* Parabola through three samples: the vertex time offset (in steps) and value. */
static void vertex(double a, double b, double c, double *off, double *v)
{
    double den = a - 2 * b + c;
    *off = den != 0 ? 0.5 * (a - c) / den : 0;
    *v = b - 0.25 * (a - c) * *off;
}

int moor_decay_analysis(const moor_result *r, int dof, double centre, double *period,
                        double *logdec, size_t *npeaks, hk_error *err)
{
    size_t n = 0;
    double t0 = 0, t1 = 0, p0 = 0, p1 = 0;
    for (size_t i = 1; i + 1 < r->nt; i++) {
        double a = r->motion[6 * (i - 1) + dof] - centre, b = r->motion[6 * i + dof] - centre;
        double c = r->motion[6 * (i + 1) + dof] - centre;
        if (!(b > 0 && b > a && b >= c))
            continue;
        double off, v;
        vertex(a, b, c, &off, &v);
        double t = r->time[i] + off * (r->time[i + 1] - r->time[i]);
        if (n == 0) {
            t0 = t;
            p0 = v;
        }
        t1 = t;
        p1 = v;
        n++;
    }
    *npeaks = n;
    if (n < 2)
        return hk_fail(err, HK_EINVAL, "mode %d: fewer than two peaks in the decay record; "
                       "run longer", dof + 1);
    *period = (t1 - t0) / (double)(n - 1);
    *logdec = log(p0 / p1) / (double)(n - 1);
    return HK_OK;
}
