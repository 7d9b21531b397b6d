/* read.c -- WAMIT .gdf and HAMS .pnl mesh files. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "mesh_internal.h"

/* ---- lines and numbers ------------------------------------------------------ */

typedef struct lines {
    FILE *fp;
    const char *label;
    long line;      /* number of the line in buf (1-based) */
    char *buf;
    size_t cap;
    char *pos;      /* next token in buf */
} lines;

/* 1: a line was read, 0: end of file, < 0: read error. */
static int next_line(lines *in, hk_error *err)
{
    errno = 0;
    ssize_t n = getline(&in->buf, &in->cap, in->fp);
    if (n < 0) {
        if (ferror(in->fp))
            return hk_fail(err, HK_EIO, "%s:%ld: %s", in->label, in->line + 1,
                           errno ? strerror(errno) : "read error");
        return 0;
    }
    in->line++;
    in->pos = in->buf;
    return 1;
}

/* The next blank-separated token of the current line, or NULL. */
static char *next_token(lines *in)
{
    char *s = in->pos;
    while (*s && isspace((unsigned char)*s))
        s++;
    if (!*s) {
        in->pos = s;
        return NULL;
    }
    char *t = s;
    while (*s && !isspace((unsigned char)*s))
        s++;
    if (*s)
        *s++ = 0;
    in->pos = s;
    return t;
}

static int parse_number(const lines *in, const char *tok, double *v, hk_error *err)
{
    char *end;
    errno = 0;
    *v = strtod(tok, &end);
    if (end == tok || *end)
        return hk_fail(err, HK_EFORMAT, "%s:%ld: '%s' is not a number", in->label, in->line, tok);
    if (!isfinite(*v))
        return hk_fail(err, HK_EINVAL, "%s:%ld: '%s' is not a finite number", in->label,
                       in->line, tok);
    return HK_OK;
}

static int parse_int(const lines *in, const char *tok, const char *what, long long *v,
                     hk_error *err)
{
    char *end;
    errno = 0;
    *v = strtoll(tok, &end, 10);
    if (end == tok || *end || errno)
        return hk_fail(err, HK_EFORMAT, "%s:%ld: %s: '%s' is not an integer", in->label,
                       in->line, what, tok);
    return HK_OK;
}

/* The next number, reading on through lines; 0 at end of file. */
static int next_number(lines *in, double *v, hk_error *err)
{
    for (;;) {
        char *tok = in->buf ? next_token(in) : NULL;
        if (tok) {
            int rc = parse_number(in, tok, v, err);
            return rc ? rc : 1;
        }
        int rc = next_line(in, err);
        if (rc <= 0)
            return rc;
    }
}

/* The first n tokens of the next line as numbers. */
static int header_numbers(lines *in, const char *what, int n, double *v, hk_error *err)
{
    int rc = next_line(in, err);
    if (rc < 0)
        return rc;
    if (rc == 0)
        return hk_fail(err, HK_ETRUNC, "%s:%ld: the file ends before %s", in->label,
                       in->line + 1, what);
    for (int k = 0; k < n; k++) {
        char *tok = next_token(in);
        if (!tok)
            return hk_fail(err, HK_EFORMAT, "%s:%ld: expected %s", in->label, in->line, what);
        if ((rc = parse_number(in, tok, v + k, err)))
            return rc;
    }
    return HK_OK;
}

static int symmetry_flag(const lines *in, double v, const char *name, int *flag, hk_error *err)
{
    if (v != 0 && v != 1)
        return hk_fail(err, HK_EINVAL, "%s:%ld: %s = %g: expected 0 or 1", in->label, in->line,
                       name, v);
    *flag = v != 0;
    return HK_OK;
}

/* ---- WAMIT .gdf ---------------------------------------------------------------- */

