/*
 * fuzz_spectrum.c -- fuzz target for the tabulated-spectrum parser of
 * spec-bin (hk_spectrum_read_table in lib/waves).  A table that parses must
 * also prepare, evaluate and integrate to finite numbers, or be refused with
 * a message: never a NaN handed on.
 */
#include "fuzz.h"
#include "waves.h"

#include <math.h>
#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *fp = size ? fmemopen((void *)data, size, "rb") : fopen("/dev/null", "rb");
    if (!fp)
        return 0;
    hk_spectrum sp;
    hk_spectrum_init(&sp, HK_SPECTRUM_TABLE);
    hk_error err = {{0}};
    int rc = hk_spectrum_read_table(&sp, fp, "fuzz.txt", &err);
    fclose(fp);
    if (rc != HK_OK && err.msg[0] == 0)
        fuzz_fail("a refused table without a message", data, size);
    if (rc == HK_OK && hk_spectrum_prepare(&sp, &err) == HK_OK) {
        double m0 = hk_spectrum_m0(&sp);
        double s = hk_spectrum_eval(&sp, sp.w[sp.n / 2]);
        if (!isfinite(m0) || !isfinite(s) || m0 < 0 || s < 0)
            fuzz_fail("a table that parses gives a non-finite or negative spectrum", data,
                      size);
    }
    hk_spectrum_free(&sp);
    return 0;
}
