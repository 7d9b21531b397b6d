/* test_mesh.c -- lib/mesh against closed forms on meshes made here (box,
 * vertical cylinder, hemisphere at several resolutions), against WAMIT's own
 * hydrostatics of the WEC-Sim hemisphere and the MSS tanker, and on broken
 * files. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "mesh.h"

#define PI 3.14159265358979323846
#define RHO 1025.0
#define G 9.80665

/* ---- a small .gdf writer ------------------------------------------------------ */

typedef double (*surface_fn)(double u, double v, const double *par, double out[3]);

/* Writes panels of r(u, v) on [0,1]^2 in nu x nv quads; vertex order makes
 * r_u x r_v the panel normal. */
static void write_patch(FILE *fp, surface_fn f, const double *par, int nu, int nv)
{
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++) {
            const double uv[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
            for (int k = 0; k < 4; k++) {
                double x[3];
                f(uv[k][0] / nu, uv[k][1] / nv, par, x);
                fprintf(fp, "%.17g %.17g %.17g\n", x[0], x[1], x[2]);
            }
        }
}

/* Box L x B x T (par[0..2]): bottom and four sides, one patch each. */
static double box_face(double u, double v, const double *par, double x[3])
{
    const double l = par[0], b = par[1], t = par[2];
    switch ((int)par[3]) {
    case 0: x[0] = l * (v - 0.5); x[1] = b * (u - 0.5); x[2] = -t; break;       /* bottom */
    case 1: x[0] = l / 2; x[1] = b * (u - 0.5); x[2] = -t * (1 - v); break;     /* bow */
    case 2: x[0] = -l / 2; x[1] = b * (0.5 - u); x[2] = -t * (1 - v); break;    /* stern */
    case 3: x[0] = l * (0.5 - u); x[1] = b / 2; x[2] = -t * (1 - v); break;     /* port */
    default: x[0] = l * (u - 0.5); x[1] = -b / 2; x[2] = -t * (1 - v); break;   /* starboard */
    }
    return 0;
}

/* Vertical cylinder radius R, draught T: side (par[2] = 0) or bottom disc. */
static double cylinder_face(double u, double v, const double *par, double x[3])
{
    const double r = par[0], t = par[1], a = 2 * PI * u;
    if (par[2] == 0) {
        x[0] = r * cos(a); x[1] = r * sin(a); x[2] = -t * (1 - v);
    } else {
        x[0] = r * v * cos(a); x[1] = r * v * sin(a); x[2] = -t;
    }
    return 0;
}

/* Hemisphere radius R below z = 0: u azimuth, v from the waterline down. */
static double sphere_face(double u, double v, const double *par, double x[3])
{
    const double r = par[0], a = -2 * PI * u, p = 0.5 * PI * v;
    x[0] = r * cos(p) * cos(a); x[1] = r * cos(p) * sin(a); x[2] = -r * sin(p);
    return 0;
}

static FILE *gdf_start(int npan)
{
    FILE *fp = tmpfile();
    if (fp)
        fprintf(fp, "generated\n1 %.5f ULEN GRAV\n0 0 ISX ISY\n%d\n", G, npan);
    return fp;
}

static hk_mesh *gdf_finish(FILE *fp)
{
    hk_mesh *m = NULL;
    hk_error err;
    rewind(fp);
    if (hk_mesh_read_gdf(fp, "generated.gdf", &m, &err) != HK_OK)
        fprintf(stderr, "%s\n", err.msg);
    fclose(fp);
    return m;
}

static hk_mesh *make_box(double l, double b, double t, int n)
{
    FILE *fp = gdf_start(5 * n * n);
    if (!fp)
        return NULL;
    for (int face = 0; face < 5; face++)
        write_patch(fp, box_face, (const double[4]){l, b, t, face}, n, n);
    return gdf_finish(fp);
}

static hk_mesh *make_cylinder(double r, double t, int n)
{
    int nz = n / 4, nr = n / 4;
    FILE *fp = gdf_start(n * nz + n * nr);
    if (!fp)
        return NULL;
    write_patch(fp, cylinder_face, (const double[3]){r, t, 0}, n, nz);
    write_patch(fp, cylinder_face, (const double[3]){r, t, 1}, n, nr);
    return gdf_finish(fp);
}

