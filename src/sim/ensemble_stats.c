/*
 * ensemble_stats.c - the spread of an ensemble's answers: how many
 * members gave each whole-number answer (starts per receiver), and the
 * nearest-rank quantiles of a measured one (a volume, air per start),
 * which are always some member's own answer, so "p90" reads as "enough
 * for 90 % of the members".
 */
#include "airstart/ensemble.h"

#include <math.h>
#include <stdlib.h>

static int
ens_cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y ? 1 : 0;
}

int
as_ens_histogram(const int *v, int n, as_ens_bin *bins, int maxbins)
{
	int used = 0;

	for (int i = 0; i < n; i++) {
		int b = 0;

		while (b < used && bins[b].value != v[i])
			b++;
		if (b == used) {
			if (used == maxbins)
				continue;
			bins[used].value = v[i];
			bins[used++].count = 0;
		}
		bins[b].count++;
	}
	/* insertion sort, largest value first: a handful of bins */
	for (int i = 1; i < used; i++) {
		as_ens_bin x = bins[i];
		int j = i;

		for (; j > 0 && bins[j - 1].value < x.value; j--)
			bins[j] = bins[j - 1];
		bins[j] = x;
	}
	return used;
}

double
as_ens_quantile(const double *v, int n, double p)
{
	double *s = n > 0 ? malloc((size_t)n * sizeof *s) : NULL, q;
	int m = 0;
	long rank;

	if (s == NULL || !(p > 0.0 && p <= 1.0)) {
		free(s);
		return NAN;
	}
	for (int i = 0; i < n; i++)
		if (!isnan(v[i]))
			s[m++] = v[i];
	if (m == 0) {
		free(s);
		return NAN;
	}
	qsort(s, (size_t)m, sizeof *s, ens_cmp_double);
	/* the least rank r with r / m >= p; the small allowance keeps 0.9 *
	 * 10 from rounding up to rank 10 */
	rank = (long)ceil(p * m - 1e-9);
	rank = rank < 1 ? 1 : rank > m ? m : rank;
	q = s[rank - 1];
	free(s);
	return q;
}
