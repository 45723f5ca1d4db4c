/*
 * sobol.c - Saltelli's scheme for the first-order and total Sobol
 * indices (sobol.h): the sample matrices, the estimators (Saltelli 2010
 * for the first order, Jansen for the total) and their bootstrap
 * percentile intervals over the N rows.
 */
#include "airstart/sobol.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/rng.h"

/* The bootstrap's stream of the seed: far beyond the rows' streams
 * (0 .. AS_SOBOL_MAX_N), so a resample never reuses a row's numbers. */
#define SOBOL_STREAM_BOOT UINT64_C(0x626f6f74)   /* "boot" */
#define SOBOL_RESAMPLES 1000

int
as_sobol_check(const as_sobol_opts *o, char *err, size_t errlen)
{
	if (o->k < 1 || o->k > AS_SOBOL_MAX_K) {
		snprintf(err, errlen, "Sobol indices of 1 to %d inputs, not %d",
		         AS_SOBOL_MAX_K, o->k);
		return -1;
	}
	if (o->n < AS_SOBOL_MIN_N || o->n > AS_SOBOL_MAX_N) {
		snprintf(err, errlen, "--sobol %d: give %d to %d rows (each costs "
		         "k + 2 runs)", o->n, AS_SOBOL_MIN_N, AS_SOBOL_MAX_N);
		return -1;
	}
	return 0;
}

void
as_sobol_points(const as_sobol_opts *o, double *x)
{
	size_t k = (size_t)o->k, n = (size_t)o->n;
	double *a = x, *b = x + n * k;

	for (size_t j = 0; j < n; j++) {
		rng_state r;

		/* A's row then B's from one stream: row j is the same whatever N */
		rng_seed(&r, o->seed, (uint64_t)j);
		for (size_t c = 0; c < k; c++)
			a[j * k + c] = rng_uniform(&r);
		for (size_t c = 0; c < k; c++)
			b[j * k + c] = rng_uniform(&r);
	}
	for (size_t i = 0; i < k; i++) {
		double *ab = x + (2 + i) * n * k;

		memcpy(ab, a, n * k * sizeof *x);
		for (size_t j = 0; j < n; j++)
			ab[j * k + i] = b[j * k + i];
	}
}

/* The indices from the rows rows[0..m) (a row may repeat: a resample).
 * s1 and st get k numbers each; -1 when the rows do not vary. */
