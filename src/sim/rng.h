/*
 * rng.h - the engine library's own pseudo-random generator: xoshiro256**
 * seeded through splitmix64, so that a (seed, stream) pair always gives
 * the same numbers on every platform and in every thread.  The state
 * lives in the caller's struct (a study's draw, the speed sensor's noise
 * in the controller's state, so a copied simulation draws the same
 * numbers); there is no global generator, and no other one in the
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

/* The stream the speed sensor's noise draws from, for control.seed
 * (control_hook.c).  The studies seed their draws with streams that are
 * run or start indices, from 0 up; this one is far beyond any of them, so
 * an ensemble's seed 1 and a sensor's control.seed 1 never share their
 * numbers. */
#define RNG_STREAM_SENSOR UINT64_C(0x73656e736f72)   /* "sensor" */

#endif
