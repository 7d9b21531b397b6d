/* inputs.c -- the WAMIT input and summary files that hold scales, depth and
 * body data: .cfg (first-column kind), .pot (depth, bodies, headings), .frc
 * (CoG, inertia, external matrices), .out (what WAMIT used), .gdf (ULEN,
 * gravity).  Input files are read the way Fortran list-directed READs
 * read them: each READ starts on a new line, takes as many lines as it
 * needs, and ignores what follows on its last line (comments). */
#include "wamit_internal.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void wi_inputs_init(wi_inputs *in)
{
    memset(in, 0, sizeof *in);
    in->iperout = in->iperio = in->ialtfrc = in->ialtpot = -1;
    in->rho.v = in->g.v = in->ulen.v = in->depth.v = NAN;
}

void wi_inputs_free(wi_inputs *in)
{
    free(in->body);
    free(in->pot_head);
    wi_inputs_init(in);
}

wi_body *wi_inputs_body(wi_inputs *in, size_t k)
{
    if (k >= 100000)
        return NULL;
    if (k >= in->nb_alloc) {
        size_t n = k + 4;
        wi_body *b = realloc(in->body, n * sizeof *b);
        if (!b)
            return NULL;
        memset(b + in->nb_alloc, 0, (n - in->nb_alloc) * sizeof *b);
        in->body = b;
        in->nb_alloc = n;
    }
    return &in->body[k];
}

/* Takes v for slot unless a file of higher priority gave it already; two
 * files that disagree are reported. */
static void offer(wi_value *slot, double v, const char *src, int prio, const char *what,
                  wamit_report *rep)
{
    if (!isnan(slot->v) && !(v == slot->v || fabs(v - slot->v) <= 1e-6 * fabs(slot->v)))
        wamit_report_add(rep, "%s: %s = %g, but %s says %g; %s used", wi_basename(src), what,
                         v, wi_basename(slot->src), slot->v,
                         prio > slot->prio ? wi_basename(src) : wi_basename(slot->src));
    if (isnan(slot->v) || prio > slot->prio) {
        slot->v = v;
        slot->src = src;
        slot->prio = prio;
    }
}

/* ---- lines of a small input file -------------------------------------------- */

typedef struct in_line {
    const char *s;
    size_t n;
    long no;
} in_line;

typedef struct in_file {
    const char *label;
    in_line *l;
    size_t n, at;
} in_file;

static int in_open(in_file *f, const wi_text *t, hk_error *err)
{
    memset(f, 0, sizeof *f);
    f->label = t->label;
    size_t cap = 16;
    f->l = malloc(cap * sizeof *f->l);
    if (!f->l)
        return hk_fail(err, HK_ENOMEM, "%s: out of memory", t->label);
    wi_lines it;
    wi_lines_init(&it, t);
    const char *s;
    size_t n;
    while (wi_lines_next(&it, &s, &n)) {
        wi_tokens tk;
        wi_split(s, n, 1, &tk);
        if (tk.total == 0 && f->n > 0)   /* blank lines after the title */
            continue;
        if (f->n == cap) {
            in_line *nl = realloc(f->l, 2 * cap * sizeof *nl);
            if (!nl) {
                free(f->l);
                f->l = NULL;
                return hk_fail(err, HK_ENOMEM, "%s: out of memory", t->label);
            }
            f->l = nl;
            cap *= 2;
        }
        f->l[f->n++] = (in_line){s, n, it.lineno};
    }
    return HK_OK;
}

static void in_close(in_file *f)
{
    free(f->l);
    f->l = NULL;
}

/* Numbers at the start of a line, at most max of them. */
static size_t lead_numbers(const in_line *l, double *v, size_t max)
{
    wi_tokens tk;
    wi_split(l->s, l->n, 1, &tk);
    size_t k = 0;
    double tmp;
    while (k < tk.n && k < max && wi_number(tk.s[k], tk.len[k], v ? &v[k] : &tmp) == WI_NUM_OK)
        k++;
    return k;
}

