/* test_signal.c -- lib/signal against results that follow from the
 * definitions: windows, Parseval, the power of a sine, the level of white
 * noise, moments of a known spectrum, statistics, the time-axis check, and
 * the ts/ -> spectrum/ records with their errors. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hdb.h"
#include "hk_signal.h"

#define PI 3.14159265358979323846

/* ---- helpers ------------------------------------------------------------ */

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static double gauss(uint64_t *s)
{
    double u1 = ((double)(splitmix64(s) >> 11) + 0.5) / 9007199254740992.0;
    double u2 = (double)(splitmix64(s) >> 11) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * PI * u2);
}

static double variance(const double *x, size_t n)
{
    double st[HK_STAT_COUNT];
    hk_channel_stats(x, n, 1, st);
    return st[HK_STAT_STD] * st[HK_STAT_STD];
}

/* Welch spectrum of x[0..nt-1]; returns psd (caller frees), sets nf, dw. */
static double *spectrum(const double *x, size_t nt, double dt, size_t seg, double overlap,
                        hk_window win, size_t *nf, double *dw)
{
    hk_welch_options opt = {seg, overlap, win};
    hk_welch *w;
    hk_error err;
    if (hk_welch_new(&w, &opt, dt, &err) != HK_OK) {
        fprintf(stderr, "%s\n", err.msg);
        return NULL;
    }
    *nf = hk_welch_nfreq(w);
    *dw = hk_welch_domega(w);
    double *psd = malloc(*nf * sizeof *psd);
    int rc = psd ? hk_welch_channel(w, x, nt, 1, psd, 1, &err) : HK_ENOMEM;
    hk_welch_free(w);
    if (rc) {
        free(psd);
        return NULL;
    }
    return psd;
}

static double integral(const double *psd, size_t from, size_t to, double dw)
{
    double s = 0.0;
    for (size_t j = from; j < to; j++)
        s += psd[j] * dw;
    return s;
}

/* ---- windows -------------------------------------------------------------- */

static void test_windows(void)
{
    double w[8];
    hk_window_fill(HK_WINDOW_BARTLETT, 8, w);
    /* periodic triangle: 0, 1/4, 1/2, 3/4, 1, 3/4, 1/2, 1/4 */
    for (int i = 0; i < 8; i++)
        CHECK(fabs(w[i] - (1.0 - fabs(i / 4.0 - 1.0))) <= 1e-15);
    CHECK(w[0] == 0.0 && w[4] == 1.0);
    hk_window_fill(HK_WINDOW_HANN, 8, w);
    CHECK(w[0] == 0.0);
    CHECK_NEAR(w[4], 1.0, 1e-15);
    CHECK_NEAR(w[2], 0.5, 1e-15);
    hk_window_fill(HK_WINDOW_RECT, 8, w);
    CHECK(w[0] == 1.0 && w[7] == 1.0);
    hk_window win;
    CHECK(hk_window_parse("hann", &win) == HK_OK && win == HK_WINDOW_HANN);
    CHECK(hk_window_parse("triang", &win) == HK_EINVAL);
    CHECK(strcmp(hk_window_name(HK_WINDOW_BARTLETT), "bartlett") == 0);
}

/* ---- Parseval: the integral over omega is the variance ---------------------------- */

static void test_parseval(void)
{
    size_t nt = 1 << 17;
    double dt = 0.1, *x = malloc(nt * sizeof *x);
    uint64_t seed = 1;
    for (size_t i = 0; i < nt; i++) {
        double t = (double)i * dt;
        x[i] = 3.0 + 1.2 * sin(0.37 * t) + 0.4 * cos(1.91 * t + 1.0) + 0.3 * gauss(&seed);
    }
    double var = variance(x, nt);
    for (int win = 0; win < 3; win++) {
        size_t nf;
        double dw, *psd = spectrum(x, nt, dt, 2048, 0.5, (hk_window)win, &nf, &dw);
        CHECK(psd != NULL);
        if (!psd)
            continue;
        double m0 = integral(psd, 0, nf, dw);
        printf("parseval %-8s: integral / variance = %.6f\n", hk_window_name((hk_window)win),
               m0 / var);
        CHECK_NEAR(m0, var, 0.01);
        free(psd);
    }
    /* Exact form: rectangular window, no overlap, whole segments: the
     * integral is the mean of the segment variances to rounding. */
    size_t seg = 4096, nf, k = nt / seg;
    double dw, *psd = spectrum(x, nt, dt, seg, 0.0, HK_WINDOW_RECT, &nf, &dw), mean_var = 0.0;
    for (size_t s = 0; s < k; s++)
        mean_var += variance(x + s * seg, seg) / (double)k;
    CHECK(psd && nf == seg / 2 + 1);
    if (psd)
        CHECK_NEAR(integral(psd, 0, nf, dw), mean_var, 1e-12);
    free(psd);
    free(x);
}

