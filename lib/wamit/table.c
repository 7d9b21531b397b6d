/* table.c -- a numeric output file as a table of rows, with file:line for
 * every complaint and the check that Mod/Pha agree with Re/Im. */
#include "wamit_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double WI_PI = 3.14159265358979323846;

void wi_table_free(wi_table *tab)
{
    free(tab->v);
    free(tab->line);
    free(tab->nv);
    free(tab->sus);
    memset(tab, 0, sizeof *tab);
}

static int grow(wi_table *tab, hk_error *err)
{
    size_t cap = tab->cap ? tab->cap * 2 : 256;
    double *v = realloc(tab->v, cap * tab->ncols * sizeof *v);
    if (v)
        tab->v = v;
    long *line = realloc(tab->line, cap * sizeof *line);
    if (line)
        tab->line = line;
    unsigned char *nv = realloc(tab->nv, cap);
    if (nv)
        tab->nv = nv;
    if (!v || !line || !nv)
        return hk_fail(err, HK_ENOMEM, "%s: out of memory", tab->file);
    tab->cap = cap;
    return HK_OK;
}

static int count_error(const wi_table *tab, long line, size_t found, size_t mincols,
                       size_t maxcols, hk_error *err)
{
    if (mincols == maxcols)
        return wi_fail_at(err, HK_EINVAL, tab->file, line, "expected %zu numbers, found %zu",
                          mincols, found);
    return wi_fail_at(err, HK_EINVAL, tab->file, line, "expected %zu to %zu numbers, found %zu",
                      mincols, maxcols, found);
}

static int token_error(const wi_table *tab, long line, const wi_tokens *tk, size_t c,
                       int why, hk_error *err)
{
    int len = (int)(tk->len[c] > 40 ? 40 : tk->len[c]);
    return wi_fail_at(err, HK_EINVAL, tab->file, line, "column %zu: '%.*s' is not a %s",
                      c + 1, len, tk->s[c], why == WI_NUM_NONFINITE ? "finite number" : "number");
}

/* Mod e^{i Pha} against Re + i Im.  Each printed number is within half a
 * unit in its last place of the value WAMIT held, so the two forms may
 * differ by the sum of those.  Rows beyond that are judged when the whole
 * file is read, against its largest value: numerical noise (1e-23 next to
 * 4.9) may have any phase. */
static int check_modpha(wi_table *tab, const wi_tokens *tk, const double *row, size_t c,
                        long line, hk_error *err)
{
    double mod = row[c], pha = row[c + 1], re = row[c + 2], im = row[c + 3];
    double rad = pha * (WI_PI / 180.0);
    double diff = hypot(mod * cos(rad) - re, mod * sin(rad) - im);
    double scale = fmax(fabs(mod), hypot(re, im));
    tab->modpha_big = fmax(tab->modpha_big, scale);
    if (diff <= 1e-6 * scale)
        return HK_OK;
    double bound = 0.5 * (wi_token_ulp(tk->s[c], tk->len[c]) +
                          fabs(mod) * wi_token_ulp(tk->s[c + 1], tk->len[c + 1]) * WI_PI / 180 +
                          wi_token_ulp(tk->s[c + 2], tk->len[c + 2]) +
                          wi_token_ulp(tk->s[c + 3], tk->len[c + 3]));
    if (diff <= 2 * bound)
        return HK_OK;
    if (tab->nsus == tab->capsus) {
        size_t cap = tab->capsus ? 2 * tab->capsus : 64;
        wi_suspect *s = realloc(tab->sus, cap * sizeof *s);
        if (!s)
            return hk_fail(err, HK_ENOMEM, "%s: out of memory", tab->file);
        tab->sus = s;
        tab->capsus = cap;
    }
    tab->sus[tab->nsus++] = (wi_suspect){line, diff, scale, bound, {mod, pha, re, im}};
    return HK_OK;
}

/* Beyond 1 % of the row (and above the noise of the file) is an error;
 * less is counted for the report. */
