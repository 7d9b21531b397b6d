/* record.c -- hdb_record: construction, attributes, names; hk_error helpers. */
#define _DEFAULT_SOURCE   /* madvise */
#include "hdb.h"
#include "hdb_internal.h"

#include <sys/mman.h>
#include <unistd.h>

#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int hk_fail(hk_error *err, int code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return code;
}

int hk_fail_prefix(hk_error *err, int code, const char *fmt, ...)
{
    if (err) {
        char old[HK_ERROR_MAX];
        memcpy(old, err->msg, sizeof old);
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        size_t used = n < 0 ? 0 : (size_t)n;
        if (used + 2 < sizeof err->msg) {
            memcpy(err->msg + used, ": ", 3);
            size_t room = sizeof err->msg - used - 2;
            size_t olen = strnlen(old, sizeof old - 1);
            if (olen >= room)
                olen = room - 1;
            memcpy(err->msg + used + 2, old, olen);
            err->msg[used + 2 + olen] = 0;
        }
    }
    return code;
}

const char *hdb_type_name(int type)
{
    switch (type) {
    case HDB_F64: return "f64";
    case HDB_C128: return "c128";
    case HDB_I64: return "i64";
    case HDB_TEXT: return "text";
    default: return NULL;
    }
}

size_t hdb_type_size(int type)
{
    switch (type) {
    case HDB_F64: return 8;
    case HDB_C128: return 16;
    case HDB_I64: return 8;
    case HDB_TEXT: return 1;
    default: return 0;
    }
}

static int is_name_char(unsigned char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
           (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '+' || c == '-';
}

int hdb_name_check(const char *name, hk_error *err)
{
    size_t len = name ? strlen(name) : 0;
    if (len == 0 || len > HDB_MAX_NAME)
        return hk_fail(err, HK_EINVAL, "record name must be 1 to %d bytes long",
                       HDB_MAX_NAME);
    size_t seg = 0;
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)name[i];
        if (c == '/') {
            if (seg == 0)
                return hk_fail(err, HK_EINVAL, "record name '%s' has an empty segment", name);
            seg = 0;
        } else if (is_name_char(c)) {
            seg++;
        } else {
            return hk_fail(err, HK_EINVAL,
                           "record name '%s' has a character outside [A-Za-z0-9_.+-/]", name);
        }
    }
    if (seg == 0)
        return hk_fail(err, HK_EINVAL, "record name '%s' ends with '/'", name);
    return HK_OK;
}

/* Element count with overflow check; returns 0 on success, -1 on overflow. */
static int count_elements(int ndims, const uint64_t *dims, uint64_t *count)
{
    uint64_t n = 1;
    for (int i = 0; i < ndims; i++) {
        if (dims[i] != 0 && n > UINT64_MAX / dims[i])
            return -1;
        n *= dims[i];
    }
    *count = n;
    return 0;
}

uint64_t hdb_record_count(const hdb_record *rec)
{
    uint64_t n = 0;
    if (count_elements(rec->ndims, rec->dims, &n) != 0)
        return 0;
    return n;
}

#define HUGE_ALIGN ((size_t)2 << 20)

void *hk_alloc_big(size_t bytes, size_t huge_from)
{
    if (bytes < huge_from)
        return malloc(bytes ? bytes : 1);
    size_t size = (bytes + HUGE_ALIGN - 1) / HUGE_ALIGN * HUGE_ALIGN;
    void *p = NULL;
    if (size < bytes || posix_memalign(&p, HUGE_ALIGN, size) != 0)
        return NULL;
#ifdef MADV_HUGEPAGE
    madvise(p, size, MADV_HUGEPAGE);   /* a hint only */
#endif
    return p;
}

/* Payload memory.  Big payloads go to huge pages (hk_alloc_big): reading a
 * gigabyte into 4 KiB pages costs a quarter of a million page faults, which
 * dominates the read time.  +1 keeps text NUL-terminated and makes an empty
 * payload a valid pointer. */