static int
sobol_indices(const double *y, int n, int k, const int *rows, int m,
              double *mean, double *var, double *s1, double *st)
{
	const double *ya = y, *yb = y + n;
	double sum = 0.0, ss = 0.0, mu, v;

	for (int t = 0; t < m; t++)
		sum += ya[rows[t]] + yb[rows[t]];
	mu = sum / (2.0 * m);
	/* about the mean: the metric's offset (4 kg of air) does not swamp
	 * a variance of a few grams squared */
	for (int t = 0; t < m; t++) {
		double da = ya[rows[t]] - mu, db = yb[rows[t]] - mu;

		ss += da * da + db * db;
	}
	v = ss / (2.0 * m - 1.0);
	*mean = mu;
	*var = v;
	if (!(v > 0.0))
		return -1;
	for (int i = 0; i < k; i++) {
		const double *yab = y + (size_t)(2 + i) * (size_t)n;
		double f = 0.0, tt = 0.0;

		for (int t = 0; t < m; t++) {
			int j = rows[t];
			double d = ya[j] - yab[j];

			f += (yb[j] - mu) * (yab[j] - ya[j]);
			tt += d * d;
		}
		s1[i] = f / m / v;
		st[i] = tt / (2.0 * m) / v;
	}
	return 0;
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

/* The nearest-rank interval of sorted v[0..r) at level. */
static void
sobol_interval(double *v, int r, double level, double *lo, double *hi)
{
	double tail = (1.0 - level) / 2.0;
	int a = (int)floor(tail * r), b = (int)ceil((1.0 - tail) * r) - 1;

	qsort(v, (size_t)r, sizeof *v, cmp_double);
	a = a < 0 ? 0 : a >= r ? r - 1 : a;
	b = b < a ? a : b >= r ? r - 1 : b;
	*lo = v[a];
	*hi = v[b];
}

/* Every resample's indices, then each index's interval. */
static int
sobol_bootstrap(const as_sobol_opts *o, const double *y, const int *used,
                int m, as_sobol *out)
{
	int k = o->k, r = o->resamples > 0 ? o->resamples : SOBOL_RESAMPLES;
	int *rows = malloc((size_t)m * sizeof *rows);
	double *bs1 = malloc((size_t)r * (size_t)k * sizeof *bs1);
	double *bst = malloc((size_t)r * (size_t)k * sizeof *bst);
	double *col = malloc((size_t)r * sizeof *col);
	int got = 0;

	if (rows == NULL || bs1 == NULL || bst == NULL || col == NULL) {
		free(rows), free(bs1), free(bst), free(col);
		return -1;
	}
	for (int b = 0; b < r; b++) {
		rng_state g;
		double mu, v;

		rng_seed(&g, o->seed, SOBOL_STREAM_BOOT + (uint64_t)b);
		for (int t = 0; t < m; t++)
			rows[t] = used[(int)(rng_uniform(&g) * m)];
		/* a resample of rows that happen not to vary is left out */
		if (sobol_indices(y, o->n, k, rows, m, &mu, &v,
		                  bs1 + (size_t)got * k, bst + (size_t)got * k) == 0)
			got++;
	}
	for (int i = 0; i < k && got > 0; i++) {
		as_sobol_index *x = &out->ix[i];

		for (int b = 0; b < got; b++)
			col[b] = bs1[(size_t)b * k + i];
		sobol_interval(col, got, out->level, &x->s1_lo, &x->s1_hi);
		for (int b = 0; b < got; b++)
			col[b] = bst[(size_t)b * k + i];
		sobol_interval(col, got, out->level, &x->st_lo, &x->st_hi);
	}
	free(rows), free(bs1), free(bst), free(col);
	return got > 0 ? 0 : -1;
}

int
as_sobol_estimate(const as_sobol_opts *o, const double *y, as_sobol *out,
                  char *err, size_t errlen)
{
	int n = o->n, k = o->k, m = 0, *used;
	double s1[AS_SOBOL_MAX_K], st[AS_SOBOL_MAX_K];

	memset(out, 0, sizeof *out);
	if (as_sobol_check(o, err, errlen) != 0)
		return -1;
	out->k = k;
	out->n = n;
	out->runs = n * (k + 2);
	out->level = o->level > 0.0 && o->level < 1.0 ? o->level : 0.95;
	if ((used = malloc((size_t)n * sizeof *used)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	for (int j = 0; j < n; j++) {
		int ok = isfinite(y[j]) && isfinite(y[n + j]);

		for (int i = 0; ok && i < k; i++)
			ok = isfinite(y[(size_t)(2 + i) * n + j]);
		if (ok)
			used[m++] = j;
	}
	out->used = m;
	if (m < 2 || sobol_indices(y, n, k, used, m, &out->mean, &out->var, s1,
	                           st) != 0) {
		snprintf(err, errlen, m < 2 ? "%d of %d rows have a value: no "
		         "variance to share out" : "the model gives the same value "
		         "at every point (%d of %d rows): no variance to share out",
		         m, n);
		free(used);
		return -1;
	}
	for (int i = 0; i < k; i++) {
		out->ix[i].s1 = s1[i];
		out->ix[i].st = st[i];
	}
	if (sobol_bootstrap(o, y, used, m, out) != 0) {
		snprintf(err, errlen, "out of memory");
		free(used);
		return -1;
	}
	free(used);
	return 0;
}

int
as_sobol_run(const as_sobol_opts *o, as_sobol_model model, void *ud,
             as_sobol *out, char *err, size_t errlen)
{
	size_t runs;
	double *x, *y;
	int rc;

	memset(out, 0, sizeof *out);
	if (as_sobol_check(o, err, errlen) != 0)
		return -1;
	runs = (size_t)o->n * (size_t)(o->k + 2);
	x = malloc(runs * (size_t)o->k * sizeof *x);
	y = malloc(runs * sizeof *y);
	if (x == NULL || y == NULL) {
		free(x), free(y);
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	as_sobol_points(o, x);
	for (size_t r = 0; r < runs; r++)
		y[r] = NAN;
	rc = model(ud, (int)runs, o->k, x, y, err, errlen);
	if (rc == 0)
		rc = as_sobol_estimate(o, y, out, err, errlen);
	free(x), free(y);
	return rc;
}
