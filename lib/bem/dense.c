/* dense.c -- the dense solves of the panel equations (bem_internal.h).
 *
 * The matrices are factorised in single precision (LAPACK's cgetrf, twice
 * as fast as zgetrf) and the solution is refined in double: residuals with
 * the double-precision matrix, each correction through the single-precision
 * factors.  For the square system that is the classical iterative
 * refinement (each step gains about -log10(kappa eps_single) digits); for
 * the least-squares system of the lid it is the corrected semi-normal
 * equations, A^H A dx = A^H (b - A x) with A^H A factorised through the LU
 * of A (Peters and Wilkinson, below; Bjorck 1996, sec. 2.5 and 6.6), which
 * gain about -log10(kappa^2 eps_single) digits a step.  The refinement stops when the
 * last correction of every column is below REFINE_TOL of the column's
 * largest entry; when it does not get there in REFINE_STEPS steps (a matrix
 * too ill-conditioned for single precision) the system is solved again in
 * double precision.  Either way the solution agrees with the
 * double-precision one to about REFINE_TOL times the condition number
 * (share/doc/bem.md, "Speed").  The solves of the refinement steps call
 * LAPACKE's _work forms, which skip its scan of the factors for NaN (the
 * matrices were scanned when they were factorised).
 */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bem_internal.h"

/* OpenBLAS's thread count, by weak reference: NULL with another BLAS */
extern void openblas_set_num_threads(int) __attribute__((weak));
extern int openblas_get_num_threads(void) __attribute__((weak));

int bem_blas_threads(int n)
{
    if (!openblas_set_num_threads || !openblas_get_num_threads)
        return 0;
    int old = openblas_get_num_threads();
    if (n > 0)
        openblas_set_num_threads(n);
    return old;
}

#define REFINE_TOL 1e-11
enum { REFINE_STEPS = 12 };

/* max |v_i| of each of the ncol columns of v (leading dimension ld), rows 0..n) */
static double column_max(const double complex *v, size_t n, size_t ld, size_t col)
{
    double m = 0;
    for (size_t i = 0; i < n; i++)
        m = fmax(m, cabs(v[i + col * ld]));
    return m;
}

/* 1 when every column's correction d is below REFINE_TOL of its x */
static int converged(const double complex *x, const double complex *d, size_t n, size_t ncol)
{
    for (size_t c = 0; c < ncol; c++)
        if (!(column_max(d, n, n, c) <= REFINE_TOL * column_max(x, n, n, c)))
            return 0;
    return 1;
}

/* a rounded to single precision, and its 1-norm (the largest column sum
 * of |a_ij|) from the same pass over the memory */
static double to_single_norm1(const double complex *a, size_t n, size_t lda, float complex *out)
{
    double norm = 0;
    for (size_t c = 0; c < n; c++) {
        double sum = 0;
        for (size_t i = 0; i < n; i++) {
            double complex v = a[i + c * lda];
            double re = creal(v), im = cimag(v);
            sum += sqrt(re * re + im * im);
            out[i + c * n] = (float complex)v;
        }
        norm = sum > norm || sum != sum ? sum : norm;
    }
    return norm;
}

static void to_single(const double complex *a, size_t n, size_t ncol, size_t lda,
                      float complex *out)
{
    for (size_t c = 0; c < ncol; c++)
        for (size_t i = 0; i < n; i++)
            out[i + c * n] = (float complex)a[i + c * lda];
}

/* r = b - a x: r, x n-row (or m-row for r) blocks of ncol columns */
static void residual(size_t rows, size_t n, size_t ncol, const double complex *a, size_t lda,
                     const double complex *b, size_t ldb, const double complex *x,
                     double complex *r)
{
    const double complex one = 1, minus = -1;
    for (size_t c = 0; c < ncol; c++)
        memcpy(r + c * rows, b + c * ldb, rows * sizeof *r);
    cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)rows, (int)ncol, (int)n, &minus,
                a, (int)lda, x, (int)n, &one, r, (int)rows);
}

/* kept from one solve to the next: allocating (and first touching) some
 * 100 MB per frequency costs more than it seems */
struct bem_dense_work {
    size_t m, n, ncol;           /* the largest sizes it serves */
    float complex *af, *rf;      /* m x n; m x ncol */
    double complex *x, *r, *g;   /* n x ncol; m x ncol; n x ncol */
    lapack_int *ipiv;
    float complex *gram, *t;     /* (m - n)^2; (m - n) x ncol */
};
typedef struct bem_dense_work work;

void bem_dense_work_free(bem_dense_work *w)
{
    if (!w)
        return;
    free(w->af);
    free(w->rf);
    free(w->x);
    free(w->r);
    free(w->g);
    free(w->ipiv);
    free(w->gram);
    free(w->t);
    free(w);
}

