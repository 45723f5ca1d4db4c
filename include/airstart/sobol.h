/*
 * sobol.h - variance-based sensitivity: the first-order and total Sobol
 * indices of a model y = f(u), u uniform on [0,1)^k, by Saltelli's
 * sampling scheme, with a bootstrap confidence interval.
 *
 * Two independent N x k sample matrices A and B and, for each input i,
 * A_B^i (A with its column i taken from B): N (k + 2) model runs.  The
 * first-order index by Saltelli 2010's estimator,
 *     S1_i = mean_j( (f(B)_j - m) (f(A_B^i)_j - f(A)_j) ) / V,
 * the total index by Jansen's,
 *     ST_i = mean_j( (f(A)_j - f(A_B^i)_j)^2 ) / 2 / V,
 * m and V the mean and variance of f over the rows of A and B together
 * (m subtracted, which leaves the estimate unbiased and keeps a large
 * offset of the metric from swamping it).  The interval
 * is the percentile interval of the indices recomputed on resamples of
 * the N rows (with replacement), seeded, so every number here depends on
 * (seed, N, the model's values) alone: not on threads or on the order the
 * model's runs finish in.
 *
 * Pure: the model is a callback; nothing prints or keeps state.
 */
#ifndef AIRSTART_SOBOL_H
#define AIRSTART_SOBOL_H

#include <stddef.h>
#include <stdint.h>

#define AS_SOBOL_MAX_K 32         /* inputs */
#define AS_SOBOL_MIN_N 8          /* rows: a variance needs a few */
#define AS_SOBOL_MAX_N 100000

/* The model at n points: x holds n rows of k inputs in [0,1) (row r at
 * x + r * k); it writes y[0..n), NAN where it has no value (a row with a
 * NAN anywhere is left out of every index).  0, or -1 with why in err
 * (the run as a whole stops), or another negative number it chooses
 * (returned as it is: an interrupt). */
typedef int (*as_sobol_model)(void *ud, int n, int k, const double *x,
                              double *y, char *err, size_t errlen);

typedef struct as_sobol_opts {
	int k;                /* inputs, 1 .. AS_SOBOL_MAX_K */
	int n;                /* rows, AS_SOBOL_MIN_N .. AS_SOBOL_MAX_N */
	uint64_t seed;        /* of A and B and of the bootstrap */
	int resamples;        /* bootstrap resamples; <= 0: 1000 */
	double level;         /* of the interval; <= 0: 0.95 */
} as_sobol_opts;

typedef struct as_sobol_index {
	double s1, s1_lo, s1_hi;  /* first order and its interval */
	double st, st_lo, st_hi;  /* total and its interval */
} as_sobol_index;

typedef struct as_sobol {
	int k, n;
	int runs;             /* model runs, n (k + 2) */
	int used;             /* rows with every value (the others left out) */
	double mean, var;     /* of f over A and B, the rows used */
	double level;
	as_sobol_index ix[AS_SOBOL_MAX_K];
} as_sobol;

/* k 1 .. max, n in range.  0, or -1 with what is allowed. */
int as_sobol_check(const as_sobol_opts *o, char *err, size_t errlen);

/* The N (k + 2) points of Saltelli's scheme, row-major into x (runs * k):
 * A's rows, then B's, then A_B^1's ... A_B^k's.  Row j of A and of B are
 * drawn from (seed, j) alone. */
void as_sobol_points(const as_sobol_opts *o, double *x);

/* The indices from the model's values at those points (y in the order of
 * as_sobol_points).  0, or -1 with why (fewer than 2 rows with values, a
 * model that does not vary: no variance to share out). */
int as_sobol_estimate(const as_sobol_opts *o, const double *y,
                      as_sobol *out, char *err, size_t errlen);

/* Both: the points, model once with all of them, the estimate.  0, -1
 * with why, or the model's own negative return. */
int as_sobol_run(const as_sobol_opts *o, as_sobol_model model, void *ud,
                 as_sobol *out, char *err, size_t errlen);

#endif
