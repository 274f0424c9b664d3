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
 */
#ifndef RT_RNG_H
#define RT_RNG_H

#include <stdint.h>

typedef struct { uint64_t state, inc; } rng;

void rng_seed(rng *r, uint64_t initstate, uint64_t stream);
uint32_t rng_u32(rng *r);
double rng_uniform(rng *r);
rng rng_for_sample(uint64_t seed, int x, int y, int sample);

#endif