int bem_dense_work_new(size_t m, size_t n, size_t ncol, bem_dense_work **out, hk_error *err)
{
    *out = NULL;
    work *w = calloc(1, sizeof *w);
    if (!w)
        return hk_fail(err, HK_ENOMEM, "out of memory for the solver's workspace");
    size_t nl = m > n ? m - n : 1, nc = ncol ? ncol : 1;
    w->m = m;
    w->n = n;
    w->ncol = nc;
    w->af = malloc(m * n * sizeof *w->af);
    w->rf = malloc(m * nc * sizeof *w->rf);
    w->x = malloc(n * nc * sizeof *w->x);
    w->r = malloc(m * nc * sizeof *w->r);
    w->g = malloc(n * nc * sizeof *w->g);
    w->ipiv = malloc(n * sizeof *w->ipiv);
    w->gram = malloc(nl * nl * sizeof *w->gram);
    w->t = malloc(nl * nc * sizeof *w->t);
    if (!w->af || !w->rf || !w->x || !w->r || !w->g || !w->ipiv || !w->gram || !w->t) {
        bem_dense_work_free(w);
        return hk_fail(err, HK_ENOMEM, "out of memory for the single-precision factors of "
                       "%zu x %zu", m, n);
    }
    *out = w;
    return HK_OK;
}

static int work_fits(const work *w, size_t m, size_t n, size_t ncol, hk_error *err)
{
    if (m <= w->m && n == w->n && ncol <= w->ncol)
        return HK_OK;
    return hk_fail(err, HK_EINVAL, "a %zu x %zu system with %zu right-hand sides does not fit "
                   "the workspace of %zu x %zu and %zu", m, n, ncol, w->m, w->n, w->ncol);
}

/* x += d (single) */
static void add_single(double complex *x, const float complex *d, size_t count)
{
    for (size_t i = 0; i < count; i++)
        x[i] += (double complex)d[i];
}

/* ---- square systems ------------------------------------------------------------- */

/* The refinement with the LU in w->af; 1 when it converged (x in w->x). */
static int refine_lu(size_t n, size_t ncol, const double complex *a, size_t lda,
                     const double complex *b, size_t ldb, work *w)
{
    to_single(b, n, ncol, ldb, w->rf);
    if (LAPACKE_cgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)n, (lapack_int)ncol, w->af,
                       (lapack_int)n, w->ipiv, w->rf, (lapack_int)n))
        return 0;
    for (size_t i = 0; i < n * ncol; i++)
        w->x[i] = (double complex)w->rf[i];
    for (int step = 0; step < REFINE_STEPS; step++) {
        residual(n, n, ncol, a, lda, b, ldb, w->x, w->r);
        to_single(w->r, n, ncol, n, w->rf);
        if (LAPACKE_cgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)n, (lapack_int)ncol, w->af,
                           (lapack_int)n, w->ipiv, w->rf, (lapack_int)n))
            return 0;
        for (size_t i = 0; i < n * ncol; i++)
            w->g[i] = (double complex)w->rf[i];
        add_single(w->x, w->rf, n * ncol);
        if (converged(w->x, w->g, n, ncol))
            return 1;
    }
    return 0;
}

int bem_dense_lu(size_t n, size_t ncol, double complex *a, size_t lda, double complex *b,
                 size_t ldb, bem_dense_work *ws, double *rcond, int *refined, hk_error *err)
{
    *rcond = 0;
    int rc = work_fits(ws, n, n, ncol, err);
    if (rc)
        return rc;
    work w = *ws;
    int ok = 0;
    double norm1 = to_single_norm1(a, n, lda, w.af);
    if (LAPACKE_cgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, w.af, (lapack_int)n,
                       w.ipiv) == 0) {
        float rc1 = 0;
        if (LAPACKE_cgecon(LAPACK_COL_MAJOR, '1', (lapack_int)n, w.af, (lapack_int)n,
                           (float)norm1, &rc1) != 0)
            rc1 = 0;
        *rcond = rc1;
        ok = ncol == 0 || refine_lu(n, ncol, a, lda, b, ldb, &w);
    }
    if (ok) {
        for (size_t c = 0; c < ncol; c++)
            memcpy(b + c * ldb, w.x + c * n, n * sizeof *b);
        *refined = 1;
        return HK_OK;
    }
    /* double precision: a is overwritten by its factors */
    *refined = 0;
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    if (!ipiv)
        return hk_fail(err, HK_ENOMEM, "out of memory for the pivots");
    lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, a,
                                     (lapack_int)lda, ipiv);
    if (info) {
        free(ipiv);
        return hk_fail(err, HK_EINVAL, "LU factorisation (zgetrf) failed (info %d)%s",
                       (int)info, info > 0 ? ": the system is singular" : "");
    }
    *rcond = bem_lu_rcond(n, a, lda, norm1);
    info = ncol ? LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, (lapack_int)ncol, a,
                                 (lapack_int)lda, ipiv, b, (lapack_int)ldb)
                : 0;
    free(ipiv);
    if (info)
        return hk_fail(err, HK_EINVAL, "solve (zgetrs) failed (info %d)", (int)info);
    return HK_OK;
}