/* ---- a sine of amplitude a holds power a^2/2 at its frequency ------------------- */

static void check_sine(double a, double bin, hk_window win, size_t seg, double tol)
{
    size_t nt = 50000, nf;
    double dt = 0.05, w0 = bin * 2.0 * PI / ((double)seg * dt), dw;
    double *x = malloc(nt * sizeof *x);
    for (size_t i = 0; i < nt; i++)
        x[i] = 0.25 + a * sin(w0 * (double)i * dt + 0.7);
    double *psd = spectrum(x, nt, dt, seg, 0.5, win, &nf, &dw);
    CHECK(psd != NULL);
    if (psd) {
        size_t peak = 0;
        for (size_t j = 1; j < nf; j++)
            peak = psd[j] > psd[peak] ? j : peak;
        CHECK(fabs((double)peak - bin) <= 0.5);
        size_t lo = peak > 12 ? peak - 12 : 0, hi = peak + 13 < nf ? peak + 13 : nf;
        double p = integral(psd, lo, hi, dw);
        printf("sine %-8s a = %g at bin %g: peak bin %zu, power / (a^2/2) = %.6f\n",
               hk_window_name(win), a, bin, peak, p / (a * a / 2));
        CHECK_NEAR(p, a * a / 2.0, tol);
        double mom[HK_MOM_COUNT];
        hk_spectral_moments(psd, nf, 1, dw, mom);
        CHECK_NEAR(mom[HK_MOM_M0], a * a / 2.0, 0.01);
        CHECK_NEAR(mom[HK_MOM_TZ], 2.0 * PI / w0, 0.01);
        CHECK_NEAR(mom[HK_MOM_AMP], a * sqrt(2.0), 0.01);
    }
    free(psd);
    free(x);
}

static void test_sine(void)
{
    check_sine(1.7, 100.37, HK_WINDOW_BARTLETT, 2048, 0.002);
    check_sine(1.7, 100.0, HK_WINDOW_BARTLETT, 2048, 0.002);
    check_sine(0.3, 57.5, HK_WINDOW_HANN, 1024, 0.002);
    /* rectangular, on a bin: all of the power in one bin */
    size_t nt = 8192, seg = 1024, nf;
    double dt = 0.1, w0 = 40 * 2 * PI / (seg * dt), dw, *x = malloc(nt * sizeof *x);
    for (size_t i = 0; i < nt; i++)
        x[i] = 2.0 * cos(w0 * (double)i * dt);
    double *psd = spectrum(x, nt, dt, seg, 0.0, HK_WINDOW_RECT, &nf, &dw);
    CHECK(psd != NULL);
    if (psd) {
        CHECK_NEAR(psd[40] * dw, 2.0, 1e-12);
        CHECK(psd[39] * dw < 1e-20 && psd[41] * dw < 1e-20);
    }
    free(psd);
    free(x);
}

/* ---- white noise: a flat level sigma^2 / (pi / dt) ----------------------------- */

static void test_white_noise(void)
{
    size_t nt = 1 << 19, nf;
    double dt = 0.05, sigma = 0.8, dw, *x = malloc(nt * sizeof *x);
    uint64_t seed = 7;
    for (size_t i = 0; i < nt; i++)
        x[i] = sigma * gauss(&seed);
    double *psd = spectrum(x, nt, dt, 2048, 0.5, HK_WINDOW_BARTLETT, &nf, &dw);
    CHECK(psd != NULL);
    if (psd) {
        double level = sigma * sigma / (PI / dt), mean = 0.0, worst = 0.0;
        for (size_t j = 1; j + 1 < nf; j++) {
            mean += psd[j] / (double)(nf - 2);
            worst = fmax(worst, fabs(psd[j] / level - 1.0));
        }
        printf("white noise: mean level / (sigma^2/band) = %.5f, worst bin %.3f off\n",
               mean / level, worst);
        CHECK_NEAR(mean, level, 0.01);
        CHECK(worst < 0.35);
    }
    free(psd);
    free(x);
}

/* ---- moments of a known spectrum ------------------------------------------------ */

