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

static int
plant_starts(const char *const *kv, double *least)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_starts_left sl;
	as_bottle b;

	for (int i = 0; kv[i] != NULL; i += 2)
		assert_int_equal(as_scenario_set(sc, kv[i], kv[i + 1], err,
		                                 sizeof err), 0);
	as_bottle_full(sc, &b);
	assert_int_equal(as_starts_remaining_plant(sc, &b, &sl, err,
	                                           sizeof err), 0);
	*least = sl.least_pa;
	as_scenario_free(sc);
	return sl.starts;
}

/* Two receivers count as the plant: both in parallel are one receiver of
 * both volumes (the same count and the same least starting pressure as a
 * 1 m3 receiver); apart, the second adds its own starts to the first's
 * (at least the one receiver's 2, at most their sum), and the least
 * starting pressure is one receiver's, not made low by the other's air. */
static void
test_two_receivers(void **state)
{
	const char *one[] = { NULL };
	const char *big[] = { "tank.volume", "1 m3", NULL };
	const char *both[] = { "tank.count", "2", "tank.selector", "both", NULL };
	const char *apart[] = { "tank.count", "2", NULL };
	double l_one, l_big, l_both, l_apart;
	int n_one = plant_starts(one, &l_one), n_big = plant_starts(big, &l_big);
	int n_both = plant_starts(both, &l_both);
	int n_apart = plant_starts(apart, &l_apart);

	(void)state;
	assert_int_equal(n_one, 2);
	assert_int_equal(n_both, n_big);
	assert_near(l_both, l_big, 1e-6);
	assert_near(l_apart, l_one, 1e-6);
	assert_true(n_apart > n_one);
	assert_true(n_apart <= 2 * n_one);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nominal),
		cmocka_unit_test(test_compressor_aside),
		cmocka_unit_test(test_two_receivers),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
