/* test_conventions.c -- share/doc/conventions.md checked against physics
 * that holds whatever program wrote the data:
 *  - in long waves the heave force tends to the hydrostatic one, C33 per unit
 *    amplitude, in phase with the crest at the origin;
 *  - the horizontal force along the direction of travel leads the elevation
 *    by 90 degrees (Froude-Krylov: it is the fluid acceleration), so for
 *    heading 0 surge leads by +90, for heading 180 by -90, for heading 90 sway
 *    leads by +90 (this is what pins the heading convention);
 *  - a body symmetric about y = 0 feels no sway force in head or following seas;
 *  - the diagonal of the difference-frequency QTF is real. */
#include "check.h"
#include "hdb.h"
#include "wamit.h"

#include <complex.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

static hdb_set *import(const char *path, const char *opt_rho)
{
    hdb_set *set;
    hk_error err;
    wamit_options opt;
    wamit_report rep;
    wamit_options_init(&opt);
    if (opt_rho)
        opt.rho = atof(opt_rho);
    wamit_report_init(&rep);
    hdb_set_new(&set, &err);
    const char *paths[] = {path};
    int rc = wamit_import(paths, 1, &opt, set, &rep, &err);
    wamit_report_free(&rep);
    if (rc) {
        fprintf(stderr, "import %s: %s\n", path, err.msg);
        hdb_set_free(set);
        return NULL;
    }
    return set;
}

/* Excitation X[b][w][i] as a complex number. */
static double complex excitation(const hdb_set *set, size_t b, size_t w, size_t i)
{
    const hdb_record *x = hdb_set_find(set, "hydro/excitation");
    size_t nw = (size_t)x->dims[1], m = (size_t)x->dims[2];
    const double *d = x->data;
    size_t k = ((b * nw + w) * m + i) * 2;
    return d[k] + I * d[k + 1];
}

static size_t heading_index(const hdb_set *set, double deg)
{
    const hdb_record *h = hdb_set_find(set, "hydro/heading");
    for (size_t b = 0; h && b < h->dims[0]; b++)
        if (fabs(((double *)h->data)[b] - deg) < 1e-9)
            return b;
    return (size_t)-1;
}

static double phase_deg(double complex z) { return carg(z) * 180.0 / PI; }

/* MSS tanker (infinite depth, symmetric about y = 0), lowest frequency
 * T = 200 s: the wave is 62 km long against a 246 m ship. */
static void test_tanker_long_waves(void)
{
    hdb_set *set = import(HK_TEST_DATA "/wamit/mss-tanker/tanker", NULL);
    CHECK(set != NULL);
    if (!set)
        return;
    const hdb_record *c = hdb_set_find(set, "hydro/stiffness");
    const hdb_record *om = hdb_set_find(set, "hydro/omega");
    CHECK(c && om && hdb_set_find(set, "hydro/excitation"));
    if (!c || !om) {
        hdb_set_free(set);
        return;
    }
    /* the .pot lists 62 periods, WAMIT ran the first 60: the last is 163.88 s */
    CHECK_NEAR(((double *)om->data)[0], 2 * PI / 163.88, 1e-6);
    double c33 = ((double *)c->data)[2 * 6 + 2];
    size_t b0 = heading_index(set, 0), b90 = heading_index(set, 90),
           b180 = heading_index(set, 180);
    CHECK(b0 != (size_t)-1 && b90 != (size_t)-1 && b180 != (size_t)-1);
    for (int k = 0; k < 3; k++) {
        size_t b = k == 0 ? b0 : k == 1 ? b90 : b180;
        double complex x3 = excitation(set, b, 0, 2);
        CHECK_NEAR(creal(x3), c33, 0.01);      /* heave: C33 per unit amplitude */
        CHECK(fabs(phase_deg(x3)) < 1.0);      /* in phase with the crest */
    }
    CHECK(fabs(phase_deg(excitation(set, b0, 0, 0)) - 90) < 2);     /* surge leads */
    CHECK(fabs(phase_deg(excitation(set, b180, 0, 0)) + 90) < 2);   /* travel is -x */
    CHECK(fabs(phase_deg(excitation(set, b90, 0, 1)) - 90) < 2);    /* sway leads */
    /* symmetric hull: no sway, roll or yaw force in head or following seas,
     * beyond the panel method's noise (about 1e-6 of the same mode's force
     * in beam seas; WAMIT's own output at 180 degrees shows it) */
    const hdb_record *x = hdb_set_find(set, "hydro/excitation");
    for (size_t i = 1; i < 6; i += 2) {   /* modes 2, 4, 6 */
        double worst = 0, beam = 0;
        for (size_t w = 0; w < x->dims[1]; w++) {
            beam = fmax(beam, cabs(excitation(set, b90, w, i)));
            worst = fmax(worst, fmax(cabs(excitation(set, b0, w, i)),
                                     cabs(excitation(set, b180, w, i))));
        }
        CHECK(beam > 0 && worst <= 1e-4 * beam);
    }
    hdb_set_free(set);
}

