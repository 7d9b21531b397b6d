/* stream.c -- reading and writing HDB streams front to back (see
 * share/doc/hdb-format.md for every byte handled here). */
#include "hdb.h"
#include "hdb_internal.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <xxhash.h>

static const unsigned char MAGIC[8] = {0x89, 'H', 'D', 'B', 0x0D, 0x0A, 0x1A, 0x0A};
static const unsigned char REC_TAG[4] = {'H', 'R', 'E', 'C'};
static const unsigned char END_TAG[4] = {'H', 'E', 'N', 'D'};

#define STREAM_HEADER_SIZE 32
#define END_RECORD_SIZE 20
#define FIXED_HEADER_SIZE 24
#define COPY_CHUNK ((size_t)1 << 20)   /* pass-through buffer */
#define LOAD_CHUNK ((size_t)1 << 20)   /* read-and-hash step, small enough to stay in cache */

/* ---- little-endian helpers ------------------------------------------------ */

static uint16_t get16(const unsigned char *p) { return (uint16_t)(p[0] | p[1] << 8); }

static uint32_t get32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static uint64_t get64(const unsigned char *p)
{
    return (uint64_t)get32(p) | (uint64_t)get32(p + 4) << 32;
}

static void put16(unsigned char *p, uint16_t v) { p[0] = (unsigned char)v; p[1] = (unsigned char)(v >> 8); }

static void put32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

