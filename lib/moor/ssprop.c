/* The state-space radiation model integrated by RK4 with the body, in
 * closed form per step (share/doc/moor.md, "Radiation").
 *
 * Each entry's states obey z' = a z + b v_j and give c z to mode i.  The
 * RK4 stages of the whole system see them only through v_j at the four
 * stages, so with H = dt a the stage states are
 *
 *   z2 = (I + H/2) z + (dt/2) b v1
 *   z3 = (I + H/2 + H^2/4) z + (dt/4) H b v1 + (dt/2) b v2
 *   z4 = (I + H + H^2/2 + H^3/4) z + (dt/4) H^2 b v1 + (dt/2) H b v2 + dt b v3
 *
 * and the step ends at z + dt/6 (d1 + 2 d2 + 2 d3 + d4) =
 *
 *   R z + dt/6 [(I + H + H^2/2 + H^3/4) b v1 + (2I + H + H^2/2) b v2
 *               + (2I + H) b v3 + b v4],   R = I + H + H^2/2 + H^3/6 + H^4/24.
 *
 * These matrices are formed once: a step is then four dot products per
 * entry (c z_s from the step's z), 6 x 6 products with the stage
 * velocities, and one update of z, instead of four evaluations of the
 * derivative; in exact arithmetic the same numbers as the stage-by-stage
 * RK4.  a is in real modal form (1 x 1 and 2 x 2 diagonal blocks, checked
 * by moor_model_load), so every matrix above is too and R is kept as a
 * band; with each 2 x 2 block on a pair of slots, row r of R has its
 * diagonal and one coefficient on z[r ^ 1].  The coefficients lie in
 * blocks of MOOR_SS_LANES states (moor_internal.h), and the update of z
 * forms the next step's four outputs as it goes (ssadvance.c). */
#include <stdlib.h>
#include <string.h>

#include "moor.h"
#include "moor_internal.h"

size_t moor_ss_block(const double *a, size_t order, size_t p)
{
    if (p + 1 < order && (a[p * order + p + 1] != 0 || a[(p + 1) * order + p] != 0))
        return 2;
    return 1;
}

void moor_ss_prop_free(moor_ss_prop *sp)
{
    free(sp->coef);
    free(sp->zbuf);
    memset(sp, 0, sizeof *sp);
}

/* Coefficient c (0 R diagonal, 1 R pair, 2 + s p_s, 6 + s g_s) of slot r. */
static double *coef(moor_ss_prop *sp, size_t r, int c)
{
    size_t L = MOOR_SS_LANES;
    return sp->coef + (r / L * MOOR_SS_NCOEF + (size_t)c) * L + r % L;
}

/* C = A B, k x k row-major (k = 1 or 2). */
static void mat_mul(size_t k, const double *A, const double *B, double *C)
{
    for (size_t i = 0; i < k; i++)
        for (size_t j = 0; j < k; j++) {
            double s = 0;
            for (size_t l = 0; l < k; l++)
                s += A[i * k + l] * B[l * k + j];
            C[i * k + j] = s;
        }
}

/* out = sum_n w[n] H^n, n = 0 .. 4 (H^0 = I), k x k. */
static void poly(size_t k, double Hp[5][4], const double w[5], double *out)
{
    for (size_t e = 0; e < k * k; e++) {
        out[e] = 0;
        for (int n = 0; n < 5; n++)
            out[e] += w[n] * Hp[n][e];
    }
}

/* One block of size k at slot r of an entry with input weights b, output
 * weights c, state matrix a (the block's k x k part in ak). */
static void block_prop(moor_ss_prop *sp, size_t k, size_t r, const double *ak, const double *b,
                       const double *c, double dt, double q[3])
{
    double Hp[5][4] = {{0}};
    for (size_t i = 0; i < k; i++)
        Hp[0][i * k + i] = 1;
    for (size_t e = 0; e < k * k; e++)
        Hp[1][e] = dt * ak[e];
    for (int n = 2; n < 5; n++)
        mat_mul(k, Hp[n - 1], Hp[1], Hp[n]);
    static const double wg[4][5] = {{1, 0, 0, 0, 0}, {1, 0.5, 0, 0, 0}, {1, 0.5, 0.25, 0, 0},
                                    {1, 1, 0.5, 0.25, 0}};
    static const double wp[4][5] = {{1, 1, 0.5, 0.25, 0}, {2, 1, 0.5, 0, 0}, {2, 1, 0, 0, 0},
                                    {1, 0, 0, 0, 0}};
    static const double wr[5] = {1, 1, 1.0 / 2, 1.0 / 6, 1.0 / 24};
    double M[4];
    for (int s = 0; s < 4; s++) {
        poly(k, Hp, wg[s], M);   /* g_s = c M_s (a row) */
        for (size_t j = 0; j < k; j++) {
            double v = 0;
            for (size_t i = 0; i < k; i++)
                v += c[i] * M[i * k + j];
            *coef(sp, r + j, 6 + s) = v;
        }
        poly(k, Hp, wp[s], M);   /* p_s = (dt/6) N_s b (a column) */
        for (size_t i = 0; i < k; i++) {
            double v = 0;
            for (size_t j = 0; j < k; j++)
                v += M[i * k + j] * b[j];
            *coef(sp, r + i, 2 + s) = dt / 6 * v;
        }
    }
    poly(k, Hp, wr, M);
    for (size_t i = 0; i < k; i++) {
        *coef(sp, r + i, 0) = M[i * k + i];
        if (k == 2)
            *coef(sp, r + i, 1) = M[i * k + 1 - i];
    }
    for (int n = 0; n < 3; n++)   /* c H^n b */
        for (size_t i = 0; i < k; i++)
            for (size_t j = 0; j < k; j++)
                q[n] += c[i] * Hp[n][i * k + j] * b[j];
}