static size_t lead_count(const in_line *l) { return lead_numbers(l, NULL, WI_MAX_TOKENS); }

/* One Fortran list-directed READ of n numbers. */
static int in_read(in_file *f, double *v, size_t n, const char *what, hk_error *err)
{
    size_t got = 0;
    while (got < n) {
        if (f->at >= f->n)
            return wi_fail_at(err, HK_EINVAL, f->label, 0, "ends before %s", what);
        const in_line *l = &f->l[f->at++];
        size_t pos = 0, len;
        const char *tok;
        while (got < n && wi_next_token(l->s, l->n, &pos, 1, &tok, &len)) {
            if (wi_number(tok, len, &v[got]) != WI_NUM_OK)
                return wi_fail_at(err, HK_EINVAL, f->label, l->no,
                                  "expected %s (%zu number%s), found '%.*s'", what, n,
                                  n == 1 ? "" : "s", (int)(len > 30 ? 30 : len), tok);
            got++;
        }
    }
    return HK_OK;
}

static long in_lineno(const in_file *f)
{
    return f->at > 0 && f->at <= f->n ? f->l[f->at - 1].no : 0;
}

static int as_count(const in_file *f, double v, double max, const char *what, hk_error *err)
{
    if (v != floor(v) || fabs(v) > max)
        return wi_fail_at(err, HK_EINVAL, f->label, in_lineno(f), "%s = %g is not a count",
                          what, v);
    return HK_OK;
}

/* ---- .cfg --------------------------------------------------------------------- */

static int cfg_value(const wi_text *t, long line, const char *key, const char *s, size_t n,
                     int lo, int hi, int *out, hk_error *err)
{
    wi_tokens tk;
    wi_split(s, n, 0, &tk);
    double v = 0;
    if (tk.n == 0 || wi_number(tk.s[0], tk.len[0], &v) != WI_NUM_OK || v != floor(v) ||
        v < lo || v > hi)
        return wi_fail_at(err, HK_EINVAL, t->label, line, "%s: expected an integer %d..%d",
                          key, lo, hi);
    *out = (int)v;
    return HK_OK;
}

int wi_read_cfg(wi_inputs *in, const wi_text *t, wamit_report *rep, hk_error *err)
{
    static const char *const keys[4] = {"IPEROUT", "IPERIO", "IALTFRC", "IALTPOT"};
    static const int hi[4] = {4, 4, 3, 2};
    int *slots[4] = {&in->iperout, &in->iperio, &in->ialtfrc, &in->ialtpot};
    in->cfg_src = t->label;
    wi_lines it;
    wi_lines_init(&it, t);
    const char *s;
    size_t n;
    while (wi_lines_next(&it, &s, &n)) {
        const char *eq = memchr(s, '=', n);
        if (!eq)
            continue;
        char key[32];
        size_t k = 0;
        for (const char *p = s; p < eq && k + 1 < sizeof key; p++)
            if (!isspace((unsigned char)*p))
                key[k++] = (char)toupper((unsigned char)*p);
        key[k] = 0;
        for (int i = 0; i < 4; i++)
            if (strcmp(key, keys[i]) == 0) {
                int rc = cfg_value(t, it.lineno, keys[i], eq + 1, n - (size_t)(eq + 1 - s), 1,
                                   hi[i], slots[i], err);
                if (rc)
                    return rc;
            }
    }
    wamit_report_add(rep, "%s: only IPEROUT, IPERIO, IALTFRC and IALTPOT are used",
                     wi_basename(t->label));
    return HK_OK;
}

/* ---- .gdf ----------------------------------------------------------------------- */

