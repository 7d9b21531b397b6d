/* The update of the state-space states at the end of an RK4 step, with
 * the next step's stage outputs (ssprop.c has the method, moor_internal.h
 * the layout).  Apart from ssprop.c because it is compiled for speed
 * (lib/moor/CMakeLists.txt: -O3, no contraction into fused multiply-adds).
 *
 * A block of MOOR_SS_LANES slots is updated as
 *   z'[r] = R_rr z[r] + R_r,r^1 z[r ^ 1] + (p1 u1 + p2 u2 + p3 u3 + p4 u4)[r]
 * (u_s the stage velocities of the entry's mode j), and the outputs of
 * mode i gather g_s[r] z'[r] in one partial sum per lane over the blocks
 * of the mode's entries, the lanes summed at the end as (l0 + l1) +
 * (l2 + l3).  Every lane's arithmetic is the same whether the lanes run in
 * 128-bit vectors, 256-bit vectors (where the processor has AVX, chosen
 * at run time) or one at a time (other compilers, or MOOR_SS_SCALAR
 * defined): the same numbers. */
#include <string.h>

#include "moor.h"
#include "moor_internal.h"

#define L MOOR_SS_LANES
#define NC MOOR_SS_NCOEF

#if defined(__GNUC__) && defined(__SSE2__) && !defined(MOOR_SS_SCALAR)
#define SS_VECTORS 1
/* unaligned, aliasing the doubles they are loaded from */
typedef double v2d __attribute__((vector_size(16), aligned(8), may_alias));
#if defined(__x86_64__) || defined(__i386__)
#define SS_WIDE 1
typedef double v4d __attribute__((vector_size(32), aligned(8), may_alias));
#endif
#endif

int moor_ss_wide_available(void)
{
#ifdef SS_WIDE
    return __builtin_cpu_supports("avx") ? 1 : 0;
#else
    return 0;
#endif
}

