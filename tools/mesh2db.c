/* mesh2db -- a panel mesh (.gdf, .pnl) into an HDB stream with its
 * hydrostatics and mass properties.  See mesh2db(1) and share/doc/mesh.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "hdb.h"
#include "mesh.h"

static const char usage_text[] =
    "Usage: mesh2db [options] MESH > OUT.hdb\n"
    "Read a panel mesh (WAMIT .gdf or HAMS .pnl) and write it with its hydrostatics,\n"
    "restoring matrix and mass matrix as HDB records (share/doc/mesh.md).\n"
    "The waterline is z = 0; moments are about the origin (body/reference).\n"
    "\n"
    "Options:\n"
    "  -o, --output FILE      write to FILE (atomically) instead of stdout\n"
    "      --rho RHO          water density in kg/m^3 (default 1025)\n"
    "      --g G              gravity in m/s^2 (default: the .gdf's GRAV, else 9.80665)\n"
    "      --kg KG            centre of gravity KG m above the keel, above the CoB\n"
    "      --cog X,Y,Z        centre of gravity (default: above the CoB at z = 0)\n"
    "      --gyradius RX,RY,RZ  radii of gyration about the CoG in m (default 0 0 0)\n"
    "      --scale S          multiply the coordinates by S (after the file's ULEN)\n"
    "      --translate X,Y,Z  then add (X, Y, Z) to the coordinates\n"
    "      --draught T        then move the mesh vertically to put its keel at z = -T\n"
    "  -q, --quiet            no hydrostatics summary on stderr\n"
    "      --help             this help\n"
    "      --version          the version\n"
    "\n"
    "Exit status: 0 success, 1 failure, 2 usage error.\n";

typedef struct args {
    const char *out, *mesh;
    int quiet, have_kg, have_cog, have_gyr, have_draught, have_g;
    double rho, g, kg, cog[3], gyr[3], scale, shift[3], draught;
} args;

/* sign: 1 positive, 0 any finite value. */
static int number_option(const hk_tool *tool, const char *name, const char *v, double *out,
                         int positive)
{
    if (!v)
        return hk_cli_usage(tool, "%s needs a value", name);
    if (hk_parse_double(v, out, 0) != 0 || (positive && !(*out > 0)))
        return hk_cli_usage(tool, "%s: '%s' is not a %snumber", name, v,
                            positive ? "positive " : "");
    return 0;
}

static int triple_option(const hk_tool *tool, const char *name, const char *v, double out[3],
                         int nonnegative)
{
    if (!v)
        return hk_cli_usage(tool, "%s needs a value X,Y,Z", name);
    char buf[256];
    if (strlen(v) >= sizeof buf)
        return hk_cli_usage(tool, "%s: value too long", name);
    strcpy(buf, v);
    char *s = buf;
    for (int k = 0; k < 3; k++) {
        char *comma = strchr(s, ',');
        if ((k < 2) != (comma != NULL))
            return hk_cli_usage(tool, "%s: '%s' is not three numbers X,Y,Z", name, v);
        if (comma)
            *comma = 0;
        if (hk_parse_double(s, &out[k], 0) != 0 || (nonnegative && out[k] < 0))
            return hk_cli_usage(tool, "%s: '%s' is not three %snumbers X,Y,Z", name, v,
                                nonnegative ? "non-negative " : "");
        s = comma ? comma + 1 : s;
    }
    return 0;
}

