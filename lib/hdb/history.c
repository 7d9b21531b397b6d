/* history.c -- the provenance record each tool appends ("history/<k>"). */
#include "hdb.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Appends s to buf (growing it); returns 0 or -1 when out of memory. */
static int append(char **buf, size_t *len, size_t *cap, const char *s, size_t n)
{
    if (*len + n + 1 > *cap) {
        size_t c = (*cap ? *cap : 128);
        while (c < *len + n + 1)
            c *= 2;
        char *p = realloc(*buf, c);
        if (!p)
            return -1;
        *buf = p;
        *cap = c;
    }
    memcpy(*buf + *len, s, n);
    *len += n;
    (*buf)[*len] = 0;
    return 0;
}

static int needs_quotes(const char *s)
{
    if (!*s)
        return 1;
    for (; *s; s++)
        if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                    "0123456789_-+=./,:@%^", *s))
            return 1;
    return 0;
}

/* The command line, each word quoted for a POSIX shell when needed. */
static char *quote_command(int argc, char *const argv[])
{
    char *buf = NULL;
    size_t len = 0, cap = 0;
    if (append(&buf, &len, &cap, "", 0))
        return NULL;
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        int bad = i > 0 && append(&buf, &len, &cap, " ", 1);
        if (!needs_quotes(a)) {
            bad |= append(&buf, &len, &cap, a, strlen(a));
        } else {
            bad |= append(&buf, &len, &cap, "'", 1);
            for (const char *p = a; *p && !bad; p++)
                bad |= *p == '\'' ? append(&buf, &len, &cap, "'\\''", 4)
                                  : append(&buf, &len, &cap, p, 1);
            bad |= append(&buf, &len, &cap, "'", 1);
        }
        if (bad) {
            free(buf);
            return NULL;
        }
    }
    return buf;
}

static void utc_now(char out[32])
{
    time_t t = time(NULL);
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    if (sde && *sde) {
        char *end;
        long long v = strtoll(sde, &end, 10);
        if (*end == 0 && v >= 0)
            t = (time_t)v;
    }
    struct tm tm;
    if (!gmtime_r(&t, &tm) || !strftime(out, 32, "%Y-%m-%dT%H:%M:%SZ", &tm))
        strcpy(out, "unknown");
}

int hdb_history_record(hdb_record **out, uint64_t index, const char *tool,
                       const char *version, int argc, char *const argv[], hk_error *err)
{
    char name[64], when[32];
    snprintf(name, sizeof name, "history/%llu", (unsigned long long)index);
    char *cmd = quote_command(argc, argv);
    if (!cmd)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    hdb_record *rec;
    int rc = hdb_record_text(&rec, name, cmd, err);
    free(cmd);
    if (rc)
        return rc;
    utc_now(when);
    rc = hdb_record_set_attr(rec, "tool", tool, err);
    if (!rc)
        rc = hdb_record_set_attr(rec, "version", version, err);
    if (!rc)
        rc = hdb_record_set_attr(rec, "utc", when, err);
    if (!rc)
        rc = hdb_record_set_attr(rec, "description", "command line of a tool that wrote "
                                 "this stream", err);
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    *out = rec;
    return HK_OK;
}

int hdb_is_history(const char *name)
{
    return strncmp(name, "history/", 8) == 0;
}

long long hdb_history_index(const char *name)
{
    if (!hdb_is_history(name))
        return -1;
    char *end;
    errno = 0;
    long long k = strtoll(name + 8, &end, 10);
    if (end == name + 8 || *end || errno || k < 0)
        return -1;
    return k;
}
