/* condition.c -- the reciprocal condition numbers of the systems bem_solve
 * factorises (bem_internal.h): a system near singular (an irregular
 * frequency without the lid, a badly made mesh) gives numbers that look
 * like any others, so the estimate goes with the results. */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bem_internal.h"

double bem_norm1(size_t n, const double complex *a, size_t ld)
{
    return LAPACKE_zlange(LAPACK_COL_MAJOR, '1', (lapack_int)n, (lapack_int)n, a,
                          (lapack_int)ld);
}

double bem_lu_rcond(size_t n, const double complex *lu, size_t ld, double norm1)
{
    double rcond = 0;
    if (LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', (lapack_int)n, lu, (lapack_int)ld, norm1,
                       &rcond))
        return 0;
    return rcond;
}

double bem_qr_rcond(size_t n, const double complex *qr, size_t ld)
{
    double rcond = 0;
    if (LAPACKE_ztrcon(LAPACK_COL_MAJOR, '1', 'U', 'N', (lapack_int)n, qr, (lapack_int)ld,
                       &rcond))
        return 0;
    return rcond;
}

int bem_note_rcond(bem_results *res, double omega, size_t iw, int cls, double rcond,
                   hk_error *err)
{
    double *slot;
    if (omega == 0) {
        slot = &res->rcond_zero;
    } else if (isinf(omega)) {
        slot = &res->rcond_inf;
    } else {
        if (!res->rcond && !(res->rcond = calloc(res->nw ? res->nw : 1, sizeof *res->rcond)))
            return hk_fail(err, HK_ENOMEM, "out of memory for the condition numbers");
        slot = res->rcond + iw;
    }
    /* the worst of the symmetry classes */
    *slot = cls == 0 ? rcond : fmin(*slot, rcond);
    return HK_OK;
}

int bem_put_rcond_record(hdb_set *set, const bem_results *res, hk_error *err)
{
    if (!res->rcond || !res->nw)
        return HK_OK;
    uint64_t dims[1] = {res->nw};
    hdb_record *rec;
    int rc = hdb_record_new(&rec, "bem/rcond", HDB_F64, 1, dims, err);
    if (rc)
        return rc;
    for (size_t w = 0; w < res->nw; w++)
        ((double *)rec->data)[w] = res->rcond[w];
    rc = hdb_record_describe(rec, "1", "reciprocal condition number (1-norm estimate) of "
                             "the worst system at each hydro/omega; near 0: ill-conditioned",
                             err);
    if (!rc)
        rc = hdb_record_set_attr(rec, "source", "bem", err);
    char buf[64];
    if (!rc && (res->has_limits & BEM_LIMIT_ZERO)) {
        snprintf(buf, sizeof buf, "%.6g", res->rcond_zero);
        rc = hdb_record_set_attr(rec, "rcond_zero", buf, err);
    }
    if (!rc && (res->has_limits & BEM_LIMIT_INF)) {
        snprintf(buf, sizeof buf, "%.6g", res->rcond_inf);
        rc = hdb_record_set_attr(rec, "rcond_inf", buf, err);
    }
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    return hdb_set_put(set, rec, err);
}
