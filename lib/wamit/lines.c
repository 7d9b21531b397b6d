/* lines.c -- WAMIT text files in memory: lines, tokens and Fortran numbers. */
#include "wamit_internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Where a NUL byte sits, as a line number, for the message. */
static long line_of(const char *buf, size_t at)
{
    long line = 1;
    for (size_t i = 0; i < at; i++)
        line += buf[i] == '\n';
    return line;
}

static int check_no_nul(const wi_text *t, hk_error *err)
{
    const char *nul = memchr(t->buf, 0, t->len);
    if (nul)
        return wi_fail_at(err, HK_EINVAL, t->label, line_of(t->buf, (size_t)(nul - t->buf)),
                          "NUL byte: not a text file");
    return HK_OK;
}

int wi_text_load(wi_text *t, const char *path, size_t max_bytes, hk_error *err)
{
    memset(t, 0, sizeof *t);
    t->label = path;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return hk_fail(err, errno == ENOENT ? HK_ENOTFOUND : HK_EIO, "%s: %s", path,
                       strerror(errno));
    size_t cap = 65536, len = 0;
    char *buf = malloc(cap + 1);
    while (buf) {
        if (max_bytes && len >= max_bytes)
            break;
        if (len == cap) {
            char *nb = cap > ((size_t)-1) / 4 ? NULL : realloc(buf, cap * 2 + 1);
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
        size_t want = cap - len;
        if (max_bytes && want > max_bytes - len)
            want = max_bytes - len;
        size_t got = fread(buf + len, 1, want, fp);
        len += got;
        if (got < want)
            break;
    }
    int bad = ferror(fp);
    int e = errno;
    fclose(fp);
    if (!buf)
        return hk_fail(err, HK_ENOMEM, "%s: out of memory", path);
    if (bad) {
        free(buf);
        return hk_fail(err, HK_EIO, "%s: %s", path, strerror(e));
    }
    if (max_bytes && len >= max_bytes) {   /* keep whole lines only */
        while (len > 0 && buf[len - 1] != '\n')
            len--;
    }
    buf[len] = 0;
    t->buf = buf;
    t->len = len;
    int rc = check_no_nul(t, err);
    if (rc)
        wi_text_free(t);
    return rc;
}

int wi_text_from_memory(wi_text *t, const char *label, const char *data, size_t len,
                        hk_error *err)
{
    memset(t, 0, sizeof *t);
    t->label = label;
    t->buf = malloc(len + 1);
    if (!t->buf)
        return hk_fail(err, HK_ENOMEM, "%s: out of memory", label);
    if (len)
        memcpy(t->buf, data, len);
    t->buf[len] = 0;
    t->len = len;
    int rc = check_no_nul(t, err);
    if (rc)
        wi_text_free(t);
    return rc;
}

void wi_text_free(wi_text *t)
{
    free(t->buf);
    t->buf = NULL;
    t->len = 0;
}

void wi_lines_init(wi_lines *it, const wi_text *t)
{
    it->t = t;
    it->pos = 0;
    it->lineno = 0;
}

int wi_lines_next(wi_lines *it, const char **s, size_t *n)
{
    const wi_text *t = it->t;
    if (it->pos >= t->len)
        return 0;
    const char *start = t->buf + it->pos;
    const char *nl = memchr(start, '\n', t->len - it->pos);
    size_t len = nl ? (size_t)(nl - start) : t->len - it->pos;
    it->pos += len + (nl != NULL);
    it->lineno++;
    if (len > 0 && start[len - 1] == '\r')
        len--;
    *s = start;
    *n = len;
    return 1;
}

static int is_blank(char c, int commas)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' ||
           (commas && c == ',');
}

void wi_split(const char *s, size_t n, int commas, wi_tokens *tk)
{
    size_t i = 0;
    tk->n = tk->total = 0;
    while (i < n) {
        while (i < n && is_blank(s[i], commas))
            i++;
        if (i == n)
            break;
        size_t start = i;
        while (i < n && !is_blank(s[i], commas))
            i++;
        if (tk->n < WI_MAX_TOKENS) {
            tk->s[tk->n] = s + start;
            tk->len[tk->n] = i - start;
            tk->n++;
        }
        tk->total++;
    }
}

int wi_next_token(const char *s, size_t n, size_t *pos, int commas, const char **tok,
                  size_t *len)
{
    size_t i = *pos;
    while (i < n && is_blank(s[i], commas))
        i++;
    if (i == n) {
        *pos = i;
        return 0;
    }
    size_t start = i;
    while (i < n && !is_blank(s[i], commas))
        i++;
    *tok = s + start;
    *len = i - start;
    *pos = i;
    return 1;
}

