/* Stage 11 · Samplers: spread a pixel's samples evenly, slot by slot
 *
 * Teaches:   distributed ray tracing estimates each blur with N samples, and
 *            where they fall decides the noise: independent uniforms clump,
 *            so the error falls as N^-1/2; one sample in each of N strata,
 *            jittered inside it, or the points of a (0,m,2)-net, cover the
 *            domain evenly and make the error at an edge fall as about
 *            N^-3/4, for the same cost.  Each slot (pixel position, lens,
 *            time, a light, a gloss direction) gets a well-spread set of its
 *            own, shuffled apart from the others so that slots do not pair up
 * Slides:    "Other Visual Effects", "Gloss/Translucency" (where the random numbers come from is not in the lecture)
 * Sources:   not in the lecture: Cook, Stochastic Sampling in Computer
 *            Graphics, ACM TOG 1986 (jittered strata); Mitchell, Consequences
 *            of Stratified Sampling in Graphics, SIGGRAPH 1996 (N^-3/4 at
 *            edges); Kensler, Correlated Multi-Jittered Sampling, Pixar TM
 *            13-01, 2013 (permute()); Sobol', On the Distribution of Points
 *            in a Cube and the Approximate Evaluation of Integrals, 1967;
 *            Owen, Randomly Permuted (t,m,s)-Nets and (t,s)-Sequences, 1995;
 *            Burley, Practical Hash-based Owen Scrambling, JCGT 9(4), 2020;
 *            Pharr, Jakob & Humphreys, pbrt-v4, chapter 8 (padded samplers)
 * Builds on: common/rng.h (rng_for_sample, rng_uniform, rng_hash_pixel, rng_mix64)
 * New:       sampler_start(), sampler_1d(), sampler_2d(), sampler_names
 *
 * Every number here is a hash of (seed, pixel, slot) and of the sample's
 * index, never a generator's state carried from sample to sample, so a
 * sample's numbers do not depend on which thread took which pixel.  Only
 * the random sampler draws from the sample's generator, which
 * rng_for_sample seeds from the same inputs.
 */
#include "sampler.h"

#include <assert.h>
#include <math.h>
#include <stddef.h>

const char *const sampler_names[] = {"random", "stratified", "sobol", NULL};

/* ---------------------------------------------------------------- hashing */

/* One hash per (seed, pixel, slot): it picks the slot's shuffle and
 * scrambles.  The salt keeps it apart from rng_for_sample's chain, which
 * hashes a sample number where this hashes a slot. */
static uint64_t slot_hash(const sampler *sm, int slot)
{
    return rng_hash_pixel(sm->seed ^ 0x5a3c9e1d2b4f6a87ULL, sm->x, sm->y, (uint32_t)slot);
}

/* ---------------------------------------------------------------- random */

static void random_2d(sampler *sm, double *u, double *v)
{
    *u = rng_uniform(sm->r);
    *v = rng_uniform(sm->r);
}

/* ---------------------------------------------------------------- stratified */

/* Element i of a permutation of 0 .. n-1 chosen by `seed`, without a table:
 * Kensler's permute() (2013) as pbrt-v4's PermutationElement.  The rounds are
 * bijections on the w-bit numbers (w the bits of n - 1: xor with a shifted
 * copy of the masked value, multiply by an odd number); a result >= n is fed
 * through again ("cycle walking") until it lands below n, which keeps the map
 * a bijection on 0 .. n-1.  The last step rotates by the seed. */
static uint32_t permutation_element(uint32_t i, uint32_t n, uint32_t seed)
{
    uint32_t w = n - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    do {
        i ^= seed;
        i *= 0xe170893d;
        i ^= seed >> 16;
        i ^= (i & w) >> 4;
        i ^= seed >> 8;
        i *= 0x0929eb3f;
        i ^= seed >> 23;
        i ^= (i & w) >> 1;
        i *= 1 | seed >> 27;
        i *= 0x6935fa69;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3;
        i ^= (i & w) >> 2;
        i *= 0xc860a3df;
        i &= w;
        i ^= i >> 5;
    } while (i >= n);
    return (i + seed) % n;
}

/* The columns of the 2D grid of n strata: the largest divisor of n not above
 * √n, so the grid is as square as n allows (4 × 4 for 16, 3 × 4 for 12,
 * 1 × 7 for 7). */
static int grid_columns(int n)
{
    long long nx = (long long)sqrt((double)n); /* then exact: the root's rounding */
    while (nx * nx > n)
        nx--;
    while ((nx + 1) * (nx + 1) <= n)
        nx++;
    while (n % nx != 0)
        nx--;
    return (int)nx;
}

/* The point of sample sm->index in a slot cut into nx × ny = N strata (a 1D
 * slot is N × 1): the slot's shuffle picks the sample's stratum, so that the
 * N samples take the N strata once each and the pairing with other slots
 * is random, and the sample's jitter (32 random bits per axis) places it
 * inside.  Both come from `h`, the slot's hash. */
static void jittered_stratum(const sampler *sm, uint64_t h, int nx, int ny, double *u, double *v)
{
    uint64_t jitter = rng_mix64(h + (uint64_t)sm->index); /* this sample's own bits in this slot */
    /* TODO 11.7: stratification: the stratum of this sample, jittered inside it */
    *u = rng_unit((uint32_t)jitter); *v = rng_unit((uint32_t)(jitter >> 32));
}

static void stratified_2d(const sampler *sm, uint64_t h, double *u, double *v)
{
    int nx = grid_columns(sm->spp);
    jittered_stratum(sm, h, nx, sm->spp / nx, u, v);
}