static void test_moments(void)
{
    /* A Gaussian peak well inside the grid: the rectangle rule is exact to
     * rounding and the moments are known in closed form. */
    size_t nf = 4001;
    double dw = 0.001, w0 = 1.2, s = 0.1, *S = malloc(nf * sizeof *S);
    for (size_t j = 0; j < nf; j++) {
        double u = ((double)j * dw - w0) / s;
        S[j] = exp(-0.5 * u * u);
    }
    double m[HK_MOM_COUNT], m0 = sqrt(2 * PI) * s;
    hk_spectral_moments(S, nf, 1, dw, m);
    CHECK_NEAR(m[HK_MOM_M0], m0, 1e-10);
    CHECK_NEAR(m[HK_MOM_M1], w0 * m0, 1e-10);
    CHECK_NEAR(m[HK_MOM_M2], (w0 * w0 + s * s) * m0, 1e-10);
    CHECK_NEAR(m[HK_MOM_M4], (pow(w0, 4) + 6 * w0 * w0 * s * s + 3 * pow(s, 4)) * m0, 1e-10);
    CHECK_NEAR(m[HK_MOM_HM0], 4 * sqrt(m0), 1e-10);
    CHECK_NEAR(m[HK_MOM_TZ], 2 * PI / sqrt(w0 * w0 + s * s), 1e-10);
    CHECK_NEAR(m[HK_MOM_AMP], 2 * sqrt(m0), 1e-10);
    /* strided: the same spectrum as column 1 of [nf][2] */
    double *S2 = calloc(2 * nf, sizeof *S2), m2[HK_MOM_COUNT];
    for (size_t j = 0; j < nf; j++)
        S2[2 * j + 1] = S[j];
    hk_spectral_moments(S2 + 1, nf, 2, dw, m2);
    CHECK(memcmp(m, m2, sizeof m) == 0);
    /* all zero: Tz undefined */
    memset(S, 0, nf * sizeof *S);
    hk_spectral_moments(S, nf, 1, dw, m);
    CHECK(m[HK_MOM_M0] == 0.0 && isnan(m[HK_MOM_TZ]));
    free(S2);
    free(S);
}

static void test_stats(void)
{
    double x[] = {1e9 + 1, 1e9 + 2, 1e9 + 3, 1e9 + 4}, st[HK_STAT_COUNT];
    hk_channel_stats(x, 4, 1, st);
    CHECK_NEAR(st[HK_STAT_MEAN], 1e9 + 2.5, 1e-15);
    CHECK_NEAR(st[HK_STAT_STD], sqrt(1.25), 1e-12);   /* two passes: no cancellation */
    CHECK(st[HK_STAT_MIN] == 1e9 + 1 && st[HK_STAT_MAX] == 1e9 + 4);
    hk_channel_stats(x + 1, 2, 2, st);   /* 1e9+2, 1e9+4 */
    CHECK(st[HK_STAT_MEAN] == 1e9 + 3 && st[HK_STAT_STD] == 1.0);
}

/* ---- time axis and options ------------------------------------------------------- */

static void test_time_check(void)
{
    double t[100], dt;
    hk_error err;
    double acc = 0.0;
    for (int i = 0; i < 100; i++, acc += 0.1)
        t[i] = acc;   /* accumulated rounding is well inside the tolerance */
    CHECK(hk_time_check(t, 100, HK_TIME_RTOL, &dt, &err) == HK_OK);
    CHECK_NEAR(dt, 0.1, 1e-12);
    t[50] += 0.001;
    CHECK(hk_time_check(t, 100, HK_TIME_RTOL, &dt, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "not uniform") != NULL);
    t[50] = t[51];
    CHECK(hk_time_check(t, 100, HK_TIME_RTOL, &dt, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "not increasing") != NULL);
    t[50] = NAN;
    CHECK(hk_time_check(t, 100, HK_TIME_RTOL, &dt, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "not finite") != NULL);
    CHECK(hk_time_check(t, 1, HK_TIME_RTOL, &dt, &err) == HK_EINVAL);
}

