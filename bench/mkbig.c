/*
 * mkbig.c -- writes a large HDB stream for the pipe benchmark.
 *
 *   mkbig [MB] > big.hdb
 *
 * About MB megabytes (default 1024): big f64 records of at most 256 MB
 * each, with small records (scalars, a text, a short array) between them,
 * so that a reader meets both kinds.  The values are not constant, so
 * nothing downstream can cheat on them.
 */
#include "hdb.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BIG_RECORD_BYTES ((uint64_t)256 << 20)

static int fail(const hk_error *err)
{
    fprintf(stderr, "mkbig: %s\n", err->msg);
    return 1;
}

static int put_small(hdb_writer *wr, unsigned k, hk_error *err)
{
    char name[64];
    hdb_record *rec;
    snprintf(name, sizeof name, "small/scalar_%u", k);
    int rc = hdb_record_scalar(&rec, name, 1000.0 + k, "kg/m^3", "a small record", err);
    if (!rc)
        rc = hdb_writer_put(wr, rec, err);
    hdb_record_free(rec);
    if (rc)
        return rc;
    uint64_t dims[2] = {6, 6};
    snprintf(name, sizeof name, "small/matrix_%u", k);
    if ((rc = hdb_record_new(&rec, name, HDB_F64, 2, dims, err)) != HK_OK)
        return rc;
    for (int i = 0; i < 36; i++)
        ((double *)rec->data)[i] = i * 0.5 + k;
    rc = hdb_writer_put(wr, rec, err);
    hdb_record_free(rec);
    return rc;
}

int main(int argc, char **argv)
{
    uint64_t mb = argc > 1 ? strtoull(argv[1], NULL, 10) : 1024;
    if (mb == 0) {
        fprintf(stderr, "usage: mkbig [MB] > big.hdb\n");
        return 2;
    }
    hk_error err;
    hdb_writer *wr;
    if (hdb_writer_open(&wr, stdout, "stdout", &err))
        return fail(&err);
    hdb_record *text;
    if (hdb_record_text(&text, "note", "benchmark stream written by bench/mkbig", &err) ||
        hdb_writer_put(wr, text, &err))
        return fail(&err);
    hdb_record_free(text);
    uint64_t left = mb << 20;
    for (unsigned k = 0; left > 0; k++) {
        if (put_small(wr, k, &err))
            return fail(&err);
        uint64_t n = left < BIG_RECORD_BYTES ? left : BIG_RECORD_BYTES;
        uint64_t dims[2] = {n / 8 / 1024, 1024};
        if (dims[0] == 0)
            break;
        char name[64];
        snprintf(name, sizeof name, "big/array_%u", k);
        hdb_record *rec;
        if (hdb_record_new(&rec, name, HDB_F64, 2, dims, &err))
            return fail(&err);
        double *d = rec->data;
        for (uint64_t i = 0; i < dims[0] * dims[1]; i++)
            d[i] = (double)(i % 1000003) * 1e-3;
        if (hdb_writer_put(wr, rec, &err))
            return fail(&err);
        left -= rec->nbytes;
        hdb_record_free(rec);
    }
    if (hdb_writer_finish(wr, &err))
        return fail(&err);
    hdb_writer_free(wr);
    return 0;
}