#ifdef SS_WIDE
__attribute__((target("avx"))) static void advance_wide(moor_ss_prop *sp,
                                                        const double *const v[4],
                                                        double *restrict zn,
                                                        double y[4][6])
{
    const double *restrict z = sp->z;
    for (int i = 0; i < 6; i++) {
        v4d a[4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
        for (int k = sp->mode_first[i]; k < sp->mode_first[i + 1]; k++) {
            int j = sp->entry_j[k];
            double w1 = v[0][j], w2 = v[1][j], w3 = v[2][j], w4 = v[3][j];
            v4d u1 = {w1, w1, w1, w1}, u2 = {w2, w2, w2, w2}, u3 = {w3, w3, w3, w3},
                u4 = {w4, w4, w4, w4};
            for (size_t r = sp->first[k]; r < sp->first[k + 1]; r += L) {
                const double *c = sp->coef + r * NC;
                v4d zr = *(const v4d *)(z + r), zs = __builtin_shufflevector(zr, zr, 1, 0, 3, 2);
                v4d zq = *(const v4d *)c * zr + *(const v4d *)(c + L) * zs +
                         (*(const v4d *)(c + 2 * L) * u1 + *(const v4d *)(c + 3 * L) * u2 +
                          *(const v4d *)(c + 4 * L) * u3 + *(const v4d *)(c + 5 * L) * u4);
                *(v4d *)(zn + r) = zq;
                for (int s = 0; s < 4; s++)
                    a[s] += *(const v4d *)(c + (size_t)(6 + s) * L) * zq;
            }
        }
        for (int s = 0; s < 4; s++)
            y[s][i] = (a[s][0] + a[s][1]) + (a[s][2] + a[s][3]);
    }
}
#endif

#ifdef SS_VECTORS
/* The lanes as two halves of 128 bits. */
static void advance_lanes(moor_ss_prop *sp, const double *const v[4], double *restrict zn,
                          double y[4][6])
{
    const double *restrict z = sp->z;
    for (int i = 0; i < 6; i++) {
        v2d a[4][2] = {{{0, 0}, {0, 0}}, {{0, 0}, {0, 0}}, {{0, 0}, {0, 0}}, {{0, 0}, {0, 0}}};
        for (int k = sp->mode_first[i]; k < sp->mode_first[i + 1]; k++) {
            int j = sp->entry_j[k];
            v2d u1 = {v[0][j], v[0][j]}, u2 = {v[1][j], v[1][j]}, u3 = {v[2][j], v[2][j]},
                u4 = {v[3][j], v[3][j]};
            for (size_t r = sp->first[k]; r < sp->first[k + 1]; r += L) {
                const double *c = sp->coef + r * NC;
                for (int h = 0; h < 2; h++, c += 2) {
                    size_t q = r + 2 * (size_t)h;
                    v2d zr = *(const v2d *)(z + q), zs = __builtin_shufflevector(zr, zr, 1, 0);
                    v2d zq = *(const v2d *)c * zr + *(const v2d *)(c + L) * zs +
                             (*(const v2d *)(c + 2 * L) * u1 + *(const v2d *)(c + 3 * L) * u2 +
                              *(const v2d *)(c + 4 * L) * u3 + *(const v2d *)(c + 5 * L) * u4);
                    *(v2d *)(zn + q) = zq;
                    for (int s = 0; s < 4; s++)
                        a[s][h] += *(const v2d *)(c + (size_t)(6 + s) * L) * zq;
                }
            }
        }
        for (int s = 0; s < 4; s++)
            y[s][i] = (a[s][0][0] + a[s][0][1]) + (a[s][1][0] + a[s][1][1]);
    }
}
#else
/* The lanes one at a time. */
static void advance_lanes(moor_ss_prop *sp, const double *const v[4], double *restrict zn,
                          double y[4][6])
{
    const double *restrict z = sp->z;
    for (int i = 0; i < 6; i++) {
        double a[4][L] = {{0}};
        for (int k = sp->mode_first[i]; k < sp->mode_first[i + 1]; k++) {
            int j = sp->entry_j[k];
            double u1 = v[0][j], u2 = v[1][j], u3 = v[2][j], u4 = v[3][j];
            for (size_t r = sp->first[k]; r < sp->first[k + 1]; r += L) {
                const double *c = sp->coef + r * NC;
                for (size_t l = 0; l < L; l++) {
                    double zq = c[l] * z[r + l] + c[L + l] * z[(r + l) ^ 1] +
                                (c[2 * L + l] * u1 + c[3 * L + l] * u2 + c[4 * L + l] * u3 +
                                 c[5 * L + l] * u4);
                    zn[r + l] = zq;
                    for (int s = 0; s < 4; s++)
                        a[s][l] += c[(size_t)(6 + s) * L + l] * zq;
                }
            }
        }
        for (int s = 0; s < 4; s++)
            y[s][i] = (a[s][0] + a[s][1]) + (a[s][2] + a[s][3]);
    }
}
#endif

void moor_ss_stage(const moor_ss_prop *sp, int stage, const double *const v[3], double y[6])
{
    /* stage 2: s[0] v1; stage 3: s[1] v1 + s[2] v2; stage 4: s[3] v1 + s[4] v2 + s[5] v3,
     * added over j in order (zero where the entry has no states) */
    double acc[6];
    memcpy(acc, y, sizeof acc);
    if (stage == 2) {
        for (int j = 0; j < 6; j++)
            for (int i = 0; i < 6; i++)
                acc[i] += sp->s[0][j][i] * v[0][j];
    } else if (stage == 3) {
        for (int j = 0; j < 6; j++)
            for (int i = 0; i < 6; i++)
                acc[i] += sp->s[1][j][i] * v[0][j] + sp->s[2][j][i] * v[1][j];
    } else if (stage == 4) {
        for (int j = 0; j < 6; j++)
            for (int i = 0; i < 6; i++)
                acc[i] += sp->s[3][j][i] * v[0][j] + sp->s[4][j][i] * v[1][j] +
                          sp->s[5][j][i] * v[2][j];
    }
    memcpy(y, acc, sizeof acc);
}

void moor_ss_advance(moor_ss_prop *sp, const double *const v[4])
{
    double *zn = sp->z == sp->zbuf ? sp->zbuf + sp->nslot : sp->zbuf;
#ifdef SS_WIDE
    if (sp->wide)
        advance_wide(sp, v, zn, sp->y);
    else
#endif
        advance_lanes(sp, v, zn, sp->y);
    sp->z = zn;
}
