/* rng.c · PCG32 and the per-sample seeding that makes renders thread-independent
 *
 * rng_seed and rng_u32 are O'Neill's pcg32_srandom_r and pcg32_random_r from
 * the minimal C implementation (pcg-random.org), unchanged, so their output
 * can be checked against pcg32-demo.  rng_for_sample hashes its four inputs
 * with the splitmix64 finaliser (Steele, Lea, Flood 2014; constants from
 * Vigna's splitmix64.c): every input bit reaches every output bit, so pixels
 * next to each other start from unrelated states and streams.
 */
#include "rng.h"

/* PCG's 64-bit LCG multiplier (Knuth's MMIX constant). */
#define PCG_MULTIPLIER 6364136223846793005ULL

void rng_seed(rng *r, uint64_t initstate, uint64_t stream)
{
    r->state = 0u;
    r->inc = (stream << 1u) | 1u; /* the increment must be odd */
    rng_u32(r);
    r->state += initstate;
    rng_u32(r);
}

/* XSH RR: output a xorshifted, randomly rotated 32 bits of the old state. */
uint32_t rng_u32(rng *r)
{
    uint64_t oldstate = r->state;
    r->state = oldstate * PCG_MULTIPLIER + r->inc;
    uint32_t xorshifted = (uint32_t)(((oldstate >> 18u) ^ oldstate) >> 27u);
    uint32_t rot = (uint32_t)(oldstate >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31));
}

/* 32 bits times 2^-32: the largest value is 1 - 2^-32, never 1.0, and a
 * double holds every value exactly. */
double rng_uniform(rng *r)
{
    return rng_unit(rng_u32(r));
}

/* splitmix64: a golden-ratio increment, then xor-shift-multiply twice. */
uint64_t rng_mix64(uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* Chained, so each input passes through a full mix before the next joins:
 * (x, y) and (y, x), or sample s of one pixel and s + 1 of another, do not
 * collide the way a plain sum or xor would. */
uint64_t rng_hash_pixel(uint64_t seed, int x, int y, uint32_t k)
{
    uint64_t pixel = (uint64_t)(uint32_t)x << 32 | (uint32_t)y;
    return rng_mix64(rng_mix64(rng_mix64(seed) ^ pixel) ^ k);
}

rng rng_for_sample(uint64_t seed, int x, int y, int sample)
{
    uint64_t h = rng_hash_pixel(seed, x, y, (uint32_t)sample);
    rng r;
    rng_seed(&r, h, rng_mix64(h));
    return r;
}
