/* excitation.c -- exciting-force impulse responses, non-causal:
 *   K_e(t) = (1/pi) int_0^inf [Re X cos(w t) - Im X sin(w t)] dw,  -T <= t <= T,
 * so that F(t) = int K_e(t - s) eta(s) ds with eta the elevation at the
 * origin (e^{+i w t}, share/doc/conventions.md).  Below w_0, Re X is held at
 * its first value and Im X falls linearly to 0 (X(-w) = conj X(w) makes X(0)
 * real); above w_max the integrand is cut off. */
#include <stdlib.h>
#include <string.h>

#include "irf_internal.h"

int irf_excitation(const irf_input *in, irf_result *r, hk_error *err)
{
    size_t nb = in->nb, nw = in->nw, m = in->m, nf = nb * m, nx = nw + 1, nt = r->nt;
    double *x = malloc(nx * sizeof *x);
    double *fre = malloc(nx * nf * sizeof *fre), *fim = malloc(nx * nf * sizeof *fim);
    double *c = malloc(nt * nf * sizeof *c), *s = malloc(nt * nf * sizeof *s);
    r->nte = 2 * nt - 1;
    r->te = malloc(r->nte * sizeof *r->te);
    r->Ke = malloc(nb * r->nte * m * sizeof *r->Ke);
    int rc = x && fre && fim && c && s && r->te && r->Ke
                 ? HK_OK
                 : hk_fail(err, HK_ENOMEM, "out of memory for the excitation IRFs");
    if (!rc) {
        x[0] = 0;
        memcpy(x + 1, in->w, nw * sizeof *x);
        for (size_t b = 0; b < nb; b++)
            for (size_t i = 0; i < m; i++) {
                size_t e = b * m + i;
                for (size_t k = 0; k < nw; k++) {
                    const double *z = in->X + 2 * ((b * nw + k) * m + i);
                    fre[(k + 1) * nf + e] = z[0];
                    fim[(k + 1) * nf + e] = z[1];
                }
                fre[e] = fre[nf + e];
                fim[e] = 0;
            }
        rc = irf_filon_pair(x, nx, fre, fim, nf, r->t, nt, c, s, err);
    }
    if (!rc) {
        for (size_t j = 0; j < nt; j++) {
            r->te[nt - 1 + j] = r->t[j];
            r->te[nt - 1 - j] = -r->t[j];
        }
        for (size_t b = 0; b < nb; b++)
            for (size_t j = 0; j < nt; j++)
                for (size_t i = 0; i < m; i++) {
                    size_t e = b * m + i;
                    double cv = c[j * nf + e], sv = s[j * nf + e];
                    r->Ke[(b * r->nte + nt - 1 + j) * m + i] = (cv - sv) / IRF_PI;
                    r->Ke[(b * r->nte + nt - 1 - j) * m + i] = (cv + sv) / IRF_PI;
                }
    }
    free(x);
    free(fre);
    free(fim);
    free(c);
    free(s);
    return rc;
}
