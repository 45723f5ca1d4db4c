/*
 * test_alarm_deadband.c - the analogue alarms' deadbands at the panel
 * (alarms.c, no simulation), by hand: with alarm.gas_deadband 25 % the
 * gas alarm raised at 40 %LEL stands at 30 %LEL and clears just below it,
 * the warning (20 %LEL) just below 15 %LEL; with alarm.low_air_deadband
 * 5 % low air raised below a 10 bar level stands at 10.49 bar and clears
 * at 10.5 bar; a level hovering inside the band raises nothing again.
 */
#include "testutil.h"

#include <string.h>

#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"

#define BAR 1e5

static int
gas(sim_alarms *al, const as_params *p, double t, double pct, int *notes)
{
	sim_fx fx;
	int r;

	fx_init(&fx);
	r = alarms_check_gas(al, p, t, pct / 100.0, &fx);
	*notes = fx.n;
	return r;
}

static void
test_gas_deadband(void **st)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	sim_alarms al;
	unsigned both = (1u << AS_AK_GAS) | (1u << AS_AK_GAS_WARNING);
	int n;

	(void)st;
	assert_int_equal(as_scenario_set(sc, "alarm.gas_deadband", "25 %", err,
	                                 sizeof err), 0);
	assert_near(sc->p.gas_deadband, 0.25, 1e-15);
	memset(&al, 0, sizeof al);
	assert_int_equal(gas(&al, &sc->p, 1.0, 41.0, &n), 1);
	assert_int_equal(n, 2);
	assert_int_equal(al.bits, both);
	/* inside both bands: nothing clears, nothing is raised again */
	for (int k = 0; k <= 9; k++) {
		/* down to 30 %LEL, which is 0.75 x 40 %LEL only to a rounding
		 * in binary: taken a hair above */
		gas(&al, &sc->p, 2.0, k < 9 ? 39.0 - k : 30.001, &n);
		assert_int_equal(n, 0);
	}
	gas(&al, &sc->p, 2.5, 40.5, &n);
	assert_int_equal(n, 0);
	assert_int_equal(al.n, 2);
	/* just below 30 %LEL: the alarm clears, the warning stands */
	gas(&al, &sc->p, 3.0, 29.999, &n);
	assert_int_equal(n, 1);
	assert_int_equal(al.bits, 1u << AS_AK_GAS_WARNING);
	gas(&al, &sc->p, 3.5, 15.001, &n);
	assert_int_equal(n, 0);
	gas(&al, &sc->p, 4.0, 14.999, &n);
	assert_int_equal(n, 1);
	assert_int_equal(al.bits, 0u);
	/* the range: a deadband of 90 % and more would never clear */
	assert_int_equal(as_scenario_set(sc, "alarm.gas_deadband", "95 %", err,
	                                 sizeof err), -1);
	as_scenario_free(sc);
}

static void
test_low_air_deadband(void **st)
{
	sim_alarms al;
	sim_fx fx;

	(void)st;
	memset(&al, 0, sizeof al);
	alarms_init_air(&al, 10 * BAR, NAN, 0.05);
	fx_init(&fx);
	alarms_check_air(&al, 1.0, 9.9 * BAR, &fx);
	assert_int_equal(fx.n, 1);
	assert_true(al.bits & (1u << AS_AK_LOW_AIR));
	fx_init(&fx);
	alarms_check_air(&al, 2.0, 10.49 * BAR, &fx);
	assert_int_equal(fx.n, 0);
	fx_init(&fx);
	alarms_check_air(&al, 3.0, 10.5 * BAR, &fx);
	assert_int_equal(fx.n, 1);
	assert_int_equal(al.bits & (1u << AS_AK_LOW_AIR), 0u);
	/* 20 %: clears at 12 bar, not at 11.9 */
	memset(&al, 0, sizeof al);
	alarms_init_air(&al, 10 * BAR, NAN, 0.20);
	fx_init(&fx);
	alarms_check_air(&al, 1.0, 9.0 * BAR, &fx);
	alarms_check_air(&al, 2.0, 11.9 * BAR, &fx);
	assert_int_equal(fx.n, 1);
	alarms_check_air(&al, 3.0, 12.0 * BAR, &fx);
	assert_int_equal(fx.n, 2);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_gas_deadband),
		cmocka_unit_test(test_low_air_deadband),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