static hk_mesh *make_hemisphere(double r, int n)
{
    FILE *fp = gdf_start(n * n / 4);
    if (!fp)
        return NULL;
    write_patch(fp, sphere_face, (const double[1]){r}, n, n / 4);
    return gdf_finish(fp);
}

static int hydro(const hk_mesh *m, double zg, hk_hydrostatics *h)
{
    hk_hydro_input in = {RHO, G, {0, 0, zg}};
    hk_error err;
    int rc = hk_mesh_hydrostatics(m, &in, h, &err);
    if (rc)
        fprintf(stderr, "hydrostatics: %s\n", err.msg);
    return rc;
}

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* ---- closed forms --------------------------------------------------------------- */

static void test_box(void)
{
    const double l = 12, b = 4, t = 3, zg = -0.5, rg = RHO * G;
    for (int n = 1; n <= 4; n *= 2) {
        hk_mesh *m = make_box(l, b, t, n);
        CHECK(m != NULL);
        if (!m)
            return;
        hk_hydrostatics h;
        CHECK(hydro(m, zg, &h) == HK_OK);
        double v = l * b * t;
        CHECK_NEAR(h.volume, v, 1e-13);
        CHECK(h.spread < 1e-13);
        CHECK_NEAR(h.awp, l * b, 1e-13);
        CHECK_NEAR(h.cob[2], -t / 2, 1e-13);
        CHECK(fabs(h.cob[0]) < 1e-12 && fabs(h.cob[1]) < 1e-12);
        CHECK_NEAR(h.c[14], rg * l * b, 1e-13);
        CHECK_NEAR(h.c[21], rg * (l * b * b * b / 12 - v * t / 2) - RHO * v * G * zg, 1e-12);
        CHECK_NEAR(h.c[28], rg * (b * l * l * l / 12 - v * t / 2) - RHO * v * G * zg, 1e-12);
        CHECK_NEAR(h.bmt, b * b / (12 * t), 1e-12);
        CHECK(h.flipped == 0);
        hk_mesh_free(m);
    }
}

/* Relative errors of volume, waterplane, z_B, C33, C44, C55 of a mesh. */
static void errors(const hk_hydrostatics *h, double v, double awp, double zb, double i_wp,
                   double zg, double e[6])
{
    const double rg = RHO * G, c44 = rg * (i_wp + v * zb) - RHO * v * G * zg;
    e[0] = rel(h->volume, v);
    e[1] = rel(h->awp, awp);
    e[2] = rel(h->cob[2], zb);
    e[3] = rel(h->c[14], rg * awp);
    e[4] = rel(h->c[21], c44);
    e[5] = rel(h->c[28], c44);
}

static void converges(const char *what, hk_mesh *(*make)(int n, const double *p),
                      const double *p, double v, double awp, double zb, double i_wp, double zg)
{
    double prev[6] = {0};
    for (int n = 16; n <= 128; n *= 2) {
        hk_mesh *m = make(n, p);
        CHECK(m != NULL);
        if (!m)
            return;
        hk_hydrostatics h;
        CHECK(hydro(m, zg, &h) == HK_OK);
        double e[6];
        errors(&h, v, awp, zb, i_wp, zg, e);
        printf("%s n=%3d panels=%6zu: err V %.2e Awp %.2e zB %.2e C33 %.2e C44 %.2e C55 %.2e "
               "spread %.1e\n", what, n, m->np, e[0], e[1], e[2], e[3], e[4], e[5], h.spread);
        for (int k = 0; k < 6; k++) {
            CHECK(e[k] < 0.1);
            if (n > 16 && prev[k] > 1e-12)   /* (exact quantities stay exact) */
                CHECK(e[k] < 0.3 * prev[k]);   /* second order: about 1/4 per halving */
            prev[k] = e[k];
        }
        CHECK(h.spread < 1e-12);
        hk_mesh_free(m);
    }
    CHECK(prev[0] < 2e-3);
}

static hk_mesh *cylinder_n(int n, const double *p) { return make_cylinder(p[0], p[1], n); }
static hk_mesh *sphere_n(int n, const double *p) { return make_hemisphere(p[0], n); }