int wi_read_gdf(wi_inputs *in, const wi_text *t, wamit_report *rep, hk_error *err)
{
    in_file f;
    int rc = in_open(&f, t, err);
    if (rc)
        return rc;
    double v[2];
    f.at = 1;   /* line 1 is the title */
    rc = in_read(&f, v, 2, "ULEN GRAV", err);
    if (!rc && !(v[0] > 0 && v[1] > 0))
        rc = wi_fail_at(err, HK_EINVAL, t->label, in_lineno(&f),
                        "ULEN and GRAV must be positive");
    if (!rc) {
        offer(&in->ulen, v[0], t->label, 1, "ULEN", rep);
        offer(&in->g, v[1], t->label, 1, "gravity", rep);
        wamit_report_add(rep, "%s: only ULEN and GRAV are used (not the panels)",
                         wi_basename(t->label));
    }
    in_close(&f);
    return rc;
}

/* ---- .pot ------------------------------------------------------------------------ */

/* Finds the IRAD IDIFF line (two numbers, each -1, 0 or 1) and, before it,
 * HBOT: alone on a line (v7), or with XBODY(1-4) on one line (older
 * single-body form, IALTPOT=1). */
static int pot_head(in_file *f, double *hbot, double *xbody, int *oneline, hk_error *err)
{
    long hline = 0;
    *oneline = 0;
    for (size_t i = 1; i < f->n; i++) {
        double v[6];
        size_t k = lead_numbers(&f->l[i], v, 6);
        if (k == 2 && lead_count(&f->l[i]) == 2 && fabs(v[0]) <= 1 && fabs(v[1]) <= 1 &&
            v[0] == floor(v[0]) && v[1] == floor(v[1]) && hline) {
            f->at = i + 1;
            return HK_OK;
        }
        if (k >= 5) {
            *hbot = v[0];
            memcpy(xbody, v + 1, 4 * sizeof *xbody);
            *oneline = 1;
            hline = f->l[i].no;
        } else if (k == 1 && !*oneline) {
            *hbot = v[0];
            hline = f->l[i].no;
        }
    }
    return wi_fail_at(err, HK_EINVAL, f->label, 0,
                      "layout not recognised (no HBOT followed by an IRAD IDIFF line); "
                      "name the numeric files instead of the basename to do without it");
}

/* NPER/NBETA and the list: a negative count means start and increment. */
static int pot_list(in_file *f, const char *what, double **out, size_t *n, hk_error *err)
{
    double c;
    int rc = in_read(f, &c, 1, what, err);
    if (!rc)
        rc = as_count(f, c, 1e6, what, err);
    if (rc)
        return rc;
    size_t cnt = (size_t)fabs(c);
    double *v = malloc((cnt + 2) * sizeof *v);
    if (!v)
        return hk_fail(err, HK_ENOMEM, "%s: out of memory", f->label);
    if (cnt > 0)
        rc = in_read(f, v, c < 0 ? 2 : cnt, what, err);
    if (!rc && c < 0) {
        double start = v[0], step = v[1];
        for (size_t i = 0; i < cnt; i++)
            v[i] = start + (double)i * step;
    }
    if (rc) {
        free(v);
        return rc;
    }
    *out = v;
    *n = cnt;
    return HK_OK;
}

static int pot_set_body(wi_inputs *in, const in_file *f, size_t k, const double *x,
                        hk_error *err)
{
    wi_body *b = wi_inputs_body(in, k);
    if (!b)
        return hk_fail(err, HK_ENOMEM, "%s: out of memory", f->label);
    memcpy(b->xbody, x, 4 * sizeof *x);
    b->has_xbody = 1;
    b->xbody_src = f->label;
    return HK_OK;
}

static int pot_bodies(wi_inputs *in, in_file *f, hk_error *err)
{
    double nb;
    int rc = in_read(f, &nb, 1, "NBODY", err);
    if (!rc)
        rc = as_count(f, nb, 1000, "NBODY", err);
    if (!rc && nb < 1)
        rc = wi_fail_at(err, HK_EINVAL, f->label, in_lineno(f), "NBODY = %g", nb);
    for (size_t k = 0; !rc && k < (size_t)nb; k++) {
        double x[4], imode[6];
        if (f->at >= f->n)
            return wi_fail_at(err, HK_EINVAL, f->label, 0, "ends before the GDF name of body %zu",
                              k + 1);
        f->at++;   /* the GDF file name */
        rc = in_read(f, x, 4, "XBODY(1-4)", err);
        if (!rc)
            rc = in_read(f, imode, 6, "IMODE(1-6)", err);
        if (!rc)
            rc = pot_set_body(in, f, k, x, err);
    }
    if (!rc)
        in->nbody = (size_t)nb;
    return rc;
}

