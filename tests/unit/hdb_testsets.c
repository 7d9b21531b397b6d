/* hdb_testsets.c -- writes the databases the tool and Python tests use:
 *
 *   DIR/sample.hdb   one record of each type and kind of value: f64 [2][3][4],
 *                    c128 [2][2], i64 extremes, UTF-8 text with characters
 *                    JSON must escape, an empty [0][6] array, NaN and infinities
 *   DIR/whole.hdb    a small hydrodynamic database, 5 frequencies, 2 headings
 *   DIR/lo.hdb       the same restricted to frequencies 1 and 3 (0-based)
 *   DIR/hi.hdb       the same restricted to frequencies 0, 2 and 4
 *   DIR/big.hdb      one f64 [1000][1000] record "big", for the closed-pipe test
 *
 * The values are simple formulas, repeated in tests/python/test_hdb_py.py,
 * so that a reader can check them exactly.  Usage: hdb_testsets DIR */
#include "hdb.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NW 5
#define NB 2
#define M 6

static int put_new(hdb_set *set, hdb_record **rec, const char *name, hdb_type type,
                   int ndims, const uint64_t *dims, const char *units, hk_error *err)
{
    int rc = hdb_record_new(rec, name, type, ndims, dims, err);
    if (!rc && units)
        rc = hdb_record_set_attr(*rec, "units", units, err);
    if (!rc)
        rc = hdb_set_put(set, *rec, err);
    else if (*rec) {
        hdb_record_free(*rec);
        *rec = NULL;
    }
    return rc;
}

static int sample_set(hdb_set *set, hk_error *err)
{
    hdb_record *r;
    int rc = hdb_record_scalar(&r, "env/rho", 1025.0, "kg/m^3", "water density", err);
    if (!rc)
        rc = hdb_set_put(set, r, err);
    uint64_t d3[3] = {2, 3, 4};
    if (!rc && !(rc = put_new(set, &r, "hydro/added_mass", HDB_F64, 3, d3, "kg", err)))
        for (int k = 0; k < 24; k++)
            ((double *)r->data)[k] = (k * 0.5 - 3.25) / 7.0;
    uint64_t d2[2] = {2, 2};
    if (!rc && !(rc = put_new(set, &r, "hydro/excitation", HDB_C128, 2, d2, "N/m", err)))
        for (int k = 0; k < 8; k++)
            ((double *)r->data)[k] = k == 3 ? -0.0 : 1.0 / (k + 1);
    uint64_t d1 = 3;
    if (!rc && !(rc = put_new(set, &r, "body/index", HDB_I64, 1, &d1, NULL, err))) {
        ((int64_t *)r->data)[0] = INT64_MIN;
        ((int64_t *)r->data)[1] = 42;
        ((int64_t *)r->data)[2] = INT64_MAX;
    }
    if (!rc && !(rc = hdb_record_text(&r, "note",
                                      "caf\xc3\xa9 \"quoted\" back\\slash\ttab\nline 2", err))) {
        rc = hdb_record_set_attr(r, "description", "a \"text\" record", err);
        if (!rc)
            rc = hdb_set_put(set, r, err);
        else
            hdb_record_free(r);
    }
    uint64_t d0[2] = {0, 6};
    if (!rc)
        rc = put_new(set, &r, "empty", HDB_F64, 2, d0, NULL, err);
    uint64_t d4 = 4;
    if (!rc && !(rc = put_new(set, &r, "special", HDB_F64, 1, &d4, NULL, err))) {
        double *v = r->data;
        v[0] = NAN;
        v[1] = INFINITY;
        v[2] = -INFINITY;
        v[3] = 0.1;
    }
    return rc;
}

/* The value of entry k of row w (frequency index in the whole set). */
static double value(int salt, int w, int k) { return (salt * 1000 + w * 100 + k) / 7.0; }

/* A [outer][nw][inner] record (axis 1 frequency) or [nw][inner] (axis 0),
 * keeping the frequencies listed in keep[0..nkeep). */
static int freq_record(hdb_set *set, const char *name, hdb_type type, int axis, int salt,
                       const int *keep, int nkeep, const char *units, hk_error *err)
{
    uint64_t dims[3];
    if (axis == 0) {
        dims[0] = (uint64_t)nkeep, dims[1] = M, dims[2] = M;
    } else {
        dims[0] = NB, dims[1] = (uint64_t)nkeep, dims[2] = M;
    }
    hdb_record *r;
    int rc = put_new(set, &r, name, type, 3, dims, units, err);
    if (rc)
        return rc;
    int outer = axis == 0 ? 1 : NB, inner = axis == 0 ? M * M : M;
    int parts = type == HDB_C128 ? 2 : 1;
    double *v = r->data;
    for (int o = 0; o < outer; o++)
        for (int q = 0; q < nkeep; q++)
            for (int k = 0; k < inner * parts; k++)
                v[((size_t)o * nkeep + q) * inner * parts + k] =
                    value(salt + o, keep[q], k);
    return HK_OK;
}

