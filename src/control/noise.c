/*
 * noise.c - splitmix64 and Box-Muller.
 */
#include "control/noise.h"

#include <math.h>

double
noise_uniform(uint64_t *state)
{
	uint64_t z = (*state += UINT64_C(0x9E3779B97F4A7C15));

	z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
	z ^= z >> 31;
	/* 53 random bits, shifted off zero */
	return ((double)(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double
noise_gauss(uint64_t *state)
{
	double u1 = noise_uniform(state), u2 = noise_uniform(state);

	return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}
