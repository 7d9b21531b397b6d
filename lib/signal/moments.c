/* moments.c -- spectral moments, channel statistics, the time-axis check. */
#include <math.h>

#include "hk_signal.h"

#define TWO_PI 6.28318530717958647692

void hk_spectral_moments(const double *S, size_t nf, size_t stride, double domega,
                         double *out)
{
    double m0 = 0.0, m1 = 0.0, m2 = 0.0, m4 = 0.0;
    for (size_t j = 0; j < nf; j++) {
        double w = (double)j * domega, s = S[j * stride] * domega;
        m0 += s;
        m1 += w * s;
        m2 += w * w * s;
        m4 += w * w * w * w * s;
    }
    out[HK_MOM_M0] = m0;
    out[HK_MOM_M1] = m1;
    out[HK_MOM_M2] = m2;
    out[HK_MOM_M4] = m4;
    out[HK_MOM_HM0] = 4.0 * sqrt(m0);
    out[HK_MOM_TZ] = m2 > 0.0 ? TWO_PI * sqrt(m0 / m2) : NAN;
    out[HK_MOM_AMP] = 2.0 * sqrt(m0);
}

/* Two passes: the mean first, then the squared deviations from it, which
 * keeps the variance of a signal with a large mean (a pretensioned line)
 * accurate where sum x^2 - n mean^2 would cancel. */
void hk_channel_stats(const double *x, size_t n, size_t stride, double *out)
{
    double sum = 0.0, lo = x[0], hi = x[0];
    for (size_t i = 0; i < n; i++) {
        double v = x[i * stride];
        sum += v;
        lo = v < lo ? v : lo;
        hi = v > hi ? v : hi;
    }
    double mean = sum / (double)n, ss = 0.0;
    for (size_t i = 0; i < n; i++) {
        double d = x[i * stride] - mean;
        ss += d * d;
    }
    out[HK_STAT_MEAN] = mean;
    out[HK_STAT_STD] = sqrt(ss / (double)n);
    out[HK_STAT_MIN] = lo;
    out[HK_STAT_MAX] = hi;
}

int hk_time_check(const double *t, size_t n, double rtol, double *dt, hk_error *err)
{
    if (n < 2)
        return hk_fail(err, HK_EINVAL, "%zu sample%s: need at least 2", n, n == 1 ? "" : "s");
    for (size_t i = 0; i < n; i++)
        if (!isfinite(t[i]))
            return hk_fail(err, HK_EINVAL, "sample %zu: time %g is not finite", i, t[i]);
    /* Order first, so that swapped samples are reported as such. */
    for (size_t i = 1; i < n; i++)
        if (!(t[i] > t[i - 1]))
            return hk_fail(err, HK_EINVAL,
                           "not increasing: sample %zu (t = %.17g s) after t = %.17g s", i,
                           t[i], t[i - 1]);
    double step = (t[n - 1] - t[0]) / (double)(n - 1);
    for (size_t i = 1; i < n; i++) {
        double d = t[i] - t[i - 1];
        if (fabs(d - step) > rtol * step)
            return hk_fail(err, HK_EINVAL,
                           "not uniform: step %.17g s from sample %zu to %zu, mean step "
                           "%.17g s (relative tolerance %g)",
                           d, i - 1, i, step, rtol);
    }
    *dt = step;
    return HK_OK;
}
