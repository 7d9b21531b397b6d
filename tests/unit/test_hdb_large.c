/* test_hdb_large.c -- 64-bit sizes: a reader steps over a 5 GiB record (more
 * than any 32-bit size could say) read from a generated stream, verifying its
 * checksum, in bounded memory.  The stream is produced on the fly by a custom
 * FILE, so the test needs neither 5 GiB of memory nor of disk. */
#define _GNU_SOURCE
#include "check.h"
#include "hdb.h"

#include <stdlib.h>
#include <string.h>
#include <xxhash.h>

#define PAYLOAD ((uint64_t)5 << 30)

typedef struct {
    unsigned char prefix[128], suffix[64];
    size_t prefix_len, suffix_len;
    uint64_t pos;   /* bytes served so far */
} generated;

static void put64(unsigned char *p, uint64_t v)
{
    for (int i = 0; i < 8; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

/* Serves prefix, then PAYLOAD zero bytes, then suffix. */
static ssize_t serve(void *cookie, char *buf, size_t size)
{
    generated *g = cookie;
    uint64_t total = g->prefix_len + PAYLOAD + g->suffix_len;
    size_t n = 0;
    while (n < size && g->pos < total) {
        uint64_t at = g->pos;
        size_t chunk;
        if (at < g->prefix_len) {
            chunk = (size_t)(g->prefix_len - at) < size - n ? (size_t)(g->prefix_len - at) : size - n;
            memcpy(buf + n, g->prefix + at, chunk);
        } else if (at < g->prefix_len + PAYLOAD) {
            uint64_t left = g->prefix_len + PAYLOAD - at;
            chunk = left < size - n ? (size_t)left : size - n;
            memset(buf + n, 0, chunk);
        } else {
            uint64_t off = at - g->prefix_len - PAYLOAD;
            chunk = (size_t)(g->suffix_len - off) < size - n ? (size_t)(g->suffix_len - off) : size - n;
            memcpy(buf + n, g->suffix + off, chunk);
        }
        n += chunk;
        g->pos += chunk;
    }
    return (ssize_t)n;
}

static void build(generated *g)
{
    /* the stream header, as the library writes it */
    char *mem = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&mem, &len);
    hdb_writer *wr;
    hk_error err;
    hdb_writer_open(&wr, fp, "mem", &err);
    hdb_writer_free(wr);
    fclose(fp);
    memcpy(g->prefix, mem, 32);
    free(mem);
    /* one f64 record "big" of PAYLOAD bytes, by hand from the spec */
    unsigned char *h = g->prefix + 32;
    memset(h, 0, 35);
    memcpy(h, "HREC", 4);
    h[4] = 1;   /* f64 */
    h[5] = 1;   /* one dimension */
    h[6] = 3;   /* name length */
    h[12] = 35; /* header length */
    put64(h + 16, PAYLOAD);
    put64(h + 24, PAYLOAD / 8);
    memcpy(h + 32, "big", 3);
    put64(h + 35, XXH64(h, 35, 0));
    g->prefix_len = 32 + 35 + 8;
    XXH64_state_t *st = XXH64_createState();
    XXH64_reset(st, 0);
    XXH64_update(st, h, 35);
    static unsigned char zeros[1 << 20];
    for (uint64_t done = 0; done < PAYLOAD; done += sizeof zeros)
        XXH64_update(st, zeros, sizeof zeros);
    put64(g->suffix, XXH64_digest(st));
    XXH64_freeState(st);
    unsigned char *e = g->suffix + 8;
    memcpy(e, "HEND", 4);
    put64(e + 4, 1);
    put64(e + 12, XXH64(e, 12, 0));
    g->suffix_len = 8 + 20;
    g->pos = 0;
}

int main(void)
{
    static generated g;
    build(&g);
    cookie_io_functions_t io = {.read = serve};
    FILE *fp = fopencookie(&g, "rb", io);
    CHECK(fp != NULL);
    hdb_reader *rd;
    hk_error err;
    const hdb_record *info;
    CHECK(hdb_reader_open(&rd, fp, "generated", &err) == 0);
    CHECK(hdb_reader_next(rd, &info, &err) == 1);
    CHECK(info->nbytes == PAYLOAD && info->dims[0] == PAYLOAD / 8);
    int rc = hdb_reader_skip(rd, &err);
    if (rc)
        fprintf(stderr, "%s\n", err.msg);
    CHECK(rc == 0);
    CHECK(hdb_reader_next(rd, &info, &err) == 0);
    hdb_reader_free(rd);
    fclose(fp);
    /* one flipped payload byte deep inside is caught */
    g.suffix[0] ^= 1;
    g.pos = 0;
    fp = fopencookie(&g, "rb", io);
    hdb_reader_open(&rd, fp, "generated", &err);
    hdb_reader_next(rd, &info, &err);
    CHECK(hdb_reader_skip(rd, &err) == HK_ECHECKSUM);
    hdb_reader_free(rd);
    fclose(fp);
    return check_summary("test_hdb_large");
}