static void test_options(void)
{
    hk_welch_options opt;
    hk_error err;
    hk_welch_options_init(&opt);
    CHECK(opt.segment == 2048 && opt.overlap == 0.5 && opt.window == HK_WINDOW_BARTLETT);
    CHECK(hk_welch_options_check(&opt, &err) == HK_OK);
    opt.overlap = 1.0;
    CHECK(hk_welch_options_check(&opt, &err) == HK_EINVAL && strstr(err.msg, "--overlap"));
    opt.overlap = -0.1;
    CHECK(hk_welch_options_check(&opt, &err) == HK_EINVAL);
    opt.overlap = NAN;
    CHECK(hk_welch_options_check(&opt, &err) == HK_EINVAL);
    opt.overlap = 0.5;
    opt.segment = 1;
    CHECK(hk_welch_options_check(&opt, &err) == HK_EINVAL && strstr(err.msg, "--segment"));
    /* segment counts as scipy.signal.welch makes them */
    hk_welch *w;
    opt.segment = 1000;
    opt.overlap = 0.5;
    CHECK(hk_welch_new(&w, &opt, 0.1, &err) == HK_OK);
    CHECK(hk_welch_nsegments(w, 10000) == 19 && hk_welch_nsegments(w, 10499) == 19);
    CHECK(hk_welch_nsegments(w, 10500) == 20 && hk_welch_nsegments(w, 999) == 0);
    CHECK(hk_welch_noverlap(w) == 500 && hk_welch_nfreq(w) == 501);
    double x[999] = {0}, psd[501];
    CHECK(hk_welch_channel(w, x, 999, 1, psd, 1, &err) == HK_EINVAL);
    hk_welch_free(w);
    opt.segment = 7;   /* odd: (N-1)/2 + 1 frequencies, only DC single */
    opt.overlap = 0.75;
    CHECK(hk_welch_new(&w, &opt, 0.1, &err) == HK_OK);
    CHECK(hk_welch_nfreq(w) == 4 && hk_welch_noverlap(w) == 5);
    hk_welch_free(w);
    CHECK(hk_welch_new(&w, &opt, 0.0, &err) == HK_EINVAL && w == NULL);
}

/* ---- records ------------------------------------------------------------------ */

static hdb_set *ts_set(size_t nt, double dt)
{
    hdb_set *set;
    hk_error err;
    hdb_record *rec;
    uint64_t d1 = nt, d2[2] = {nt, 3};
    if (hdb_set_new(&set, &err))
        return NULL;
    hdb_record_new(&rec, "ts/time", HDB_F64, 1, &d1, &err);
    for (size_t i = 0; i < nt; i++)
        ((double *)rec->data)[i] = (double)i * dt;
    hdb_set_put(set, rec, &err);
    hdb_record_new(&rec, "ts/motion", HDB_F64, 2, d2, &err);
    hdb_record_describe(rec, "m", "test", &err);
    for (size_t i = 0; i < nt; i++)
        for (int c = 0; c < 3; c++)
            ((double *)rec->data)[i * 3 + c] = c + (c + 1) * sin(0.5 * (double)i * dt);
    hdb_set_put(set, rec, &err);
    hdb_record_new(&rec, "ts/eta", HDB_F64, 1, &d1, &err);
    hdb_set_put(set, rec, &err);
    hdb_record_scalar(&rec, "ts/dt", dt, "s", "not a channel", &err);
    hdb_set_put(set, rec, &err);
    hdb_record_new(&rec, "ts/count", HDB_I64, 1, &d1, &err);
    hdb_set_put(set, rec, &err);
    return set;
}

static int spectra(hdb_set *ts, size_t seg, const char *const *names, size_t n, hdb_set **out,
                   hk_error *err)
{
    hk_welch_options opt;
    hk_welch_options_init(&opt);
    opt.segment = seg;
    hdb_set_new(out, err);
    return hk_spectra(ts, &opt, names, n, "in.hdb", *out, err);
}

