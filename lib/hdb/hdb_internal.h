/* hdb_internal.h -- what the files of lib/hdb share and nobody else uses. */
#ifndef HYDROKIT_HDB_INTERNAL_H
#define HYDROKIT_HDB_INTERNAL_H

#include "hdb.h"

/* hdb_record_new, with the payload left unzeroed when zero = 0 (for a
 * reader that fills every byte at once: one pass over the data, not two). */
int hdb_record_alloc(hdb_record **out, const char *name, hdb_type type, int ndims,
                     const uint64_t *dims, int zero, hk_error *err);

#endif
