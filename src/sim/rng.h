/*
 * rng.h - the engine library's own pseudo-random generator: xoshiro256**
 * seeded through splitmix64, so that a (seed, stream) pair always gives
 * the same numbers on every platform and in every thread; and the speed
 * sensor's noise, splitmix64 on a one-word state.  The state lives in the
 * caller's struct; there is no global generator, and no other one in the
 * library.
 */
#ifndef AS_SIM_RNG_H
#define AS_SIM_RNG_H

#include <stdint.h>

typedef struct rng_state {
	uint64_t s[4];
} rng_state;

/* Seed from a user seed and a stream number (a run or start index):
 * different streams of one seed are independent for practical purposes. */
void rng_seed(rng_state *r, uint64_t seed, uint64_t stream);
uint64_t rng_next(rng_state *r);
/* Uniform on [0, 1), 53 random bits. */
double rng_uniform(rng_state *r);
/* Standard normal (Box-Muller; two uniforms per draw, no cached state so a
 * copy of the struct is the whole generator). */
double rng_normal(rng_state *r);

/* The speed sensor's noise (control_hook.c): its whole state is one
 * integer kept in the simulation, so a copied simulation draws the same
 * numbers.  Uniform in (0, 1), and standard normal (Box-Muller, two draws
 * each); both advance *state. */
double rng_sensor_uniform(uint64_t *state);
double rng_sensor_gauss(uint64_t *state);

#endif