static void test_cylinder(void)
{
    const double r = 3, t = 5, v = PI * r * r * t;
    converges("cylinder", cylinder_n, (const double[2]){r, t}, v, PI * r * r, -t / 2,
              PI * r * r * r * r / 4, -4);
}

static void test_hemisphere(void)
{
    const double r = 5, v = 2 * PI * r * r * r / 3;
    converges("hemisphere", sphere_n, (const double[1]){r}, v, PI * r * r, -3 * r / 8,
              PI * r * r * r * r / 4, -1);
}

/* ---- symmetry, WAMIT data ----------------------------------------------------------- */

static hk_mesh *read_data(const char *rel_path)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", HK_TEST_DATA, rel_path);
    hk_mesh *m = NULL;
    hk_error err;
    if (hk_mesh_read_file(path, &m, &err) != HK_OK)
        fprintf(stderr, "%s\n", err.msg);
    return m;
}

static hk_mesh *whole(hk_mesh *m)
{
    hk_mesh *w = NULL;
    hk_error err;
    if (m && hk_mesh_expand(m, &w, &err) != HK_OK)
        fprintf(stderr, "%s\n", err.msg);
    hk_mesh_free(m);
    return w;
}

static void test_symmetry(void)
{
    /* a quarter box, ISX = ISY = 1, against the whole box */
    FILE *fp = tmpfile();
    CHECK(fp != NULL);
    if (!fp)
        return;
    fprintf(fp, "quarter box\n1 9.80665\n1 1\n3\n");
    fprintf(fp, "0 0 -2  0 2 -2  5 2 -2  5 0 -2\n");          /* bottom */
    fprintf(fp, "5 0 -2  5 2 -2  5 2 0  5 0 0\n");            /* bow */
    fprintf(fp, "0 2 -2  0 2 0  5 2 0  5 2 -2\n");            /* port */
    rewind(fp);
    hk_mesh *m = NULL;
    hk_error err;
    CHECK(hk_mesh_read_gdf(fp, "quarter.gdf", &m, &err) == HK_OK);
    fclose(fp);
    CHECK(m && m->isx == 1 && m->isy == 1 && m->np == 3);
    hk_mesh *w = whole(m);
    CHECK(w && w->np == 12 && w->isx == 0 && w->isy == 0);
    hk_hydrostatics h;
    if (w && hydro(w, 0, &h) == HK_OK) {
        CHECK_NEAR(h.volume, 10 * 4 * 2, 1e-14);
        CHECK_NEAR(h.awp, 40, 1e-14);
        CHECK(h.flipped == 0 || h.flipped == 1);
        CHECK_NEAR(h.cob[2], -1, 1e-14);
    }
    hk_mesh_free(w);
}

static void test_wecsim_sphere(void)
{
    hk_mesh *m = read_data("wamit/wecsim-sphere/sphere.gdf");
    CHECK(m != NULL);
    if (!m)
        return;
    hk_mesh_transform(m, 1, (const double[3]){0, 0, -2});   /* ZBODY = -2 */
    hk_hydrostatics h;
    CHECK(hydro(m, -2, &h) == HK_OK);
    const double rg = RHO * G;
    printf("wecsim sphere: V %.6g %.6g %.6g (WAMIT 261.364 261.364 261.363), C33/rg %.6g "
           "(pi R^2 %.6g), C44/rg %.6g (WAMIT 522.92), lid panels %zu\n", h.vol3[0], h.vol3[1],
           h.vol3[2], h.c[14] / rg, PI * 25, h.c[21] / rg, h.n_lid);
    CHECK(h.n_lid == 2500 && h.n_wet == 2500);
    CHECK_NEAR(h.vol3[0], 261.364, 5e-3);
    CHECK_NEAR(h.vol3[1], 261.364, 5e-3);
    CHECK_NEAR(h.vol3[2], 261.363, 5e-3);
    CHECK_NEAR(h.c[14] / rg, PI * 25, 5e-3);
    CHECK_NEAR(h.c[14] / rg, 78.488, 1e-4);
    CHECK_NEAR(h.cob[2], 0.126361 - 2, 1e-3);
    CHECK_NEAR(h.c[21] / rg, 522.92, 5e-3);   /* about z = -2 as about z = 0: m = rho V */
    CHECK_NEAR(h.c[28] / rg, 522.92, 5e-3);
    hk_mesh_free(m);
}

