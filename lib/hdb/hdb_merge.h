/*
 * hdb_merge.h -- combining databases: the union of their records, and the
 * merge along frequency of databases computed for disjoint frequency sets.
 * This is the work behind `hdb merge` (hdb(1) describes it for users).
 *
 * Inputs are taken in order.  For each input:
 *
 *   history records ("history/...") are set aside; the result holds the
 *   history records of all inputs, in input order and in their order within
 *   each input, after every other record, renamed history/0, history/1, ...
 *
 *   union rule: a record whose name is not in the result yet is appended.
 *   A name already there is kept as it is when the two records have the same
 *   type, shape and payload bytes (attributes may differ: the first one's
 *   are kept).  Otherwise it is an HK_EINVAL error naming the record and
 *   both inputs' labels, unless `replace` is set: then the later record
 *   takes the earlier one's place (and position).
 *
 *   frequency merge: when the result so far and the input both hold
 *   hydro/omega (f64 [nw], else HK_EINVAL) and the two have no frequency in
 *   common, the frequency records below are joined instead: their entries
 *   are interleaved along the frequency axis so that hydro/omega ascends.
 *   Each frequency record must be in both or in neither, with the same
 *   type and the same other dimensions (else HK_EINVAL); the joined record
 *   keeps the earlier one's attributes.  Equal hydro/omega records make a
 *   plain union; frequencies that overlap in part are an HK_EINVAL error.
 *   Every other record follows the union rule.
 *
 * The frequency records and their frequency axis (0-based; the shapes are
 * those of share/doc/schema.md):
 *
 *   hydro/omega                          [nw]          axis 0
 *   hydro/added_mass, hydro/damping      [nw][M][M]    axis 0
 *   hydro/excitation*, hydro/rao         [nb][nw][M]   axis 1
 *   hydro/drift*                         [nb][nw][M]   axis 1
 *
 * where "name*" is every record whose name starts with name (so
 * hydro/excitation_fk and hydro/drift_pressure are included).  Only the
 * frequency axis is checked against hydro/omega; the other dimensions must
 * be equal in both inputs.
 *
 * Errors: HK_EINVAL for the conflicts above, HK_ENOMEM.  Messages name the
 * record and the inputs by the labels given, e.g. "record 'hydro/rao' is in
 * a.hdb and b.hdb with different values (use --replace to keep the later
 * one)".  Nothing here reads files, prints or keeps global state.
 *
 * Ownership: an hdb_merger owns the records it has taken and copies of the
 * labels; hdb_merger_add() takes ownership of the input set (even when it
 * fails); the set returned by hdb_merger_finish() or hdb_merge_sets()
 * belongs to the caller (hdb_set_free()).
 */
#ifndef HYDROKIT_HDB_MERGE_H
#define HYDROKIT_HDB_MERGE_H

#include <stddef.h>

#include "hdb.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The frequency axis (0-based) of a record merged along frequency, per the
 * table above, or -1 for any other record name. */
int hdb_merge_frequency_axis(const char *name);

/* ---- incremental: one input at a time ----------------------------------- */

/* Holds the result so far, so that a tool needs only one input in memory
 * besides it. */
typedef struct hdb_merger hdb_merger;

/* An empty merger; replace != 0 lets a later record win a conflict. */
int hdb_merger_new(hdb_merger **out, int replace, hk_error *err);
void hdb_merger_free(hdb_merger *m);

/* Merges the records of input (owned: freed, whatever the outcome) into the
 * result; label (copied) names the input in messages.  After an error the
 * merger holds a partial result and is only good for hdb_merger_free(). */
int hdb_merger_add(hdb_merger *m, hdb_set *input, const char *label, hk_error *err);

/* Moves the result into a new set (owned by the caller): the records other
 * than history in result order, then the history records renumbered from
 * history/0.  The merger is left empty.  hdb_history_count(*out) is the
 * index of a history record the caller appends. */
int hdb_merger_finish(hdb_merger *m, hdb_set **out, hk_error *err);

/* ---- all at once -------------------------------------------------------- */

/* Merges inputs[0..n) (borrowed, not changed), named labels[0..n) in
 * messages, into a new set *out (owned by the caller), as
 * hdb_merger_add() for each input then hdb_merger_finish().  On error *out
 * is NULL. */
int hdb_merge_sets(hdb_set *const *inputs, const char *const *labels, size_t n,
                   int replace, hdb_set **out, hk_error *err);

#ifdef __cplusplus
}
#endif

#endif /* HYDROKIT_HDB_MERGE_H */