static int parse_option(const hk_tool *tool, int argc, char **argv, int *i, void *ctx)
{
    args *a = ctx;
    const char *s = argv[*i];
    if (strcmp(s, "-q") == 0 || strcmp(s, "--quiet") == 0) {
        a->quiet = 1;
        return 0;
    }
    if (strcmp(s, "-o") == 0 || hk_cli_is_option(s, "--output")) {
        a->out = strcmp(s, "-o") == 0 ? (*i + 1 < argc ? argv[++*i] : NULL)
                                      : hk_cli_option_value(argc, argv, i, "--output");
        return a->out ? 0 : hk_cli_usage(tool, "%s needs a file name", s);
    }
    if (hk_cli_is_option(s, "--rho"))
        return number_option(tool, "--rho", hk_cli_option_value(argc, argv, i, "--rho"),
                             &a->rho, 1);
    if (hk_cli_is_option(s, "--g"))
        return a->have_g = 1,
               number_option(tool, "--g", hk_cli_option_value(argc, argv, i, "--g"), &a->g, 1);
    if (hk_cli_is_option(s, "--kg"))
        return a->have_kg = 1,
               number_option(tool, "--kg", hk_cli_option_value(argc, argv, i, "--kg"), &a->kg, 0);
    if (hk_cli_is_option(s, "--cog"))
        return a->have_cog = 1,
               triple_option(tool, "--cog", hk_cli_option_value(argc, argv, i, "--cog"),
                             a->cog, 0);
    if (hk_cli_is_option(s, "--gyradius"))
        return a->have_gyr = 1, triple_option(tool, "--gyradius",
                                              hk_cli_option_value(argc, argv, i, "--gyradius"),
                                              a->gyr, 1);
    if (hk_cli_is_option(s, "--scale"))
        return number_option(tool, "--scale", hk_cli_option_value(argc, argv, i, "--scale"),
                             &a->scale, 1);
    if (hk_cli_is_option(s, "--translate"))
        return triple_option(tool, "--translate",
                             hk_cli_option_value(argc, argv, i, "--translate"), a->shift, 0);
    if (hk_cli_is_option(s, "--draught"))
        return a->have_draught = 1, number_option(tool, "--draught",
                                                  hk_cli_option_value(argc, argv, i, "--draught"),
                                                  &a->draught, 1);
    return hk_cli_usage(tool, "unknown option '%s'", s);
}

static int positional(const hk_tool *tool, const char *s, void *ctx)
{
    args *a = ctx;
    if (a->mesh)
        return hk_cli_usage(tool, "one mesh file only ('%s' and '%s')", a->mesh, s);
    a->mesh = s;
    return 0;
}

/* Returns -1 to go on, or an exit code. */
static int parse_args(const hk_tool *tool, int argc, char **argv, args *a)
{
    memset(a, 0, sizeof *a);
    a->rho = 1025;
    a->g = 9.80665;
    a->scale = 1;
    int rc = hk_cli_scan_args(tool, argc, argv, usage_text, parse_option, positional, a);
    if (rc != -1)
        return rc;
    if (!a->mesh)
        return hk_cli_usage(tool, "no mesh file given");
    if (a->have_kg && a->have_cog)
        return hk_cli_usage(tool, "--kg and --cog exclude each other");
    return -1;
}

static void place(hk_mesh *mesh, const args *a)
{
    hk_mesh_transform(mesh, a->scale, a->shift);
    if (a->have_draught) {
        double dz = -a->draught - hk_mesh_zmin(mesh);
        hk_mesh_transform(mesh, 1, (const double[3]){0, 0, dz});
    }
}

/* Hydrostatics of the whole body with the CoG the options ask for. */
static int compute(const hk_mesh *mesh, const args *a, double g, hk_hydro_input *in,
                   hk_hydrostatics *h, hk_error *err)
{
    hk_mesh *whole = NULL;
    int rc = hk_mesh_expand(mesh, &whole, err);
    if (rc)
        return rc;
    in->rho = a->rho;
    in->g = g;
    memcpy(in->cog, a->cog, sizeof in->cog);
    rc = hk_mesh_hydrostatics(whole, in, h, err);
    if (!rc && !a->have_cog) {
        in->cog[0] = h->cob[0];
        in->cog[1] = h->cob[1];
        in->cog[2] = a->have_kg ? hk_mesh_zmin(whole) + a->kg : 0;
        rc = hk_mesh_hydrostatics(whole, in, h, err);
    }
    hk_mesh_free(whole);
    return rc;
}

