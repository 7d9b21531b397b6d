/* welch.c -- Welch's averaged periodogram with FFTW (hk_signal.h). */
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>

#include "hk_signal.h"

#define TWO_PI 6.28318530717958647692

struct hk_welch {
    size_t n;          /* segment length N */
    size_t noverlap;   /* samples shared by consecutive segments */
    size_t nf;         /* N/2 + 1 frequencies */
    double dt;         /* sampling step, s */
    double scale;      /* dt / (2 pi sum w^2): |X|^2 to one-sided-less density */
    double *window;    /* [n] */
    double *acc;       /* [nf] running sum of |X|^2 over segments */
    double *in;        /* [n], fftw_malloc'ed (aligned for SIMD) */
    fftw_complex *out; /* [nf], fftw_malloc'ed */
    fftw_plan plan;
};

void hk_welch_options_init(hk_welch_options *opt)
{
    opt->segment = HK_WELCH_SEGMENT;
    opt->overlap = HK_WELCH_OVERLAP;
    opt->window = HK_WINDOW_BARTLETT;
}

int hk_welch_options_check(const hk_welch_options *opt, hk_error *err)
{
    if (opt->segment < 2)
        return hk_fail(err, HK_EINVAL, "--segment %zu: a segment needs at least 2 samples",
                       opt->segment);
    if (!(opt->overlap >= 0.0 && opt->overlap < 1.0))
        return hk_fail(err, HK_EINVAL, "--overlap %g: must be in [0, 1)", opt->overlap);
    if (!hk_window_name(opt->window))
        return hk_fail(err, HK_EINVAL, "--window: unknown window %d", (int)opt->window);
    return HK_OK;
}

void hk_welch_free(hk_welch *w)
{
    if (!w)
        return;
    if (w->plan)
        fftw_destroy_plan(w->plan);
    fftw_free(w->in);
    fftw_free(w->out);
    free(w->window);
    free(w->acc);
    free(w);
}

/* Window, its power and the FFTW plan.  FFTW_ESTIMATE picks the plan from
 * heuristics only, so the same input gives the same bits on every run
 * (FFTW_MEASURE would time candidate plans and could pick another). */
static int welch_setup(hk_welch *w, hk_window window, hk_error *err)
{
    w->window = malloc(w->n * sizeof *w->window);
    w->acc = malloc(w->nf * sizeof *w->acc);
    w->in = fftw_malloc(w->n * sizeof *w->in);
    w->out = fftw_malloc(w->nf * sizeof *w->out);
    if (!w->window || !w->acc || !w->in || !w->out)
        return hk_fail(err, HK_ENOMEM, "out of memory for a segment of %zu samples", w->n);
    hk_window_fill(window, w->n, w->window);
    double power = 0.0;
    for (size_t i = 0; i < w->n; i++)
        power += w->window[i] * w->window[i];
    w->scale = w->dt / (TWO_PI * power);
    w->plan = fftw_plan_dft_r2c_1d((int)w->n, w->in, w->out, FFTW_ESTIMATE);
    if (!w->plan)
        return hk_fail(err, HK_ENOMEM, "FFTW could not plan a transform of %zu points", w->n);
    return HK_OK;
}

int hk_welch_new(hk_welch **out, const hk_welch_options *opt, double dt, hk_error *err)
{
    *out = NULL;
    int rc = hk_welch_options_check(opt, err);
    if (rc)
        return rc;
    if (!(dt > 0.0 && isfinite(dt)))
        return hk_fail(err, HK_EINVAL, "sampling step %g s: must be positive", dt);
    if (opt->segment > (size_t)INT32_MAX)
        return hk_fail(err, HK_EINVAL, "--segment %zu: too long for one transform",
                       opt->segment);
    hk_welch *w = calloc(1, sizeof *w);
    if (!w)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    w->n = opt->segment;
    w->noverlap = (size_t)floor(opt->overlap * (double)opt->segment);
    w->nf = w->n / 2 + 1;
    w->dt = dt;
    rc = welch_setup(w, opt->window, err);
    if (rc) {
        hk_welch_free(w);
        return rc;
    }
    *out = w;
    return HK_OK;
}

size_t hk_welch_nfreq(const hk_welch *w) { return w->nf; }

double hk_welch_domega(const hk_welch *w) { return TWO_PI / ((double)w->n * w->dt); }

size_t hk_welch_noverlap(const hk_welch *w) { return w->noverlap; }

void hk_welch_omega(const hk_welch *w, double *omega)
{
    double dw = hk_welch_domega(w);
    for (size_t j = 0; j < w->nf; j++)
        omega[j] = (double)j * dw;
}

size_t hk_welch_nsegments(const hk_welch *w, size_t nt)
{
    if (nt < w->n)
        return 0;
    return (nt - w->n) / (w->n - w->noverlap) + 1;
}

/* One segment: remove its mean (of the raw samples, as scipy's
 * detrend='constant'), window, transform, add |X|^2 to acc. */
static void welch_segment(hk_welch *w, const double *x, size_t stride)
{
    double mean = 0.0;
    for (size_t i = 0; i < w->n; i++)
        mean += x[i * stride];
    mean /= (double)w->n;
    for (size_t i = 0; i < w->n; i++)
        w->in[i] = (x[i * stride] - mean) * w->window[i];
    fftw_execute(w->plan);
    for (size_t j = 0; j < w->nf; j++)
        w->acc[j] += w->out[j][0] * w->out[j][0] + w->out[j][1] * w->out[j][1];
}

int hk_welch_channel(hk_welch *w, const double *x, size_t nt, size_t stride, double *psd,
                     size_t psd_stride, hk_error *err)
{
    size_t k = hk_welch_nsegments(w, nt);
    if (k == 0)
        return hk_fail(err, HK_EINVAL, "%zu samples, shorter than one segment of %zu", nt,
                       w->n);
    for (size_t j = 0; j < w->nf; j++)
        w->acc[j] = 0.0;
    size_t step = w->n - w->noverlap;
    for (size_t s = 0; s < k; s++)
        welch_segment(w, x + s * step * stride, stride);
    /* One-sided: every bin but DC and (N even) Nyquist holds the power of
     * its negative-frequency twin too. */
    double scale = w->scale / (double)k;
    for (size_t j = 0; j < w->nf; j++) {
        int single = j == 0 || (w->n % 2 == 0 && j == w->nf - 1);
        psd[j * psd_stride] = w->acc[j] * scale * (single ? 1.0 : 2.0);
    }
    return HK_OK;
}