/* The hemisphere of R = 5 m in 50 m of water, heading 0, at omega = 0.02. */
static void test_hemisphere_long_waves(void)
{
    hdb_set *set = import(HK_TEST_DATA "/wamit/wecsim-sphere/sphere", "1000");
    CHECK(set != NULL);
    if (!set)
        return;
    double rho = 0, g = 0;
    CHECK(hdb_set_get_scalar(set, "env/rho", &rho, NULL) == 0);
    CHECK(hdb_set_get_scalar(set, "env/g", &g, NULL) == 0);
    double complex x3 = excitation(set, 0, 0, 2), x1 = excitation(set, 0, 0, 0);
    CHECK_NEAR(creal(x3), rho * g * PI * 25.0, 0.01);
    CHECK(fabs(phase_deg(x3)) < 1.0);
    CHECK(fabs(phase_deg(x1) - 90) < 2);
    hdb_set_free(set);
}

/* Matrix entry (i, j) is the force in mode i due to motion in mode j; the
 * radiation matrices are symmetric (reciprocity), so a transposed import
 * would still pass: what this checks is that no entry is lost or misplaced. */
static void test_symmetry(void)
{
    hdb_set *set = import(HK_TEST_DATA "/wamit/wecsim-sphere/sphere", "1000");
    if (!set)
        return;
    const hdb_record *a = hdb_set_find(set, "hydro/added_mass");
    CHECK(a != NULL);
    double worst = 0;
    for (size_t w = 0; a && w < a->dims[0]; w++) {
        const double *m = (const double *)a->data + w * 36;
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < i; j++)
                /* the hemisphere's yaw added mass is pure noise: scale by the
                 * largest diagonal entry of the same kind */
                worst = fmax(worst, fabs(m[i * 6 + j] - m[j * 6 + i]) /
                                        fmax(sqrt(fabs(m[i * 7]) * fabs(m[j * 7])),
                                             1e-3 * fmax(fabs(m[0]), fabs(m[28]))));
    }
    CHECK(worst < 1e-3);
    hdb_set_free(set);
}

/* The IEA-15 semi's .12d: the difference QTF's diagonal is the (real) mean drift. */
static void test_qtf_diagonal_real(void)
{
    hdb_set *set;
    hk_error err;
    wamit_options opt;
    wamit_report rep;
    wamit_options_init(&opt);
    opt.rho = 1025;
    opt.ulen = 1;
    wamit_report_init(&rep);
    hdb_set_new(&set, &err);
    const char *paths[] = {HK_TEST_DATA "/wamit/iea15-semi/IEA-15-240-RWT-UMaineSemi.12d"};
    int rc = wamit_import(paths, 1, &opt, set, &rep, &err);
    if (rc)
        fprintf(stderr, "%s\n", err.msg);
    CHECK(rc == 0);
    const hdb_record *q = rc ? NULL : hdb_set_find(set, "hydro/qtf_diff");
    CHECK(q != NULL && q->ndims == 4);
    if (q && q->ndims == 4) {
        size_t nq = (size_t)q->dims[1], m = (size_t)q->dims[3];
        const double *d = q->data;
        double worst = 0, big = 0;
        for (size_t k = 0; k < nq; k++)
            for (size_t i = 0; i < m; i++) {
                size_t at = ((k * nq + k) * m + i) * 2;
                worst = fmax(worst, fabs(d[at + 1]));
                big = fmax(big, fabs(d[at]));
            }
        CHECK(big > 0 && worst <= 1e-4 * big);
    }
    wamit_report_free(&rep);
    hdb_set_free(set);
}

int main(void)
{
    test_tanker_long_waves();
    test_hemisphere_long_waves();
    test_symmetry();
    test_qtf_diagonal_real();
    return check_summary("test_conventions");
}
