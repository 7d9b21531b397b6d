/* bem -- the frequency-domain panel solver: added mass, damping, exciting
 * forces and RAOs of the body whose mesh records (mesh2db) come in.  See
 * bem(1) and share/doc/bem.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bem.h"
#include "bem_internal.h"
#include "cli.h"
#include "hdb.h"
#include "mesh.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char usage_text[] =
    "Usage: bem [options] [IN] > OUT\n"
    "Radiation and diffraction of the body whose wetted-surface mesh records\n"
    "(mesh/vertices, mesh/panels, mesh/symmetry; mesh2db writes them) come in:\n"
    "hydro/added_mass, hydro/damping, hydro/excitation (and _haskind), hydro/rao,\n"
    "hydro/added_mass_zero and _inf, hydro/drift (_pressure, _momentum), as\n"
    "wamit2db writes them.  Every other record\n"
    "passes through (IN default stdin).  share/doc/bem.md.\n"
    "\n"
    "Options:\n"
    "  -o, --output FILE      write to FILE (atomically) instead of stdout\n"
    "      --depth H|inf      water depth in m (default inf: deep water)\n"
    "      --omega LIST       frequencies in rad/s: W1,W2,... or START:STEP:STOP,\n"
    "                         ascending; 0 and inf: the zero- and infinite-frequency\n"
    "                         limits, only those named (default 20 up to the mesh's\n"
    "                         limit and both limits, see bem(1))\n"
    "      --period LIST      periods in s instead, any order, the same forms; as\n"
    "                         WAMIT: 0 the infinite, -1 or inf the zero frequency\n"
    "      --heading LIST     wave headings in deg, the same forms, within -720..720\n"
    "                         (default 0:45:180)\n"
    "      --no-limits        no zero- and infinite-frequency added mass\n"
    "      --no-lid           keep the irregular frequencies: no equations on the\n"
    "                         interior waterplane (faster)\n"
    "      --lid auto|always|fine  where the interior waterplane's equations go: auto\n"
    "                         (the default) only where irregular frequencies can be,\n"
    "                         from 0.9 times a lower bound on the first; always at\n"
    "                         every frequency; both on a grid as coarse as the\n"
    "                         frequency allows; fine: always, the finest grid\n"
    "      --no-drift         no mean drift forces (hydro/drift*)\n"
    "      --source           the source formulation instead of Green's identity\n"
    "                         (no lid)\n"
    "      --threads N        OpenMP threads for the assembly (default: all)\n"
    "  -q, --quiet            no summary on stderr\n"
    "      --help             this help\n"
    "      --version          the version\n"
    "\n"
    "Exit status: 0 success, 1 failure, 2 usage error.\n";

enum { MAX_LIST = 100000, MAX_HEADING = 720 };

typedef struct args {
    const char *in, *out;
    const char *freq_option;  /* "--omega" or "--period" when given, else NULL */
    int want_zero, want_inf;  /* the list named 0 or inf (the limits) */
    int quiet, no_limits, source, threads, no_lid, lid_mode, no_drift;
    double depth;
    double *omega, *heading;
    size_t nomega, nheading;
} args;

/* "A,B,C" or "START:STEP:STOP" (STOP included within STEP/1e6) into a new
 * array; 0 or a usage exit code. */
