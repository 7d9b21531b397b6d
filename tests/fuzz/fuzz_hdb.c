/*
 * fuzz_hdb.c -- fuzz target for the HDB stream reader (lib/hdb).
 *
 * Each input is read
 *   1. whole, with hdb_read_set(), and
 *   2. record by record with the streaming reader, loading, skipping or
 *      copying each record into a writer on a memory stream,
 * once as it is and once with every checksum recomputed ("fixed up"), since
 * a mutation almost never leaves an XXH64 valid and the parser behind the
 * checks would otherwise be out of the fuzzer's reach.
 *
 * Besides "no crash, no leak, no undefined behaviour" it checks what the
 * format promises: a stream that reads back without error is written out
 * again byte for byte (pass-through by copy, and re-encoding by load + put),
 * apart from the stream header whose minor version the writer sets to its
 * own.
 */
#include "fuzz.h"
#include "hdb.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <xxhash.h>

#define STREAM_HEADER 32
#define RECORD_FIXED 24

enum op { OP_LOAD, OP_SKIP, OP_COPY, OP_MIXED };

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static uint64_t rd64(const uint8_t *p) { return (uint64_t)rd32(p) | (uint64_t)rd32(p + 4) << 32; }

static void wr64(uint8_t *p, uint64_t v)
{
    for (int i = 0; i < 8; i++)
        p[i] = (uint8_t)(v >> (8 * i));
}

/* A read-only FILE over the bytes; fmemopen refuses size 0. */
static FILE *open_bytes(const uint8_t *data, size_t size)
{
    if (size == 0)
        return fopen("/dev/null", "rb");
    return fmemopen((void *)data, size, "rb");
}

/* out must repeat in after the stream header, and not be longer. */
static void check_same(const char *what, const uint8_t *in, size_t in_len, const char *out,
                       size_t out_len)
{
    if (out_len < STREAM_HEADER || out_len > in_len ||
        memcmp(out + STREAM_HEADER, in + STREAM_HEADER, out_len - STREAM_HEADER) != 0)
        fuzz_fail(what, in, in_len);
}

/* Pass 1: the whole-stream reader; returns its status. */
static int whole_pass(const uint8_t *data, size_t size)
{
    FILE *fp = open_bytes(data, size);
    if (!fp)
        return HK_EIO;
    hk_error err;
    hdb_set *set = NULL;
    int rc = hdb_read_set(fp, "fuzz", &set, &err);
    fclose(fp);
    if (rc == HK_OK) {
        char *out = NULL;
        size_t out_len = 0;
        FILE *wp = open_memstream(&out, &out_len);
        if (wp) {
            int wrc = hdb_write_set(wp, "mem", set, &err);
            fclose(wp);
            if (wrc != HK_OK)
                fuzz_fail("a set that was read cannot be written", data, size);
            /* hdb_read_set refuses trailing bytes, so the sizes must agree */
            if (out_len != size)
                fuzz_fail("read + write changed the stream size", data, size);
            check_same("read + write changed the stream", data, size, out, out_len);
        }
        free(out);
    }
    hdb_set_free(set);
    return rc;
}