/* ---- least squares ------------------------------------------------------------------ */

/* Peters and Wilkinson's least squares: the LU with partial pivoting of
 * the tall matrix, P A = [L1; L2] U (L1 unit lower triangular n x n, L2 the
 * nl = m - n rows below), costs about an n x n LU plus nl n^2, where a QR
 * costs twice an LU.  Then A^H A = U^H L1^H (I + C^H C) L1 U with C = L2
 * L1^-1, and (I + C^H C)^-1 = I - C^H (I + C C^H)^-1 C (Woodbury) needs
 * only the Cholesky factor of the nl x nl matrix I + C C^H.  The solution
 * comes from the semi-normal equations A^H A x = A^H b, refined with the
 * residuals in double (the corrected semi-normal equations). */
typedef struct lsq_factors {
    size_t m, n, nl;
    float complex *lu;     /* m x n: L1, U on top, C = L2 L1^-1 below */
    float complex *gram;   /* nl x nl: Cholesky factor of I + C C^H */
    float complex *t;      /* nl x ncol */
} lsq_factors;

static int lsq_factor(lsq_factors *f, lapack_int *ipiv)
{
    size_t m = f->m, n = f->n, nl = f->nl;
    if (LAPACKE_cgetrf(LAPACK_COL_MAJOR, (lapack_int)m, (lapack_int)n, f->lu, (lapack_int)m,
                       ipiv))
        return -1;
    const float complex one = 1;
    cblas_ctrsm(CblasColMajor, CblasRight, CblasLower, CblasNoTrans, CblasUnit, (int)nl, (int)n,
                &one, f->lu, (int)m, f->lu + n, (int)m);
    cblas_cherk(CblasColMajor, CblasLower, CblasNoTrans, (int)nl, (int)n, 1.0f, f->lu + n,
                (int)m, 0.0f, f->gram, (int)nl);
    for (size_t i = 0; i < nl; i++)
        f->gram[i + i * nl] += 1.0f;
    return LAPACKE_cpotrf(LAPACK_COL_MAJOR, 'L', (lapack_int)nl, f->gram, (lapack_int)nl) ? -1 : 0;
}

/* v = (A^H A)^-1 v for the n x ncol block v, in single precision */
static int lsq_apply(const lsq_factors *f, size_t ncol, float complex *v)
{
    lapack_int m = (lapack_int)f->m, n = (lapack_int)f->n, nl = (lapack_int)f->nl;
    lapack_int nc = (lapack_int)ncol;
    const float complex one = 1, zero = 0, minus = -1;
    if (LAPACKE_ctrtrs_work(LAPACK_COL_MAJOR, 'U', 'C', 'N', n, nc, f->lu, m, v, n) ||
        LAPACKE_ctrtrs_work(LAPACK_COL_MAJOR, 'L', 'C', 'U', n, nc, f->lu, m, v, n))
        return -1;
    cblas_cgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nl, nc, n, &one, f->lu + f->n, m, v, n,
                &zero, f->t, nl);
    if (LAPACKE_cpotrs_work(LAPACK_COL_MAJOR, 'L', nl, nc, f->gram, nl, f->t, nl))
        return -1;
    cblas_cgemm(CblasColMajor, CblasConjTrans, CblasNoTrans, n, nc, nl, &minus, f->lu + f->n, m,
                f->t, nl, &one, v, n);
    if (LAPACKE_ctrtrs_work(LAPACK_COL_MAJOR, 'L', 'N', 'U', n, nc, f->lu, m, v, n) ||
        LAPACKE_ctrtrs_work(LAPACK_COL_MAJOR, 'U', 'N', 'N', n, nc, f->lu, m, v, n))
        return -1;
    return 0;
}

/* The least-squares solution of the factored system in single precision:
 * v (m x ncol, leading dimension m) becomes c = P v, and with y = U x,
 * z = L1 y the problem is min |z - c1|^2 + |C z - c2|^2, so
 * z = (I + C^H C)^-1 (c1 + C^H c2) (Woodbury as in lsq_apply) and
 * x = U^-1 L1^-1 z, left in v's first n rows.  Its error is about
 * kappa eps_single, plus kappa^2 eps_single |r| / |A| |x| for a residual r
 * that is not small: the start of the refinement, no better. */