static int judge_modpha(wi_table *tab, hk_error *err)
{
    double noise = 1e-6 * tab->modpha_big;
    for (size_t k = 0; k < tab->nsus; k++) {
        const wi_suspect *s = &tab->sus[k];
        if (s->diff <= noise)
            continue;
        if (s->diff > 1e-2 * s->scale + 10 * s->bound) {
            char a[32], b[32], x[32], y[32];
            wi_fmt(a, sizeof a, s->v[0]);
            wi_fmt(b, sizeof b, s->v[1]);
            wi_fmt(x, sizeof x, s->v[2]);
            wi_fmt(y, sizeof y, s->v[3]);
            return wi_fail_at(err, HK_EINVAL, tab->file, s->line,
                              "Mod/Pha (%s, %s deg) disagree with Re/Im (%s, %s)", a, b, x, y);
        }
        double rel = s->scale > 0 ? s->diff / s->scale : 0;
        tab->modpha_off++;
        if (rel >= tab->modpha_worst) {
            tab->modpha_worst = rel;
            tab->modpha_line = s->line;
        }
    }
    return HK_OK;
}

static int parse_row(wi_table *tab, const wi_tokens *tk, long line, int modpha_col,
                     hk_error *err)
{
    if (tab->nrows == tab->cap) {
        int rc = grow(tab, err);
        if (rc)
            return rc;
    }
    double *row = tab->v + tab->nrows * tab->ncols;
    memset(row, 0, tab->ncols * sizeof *row);
    for (size_t c = 0; c < tk->n; c++) {
        int why = wi_number(tk->s[c], tk->len[c], &row[c]);
        if (why != WI_NUM_OK)
            return token_error(tab, line, tk, c, why, err);
    }
    if (modpha_col >= 0 && tk->n >= (size_t)modpha_col + 4) {
        int rc = check_modpha(tab, tk, row, (size_t)modpha_col, line, err);
        if (rc)
            return rc;
    }
    tab->line[tab->nrows] = line;
    tab->nv[tab->nrows] = (unsigned char)tk->n;
    tab->nrows++;
    return HK_OK;
}

/* Before the first row, a line that does not start with a number is a
 * header, unless everything after its first token reads as a row would:
 * then it is a row with a bad first number, and an error. */
static int is_header(const wi_tokens *tk, size_t mincols, size_t maxcols)
{
    double v;
    if (wi_number(tk->s[0], tk->len[0], &v) == WI_NUM_OK)
        return 0;
    if (tk->total < mincols || tk->total > maxcols)
        return 1;
    for (size_t c = 1; c < tk->n; c++)
        if (wi_number(tk->s[c], tk->len[c], &v) != WI_NUM_OK)
            return 1;
    return 0;
}

int wi_table_parse(wi_table *tab, const wi_text *t, size_t mincols, size_t maxcols,
                   int modpha_col, hk_error *err)
{
    memset(tab, 0, sizeof *tab);
    tab->file = t->label;
    tab->ncols = maxcols;
    wi_lines it;
    wi_lines_init(&it, t);
    const char *s;
    size_t n;
    wi_tokens tk;
    while (wi_lines_next(&it, &s, &n)) {
        wi_split(s, n, 0, &tk);
        if (tk.total == 0)
            continue;
        /* WAMIT writes at most one title line (NUMHDR = 1); a second
         * non-numeric line is garbage and is reported as such below */
        if (tab->nrows == 0 && tab->headers == 0 && is_header(&tk, mincols, maxcols)) {
            tab->headers++;   /* a title line such as "WAMIT Numeric Output -- ..." */
            continue;
        }
        if (tk.total < mincols || tk.total > maxcols) {
            int rc = count_error(tab, it.lineno, tk.total, mincols, maxcols, err);
            wi_table_free(tab);
            return rc;
        }
        int rc = parse_row(tab, &tk, it.lineno, modpha_col, err);
        if (rc) {
            wi_table_free(tab);
            return rc;
        }
    }
    if (tab->nrows == 0) {
        wi_table_free(tab);
        return it.lineno == 0
                   ? hk_fail(err, HK_EINVAL, "%s: the file is empty", t->label)
                   : hk_fail(err, HK_EINVAL, "%s:%ld: no data rows in the file", t->label,
                             it.lineno);
    }
    int rc = judge_modpha(tab, err);
    free(tab->sus);
    tab->sus = NULL;
    tab->nsus = tab->capsus = 0;
    if (rc)
        wi_table_free(tab);
    return rc;
}
