/*
 * mkseeds.c -- writes the seed streams of tests/fuzz/corpus/fuzz_hdb/.
 *
 *   mkseeds DIR
 *
 * Small, valid HDB streams that between them use every type, attribute
 * handling, empty and text payloads, provenance records and a newer minor
 * version, plus a few damaged ones (truncated, flipped bits) so that the
 * error paths are in the corpus from the start.  The output is
 * deterministic; rerun it after a format change and commit the files.
 */
#include "hdb.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <xxhash.h>

static void die(const char *what, const hk_error *err)
{
    fprintf(stderr, "mkseeds: %s: %s\n", what, err ? err->msg : "failed");
    exit(1);
}

static void put(hdb_set *set, hdb_record *rec)
{
    hk_error err;
    if (hdb_set_put(set, rec, &err))
        die("put", &err);
}

static hdb_record *array(const char *name, hdb_type type, int ndims, const uint64_t *dims)
{
    hdb_record *r;
    hk_error err;
    if (hdb_record_new(&r, name, type, ndims, dims, &err))
        die(name, &err);
    double *d = r->data;
    if (type == HDB_F64 || type == HDB_C128)
        for (size_t i = 0; i < r->nbytes / 8; i++)
            d[i] = (double)i * 0.25 - 1.5;
    else if (type == HDB_I64)
        for (size_t i = 0; i < r->nbytes / 8; i++)
            ((int64_t *)r->data)[i] = (int64_t)i - 2;
    return r;
}

static void to_memory(const hdb_set *set, unsigned char **buf, size_t *len)
{
    char *p = NULL;
    FILE *fp = open_memstream(&p, len);
    hk_error err;
    if (!fp || hdb_write_set(fp, "mem", set, &err))
        die("write", &err);
    fclose(fp);
    *buf = (unsigned char *)p;
}

static void save(const char *dir, const char *name, const unsigned char *buf, size_t len)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "wb");
    if (!fp || fwrite(buf, 1, len, fp) != len || fclose(fp) != 0) {
        perror(path);
        exit(1);
    }
}

static void save_set(const char *dir, const char *name, hdb_set *set)
{
    unsigned char *buf;
    size_t len;
    to_memory(set, &buf, &len);
    save(dir, name, buf, len);
    free(buf);
    hdb_set_free(set);
}

static hdb_set *new_set(void)
{
    hdb_set *set;
    hk_error err;
    if (hdb_set_new(&set, &err))
        die("set", &err);
    return set;
}

static hdb_set *all_types(void)
{
    hdb_set *set = new_set();
    hdb_record *r;
    hk_error err;
    if (hdb_record_scalar(&r, "env/rho", 1025.0, "kg/m^3", "water density", &err))
        die("scalar", &err);
    put(set, r);
    uint64_t d3[3] = {2, 3, 2};
    r = array("hydro/added_mass", HDB_F64, 3, d3);
    hdb_record_set_attr(r, "units", "kg", &err);
    put(set, r);
    uint64_t d2[2] = {2, 2};
    put(set, array("hydro/excitation", HDB_C128, 2, d2));
    uint64_t d1 = 3;
    put(set, array("body/index", HDB_I64, 1, &d1));
    if (hdb_record_text(&r, "note", "text \xc3\xa9t\xc3\xa9 \xe2\x86\x92 ok", &err))
        die("text", &err);
    hdb_record_set_attr(r, "description", "", &err);
    put(set, r);
    uint64_t d0[2] = {0, 6};
    put(set, array("empty", HDB_F64, 2, d0));
    return set;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: mkseeds DIR\n");
        return 2;
    }
    const char *dir = argv[1];
    hk_error err;

    save_set(dir, "empty-stream.hdb", new_set());
    save_set(dir, "all-types.hdb", all_types());

    /* six dimensions, many attributes */
    hdb_set *set = new_set();
    uint64_t d6[6] = {1, 2, 1, 2, 1, 2};
    hdb_record *r = array("a/b/c.d+e-f_g", HDB_F64, 6, d6);
    for (int i = 0; i < 8; i++) {
        char key[16], value[32];
        snprintf(key, sizeof key, "key_%d", i);
        snprintf(value, sizeof value, "value %d", i * 7);
        hdb_record_set_attr(r, key, value, &err);
    }
    put(set, r);
    save_set(dir, "six-dims.hdb", set);

    /* provenance records as the tools write them */
    setenv("SOURCE_DATE_EPOCH", "0", 1);
    set = new_set();
    char *args[] = {"wamit2db", "run dir/tanker", "-q", NULL};
    for (uint64_t k = 0; k < 2; k++) {
        if (hdb_history_record(&r, k, k ? "hdb" : "wamit2db", "0.1.0", 3, args, &err))
            die("history", &err);
        put(set, r);
    }
    save_set(dir, "history.hdb", set);

    /* the same stream written by a newer minor version */
    unsigned char *buf;
    size_t len;
    set = all_types();
    to_memory(set, &buf, &len);
    hdb_set_free(set);
    buf[10] = 7;
    uint64_t h = XXH64(buf, 24, 0);
    for (int i = 0; i < 8; i++)
        buf[24 + i] = (unsigned char)(h >> (8 * i));
    save(dir, "minor-7.hdb", buf, len);
    free(buf);

    /* damage: cut inside a payload, a flipped payload bit, a newer major */
    set = all_types();
    to_memory(set, &buf, &len);
    hdb_set_free(set);
    save(dir, "truncated.hdb", buf, len / 2);
    buf[len - 40] ^= 0x10;
    save(dir, "bit-flip.hdb", buf, len);
    buf[len - 40] ^= 0x10;
    buf[8] = 2;
    save(dir, "major-2.hdb", buf, len);
    free(buf);
    return 0;
}