static int pot_parse(wi_inputs *in, in_file *f, wamit_report *rep, hk_error *err)
{
    double hbot = 0, x[4] = {0}, imode[6], *per = NULL;
    size_t nper = 0;
    int oneline;
    int rc = pot_head(f, &hbot, x, &oneline, err);
    if (!rc && oneline)
        rc = in_read(f, imode, 6, "IMODE(1-6)", err);
    if (!rc)
        rc = pot_list(f, "NPER and the periods", &per, &nper, err);
    free(per);
    if (!rc)
        rc = pot_list(f, "NBETA and the headings", &in->pot_head, &in->npot_head, err);
    if (!rc && oneline) {
        rc = pot_set_body(in, f, 0, x, err);
        in->nbody = 1;
    } else if (!rc) {
        rc = pot_bodies(in, f, err);
    }
    if (rc)
        return rc;
    offer(&in->depth, hbot <= 0 ? INFINITY : hbot, f->label, 1, "water depth", rep);
    in->nbody_src = f->label;
    wamit_report_add(rep, "%s: only HBOT, NBODY, XBODY and the headings are used",
                     wi_basename(f->label));
    return HK_OK;
}

int wi_read_pot(wi_inputs *in, const wi_text *t, wamit_report *rep, hk_error *err)
{
    in_file f;
    int rc = in_open(&f, t, err);
    if (rc)
        return rc;
    in->pot_src = t->label;
    free(in->pot_head);
    in->pot_head = NULL;
    in->npot_head = 0;
    rc = pot_parse(in, &f, rep, err);
    in_close(&f);
    return rc;
}

/* ---- .frc ------------------------------------------------------------------------ */

/* IALTFRC = 1: VCG then XPRDCT; IALTFRC = 2: RHO, XCG YCG ZCG, IMASS ...
 * Told by the .cfg, else by the fifth line: one number (IMASS) or three
 * (the last row of XPRDCT). */
static int frc_form(const wi_inputs *in, const in_file *f)
{
    if (in->ialtfrc == 1 || in->ialtfrc == 2)
        return in->ialtfrc;
    if (in->ialtfrc == 3)
        return 3;
    return f->n > 4 && lead_count(&f->l[4]) == 1 ? 2 : 1;
}

static int frc_matrix(in_file *f, double *m, int *has, const char *what, hk_error *err)
{
    double flag;
    int rc = in_read(f, &flag, 1, what, err);
    if (rc)
        return rc;
    if (flag != 0 && flag != 1)
        return wi_fail_at(err, HK_EINVAL, f->label, in_lineno(f), "%s = %g: expected 0 or 1",
                          what, flag);
    *has = flag == 1;
    for (int r = 0; *has && r < 6 && !rc; r++)
        rc = in_read(f, m + 6 * r, 6, "a row of 6 numbers", err);
    return rc;
}

static int frc_form1(wi_inputs *in, in_file *f, size_t nbody, hk_error *err)
{
    int rc = HK_OK;
    for (size_t k = 0; k < nbody && !rc; k++) {
        wi_body *b = wi_inputs_body(in, k);
        if (!b)
            return hk_fail(err, HK_ENOMEM, "%s: out of memory", f->label);
        double vcg;
        rc = in_read(f, &vcg, 1, "VCG", err);
        for (int r = 0; r < 3 && !rc; r++)
            rc = in_read(f, b->gyr + 3 * r, 3, "a row of XPRDCT", err);
        if (rc)
            break;
        b->cog[0] = b->cog[1] = 0;
        b->cog[2] = vcg;
        b->has_cog = b->cog_z_only = 1;
        b->cog_src = f->label;
        b->has_gyr = 1;
        b->gyr_src = f->label;
    }
    return rc;
}

