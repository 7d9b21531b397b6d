/* records.c -- a mesh as HDB records (mesh/vertices, mesh/panels, mesh/symmetry). */
#include <string.h>

#include "mesh_internal.h"

static int put(hdb_set *set, hdb_record *rec, const char *units, const char *desc,
               const char *source, hk_error *err)
{
    int rc = hdb_record_describe(rec, units, desc, err);
    if (!rc && source)
        rc = hdb_record_set_attr(rec, "source", source, err);
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    return hdb_set_put(set, rec, err);
}

int hk_mesh_put_records(hdb_set *set, const hk_mesh *mesh, const char *source,
                        hk_error *err)
{
    hdb_record *rec;
    uint64_t dv[2] = {mesh->nv, 3}, dp[2] = {mesh->np, 4}, ds[1] = {2};
    int rc = hdb_record_new(&rec, "mesh/vertices", HDB_F64, 2, dv, err);
    if (rc)
        return rc;
    memcpy(rec->data, mesh->v, mesh->nv * 3 * sizeof *mesh->v);
    rc = put(set, rec, "m", "panel vertices, earth-fixed at rest", source, err);
    if (rc || (rc = hdb_record_new(&rec, "mesh/panels", HDB_I64, 2, dp, err)))
        return rc;
    memcpy(rec->data, mesh->p, mesh->np * 4 * sizeof *mesh->p);
    rc = put(set, rec, "1",
             "vertex indices (0-based) of each panel, counter-clockwise seen from the fluid; "
             "-1 as the fourth index: a triangle", source, err);
    if (rc || (rc = hdb_record_new(&rec, "mesh/symmetry", HDB_I64, 1, ds, err)))
        return rc;
    ((int64_t *)rec->data)[0] = mesh->isx;
    ((int64_t *)rec->data)[1] = mesh->isy;
    return put(set, rec, "1",
               "ISX ISY: 1 when the panels are half the body and its mirror image about "
               "x = 0 (y = 0) is the other half", source, err);
}