static void put64(unsigned char *p, uint64_t v)
{
    for (int i = 0; i < 8; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

static double get_f64(const unsigned char *p)
{
    uint64_t u = get64(p);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

static void put_f64(unsigned char *p, double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    put64(p, u);
}

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
#define HOST_BIG_ENDIAN 1
#else
#define HOST_BIG_ENDIAN 0
#endif

/* Reverses each 8-byte word in place (payloads are made of 8-byte words). */
static void swap_words(void *data, size_t nbytes)
{
    unsigned char *p = data;
    for (size_t i = 0; i + 8 <= nbytes; i += 8)
        for (int j = 0; j < 4; j++) {
            unsigned char t = p[i + j];
            p[i + j] = p[i + 7 - j];
            p[i + 7 - j] = t;
        }
}

/* ---- UTF-8 validation ---------------------------------------------------- */

/* Returns 1 when s[0..n) is well-formed UTF-8 without NUL bytes. */
static int utf8_valid(const unsigned char *s, size_t n)
{
    size_t i = 0;
    while (i < n) {
        unsigned char c = s[i];
        size_t len;
        uint32_t cp;
        if (c == 0)
            return 0;
        if (c < 0x80) { i++; continue; }
        if ((c & 0xE0) == 0xC0) { len = 2; cp = c & 0x1F; }
        else if ((c & 0xF0) == 0xE0) { len = 3; cp = c & 0x0F; }
        else if ((c & 0xF8) == 0xF0) { len = 4; cp = c & 0x07; }
        else return 0;
        if (i + len > n)
            return 0;
        for (size_t k = 1; k < len; k++) {
            if ((s[i + k] & 0xC0) != 0x80)
                return 0;
            cp = cp << 6 | (s[i + k] & 0x3F);
        }
        if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
            cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
            return 0;
        i += len;
    }
    return 1;
}

/* ---- reader ---------------------------------------------------------------- */

enum reader_state { AT_RECORD, AT_PAYLOAD, AT_END, BROKEN };

struct hdb_reader {
    FILE *fp;
    char *label;
    int minor;
    enum reader_state state;
    uint64_t index;          /* index of the current record */
    uint64_t offset;         /* bytes consumed so far, for messages */
    unsigned char *hdr;      /* raw bytes of the current record header */
    size_t hdr_len, hdr_cap;
    hdb_record info;         /* view of the current header; data = NULL */
    char **names;            /* names seen so far, for the uniqueness rule */
    size_t nnames, names_cap;
};

static void info_clear(hdb_record *info)
{
    for (size_t i = 0; i < info->nattrs; i++) {
        free(info->attrs[i].key);
        free(info->attrs[i].value);
    }
    free(info->attrs);
    free(info->name);
    memset(info, 0, sizeof *info);
}

void hdb_reader_free(hdb_reader *rd)
{
    if (!rd)
        return;
    info_clear(&rd->info);
    for (size_t i = 0; i < rd->nnames; i++)
        free(rd->names[i]);
    free(rd->names);
    free(rd->hdr);
    free(rd->label);
    free(rd);
}

/* Reads exactly n bytes; a short read is HK_ETRUNC (or HK_EIO on error). */
static int read_exact(hdb_reader *rd, void *buf, size_t n, const char *what, hk_error *err)
{
    size_t got = fread(buf, 1, n, rd->fp);
    rd->offset += got;
    if (got == n)
        return HK_OK;
    rd->state = BROKEN;
    if (ferror(rd->fp))
        return hk_fail(err, HK_EIO, "%s: read error in %s at byte %llu: %s", rd->label, what,
                       (unsigned long long)rd->offset, strerror(errno));
    return hk_fail(err, HK_ETRUNC, "%s: truncated: stream ends inside %s at byte %llu",
                   rd->label, what, (unsigned long long)rd->offset);
}

static int check_magic(hdb_reader *rd, const unsigned char *h, hk_error *err)
{
    if (memcmp(h, MAGIC, 8) == 0)
        return HK_OK;
    if (h[0] == 0x89 && memcmp(h + 1, "HDB", 3) == 0)
        return hk_fail(err, HK_EFORMAT,
                       "%s: damaged HDB magic: the stream went through a text-mode "
                       "(line-ending) conversion", rd->label);
    if (memcmp(h + 1, "HDB", 3) == 0 || memcmp(h, "HDB", 3) == 0)
        return hk_fail(err, HK_EFORMAT,
                       "%s: damaged HDB magic: a 7-bit or text channel altered the bytes",
                       rd->label);
    int text = 1;
    for (int i = 0; i < 8; i++)
        if (h[i] < 0x09 || h[i] > 0x7E)
            text = 0;
    if (text)
        return hk_fail(err, HK_EFORMAT, "%s: not an HDB stream (it starts with text \"%.8s\")",
                       rd->label, (const char *)h);
    return hk_fail(err, HK_EFORMAT, "%s: not an HDB stream (wrong magic bytes)", rd->label);
}

int hdb_reader_open(hdb_reader **out, FILE *fp, const char *label, hk_error *err)
{
    *out = NULL;
    hdb_reader *rd = calloc(1, sizeof *rd);
    if (!rd)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    rd->fp = fp;
    rd->label = strdup(!label || strcmp(label, "-") == 0 ? "stdin" : label);
    if (!rd->label) {
        hdb_reader_free(rd);
        return hk_fail(err, HK_ENOMEM, "out of memory");
    }
    /* a terminal cannot carry binary data, and waiting on it looks like a hang */
    if (isatty(fileno(fp))) {
        int rc = hk_fail(err, HK_EINVAL, "%s is a terminal: an HDB stream comes from a file "
                         "or a pipe", rd->label);
        hdb_reader_free(rd);
        return rc;
    }
    unsigned char h[STREAM_HEADER_SIZE];
    size_t got = fread(h, 1, sizeof h, fp);
    rd->offset = got;
    int rc = HK_OK;
    if (got == 0 && !ferror(fp))
        rc = hk_fail(err, HK_ETRUNC, "%s: empty input, expected an HDB stream", rd->label);
    else if (got >= 8 && (rc = check_magic(rd, h, err)) != HK_OK)
        ;
    else if (got < sizeof h)
        rc = ferror(fp) ? hk_fail(err, HK_EIO, "%s: read error: %s", rd->label, strerror(errno))
                        : hk_fail(err, got < 8 ? HK_EFORMAT : HK_ETRUNC,
                                  "%s: %s (only %zu bytes)", rd->label,
                                  got < 8 ? "not an HDB stream" : "truncated stream header", got);
    /* the version comes before the hash: a newer major version may hash differently */
    else if (get16(h + 8) > HDB_VERSION_MAJOR)
        rc = hk_fail(err, HK_EVERSION,
                     "%s: written in HDB format %u.%u, newer than this reader's %d.x; "
                     "upgrade hydrokit", rd->label, get16(h + 8), get16(h + 10),
                     HDB_VERSION_MAJOR);
    else if (XXH64(h, 24, 0) != get64(h + 24))
        rc = hk_fail(err, HK_ECHECKSUM, "%s: stream header checksum mismatch", rd->label);
    else if (get16(h + 8) < 1)
        rc = hk_fail(err, HK_EFORMAT, "%s: invalid format version 0", rd->label);
    else if (get32(h + 12) != 0x04030201u)
        rc = hk_fail(err, HK_EFORMAT, "%s: byte-order sentinel wrong: not little-endian HDB",
                     rd->label);
    else if (get_f64(h + 16) != -370.5)
        rc = hk_fail(err, HK_EFORMAT, "%s: float sentinel wrong: not IEEE-754 binary64",
                     rd->label);
    if (rc) {
        hdb_reader_free(rd);
        return rc;
    }
    rd->minor = get16(h + 10);
    rd->state = AT_RECORD;
    *out = rd;
    return HK_OK;
}

int hdb_reader_minor(const hdb_reader *rd) { return rd->minor; }
uint64_t hdb_reader_index(const hdb_reader *rd) { return rd->index; }

static int hdr_reserve(hdb_reader *rd, size_t n, hk_error *err)
{
    if (n <= rd->hdr_cap)
        return HK_OK;
    unsigned char *p = realloc(rd->hdr, n);
    if (!p)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    rd->hdr = p;
    rd->hdr_cap = n;
    return HK_OK;
}

/* Message prefix for the current record. */
#define RECFMT "%s: record %llu"
#define RECARG rd->label, (unsigned long long)rd->index

static int read_end_record(hdb_reader *rd, const unsigned char *tag, hk_error *err)
{
    unsigned char e[END_RECORD_SIZE];
    memcpy(e, tag, 4);
    int rc = read_exact(rd, e + 4, sizeof e - 4, "the end record", err);
    if (rc)
        return rc;
    if (XXH64(e, 12, 0) != get64(e + 12)) {
        rd->state = BROKEN;
        return hk_fail(err, HK_ECHECKSUM, "%s: end record checksum mismatch", rd->label);
    }
    if (get64(e + 4) != rd->index) {
        rd->state = BROKEN;
        return hk_fail(err, HK_EFORMAT, "%s: end record counts %llu records, stream had %llu",
                       rd->label, (unsigned long long)get64(e + 4),
                       (unsigned long long)rd->index);
    }
    /* nothing may follow: a second stream glued on would otherwise vanish */
    int c = fgetc(rd->fp);
    if (c != EOF) {
        rd->state = BROKEN;
        return hk_fail(err, HK_EFORMAT, "%s: bytes after the end record at byte %llu (two "
                       "streams concatenated? use hdb merge)", rd->label,
                       (unsigned long long)rd->offset);
    }
    if (ferror(rd->fp)) {
        rd->state = BROKEN;
        return hk_fail(err, HK_EIO, "%s: read error after the end record: %s", rd->label,
                       strerror(errno));
    }
    rd->state = AT_END;
    return 0;
}

/* Splits the validated raw header into rd->info. */
static int parse_header(hdb_reader *rd, hk_error *err)
{
    const unsigned char *h = rd->hdr;
    size_t hlen = rd->hdr_len;
    hdb_record *info = &rd->info;
    info->type = h[4];
    info->ndims = h[5];
    size_t name_len = get16(h + 6), nattrs = get16(h + 8);
    info->nbytes = get64(h + 16);
    size_t pos = FIXED_HEADER_SIZE + 8u * (size_t)info->ndims;
    for (int i = 0; i < info->ndims; i++)
        info->dims[i] = get64(h + FIXED_HEADER_SIZE + 8 * i);
    if (pos + name_len > hlen)
        return hk_fail(err, HK_EFORMAT, RECFMT ": name runs past the header", RECARG);
    info->name = malloc(name_len + 1);
    if (!info->name)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    memcpy(info->name, h + pos, name_len);
    info->name[name_len] = 0;
    pos += name_len;
    int rc = hdb_name_check(info->name, err);
    if (rc || !utf8_valid(h + pos - name_len, name_len))
        return hk_fail(err, HK_EFORMAT, RECFMT ": invalid record name", RECARG);
    for (size_t i = 0; i < rd->nnames; i++)
        if (strcmp(rd->names[i], info->name) == 0)
            return hk_fail(err, HK_EFORMAT, RECFMT " '%s': name appears twice in the stream",
                           RECARG, info->name);
    hdb_record tmp = {0};   /* collects attributes through the checked setter */
    tmp.name = info->name;
    for (size_t a = 0; a < nattrs; a++) {
        if (pos + 2 > hlen)
            goto overrun;
        size_t klen = get16(h + pos);
        pos += 2;
        if (pos + klen + 4 > hlen)
            goto overrun;
        const unsigned char *key = h + pos;
        pos += klen;
        size_t vlen = get32(h + pos);
        pos += 4;
        if (vlen > HDB_MAX_ATTR_VALUE || pos + vlen > hlen)
            goto overrun;
        if (!utf8_valid(h + pos, vlen)) {
            info->attrs = tmp.attrs, info->nattrs = tmp.nattrs;
            return hk_fail(err, HK_EFORMAT, RECFMT " '%s': attribute value is not UTF-8",
                           RECARG, info->name);
        }
        char k[HDB_MAX_ATTR_KEY + 1];
        char *v = malloc(vlen + 1);
        /* a NUL inside the key would hide the rest of it from the checks */
        if (!v || klen == 0 || klen > HDB_MAX_ATTR_KEY || memchr(key, 0, klen)) {
            free(v);
            info->attrs = tmp.attrs, info->nattrs = tmp.nattrs;
            return v ? hk_fail(err, HK_EFORMAT, RECFMT " '%s': bad attribute key length",
                               RECARG, info->name)
                     : hk_fail(err, HK_ENOMEM, "out of memory");
        }
        memcpy(k, key, klen);
        k[klen] = 0;
        memcpy(v, h + pos, vlen);
        v[vlen] = 0;
        pos += vlen;
        if (hdb_record_attr(&tmp, k)) {
            free(v);
            info->attrs = tmp.attrs, info->nattrs = tmp.nattrs;
            return hk_fail(err, HK_EFORMAT, RECFMT " '%s': attribute '%s' appears twice",
                           RECARG, info->name, k);
        }
        rc = hdb_record_set_attr(&tmp, k, v, err);
        free(v);
        if (rc) {
            info->attrs = tmp.attrs, info->nattrs = tmp.nattrs;
            return hk_fail_prefix(err, HK_EFORMAT, RECFMT, RECARG);
        }
    }
    info->attrs = tmp.attrs;
    info->nattrs = tmp.nattrs;
    if (pos != hlen)
        return hk_fail(err, HK_EFORMAT, RECFMT " '%s': %zu unexplained bytes in the header",
                       RECARG, info->name, hlen - pos);
    /* sizes must agree with type and dimensions */
    size_t esize = hdb_type_size(info->type);
    uint64_t count = 1;
    for (int i = 0; i < info->ndims; i++) {
        if (info->dims[i] != 0 && count > UINT64_MAX / info->dims[i])
            return hk_fail(err, HK_EFORMAT, RECFMT " '%s': dimensions overflow", RECARG,
                           info->name);
        count *= info->dims[i];
    }
    if (info->type == HDB_TEXT && info->ndims != 1)
        return hk_fail(err, HK_EFORMAT, RECFMT " '%s': a text record needs exactly one "
                       "dimension, it has %d", RECARG, info->name, info->ndims);
    if (count > UINT64_MAX / esize || count * esize != info->nbytes)
        return hk_fail(err, HK_EFORMAT,
                       RECFMT " '%s': payload of %llu bytes does not match its dimensions "
                       "(%llu elements of %zu bytes)", RECARG, info->name,
                       (unsigned long long)info->nbytes, (unsigned long long)count, esize);
    return HK_OK;
overrun:
    info->attrs = tmp.attrs;
    info->nattrs = tmp.nattrs;
    return hk_fail(err, HK_EFORMAT, RECFMT " '%s': attributes run past the header", RECARG,
                   info->name);
}

int hdb_reader_next(hdb_reader *rd, const hdb_record **out, hk_error *err)
{
    *out = NULL;
    if (rd->state == AT_END)
        return 0;
    if (rd->state != AT_RECORD)
        return hk_fail(err, HK_EINVAL, "%s: reader used out of order", rd->label);
    info_clear(&rd->info);
    unsigned char fixed[FIXED_HEADER_SIZE];
    size_t got = fread(fixed, 1, 4, rd->fp);
    rd->offset += got;
    if (got < 4) {
        rd->state = BROKEN;
        if (ferror(rd->fp))
            return hk_fail(err, HK_EIO, "%s: read error: %s", rd->label, strerror(errno));
        return hk_fail(err, HK_ETRUNC,
                       "%s: truncated: stream ends after %llu records without its end record",
                       rd->label, (unsigned long long)rd->index);
    }
    if (memcmp(fixed, END_TAG, 4) == 0)
        return read_end_record(rd, fixed, err);
    if (memcmp(fixed, REC_TAG, 4) != 0) {
        rd->state = BROKEN;
        return hk_fail(err, HK_EFORMAT, RECFMT ": no record tag at byte %llu (corrupt stream)",
                       RECARG, (unsigned long long)(rd->offset - 4));
    }
    int rc = read_exact(rd, fixed + 4, FIXED_HEADER_SIZE - 4, "a record header", err);
    if (rc)
        return rc;
    uint32_t hlen = get32(fixed + 12);
    unsigned ndims = fixed[5];
    size_t min_len = FIXED_HEADER_SIZE + 8u * ndims + get16(fixed + 6);
    /* an implausible length is damage; the header hash cannot be checked yet */
    if (ndims > HDB_MAX_DIMS || hdb_type_size(fixed[4]) == 0 || get16(fixed + 6) == 0 ||
        get16(fixed + 6) > HDB_MAX_NAME || get16(fixed + 8) > HDB_MAX_ATTRS ||
        get16(fixed + 10) != 0 || hlen < min_len ||
        hlen > min_len + HDB_MAX_ATTRS * (6u + HDB_MAX_ATTR_KEY + HDB_MAX_ATTR_VALUE)) {
        rd->state = BROKEN;
        return hk_fail(err, HK_EFORMAT, RECFMT ": corrupt record header (type %u, %u dims, "
                       "header length %u)", RECARG, fixed[4], ndims, hlen);
    }
    if ((rc = hdr_reserve(rd, hlen, err)) != HK_OK)
        return rc;
    memcpy(rd->hdr, fixed, FIXED_HEADER_SIZE);
    rc = read_exact(rd, rd->hdr + FIXED_HEADER_SIZE, hlen - FIXED_HEADER_SIZE,
                    "a record header", err);
    unsigned char hash[8];
    if (!rc)
        rc = read_exact(rd, hash, 8, "a record header", err);
    if (rc)
        return rc;
    rd->hdr_len = hlen;
    if (XXH64(rd->hdr, hlen, 0) != get64(hash)) {
        rd->state = BROKEN;
        return hk_fail(err, HK_ECHECKSUM, RECFMT ": header checksum mismatch (corrupt stream)",
                       RECARG);
    }
    if ((rc = parse_header(rd, err)) != HK_OK) {
        rd->state = BROKEN;
        return rc;
    }
    if (rd->nnames == rd->names_cap) {
        size_t cap = rd->names_cap ? 2 * rd->names_cap : 32;
        char **n = realloc(rd->names, cap * sizeof *n);
        if (!n)
            return hk_fail(err, HK_ENOMEM, "out of memory");
        rd->names = n;
        rd->names_cap = cap;
    }
    if (!(rd->names[rd->nnames] = strdup(rd->info.name)))
        return hk_fail(err, HK_ENOMEM, "out of memory");
    rd->nnames++;
    rd->state = AT_PAYLOAD;
    *out = &rd->info;
    return 1;
}

/* Streams the current payload through the hash, into dst (when not NULL)
 * and/or out to wr (when not NULL), then checks the record hash. */
static int consume_payload(hdb_reader *rd, unsigned char *dst, FILE *copy_to,
                           const char *copy_label, hk_error *err)
{
    if (rd->state != AT_PAYLOAD)
        return hk_fail(err, HK_EINVAL, "%s: reader used out of order", rd->label);
    XXH64_state_t *st = XXH64_createState();
    unsigned char *buf = dst ? NULL : malloc(COPY_CHUNK);
    if (!st || (!dst && !buf)) {
        XXH64_freeState(st);
        free(buf);
        return hk_fail(err, HK_ENOMEM, "out of memory");
    }
    XXH64_reset(st, 0);
    XXH64_update(st, rd->hdr, rd->hdr_len);
    uint64_t left = rd->info.nbytes;
    int rc = HK_OK;
    while (left > 0 && !rc) {
        size_t n = dst ? (left < LOAD_CHUNK ? (size_t)left : LOAD_CHUNK)
                       : (left < COPY_CHUNK ? (size_t)left : COPY_CHUNK);
        unsigned char *p = dst ? dst : buf;
        rc = read_exact(rd, p, n, "a record payload", err);
        if (rc)
            break;
        XXH64_update(st, p, n);
        if (copy_to && fwrite(p, 1, n, copy_to) != n)
            rc = errno == EPIPE ? hk_fail(err, HK_EPIPE, "%s: output closed by its reader",
                                          copy_label)
                                : hk_fail(err, HK_EIO, "%s: write error: %s", copy_label,
                                          strerror(errno));
        if (dst)
            dst += n;
        left -= n;
    }
    uint64_t want = XXH64_digest(st);
    XXH64_freeState(st);
    free(buf);
    if (rc) {
        rd->state = BROKEN;
        return rc == HK_ETRUNC
                   ? hk_fail(err, rc, RECFMT " '%s': truncated: stream ends inside its "
                             "payload at byte %llu", RECARG, rd->info.name,
                             (unsigned long long)rd->offset)
                   : rc;
    }
    unsigned char hash[8];
    if ((rc = read_exact(rd, hash, 8, "a record checksum", err)) != HK_OK)
        return rc == HK_ETRUNC
                   ? hk_fail(err, rc, RECFMT " '%s': truncated: stream ends inside its "
                             "checksum at byte %llu", RECARG, rd->info.name,
                             (unsigned long long)rd->offset)
                   : rc;
    if (get64(hash) != want) {
        rd->state = BROKEN;
        return hk_fail(err, HK_ECHECKSUM, RECFMT " '%s': checksum mismatch (corrupt data)",
                       RECARG, rd->info.name);
    }
    if (copy_to && fwrite(hash, 1, 8, copy_to) != 8)
        return errno == EPIPE ? hk_fail(err, HK_EPIPE, "%s: output closed by its reader",
                                        copy_label)
                              : hk_fail(err, HK_EIO, "%s: write error: %s", copy_label,
                                        strerror(errno));
    rd->state = AT_RECORD;
    rd->index++;
    return HK_OK;
}

/* A record with the current header's name, type, dimensions and
 * attributes, its payload not yet read (nor zeroed). */
static int record_for_payload(hdb_reader *rd, hdb_record **out, hk_error *err)
{
    hdb_record *rec;
    int rc = hdb_record_alloc(&rec, rd->info.name, rd->info.type, rd->info.ndims,
                              rd->info.dims, 0, err);
    if (rc)
        return hk_fail_prefix(err, rc, RECFMT, RECARG);
    for (size_t i = 0; i < rd->info.nattrs && !rc; i++)
        rc = hdb_record_set_attr(rec, rd->info.attrs[i].key, rd->info.attrs[i].value, err);
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    *out = rec;
    return HK_OK;
}

/* After the payload is in: text must be UTF-8; numbers to host order. */
static int payload_loaded(const hdb_reader *rd, hdb_record *rec, hk_error *err)
{
    if (rec->type == HDB_TEXT && !utf8_valid(rec->data, (size_t)rec->nbytes))
        return hk_fail(err, HK_EFORMAT, "%s: record %llu '%s': text is not valid UTF-8",
                       rd->label, (unsigned long long)(rd->index - 1), rec->name);
    if (HOST_BIG_ENDIAN && rec->type != HDB_TEXT)
        swap_words(rec->data, (size_t)rec->nbytes);
    return HK_OK;
}

int hdb_reader_load(hdb_reader *rd, hdb_record **out, hk_error *err)
{
    *out = NULL;
    if (rd->state != AT_PAYLOAD)
        return hk_fail(err, HK_EINVAL, "%s: reader used out of order", rd->label);
    hdb_record *rec;
    int rc = record_for_payload(rd, &rec, err);
    if (rc)
        return rc;
    rc = consume_payload(rd, rec->data, NULL, NULL, err);
    if (!rc)
        rc = payload_loaded(rd, rec, err);
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    *out = rec;
    return HK_OK;
}

int hdb_reader_skip(hdb_reader *rd, hk_error *err)
{
    return consume_payload(rd, NULL, NULL, NULL, err);
}

/* ---- writer -------------------------------------------------------------- */

struct hdb_writer {
    FILE *fp;
    char *label;
    uint64_t count;
    int finished;
};

static int write_bytes(hdb_writer *wr, const void *p, size_t n, hk_error *err)
{
    if (fwrite(p, 1, n, wr->fp) == n)
        return HK_OK;
    if (errno == EPIPE)
        return hk_fail(err, HK_EPIPE, "%s: output closed by its reader", wr->label);
    return hk_fail(err, HK_EIO, "%s: write error: %s", wr->label, strerror(errno));
}

int hdb_writer_open(hdb_writer **out, FILE *fp, const char *label, hk_error *err)
{
    *out = NULL;
    hdb_writer *wr = calloc(1, sizeof *wr);
    if (!wr || !(wr->label = strdup(!label || strcmp(label, "-") == 0 ? "stdout" : label))) {
        free(wr);
        return hk_fail(err, HK_ENOMEM, "out of memory");
    }
    wr->fp = fp;
    unsigned char h[STREAM_HEADER_SIZE];
    memcpy(h, MAGIC, 8);
    put16(h + 8, HDB_VERSION_MAJOR);
    put16(h + 10, HDB_VERSION_MINOR);
    put32(h + 12, 0x04030201u);
    put_f64(h + 16, -370.5);
    put64(h + 24, XXH64(h, 24, 0));
    int rc = write_bytes(wr, h, sizeof h, err);
    if (rc) {
        hdb_writer_free(wr);
        return rc;
    }
    *out = wr;
    return HK_OK;
}

void hdb_writer_free(hdb_writer *wr)
{
    if (!wr)
        return;
    free(wr->label);
    free(wr);
}

/* Encodes rec's header into a new buffer (caller frees). */
static int encode_header(const hdb_record *rec, unsigned char **out, size_t *out_len,
                         hk_error *err)
{
    int rc = hdb_name_check(rec->name, err);
    if (rc)
        return rc;
    size_t name_len = strlen(rec->name);
    size_t len = FIXED_HEADER_SIZE + 8u * (size_t)rec->ndims + name_len;
    for (size_t i = 0; i < rec->nattrs; i++)
        len += 6 + strlen(rec->attrs[i].key) + strlen(rec->attrs[i].value);
    unsigned char *h = malloc(len);
    if (!h)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    memcpy(h, REC_TAG, 4);
    h[4] = (unsigned char)rec->type;
    h[5] = (unsigned char)rec->ndims;
    put16(h + 6, (uint16_t)name_len);
    put16(h + 8, (uint16_t)rec->nattrs);
    put16(h + 10, 0);
    put32(h + 12, (uint32_t)len);
    put64(h + 16, rec->nbytes);
    size_t pos = FIXED_HEADER_SIZE;
    for (int i = 0; i < rec->ndims; i++, pos += 8)
        put64(h + pos, rec->dims[i]);
    memcpy(h + pos, rec->name, name_len);
    pos += name_len;
    for (size_t i = 0; i < rec->nattrs; i++) {
        size_t kl = strlen(rec->attrs[i].key), vl = strlen(rec->attrs[i].value);
        put16(h + pos, (uint16_t)kl);
        memcpy(h + pos + 2, rec->attrs[i].key, kl);
        pos += 2 + kl;
        put32(h + pos, (uint32_t)vl);
        memcpy(h + pos + 4, rec->attrs[i].value, vl);
        pos += 4 + vl;
    }
    *out = h;
    *out_len = len;
    return HK_OK;
}

/* Writes one record whose header bytes h[0..hlen) are already encoded: the
 * header, its hash, the payload (little-endian) and the record hash. */
static int write_framed(hdb_writer *wr, const unsigned char *h, size_t hlen,
                        const hdb_record *rec, hk_error *err)
{
    unsigned char hash[8];
    put64(hash, XXH64(h, hlen, 0));
    XXH64_state_t *st = XXH64_createState();
    if (!st)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    XXH64_reset(st, 0);
    XXH64_update(st, h, hlen);
    int rc = write_bytes(wr, h, hlen, err);
    if (!rc)
        rc = write_bytes(wr, hash, 8, err);
    if (!HOST_BIG_ENDIAN || rec->type == HDB_TEXT) {
        XXH64_update(st, rec->data, (size_t)rec->nbytes);
        if (!rc)
            rc = write_bytes(wr, rec->data, (size_t)rec->nbytes, err);
    } else {
        unsigned char buf[8192];
        const unsigned char *src = rec->data;
        for (uint64_t off = 0; off < rec->nbytes && !rc; off += sizeof buf) {
            size_t n = rec->nbytes - off < sizeof buf ? (size_t)(rec->nbytes - off) : sizeof buf;
            memcpy(buf, src + off, n);
            swap_words(buf, n);
            XXH64_update(st, buf, n);
            rc = write_bytes(wr, buf, n, err);
        }
    }
    put64(hash, XXH64_digest(st));
    XXH64_freeState(st);
    if (!rc)
        rc = write_bytes(wr, hash, 8, err);
    if (!rc)
        wr->count++;
    return rc;
}

int hdb_writer_put(hdb_writer *wr, const hdb_record *rec, hk_error *err)
{
    if (wr->finished)
        return hk_fail(err, HK_EINVAL, "%s: record written after the end record", wr->label);
    if (rec->nattrs > HDB_MAX_ATTRS || hdb_type_size(rec->type) == 0 || rec->ndims < 0 ||
        rec->ndims > HDB_MAX_DIMS || rec->nbytes != hdb_record_count(rec) * hdb_type_size(rec->type))
        return hk_fail(err, HK_EINVAL, "record '%s': inconsistent record", rec->name);
    if (rec->type == HDB_TEXT && !utf8_valid(rec->data, (size_t)rec->nbytes))
        return hk_fail(err, HK_EINVAL, "record '%s': text is not valid UTF-8", rec->name);
    unsigned char *h = NULL;
    size_t hlen = 0;
    int rc = encode_header(rec, &h, &hlen, err);
    if (rc)
        return rc;
    rc = write_framed(wr, h, hlen, rec, err);
    free(h);
    return rc;
}

/* Pass-through of a text record: loaded and checked like any text, then
 * written with the same header bytes, so the copy is still byte for byte. */
static int copy_text(hdb_reader *rd, hdb_writer *wr, hk_error *err)
{
    size_t hlen = rd->hdr_len;
    unsigned char *hdr = malloc(hlen);
    if (!hdr)
        return hk_fail(err, HK_ENOMEM, "out of memory");
    memcpy(hdr, rd->hdr, hlen);   /* the load moves the reader on */
    hdb_record *rec;
    int rc = hdb_reader_load(rd, &rec, err);
    if (!rc) {
        rc = write_framed(wr, hdr, hlen, rec, err);
        hdb_record_free(rec);
    }
    free(hdr);
    return rc;
}

int hdb_reader_copy(hdb_reader *rd, hdb_writer *wr, hk_error *err)
{
    if (rd->state != AT_PAYLOAD)
        return hk_fail(err, HK_EINVAL, "%s: reader used out of order", rd->label);
    if (rd->info.type == HDB_TEXT)   /* small: load it, so its UTF-8 is checked */
        return copy_text(rd, wr, err);
    unsigned char hash[8];
    put64(hash, XXH64(rd->hdr, rd->hdr_len, 0));
    int rc = write_bytes(wr, rd->hdr, rd->hdr_len, err);
    if (!rc)
        rc = write_bytes(wr, hash, 8, err);
    if (!rc)
        rc = consume_payload(rd, NULL, wr->fp, wr->label, err);
    if (!rc)
        wr->count++;
    return rc;
}

int hdb_reader_load_copy(hdb_reader *rd, hdb_writer *wr, hdb_record **out, hk_error *err)
{
    *out = NULL;
    if (rd->state != AT_PAYLOAD)
        return hk_fail(err, HK_EINVAL, "%s: reader used out of order", rd->label);
    hdb_record *rec;
    int rc = record_for_payload(rd, &rec, err);
    if (rc)
        return rc;
    unsigned char hash[8];
    put64(hash, XXH64(rd->hdr, rd->hdr_len, 0));
    if (!rc)
        rc = write_bytes(wr, rd->hdr, rd->hdr_len, err);
    if (!rc)
        rc = write_bytes(wr, hash, 8, err);
    /* one read of the payload: into memory and out again, hashed once */
    if (!rc)
        rc = consume_payload(rd, rec->data, wr->fp, wr->label, err);
    if (!rc)
        rc = payload_loaded(rd, rec, err);
    if (rc) {
        hdb_record_free(rec);
        return rc;
    }
    wr->count++;
    *out = rec;
    return HK_OK;
}

int hdb_writer_finish(hdb_writer *wr, hk_error *err)
{
    if (wr->finished)
        return HK_OK;
    unsigned char e[END_RECORD_SIZE];
    memcpy(e, END_TAG, 4);
    put64(e + 4, wr->count);
    put64(e + 12, XXH64(e, 12, 0));
    int rc = write_bytes(wr, e, sizeof e, err);
    if (!rc && fflush(wr->fp) != 0)
        rc = errno == EPIPE ? hk_fail(err, HK_EPIPE, "%s: output closed by its reader", wr->label)
                            : hk_fail(err, HK_EIO, "%s: write error: %s", wr->label,
                                      strerror(errno));
    if (!rc)
        wr->finished = 1;
    return rc;
}

/* ---- whole streams ----------------------------------------------------- */

int hdb_read_set(FILE *fp, const char *label, hdb_set **out, hk_error *err)
{
    *out = NULL;
    hdb_reader *rd;
    hdb_set *set;
    int rc = hdb_reader_open(&rd, fp, label, err);
    if (rc)
        return rc;
    if ((rc = hdb_set_new(&set, err)) != HK_OK) {
        hdb_reader_free(rd);
        return rc;
    }
    const hdb_record *info;
    while ((rc = hdb_reader_next(rd, &info, err)) == 1) {
        hdb_record *rec;
        if ((rc = hdb_reader_load(rd, &rec, err)) != HK_OK)
            break;
        if ((rc = hdb_set_put(set, rec, err)) != HK_OK)
            break;
    }
    hdb_reader_free(rd);
    if (rc) {
        hdb_set_free(set);
        return rc;
    }
    *out = set;
    return HK_OK;
}

int hdb_write_set(FILE *fp, const char *label, const hdb_set *set, hk_error *err)
{
    hdb_writer *wr;
    int rc = hdb_writer_open(&wr, fp, label, err);
    for (size_t i = 0; !rc && i < set->n; i++)
        rc = hdb_writer_put(wr, set->recs[i], err);
    if (!rc)
        rc = hdb_writer_finish(wr, err);
    hdb_writer_free(wr);
    return rc;
}
