/*
 * test_sobol.c - Saltelli's scheme against closed forms, without the
 * engine: the Ishigami function (a = 7, b = 0.1; Ishigami and Homma
 * 1990, the indices as Saltelli et al. 2008 tabulate them) and a linear
 * model, whose indices are c_i^2 var_i / sum_j c_j^2 var_j; the intervals
 * hold their estimate and narrow with N; the same seed gives the same
 * numbers bit for bit, whatever order the model is asked in.
 */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/sobol.h"

static int
ishigami(void *ud, int n, int k, const double *x, double *y, char *err,
         size_t errlen)
{
	(void)ud, (void)err, (void)errlen;
	assert_int_equal(k, 3);
	for (int r = 0; r < n; r++) {
		const double *u = x + (size_t)r * 3;
		double x1 = M_PI * (2.0 * u[0] - 1.0);
		double x2 = M_PI * (2.0 * u[1] - 1.0);
		double x3 = M_PI * (2.0 * u[2] - 1.0);

		y[r] = sin(x1) + 7.0 * sin(x2) * sin(x2) +
		       0.1 * pow(x3, 4) * sin(x1);
	}
	return 0;
}

/* y = 1 x1 + 2 x2 + 3 x3 + 0 x4 with x_i uniform on [0, w_i): var_i
 * w_i^2 / 12.  The ud holds the widths; a constant 100 added, which a
 * sound estimator does not notice. */
static int
linear(void *ud, int n, int k, const double *x, double *y, char *err,
       size_t errlen)
{
	const double *w = ud, c[4] = { 1, 2, 3, 0 };

	(void)err, (void)errlen;
	for (int r = 0; r < n; r++) {
		y[r] = 100.0;
		for (int i = 0; i < k; i++)
			y[r] += c[i] * w[i] * x[(size_t)r * k + i];
	}
	return 0;
}

/* The model asked back to front, one point at a time: the same y. */
static int
ishigami_reversed(void *ud, int n, int k, const double *x, double *y,
                  char *err, size_t errlen)
{
	for (int r = n - 1; r >= 0; r--)
		ishigami(ud, 1, k, x + (size_t)r * k, y + r, err, errlen);
	return 0;
}

static void
check_in(const as_sobol_index *ix, double s1, double st, double tol)
{
	assert_near(ix->s1, s1, tol);
	assert_near(ix->st, st, tol);
	assert_true(ix->s1_lo <= ix->s1 && ix->s1 <= ix->s1_hi);
	assert_true(ix->st_lo <= ix->st && ix->st <= ix->st_hi);
	assert_true(ix->s1_hi > ix->s1_lo && ix->st_hi > ix->st_lo);
}

static void
test_ishigami(void **state)
{
	/* S1 = V_i / V and ST from V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2 */
	const double s1[3] = { 0.3139, 0.4424, 0.0 };
	const double st[3] = { 0.5576, 0.4424, 0.2437 };
	as_sobol_opts o = { .k = 3, .n = 20000, .seed = 7 };
	as_sobol s;
	char err[200];

	(void)state;
	assert_int_equal(as_sobol_run(&o, ishigami, NULL, &s, err, sizeof err),
	                 0);
	assert_int_equal(s.runs, 20000 * 5);
	assert_int_equal(s.used, 20000);
	/* V = 13.845 (from the closed form above) */
	assert_near(s.var, 13.845, 0.4);
	for (int i = 0; i < 3; i++) {
		check_in(&s.ix[i], s1[i], st[i], 0.03);
		/* the truth lies within the interval, widened by a little for the
		 * estimate's own bias at this N */
		assert_true(s.ix[i].s1_lo - 0.01 <= s1[i] &&
		            s1[i] <= s.ix[i].s1_hi + 0.01);
		assert_true(s.ix[i].st_lo - 0.01 <= st[i] &&
		            st[i] <= s.ix[i].st_hi + 0.01);
	}
}

static void
test_linear(void **state)
{
	double w[4] = { 1.0, 0.5, 2.0, 1.0 }, v[4], sum = 0.0;
	const double c[4] = { 1, 2, 3, 0 };
	as_sobol_opts o = { .k = 4, .n = 8000, .seed = 3 };
	as_sobol s;
	char err[200];

	(void)state;
	for (int i = 0; i < 4; i++)
		sum += v[i] = c[i] * c[i] * w[i] * w[i] / 12.0;
	assert_int_equal(as_sobol_run(&o, linear, w, &s, err, sizeof err), 0);
	assert_near(s.var, sum, 0.05 * sum);
	assert_near(s.mean, 100.0 + 0.5 * (1.0 + 1.0 + 6.0), 0.05);
	for (int i = 0; i < 3; i++)
		check_in(&s.ix[i], v[i] / sum, v[i] / sum, 0.03);
	/* an input the model ignores: both exactly zero (A and A_B^4 give
	 * the same y) */
	assert_true(s.ix[3].st == 0.0 && s.ix[3].st_hi == 0.0);
	assert_near(s.ix[3].s1, 0.0, 1e-12);
}

static void
test_deterministic_and_narrowing(void **state)
{
	as_sobol_opts o = { .k = 3, .n = 500, .seed = 11 };
	as_sobol a, b, big;
	char err[200];

	(void)state;
	assert_int_equal(as_sobol_run(&o, ishigami, NULL, &a, err, sizeof err),
	                 0);
	assert_int_equal(as_sobol_run(&o, ishigami_reversed, NULL, &b, err,
	                              sizeof err), 0);
	assert_memory_equal(&a, &b, sizeof a);
	o.n = 8000;
	assert_int_equal(as_sobol_run(&o, ishigami, NULL, &big, err,
	                              sizeof err), 0);
	for (int i = 0; i < 3; i++)
		assert_true(big.ix[i].st_hi - big.ix[i].st_lo <
		            a.ix[i].st_hi - a.ix[i].st_lo);
}

/* A row the model cannot answer is left out of every index; a model that
 * never varies and bad sizes are refused with what is allowed. */
static int
flat_with_hole(void *ud, int n, int k, const double *x, double *y,
               char *err, size_t errlen)
{
	(void)ud, (void)k, (void)x, (void)err, (void)errlen;
	for (int r = 0; r < n; r++)
		y[r] = r == 3 ? NAN : 1.0;
	return 0;
}

static void
test_refusals(void **state)
{
	as_sobol_opts o = { .k = 2, .n = 16, .seed = 1 };
	as_sobol s;
	char err[200];

	(void)state;
	assert_int_equal(as_sobol_run(&o, flat_with_hole, NULL, &s, err,
	                              sizeof err), -1);
	assert_non_null(strstr(err, "same value"));
	assert_non_null(strstr(err, "15 of 16 rows"));
	o.n = 4;
	assert_int_equal(as_sobol_check(&o, err, sizeof err), -1);
	assert_non_null(strstr(err, "8 to 100000"));
	o.n = 16;
	o.k = 0;
	assert_int_equal(as_sobol_check(&o, err, sizeof err), -1);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ishigami),
		cmocka_unit_test(test_linear),
		cmocka_unit_test(test_deterministic_and_narrowing),
		cmocka_unit_test(test_refusals),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