static int gdf_header(lines *in, double *ulen, double *grav, int sym[2], size_t *npan,
                      hk_error *err)
{
    int rc = next_line(in, err);
    if (rc <= 0)
        return rc ? rc : hk_fail(err, HK_ETRUNC, "%s:1: the file is empty", in->label);
    double v[2];
    if ((rc = header_numbers(in, "ULEN GRAV", 2, v, err)))
        return rc;
    if (!(v[0] > 0))
        return hk_fail(err, HK_EINVAL, "%s:%ld: ULEN = %g is not positive", in->label, in->line,
                       v[0]);
    *ulen = v[0];
    *grav = v[1];
    if ((rc = header_numbers(in, "ISX ISY", 2, v, err)) ||
        (rc = symmetry_flag(in, v[0], "ISX", &sym[0], err)) ||
        (rc = symmetry_flag(in, v[1], "ISY", &sym[1], err)))
        return rc;
    if ((rc = header_numbers(in, "NPAN", 1, v, err)))
        return rc;
    if (!(v[0] >= 1 && v[0] <= 1e8 && v[0] == floor(v[0])))
        return hk_fail(err, HK_EINVAL, "%s:%ld: NPAN = %g is not a panel count", in->label,
                       in->line, v[0]);
    *npan = (size_t)v[0];
    in->pos = in->buf + strlen(in->buf);   /* the rest of the NPAN line (IGDEF) is ignored */
    return HK_OK;
}

static int gdf_vertices(lines *in, hk_mesh *m, hk_error *err)
{
    for (size_t j = 0; j < m->np; j++) {
        for (int k = 0; k < 12; k++) {
            double x;
            int rc = next_number(in, &x, err);
            if (rc < 0)
                return rc;
            if (rc == 0)
                return hk_fail(err, HK_ETRUNC,
                               "%s:%ld: the file ends in panel %zu of NPAN = %zu (truncated, "
                               "or NPAN is too large)", in->label, in->line, j + 1, m->np);
            m->v[12 * j + k] = x * m->ulen;
        }
        for (int k = 0; k < 4; k++)
            m->p[4 * j + k] = (int64_t)(4 * j + (size_t)k);
    }
    double extra;
    int rc = next_number(in, &extra, err);
    if (rc > 0)
        return hk_fail(err, HK_EFORMAT,
                       "%s:%ld: numbers after the NPAN = %zu panels: NPAN is wrong or the file "
                       "has extra data", in->label, in->line, m->np);
    return rc;
}

int hk_mesh_read_gdf(FILE *fp, const char *label, hk_mesh **out, hk_error *err)
{
    *out = NULL;
    lines in = {fp, label, 0, NULL, 0, NULL};
    double ulen = 1, grav = 0;
    int sym[2] = {0, 0};
    size_t npan = 0;
    hk_mesh *m = NULL;
    int rc = gdf_header(&in, &ulen, &grav, sym, &npan, err);
    if (!rc)
        rc = mesh_alloc(&m, 4 * npan, npan, err);
    if (!rc) {
        m->ulen = ulen;
        m->grav = grav;
        m->isx = sym[0];
        m->isy = sym[1];
        rc = gdf_vertices(&in, m, err);
    }
    if (!rc)
        rc = mesh_merge_vertices(m, err);
    free(in.buf);
    if (rc) {
        hk_mesh_free(m);
        return rc;
    }
    *out = m;
    return HK_OK;
}

/* ---- HAMS .pnl ------------------------------------------------------------------ */

/* The next line holding data (not blank, not a '#' or '-' comment). */
static int data_line(lines *in, const char *what, hk_error *err)
{
    for (;;) {
        int rc = next_line(in, err);
        if (rc < 0)
            return rc;
        if (rc == 0)
            return hk_fail(err, HK_ETRUNC, "%s:%ld: the file ends before %s", in->label,
                           in->line, what);
        const char *s = in->buf;
        while (*s && isspace((unsigned char)*s))
            s++;
        if (*s && *s != '#' && *s != '-')
            return HK_OK;
    }
}

/* n integers from the current line; returns how many were there in *got. */
static int line_ints(lines *in, const char *what, int n, long long *v, int *got, hk_error *err)
{
    *got = 0;
    for (int k = 0; k < n; k++) {
        char *tok = next_token(in);
        if (!tok)
            return HK_OK;
        int rc = parse_int(in, tok, what, v + k, err);
        if (rc)
            return rc;
        ++*got;
    }
    return HK_OK;
}

static int pnl_counts(lines *in, size_t *np, size_t *nv, int sym[2], hk_error *err)
{
    long long c[4];
    int got, rc = data_line(in, "the panel and node counts", err);
    if (!rc)
        rc = line_ints(in, "counts", 4, c, &got, err);
    if (rc)
        return rc;
    if (got < 4)
        return hk_fail(err, HK_EFORMAT, "%s:%ld: expected 'panels nodes isx isy'", in->label,
                       in->line);
    if (c[0] < 1 || c[1] < 3 || c[0] > 100000000 || c[1] > 100000000)
        return hk_fail(err, HK_EINVAL, "%s:%ld: %lld panels and %lld nodes are not a mesh",
                       in->label, in->line, c[0], c[1]);
    if ((rc = symmetry_flag(in, (double)c[2], "x-symmetry", &sym[0], err)) ||
        (rc = symmetry_flag(in, (double)c[3], "y-symmetry", &sym[1], err)))
        return rc;
    *np = (size_t)c[0];
    *nv = (size_t)c[1];
    return HK_OK;
}

