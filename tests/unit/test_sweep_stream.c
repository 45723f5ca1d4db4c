/*
 * test_sweep_stream.c - a sweep hands its rows out as they finish, in run
 * order, each once and whole (as_sweep_set_row_fn), on any thread count;
 * a row function that fails stops the sweep; the summary's figures
 * (as_sweep_stat_*) are the metrics' own quantiles, named by the CSV's
 * unit-suffixed columns (as_metric_column).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "airstart/metrics.h"
#include "airstart/scenario.h"
#include "airstart/stats.h"

#define N_RUNS 12

typedef struct seen {
	const as_sweep *sw;
	long order[N_RUNS + 4];
	char line[N_RUNS + 4][4096];
	int n;
	int stop_at;               /* return 1 at this row; -1 never */
} seen;

static int
on_row(void *ud, long j)
{
	seen *s = ud;

	if (s->n < N_RUNS + 4) {
		s->order[s->n] = j;
		/* the row as it is when given: it must already be final */
		as_sweep_csv_row(s->sw, j, s->line[s->n], sizeof s->line[0]);
	}
	s->n++;
	return j == s->stop_at;
}

static as_sweep *
new_sweep_of(int threads, int runs)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_sweep *sw;

	assert_non_null(sc);
	sw = as_sweep_new(sc);
	as_scenario_free(sc);
	assert_non_null(sw);
	assert_int_equal(as_sweep_add(sw, "engine.crank_angle=uniform(0,720)",
	                              err, sizeof err), 0);
	as_sweep_set_repeat(sw, runs);
	as_sweep_set_seed(sw, 7);
	as_sweep_set_threads(sw, threads);
	return sw;
}

static as_sweep *
new_sweep(int threads)
{
	return new_sweep_of(threads, N_RUNS);
}

static void
test_rows_in_order(void **state)
{
	(void)state;
	for (int threads = 1; threads <= 4; threads += 3) {
		as_sweep *sw = new_sweep(threads);
		seen s = { sw, { 0 }, { { 0 } }, 0, -1 };
		char err[256], final[4096];

		as_sweep_set_row_fn(sw, on_row, &s);
		assert_int_equal(as_sweep_run(sw, NULL, NULL, err, sizeof err), 0);
		assert_int_equal(s.n, N_RUNS);
		for (int k = 0; k < N_RUNS; k++) {
			assert_int_equal(s.order[k], k);
			as_sweep_csv_row(sw, k, final, sizeof final);
			assert_string_equal(s.line[k], final);
		}
		as_sweep_free(sw);
	}
}

static void
test_row_fn_stops(void **state)
{
	/* long enough (seconds) that no load runs it all before the stop */
	as_sweep *sw = new_sweep_of(2, 2000);
	seen s = { sw, { 0 }, { { 0 } }, 0, 2 };
	char err[256];

	(void)state;
	as_sweep_set_row_fn(sw, on_row, &s);
	assert_int_equal(as_sweep_run(sw, NULL, NULL, err, sizeof err), -1);
	assert_non_null(strstr(err, "could not be written"));
	/* nothing is given after the row whose writing failed */
	assert_int_equal(s.n, 3);
	assert_true(as_sweep_rows(sw) >= 3 && as_sweep_rows(sw) < 2000);
	as_sweep_free(sw);
}

static int
cmp_d(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* The median of the air used and its interval, from the rows' metrics
 * sorted here and the ranks stats.h gives, and type-7 interpolation done
 * by hand: what the summary states. */
static void
test_stat_quantile(void **state)
{
	as_sweep *sw = new_sweep(2);
	double v[N_RUNS], q, lo, hi, want, h;
	char err[256], name[64];
	int c, n = 0, air = -1;
	long rlo, rhi;

	(void)state;
	assert_int_equal(as_sweep_run(sw, NULL, NULL, err, sizeof err), 0);
	for (c = 0; c < as_sweep_stat_count(sw); c++) {
		as_sweep_stat_name(sw, c, name, sizeof name);
		if (strcmp(name, "air_used_kg") == 0)
			air = c;
	}
	assert_true(air >= 0);
	assert_string_equal(as_sweep_stat_unit(sw, air), "kg");
	for (long r = 0; r < N_RUNS; r++) {
		const as_metrics *m = as_sweep_metrics(sw, r);

		if (m->started)
			v[n++] = m->air_used_kg;
	}
	qsort(v, (size_t)n, sizeof v[0], cmp_d);
	h = (n - 1) * 0.5;
	want = v[(int)h] + (h - floor(h)) * (v[(int)h + 1] - v[(int)h]);
	assert_int_equal(as_sweep_stat_quantile(sw, -1, air, 0.5, &q, &lo, &hi),
	                 n);
	assert_float_equal(q, want, 1e-12);
	assert_true(as_quantile_ranks(n, 0.5, 0.95, &rlo, &rhi) >= 0.95);
	assert_float_equal(lo, v[rlo - 1], 0);
	assert_float_equal(hi, v[rhi - 1], 0);
	/* 12 runs cannot bound a 5 % quantile at 95 % */
	as_sweep_stat_quantile(sw, -1, air, 0.05, &q, &lo, &hi);
	assert_true(isnan(lo) && isnan(hi) && !isnan(q));
	as_sweep_free(sw);
}

static void
test_columns_have_units(void **state)
{
	char col[64], want[64];
	int seen_gas = 0;

	(void)state;
	for (int i = 0; i < as_metric_count(); i++) {
		const char *name = as_metric_name(i), *unit = as_metric_unit(i);

		as_metric_column(i, col, sizeof col);
		if (strcmp(name, "gas_peak_lel") == 0) {
			assert_string_equal(col, "gas_peak_lel_pct");
			seen_gas = 1;
		} else if (strcmp(name, "revs_to_fuel_on") == 0) {
			assert_string_equal(col, "revs_to_fuel_on_rev");
		} else if (strcmp(name, "effort_bar_s") == 0) {
			assert_string_equal(col, "effort_bar_s");   /* bar*s */
		} else if (*unit == '\0') {
			assert_string_equal(col, name);
		} else {
			/* every other metric already ends in its unit */
			snprintf(want, sizeof want, "_%s", unit);
			assert_true(strlen(col) > strlen(want));
			assert_string_equal(col + strlen(col) - strlen(want), want);
		}
	}
	assert_true(seen_gas);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_rows_in_order),
		cmocka_unit_test(test_row_fn_stops),
		cmocka_unit_test(test_stat_quantile),
		cmocka_unit_test(test_columns_have_units),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
