/* test_loft.c -- sections2mesh's library side: the section reader's errors,
 * lofting a box and the tanker, and the committed tanker mesh against the
 * ship's particulars. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "mesh.h"

static hk_sections *read_text(const char *text, int *rc, hk_error *err)
{
    FILE *fp = tmpfile();
    hk_sections *s = NULL;
    if (!fp) {
        *rc = -100;
        return NULL;
    }
    fputs(text, fp);
    rewind(fp);
    *rc = hk_sections_read(fp, "bad.out", &s, err);
    fclose(fp);
    return s;
}

static void expect_error(const char *text, const char *where)
{
    hk_error err = {{0}};
    int rc;
    hk_sections *s = read_text(text, &rc, &err);
    CHECK(rc < 0 && s == NULL);
    CHECK(strstr(err.msg, where) != NULL);
    if (!strstr(err.msg, where))
        fprintf(stderr, "  message: %s (expected %s)\n", err.msg, where);
    hk_sections_free(s);
}

static const char box[] =
    "2 F 1.0\n"
    "0.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n"
    "10.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n";

static void test_errors(void)
{
    /* a header giving 4 points where there are 5: the y line has too many */
    expect_error("2 F 1.0\n0.0 4 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n",
                 "bad.out:3:");
    /* 6 where there are 5: the z line runs into the next section's header */
    expect_error("2 F 1.0\n0.0 6 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n"
                 "10.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n",
                 "bad.out:4:");
    expect_error("2 F 1.0\n0.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 nan 0.0 2.0\n"
                 "10.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n",
                 "bad.out:4:");
    expect_error("2 F 1.0\n0.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n",
                 "bad.out:4:");
    expect_error("3 F 1.0\n0.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n"
                 "10.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n",
                 "after 2 of 3 sections");
    expect_error("2 F 1.0\n0.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n"
                 "0.0 5 0\n-1.0 -1.0 0.0 1.0 1.0\n2.0 0.0 0.0 0.0 2.0\n",
                 "bad.out:5:");
}

static void hydro(const hk_mesh *m, double kg, hk_hydrostatics *h)
{
    hk_mesh *whole = NULL;
    hk_error err;
    hk_hydro_input in = {1025, 9.81, {0, 0, 0}};
    CHECK(hk_mesh_expand(m, &whole, &err) == HK_OK);
    if (!whole)
        return;
    in.cog[2] = hk_mesh_zmin(whole) + kg;
    CHECK(hk_mesh_hydrostatics(whole, &in, h, &err) == HK_OK);
    hk_mesh_free(whole);
}

static void test_box(void)
{
    int rc;
    hk_error err;
    hk_sections *s = read_text(box, &rc, &err);
    CHECK(rc == HK_OK && s && s->n == 2 && s->draught == 1.0);
    if (!s)
        return;
    for (int half = 0; half < 2; half++) {
        hk_loft_options o;
        hk_loft_defaults(&o);
        o.panels = 400;
        o.half = half;
        hk_mesh *m = NULL;
        CHECK(hk_loft(s, &o, &m, &err) == HK_OK);
        if (!m)
            continue;
        CHECK(m->isy == half);
        CHECK(fabs((double)m->np - 400) <= 0.15 * 400);
        hk_hydrostatics h;
        hydro(m, 0, &h);
        CHECK(!h.flipped);
        CHECK(h.spread < 1e-12);
        CHECK_NEAR(h.volume, 20.0, 0.02);
        CHECK_NEAR(h.awp, 20.0, 1e-12);
        CHECK(fabs(hk_mesh_zmin(m) + 1.0) < 1e-12);
        hk_mesh_free(m);
    }
    hk_sections_free(s);
}

static void particulars(const hk_mesh *m, const char *what)
{
    hk_hydrostatics h;
    hydro(m, 13.32, &h);
    double ymax = 0, zmax = -1e300;
    for (size_t i = 0; i < m->nv; i++) {
        ymax = fmax(ymax, fabs(m->v[3 * i + 1]));
        zmax = fmax(zmax, m->v[3 * i + 2]);
    }
    printf("%s: %zu panels, volume %.1f m^3, B %.3f m, T %.3f m, GM_T %.3f m\n", what, m->np,
           h.volume, 2 * ymax, -hk_mesh_zmin(m), h.gmt);
    CHECK(!h.flipped);
    CHECK(h.spread < 1e-9);
    CHECK_NEAR(h.volume, 235000.0, 0.01);
    /* B: the offsets give the half breadth 23.601 m (to their 1 mm) */
    CHECK(fabs(2 * ymax - 47.2) <= 0.0025);
    CHECK(fabs(-hk_mesh_zmin(m) - 18.9) < 1e-9);
    CHECK(zmax == 0.0);
}

static void test_tanker(void)
{
    const char *path = HK_MESHES_DIR "/tanker-200kdwt-geomet.out";
    FILE *fp = fopen(path, "r");
    CHECK(fp != NULL);
    if (!fp)
        return;
    hk_sections *s = NULL;
    hk_error err;
    CHECK(hk_sections_read(fp, path, &s, &err) == HK_OK);
    fclose(fp);
    if (!s)
        return;
    CHECK(s->n == 34 && s->draught == 18.9 && s->x[0] == -160 && s->x[33] == 155);
    const size_t targets[3] = {600, 2500, 8000};
    for (int k = 0; k < 3; k++)
        for (int half = 0; half < 2; half++) {
            hk_loft_options o;
            hk_loft_defaults(&o);
            o.panels = targets[k];
            o.half = half;
            hk_mesh *m = NULL;
            CHECK(hk_loft(s, &o, &m, &err) == HK_OK);
            if (!m)
                continue;
            CHECK(fabs((double)m->np - (double)targets[k]) <= 0.15 * (double)targets[k]);
            if (k == 1)
                particulars(m, half ? "lofted, half" : "lofted, whole");
            hk_mesh_free(m);
        }
    /* a shallower waterline leaves out the end sections above it */
    hk_loft_options o;
    hk_loft_defaults(&o);
    o.draught = 16.0;
    hk_mesh *m = NULL;
    CHECK(hk_loft(s, &o, &m, &err) == HK_OK);
    if (m)
        CHECK(fabs(hk_mesh_zmin(m) + 16.0) < 1e-9);
    hk_mesh_free(m);
    /* a waterline above the sections' tops is an error */
    o.draught = 30.0;
    m = NULL;
    CHECK(hk_loft(s, &o, &m, &err) == HK_EINVAL && m == NULL);
    CHECK(strstr(err.msg, "below the waterline") != NULL);
    hk_sections_free(s);

    hk_mesh *c = NULL;
    CHECK(hk_mesh_read_file(HK_MESHES_DIR "/tanker-200kdwt-2500.gdf", &c, &err) == HK_OK);
    if (c) {
        CHECK(c->isy == 1);
        particulars(c, "meshes/tanker-200kdwt-2500.gdf");
    }
    hk_mesh_free(c);
}

int main(void)
{
    test_errors();
    test_box();
    test_tanker();
    return check_summary("test_loft");
}
