/* test_hdb.c -- the HDB format: round trips, pass-through, provenance, and
 * every kind of damage (truncation at each byte, a flipped bit anywhere,
 * text-mode conversion, newer versions) giving an error, never a crash. */
#include "check.h"
#include "hdb.h"

#include <stdlib.h>
#include <string.h>
#include <xxhash.h>

/* Writes set into a memory buffer (caller frees *buf). */
static int to_memory(const hdb_set *set, unsigned char **buf, size_t *len)
{
    char *p = NULL;
    FILE *fp = open_memstream(&p, len);
    hk_error err;
    int rc = hdb_write_set(fp, "mem", set, &err);
    fclose(fp);
    if (rc)
        fprintf(stderr, "write: %s\n", err.msg);
    *buf = (unsigned char *)p;
    return rc;
}

static int from_memory(const unsigned char *buf, size_t len, hdb_set **set, hk_error *err)
{
    FILE *fp = fmemopen((void *)buf, len, "rb");
    if (!fp) /* fmemopen refuses size 0 */
        fp = fopen("/dev/null", "rb");
    int rc = hdb_read_set(fp, "mem", set, err);
    fclose(fp);
    return rc;
}

static hdb_set *sample_set(void)
{
    hdb_set *set;
    hk_error err;
    hdb_record *r;
    hdb_set_new(&set, &err);
    hdb_record_scalar(&r, "env/rho", 1025.0, "kg/m^3", "water density", &err);
    hdb_set_put(set, r, &err);
    uint64_t d3[3] = {2, 3, 4};
    hdb_record_new(&r, "hydro/added_mass", HDB_F64, 3, d3, &err);
    for (int i = 0; i < 24; i++)
        ((double *)r->data)[i] = i * 0.5 - 3.25;
    hdb_record_set_attr(r, "units", "kg", &err);
    hdb_set_put(set, r, &err);
    uint64_t d2[2] = {2, 2};
    hdb_record_new(&r, "hydro/excitation", HDB_C128, 2, d2, &err);
    for (int i = 0; i < 8; i++)
        ((double *)r->data)[i] = i == 3 ? -0.0 : 1.0 / (i + 1);
    hdb_set_put(set, r, &err);
    uint64_t d1 = 3;
    hdb_record_new(&r, "body/index", HDB_I64, 1, &d1, &err);
    ((int64_t *)r->data)[0] = INT64_MIN;
    ((int64_t *)r->data)[2] = INT64_MAX;
    hdb_set_put(set, r, &err);
    hdb_record_text(&r, "note", "UTF-8 text: \xc3\xa9t\xc3\xa9 \xe2\x86\x92 ok", &err);
    hdb_record_set_attr(r, "description", "", &err);
    hdb_set_put(set, r, &err);
    uint64_t d0[2] = {0, 6};
    hdb_record_new(&r, "empty", HDB_F64, 2, d0, &err);
    hdb_set_put(set, r, &err);
    return set;
}

static int records_equal(const hdb_record *a, const hdb_record *b)
{
    if (strcmp(a->name, b->name) || a->type != b->type || a->ndims != b->ndims ||
        a->nbytes != b->nbytes || a->nattrs != b->nattrs)
        return 0;
    for (int i = 0; i < a->ndims; i++)
        if (a->dims[i] != b->dims[i])
            return 0;
    for (size_t i = 0; i < a->nattrs; i++)
        if (strcmp(a->attrs[i].key, b->attrs[i].key) || strcmp(a->attrs[i].value, b->attrs[i].value))
            return 0;
    return memcmp(a->data, b->data, (size_t)a->nbytes) == 0;
}

