/*
 * fuzz_wamit.c -- fuzz target for one WAMIT file parser (lib/wamit).
 *
 * Compiled once per file type with -DFUZZ_EXT='".1"' (".3", ".hst", ...):
 * the extension picks the parser inside wamit_import_memory(), so each
 * target keeps its own corpus of that one format.  The bytes are handed
 * over exactly as they are, without a terminating NUL, so a parser that
 * reads past the end is caught by AddressSanitizer.
 *
 * Each input is imported twice, as written by WAMIT and as written by HAMS
 * with conjugated phases (the two differ in the special rows).  Whatever an
 * import puts into the set must be a valid HDB stream: it is written out and
 * read back.
 */
#include "fuzz.h"
#include "hdb.h"
#include "wamit.h"

#include <stdio.h>
#include <stdlib.h>

#ifndef FUZZ_EXT
#error "compile with -DFUZZ_EXT='\".1\"' or another WAMIT extension"
#endif

static void check_writable(const hdb_set *set, const uint8_t *data, size_t size)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *wp = open_memstream(&buf, &len);
    if (!wp)
        return;
    hk_error err;
    int rc = hdb_write_set(wp, "mem", set, &err);
    fclose(wp);
    if (rc != HK_OK) {
        fprintf(stderr, "fuzz: %s\n", err.msg);
        fuzz_fail("imported records do not form a valid stream", data, size);
    }
    FILE *rp = fmemopen(buf, len, "rb");
    hdb_set *back = NULL;
    rc = rp ? hdb_read_set(rp, "mem", &back, &err) : HK_OK;
    if (rp)
        fclose(rp);
    if (rc != HK_OK) {
        fprintf(stderr, "fuzz: %s\n", err.msg);
        fuzz_fail("imported records do not read back", data, size);
    }
    if (back && back->n != set->n)
        fuzz_fail("imported records changed on the way through a stream", data, size);
    hdb_set_free(back);
    free(buf);
}

static void import_once(const uint8_t *data, size_t size, wamit_writer writer, int conjugate)
{
    wamit_options opt;
    wamit_options_init(&opt);
    opt.writer = writer;
    opt.conjugate = conjugate;
    wamit_report rep;
    wamit_report_init(&rep);
    hdb_set *set = NULL;
    hk_error err;
    if (hdb_set_new(&set, &err) != HK_OK)
        return;
    int rc = wamit_import_memory("x" FUZZ_EXT, (const char *)data, size, &opt, set, &rep,
                                 &err);
    if (rc == HK_OK)
        check_writable(set, data, size);
    hdb_set_free(set);
    wamit_report_free(&rep);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    import_once(data, size, WAMIT_BY_WAMIT, 0);
    import_once(data, size, WAMIT_BY_HAMS, 1);
    return 0;
}
