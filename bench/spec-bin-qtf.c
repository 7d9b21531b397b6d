/* spec-bin-qtf.c -- time of one slow-drift force evaluation for n wave
 * components: the O(n) Newman form against the O(n^2) double sum.
 * Built and run by bench/spec-bin.sh: spec-bin-qtf [N] [STEPS]. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "waves.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    size_t n = argc > 1 ? strtoul(argv[1], NULL, 10) : 10000;
    int steps = argc > 2 ? atoi(argv[2]) : 100;
    double *a = malloc(n * sizeof *a), *w = malloc(n * sizeof *w);
    double *ph = malloc(n * sizeof *ph), *d = malloc(n * sizeof *d);
    double *t = malloc(2 * n * n * sizeof *t);
    if (!a || !w || !ph || !d || !t)
        return 1;
    hk_rng r;
    hk_rng_seed(&r, 1);
    for (size_t i = 0; i < n; i++) {
        a[i] = 0.01;
        w[i] = 0.3 + 1.5 * (double)i / (double)n;
        ph[i] = 6.283185307179586 * hk_rng_uniform(&r);
        d[i] = 1e5 * (hk_rng_uniform(&r) - 0.5);
    }
    hk_newman_matrix(HK_QTF_ARITHMETIC, n, 1, d, t);
    double sink = 0, t0 = now();
    for (int s = 0; s < steps; s++)
        sink += hk_slow_drift_force(HK_QTF_ARITHMETIC, n, a, w, ph, d, 1, 0.1 * s);
    double fast = (now() - t0) / steps;
    t0 = now();
    int slow_steps = steps / 10 > 0 ? steps / 10 : 1;
    for (int s = 0; s < slow_steps; s++)
        sink += hk_qtf_force_direct(n, a, w, ph, t, 1, 0.1 * s);
    double slow = (now() - t0) / slow_steps;
    printf("n = %zu: O(n) Newman %.3g ms per step, O(n^2) double sum %.3g ms per step, "
           "ratio %.0f (checksum %.3g)\n", n, 1e3 * fast, 1e3 * slow, slow / fast, sink);
    free(a), free(w), free(ph), free(d), free(t);
    return 0;
}
