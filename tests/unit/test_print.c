/* test_print.c -- hdb_print: shapes, stream sizes, value layout, JSON, and
 * write errors reported as HK_EPIPE / HK_EIO. */
#include "check.h"
#include "hdb.h"
#include "hdb_print.h"

#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef int (*print_fn)(FILE *, const hdb_record *, int, hk_error *);

/* Runs fn on rec into a string (caller frees). */
static char *print_to_string(print_fn fn, const hdb_record *rec, int digits)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    hk_error err;
    int rc = fn(fp, rec, digits, &err);
    fclose(fp);
    CHECK(rc == HK_OK);
    return buf;
}

static hdb_record *f64_record(const char *name, int ndims, const uint64_t *dims)
{
    hdb_record *rec;
    hk_error err;
    if (hdb_record_new(&rec, name, HDB_F64, ndims, dims, &err))
        return NULL;
    double *v = rec->data;
    for (uint64_t k = 0; k < hdb_record_count(rec); k++)
        v[k] = (double)k;
    return rec;
}

static void test_shape_and_size(void)
{
    uint64_t dims[3] = {60, 6, 6};
    hdb_record *rec = f64_record("hydro/added_mass", 3, dims);
    hk_error err;
    char buf[HDB_SHAPE_MAX];
    CHECK(strcmp(hdb_shape_string(rec, buf, sizeof buf), "[60][6][6]") == 0);
    hdb_record_set_attr(rec, "units", "kg", &err);
    hdb_record_set_attr(rec, "description", "added mass", &err);
    /* the stream size must agree with what the writer writes */
    hdb_set *set;
    hdb_set_new(&set, &err);
    hdb_set_put(set, rec, &err);
    char *p = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&p, &len);
    CHECK(hdb_write_set(fp, "mem", set, &err) == HK_OK);
    fclose(fp);
    CHECK(len == 32 + hdb_record_stream_size(rec) + 20);
    free(p);
    hdb_record *scalar;
    hdb_record_scalar(&scalar, "env/g", 9.81, NULL, NULL, &err);
    CHECK(strcmp(hdb_shape_string(scalar, buf, sizeof buf), "scalar") == 0);
    hdb_record_free(scalar);
    hdb_set_free(set);
}

static void test_values_layout(void)
{
    uint64_t d1 = 3, d2[2] = {2, 3}, d3[3] = {2, 2, 2};
    hdb_record *r1 = f64_record("a", 1, &d1), *r2 = f64_record("b", 2, d2),
               *r3 = f64_record("c", 3, d3);
    char *s = print_to_string(hdb_print_values, r1, 17);
    CHECK(strcmp(s, "0\n1\n2\n") == 0);
    free(s);
    s = print_to_string(hdb_print_values, r2, 17);
    CHECK(strcmp(s, "0 1 2\n3 4 5\n") == 0);
    free(s);
    s = print_to_string(hdb_print_values, r3, 17);
    CHECK(strcmp(s, "0 1\n2 3\n\n4 5\n6 7\n") == 0);
    free(s);
    ((double *)r1->data)[1] = 0.1;
    s = print_to_string(hdb_print_values, r1, 17);
    CHECK(strcmp(s, "0\n0.10000000000000001\n2\n") == 0);
    CHECK(strtod(s + 2, NULL) == 0.1);
    free(s);
    s = print_to_string(hdb_print_values, r1, 3);
    CHECK(strcmp(s, "0\n0.1\n2\n") == 0);
    free(s);
    hdb_record_free(r1);
    hdb_record_free(r2);
    hdb_record_free(r3);
}

static void test_json(void)
{
    hk_error err;
    hdb_record *t;
    hdb_record_text(&t, "note", "a\"b\\c\n\x01 \xc3\xa9", &err);
    char *s = print_to_string(hdb_print_json, t, 17);
    CHECK(strcmp(s, "{\"name\":\"note\",\"type\":\"text\",\"dims\":[10],\"units\":null,"
                    "\"attributes\":{},\"data\":\"a\\\"b\\\\c\\n\\u0001 \xc3\xa9\"}\n") == 0);
    free(s);
    hdb_record_free(t);

    uint64_t d = 2;
    hdb_record *c;
    hdb_record_new(&c, "z", HDB_C128, 1, &d, &err);
    double *v = c->data;
    v[0] = 1.5, v[1] = -2, v[2] = NAN, v[3] = 0;
    hdb_record_set_attr(c, "units", "N/m", &err);
    s = print_to_string(hdb_print_json, c, 17);
    CHECK(strcmp(s, "{\"name\":\"z\",\"type\":\"c128\",\"dims\":[2],\"units\":\"N/m\","
                    "\"attributes\":{\"units\":\"N/m\"},\"data\":[[1.5,-2],[null,0]],"
                    "\"nonfinite\":true}\n") == 0);
    free(s);
    hdb_record_free(c);
}

static void test_write_errors(void)
{
    uint64_t d = 100000;
    hdb_record *rec = f64_record("big", 1, &d);
    hk_error err;
    signal(SIGPIPE, SIG_IGN);
    int fds[2];
    CHECK(pipe(fds) == 0);
    close(fds[0]);
    FILE *fp = fdopen(fds[1], "w");
    CHECK(hdb_print_values(fp, rec, 17, &err) == HK_EPIPE);
    fclose(fp);
    fp = fopen("/dev/full", "w");
    if (fp) {
        CHECK(hdb_print_json(fp, rec, 17, &err) == HK_EIO);
        fclose(fp);
    }
    hdb_record_free(rec);
}

int main(void)
{
    test_shape_and_size();
    test_values_layout();
    test_json();
    test_write_errors();
    return check_summary("test_print");
}