static void test_records(void)
{
    hdb_set *ts = ts_set(3000, 0.2), *out;
    hk_error err;
    CHECK(spectra(ts, 512, NULL, 0, &out, &err) == HK_OK);
    CHECK(out->n == 7);   /* omega + 3 for motion + 3 for eta */
    const hdb_record *r;
    CHECK(hdb_set_get(out, "spectrum/omega", HDB_F64, 1, &r, &err) == HK_OK && r->dims[0] == 257);
    CHECK(hdb_set_get(out, "spectrum/motion", HDB_F64, 2, &r, &err) == HK_OK &&
          r->dims[0] == 257 && r->dims[1] == 3);
    CHECK(r && strcmp(hdb_record_attr(r, "units"), "m^2 s/rad") == 0);
    CHECK(r && strcmp(hdb_record_attr(r, "segments"), "10") == 0);
    CHECK(hdb_set_get(out, "spectrum_moments/motion", HDB_F64, 2, &r, &err) == HK_OK &&
          r->dims[0] == 3 && r->dims[1] == HK_MOM_COUNT);
    if (r)   /* amplitude c+1 sine: m0 = (c+1)^2 / 2 */
        for (int c = 0; c < 3; c++)
            CHECK_NEAR(((double *)r->data)[c * HK_MOM_COUNT + HK_MOM_M0], (c + 1) * (c + 1) / 2.0,
                       0.02);
    CHECK(hdb_set_get(out, "ts_stats/motion", HDB_F64, 2, &r, &err) == HK_OK &&
          r->dims[0] == 3 && r->dims[1] == HK_STAT_COUNT);
    if (r)
        CHECK_NEAR(((double *)r->data)[2 * HK_STAT_COUNT + HK_STAT_MEAN], 2.0, 0.01);
    CHECK(hdb_set_get(out, "spectrum_moments/eta", HDB_F64, 1, &r, &err) == HK_OK);
    CHECK(hdb_set_get(out, "ts_stats/eta", HDB_F64, 1, &r, &err) == HK_OK);
    hdb_set_free(out);

    const char *one[] = {"motion"}, *full[] = {"ts/eta"};
    CHECK(spectra(ts, 512, one, 1, &out, &err) == HK_OK && out->n == 4);
    CHECK(hdb_set_find(out, "spectrum/eta") == NULL);
    hdb_set_free(out);
    CHECK(spectra(ts, 512, full, 1, &out, &err) == HK_OK && out->n == 4);
    hdb_set_free(out);

    /* errors name the input and the record */
    const char *missing[] = {"nothere"}, *count[] = {"count"}, *time[] = {"time"},
               *dt[] = {"dt"}, *twice[] = {"eta", "ts/eta"};
    CHECK(spectra(ts, 512, missing, 1, &out, &err) == HK_ENOTFOUND);
    CHECK(strstr(err.msg, "in.hdb: record 'ts/nothere'") != NULL);
    hdb_set_free(out);
    CHECK(spectra(ts, 512, count, 1, &out, &err) == HK_EINVAL && strstr(err.msg, "i64"));
    hdb_set_free(out);
    CHECK(spectra(ts, 512, time, 1, &out, &err) == HK_EINVAL && strstr(err.msg, "time axis"));
    hdb_set_free(out);
    CHECK(spectra(ts, 512, dt, 1, &out, &err) == HK_EINVAL && strstr(err.msg, "first dimension"));
    hdb_set_free(out);
    CHECK(spectra(ts, 512, twice, 2, &out, &err) == HK_EINVAL && strstr(err.msg, "twice"));
    hdb_set_free(out);
    CHECK(spectra(ts, 4096, NULL, 0, &out, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "in.hdb: record 'ts/time': 3000 samples, shorter than one segment"));
    hdb_set_free(out);

    ((double *)hdb_set_find(ts, "ts/motion")->data)[1500 * 3 + 2] = NAN;
    CHECK(spectra(ts, 512, NULL, 0, &out, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "in.hdb: record 'ts/motion': not finite (nan) at row 1500 (t = 300 s), "
                          "column 2") != NULL);
    hdb_set_free(out);
    ((double *)hdb_set_find(ts, "ts/time")->data)[10] += 0.05;
    CHECK(spectra(ts, 512, NULL, 0, &out, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "in.hdb: record 'ts/time': not uniform") != NULL);
    hdb_set_free(out);
    hdb_set_remove(ts, "ts/time");
    CHECK(spectra(ts, 512, NULL, 0, &out, &err) == HK_ENOTFOUND);
    CHECK(strstr(err.msg, "ts/time") != NULL);
    hdb_set_free(out);
    hdb_set_free(ts);

    /* no channel at all; a channel whose spectrum would clash with the axis */
    ts = ts_set(3000, 0.2);
    hdb_set_remove(ts, "ts/motion");
    hdb_set_remove(ts, "ts/eta");
    CHECK(spectra(ts, 512, NULL, 0, &out, &err) == HK_ENOTFOUND && strstr(err.msg, "no time series"));
    hdb_set_free(out);
    hdb_record *rec;
    uint64_t d = 3000;
    hdb_record_new(&rec, "ts/omega", HDB_F64, 1, &d, &err);
    hdb_set_put(ts, rec, &err);
    CHECK(spectra(ts, 512, NULL, 0, &out, &err) == HK_EINVAL && strstr(err.msg, "'ts/omega'"));
    hdb_set_free(out);
    hdb_set_free(ts);
    CHECK(hk_is_ts_name("ts/x") && !hk_is_ts_name("ts/") && !hk_is_ts_name("tsx/a"));
    CHECK(hk_is_spectrum_name("spectrum/omega") && hk_is_spectrum_name("ts_stats/x") &&
          hk_is_spectrum_name("spectrum_moments/x") && !hk_is_spectrum_name("spectrumx"));
}

int main(void)
{
    test_windows();
    test_parseval();
    test_sine();
    test_white_noise();
    test_moments();
    test_stats();
    test_time_check();
    test_options();
    test_records();
    return check_summary("test_signal");
}