static int frc_form2(wi_inputs *in, in_file *f, size_t nbody, wamit_report *rep, hk_error *err)
{
    double rho;
    int rc = in_read(f, &rho, 1, "RHO", err);
    if (!rc && !(rho > 0))
        rc = wi_fail_at(err, HK_EINVAL, f->label, in_lineno(f), "RHO = %g", rho);
    if (!rc)
        offer(&in->rho, rho, f->label, 1, "rho", rep);
    for (size_t k = 0; k < nbody && !rc; k++) {
        wi_body *b = wi_inputs_body(in, k);
        if (!b)
            return hk_fail(err, HK_ENOMEM, "%s: out of memory", f->label);
        rc = in_read(f, b->cog, 3, "XCG YCG ZCG", err);
        if (!rc)
            rc = frc_matrix(f, b->mass, &b->has_mass, "IMASS", err);
        if (!rc)
            rc = frc_matrix(f, b->damp, &b->has_damp, "IDAMP", err);
        if (!rc)
            rc = frc_matrix(f, b->stif, &b->has_stif, "ISTIF", err);
        b->has_cog = !rc;
        b->cog_src = b->frc_src = f->label;
    }
    return rc;
}

int wi_read_frc(wi_inputs *in, const wi_text *t, wamit_report *rep, hk_error *err)
{
    in_file f;
    int rc = in_open(&f, t, err);
    if (rc)
        return rc;
    int form = frc_form(in, &f);
    size_t nbody = in->nbody ? in->nbody : 1;
    const char *name = wi_basename(t->label);
    f.at = 2;   /* title, IOPTN */
    if (f.n < 2)
        rc = wi_fail_at(err, HK_EINVAL, t->label, 0, "ends before IOPTN");
    else if (form == 3)
        wamit_report_add(rep, "%s: IALTFRC = 3 (global matrices) is not read; file ignored",
                         name);
    else if (form == 1)
        rc = frc_form1(in, &f, nbody, err);
    else
        rc = frc_form2(in, &f, nbody, rep, err);
    if (!rc && form != 3) {
        wamit_report_add(rep, "%s: read as IALTFRC = %d%s; %s", name, form,
                         in->ialtfrc < 0 ? " (told by its layout)" : "",
                         form == 1 ? "IOPTN, NBETAH and field points are not used"
                                   : "IOPTN, NBETAH and field points are not used; the "
                                     "matrices are taken as dimensional SI");
        if (nbody > 1)
            wamit_report_add(rep, "%s: assumed one block per body, in body order", name);
    }
    in_close(&f);
    return rc;
}

/* ---- .out ----------------------------------------------------------------------- */

static int numbers_after(const wi_text *t, long line, const char *s, size_t n, const char *key,
                         double *v, size_t count, hk_error *err)
{
    const char *p = wi_find(s, n, key);
    if (!p)
        return HK_ENOTFOUND;
    p += strlen(key);
    wi_tokens tk;
    wi_split(p, n - (size_t)(p - s), 0, &tk);
    size_t k = 0, got = 0;
    if (k < tk.n && tk.len[k] == 1 && tk.s[k][0] == '=')
        k++;
    for (; got < count && k < tk.n; k++, got++) {
        if (tk.len[k] >= 3 && strncmp(tk.s[k], "infinite", tk.len[k] < 8 ? tk.len[k] : 8) == 0) {
            v[got] = INFINITY;
            continue;
        }
        if (wi_number(tk.s[k], tk.len[k], &v[got]) != WI_NUM_OK)
            break;
    }
    if (got < count)
        return wi_fail_at(err, HK_EINVAL, t->label, line, "expected %zu number%s after '%s'",
                          count, count == 1 ? "" : "s", key);
    return HK_OK;
}

static wi_body *out_body(wi_inputs *in, hk_error *err, const wi_text *t)
{
    wi_body *b = wi_inputs_body(in, in->out_bodies ? in->out_bodies - 1 : 0);
    if (!b)
        hk_fail(err, HK_ENOMEM, "%s: out of memory", t->label);
    return b;
}