static double stratified_1d(const sampler *sm, uint64_t h)
{
    double u, unused;
    jittered_stratum(sm, h, sm->spp, 1, &u, &unused);
    return u;
}

/* ---------------------------------------------------------------- Sobol' */

static uint32_t reverse_bits(uint32_t v)
{
    v = (v >> 16) | (v << 16);
    v = ((v & 0xff00ff00u) >> 8) | ((v & 0x00ff00ffu) << 8);
    v = ((v & 0xf0f0f0f0u) >> 4) | ((v & 0x0f0f0f0fu) << 4);
    v = ((v & 0xccccccccu) >> 2) | ((v & 0x33333333u) << 2);
    v = ((v & 0xaaaaaaaau) >> 1) | ((v & 0x55555555u) << 1);
    return v;
}

/* Owen's nested uniform scramble of the 32 binary digits of v, the way
 * Burley hashes it (nested_uniform_scramble): reverse the bits, so that the
 * digit that weighs most is bit 0; then every step (add the seed, multiply
 * by an odd number, xor with v times an even number) is a bijection that
 * flips bit j or not depending only on bits 0 .. j-1, since carries only
 * move up.  Reversed back, each digit is flipped depending on the digits
 * above it, which is Owen's rule.  The constants are Vegdahl's improved
 * Laine-Karras hash, as in pbrt-v4's FastOwenScrambler: Burley's original
 * ones leave the two points of a pixel of 2 correlated inside their halves
 * (r about -0.1: sampler_test.c's sobol_points_are_owen_scrambled_not_just_shifted). */
static uint32_t owen_scramble(uint32_t v, uint32_t seed)
{
    v = reverse_bits(v);
    v ^= v * 0x3d20adea;
    v += seed;
    v *= (seed >> 16) | 1;
    v ^= v * 0x05526c56;
    v ^= v * 0x53a22864;
    return reverse_bits(v);
}

/* Sobol' dimension 0, the van der Corput sequence: the index's bits
 * mirrored about the binary point. */
static uint32_t sobol_dim0(uint32_t i)
{
    return reverse_bits(i);
}

/* Sobol' dimension 1: the index's bits through the Pascal matrix mod 2, whose
 * column k is v_k = v_{k-1} xor v_{k-1} >> 1 from v_0 = 1/2.  With dimension
 * 0 it is a (0,2)-sequence: every aligned run of 2^m indices is a
 * (0,m,2)-net, one point in every 2^a × 2^b box of area 2^-m.  (Ahmed,
 * EGSR 2024, gets the same product in five shift-and-xor steps on the
 * reversed index: 30 instead of 45 ns a 2D call here; the loop is the
 * definition.) */
static uint32_t sobol_dim1(uint32_t i)
{
    uint32_t x = 0;
    for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
        if (i & 1)
            x ^= v;
    return x;
}

/* The index's own Owen scramble maps 0 .. 2^k-1 onto an aligned run of 2^k
 * indices (digit j is flipped depending on the digits above it only, and
 * above k they are all 0), so each aligned prefix of the pixel's samples
 * stays a net, and the slots are paired by a random nested permutation.
 * Not every pairing is possible (the price of the nets in the prefixes;
 * sampler_test.c measures it), but no two slots keep the same order.  The
 * two coordinates are then scrambled with seeds of their own; scrambling
 * keeps a net a net. */
static void sobol_slot(const sampler *sm, uint64_t h, uint32_t *a, uint32_t *b)
{
    uint32_t i = owen_scramble((uint32_t)sm->index, (uint32_t)h);
    *a = owen_scramble(sobol_dim0(i), (uint32_t)(h >> 32));
    if (b)
        *b = owen_scramble(sobol_dim1(i), (uint32_t)rng_mix64(h));
}

/* ---------------------------------------------------------------- the interface */

void sampler_start(sampler *sm, sampler_kind kind, int spp, uint64_t seed, int x, int y, int index, rng *r)
{
    /* Up to 2^21 strata, (s + j) / n < 1 for every stratum s < n and jitter
     * j <= 1 - 2^-32: s + j is exact in 53 bits, and the quotient is at most
     * 1 - 2^-53, which a double holds (--spp stops at 2^20). */
    assert(spp >= 1 && spp <= 1 << 21 && index >= 0 && index < spp);
    assert(kind != SAMPLER_RANDOM || r);
    *sm = (sampler){.kind = kind, .spp = spp, .seed = seed, .x = x, .y = y, .index = index, .dim = 0, .r = r};
}

double sampler_1d(sampler *sm)
{
    int slot = sm->dim++;
    switch (sm->kind) {
    case SAMPLER_STRATIFIED:
        return stratified_1d(sm, slot_hash(sm, slot));
    case SAMPLER_SOBOL: {
        uint32_t a;
        sobol_slot(sm, slot_hash(sm, slot), &a, NULL);
        return rng_unit(a);
    }
    case SAMPLER_RANDOM:
    default:
        return rng_uniform(sm->r);
    }
}

void sampler_2d(sampler *sm, double *u, double *v)
{
    int slot = sm->dim++;
    switch (sm->kind) {
    case SAMPLER_STRATIFIED:
        stratified_2d(sm, slot_hash(sm, slot), u, v);
        return;
    case SAMPLER_SOBOL: {
        uint32_t a, b;
        sobol_slot(sm, slot_hash(sm, slot), &a, &b);
        *u = rng_unit(a);
        *v = rng_unit(b);
        return;
    }
    case SAMPLER_RANDOM:
    default:
        random_2d(sm, u, v);
        return;
    }
}
