/*
 * rng.c - the library's random numbers, all of them, for the studies'
 * draws and the speed sensor's noise alike: xoshiro256** (Blackman and
 * Vigna, 2018) seeded through splitmix64 (Steele, Lea and Flood, 2014),
 * written from the published algorithm descriptions.  splitmix64 is only
 * the seeding's mixer, never a stream of its own.
 */
#include "sim/rng.h"

#include <math.h>

#include "airstart/physics.h"

static uint64_t
rng_rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

/* splitmix64: spreads any 64-bit value over the whole state space, so
 * that nearby seeds and streams give unrelated states. */
static uint64_t
rng_splitmix(uint64_t *x)
{
	uint64_t z = (*x += UINT64_C(0x9e3779b97f4a7c15));

	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

void
rng_seed(rng_state *r, uint64_t seed, uint64_t stream)
{
	uint64_t x = seed;

	/* mix the stream through splitmix first so (s, t) and (t, s) differ */
	x ^= rng_splitmix(&stream);
	for (int i = 0; i < 4; i++)
		r->s[i] = rng_splitmix(&x);
}

uint64_t
rng_next(rng_state *r)
{
	uint64_t *s = r->s;
	uint64_t out = rng_rotl(s[1] * 5, 7) * 9, t = s[1] << 17;

	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rng_rotl(s[3], 45);
	return out;
}

double
rng_uniform(rng_state *r)
{
	return (double)(rng_next(r) >> 11) * 0x1.0p-53;
}

double
rng_normal(rng_state *r)
{
	double u1 = 1.0 - rng_uniform(r);   /* (0, 1]: log is finite */
	double u2 = rng_uniform(r);

	return sqrt(-2.0 * log(u1)) * cos(2.0 * AS_PI * u2);
}