static int pnl_nodes(lines *in, hk_mesh *m, hk_error *err)
{
    for (size_t i = 0; i < m->nv; i++) {
        long long id;
        int got, rc = data_line(in, "all the nodes", err);
        if (!rc)
            rc = line_ints(in, "node number", 1, &id, &got, err);
        if (rc)
            return rc;
        if (id != (long long)i + 1)
            return hk_fail(err, HK_EFORMAT, "%s:%ld: node %lld where node %zu was expected "
                           "(wrong node count?)", in->label, in->line, id, i + 1);
        for (int k = 0; k < 3; k++) {
            char *tok = next_token(in);
            if (!tok)
                return hk_fail(err, HK_EFORMAT, "%s:%ld: node %zu needs x y z", in->label,
                               in->line, i + 1);
            if ((rc = parse_number(in, tok, m->v + 3 * i + k, err)))
                return rc;
        }
    }
    return HK_OK;
}

static int pnl_panel(lines *in, hk_mesh *m, size_t j, hk_error *err)
{
    long long c[6];
    int got, rc = data_line(in, "all the panels", err);
    if (!rc)
        rc = line_ints(in, "panel", 6, c, &got, err);
    if (rc)
        return rc;
    if (got < 2 || c[0] != (long long)j + 1)
        return hk_fail(err, HK_EFORMAT, "%s:%ld: panel %zu expected (wrong panel count?)",
                       in->label, in->line, j + 1);
    if ((c[1] != 3 && c[1] != 4) || got != 2 + c[1])
        return hk_fail(err, HK_EFORMAT, "%s:%ld: panel %zu: expected 3 or 4 vertices",
                       in->label, in->line, j + 1);
    m->p[4 * j + 3] = -1;
    for (int k = 0; k < c[1]; k++) {
        if (c[2 + k] < 1 || c[2 + k] > (long long)m->nv)
            return hk_fail(err, HK_EINVAL, "%s:%ld: panel %zu: node %lld does not exist",
                           in->label, in->line, j + 1, c[2 + k]);
        m->p[4 * j + k] = c[2 + k] - 1;
    }
    return HK_OK;
}

int hk_mesh_read_pnl(FILE *fp, const char *label, hk_mesh **out, hk_error *err)
{
    *out = NULL;
    lines in = {fp, label, 0, NULL, 0, NULL};
    size_t np = 0, nv = 0;
    int sym[2] = {0, 0};
    hk_mesh *m = NULL;
    int rc = pnl_counts(&in, &np, &nv, sym, err);
    if (!rc)
        rc = mesh_alloc(&m, nv, np, err);
    if (!rc) {
        m->isx = sym[0];
        m->isy = sym[1];
        rc = pnl_nodes(&in, m, err);
    }
    for (size_t j = 0; !rc && j < np; j++)
        rc = pnl_panel(&in, m, j, err);
    if (!rc)
        rc = mesh_merge_vertices(m, err);
    free(in.buf);
    if (rc) {
        hk_mesh_free(m);
        return rc;
    }
    *out = m;
    return HK_OK;
}

/* ---- by extension ------------------------------------------------------------------ */

int hk_mesh_read_file(const char *path, hk_mesh **out, hk_error *err)
{
    *out = NULL;
    const char *dot = strrchr(path, '.');
    int gdf = dot && strcasecmp(dot, ".gdf") == 0;
    int pnl = dot && strcasecmp(dot, ".pnl") == 0;
    if (!gdf && !pnl)
        return hk_fail(err, HK_EINVAL, "%s: unknown mesh format (expected .gdf or .pnl)", path);
    FILE *fp = fopen(path, "r");
    if (!fp)
        return hk_fail(err, errno == ENOENT ? HK_ENOTFOUND : HK_EIO, "%s: %s", path,
                       strerror(errno));
    int rc = gdf ? hk_mesh_read_gdf(fp, path, out, err) : hk_mesh_read_pnl(fp, path, out, err);
    fclose(fp);
    return rc;
}