static void test_mss_tanker(void)
{
    hk_mesh *m = whole(read_data("wamit/mss-tanker/tanker.gdf"));
    CHECK(m != NULL);
    if (!m)
        return;
    hk_hydro_input in = {RHO, 9.80665, {3.93, 0, 2.5}};
    hk_hydrostatics h;
    hk_error err;
    CHECK(hk_mesh_hydrostatics(m, &in, &h, &err) == HK_OK);
    const double rg = RHO * 9.80665;
    printf("mss tanker: V %.6g %.6g %.6g (WAMIT 92309.5 92313.2 92314.5), CoB %.6g %.6g %.6g "
           "(3.925910 0 -4.815541)\n", h.vol3[0], h.vol3[1], h.vol3[2], h.cob[0], h.cob[1],
           h.cob[2]);
    printf("mss tanker: C/rg 33 %.6g (10222) 35 %.6g (31916) 44 %.6g (0.92149e6) 46 %.6g "
           "(374.61) 55 %.6g (0.43472e8)\n", h.c[14] / rg, h.c[16] / rg, h.c[21] / rg,
           h.c[23] / rg, h.c[28] / rg);
    CHECK_NEAR(h.vol3[0], 92309.5, 1e-4);
    CHECK_NEAR(h.vol3[1], 92313.2, 1e-4);
    CHECK_NEAR(h.vol3[2], 92314.5, 1e-4);
    CHECK_NEAR(h.cob[0], 3.925910, 1e-3);
    CHECK(fabs(h.cob[1]) < 1e-9);
    CHECK_NEAR(h.cob[2], -4.815541, 1e-3);
    CHECK_NEAR(h.c[14] / rg, 10222, 1e-4);
    CHECK_NEAR(h.c[16] / rg, 31916, 1e-3);
    CHECK_NEAR(h.c[21] / rg, 0.92149e6, 6e-3);
    CHECK_NEAR(h.c[28] / rg, 0.43472e8, 1e-3);
    hk_mesh_free(m);
}

static void test_pnl(void)
{
    hk_mesh *m = read_data("wamit/hams-cylinder/HullMesh.pnl");
    CHECK(m && m->np == 276 && m->nv == 261);
    hk_hydrostatics h;
    if (m && hydro(m, 0, &h) == HK_OK) {
        CHECK_NEAR(h.volume, PI * 0.5, 0.01);   /* R = 1, T = 0.5, polygonal */
        CHECK_NEAR(h.awp, PI, 0.01);
        CHECK_NEAR(h.cob[2], -0.25, 1e-12);
    }
    hk_mesh_free(m);
    m = whole(read_data("wamit/hams-tanker/input/HullMesh.pnl"));
    CHECK(m && m->np == 2380);
    if (m && hydro(m, 0, &h) == HK_OK)
        CHECK(h.spread < 1e-10 && fabs(h.cob[1]) < 1e-9);
    hk_mesh_free(m);
}

/* ---- mass matrix --------------------------------------------------------------------- */

static void test_mass_matrix(void)
{
    const double m = 2e6, cog[3] = {1, -2, 3}, gyr[3] = {4, 5, 6};
    double mm[36];
    hk_mass_matrix(m, cog, gyr, mm);
    CHECK_NEAR(mm[0], m, 1e-15);
    CHECK_NEAR(mm[0 * 6 + 4], m * 3, 1e-15);
    CHECK_NEAR(mm[0 * 6 + 5], m * 2, 1e-15);
    CHECK_NEAR(mm[1 * 6 + 3], -m * 3, 1e-15);
    CHECK_NEAR(mm[2 * 6 + 4], -m * 1, 1e-15);
    CHECK_NEAR(mm[3 * 6 + 3], m * (16 + 4 + 9), 1e-15);
    CHECK_NEAR(mm[4 * 6 + 4], m * (25 + 1 + 9), 1e-15);
    CHECK_NEAR(mm[5 * 6 + 5], m * (36 + 1 + 4), 1e-15);
    CHECK_NEAR(mm[3 * 6 + 4], m * 2, 1e-15);   /* -m x y */
    CHECK_NEAR(mm[4 * 6 + 5], m * 6, 1e-15);   /* -m y z */
    CHECK_NEAR(mm[3 * 6 + 5], -m * 3, 1e-15);  /* -m x z */
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            CHECK(mm[i * 6 + j] == mm[j * 6 + i]);
}