#define HUGE_PAYLOAD ((size_t)2 << 20)

/* Payloads of PREFAULT bytes or more have their whole pages made present
 * in one call before they are written (MADV_POPULATE_WRITE, Linux 5.14;
 * elsewhere nothing): one page fault per 4 KiB page costs more than
 * reading the bytes where faults are slow. */
#define PREFAULT ((size_t)64 << 10)

static void prefault(unsigned char *p, size_t n)
{
#ifdef MADV_POPULATE_WRITE
    if (n < PREFAULT)
        return;
    long page = sysconf(_SC_PAGESIZE);
    if (page <= 0)
        return;
    uintptr_t a = ((uintptr_t)p + (uintptr_t)page - 1) / (uintptr_t)page * (uintptr_t)page;
    uintptr_t b = ((uintptr_t)p + n) / (uintptr_t)page * (uintptr_t)page;
    if (b > a)
        madvise((void *)a, b - a, MADV_POPULATE_WRITE);   /* a hint only */
#else
    (void)p;
    (void)n;
#endif
}

static void *payload_alloc(size_t nbytes, int zero)
{
    if (nbytes < HUGE_PAYLOAD && zero)
        return calloc(1, nbytes + 1);
    if (nbytes + 1 < nbytes)
        return NULL;
    unsigned char *p = hk_alloc_big(nbytes + 1, HUGE_PAYLOAD + 1);
    if (!p)
        return NULL;
    prefault(p, nbytes + 1);
    if (zero)
        memset(p, 0, nbytes + 1);
    else
        p[nbytes] = 0;
    return p;
}

int hdb_record_new(hdb_record **out, const char *name, hdb_type type, int ndims,
                   const uint64_t *dims, hk_error *err)
{
    return hdb_record_alloc(out, name, type, ndims, dims, 1, err);
}

int hdb_record_alloc(hdb_record **out, const char *name, hdb_type type, int ndims,
                     const uint64_t *dims, int zero, hk_error *err)
{
    *out = NULL;
    int rc = hdb_name_check(name, err);
    if (rc)
        return rc;
    size_t esize = hdb_type_size(type);
    if (esize == 0)
        return hk_fail(err, HK_EINVAL, "record '%s': unknown type code %d", name, (int)type);
    if (ndims < 0 || ndims > HDB_MAX_DIMS)
        return hk_fail(err, HK_EINVAL, "record '%s': %d dimensions (at most %d)", name,
                       ndims, HDB_MAX_DIMS);
    if (type == HDB_TEXT && ndims != 1)
        return hk_fail(err, HK_EINVAL, "record '%s': text needs exactly one dimension", name);
    uint64_t count;
    if (count_elements(ndims, dims, &count) != 0 || count > UINT64_MAX / esize ||
        count * esize > (uint64_t)SIZE_MAX - 1)
        return hk_fail(err, HK_EINVAL, "record '%s': dimensions overflow 64-bit sizes", name);

    hdb_record *rec = calloc(1, sizeof *rec);
    if (!rec)
        return hk_fail(err, HK_ENOMEM, "record '%s': out of memory", name);
    rec->name = strdup(name);
    rec->type = type;
    rec->ndims = ndims;
    for (int i = 0; i < ndims; i++)
        rec->dims[i] = dims[i];
    rec->nbytes = count * esize;
    rec->data = payload_alloc((size_t)rec->nbytes, zero);
    if (!rec->name || !rec->data) {
        hdb_record_free(rec);
        return hk_fail(err, HK_ENOMEM, "record '%s': out of memory for %llu bytes", name,
                       (unsigned long long)count * esize);
    }
    *out = rec;
    return HK_OK;
}

void hdb_record_free(hdb_record *rec)
{
    if (!rec)
        return;
    for (size_t i = 0; i < rec->nattrs; i++) {
        free(rec->attrs[i].key);
        free(rec->attrs[i].value);
    }
    free(rec->attrs);
    free(rec->name);
    free(rec->data);
    free(rec);
}

