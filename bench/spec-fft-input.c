/* spec-fft-input -- the input of bench/spec-fft.sh: 3 h of a moored ship
 * at 0.5 s (22,000 samples), ts/motion [nt][6] and ts/line_tension [nt][14],
 * 20 channels of deterministic pseudo-random narrow- and broad-band signal.
 *
 *   spec-fft-input [NT] > in.hdb */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "hdb.h"

static double uniform(uint64_t *s)   /* splitmix64 -> [0, 1) */
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return (double)((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
}

static hdb_record *channels(const char *name, size_t nt, size_t nc, double dt, const char *units,
                            uint64_t *seed)
{
    uint64_t dims[2] = {nt, nc};
    hdb_record *rec;
    hk_error err;
    if (hdb_record_new(&rec, name, HDB_F64, 2, dims, &err) ||
        hdb_record_describe(rec, units, "benchmark signal", &err))
        exit(1);
    double *x = rec->data;
    for (size_t c = 0; c < nc; c++) {
        double w1 = 0.02 + 0.1 * uniform(seed), w2 = 0.4 + 0.6 * uniform(seed);
        double p1 = 6.283 * uniform(seed), p2 = 6.283 * uniform(seed);
        for (size_t i = 0; i < nt; i++) {
            double t = (double)i * dt;
            x[i * nc + c] = sin(w1 * t + p1) + 0.5 * sin(w2 * t + p2) + 0.2 * (uniform(seed) - 0.5);
        }
    }
    return rec;
}

int main(int argc, char **argv)
{
    size_t nt = argc > 1 ? (size_t)strtoull(argv[1], NULL, 10) : 22000;
    double dt = 0.5;
    uint64_t seed = 2024, d = nt;
    hdb_set *set;
    hdb_record *t;
    hk_error err;
    if (hdb_set_new(&set, &err) || hdb_record_new(&t, "ts/time", HDB_F64, 1, &d, &err))
        return 1;
    for (size_t i = 0; i < nt; i++)
        ((double *)t->data)[i] = (double)i * dt;
    hdb_record_describe(t, "s", "time", &err);
    if (hdb_set_put(set, t, &err) ||
        hdb_set_put(set, channels("ts/motion", nt, 6, dt, "m, m, m, rad, rad, rad", &seed), &err) ||
        hdb_set_put(set, channels("ts/line_tension", nt, 14, dt, "N", &seed), &err) ||
        hdb_write_set(stdout, "stdout", set, &err)) {
        fprintf(stderr, "spec-fft-input: %s\n", err.msg);
        return 1;
    }
    hdb_set_free(set);
    return 0;
}
