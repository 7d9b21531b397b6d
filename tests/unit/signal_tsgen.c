/* signal_tsgen -- writes an HDB stream of time series with known content to
 * stdout, for the spec-fft tool tests (tests/tools/spec-fft*.sh).
 *
 *   signal_tsgen KIND NT DT
 *
 * KIND:
 *   mixed       ts/time, ts/motion [nt][6] (sines of known amplitudes on
 *               means, plus noise), ts/wave_elevation [nt] (Gaussian noise),
 *               ts/line_tension [nt][2][2], and records that are not
 *               channels: env/rho, ts/seed (i64 scalar), ts/label (text),
 *               ts/short [3]
 *   sine        ts/time and ts/x = 1.5 sin(0.8 t + 0.3) + 2
 *   nonuniform  mixed, with one time step 1 % longer
 *   unsorted    mixed, with two times swapped
 *   nan         mixed, with ts/motion[nt/2][4] = NaN
 *   omega       sine, plus a channel record named ts/omega
 *
 * The noise is deterministic (splitmix64 + Box-Muller), so every run writes
 * the same bytes. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hdb.h"

#define PI 3.14159265358979323846

static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* Standard normal deviate. */
static double gauss(uint64_t *s)
{
    double u1 = ((double)(splitmix64(s) >> 11) + 0.5) / 9007199254740992.0;
    double u2 = (double)(splitmix64(s) >> 11) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(2.0 * PI * u2);
}

static hdb_record *new_f64(const char *name, int nd, const uint64_t *dims, const char *units)
{
    hdb_record *rec;
    hk_error err;
    if (hdb_record_new(&rec, name, HDB_F64, nd, dims, &err) ||
        hdb_record_describe(rec, units, "test signal", &err)) {
        fprintf(stderr, "signal_tsgen: %s\n", err.msg);
        exit(1);
    }
    return rec;
}

static void put(hdb_set *set, hdb_record *rec)
{
    hk_error err;
    if (hdb_set_put(set, rec, &err)) {
        fprintf(stderr, "signal_tsgen: %s\n", err.msg);
        exit(1);
    }
}

static hdb_record *time_axis(size_t nt, double dt)
{
    uint64_t d = nt;
    hdb_record *t = new_f64("ts/time", 1, &d, "s");
    double *v = t->data;
    for (size_t i = 0; i < nt; i++)
        v[i] = (double)i * dt;
    return t;
}

static void sine_records(hdb_set *set, size_t nt, double dt)
{
    uint64_t d = nt;
    put(set, time_axis(nt, dt));
    hdb_record *x = new_f64("ts/x", 1, &d, "m");
    for (size_t i = 0; i < nt; i++)
        ((double *)x->data)[i] = 1.5 * sin(0.8 * (double)i * dt + 0.3) + 2.0;
    put(set, x);
}

static void motion(hdb_set *set, size_t nt, double dt, uint64_t *seed)
{
    static const double amp[6] = {2.0, 1.0, 0.5, 0.05, 0.02, 0.01};
    static const double omega[6] = {0.05, 0.3, 0.6, 0.45, 0.7, 0.1};
    static const double mean[6] = {10.0, -1.0, 0.0, 0.01, 0.0, -0.2};
    uint64_t d[2] = {nt, 6};
    hdb_record *m = new_f64("ts/motion", 2, d, "m, m, m, rad, rad, rad");
    double *v = m->data;
    for (size_t i = 0; i < nt; i++)
        for (int c = 0; c < 6; c++)
            v[i * 6 + c] = mean[c] + amp[c] * sin(omega[c] * (double)i * dt + c) +
                           0.1 * amp[c] * gauss(seed);
    put(set, m);
}

static void mixed_records(hdb_set *set, size_t nt, double dt)
{
    uint64_t seed = 12345;
    hdb_record *rec;
    hk_error err;
    if (hdb_record_scalar(&rec, "env/rho", 1025.0, "kg/m^3", "water density", &err))
        exit(1);
    put(set, rec);
    put(set, time_axis(nt, dt));
    motion(set, nt, dt, &seed);
    uint64_t d1 = nt, d3[3] = {nt, 2, 2}, d0 = 3;
    hdb_record *eta = new_f64("ts/wave_elevation", 1, &d1, "m");
    for (size_t i = 0; i < nt; i++)
        ((double *)eta->data)[i] = 0.7 * gauss(&seed);
    put(set, eta);
    hdb_record *tl = new_f64("ts/line_tension", 3, d3, "N");
    for (size_t i = 0; i < 4 * nt; i++)
        ((double *)tl->data)[i] = 1e6 + 1e5 * gauss(&seed);
    put(set, tl);
    if (hdb_record_new(&rec, "ts/seed", HDB_I64, 0, NULL, &err))
        exit(1);
    *(int64_t *)rec->data = 12345;
    put(set, rec);
    if (hdb_record_text(&rec, "ts/label", "a test run", &err))
        exit(1);
    put(set, rec);
    put(set, new_f64("ts/short", 1, &d0, "m"));
}

static void spoil(hdb_set *set, const char *kind, size_t nt)
{
    double *t = hdb_set_find(set, "ts/time")->data;
    if (strcmp(kind, "nonuniform") == 0) {
        for (size_t i = nt / 3; i < nt; i++)
            t[i] += 0.01 * (t[1] - t[0]);
    } else if (strcmp(kind, "unsorted") == 0) {
        double x = t[nt / 2];
        t[nt / 2] = t[nt / 2 + 1];
        t[nt / 2 + 1] = x;
    } else if (strcmp(kind, "nan") == 0) {
        ((double *)hdb_set_find(set, "ts/motion")->data)[nt / 2 * 6 + 4] = NAN;
    }
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: signal_tsgen mixed|sine|nonuniform|unsorted|nan|omega NT DT\n");
        return 2;
    }
    const char *kind = argv[1];
    size_t nt = (size_t)strtoull(argv[2], NULL, 10);
    double dt = strtod(argv[3], NULL);
    hdb_set *set;
    hk_error err;
    if (nt < 4 || !(dt > 0) || hdb_set_new(&set, &err))
        return 2;
    if (strcmp(kind, "sine") == 0 || strcmp(kind, "omega") == 0) {
        sine_records(set, nt, dt);
        if (strcmp(kind, "omega") == 0) {
            uint64_t d = nt;
            put(set, new_f64("ts/omega", 1, &d, "m"));
        }
    } else {
        mixed_records(set, nt, dt);
        spoil(set, kind, nt);
    }
    int rc = hdb_write_set(stdout, "stdout", set, &err);
    if (rc)
        fprintf(stderr, "signal_tsgen: %s\n", err.msg);
    hdb_set_free(set);
    return rc ? 1 : 0;
}