static int put_array(hdb_set *set, const char *name, int ndims, const uint64_t *dims,
                     const double *x, const char *units, const char *desc, hk_error *err)
{
    hdb_record *rec;
    int rc = hdb_record_new(&rec, name, HDB_F64, ndims, dims, err);
    if (rc)
        return rc;
    memcpy(rec->data, x, rec->nbytes);
    if ((rc = hdb_record_describe(rec, units, desc, err))) {
        hdb_record_free(rec);
        return rc;
    }
    return hdb_set_put(set, rec, err);
}

static int put_scalar(hdb_set *set, const char *name, double v, const char *units,
                      const char *desc, hk_error *err)
{
    hdb_record *rec;
    int rc = hdb_record_scalar(&rec, name, v, units, desc, err);
    return rc ? rc : hdb_set_put(set, rec, err);
}

static int volume_attrs(hdb_set *set, const hk_hydrostatics *h, hk_error *err)
{
    hdb_record *rec = hdb_set_find(set, "body/volume");
    static const char *const keys[4] = {"volx", "voly", "volz", "spread"};
    double v[4] = {h->vol3[0], h->vol3[1], h->vol3[2], h->spread};
    for (int k = 0; k < 4; k++) {
        char buf[64];
        snprintf(buf, sizeof buf, "%.17g", v[k]);
        int rc = hdb_record_set_attr(rec, keys[k], buf, err);
        if (rc)
            return rc;
    }
    return HK_OK;
}

static int body_records(hdb_set *set, const args *a, const hk_hydro_input *in,
                        const hk_hydrostatics *h, hk_error *err)
{
    const uint64_t d1[1] = {1}, d13[2] = {1, 3}, d66[2] = {6, 6}, d9[1] = {9};
    const double zero[3] = {0, 0, 0};
    double mm[36];
    hk_mass_matrix(h->mass, in->cog, a->gyr, mm);
    const double hs[9] = {h->awp, h->cof[0], h->cof[1], h->it, h->il,
                          h->bmt, h->bml, h->gmt, h->gml};
    int rc;
    if ((rc = put_scalar(set, "env/rho", in->rho, "kg/m^3", "water density", err)) ||
        (rc = put_scalar(set, "env/g", in->g, "m/s^2", "acceleration of gravity", err)) ||
        (rc = put_array(set, "body/volume", 1, d1, &h->volume, "m^3",
                        "displaced volume: mean of the x, y, z estimates", err)) ||
        (rc = volume_attrs(set, h, err)) ||
        (rc = put_array(set, "body/cob", 2, d13, h->cob, "m", "centre of buoyancy", err)) ||
        (rc = put_array(set, "body/cog", 2, d13, in->cog, "m", "centre of gravity", err)) ||
        (rc = put_array(set, "body/reference", 2, d13, zero, "m",
                        "reference point of moments and rotations", err)) ||
        (a->have_gyr && (rc = put_array(set, "body/gyradius", 2, d13, a->gyr, "m",
                                        "radii of gyration about the CoG", err))) ||
        (rc = put_array(set, "body/mass_matrix", 2, d66, mm, "kg, kg m, kg m^2",
                        "rigid-body mass matrix about the reference point", err)) ||
        (rc = hdb_record_set_attr(hdb_set_find(set, "body/mass_matrix"), "method",
                                  a->have_gyr ? "displacement, cog, gyradius"
                                              : "displacement, cog, gyradius 0 (not given)",
                                  err)) ||
        (rc = put_array(set, "hydro/stiffness", 2, d66, h->c, "N/m, N, N m",
                        "hydrostatic and gravitational restoring matrix about the reference "
                        "point (WAMIT's definitions, mass rho V)", err)) ||
        (rc = put_array(set, "mesh/hydrostatics", 1, d9, hs, "m^2, m, m, m^4, m^4, m, m, m, m",
                        "waterplane area, centre of flotation x y, waterplane second "
                        "moments about the CoF (transverse, longitudinal), BM_T, BM_L, "
                        "GM_T, GM_L", err)))
        return rc;
    return hdb_record_set_attr(hdb_set_find(set, "mesh/hydrostatics"), "columns",
                               "awp xf yf it il bmt bml gmt gml", err);
}