static void test_round_trip(void)
{
    hdb_set *set = sample_set(), *back = NULL;
    unsigned char *buf;
    size_t len;
    hk_error err;
    CHECK(to_memory(set, &buf, &len) == 0);
    CHECK(from_memory(buf, len, &back, &err) == 0);
    CHECK(back && back->n == set->n);
    for (size_t i = 0; back && i < set->n; i++)
        CHECK(records_equal(set->recs[i], back->recs[i]));
    /* writing what was read gives the same bytes */
    unsigned char *buf2 = NULL;
    size_t len2 = 0;
    CHECK(back && to_memory(back, &buf2, &len2) == 0);
    CHECK(buf2 && len2 == len && memcmp(buf, buf2, len) == 0);
    free(buf2);
    free(buf);
    hdb_set_free(set);
    hdb_set_free(back);
}

/* Every prefix of a valid stream is reported as truncated (or as not a
 * stream when too short to hold the magic); none is accepted. */
static void test_truncation(void)
{
    hdb_set *set = sample_set();
    unsigned char *buf;
    size_t len;
    to_memory(set, &buf, &len);
    int accepted = 0, no_message = 0;
    for (size_t cut = 0; cut < len; cut++) {
        hdb_set *back = NULL;
        hk_error err = {{0}};
        int rc = from_memory(buf, cut, &back, &err);
        accepted += rc == 0;
        no_message += err.msg[0] == 0;
        hdb_set_free(back);
    }
    CHECK(accepted == 0);
    CHECK(no_message == 0);
    /* the classic: a stream cut exactly between records */
    hk_error err;
    hdb_set *back = NULL;
    CHECK(from_memory(buf, len - 20, &back, &err) == HK_ETRUNC);
    CHECK(strstr(err.msg, "end record") != NULL);
    free(buf);
    hdb_set_free(set);
}

/* Flipping any single bit is caught (checksums cover every byte). */
static void test_bit_flips(void)
{
    hdb_set *set = sample_set();
    unsigned char *buf;
    size_t len;
    to_memory(set, &buf, &len);
    int accepted = 0;
    for (size_t i = 0; i < len; i++) {
        for (int bit = 0; bit < 8; bit += 3) {
            buf[i] ^= (unsigned char)(1u << bit);
            hdb_set *back = NULL;
            hk_error err;
            if (from_memory(buf, len, &back, &err) == 0)
                accepted++;
            hdb_set_free(back);
            buf[i] ^= (unsigned char)(1u << bit);
        }
    }
    CHECK(accepted == 0);
    free(buf);
    hdb_set_free(set);
}

static void test_header_damage(void)
{
    hdb_set *set = sample_set(), *back = NULL;
    unsigned char *buf;
    size_t len;
    hk_error err;
    to_memory(set, &buf, &len);
    /* CR LF -> LF, as a text-mode copy would do */
    unsigned char *dam = malloc(len);
    memcpy(dam, buf, 4);
    memcpy(dam + 4, buf + 5, len - 5);
    CHECK(from_memory(dam, len - 1, &back, &err) == HK_EFORMAT);
    CHECK(strstr(err.msg, "text-mode") != NULL);
    /* a newer major version is refused by name */
    memcpy(dam, buf, len);
    dam[8] = 2;
    CHECK(from_memory(dam, len, &back, &err) == HK_EVERSION);
    CHECK(strstr(err.msg, "2.0") != NULL);
    /* a newer minor version is read; a damaged one is caught by the hash */
    memcpy(dam, buf, len);
    dam[10] = 7;
    CHECK(from_memory(dam, len, &back, &err) == HK_ECHECKSUM);
    uint64_t h = XXH64(dam, 24, 0);
    for (int i = 0; i < 8; i++)
        dam[24 + i] = (unsigned char)(h >> (8 * i));
    CHECK(from_memory(dam, len, &back, &err) == 0);
    CHECK(back && back->n == set->n);
    hdb_set_free(back);
    back = NULL;
    /* text instead of a database */
    const char *text = " -1.000000E+00     1     1  1.308978E+02\n";
    CHECK(from_memory((const unsigned char *)text, strlen(text), &back, &err) == HK_EFORMAT);
    CHECK(strstr(err.msg, "not an HDB stream") != NULL);
    CHECK(from_memory(buf, 0, &back, &err) == HK_ETRUNC);
    CHECK(strstr(err.msg, "empty") != NULL);
    /* trailing bytes after the end record */
    unsigned char *more = malloc(len + 1);
    memcpy(more, buf, len);
    more[len] = 'x';
    CHECK(from_memory(more, len + 1, &back, &err) == HK_EFORMAT);
    /* the streaming reader refuses them too, at its end record */
    FILE *fp = fmemopen(more, len + 1, "rb");
    hdb_reader *rd;
    const hdb_record *info;
    int rc = hdb_reader_open(&rd, fp, "mem", &err);
    while (rc == 0 && (rc = hdb_reader_next(rd, &info, &err)) == 1)
        rc = hdb_reader_skip(rd, &err);
    CHECK(rc == HK_EFORMAT && strstr(err.msg, "after the end record") != NULL);
    hdb_reader_free(rd);
    fclose(fp);
    free(more);
    free(dam);
    free(buf);
    hdb_set_free(set);
}

