/* rng.c -- xoshiro256** 1.0 seeded by SplitMix64: the same numbers on every
 * platform (unsigned 64-bit arithmetic only), documented in waves.md. */
#include "waves.h"

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

/* SplitMix64 (Steele, Lea & Flood 2014), as recommended by the xoshiro
 * authors for filling the state from one seed: it never gives the all-zero
 * state that xoshiro cannot leave. */
static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

void hk_rng_seed(hk_rng *rng, uint64_t seed)
{
    uint64_t x = seed;
    for (int i = 0; i < 4; i++)
        rng->s[i] = splitmix64(&x);
}

uint64_t hk_rng_next(hk_rng *rng)
{
    uint64_t *s = rng->s;
    uint64_t result = rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double hk_rng_uniform(hk_rng *rng)
{
    /* 2^-53 is exact in binary64, and so is every integer below 2^53, so
     * the product is the same everywhere. */
    return (double)(hk_rng_next(rng) >> 11) * 0x1.0p-53;
}
