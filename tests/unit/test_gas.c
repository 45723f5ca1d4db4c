/*
 * test_gas.c - gas reaches the cylinders the rack delay after fuel-on, with
 * the ignition already live, so a normal start leaves the exhaust manifold
 * clean; unburned gas comes only from the sources the model names
 * (misfire, slip, a start that ends with gas admitted, the manifold's
 * initial content), and a late ignition lets the gas through.
 */
#include "testutil.h"

#include <string.h>

#include "airstart/sim.h"

static double
event_time(const as_sim *s, as_event_kind k)
{
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == k)
			return as_sim_event_at(s, i)->t;
	return NAN;
}

static void
run_outcome(as_sim *s)
{
	char err[256];

	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
}

/* Every mode under both fuel logics: no gas in the manifold, no alarm. */
static void
test_normal_starts_are_clean(void **state)
{
	static const char *const modes[] = {
		"onoff", "fixed", "dual", "pid", "pid-aw", "smc"
	};
	static const char *const logics[] = { "time", "crank" };

	(void)state;
	for (int m = 0; m < 6; m++) {
		for (int l = 0; l < 2; l++) {
			const char *kv[] = { "control.mode", modes[m],
			                     "fuel.logic", logics[l], NULL };
			as_sim *s = tu_sim_kv(kv);

			run_outcome(s);
			assert_true(as_sim_metrics(s)->success);
			assert_true(as_sim_metrics(s)->gas_peak_lel < 1.0);
			assert_true(isnan(event_time(s, AS_EV_ALARM)));
			as_sim_free(s);
		}
	}
}

/* Table B.5: t_d,f after fuel-on, to the step; the first combustion is in
 * the first charge closed after that, so within one cycle of it. */
static void
test_gas_after_rack_delay(void **state)
{
	const char *kv[] = { "fuel.rack_delay", "1.6 s", NULL };
	const char *kv2[] = { "fuel.rack_delay", "0.8 s", NULL };
	as_sim *s = tu_sim_kv(kv), *s2 = tu_sim_kv(kv2);
	double t_fo, t_gas, t_ign, w;

	(void)state;
	run_outcome(s);
	t_fo = event_time(s, AS_EV_FUEL_ON);
	t_gas = event_time(s, AS_EV_GAS_ADMITTED);
	t_ign = event_time(s, AS_EV_IGNITION);
	assert_near(t_gas - t_fo, 1.6, 1e-9);
	/* one 4 pi cycle at the purge speed (at least 100 rpm) bounds it */
	w = 100.0 * 2.0 * M_PI / 60.0;
	assert_true(t_ign > t_gas);
	assert_true(t_ign - t_gas < 4.0 * M_PI / w);
	/* the delay is the parameter, not a constant */
	run_outcome(s2);
	assert_near(event_time(s2, AS_EV_GAS_ADMITTED) -
	            event_time(s2, AS_EV_FUEL_ON), 0.8, 1e-9);
	as_sim_free(s);
	as_sim_free(s2);
}