static int out_xbody(wi_inputs *in, const wi_text *t, long line, const char *s, size_t n,
                     wamit_report *rep, hk_error *err)
{
    static const char *const keys[4] = {"XBODY", "YBODY", "ZBODY", "PHIBODY"};
    double x[4];
    for (int k = 0; k < 4; k++) {
        int rc = numbers_after(t, line, s, n, keys[k], &x[k], 1, err);
        if (rc == HK_ENOTFOUND)
            return wi_fail_at(err, HK_EINVAL, t->label, line, "expected %s", keys[k]);
        if (rc)
            return rc;
    }
    in->out_bodies++;
    wi_body *b = out_body(in, err, t);
    if (!b)
        return HK_ENOMEM;
    if (b->has_xbody) {
        for (int k = 0; k < 4; k++)
            if (fabs(b->xbody[k] - x[k]) > 1e-4 * fmax(1, fabs(x[k])))
                wamit_report_add(rep, "%s: body %zu %s = %g, but %s says %g; %s used",
                                 wi_basename(t->label), in->out_bodies, keys[k], x[k],
                                 wi_basename(b->xbody_src), b->xbody[k], wi_basename(t->label));
    }
    memcpy(b->xbody, x, sizeof x);
    b->has_xbody = 1;
    b->xbody_src = t->label;
    return HK_OK;
}

static void out_compare3(wamit_report *rep, const wi_text *t, size_t body, const char *what,
                         const double *have, const char *have_src, const double *v, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (fabs(have[k] - v[k]) > 1e-4 * fmax(1, fabs(v[k]))) {
            wamit_report_add(rep, "%s: body %zu %s differs from %s; %s used",
                             wi_basename(t->label), body, what, wi_basename(have_src),
                             wi_basename(have_src));
            return;
        }
}

static int out_cog(wi_body *b, const wi_text *t, long line, const char *s, size_t n,
                   size_t body, wamit_report *rep, hk_error *err)
{
    double v[3];
    int rc = numbers_after(t, line, s, n, ":", v, 3, err);
    if (rc)
        return rc;
    if (b->has_cog && b->cog_z_only) {   /* .frc form 1 gave VCG only */
        out_compare3(rep, t, body, "VCG", b->cog + 2, b->cog_src, v + 2, 1);
        b->cog[0] = v[0];
        b->cog[1] = v[1];
        b->cog_z_only = 0;
    } else if (b->has_cog) {
        out_compare3(rep, t, body, "centre of gravity", b->cog, b->cog_src, v, 3);
    } else {
        memcpy(b->cog, v, sizeof v);
        b->cog_src = t->label;
        b->has_cog = 1;
    }
    return HK_OK;
}

/* "Radii of gyration:" and three numbers, then two more lines of three. */
static int out_radii(wi_body *b, const wi_text *t, wi_lines *it, const char *s, size_t n,
                     size_t body, wamit_report *rep, hk_error *err)
{
    double v[9];
    long line = it->lineno;
    int rc = numbers_after(t, line, s, n, "Radii of gyration:", v, 3, err);
    if (rc)
        return rc;
    for (int r = 1; r < 3; r++) {
        const char *s2;
        size_t n2;
        if (!wi_lines_next(it, &s2, &n2))
            return wi_fail_at(err, HK_EINVAL, t->label, line, "radii of gyration cut short");
        wi_tokens tk;
        wi_split(s2, n2, 0, &tk);
        for (int c = 0; c < 3; c++)
            if ((size_t)c >= tk.n || wi_number(tk.s[c], tk.len[c], &v[3 * r + c]) != WI_NUM_OK)
                return wi_fail_at(err, HK_EINVAL, t->label, it->lineno,
                                  "expected 3 numbers (radii of gyration)");
    }
    if (b->has_gyr) {
        out_compare3(rep, t, body, "radii of gyration", b->gyr, b->gyr_src, v, 9);
    } else {
        memcpy(b->gyr, v, sizeof v);
        b->has_gyr = 1;
        b->gyr_src = t->label;
    }
    return HK_OK;
}

