/*
 * illinois.h - the Illinois variant of regula falsi on a bracket, shared
 * by the stepper's searches on a step's dense output (an event's root,
 * the speed's crest, a sample's instant in a step in crank angle).
 *
 * The bracket [a, b] holds g(a) < 0 <= g(b).  Each guess is the secant's
 * root; an end kept twice in a row has its value halved, so the guesses
 * do not creep up on the root from one side only.
 */
#ifndef AS_SIM_ILLINOIS_H
#define AS_SIM_ILLINOIS_H

typedef struct illinois {
	double a, b, ga, gb;
	int side;   /* which end the last guess replaced: -1 a, 1 b, 0 none */
} illinois;

static inline void
illinois_init(illinois *il, double a, double ga, double b, double gb)
{
	il->a = a;
	il->b = b;
	il->ga = ga;
	il->gb = gb;
	il->side = 0;
}

/* The next guess, strictly inside the bracket. */
static inline double
illinois_guess(const illinois *il)
{
	double c = (il->a * il->gb - il->b * il->ga) / (il->gb - il->ga);

	return c > il->a && c < il->b ? c : 0.5 * (il->a + il->b);
}

/* The bracket narrowed by the value gc at the guess c. */
static inline void
illinois_keep(illinois *il, double c, double gc)
{
	if (gc >= 0.0) {
		il->b = c;
		il->gb = gc;
		if (il->side == 1)
			il->ga *= 0.5;
		il->side = 1;
	} else {
		il->a = c;
		il->ga = gc;
		if (il->side == -1)
			il->gb *= 0.5;
		il->side = -1;
	}
}

#endif
