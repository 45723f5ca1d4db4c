/*
 * test_stats.c - a rate's Wilson interval and a quantile's interval from
 * order statistics, against numbers worked by hand and published tables.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "airstart/stats.h"

/* 8 of 10 at 95 %: centre (8 + z^2/2) / (10 + z^2) = 0.716741, half
 * z sqrt(8 * 2 / 10 + z^2 / 4) / (10 + z^2) = 0.226581 (by hand): the
 * interval 0.4902 .. 0.9433 */
static void
test_wilson_hand(void **state)
{
	double lo, hi;

	(void)state;
	as_wilson(8, 10, AS_Z95, &lo, &hi);
	assert_float_equal(lo, 0.49016, 5e-5);
	assert_float_equal(hi, 0.94331, 5e-5);
	/* none and all: one bound exact, the other 1 / (1 + n / z^2) */
	as_wilson(0, 10, AS_Z95, &lo, &hi);
	assert_true(lo == 0);
	assert_float_equal(hi, 1 / (1 + 10 / (AS_Z95 * AS_Z95)), 1e-12);
	as_wilson(10, 10, AS_Z95, &lo, &hi);
	assert_true(hi == 1);
	assert_float_equal(lo, 1 - 1 / (1 + 10 / (AS_Z95 * AS_Z95)), 1e-12);
}

/* many trials: Wilson tends to the normal interval p +- z sqrt(pq/n) */
static void
test_wilson_large_n(void **state)
{
	double lo, hi, half = AS_Z95 * sqrt(0.3 * 0.7 / 1e7);

	(void)state;
	as_wilson(3000000, 10000000, AS_Z95, &lo, &hi);
	assert_float_equal(lo, 0.3 - half, 1e-7);
	assert_float_equal(hi, 0.3 + half, 1e-7);
	as_wilson(3, 2, AS_Z95, &lo, &hi);
	assert_true(isnan(lo) && isnan(hi));
	as_wilson(0, 0, AS_Z95, &lo, &hi);
	assert_true(isnan(lo) && isnan(hi));
}

/* the median of 100 at 95 %: X(40) .. X(61), coverage 0.9648 (the
 * standard table; B(39; 100, 1/2) = 0.0176, B(60) = 0.9824) */
static void
test_median_ranks_100(void **state)
{
	long lo, hi;
	double cover;

	(void)state;
	cover = as_quantile_ranks(100, 0.5, 0.95, &lo, &hi);
	assert_int_equal(lo, 40);
	assert_int_equal(hi, 61);
	assert_float_equal(cover, 0.9648, 1e-4);
}

/* five runs cannot bound a median at 95 %: the widest interval X(1) ..
 * X(5) covers 1 - 2/32 = 0.9375; at 90 % they can, with exactly that */
static void
test_too_few(void **state)
{
	long lo, hi;
	double v[5] = { 1, 2, 3, 4, 5 }, a, b;

	(void)state;
	assert_true(as_quantile_ranks(5, 0.5, 0.95, &lo, &hi) < 0);
	assert_int_equal(lo, 0);
	assert_int_equal(as_quantile_interval(v, 5, 0.5, 0.95, &a, &b), -1);
	assert_true(isnan(a) && isnan(b));
	assert_float_equal(as_quantile_ranks(5, 0.5, 0.90, &lo, &hi),
	                   0.9375, 1e-12);
	assert_int_equal(lo, 1);
	assert_int_equal(hi, 5);
	assert_int_equal(as_quantile_interval(v, 5, 0.5, 0.90, &a, &b), 0);
	assert_true(a == 1 && b == 5);
}

/* the 95 % quantile of 1000: the ranks straddle 950 and the coverage is
 * at least asked for, each tail at most 2.5 %, checked another way than
 * the code sums it: the misses Y = n - X ~ Binomial(n, 0.05) by their
 * recurrence from P(Y = 0) = 0.95^n, so P(X <= j) = 1 - P(Y <= n-j-1) */
static void
test_high_quantile_1000(void **state)
{
	enum { N = 1000 };
	static double cdf_y[N + 1];
	long lo, hi;
	double q = 0.05, pmf = pow(1 - q, N), cdf = 0, below_lo, below_hi,
	       cover;

	(void)state;
	for (long k = 0; k <= N; k++) {
		cdf += pmf;
		cdf_y[k] = cdf;
		pmf *= (double)(N - k) / (double)(k + 1) * q / (1 - q);
	}
	cover = as_quantile_ranks(N, 1 - q, 0.95, &lo, &hi);
	assert_true(lo < 950 && hi > 950);
	below_lo = 1 - cdf_y[N - lo];
	below_hi = 1 - cdf_y[N - hi];
	assert_true(below_lo <= 0.025 + 1e-9);
	assert_true(below_hi >= 0.975 - 1e-9);
	/* one rank further out would not have done */
	assert_true(1 - cdf_y[N - lo - 1] > 0.025);
	assert_true(1 - cdf_y[N - hi + 1] < 0.975);
	assert_float_equal(cover, below_hi - below_lo, 1e-9);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_wilson_hand),
		cmocka_unit_test(test_wilson_large_n),
		cmocka_unit_test(test_median_ranks_100),
		cmocka_unit_test(test_too_few),
		cmocka_unit_test(test_high_quantile_1000),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