/* ---- bad input ------------------------------------------------------------------------- */

static void bad_gdf(const char *text, const char *want)
{
    FILE *fp = tmpfile();
    CHECK(fp != NULL);
    if (!fp)
        return;
    fputs(text, fp);
    rewind(fp);
    hk_mesh *m = NULL;
    hk_error err;
    int rc = hk_mesh_read_gdf(fp, "bad.gdf", &m, &err);
    fclose(fp);
    CHECK(rc != HK_OK && m == NULL);
    if (rc != HK_OK && !strstr(err.msg, want)) {
        fprintf(stderr, "message '%s' lacks '%s'\n", err.msg, want);
        CHECK(0);
    }
}

static void test_bad_input(void)
{
    const char *head = "t\n1 9.81\n0 0\n";
    char buf[512];
    snprintf(buf, sizeof buf, "%s1\n0 0 -1\n1 0 -1\n1 1 -1\nnan 1 -1\n", head);
    bad_gdf(buf, "bad.gdf:8: 'nan' is not a finite number");
    snprintf(buf, sizeof buf, "%s2\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n", head);
    bad_gdf(buf, "bad.gdf:8: the file ends in panel 2 of NPAN = 2");
    snprintf(buf, sizeof buf, "%s1\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n0 0 -2\n", head);
    bad_gdf(buf, "bad.gdf:9: numbers after the NPAN = 1 panels");
    snprintf(buf, sizeof buf, "%s1\n0 0 -1\n1 0 -1\n1 x -1\n", head);
    bad_gdf(buf, "bad.gdf:7: 'x' is not a number");
    bad_gdf("t\n1 9.81\n2 0\n1\n", "bad.gdf:3: ISX = 2");
    bad_gdf("t\n1 9.81\n", "bad.gdf:3: the file ends before ISX ISY");
    bad_gdf("", "bad.gdf:1: the file is empty");
    /* a body above water */
    hk_mesh *m = make_box(2, 2, 1, 1);
    CHECK(m != NULL);
    if (m) {
        hk_mesh_transform(m, 1, (const double[3]){0, 0, 5});
        hk_hydrostatics h;
        hk_hydro_input in = {RHO, G, {0, 0, 0}};
        hk_error err;
        CHECK(hk_mesh_hydrostatics(m, &in, &h, &err) == HK_EINVAL);
        CHECK(strstr(err.msg, "entirely above water") != NULL);
        hk_mesh_free(m);
    }
}

static void test_flip_and_clip(void)
{
    hk_mesh *m = make_box(10, 4, 2, 2);
    CHECK(m != NULL);
    if (!m)
        return;
    hk_mesh_flip(m);
    hk_hydrostatics h;
    CHECK(hydro(m, 0, &h) == HK_OK);
    CHECK(h.flipped == 1);
    CHECK_NEAR(h.volume, 80, 1e-13);
    /* raised by 0.5 m: the sides are cut at z = 0 */
    hk_mesh_transform(m, 1, (const double[3]){0, 0, 0.5});
    CHECK(hydro(m, 0, &h) == HK_OK);
    CHECK_NEAR(h.volume, 60, 1e-13);
    CHECK_NEAR(h.cob[2], -0.75, 1e-13);
    CHECK(h.n_clipped == 8);
    hk_mesh_free(m);
}

int main(void)
{
    test_box();
    test_cylinder();
    test_hemisphere();
    test_symmetry();
    test_wecsim_sphere();
    test_mss_tanker();
    test_pnl();
    test_mass_matrix();
    test_bad_input();
    test_flip_and_clip();
    return check_summary("test_mesh");
}