static int compare_doubles(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

/* A usage error naming a value that appears twice in x[n], else 0. */
static int check_duplicates(const hk_tool *tool, const char *name, const double *x, size_t n)
{
    double *y = malloc((n ? n : 1) * sizeof *y);
    if (!y)
        return hk_cli_usage(tool, "%s: out of memory", name);
    memcpy(y, x, n * sizeof *y);
    qsort(y, n, sizeof *y, compare_doubles);
    int code = 0;
    for (size_t k = 1; !code && k < n; k++)
        if (y[k] == y[k - 1])
            code = hk_cli_usage(tool, "%s: %g appears twice", name, y[k]);
    free(y);
    return code;
}

/* A usage error naming two headings of h[n] that are the same direction
 * (equal modulo 360 deg to 1e-9 deg), else 0: the same problem twice, and
 * two entries of one direction in every heading-indexed record. */
typedef struct direction {
    double mod, deg;
} direction;

static int compare_directions(const void *a, const void *b)
{
    const direction *x = a, *y = b;
    return (x->mod > y->mod) - (x->mod < y->mod);
}

static int check_directions(const hk_tool *tool, const double *h, size_t n)
{
    direction *d = malloc((n ? n : 1) * sizeof *d);
    if (!d)
        return hk_cli_usage(tool, "--heading: out of memory");
    for (size_t k = 0; k < n; k++) {
        double m = fmod(h[k], 360.0);
        d[k] = (direction){m < 0 ? m + 360.0 : m, h[k]};
    }
    qsort(d, n, sizeof *d, compare_directions);
    const double tol = 1e-9;
    int code = 0;
    for (size_t k = 1; !code && k < n; k++)
        if (d[k].mod - d[k - 1].mod <= tol)
            code = hk_cli_usage(tool, "--heading: %g and %g deg are the same direction",
                                fmin(d[k - 1].deg, d[k].deg), fmax(d[k - 1].deg, d[k].deg));
    if (!code && n > 1 && d[0].mod + 360.0 - d[n - 1].mod <= tol)
        code = hk_cli_usage(tool, "--heading: %g and %g deg are the same direction",
                            fmin(d[0].deg, d[n - 1].deg), fmax(d[0].deg, d[n - 1].deg));
    free(d);
    return code;
}

static int parse_list(const hk_tool *tool, const char *name, const char *v, double **out,
                      size_t *n, int allow_inf, int ascending)
{
    if (!v || !*v)
        return hk_cli_usage(tool, "%s needs a list of numbers", name);
    free(*out);
    *out = NULL;
    *n = 0;
    char *buf = strdup(v);
    if (!buf)
        return hk_cli_usage(tool, "%s: out of memory", name);
    int code = 0;
    if (strchr(buf, ':')) {
        char *p1 = strchr(buf, ':'), *p2 = p1 ? strchr(p1 + 1, ':') : NULL;
        double a, s, b;
        if (p2)
            *p1 = *p2 = '\0';
        if (!p2 || strchr(p2 + 1, ':') || hk_parse_double(buf, &a, 0) ||
            hk_parse_double(p1 + 1, &s, 0) || hk_parse_double(p2 + 1, &b, 0) || !(s > 0) ||
            !(b >= a)) {
            code = hk_cli_usage(tool, "%s: '%s' is not START:STEP:STOP with STEP > 0 and "
                                "STOP >= START", name, v);
        } else {
            double count = floor((b - a) / s + 1e-6) + 1;
            if (count > MAX_LIST) {
                code = hk_cli_usage(tool, "%s: '%s' makes more than %d values", name, v,
                                    MAX_LIST);
            } else if (!(*out = malloc((size_t)count * sizeof **out))) {
                code = hk_cli_usage(tool, "%s: out of memory", name);
            } else {
                for (size_t k = 0; k < (size_t)count; k++)
                    (*out)[k] = a + (double)k * s;
                *n = (size_t)count;
            }
        }
    } else {
        size_t cap = 1;
        for (const char *c = buf; *c; c++)
            cap += *c == ',';
        *out = malloc(cap * sizeof **out);
        char *save = NULL, *tok = *out ? strtok_r(buf, ",", &save) : NULL;
        for (; tok && !code; tok = strtok_r(NULL, ",", &save)) {
            double x;
            if (hk_parse_double(tok, &x, allow_inf) || x == -INFINITY)
                code = hk_cli_usage(tool, "%s: '%s' is not a number", name, tok);
            else
                (*out)[(*n)++] = x;
        }
        if (!code && *n != cap)
            code = hk_cli_usage(tool, "%s: '%s' has an empty entry", name, v);
    }
    free(buf);
    if (!code)
        code = check_duplicates(tool, name, *out, *n);
    for (size_t k = 1; !code && ascending && k < *n; k++)
        if (!((*out)[k] > (*out)[k - 1]))
            code = hk_cli_usage(tool, "%s: the values must be ascending ('%s')", name, v);
    return code;
}

/* --omega (rad/s, ascending) or --period (s, any order) into a->omega,
 * ascending, without the limits: 0 and inf set a->want_zero, a->want_inf
 * (for periods the WAMIT way: 0 is the infinite frequency, -1 and inf the
 * zero frequency). */
static int parse_frequencies(const hk_tool *tool, const char *name, const char *v, args *a)
{
    int period = strcmp(name, "--period") == 0;
    int code = parse_list(tool, name, v, &a->omega, &a->nomega, 1, !period);
    a->want_zero = a->want_inf = 0;
    size_t kept = 0;
    for (size_t k = 0; !code && k < a->nomega; k++) {
        double x = a->omega[k];
        int zero = period ? x == -1 || isinf(x) : x == 0;
        int inf = period ? x == 0 : isinf(x);
        if (zero && a->want_zero)
            code = hk_cli_usage(tool, "%s: -1 and inf both mean the zero frequency", name);
        else if (!zero && !inf && !(x > 0))
            code = hk_cli_usage(tool, "%s: %g: %s must be positive (or %s)", name, x,
                                period ? "periods" : "frequencies",
                                period ? "0, -1, inf for the limits" : "0, inf for the limits");
        else if (zero)
            a->want_zero = 1;
        else if (inf)
            a->want_inf = 1;
        else
            a->omega[kept++] = period ? 2 * M_PI / x : x;
    }
    a->nomega = kept;
    if (!code && period)
        qsort(a->omega, a->nomega, sizeof *a->omega, compare_doubles);
    return code;
}

static int parse_option(const hk_tool *tool, int argc, char **argv, int *i, void *ctx)
{
    args *a = ctx;
    const char *s = argv[*i];
    if (strcmp(s, "-q") == 0 || strcmp(s, "--quiet") == 0)
        return a->quiet = 1, 0;
    if (strcmp(s, "--no-limits") == 0)
        return a->no_limits = 1, 0;
    if (strcmp(s, "--no-lid") == 0)
        return a->no_lid = 1, 0;
    if (hk_cli_is_option(s, "--lid")) {
        const char *v = hk_cli_option_value(argc, argv, i, "--lid");
        if (!v || (strcmp(v, "always") != 0 && strcmp(v, "auto") != 0 && strcmp(v, "fine") != 0))
            return hk_cli_usage(tool, "--lid takes auto, always or fine");
        a->lid_mode = strcmp(v, "always") == 0 ? BEM_LID_ALWAYS
                      : strcmp(v, "fine") == 0 ? BEM_LID_FINE
                                               : BEM_LID_AUTO;
        return 0;
    }
    if (strcmp(s, "--no-drift") == 0)
        return a->no_drift = 1, 0;
    if (strcmp(s, "--source") == 0)
        return a->source = 1, 0;
    if (strcmp(s, "-o") == 0 || hk_cli_is_option(s, "--output")) {
        a->out = strcmp(s, "-o") == 0 ? (*i + 1 < argc ? argv[++*i] : NULL)
                                      : hk_cli_option_value(argc, argv, i, "--output");
        return a->out ? 0 : hk_cli_usage(tool, "-o needs a file name");
    }
    if (hk_cli_is_option(s, "--depth")) {
        const char *v = hk_cli_option_value(argc, argv, i, "--depth");
        if (v && strcmp(v, "inf") == 0)
            return a->depth = INFINITY, 0;
        if (!v || hk_parse_double(v, &a->depth, 0) || !(a->depth > 0))
            return hk_cli_usage(tool, "--depth: expected a positive depth in m or 'inf'");
        return 0;
    }
    if (hk_cli_is_option(s, "--omega") || hk_cli_is_option(s, "--period")) {
        const char *name = hk_cli_is_option(s, "--omega") ? "--omega" : "--period";
        if (a->freq_option && strcmp(a->freq_option, name) != 0)
            return hk_cli_usage(tool, "--omega and --period exclude each other");
        a->freq_option = name;
        return parse_frequencies(tool, name, hk_cli_option_value(argc, argv, i, name), a);
    }
    if (hk_cli_is_option(s, "--heading")) {
        int code = parse_list(tool, "--heading",
                              hk_cli_option_value(argc, argv, i, "--heading"), &a->heading,
                              &a->nheading, 0, 1);
        /* far beyond a turn the wave direction is lost to round-off in
         * the conversion to radians: silently some other heading */
        for (size_t k = 0; !code && k < a->nheading; k++)
            if (fabs(a->heading[k]) > MAX_HEADING)
                code = hk_cli_usage(tool, "--heading: %g: headings must lie within -%d .. %d "
                                    "deg", a->heading[k], MAX_HEADING, MAX_HEADING);
        return code ? code : check_directions(tool, a->heading, a->nheading);
    }
    if (hk_cli_is_option(s, "--threads")) {
        const char *v = hk_cli_option_value(argc, argv, i, "--threads");
        double t;
        if (!v || hk_parse_double(v, &t, 0) || t != floor(t) || t < 1 || t > 1024)
            return hk_cli_usage(tool, "--threads: expected an integer 1 .. 1024");
        a->threads = (int)t;
        return 0;
    }
    return hk_cli_usage(tool, "unknown option '%s'", s);
}

static int positional(const hk_tool *tool, const char *s, void *ctx)
{
    return hk_cli_take_input(tool, &((args *)ctx)->in, s);
}

static void progress(void *ctx, size_t k, size_t n, double omega)
{
    const hk_tool *tool = ctx;
    if (omega == 0)
        hk_progress(tool, "%zu/%zu: zero frequency\r", k + 1, n);
    else if (isinf(omega))
        hk_progress(tool, "%zu/%zu: infinite frequency\r", k + 1, n);
    else
        hk_progress(tool, "%zu/%zu: omega %.4g rad/s\r", k + 1, n, omega);
}

/* The largest panel radius (centroid of the vertices to a vertex), m. */
static double max_panel_radius(const hk_mesh *m)
{
    double rmax = 0;
    for (size_t k = 0; k < m->np; k++) {
        const int64_t *ix = m->p + 4 * k;
        int nv = ix[3] < 0 ? 3 : 4;
        double c[3] = {0, 0, 0};
        for (int a = 0; a < nv; a++)
            for (int d = 0; d < 3; d++)
                c[d] += m->v[3 * ix[a] + d] / nv;
        for (int a = 0; a < nv; a++) {
            double r2 = 0;
            for (int d = 0; d < 3; d++)
                r2 += (m->v[3 * ix[a] + d] - c[d]) * (m->v[3 * ix[a] + d] - c[d]);
            rmax = fmax(rmax, sqrt(r2));
        }
    }
    return rmax;
}

/* The mesh must be the wetted surface, above the sea bed: the first vertex
 * of a panel above z = 0 (beyond round-off) or below z = -depth is an
 * error naming it. */
static int check_wetted(const hk_mesh *m, double depth, const char *label, hk_error *err)
{
    double size = 0;
    for (size_t k = 0; k < 3 * m->nv; k++)
        size = fmax(size, fabs(m->v[k]));
    double tol = 1e-9 * fmax(size, 1.0);
    for (size_t k = 0; k < m->np; k++)
        for (int c = 0; c < 4; c++) {
            int64_t iv = m->p[4 * k + c];
            double z = iv < 0 ? 0 : m->v[3 * iv + 2];
            if (z > tol)
                return hk_fail(err, HK_EINVAL, "%s: panel %zu, vertex %lld: above the free "
                               "surface (z = %g m); bem needs the wetted surface: cut the mesh "
                               "at z = 0 with mesh2db --clip", label, k + 1,
                               (long long)iv + 1, z);
            if (z < -depth - tol)
                return hk_fail(err, HK_EINVAL, "%s: panel %zu, vertex %lld: z = %g m is below "
                               "the sea bed (--depth %g m): the depth is less than the "
                               "draught", label, k + 1, (long long)iv + 1, z, depth);
        }
    return HK_OK;
}

/* hk_mesh_check on the mesh read (as mesh2db runs it): holes, non-manifold
 * edges and crossing panels are errors; panels of zero area or repeated
 * are removed and panels facing into the body turned round, with a
 * warning, since the records were not as mesh2db writes them. */
static int check_closed(const hk_tool *tool, hk_mesh *m, const char *label, hk_error *err)
{
    hk_mesh_report rep;
    int rc = hk_mesh_check(m, &rep, err);
    if (rc) {
        hk_mesh_report_free(&rep);
        return hk_fail_prefix(err, rc, "%s: the mesh is not a closed surface (repair it and "
                              "run it through mesh2db)", label);
    }
    const size_t counts[3] = {rep.n_degenerate, rep.n_duplicate, rep.n_reversed};
    static const char *const what[3] = {"panels of zero area removed",
                                        "panels repeating another removed",
                                        "panels reversed to face the fluid (inside out)"};
    for (int k = 0; k < 3; k++)
        if (counts[k])
            fprintf(stderr, "%s: warning: %s: %zu %s; the mesh records are not as mesh2db "
                    "writes them\n", tool->name, label, counts[k], what[k]);
    hk_mesh_report_free(&rep);
    return HK_OK;
}

/* Ill-conditioned systems (bem/rcond) are told on stderr, not written
 * silently: below this the results have lost about 6 of their digits. */
enum { RCOND_DIGITS = 6 };

static void warn_conditioning(const hk_tool *tool, const bem_results *res, int lid)
{
    double limit = pow(10.0, -RCOND_DIGITS);
    for (size_t w = 0; res->rcond && w < res->nw; w++)
        if (!(res->rcond[w] >= limit))
            fprintf(stderr, "%s: warning: omega = %g rad/s: the system is ill-conditioned "
                    "(rcond %.2g, bem/rcond)%s\n", tool->name, res->omega[w], res->rcond[w],
                    lid == BEM_LID_OFF                                 ? " (an irregular frequency? drop --no-lid)"
                    : lid == BEM_LID_AUTO && res->omega[w] < res->lid_from ? " (try --lid always)"
                                                                       : "");
    if ((res->has_limits & BEM_LIMIT_ZERO) && !(res->rcond_zero >= limit))
        fprintf(stderr, "%s: warning: zero frequency: the system is ill-conditioned (rcond "
                "%.2g)\n", tool->name, res->rcond_zero);
    if ((res->has_limits & BEM_LIMIT_INF) && !(res->rcond_inf >= limit))
        fprintf(stderr, "%s: warning: infinite frequency: the system is ill-conditioned "
                "(rcond %.2g)\n", tool->name, res->rcond_inf);
}

/* A scalar f64 record or a default. */
static int scalar_or(const hdb_set *set, const char *name, double dflt, double *out,
                     hk_error *err)
{
    if (!hdb_set_find(set, name)) {
        *out = dflt;
        return HK_OK;
    }
    return hdb_set_get_scalar(set, name, out, err);
}

/* A [6][6] f64 record, or NULL when absent. */
static int matrix66(const hdb_set *set, const char *name, const double **out, hk_error *err)
{
    *out = NULL;
    if (!hdb_set_find(set, name))
        return HK_OK;
    const hdb_record *r;
    int rc = hdb_set_get(set, name, HDB_F64, 2, &r, err);
    if (rc)
        return rc;
    if (r->dims[0] != 6 || r->dims[1] != 6)
        return hk_fail(err, HK_EINVAL, "%s: shape [%llu][%llu], expected [6][6] (one body)",
                       name, (unsigned long long)r->dims[0], (unsigned long long)r->dims[1]);
    for (int k = 0; k < 36; k++)
        if (!isfinite(((const double *)r->data)[k]))
            return hk_fail(err, HK_EINVAL, "%s: entry %d is not finite", name, k + 1);
    *out = r->data;
    return HK_OK;
}

static int reference_point(const hdb_set *set, double ref[3], hk_error *err)
{
    ref[0] = ref[1] = ref[2] = 0;
    if (!hdb_set_find(set, "body/reference"))
        return HK_OK;
    const hdb_record *r;
    int rc = hdb_set_get(set, "body/reference", HDB_F64, 2, &r, err);
    if (rc)
        return rc;
    if (r->dims[0] != 1 || r->dims[1] != 3)
        return hk_fail(err, HK_EINVAL, "body/reference: shape [%llu][%llu], expected [1][3] "
                       "(one body)", (unsigned long long)r->dims[0],
                       (unsigned long long)r->dims[1]);
    memcpy(ref, r->data, 3 * sizeof *ref);
    return HK_OK;
}

/* env/depth of the input (an earlier run, wamit2db) is replaced by the
 * depth of this run: told on stderr where they differ, since a depth left
 * out of the command line silently makes deep water. */
static int warn_depth(const hk_tool *tool, const hdb_set *set, double depth, const char *label,
                      hk_error *err)
{
    double old;
    if (!hdb_set_find(set, "env/depth"))
        return HK_OK;
    int rc = hdb_set_get_scalar(set, "env/depth", &old, err);
    if (rc)
        return hk_fail_prefix(err, rc, "%s", label);
    if (old != depth && isinf(depth))
        fprintf(stderr, "%s: warning: %s: env/depth %g m replaced by deep water (--depth inf, "
                "the default)\n", tool->name, label, old);
    else if (old != depth)
        fprintf(stderr, "%s: warning: %s: env/depth %g m replaced by --depth %g m\n",
                tool->name, label, old, depth);
    return HK_OK;
}

/* The largest relative difference of an identity check, the mode and
 * frequency where it is, and the largest at frequencies whose waves are
 * too short for the mesh (above omega_limit), kept apart so that they do
 * not hide the others. */
typedef struct check_max {
    double value, omega, above;
    int mode;
} check_max;

static void check_note(check_max *c, double diff, double omega, int mode, double limit)
{
    if (omega > limit) {
        c->above = fmax(c->above, diff);
    } else if (diff > c->value || diff != diff) {
        c->value = diff;
        c->omega = omega;
        c->mode = mode;
    }
}

static void check_print(const char *what, const check_max *c, double limit, int any_above)
{
    static const char *const mode_name[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    fprintf(stderr, "bem: %s: largest relative difference %.2g %%", what, 100 * c->value);
    if (c->value > 0)
        fprintf(stderr, " (%s, %.3g rad/s)", mode_name[c->mode], c->omega);
    if (any_above)
        fprintf(stderr, "; %.2g %% above %.3g rad/s", 100 * c->above, limit);
    fputc('\n', stderr);
}

typedef struct summary {
    size_t np, nsys, nw, nb, nlid, nlid_panels, nlid_used, nlid_fewest, nsolved;
    double lid_from, irregular_bound;
    int isx, isy, dropped, rao;
    int drift;          /* 0 none, 1 fixed body, 2 free body */
    double drift_diff;  /* largest |near - far| in surge and sway against the largest */
    double assembly, solve, omega_limit, depth;
    check_max haskind, energy;
    int any_above;      /* frequencies above omega_limit */
    double layer_a33, flux3, rho; /* finite depth: the heave limit's logarithm */
} summary;

/* "N to " when coarser lid grids were used at the lower frequencies */
static const char *lid_range(const summary *sum, char *buf, size_t size)
{
    buf[0] = 0;
    if (sum->nlid_fewest && sum->nlid_fewest < sum->nlid)
        snprintf(buf, size, "%zu to ", sum->nlid_fewest);
    return buf;
}

static int run(const hk_tool *tool, args *a, summary *sum, hk_error *err)
{
    FILE *fp = NULL;
    const char *label;
    hdb_set *set = NULL;
    hk_mesh *mesh = NULL;
    bem_results *res = NULL;
    double complex *rao = NULL;
    const double *mass = NULL, *stiff = NULL, *ext_stiff = NULL, *ext_damp = NULL;
    double restoring[36];
    static const double default_heading[5] = {0, 45, 90, 135, 180};
    double *omega_default = NULL;
    int rc = hk_cli_open_input(a->in, &fp, &label, err);
    if (rc)
        return rc;
    rc = hdb_read_set(fp, label, &set, err);
    hk_cli_close_input(fp);
    if (!rc && !hdb_set_find(set, "mesh/panels"))
        rc = hk_fail(err, HK_EINVAL, "%s: no mesh/panels record (make one with mesh2db)", label);
    if (!rc && (rc = hk_mesh_from_records(set, &mesh, err)))
        hk_fail_prefix(err, rc, "%s", label);
    if (!rc)
        rc = check_wetted(mesh, a->depth, label, err);
    if (!rc)
        rc = check_closed(tool, mesh, label, err);
    bem_options o;
    bem_options_init(&o);
    if (!rc)
        rc = warn_depth(tool, set, a->depth, label, err);
    if (!rc)
        rc = scalar_or(set, "env/rho", 1025.0, &o.rho, err);
    if (!rc)
        rc = scalar_or(set, "env/g", 9.80665, &o.g, err);
    if (!rc)
        rc = reference_point(set, o.reference, err);
    if (!rc)
        rc = matrix66(set, "body/mass_matrix", &mass, err);
    if (!rc)
        rc = matrix66(set, "hydro/stiffness", &stiff, err);
    if (!rc)
        rc = matrix66(set, "body/external_stiffness", &ext_stiff, err);
    if (!rc)
        rc = matrix66(set, "body/external_damping", &ext_damp, err);
    if (!rc && stiff) { /* the moorings' or a PTO's stiffness (WAMIT .frc) with the hydrostatic */
        for (int q = 0; q < 36; q++)
            restoring[q] = stiff[q] + (ext_stiff ? ext_stiff[q] : 0);
        stiff = restoring;
    }
    if (!rc) {
        /* waves at least 8 panel radii long (2 pi g / omega^2 >= 8 r) */
        sum->omega_limit = sqrt(2 * M_PI * o.g / (8 * max_panel_radius(mesh)));
        if (!a->freq_option) {
            omega_default = malloc(20 * sizeof *omega_default);
            if (!omega_default)
                rc = hk_fail(err, HK_ENOMEM, "out of memory");
            for (int k = 0; !rc && k < 20; k++)
                omega_default[k] = sum->omega_limit * (k + 1) / 20.0;
        }
    }
    if (!rc) {
        o.depth = a->depth;
        o.omega = a->freq_option ? a->omega : omega_default;
        o.nomega = a->freq_option ? a->nomega : 20;
        o.heading = a->heading ? a->heading : default_heading;
        o.nheading = a->heading ? a->nheading : 5;
        /* a list naming 0 or inf: those limits only */
        o.limits = a->no_limits ? 0
                   : a->want_zero || a->want_inf
                       ? (a->want_zero ? BEM_LIMIT_ZERO : 0) | (a->want_inf ? BEM_LIMIT_INF : 0)
                       : BEM_LIMITS;
        o.threads = a->threads;
        o.formulation = a->source ? BEM_SOURCE : BEM_DIRECT;
        o.lid = a->no_lid || a->source ? BEM_LID_OFF : a->lid_mode ? a->lid_mode : BEM_LID_AUTO;
        o.drift = !a->no_drift;
        o.progress = hk_progress_enabled() ? progress : NULL;
        o.progress_ctx = (void *)tool;
        if (isfinite(o.depth) && (o.limits & BEM_LIMIT_ZERO)) {
            double layer[36], flux[6];
            rc = bem_solve_layer(mesh, &o, &res, layer, flux, err);
            sum->layer_a33 = layer[14];
            sum->flux3 = flux[2];
            sum->rho = o.rho;
        } else {
            rc = bem_solve(mesh, &o, &res, err);
        }
        hk_progress_done(tool);
        if (!rc)
            warn_conditioning(tool, res, o.lid);
    }
    if (!rc && mass && stiff && res->nw && res->nb) {
        rao = malloc(res->nb * res->nw * 6 * sizeof *rao);
        rc = rao ? bem_rao(res, mass, stiff, ext_damp, rao, &sum->dropped, err)
                 : hk_fail(err, HK_ENOMEM, "out of memory for the RAOs");
        sum->rao = 1;
    }
    if (!rc && o.drift && res->nw && res->nb) { /* the free body with RAOs, else fixed */
        bem_motion mo = {.rao = rao, .mass = mass, .ext_stiffness = ext_stiff,
                         .ext_damping = ext_damp};
        rc = bem_drift(mesh, &o, res, rao ? &mo : NULL, err);
        sum->drift = rao ? 2 : 1;
        double big = 0;
        for (size_t q = 0; !rc && q < 6 * res->nb * res->nw; q++)
            if (q % 6 < 2)
                big = fmax(big, fabs(res->drift_momentum[q]));
        for (size_t q = 0; !rc && q < 6 * res->nb * res->nw; q++)
            if (q % 6 < 2)
                sum->drift_diff = fmax(sum->drift_diff, fabs(res->drift_pressure[q] -
                                                             res->drift_momentum[q]) / big);
    }
    if (!rc) {
        /* what bem replaces, so that no stale record of an earlier run (bem
         * or wamit2db) stays, also where this run writes none of them (only
         * a limit: no hydro/omega) */
        static const char *const stale[] = {"hydro/omega", "hydro/heading",
                                            "hydro/added_mass", "hydro/damping",
                                            "hydro/excitation", "hydro/excitation_haskind",
                                            "hydro/rao", "hydro/excitation_fk",
                                            "hydro/excitation_scattering", "hydro/drift",
                                            "hydro/drift_pressure", "hydro/drift_momentum",
                                            "hydro/drift_control_surface",
                                            "hydro/added_mass_zero", "hydro/added_mass_inf",
                                            "bem/rcond"};
        for (size_t k = 0; k < sizeof stale / sizeof stale[0]; k++)
            hdb_set_remove(set, stale[k]);
        rc = bem_put_records(set, res, &o, rao, err);
    }
    if (!rc) {
        sum->np = res->npanels;
        sum->nlid = res->nlid;
        sum->nlid_panels = res->nlid_panels;
        sum->nlid_used = res->nlid_used;
        sum->nlid_fewest = res->nlid_fewest;
        sum->nsolved = res->nw + (size_t)((res->has_limits & BEM_LIMIT_ZERO) != 0) +
                       (size_t)((res->has_limits & BEM_LIMIT_INF) != 0);
        sum->lid_from = res->lid_from;
        sum->irregular_bound = res->irregular_bound;
        sum->nsys = res->nsystems;
        sum->nw = res->nw;
        sum->nb = res->nb;
        sum->isx = mesh->isx;
        sum->isy = mesh->isy;
        sum->assembly = res->assembly_seconds;
        sum->solve = res->solve_seconds;
        /* modes whose force is not negligible against the largest force
         * (moments in units of the body size) */
        for (size_t q = 0; q < res->nb * res->nw; q++) {
            const double complex *x = res->excitation + 6 * q, *h = res->haskind + 6 * q;
            double big = 0, om = res->omega[q % res->nw];
            for (int m = 0; m < 6; m++)
                big = fmax(big, cabs(x[m]) / (m < 3 ? 1.0 : res->size));
            for (int m = 0; m < 6; m++)
                if (cabs(x[m]) / (m < 3 ? 1.0 : res->size) > 1e-3 * big)
                    check_note(&sum->haskind, cabs(x[m] - h[m]) / cabs(x[m]), om, m,
                               sum->omega_limit);
        }
        for (size_t w = 0; w < res->nw; w++)
            sum->any_above |= res->omega[w] > sum->omega_limit;
        /* damping against the energy radiated to infinity, for the modes
         * whose damping is not negligible */
        for (size_t w = 0; w < res->nw; w++) {
            const double *b = res->damping + 36 * w, *f = res->damping_far + 6 * w;
            double big = fmax(fmax(b[0], b[7]), b[14]);
            for (int m = 0; m < 6; m++) {
                double wt = m < 3 ? 1.0 : res->size * res->size;
                if (b[7 * m] > 1e-3 * big * wt)
                    check_note(&sum->energy, fabs(f[m] - b[7 * m]) / b[7 * m], res->omega[w], m,
                               sum->omega_limit);
            }
        }
        sum->depth = o.depth;
        rc = hk_cli_write_set(tool, set, a->out, err);
    }
    free(rao);
    free(omega_default);
    bem_results_free(res);
    hk_mesh_free(mesh);
    hdb_set_free(set);
    return rc;
}

int main(int argc, char **argv)
{
    hk_tool tool;
    hk_cli_init(&tool, "bem", argc, argv);
    args a;
    memset(&a, 0, sizeof a);
    a.depth = INFINITY;
    int code = hk_cli_scan_args(&tool, argc, argv, usage_text, parse_option, positional, &a);
    if (code < 0 && a.no_limits && (a.want_zero || a.want_inf))
        code = hk_cli_usage(&tool, "--no-limits with 0 or inf in %s", a.freq_option);
    if (code < 0 && a.freq_option && a.nomega == 0 && !a.want_zero && !a.want_inf)
        code = hk_cli_usage(&tool, "%s: no frequencies", a.freq_option);
    if (code >= 0) {
        free(a.omega);
        free(a.heading);
        return code;
    }
    hk_error err;
    summary sum;
    memset(&sum, 0, sizeof sum);
    int rc = run(&tool, &a, &sum, &err);
    if (rc == HK_OK && !a.quiet) {
        char depth[64];
        if (isfinite(sum.depth))
            snprintf(depth, sizeof depth, "depth %g m", sum.depth);
        else
            snprintf(depth, sizeof depth, "deep water");
        fprintf(stderr, "bem: %zu panels (ISX %d, ISY %d: %zu system%s of %zu), %zu "
                "frequenc%s, %zu heading%s, %s\n", sum.np, sum.isx, sum.isy, sum.nsys,
                sum.nsys == 1 ? "" : "s", sum.np, sum.nw, sum.nw == 1 ? "y" : "ies", sum.nb,
                sum.nb == 1 ? "" : "s", depth);
        fprintf(stderr, "bem: assembly %.3g s, solve %.3g s in all\n", sum.assembly, sum.solve);
        check_print("exciting forces, Haskind against pressure", &sum.haskind, sum.omega_limit,
                    sum.any_above);
        check_print("damping against the radiated energy flux", &sum.energy, sum.omega_limit,
                    sum.any_above);
        if (sum.nlid_panels)
            fprintf(stderr, "bem: %zu panels in z = 0 are the interior waterplane, not hull%s\n",
                    sum.nlid_panels, sum.nlid ? ": their centroids are the lid points" : "");
        char range[32];
        if (sum.nlid && sum.lid_from > 0)
            fprintf(stderr, "bem: irregular frequencies removed from %.4g rad/s up (none can lie "
                    "below %.4g rad/s, the body's bound): %s%zu interior waterplane points (least "
                    "squares) at %zu of %zu solves\n", sum.lid_from, sum.irregular_bound,
                    lid_range(&sum, range, sizeof range), sum.nlid, sum.nlid_used, sum.nsolved);
        else if (sum.nlid)
            fprintf(stderr, "bem: irregular frequencies removed: %s%zu interior waterplane points "
                    "(least squares)\n", lid_range(&sum, range, sizeof range), sum.nlid);
        else
            fprintf(stderr, "bem: irregular frequencies not removed (%s)\n",
                    a.no_lid ? "--no-lid" : a.source ? "--source" : "no waterline");
        if (a.freq_option && a.nomega && a.omega[a.nomega - 1] > sum.omega_limit)
            fprintf(stderr, "bem: note: omega above %.3g rad/s makes waves shorter than 8 "
                    "panel radii; results there are unreliable\n", sum.omega_limit);
        if (sum.flux3 != 0) /* share/doc/bem.md, "Limits in finite depth" */
            fprintf(stderr, "bem: finite depth: heave added mass at omega -> 0 is infinite, "
                    "A33 ~ %.4g - %.4g ln(2kh) kg (hydro/added_mass_zero holds inf)\n",
                    sum.layer_a33, sum.rho * sum.flux3 * sum.flux3 / (2 * M_PI * sum.depth));
        if (sum.rao && sum.dropped)
            fprintf(stderr, "bem: hydro/rao: %d mode%s with no inertia, damping or restoring "
                    "left at 0\n", sum.dropped, sum.dropped == 1 ? "" : "s");
        if (!sum.rao)
            fprintf(stderr, "bem: hydro/rao not written: needs body/mass_matrix and "
                    "hydro/stiffness\n");
        if (sum.drift) /* share/doc/bem.md, "Mean drift" */
            fprintf(stderr, "bem: mean drift of the %s: near field against far field in surge "
                    "and sway: largest difference %.2g %% of the largest\n",
                    sum.drift == 2 ? "free body (hydro/rao)" : "fixed body (no RAOs)",
                    100 * sum.drift_diff);
    }
    code = hk_cli_finish(&tool, rc, &err);
    free(a.omega);
    free(a.heading);
    return code;
}
