/* set.c -- hdb_set: an ordered, name-unique collection of records in memory. */
#include "hdb.h"

#include <stdlib.h>
#include <string.h>

int hdb_set_new(hdb_set **out, hk_error *err)
{
    *out = calloc(1, sizeof **out);
    if (!*out)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    return HK_OK;
}

void hdb_set_free(hdb_set *set)
{
    if (!set)
        return;
    for (size_t i = 0; i < set->n; i++)
        hdb_record_free(set->recs[i]);
    free(set->recs);
    free(set);
}

static size_t find_index(const hdb_set *set, const char *name)
{
    for (size_t i = 0; i < set->n; i++)
        if (strcmp(set->recs[i]->name, name) == 0)
            return i;
    return set->n;
}

hdb_record *hdb_set_find(const hdb_set *set, const char *name)
{
    size_t i = find_index(set, name);
    return i < set->n ? set->recs[i] : NULL;
}

int hdb_set_put(hdb_set *set, hdb_record *rec, hk_error *err)
{
    size_t i = find_index(set, rec->name);
    if (i < set->n) {
        hdb_record_free(set->recs[i]);
        set->recs[i] = rec;
        return HK_OK;
    }
    if (set->n == set->cap) {
        size_t cap = set->cap ? 2 * set->cap : 16;
        hdb_record **r = realloc(set->recs, cap * sizeof *r);
        if (!r) {
            hdb_record_free(rec);
            return hk_fail(err, HK_ENOMEM, "out of memory");
        }
        set->recs = r;
        set->cap = cap;
    }
    set->recs[set->n++] = rec;
    return HK_OK;
}

hdb_record *hdb_set_take(hdb_set *set, const char *name)
{
    size_t i = find_index(set, name);
    if (i == set->n)
        return NULL;
    hdb_record *rec = set->recs[i];
    memmove(set->recs + i, set->recs + i + 1, (set->n - i - 1) * sizeof *set->recs);
    set->n--;
    return rec;
}

int hdb_set_remove(hdb_set *set, const char *name)
{
    hdb_record *rec = hdb_set_take(set, name);
    if (!rec)
        return 0;
    hdb_record_free(rec);
    return 1;
}

int hdb_set_get(const hdb_set *set, const char *name, hdb_type type, int ndims,
                const hdb_record **out, hk_error *err)
{
    const hdb_record *rec = hdb_set_find(set, name);
    *out = NULL;
    if (!rec)
        return hk_fail(err, HK_ENOTFOUND, "record '%s' is missing", name);
    if (rec->type != type)
        return hk_fail(err, HK_EINVAL, "record '%s' is %s, expected %s", name,
                       hdb_type_name(rec->type), hdb_type_name(type));
    if (ndims >= 0 && rec->ndims != ndims)
        return hk_fail(err, HK_EINVAL, "record '%s' has %d dimensions, expected %d", name,
                       rec->ndims, ndims);
    *out = rec;
    return HK_OK;
}

int hdb_set_get_scalar(const hdb_set *set, const char *name, double *value, hk_error *err)
{
    const hdb_record *rec;
    int rc = hdb_set_get(set, name, HDB_F64, 0, &rec, err);
    if (rc)
        return rc;
    *value = *(const double *)rec->data;
    return HK_OK;
}

uint64_t hdb_history_count(const hdb_set *set)
{
    uint64_t n = 0;
    for (size_t i = 0; i < set->n; i++)
        if (strncmp(set->recs[i]->name, "history/", 8) == 0)
            n++;
    return n;
}