/* The blocks of entry e (order o, states from ss_a A of the entry):
 * the 2 x 2 blocks first, on pairs of slots from slot r, then the 1 x 1. */
static void entry_prop(moor_ss_prop *sp, const moor_model *m, int e, const double *A,
                       size_t r, double dt, double q[3])
{
    size_t o = (size_t)m->ss_order[e], off = m->ss_offset[e], next = r;
    for (size_t pass = 2; pass > 0; pass--)
        for (size_t p = 0; p < o;) {
            size_t k = moor_ss_block(A, o, p);
            if (k == pass) {
                double ak[4];
                for (size_t i = 0; i < k; i++)
                    for (size_t j = 0; j < k; j++)
                        ak[i * k + j] = A[(p + i) * o + p + j];
                block_prop(sp, k, next, ak, m->ss_b + off + p, m->ss_c + off + p, dt, q);
                next += k;
            }
            p += k;
        }
}

int moor_ss_prop_init(moor_ss_prop *sp, const moor_model *m, double dt, hk_error *err)
{
    memset(sp, 0, sizeof *sp);
    /* the entries with states in ascending 6 i + j (so by output mode), each
     * on its own blocks */
    size_t L = MOOR_SS_LANES, pos = 0, slot[36] = {0};
    for (int e = 0; e < 36; e++) {
        if (e % 6 == 0)
            sp->mode_first[e / 6] = sp->nentries;
        if (m->ss_order[e] > 0) {
            int k = sp->nentries++;
            sp->entry_j[k] = (unsigned char)(e % 6);
            sp->first[k] = slot[e] = pos;
            size_t o = (size_t)m->ss_order[e];
            pos += (o + L - 1) / L * L;
            sp->nss += o;
        }
    }
    sp->mode_first[6] = sp->nentries;
    sp->first[sp->nentries] = pos;
    size_t ns = sp->nslot = pos;
    sp->coef = calloc((ns ? ns : 1) * MOOR_SS_NCOEF, sizeof *sp->coef);
    sp->zbuf = calloc(2 * (ns ? ns : 1), sizeof *sp->zbuf);
    if (!sp->coef || !sp->zbuf) {
        moor_ss_prop_free(sp);
        return hk_fail(err, HK_ENOMEM, "out of memory for the state-space model");
    }
    sp->z = sp->zbuf;
    sp->wide = moor_ss_wide_available();
    const double *A = m->ss_a;
    double q[3][36] = {{0}};
    for (int e = 0; e < 36; e++) {
        size_t o = (size_t)m->ss_order[e];
        double qe[3] = {0, 0, 0};
        if (o)
            entry_prop(sp, m, e, A, slot[e], dt, qe);
        for (int n = 0; n < 3; n++)
            q[n][e] = qe[n];
        A += o * o;
    }
    /* the stage-velocity terms of the outputs: stage 2 (dt/2) q0 v1; stage 3
     * (dt/4) q1 v1 + (dt/2) q0 v2; stage 4 (dt/4) q2 v1 + (dt/2) q1 v2 + dt q0 v3;
     * [term][j][i], zero for the entries without states */
    for (int e = 0; e < 36; e++) {
        int i = e / 6, j = e % 6;
        sp->s[0][j][i] = 0.5 * dt * q[0][e];
        sp->s[1][j][i] = 0.25 * dt * q[1][e];
        sp->s[2][j][i] = 0.5 * dt * q[0][e];
        sp->s[3][j][i] = 0.25 * dt * q[2][e];
        sp->s[4][j][i] = 0.5 * dt * q[1][e];
        sp->s[5][j][i] = dt * q[0][e];
    }
    return HK_OK;
}

void moor_ss_outputs(const moor_ss_prop *sp, const moor_model *m, double y[4][6])
{
    (void)m;
    memcpy(y, sp->y, sizeof sp->y);
}
