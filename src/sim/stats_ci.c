/*
 * stats_ci.c - a rate's and a quantile's interval (stats.h).
 */
#include "airstart/stats.h"

#include <math.h>

void
as_wilson(long k, long n, double z, double *lo, double *hi)
{
	double p, z2n, mid, half;

	if (n < 1 || k < 0 || k > n) {
		*lo = *hi = NAN;
		return;
	}
	p = (double)k / (double)n;
	z2n = z * z / (double)n;
	mid = (p + z2n / 2) / (1 + z2n);
	half = z / (1 + z2n) * sqrt(p * (1 - p) / (double)n + z2n / (4 * n));
	/* at k = 0 or k = n the bound is exactly 0 or 1; rounding must not
	 * put it a hair outside */
	*lo = k == 0 ? 0 : fmax(0, mid - half);
	*hi = k == n ? 1 : fmin(1, mid + half);
}

/* P(X = j) for X ~ Binomial(n, p), through logs: n may be large */
static double
binom_pmf(long j, long n, double p)
{
	double lc = lgamma((double)n + 1) - lgamma((double)j + 1) -
	            lgamma((double)(n - j) + 1);

	return exp(lc + (double)j * log(p) + (double)(n - j) * log1p(-p));
}

double
as_quantile_ranks(long n, double p, double conf, long *lo, long *hi)
{
	double tail = (1 - conf) / 2, cdf = 0, at_lo = 0;
	long l = 0, u = 0;

	*lo = *hi = 0;
	if (n < 1 || !(p > 0 && p < 1) || !(conf > 0 && conf < 1))
		return -1;
	/* cdf after adding j is P(X <= j): the lower rank l is the largest
	 * with P(X <= l - 1) <= tail, the upper u the least with
	 * P(X <= u - 1) >= 1 - tail */
	for (long j = 0; j <= n && u == 0; j++) {
		cdf += binom_pmf(j, n, p);
		if (cdf <= tail) {
			l = j + 1;
			at_lo = cdf;
		}
		if (cdf >= 1 - tail)
			u = j + 1;
	}
	if (l < 1 || u < 1 || u > n)
		return -1;
	*lo = l;
	*hi = u;
	/* P(X <= u - 1) is the cdf where the loop stopped */
	return cdf - at_lo;
}

int
as_quantile_interval(const double *sorted, long n, double p, double conf,
                     double *lo, double *hi)
{
	long l, u;

	if (as_quantile_ranks(n, p, conf, &l, &u) < 0) {
		*lo = *hi = NAN;
		return -1;
	}
	*lo = sorted[l - 1];
	*hi = sorted[u - 1];
	return 0;
}