static void
test_old_name_is_an_alias(void **state)
{
	char err[256], buf[64];
	as_scenario *sc = tu_nominal();

	(void)state;
	assert_int_equal(as_scenario_set(sc, "fuel.ignition_delay", "2 s", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_format(sc, "fuel.rack_delay", buf,
	                                    sizeof buf), 0);
	assert_string_equal(buf, "2 s");
	as_scenario_free(sc);
}

/* 100 % slip for the whole start is a misfire of every cylinder by another
 * road: the manifold must see the same gas, to the bit. */
static void
test_full_slip_equals_misfire(void **state)
{
	const char *kv[] = { "combustion.slip", "100 %",
	                     "combustion.slip_cycles", "1000", NULL };
	as_sim *a = tu_sim_kv(kv), *b = tu_sim_kv(NULL);
	char err[256];

	(void)state;
	as_sim_set_misfire(b, 0x1ffu);
	assert_int_equal(as_sim_start(a, err, sizeof err), 0);
	assert_int_equal(as_sim_start(b, err, sizeof err), 0);
	as_sim_run(a, AS_RUN_TIME, 9.0, 0, err, sizeof err);
	as_sim_run(b, AS_RUN_TIME, 9.0, 0, err, sizeof err);
	assert_true(as_sim_metrics(b)->gas_peak_lel > 40.0);
	assert_true(as_sim_metrics(a)->gas_peak_lel ==
	            as_sim_metrics(b)->gas_peak_lel);
	assert_true(isnan(as_sim_metrics(a)->t_ignition_s));
	as_sim_free(a);
	as_sim_free(b);
}

/* Partial slip burns the rest: the start succeeds, some gas shows, and it
 * stops coming once the slip cycles are over (the manifold then only
 * dilutes, so the end is below the peak). */
static void
test_partial_slip(void **state)
{
	const char *kv[] = { "combustion.slip", "20 %", NULL };
	as_sim *s = tu_sim_kv(kv);
	char err[256];
	as_sample smp;

	(void)state;
	run_outcome(s);
	assert_true(as_sim_metrics(s)->success);
	assert_true(as_sim_metrics(s)->gas_peak_lel > 1.0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 5.0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel * 100.0 < 0.5 * as_sim_metrics(s)->gas_peak_lel);
	as_sim_free(s);
}

/* A stop after the gas reached the valves and before any charge burned:
 * the charges holding gas leave unburned. */
static void
test_stop_with_gas_admitted(void **state)
{
	as_sim *s = tu_sim_kv(NULL);
	char err[256];

	(void)state;
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_GAS_ADMITTED, err,
	                            sizeof err), AS_STOPPED);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 0.05, 0, err, sizeof err),
	                 AS_OK);
	assert_true(isnan(as_sim_metrics(s)->t_ignition_s));
	assert_int_equal(as_sim_stop(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_TIME, 3.0, 0, err, sizeof err);
	assert_true(as_sim_metrics(s)->gas_peak_lel > 1.0);
	as_sim_free(s);
}

/* The manifold's initial content is the peak of a clean start, and a level
 * above the warning stands from the start. */
static void
test_initial_gas(void **state)
{
	const char *kv[] = { "exhaust.initial_lel", "30 %", NULL };
	as_sim *s = tu_sim_kv(kv);

	(void)state;
	assert_int_equal(as_sim_alarms(s), AS_ALARM_GAS_WARNING);
	run_outcome(s);
	assert_near(as_sim_metrics(s)->gas_peak_lel, 30.0, 1e-9);
	as_sim_free(s);
}

/* An ignition that comes live after the gas lets whole charges through:
 * live 2.5 s after fuel-on, 0.9 s after the gas.  The failed-ignition
 * rule (0.5 s from the first charge of gas) would end that start, and the
 * gas alarm trip it: both are given room, to see the charges go through. */
static void
test_late_ignition(void **state)
{
	const char *kv[] = { "combustion.ignition_delay", "2.5 s",
	                     "sequence.ignition_timeout", "2 s",
	                     "exhaust.gas_trip", "off", NULL };
	as_sim *s = tu_sim_kv(kv);

	(void)state;
	run_outcome(s);
	assert_true(as_sim_metrics(s)->gas_peak_lel > 20.0);
	assert_true(as_sim_metrics(s)->success);
	assert_true(as_sim_metrics(s)->t_ignition_s >=
	            as_sim_metrics(s)->t_fuel_on_s + 2.5);
	as_sim_free(s);
}

/* FIRING means a charge has burned: not before the first combustion. */
static void
test_firing_after_combustion(void **state)
{
	as_sim *s = tu_sim_kv(NULL);
	char err[256];

	(void)state;
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_GAS_ADMITTED, err,
	                            sizeof err), AS_STOPPED);
	assert_int_equal(as_sim_state(s), AS_SEQ_FUEL_ON);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_IGNITION, err,
	                            sizeof err), AS_STOPPED);
	assert_int_equal(as_sim_state(s), AS_SEQ_FIRING);
	as_sim_free(s);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_normal_starts_are_clean),
		cmocka_unit_test(test_gas_after_rack_delay),
		cmocka_unit_test(test_old_name_is_an_alias),
		cmocka_unit_test(test_full_slip_equals_misfire),
		cmocka_unit_test(test_partial_slip),
		cmocka_unit_test(test_stop_with_gas_admitted),
		cmocka_unit_test(test_initial_gas),
		cmocka_unit_test(test_late_ignition),
		cmocka_unit_test(test_firing_after_combustion),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