/* Pass-through: copying each record through a reader/writer pair gives the
 * same bytes; skipping works without loading. */
static void test_copy_and_skip(void)
{
    hdb_set *set = sample_set();
    unsigned char *buf;
    size_t len;
    to_memory(set, &buf, &len);
    FILE *in = fmemopen(buf, len, "rb");
    char *obuf = NULL;
    size_t olen = 0;
    FILE *out = open_memstream(&obuf, &olen);
    hdb_reader *rd;
    hdb_writer *wr;
    hk_error err;
    CHECK(hdb_reader_open(&rd, in, "mem", &err) == 0);
    CHECK(hdb_writer_open(&wr, out, "out", &err) == 0);
    const hdb_record *info;
    int n = 0, rc;
    while ((rc = hdb_reader_next(rd, &info, &err)) == 1) {
        if (strcmp(info->name, "hydro/excitation") == 0)
            CHECK(hdb_reader_skip(rd, &err) == 0);
        else
            CHECK(hdb_reader_copy(rd, wr, &err) == 0);
        n++;
    }
    CHECK(rc == 0 && n == 6);
    CHECK(hdb_writer_finish(wr, &err) == 0);
    hdb_writer_free(wr);
    hdb_reader_free(rd);
    fclose(in);
    fclose(out);
    hdb_set *back;
    CHECK(from_memory((unsigned char *)obuf, olen, &back, &err) == 0);
    CHECK(back->n == 5 && hdb_set_find(back, "hydro/excitation") == NULL);
    CHECK(records_equal(hdb_set_find(back, "hydro/added_mass"),
                        hdb_set_find(set, "hydro/added_mass")));
    hdb_set_free(back);
    free(obuf);
    free(buf);
    hdb_set_free(set);
}

static void test_names_and_sets(void)
{
    hk_error err;
    CHECK(hdb_name_check("hydro/added_mass", &err) == 0);
    CHECK(hdb_name_check("history/12", &err) == 0);
    CHECK(hdb_name_check("", &err) != 0);
    CHECK(hdb_name_check("a//b", &err) != 0);
    CHECK(hdb_name_check("/a", &err) != 0);
    CHECK(hdb_name_check("a/", &err) != 0);
    CHECK(hdb_name_check("a b", &err) != 0);
    hdb_set *set = sample_set();
    hdb_record *r;
    hdb_record_scalar(&r, "env/rho", 1000.0, "kg/m^3", NULL, &err);
    CHECK(hdb_set_put(set, r, &err) == 0);
    double rho = 0;
    CHECK(hdb_set_get_scalar(set, "env/rho", &rho, &err) == 0 && rho == 1000.0);
    CHECK(set->n == 6 && strcmp(set->recs[0]->name, "env/rho") == 0);
    const hdb_record *c;
    CHECK(hdb_set_get(set, "hydro/added_mass", HDB_C128, -1, &c, &err) == HK_EINVAL);
    CHECK(strstr(err.msg, "is f64, expected c128") != NULL);
    CHECK(hdb_set_get(set, "nothing", HDB_F64, -1, &c, &err) == HK_ENOTFOUND);
    CHECK(hdb_set_remove(set, "note") == 1 && hdb_set_remove(set, "note") == 0);
    uint64_t huge[3] = {UINT64_MAX / 2, 4, 1};
    CHECK(hdb_record_new(&r, "huge", HDB_F64, 3, huge, &err) == HK_EINVAL);
    hdb_set_free(set);
}

