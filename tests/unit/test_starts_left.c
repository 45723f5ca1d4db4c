/*
 * test_starts_left.c - "starts remaining" (as_starts_remaining) against
 * the thesis and limiting cases: the nominal 0.5 m3 bottle at 24.9 bar
 * gives two on/off starts, the third fails (Chapter 5: "at most two"),
 * leaving about 9 bar (README, Calibration: 24.9 -> 15.0 -> 9.0 bar);
 * from below the least starting pressure none; the compressor does not
 * count (what the receiver holds, not what it will hold); the count
 * stands beside air.starts_required.
 */
#include "testutil.h"

#include "airstart/campaign.h"

#define BAR 1e5

static void
test_nominal(void **state)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_starts_left sl;

	(void)state;
	assert_int_equal(as_starts_remaining(sc, 24.9 * BAR, &sl, err,
	                                     sizeof err), 0);
	assert_int_equal(sl.starts, 2);
	assert_near(sl.left_pa, 9.0 * BAR, 0.1 * BAR);
	assert_int_equal(sl.required, 6);
	assert_true(sl.least_pa > 9.0 * BAR && sl.least_pa < 15.0 * BAR);
	/* from just below the least pressure: nothing, the air stays */
	assert_int_equal(as_starts_remaining(sc, sl.least_pa - 0.2 * BAR, &sl,
	                                     err, sizeof err), 0);
	assert_int_equal(sl.starts, 0);
	assert_near(sl.left_pa, sl.least_pa - 0.2 * BAR, 1e-6);
	as_scenario_free(sc);
}

static void
test_compressor_aside(void **state)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_starts_left sl;

	(void)state;
	assert_int_equal(as_scenario_set(sc, "compressor.mode", "auto", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_set(sc, "air.starts_required", "3", err,
	                                 sizeof err), 0);
	assert_int_equal(as_starts_remaining(sc, 24.9 * BAR, &sl, err,
	                                     sizeof err), 0);
	assert_int_equal(sl.starts, 2);
	assert_near(sl.left_pa, 9.0 * BAR, 0.1 * BAR);
	assert_int_equal(sl.required, 3);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nominal),
		cmocka_unit_test(test_compressor_aside),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