int hdb_record_clone(hdb_record **out, const hdb_record *src, hk_error *err)
{
    hdb_record *rec;
    int rc = hdb_record_new(&rec, src->name, src->type, src->ndims, src->dims, err);
    if (rc)
        return rc;
    memcpy(rec->data, src->data, (size_t)src->nbytes);
    for (size_t i = 0; i < src->nattrs; i++) {
        rc = hdb_record_set_attr(rec, src->attrs[i].key, src->attrs[i].value, err);
        if (rc) {
            hdb_record_free(rec);
            return rc;
        }
    }
    *out = rec;
    return HK_OK;
}

static int is_key_char(unsigned char c)
{
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

int hdb_record_set_attr(hdb_record *rec, const char *key, const char *value,
                        hk_error *err)
{
    size_t klen = strlen(key), vlen = strlen(value);
    if (klen == 0 || klen > HDB_MAX_ATTR_KEY)
        return hk_fail(err, HK_EINVAL, "record '%s': attribute key must be 1 to %d bytes",
                       rec->name, HDB_MAX_ATTR_KEY);
    for (size_t i = 0; i < klen; i++)
        if (!is_key_char((unsigned char)key[i]))
            return hk_fail(err, HK_EINVAL, "record '%s': attribute key '%s' is not [a-z0-9_]",
                           rec->name, key);
    if (vlen > HDB_MAX_ATTR_VALUE)
        return hk_fail(err, HK_EINVAL, "record '%s': attribute '%s' longer than %d bytes",
                       rec->name, key, HDB_MAX_ATTR_VALUE);
    char *v = strdup(value);
    if (!v)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    for (size_t i = 0; i < rec->nattrs; i++) {
        if (strcmp(rec->attrs[i].key, key) == 0) {
            free(rec->attrs[i].value);
            rec->attrs[i].value = v;
            return HK_OK;
        }
    }
    if (rec->nattrs >= HDB_MAX_ATTRS) {
        free(v);
        return hk_fail(err, HK_EINVAL, "record '%s': more than %d attributes", rec->name,
                       HDB_MAX_ATTRS);
    }
    hdb_attr *a = realloc(rec->attrs, (rec->nattrs + 1) * sizeof *a);
    char *k = strdup(key);
    if (!a || !k) {
        free(v);
        free(k);
        if (a)
            rec->attrs = a;
        return hk_fail(err, HK_ENOMEM, "out of memory");
    }
    rec->attrs = a;
    a[rec->nattrs].key = k;
    a[rec->nattrs].value = v;
    rec->nattrs++;
    return HK_OK;
}

const char *hdb_record_attr(const hdb_record *rec, const char *key)
{
    for (size_t i = 0; i < rec->nattrs; i++)
        if (strcmp(rec->attrs[i].key, key) == 0)
            return rec->attrs[i].value;
    return NULL;
}

int hdb_record_describe(hdb_record *rec, const char *units, const char *description,
                        hk_error *err)
{
    int rc = HK_OK;
    if (units)
        rc = hdb_record_set_attr(rec, "units", units, err);
    if (!rc && description)
        rc = hdb_record_set_attr(rec, "description", description, err);
    return rc;
}

int hdb_record_scalar(hdb_record **out, const char *name, double value,
                      const char *units, const char *description, hk_error *err)
{
    hdb_record *rec;
    int rc = hdb_record_new(&rec, name, HDB_F64, 0, NULL, err);
    if (rc)
        return rc;
    *(double *)rec->data = value;
    rc = hdb_record_describe(rec, units, description, err);
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    *out = rec;
    return HK_OK;
}

int hdb_record_text(hdb_record **out, const char *name, const char *text, hk_error *err)
{
    hdb_record *rec;
    uint64_t len = strlen(text);
    int rc = hdb_record_new(&rec, name, HDB_TEXT, 1, &len, err);
    if (rc)
        return rc;
    memcpy(rec->data, text, (size_t)len);
    *out = rec;
    return HK_OK;
}