static size_t digits(const char *s, size_t i, size_t n)
{
    size_t k = i;
    while (k < n && s[k] >= '0' && s[k] <= '9')
        k++;
    return k - i;
}

/* The grammar is checked here, so strtod never sees hex, "nan" or "inf". */
static int number_syntax(const char *s, size_t n)
{
    size_t i = 0;
    if (i < n && (s[i] == '+' || s[i] == '-'))
        i++;
    size_t whole = digits(s, i, n);
    i += whole;
    size_t frac = 0;
    if (i < n && s[i] == '.') {
        i++;
        frac = digits(s, i, n);
        i += frac;
    }
    if (whole + frac == 0)
        return 0;
    if (i < n && strchr("eEdD", s[i])) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-'))
            i++;
        size_t e = digits(s, i, n);
        if (e == 0)
            return 0;
        i += e;
    }
    return i == n;
}

static int looks_nonfinite(const char *s, size_t n)
{
    if (n > 0 && (s[0] == '+' || s[0] == '-')) {
        s++;
        n--;
    }
    if (n < 3)
        return 0;
    char c[3] = {(char)tolower((unsigned char)s[0]), (char)tolower((unsigned char)s[1]),
                 (char)tolower((unsigned char)s[2])};
    return (c[0] == 'n' && c[1] == 'a' && c[2] == 'n') ||
           (c[0] == 'i' && c[1] == 'n' && c[2] == 'f');
}

int wi_number(const char *s, size_t n, double *v)
{
    char tmp[128];
    if (n == 0 || n >= sizeof tmp || !number_syntax(s, n))
        return n > 0 && n < sizeof tmp && looks_nonfinite(s, n) ? WI_NUM_NONFINITE
                                                                : WI_NUM_BAD;
    for (size_t i = 0; i < n; i++)
        tmp[i] = (s[i] == 'd' || s[i] == 'D') ? 'E' : s[i];
    tmp[n] = 0;
    double d = strtod(tmp, NULL);
    if (!isfinite(d))
        return WI_NUM_NONFINITE;
    *v = d;
    return WI_NUM_OK;
}

double wi_token_ulp(const char *s, size_t n)
{
    size_t i = 0, frac = 0;
    while (i < n && s[i] != '.' && !strchr("eEdD", s[i]))
        i++;
    if (i < n && s[i] == '.') {
        i++;
        while (i < n && s[i] >= '0' && s[i] <= '9') {
            i++;
            frac++;
        }
    }
    long e = 0;
    if (i < n && strchr("eEdD", s[i])) {
        char tmp[16];
        size_t k = n - i - 1;
        if (k >= sizeof tmp)
            k = sizeof tmp - 1;
        memcpy(tmp, s + i + 1, k);
        tmp[k] = 0;
        e = strtol(tmp, NULL, 10);
    }
    long p = e - (long)frac;
    if (p < -320)
        p = -320;
    if (p > 300)
        p = 300;
    return pow(10.0, (double)p);
}

const char *wi_find(const char *s, size_t n, const char *key)
{
    size_t k = strlen(key);
    if (k == 0 || k > n)
        return NULL;
    for (size_t i = 0; i + k <= n; i++)
        if (s[i] == key[0] && memcmp(s + i, key, k) == 0)
            return s + i;
    return NULL;
}

const char *wi_basename(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

int wi_fail_at(hk_error *err, int code, const char *file, long line, const char *fmt, ...)
{
    if (!err)
        return code;
    char msg[HK_ERROR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (line > 0)
        return hk_fail(err, code, "%s:%ld: %s", file, line, msg);
    return hk_fail(err, code, "%s: %s", file, msg);
}

void wi_fmt(char *buf, size_t n, double v)
{
    snprintf(buf, n, "%.7g", v);
}

/* ---- file kinds ---- */

static const char *const kind_ext[WI_NKINDS] = {
    ".1", ".2", ".3", ".3fk", ".3sc", ".4", ".7", ".8", ".9", ".hst",
    ".10d", ".10s", ".11d", ".11s", ".12d", ".12s",
    ".cfg", ".pot", ".frc", ".out", ".gdf",
};

const char *wi_kind_ext(wi_kind k)
{
    return (k >= 0 && k < WI_NKINDS) ? kind_ext[k] : "";
}

static int same_ignoring_case(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return 0;
    return *a == *b;
}

wi_kind wi_kind_of(const char *path)
{
    const char *base = wi_basename(path);
    const char *dot = strrchr(base, '.');
    if (!dot || dot == base)
        return WI_KNONE;
    for (int k = 0; k < WI_NKINDS; k++)
        if (same_ignoring_case(dot, kind_ext[k]))
            return (wi_kind)k;
    return WI_KNONE;
}