/* One line of the body block (the radii of gyration take two more); returns
 * HK_OK also when the line holds none of the keys. */
static int out_body_line(wi_inputs *in, const wi_text *t, wi_lines *it, const char *s, size_t n,
                         wamit_report *rep, hk_error *err)
{
    long line = it->lineno;
    double v[9];
    int rc;
    if (wi_find(s, n, "XBODY"))
        return out_xbody(in, t, line, s, n, rep, err);
    wi_body *b = out_body(in, err, t);
    if (!b)
        return HK_ENOMEM;
    size_t body = in->out_bodies ? in->out_bodies : 1;
    if ((rc = numbers_after(t, line, s, n, "Volumes (VOLX,VOLY,VOLZ):", v, 3, err)) != HK_ENOTFOUND) {
        memcpy(b->volume, v, 3 * sizeof *v);
        b->has_volume = !rc;
        return rc;
    }
    if ((rc = numbers_after(t, line, s, n, "Center of Buoyancy (Xb,Yb,Zb):", v, 3, err)) !=
        HK_ENOTFOUND) {
        memcpy(b->cob, v, 3 * sizeof *v);
        b->has_cob = !rc;
        return rc;
    }
    static const char *const ckeys[3] = {"C(3,3),C(3,4),C(3,5):", "C(4,4),C(4,5),C(4,6):",
                                         "C(5,5),C(5,6):"};
    static const size_t coff[3] = {0, 3, 6}, ccount[3] = {3, 3, 2};
    for (int k = 0; k < 3; k++)
        if ((rc = numbers_after(t, line, s, n, ckeys[k], v, ccount[k], err)) != HK_ENOTFOUND) {
            memcpy(b->out_c + coff[k], v, ccount[k] * sizeof *v);
            b->has_out_c |= !rc;
            return rc;
        }
    if (wi_find(s, n, "Center of Gravity"))
        return out_cog(b, t, line, s, n, body, rep, err);
    if (wi_find(s, n, "Radii of gyration:"))
        return out_radii(b, t, it, s, n, body, rep, err);
    return HK_OK;
}

static int out_scales(wi_inputs *in, const wi_text *t, long line, const char *s, size_t n,
                      wamit_report *rep, hk_error *err)
{
    static const char *const keys[4] = {"Gravity:", "Length scale:", "Water depth:",
                                        "Water density:"};
    static const char *const what[4] = {"gravity", "ULEN", "water depth", "rho"};
    wi_value *slot[4] = {&in->g, &in->ulen, &in->depth, &in->rho};
    for (int k = 0; k < 4; k++) {
        double v;
        int rc = numbers_after(t, line, s, n, keys[k], &v, 1, err);
        if (rc == HK_ENOTFOUND)
            continue;
        if (rc)
            return rc;
        if (!(v > 0))
            return wi_fail_at(err, HK_EINVAL, t->label, line, "%s %g", keys[k], v);
        if (k != 2 && isinf(v))
            return wi_fail_at(err, HK_EINVAL, t->label, line, "%s infinite", keys[k]);
        offer(slot[k], v, t->label, 3, what[k], rep);
    }
    return HK_OK;
}

int wi_read_out(wi_inputs *in, const wi_text *t, wamit_report *rep, hk_error *err)
{
    wi_lines it;
    wi_lines_init(&it, t);
    const char *s;
    size_t n;
    in->out_src = t->label;
    in->out_bodies = 0;
    while (wi_lines_next(&it, &s, &n)) {
        if (wi_find(s, n, "Wave period"))   /* the per-frequency tables begin */
            break;
        int rc = out_scales(in, t, it.lineno, s, n, rep, err);
        if (!rc)
            rc = out_body_line(in, t, &it, s, n, rep, err);
        if (rc)
            return rc;
    }
    wamit_report_add(rep, "%s: only the scales and body data before the first 'Wave period' "
                     "are used (the tables repeat the numeric files)", wi_basename(t->label));
    return HK_OK;
}
