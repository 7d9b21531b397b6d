/*
 * hdb_print.h -- records as text for people and programs: the listing line,
 * plain values (gnuplot-ready), JSON.  Used by the `hdb` tool; usable by any
 * tool that prints records.
 *
 * Every function writes to a FILE* it borrows and returns HK_OK, or HK_EPIPE
 * when the reader of fp went away (errno EPIPE; a tool treats that as a
 * quiet success), or HK_EIO for other write errors, with a message in err.
 * Nothing here keeps state between calls.
 *
 * Value layout of hdb_print_values():
 *   scalar        one line with the value
 *   [n]           one value per line (a column)
 *   [a]..[y][z]   one line per combination of all indices but the last,
 *                 holding the z values of that row; with three or more
 *                 dimensions a blank line follows each block of the
 *                 outermost index (gnuplot's data-block separator)
 *   c128          each value as the pair "re im"
 *   text          the text as it is, plus a newline if it lacks one
 * Numbers use `digits` significant digits (%.*g); 17 makes the text
 * round-trip to the same binary64 value.  i64 values are printed exactly.
 */
#ifndef HYDROKIT_HDB_PRINT_H
#define HYDROKIT_HDB_PRINT_H

#include <stdio.h>

#include "hdb.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Digits that make %.*g round-trip a binary64 exactly. */
#define HDB_PRINT_EXACT_DIGITS 17

/* Room needed by hdb_shape_string(). */
#define HDB_SHAPE_MAX (HDB_MAX_DIMS * 22 + 8)

/* The shape as "[60][6][6]", or "scalar" for a record without dimensions,
 * into buf (size at least HDB_SHAPE_MAX); returns buf. */
const char *hdb_shape_string(const hdb_record *rec, char *buf, size_t size);

/* Bytes the record occupies in a stream: header, header hash, payload,
 * record hash.  rec may be a header view (data NULL). */
uint64_t hdb_record_stream_size(const hdb_record *rec);

/* One listing line: name, type, shape, units ("-" when absent).  With
 * long_format also the payload size in bytes, and below the line every other
 * attribute as "    key: value" (control characters escaped).  rec may be a
 * header view (data NULL). */
int hdb_print_ls(FILE *fp, const hdb_record *rec, int long_format, hk_error *err);

/* The values of a loaded record in the layout described above. */
int hdb_print_values(FILE *fp, const hdb_record *rec, int digits, hk_error *err);

/* One JSON object on one line: {"name", "type", "dims", "units" (null when
 * absent), "attributes" (an object), "data"}.  data is a flat row-major list
 * (numbers; [re, im] pairs for c128; a string for text).  JSON has no NaN or
 * infinity: those are written as null and the object gets "nonfinite": true. */
int hdb_print_json(FILE *fp, const hdb_record *rec, int digits, hk_error *err);

/* s[0..len) as a JSON string literal with quotes, escaping '"', '\\' and
 * control characters; other UTF-8 passes through. */
int hdb_print_json_string(FILE *fp, const char *s, size_t len, hk_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HYDROKIT_HDB_PRINT_H */