static int hydro_set(hdb_set *set, const int *keep, int nkeep, hk_error *err)
{
    static const double omega[NW] = {0.2, 0.4, 0.6, 0.8, 1.0};
    hdb_record *r;
    int rc = hdb_record_scalar(&r, "env/rho", 1025.0, "kg/m^3", NULL, err);
    if (!rc && !(rc = hdb_set_put(set, r, err)))
        rc = hdb_record_scalar(&r, "env/g", 9.80665, "m/s^2", NULL, err);
    if (!rc && !(rc = hdb_set_put(set, r, err)))
        rc = hdb_record_scalar(&r, "env/depth", INFINITY, "m", NULL, err);
    if (!rc)
        rc = hdb_set_put(set, r, err);
    uint64_t nw = (uint64_t)nkeep, nb = NB, mm[2] = {M, M};
    if (!rc && !(rc = put_new(set, &r, "hydro/omega", HDB_F64, 1, &nw, "rad/s", err)))
        for (int q = 0; q < nkeep; q++)
            ((double *)r->data)[q] = omega[keep[q]];
    if (!rc && !(rc = put_new(set, &r, "hydro/heading", HDB_F64, 1, &nb, "deg", err))) {
        ((double *)r->data)[0] = 0;
        ((double *)r->data)[1] = 90;
    }
    if (!rc)
        rc = freq_record(set, "hydro/added_mass", HDB_F64, 0, 1, keep, nkeep, "kg", err);
    if (!rc)
        rc = freq_record(set, "hydro/damping", HDB_F64, 0, 2, keep, nkeep, "kg/s", err);
    if (!rc && !(rc = put_new(set, &r, "hydro/added_mass_inf", HDB_F64, 2, mm, "kg", err)))
        for (int k = 0; k < M * M; k++)
            ((double *)r->data)[k] = k + 0.5;
    if (!rc)
        rc = freq_record(set, "hydro/excitation", HDB_C128, 1, 3, keep, nkeep, "N/m", err);
    if (!rc)
        rc = freq_record(set, "hydro/rao", HDB_C128, 1, 5, keep, nkeep, "m/m", err);
    if (!rc)
        rc = freq_record(set, "hydro/drift_pressure", HDB_F64, 1, 7, keep, nkeep, "N/m^2",
                         err);
    if (!rc && !(rc = put_new(set, &r, "hydro/stiffness", HDB_F64, 2, mm, "N/m", err)))
        for (int k = 0; k < M * M; k++)
            ((double *)r->data)[k] = k % 7 == 0 ? 1e6 * (k + 1) : 0;
    return rc;
}

static int big_set(hdb_set *set, hk_error *err)
{
    uint64_t dims[2] = {1000, 1000};
    hdb_record *r;
    int rc = put_new(set, &r, "big", HDB_F64, 2, dims, NULL, err);
    for (size_t k = 0; !rc && k < 1000000; k++)
        ((double *)r->data)[k] = k / 3.0;
    return rc;
}

static int write_file(const char *dir, const char *name, const hdb_set *set, hk_error *err)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "wb");
    if (!fp)
        return hk_fail(err, HK_EIO, "%s: cannot create", path);
    int rc = hdb_write_set(fp, path, set, err);
    if (fclose(fp) != 0 && !rc)
        rc = hk_fail(err, HK_EIO, "%s: write error", path);
    return rc;
}

static int make(const char *dir, const char *name, const int *keep, int nkeep, hk_error *err)
{
    hdb_set *set;
    int rc = hdb_set_new(&set, err);
    if (rc)
        return rc;
    if (strcmp(name, "big.hdb") == 0)
        rc = big_set(set, err);
    else
        rc = keep ? hydro_set(set, keep, nkeep, err) : sample_set(set, err);
    if (!rc)
        rc = write_file(dir, name, set, err);
    hdb_set_free(set);
    return rc;
}

int main(int argc, char **argv)
{
    static const int all[] = {0, 1, 2, 3, 4}, lo[] = {1, 3}, hi[] = {0, 2, 4};
    if (argc != 2) {
        fprintf(stderr, "usage: hdb_testsets DIR\n");
        return 2;
    }
    hk_error err;
    int rc = make(argv[1], "sample.hdb", NULL, 0, &err);
    if (!rc)
        rc = make(argv[1], "whole.hdb", all, 5, &err);
    if (!rc)
        rc = make(argv[1], "lo.hdb", lo, 2, &err);
    if (!rc)
        rc = make(argv[1], "hi.hdb", hi, 3, &err);
    if (!rc)
        rc = make(argv[1], "big.hdb", NULL, 0, &err);
    if (rc)
        fprintf(stderr, "hdb_testsets: %s\n", err.msg);
    return rc ? 1 : 0;
}