static int lsq_direct(const lsq_factors *f, const lapack_int *ipiv, size_t ncol, float complex *v)
{
    lapack_int m = (lapack_int)f->m, n = (lapack_int)f->n, nl = (lapack_int)f->nl;
    lapack_int nc = (lapack_int)ncol;
    const float complex one = 1, zero = 0, minus = -1;
    const float complex *C = f->lu + f->n;
    if (LAPACKE_claswp_work(LAPACK_COL_MAJOR, nc, v, m, 1, n, ipiv, 1))
        return -1;
    cblas_cgemm(CblasColMajor, CblasConjTrans, CblasNoTrans, n, nc, nl, &one, C, m, v + f->n, m,
                &one, v, m);
    cblas_cgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nl, nc, n, &one, C, m, v, m, &zero,
                f->t, nl);
    if (LAPACKE_cpotrs_work(LAPACK_COL_MAJOR, 'L', nl, nc, f->gram, nl, f->t, nl))
        return -1;
    cblas_cgemm(CblasColMajor, CblasConjTrans, CblasNoTrans, n, nc, nl, &minus, C, m, f->t, nl,
                &one, v, m);
    if (LAPACKE_ctrtrs_work(LAPACK_COL_MAJOR, 'L', 'N', 'U', n, nc, f->lu, m, v, m) ||
        LAPACKE_ctrtrs_work(LAPACK_COL_MAJOR, 'U', 'N', 'N', n, nc, f->lu, m, v, m))
        return -1;
    return 0;
}

/* x from lsq_direct, refined by the corrected semi-normal equations; 1
 * when it converged */
static int refine_lsq(const lsq_factors *f, size_t ncol, const double complex *a, size_t lda,
                      const double complex *b, size_t ldb, work *w)
{
    size_t m = f->m, n = f->n;
    const double complex one = 1, zero = 0;
    to_single(b, m, ncol, ldb, w->rf);
    if (lsq_direct(f, w->ipiv, ncol, w->rf))
        return 0;
    for (size_t c = 0; c < ncol; c++)
        for (size_t i = 0; i < n; i++)
            w->x[i + c * n] = (double complex)w->rf[i + c * m];
    for (int step = 0; step < REFINE_STEPS; step++) {
        residual(m, n, ncol, a, lda, b, ldb, w->x, w->r);
        cblas_zgemm(CblasColMajor, CblasConjTrans, CblasNoTrans, (int)n, (int)ncol, (int)m, &one,
                    a, (int)lda, w->r, (int)m, &zero, w->g, (int)n);
        to_single(w->g, n, ncol, n, w->rf);
        if (lsq_apply(f, ncol, w->rf))
            return 0;
        for (size_t i = 0; i < n * ncol; i++)
            w->g[i] = (double complex)w->rf[i];
        add_single(w->x, w->rf, n * ncol);
        if (converged(w->x, w->g, n, ncol))
            return 1;
    }
    return 0;
}

int bem_dense_lsq(size_t m, size_t n, size_t ncol, double complex *a, size_t lda,
                  double complex *b, size_t ldb, bem_dense_work *ws, double *rcond, int *refined,
                  hk_error *err)
{
    if (m == n) /* no extra rows: a square system */
        return bem_dense_lu(n, ncol, a, lda, b, ldb, ws, rcond, refined, err);
    *rcond = 0;
    int rc = work_fits(ws, m, n, ncol, err);
    if (rc)
        return rc;
    work w = *ws;
    lsq_factors f = {m, n, m - n, w.af, w.gram, w.t};
    int ok = 0;
    to_single(a, m, n, lda, w.af);
    if (lsq_factor(&f, w.ipiv) == 0) {
        /* the condition of U stands for that of a: P a = [L1; L2] U with
         * unit L1 and entries of L2 at most 1 in size */
        float rc1 = 0;
        if (LAPACKE_ctrcon(LAPACK_COL_MAJOR, '1', 'U', 'N', (lapack_int)n, w.af, (lapack_int)m,
                           &rc1) != 0)
            rc1 = 0;
        *rcond = rc1;
        ok = rc1 > 0 && (ncol == 0 || refine_lsq(&f, ncol, a, lda, b, ldb, &w));
    }
    if (ok) {
        for (size_t c = 0; c < ncol; c++)
            memcpy(b + c * ldb, w.x + c * n, n * sizeof *b);
        *refined = 1;
        return HK_OK;
    }
    *refined = 0;
    if (ncol == 0)
        return HK_OK;
    lapack_int info = LAPACKE_zgels(LAPACK_COL_MAJOR, 'N', (lapack_int)m, (lapack_int)n,
                                    (lapack_int)ncol, a, (lapack_int)lda, b, (lapack_int)ldb);
    if (info)
        return hk_fail(err, HK_EINVAL, "least-squares solve (zgels) failed (info %d)%s",
                       (int)info, info > 0 ? ": the system is singular" : "");
    *rcond = bem_qr_rcond(n, a, lda);
    return HK_OK;
}