/* Pass 2: the streaming reader with one kind of operation per record. */
static int stream_pass(const uint8_t *data, size_t size, enum op mode)
{
    FILE *fp = open_bytes(data, size);
    if (!fp)
        return HK_EIO;
    char *out = NULL;
    size_t out_len = 0;
    FILE *wp = open_memstream(&out, &out_len);
    hk_error err;
    hdb_reader *rd = NULL;
    hdb_writer *wr = NULL;
    int rc = wp ? hdb_reader_open(&rd, fp, "fuzz", &err) : HK_ENOMEM;
    if (rc == HK_OK)
        rc = hdb_writer_open(&wr, wp, "mem", &err);
    const hdb_record *info;
    while (rc == HK_OK && (rc = hdb_reader_next(rd, &info, &err)) == 1) {
        enum op op = mode == OP_MIXED ? (enum op)(hdb_reader_index(rd) % 3) : mode;
        /* A payload longer than the input cannot be there; loading it would
         * only measure the allocator (the reader allocates before reading). */
        if (op == OP_LOAD && info->nbytes > size)
            op = OP_SKIP;
        (void)hdb_reader_minor(rd);
        if (op == OP_LOAD) {
            hdb_record *rec = NULL;
            rc = hdb_reader_load(rd, &rec, &err);
            if (rc == HK_OK)
                rc = hdb_writer_put(wr, rec, &err);
            hdb_record_free(rec);
        } else if (op == OP_SKIP) {
            rc = hdb_reader_skip(rd, &err);
        } else {
            rc = hdb_reader_copy(rd, wr, &err);
        }
    }
    if (rc == HK_OK)
        rc = hdb_writer_finish(wr, &err);
    /* a reader at the end keeps saying so */
    if (rc == HK_OK && hdb_reader_next(rd, &info, &err) != 0)
        fuzz_fail("reader did not stay at the end", data, size);
    hdb_writer_free(wr);
    hdb_reader_free(rd);
    fclose(fp);
    if (wp)
        fclose(wp);
    if (rc == HK_OK && (mode == OP_LOAD || mode == OP_COPY))
        check_same(mode == OP_LOAD ? "load + put changed the stream" : "copy changed the stream",
                   data, size, out, out_len);
    free(out);
    return rc;
}

/* Recomputes every checksum where the structure allows it to be found.  A
 * record whose payload would run past the end is left alone, so it fails
 * its header check rather than asking for its (possibly huge) payload. */
static void fix_hashes(uint8_t *p, size_t n)
{
    if (n < STREAM_HEADER)
        return;
    wr64(p + 24, XXH64(p, 24, 0));
    size_t pos = STREAM_HEADER;
    while (pos + 4 <= n) {
        uint8_t *r = p + pos;
        if (memcmp(r, "HEND", 4) == 0) {
            if (n - pos >= 20)
                wr64(r + 12, XXH64(r, 12, 0));
            return;
        }
        if (memcmp(r, "HREC", 4) != 0 || n - pos < RECORD_FIXED)
            return;
        uint64_t h = rd32(r + 12), len = rd64(r + 16);
        if (h < RECORD_FIXED || h > n - pos - 8 || len > n - pos - h - 8)
            return;
        wr64(r + h, XXH64(r, (size_t)h, 0));
        if (len + 8 > n - pos - h - 8)
            return;
        XXH64_state_t *st = XXH64_createState();
        if (!st)
            return;
        XXH64_reset(st, 0);
        XXH64_update(st, r, (size_t)h);
        XXH64_update(st, r + h + 8, (size_t)len);
        wr64(r + h + 8 + len, XXH64_digest(st));
        XXH64_freeState(st);
        pos += (size_t)(h + 16 + len);
    }
}

static void run_all(const uint8_t *data, size_t size)
{
    int whole = whole_pass(data, size);
    int load = stream_pass(data, size, OP_LOAD);
    int copy = stream_pass(data, size, OP_COPY);
    (void)stream_pass(data, size, OP_SKIP);
    (void)stream_pass(data, size, OP_MIXED);
    /* what reads whole also streams; the converse holds up to trailing bytes */
    if (whole == HK_OK && (load != HK_OK || copy != HK_OK))
        fuzz_fail("hdb_read_set accepts a stream the streaming reader refuses", data, size);
    (void)copy;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    run_all(data, size);
    uint8_t *fixed = malloc(size ? size : 1);
    if (!fixed)
        return 0;
    memcpy(fixed, data, size);
    fix_hashes(fixed, size);
    if (memcmp(fixed, data, size) != 0)
        run_all(fixed, size);
    free(fixed);
    return 0;
}