static void print_summary(const hk_tool *tool, const hk_mesh *mesh, const hk_hydrostatics *h,
                          const hk_hydro_input *in)
{
    const char *t = tool->name;
    const double rg = in->rho * in->g;
    fprintf(stderr, "%s: %zu vertices, %zu panels (ISX %d, ISY %d)", t, mesh->nv, mesh->np,
            mesh->isx, mesh->isy);
    fprintf(stderr, "; whole body: %zu wetted (%zu cut at z = 0), %zu in z = 0 left out, "
            "%zu above water\n", h->n_wet, h->n_clipped, h->n_lid, h->n_dry);
    if (h->flipped)
        fprintf(stderr, "%s: the panels faced into the body: turned round\n", t);
    fprintf(stderr, "%s: volume %.6g m^3 (x %.6g, y %.6g, z %.6g; spread %.2e)\n", t,
            h->volume, h->vol3[0], h->vol3[1], h->vol3[2], h->spread);
    fprintf(stderr, "%s: displacement %.6g kg; CoB %.6g %.6g %.6g m; CoG %.6g %.6g %.6g m\n", t,
            h->mass, h->cob[0], h->cob[1], h->cob[2], in->cog[0], in->cog[1], in->cog[2]);
    fprintf(stderr, "%s: waterplane %.6g m^2, CoF %.6g %.6g m, I_T %.6g m^4, I_L %.6g m^4\n",
            t, h->awp, h->cof[0], h->cof[1], h->it, h->il);
    fprintf(stderr, "%s: BM_T %.6g m, BM_L %.6g m, GM_T %.6g m, GM_L %.6g m\n", t, h->bmt,
            h->bml, h->gmt, h->gml);
    fprintf(stderr, "%s: C/(rho g): C33 %.6g C34 %.6g C35 %.6g C44 %.6g C45 %.6g C46 %.6g "
            "C55 %.6g C56 %.6g\n", t, h->c[14] / rg, h->c[15] / rg, h->c[16] / rg,
            h->c[21] / rg, h->c[22] / rg, h->c[23] / rg, h->c[28] / rg, h->c[29] / rg);
}

static int run(const hk_tool *tool, const args *a, hk_error *err)
{
    hk_mesh *mesh = NULL;
    hdb_set *set = NULL;
    hk_hydro_input in;
    hk_hydrostatics h;
    int rc = hk_mesh_read_file(a->mesh, &mesh, err);
    if (rc)
        return rc;
    place(mesh, a);
    double g = a->have_g ? a->g : (mesh->grav > 0 ? mesh->grav : a->g);
    rc = compute(mesh, a, g, &in, &h, err);
    if (!rc && h.flipped)
        hk_mesh_flip(mesh);
    if (!rc)
        rc = hdb_set_new(&set, err);
    if (!rc)
        rc = hk_mesh_put_records(set, mesh, a->mesh, err);
    if (!rc)
        rc = body_records(set, a, &in, &h, err);
    if (!rc)
        rc = hk_cli_write_set(tool, set, a->out, err);
    if ((rc == HK_OK || rc == HK_EPIPE) && !a->quiet)
        print_summary(tool, mesh, &h, &in);
    hdb_set_free(set);
    hk_mesh_free(mesh);
    return rc;
}

int main(int argc, char **argv)
{
    hk_tool tool;
    hk_cli_init(&tool, "mesh2db", argc, argv);
    args a;
    int code = parse_args(&tool, argc, argv, &a);
    if (code >= 0)
        return code;
    hk_error err;
    int rc = run(&tool, &a, &err);
    return hk_cli_finish(&tool, rc, &err);
}
