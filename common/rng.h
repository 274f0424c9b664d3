/* rng.h · PCG32 random numbers (O'Neill, "PCG: A Family of Simple Fast
 * Space-Efficient Statistically Good Algorithms", 2014; pcg32 XSH RR 64/32)
 *
 * Every pixel sample gets its own generator, seeded from (user seed, pixel,
 * sample) by rng_for_sample, so the image does not depend on which thread
 * rendered which pixel or in what order.
 *
 *   rng_seed(r, state, stream)   pcg32_srandom_r
 *   rng_u32(r)                   uniform in [0, 2^32)
 *   rng_uniform(r)               uniform double in [0, 1) (32 random bits)
 *   rng_for_sample(seed, x, y, sample)  a generator for one pixel sample
 *   rng_mix64(z)                 splitmix64's finaliser (Steele, Lea & Flood
 *                                2014): every input bit reaches every output bit
 *   rng_hash_pixel(seed, x, y, k)  a 64-bit hash of (seed, pixel, k), the chain
 *                                rng_for_sample seeds from (k its sample); other
 *                                per-pixel randomness (stage 11's sampler slots)
 *                                hashes with it, under a seed of its own
 *   rng_unit(bits)               32 bits as a double in [0, 1): bits · 2^-32
 */
#ifndef RT_RNG_H
#define RT_RNG_H

#include <stdint.h>

typedef struct { uint64_t state, inc; } rng;

void rng_seed(rng *r, uint64_t initstate, uint64_t stream);
uint32_t rng_u32(rng *r);
double rng_uniform(rng *r);
rng rng_for_sample(uint64_t seed, int x, int y, int sample);
uint64_t rng_mix64(uint64_t z);
uint64_t rng_hash_pixel(uint64_t seed, int x, int y, uint32_t k);
static inline double rng_unit(uint32_t bits) { return bits * 0x1p-32; }

#endif
