/*
 * noise.h - a small deterministic random generator for the speed sensor's
 * noise: splitmix64 (Steele, Lea and Flood 2014) and the Box-Muller
 * transform.  Its whole state is one integer kept in the simulation, so a
 * copied simulation draws the same numbers.
 */
#ifndef AS_CONTROL_NOISE_H
#define AS_CONTROL_NOISE_H

#include <stdint.h>

/* Next uniform number in (0, 1); advances *state. */
double noise_uniform(uint64_t *state);
/* Next standard normal number; advances *state by two draws. */
double noise_gauss(uint64_t *state);

#endif
