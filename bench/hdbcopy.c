/*
 * hdbcopy.c -- passes an HDB stream from stdin to stdout through the
 * library, for the pipe benchmark.
 *
 *   hdbcopy --load|--copy [--buffer BYTES] [--pipe BYTES] < in.hdb > out.hdb
 *
 * --load decodes every record (hdb_reader_load + hdb_writer_put), as a tool
 * that works on the data does; --copy passes each record through verbatim
 * (hdb_reader_copy), as a tool does with records it does not own.
 * --buffer gives stdin and stdout stdio buffers of that size instead of
 * the default, to see what buffering costs; --pipe asks the kernel for
 * pipes of that capacity on stdin and stdout (Linux; 64 KB by default), to
 * see what the number of context switches costs.
 */
#if defined(__linux__)
#define _GNU_SOURCE /* F_SETPIPE_SZ */
#endif
#include "hdb.h"

#include <fcntl.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int usage(void)
{
    fprintf(stderr, "usage: hdbcopy --load|--copy [--buffer BYTES] [--pipe BYTES] < in > out\n");
    return 2;
}

int main(int argc, char **argv)
{
    int load = -1;
    size_t bufsize = 0;
    long pipesize = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--load") == 0)
            load = 1;
        else if (strcmp(argv[i], "--copy") == 0)
            load = 0;
        else if (strcmp(argv[i], "--buffer") == 0 && i + 1 < argc)
            bufsize = strtoul(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--pipe") == 0 && i + 1 < argc)
            pipesize = strtol(argv[++i], NULL, 10);
        else
            return usage();
    }
    if (load < 0)
        return usage();
    if (bufsize > 0 && (setvbuf(stdin, NULL, _IOFBF, bufsize) != 0 ||
                        setvbuf(stdout, NULL, _IOFBF, bufsize) != 0)) {
        fprintf(stderr, "hdbcopy: cannot set buffers\n");
        return 1;
    }
    if (pipesize > 0) {
#ifdef F_SETPIPE_SZ
        /* fails harmlessly where stdin or stdout is not a pipe */
        (void)fcntl(0, F_SETPIPE_SZ, (int)pipesize);
        (void)fcntl(1, F_SETPIPE_SZ, (int)pipesize);
#else
        fprintf(stderr, "hdbcopy: --pipe needs Linux\n");
        return 1;
#endif
    }
    hk_error err;
    hdb_reader *rd = NULL;
    hdb_writer *wr = NULL;
    int rc = hdb_reader_open(&rd, stdin, "stdin", &err);
    if (!rc)
        rc = hdb_writer_open(&wr, stdout, "stdout", &err);
    const hdb_record *info;
    while (!rc && (rc = hdb_reader_next(rd, &info, &err)) == 1) {
        if (load) {
            hdb_record *rec;
            rc = hdb_reader_load(rd, &rec, &err);
            if (!rc)
                rc = hdb_writer_put(wr, rec, &err);
            hdb_record_free(rec);
        } else {
            rc = hdb_reader_copy(rd, wr, &err);
        }
    }
    if (!rc)
        rc = hdb_writer_finish(wr, &err);
    hdb_writer_free(wr);
    hdb_reader_free(rd);
    if (rc) {
        fprintf(stderr, "hdbcopy: %s\n", err.msg);
        return 1;
    }
    return 0;
}
