/* mkhydro -- writes a synthetic radiation database for bench/irf.sh:
 *   mkhydro NW M > hydro.hdb
 * NW frequencies 0.01 .. 5 rad/s, an M x M system (all entries non-zero),
 * B_ij = b_ij w^2 exp(-w^2) style peaks, A from a matching shape. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "hdb.h"

static int put(hdb_writer *wr, hdb_record *r, const char *units, hk_error *err)
{
    int rc = hdb_record_describe(r, units, "synthetic", err);
    if (!rc)
        rc = hdb_writer_put(wr, r, err);
    hdb_record_free(r);
    return rc;
}

int main(int argc, char **argv)
{
    size_t nw = argc > 1 ? (size_t)atol(argv[1]) : 500, m = argc > 2 ? (size_t)atol(argv[2]) : 6;
    if (nw < 2 || m < 1) {
        fprintf(stderr, "usage: mkhydro NW M > hydro.hdb\n");
        return 2;
    }
    hk_error err;
    hdb_writer *wr;
    uint64_t d1[1] = {nw}, d2[2] = {m, m}, d3[3] = {nw, m, m};
    hdb_record *w, *a, *b, *ainf_rec;
    int rc = hdb_writer_open(&wr, stdout, "stdout", &err);
    rc = rc ? rc : hdb_record_new(&w, "hydro/omega", HDB_F64, 1, d1, &err);
    rc = rc ? rc : hdb_record_new(&a, "hydro/added_mass", HDB_F64, 3, d3, &err);
    rc = rc ? rc : hdb_record_new(&b, "hydro/damping", HDB_F64, 3, d3, &err);
    rc = rc ? rc : hdb_record_new(&ainf_rec, "hydro/added_mass_inf", HDB_F64, 2, d2, &err);
    if (rc) {
        fprintf(stderr, "mkhydro: %s\n", err.msg);
        return 1;
    }
    double *wd = w->data, *ad = a->data, *bd = b->data, *ainf_data = ainf_rec->data;
    for (size_t k = 0; k < nw; k++) {
        double x = 0.01 + (5.0 - 0.01) * (double)k / (double)(nw - 1);
        wd[k] = x;
        for (size_t e = 0; e < m * m; e++) {
            double s = 1.0 + 0.1 * (double)e, p = 0.5 + 0.05 * (double)(e % 7);
            bd[k * m * m + e] = s * x * x / p * exp(-x * x / (p * p));
            ad[k * m * m + e] = s * (1 + exp(-x * x / (p * p)));
        }
    }
    for (size_t e = 0; e < m * m; e++)
        ainf_data[e] = 1.0 + 0.1 * (double)e;
    rc = put(wr, w, "rad/s", &err);
    rc = rc ? rc : put(wr, a, "kg", &err);
    rc = rc ? rc : put(wr, b, "kg/s", &err);
    rc = rc ? rc : put(wr, ainf_rec, "kg", &err);
    rc = rc ? rc : hdb_writer_finish(wr, &err);
    hdb_writer_free(wr);
    if (rc)
        fprintf(stderr, "mkhydro: %s\n", err.msg);
    return rc ? 1 : 0;
}