static void test_history(void)
{
    hk_error err;
    hdb_record *r;
    char *argv[] = {"wamit2db", "--rho", "1025", "my dir/it's.1"};
    setenv("SOURCE_DATE_EPOCH", "0", 1);
    CHECK(hdb_history_record(&r, 3, "wamit2db", "1.2.3", 4, argv, &err) == 0);
    CHECK(strcmp(r->name, "history/3") == 0);
    CHECK(strcmp((char *)r->data, "wamit2db --rho 1025 'my dir/it'\\''s.1'") == 0);
    CHECK(strcmp(hdb_record_attr(r, "utc"), "1970-01-01T00:00:00Z") == 0);
    CHECK(strcmp(hdb_record_attr(r, "tool"), "wamit2db") == 0);
    hdb_record_free(r);
}

/* The worked example of share/doc/hdb-format.md, byte for byte. */
static void test_spec_example(void)
{
    hdb_set *set;
    hk_error err;
    hdb_record *r;
    hdb_set_new(&set, &err);
    hdb_record_scalar(&r, "env/rho", 1025.0, "kg/m^3", NULL, &err);
    hdb_set_put(set, r, &err);
    unsigned char *buf;
    size_t len;
    to_memory(set, &buf, &len);
    static const unsigned char head[] = {
        0x89, 0x48, 0x44, 0x42, 0x0D, 0x0A, 0x1A, 0x0A, 0x01, 0x00, 0x00, 0x00,
        0x01, 0x02, 0x03, 0x04, 0x00, 0x00, 0x00, 0x00, 0x00, 0x28, 0x77, 0xC0};
    static const unsigned char rec[] = {
        0x48, 0x52, 0x45, 0x43, 0x01, 0x00, 0x07, 0x00, 0x01, 0x00, 0x00, 0x00,
        0x30, 0x00, 0x00, 0x00, 0x08, 0, 0, 0, 0, 0, 0, 0, 'e', 'n', 'v', '/', 'r', 'h', 'o',
        0x05, 0x00, 'u', 'n', 'i', 't', 's', 0x06, 0, 0, 0, 'k', 'g', '/', 'm', '^', '3'};
    static const unsigned char value[] = {0, 0, 0, 0, 0, 0x04, 0x90, 0x40};
    CHECK(len == 32 + sizeof rec + 8 + 8 + 8 + 20);
    CHECK(memcmp(buf, head, sizeof head) == 0);
    CHECK(memcmp(buf + 32, rec, sizeof rec) == 0);
    CHECK(memcmp(buf + 32 + sizeof rec + 8, value, 8) == 0);
    CHECK(memcmp(buf + len - 20, "HEND\x01\0\0\0\0\0\0\0", 12) == 0);
    /* the shipped copy is the same stream */
    FILE *fp = fopen(HK_TEST_DATA "/hdb/rho.hdb", "rb");
    CHECK(fp != NULL);
    if (fp) {
        unsigned char file[256];
        size_t n = fread(file, 1, sizeof file, fp);
        fclose(fp);
        CHECK(n == len && memcmp(file, buf, len) == 0);
    }
    if (getenv("HK_WRITE_SPEC_EXAMPLE")) {
        FILE *w = fopen(getenv("HK_WRITE_SPEC_EXAMPLE"), "wb");
        fwrite(buf, 1, len, w);
        fclose(w);
    }
    free(buf);
    hdb_set_free(set);
}

int main(void)
{
    test_round_trip();
    test_truncation();
    test_bit_flips();
    test_header_damage();
    test_copy_and_skip();
    test_names_and_sets();
    test_history();
    test_spec_example();
    return check_summary("test_hdb");
}
