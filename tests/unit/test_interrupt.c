/*
 * test_interrupt.c - Ctrl-C in the campaigns: a set interrupt flag stops
 * consecutive starts, compare, sizing and sweeps with their own status,
 * keeping what completed, and a sweep cut short holds exactly the first
 * rows of the whole sweep.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"

/* A flag already set: nothing completes, and each says so. */
static void
test_flag_set_before(void **state)
{
	static as_interrupt_flag flag = 1;
	as_scenario *sc = tu_nominal();
	const char *const modes[] = { "onoff", "pid" };
	as_campaign_opts o;
	as_campaign c;
	as_compare cmp;
	as_size_opts so;
	as_size_result sr;
	char err[256];

	(void)state;
	as_campaign_opts_default(&o);
	o.interrupt = &flag;
	assert_int_equal(as_campaign_run(sc, &o, &c, err, sizeof err),
	                 AS_CAMPAIGN_INTERRUPTED);
	assert_int_equal(c.n, 0);
	assert_int_equal(c.interrupted, 1);
	assert_non_null(strstr(err, "interrupted after 0 of at most 100"));
	as_campaign_free(&c);

	assert_int_equal(as_compare_run(sc, 2, modes, 50, &flag, &cmp, err,
	                                sizeof err), AS_CAMPAIGN_INTERRUPTED);
	assert_int_equal(cmp.nrevs, 0);
	assert_int_equal(cmp.interrupted, 1);
	assert_non_null(as_compare_at(&cmp, 0, 1));   /* the start button */
	assert_null(as_compare_at(&cmp, 1, 0));
	as_compare_free(&cmp);

	as_size_opts_default(&so, 2);
	so.campaign.interrupt = &flag;
	assert_int_equal(as_size_run(sc, &so, &sr, err, sizeof err),
	                 AS_CAMPAIGN_INTERRUPTED);
	assert_int_equal(sr.interrupted, 1);
	assert_int_equal(sr.found, 0);
	assert_int_equal(sr.campaigns, 0);
	as_scenario_free(sc);
}

typedef struct stop_at {
	as_interrupt_flag *flag;
	int after;
	int last;       /* the last count of ended runs reported */
} stop_at;

/* Progress comes in the caller's thread: Ctrl-C once enough are done. */
static void
stop_after(void *ud, int done, int total)
{
	stop_at *st = ud;

	(void)total;
	st->last = done;
	if (done >= st->after)
		*st->flag = 1;
}

static as_sweep *
pressure_sweep(const as_scenario *sc, int threads)
{
	as_sweep *sw = as_sweep_new(sc);
	char err[256];

	assert_non_null(sw);
	if (as_sweep_add(sw, "tank.pressure=15..30/40", err, sizeof err) != 0)
		fail_msg("sweep: %s", err);
	as_sweep_set_threads(sw, threads);
	return sw;
}

/* Interrupted after 3 of 40 runs: the rows kept are a prefix short of 40,
 * each the same bytes as in the whole sweep. */
static void
test_sweep_cut_short(void **state)
{
	static as_interrupt_flag flag;
	as_scenario *sc = tu_nominal();
	as_sweep *all = pressure_sweep(sc, 1), *cut;
	stop_at st = { &flag, 3, -1 };
	char err[256], a[4096], b[4096];
	long n;

	(void)state;
	assert_int_equal(as_sweep_run(all, NULL, NULL, err, sizeof err), 0);
	assert_int_equal(as_sweep_rows(all), 40);
	for (int threads = 1; threads <= 2; threads++) {
		flag = 0;
		st.last = -1;
		cut = pressure_sweep(sc, threads);
		as_sweep_set_interrupt(cut, &flag);
		assert_int_equal(as_sweep_run(cut, stop_after, &st, err,
		                              sizeof err),
		                 AS_CAMPAIGN_INTERRUPTED);
		n = as_sweep_rows(cut);
		/* the flag is set in this thread when the progress says 3 are
		 * done, while the workers go on: one worker keeps the 3 and any
		 * it finished before it saw the flag (a start takes about a
		 * millisecond, so on a loaded machine a fourth or fifth may be
		 * done by then), and cuts the one it was in; with two, a row
		 * before the three done may still have been running (however
		 * long the scheduler kept it waiting) and is cut with what
		 * follows it.  The workers' own count of the runs they ended
		 * (finished or cut), as the progress reports it last, is at
		 * least the 3 that set the flag, and the kept prefix holds no
		 * more rows than that count */
		if (threads == 1)
			assert_true(n >= 3 && n < 40);
		assert_true(st.last >= 3);
		assert_true(n <= st.last);
		assert_non_null(strstr(err, "of 40 runs"));
		for (long i = 0; i < n; i++) {
			as_sweep_csv_row(all, i, a, sizeof a);
			as_sweep_csv_row(cut, i, b, sizeof b);
			assert_string_equal(a, b);
		}
		as_sweep_csv_row(cut, n, b, sizeof b);
		assert_string_equal(b, "");
		as_sweep_free(cut);
	}
	/* two workers and a flag set before the sweep: not one row */
	flag = 1;
	cut = pressure_sweep(sc, 2);
	as_sweep_set_interrupt(cut, &flag);
	assert_int_equal(as_sweep_run(cut, NULL, NULL, err, sizeof err),
	                 AS_CAMPAIGN_INTERRUPTED);
	assert_int_equal(as_sweep_rows(cut), 0);
	assert_non_null(strstr(err, "interrupted after 0 of 40 runs"));
	as_sweep_free(cut);
	as_sweep_free(all);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_flag_set_before),
		cmocka_unit_test(test_sweep_cut_short),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
