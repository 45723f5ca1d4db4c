/*
 * test_fuel_delay.c - the thesis's misfire (Test 2, Section 7.2.2): a
 * fuel delay on named cylinders holds their gas back D s after the
 * others' reached the admission valves.  A delayed cylinder's first
 * ignition is worked out by hand from the valve timing (Table B.3's
 * intake closing at 499.3 deg, the start of combustion at 710 deg, the
 * cylinders 720 / n deg apart, Eq. 3.34 from zero) and the crank angle
 * the shaft stood at when its gas came; the model must ignite it there.
 * Unlike `misfire' (gas without ignition) a fuel delay puts no gas into
 * the exhaust manifold, so Test 2 runs with the gas trip on.
 */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"

#define DEG (M_PI / 180.0)
#define IVC_DEG 499.3          /* Table B.3, the cylinder's own angle */
#define SOC_DEG 710.0          /* start of combustion, cylinder's angle */
#define CYCLE_DEG 720.0
#define STEP_S 2e-4            /* s, the watch's step */

static as_fault
fuel_delay(unsigned cylinders, double d)
{
	as_fault f;

	memset(&f, 0, sizeof f);
	f.kind = AS_FAULT_FUEL_DELAY;
	f.cylinders = cylinders;
	f.value = d;
	f.trigger = AS_TRIG_NOW;
	return f;
}

static as_sim *
pressed(const as_scenario *sc, unsigned cylinders, double d)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (!s)
		fail_msg("as_sim_new: %s", err);
	if (cylinders != 0) {
		as_fault f = fuel_delay(cylinders, d);

		if (as_sim_fault_add(s, &f, err, sizeof err) < 0)
			fail_msg("fault: %s", err);
	}
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	return s;
}

static void
run(as_sim *s, as_run_kind k, double amount, as_event_kind ev)
{
	char err[256];
	as_status st = as_sim_run(s, k, amount, ev, err, sizeof err);

	if (st >= AS_ERR_STATE)
		fail_msg("as_sim_run: %s", err);
}

static double
angle_now(const as_sim *s)
{
	as_sample smp;

	as_sim_sample(s, &smp);
	return smp.crank_angle;
}

/* The shaft angle (rad, cylinder 1's, unwrapped) at which cylinder i
 * (0-based, of n) first starts to burn a charge that closed at or after
 * shaft angle from: the first intake closing of its own there, then on to
 * its start of combustion, in the same cycle of its own. */
static double
first_burn_after(int i, int n, double from)
{
	double ivc = (IVC_DEG - i * CYCLE_DEG / n) * DEG;
	double m = ceil((from - ivc) / (CYCLE_DEG * DEG));

	return ivc + m * CYCLE_DEG * DEG + (SOC_DEG - IVC_DEG) * DEG;
}

/* Every cylinder's gas 0.5 s late: the engine's first combustion is the
 * earliest of the hand-worked first burns after the angle the shaft
 * stood at 0.5 s after the gas reached the valves, and so it is without
 * the fault from the angle at gas admission. */
static void
test_all_delayed_first_ignition(void **state)
{
	as_scenario *sc = tu_nominal();
	int n = (int)sc->p.cylinders;

	(void)state;
	for (int faulted = 0; faulted < 2; faulted++) {
		double d = faulted ? 0.5 : 0.0, t_gas, from, want = INFINITY;
		as_sim *s = pressed(sc, faulted ? (1u << n) - 1u : 0u, d);
		int cyl = -1;

		run(s, AS_RUN_EVENT, 0, AS_EV_GAS_ADMITTED);
		t_gas = s->seq.t_gas;
		if (d > 0)
			run(s, AS_RUN_TIME, d, 0);
		from = angle_now(s);
		for (int i = 0; i < n; i++)
			if (first_burn_after(i, n, from) < want) {
				want = first_burn_after(i, n, from);
				cyl = i;
			}
		run(s, AS_RUN_EVENT, 0, AS_EV_IGNITION);
		assert_near(angle_now(s), want, 1e-6);
		assert_true(s->cyl[cyl].burning);
		assert_true(as_sim_metrics(s)->t_ignition_s > t_gas + d);
		as_sim_free(s);
	}
	as_scenario_free(sc);
}

/* Five of nine late by 0.5 s, as the brief's example names them: each
 * delayed cylinder first burns at its own hand-worked angle (found by
 * watching it in steps of STEP_S: within the shaft's turn of one step
 * after it), and never before. */
static void
test_named_cylinders_first_burn(void **state)
{
	as_scenario *sc = tu_nominal();
	const unsigned mask = 1u << 1 | 1u << 3 | 1u << 4 | 1u << 6 | 1u << 8;
	const double d = 0.5;
	int n = (int)sc->p.cylinders, left = 5;
	double want[AS_MAX_CYLINDERS], seen[AS_MAX_CYLINDERS], from, t_gas;
	as_sim *s = pressed(sc, mask, d);

	(void)state;
	run(s, AS_RUN_EVENT, 0, AS_EV_GAS_ADMITTED);
	t_gas = s->seq.t_gas;
	/* the first combustion, before the delay is over, is an undelayed
	 * cylinder's */
	run(s, AS_RUN_EVENT, 0, AS_EV_IGNITION);
	assert_true(as_sim_metrics(s)->t_ignition_s < t_gas + d);
	for (int i = 0; i < n; i++)
		if (s->cyl[i].burning)
			assert_false(mask >> i & 1u);
	for (;;) {
		as_sample smp;

		as_sim_sample(s, &smp);
		if (smp.t >= t_gas + d)
			break;
		run(s, AS_RUN_TIME, t_gas + d - smp.t, 0);
		for (int i = 0; i < n; i++)
			assert_false((mask >> i & 1u) && s->cyl[i].burning);
	}
	from = angle_now(s);
	for (int i = 0; i < n; i++) {
		want[i] = first_burn_after(i, n, from);
		seen[i] = NAN;
	}
	while (left > 0 && angle_now(s) < from + 2 * CYCLE_DEG * DEG) {
		run(s, AS_RUN_TIME, STEP_S, 0);
		for (int i = 0; i < n; i++)
			if ((mask >> i & 1u) && isnan(seen[i]) && s->cyl[i].burning) {
				seen[i] = angle_now(s);
				left--;
			}
	}
	assert_int_equal(left, 0);
	for (int i = 0; i < n; i++) {
		if (!(mask >> i & 1u))
			continue;
		/* a step turns the shaft some 0.003 rad at 150 rpm */
		assert_true(seen[i] >= want[i] - 1e-9);
		assert_true(seen[i] <= want[i] + 0.01);
	}
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Test 2 at 15.5 bar with the PID on the crank-angle logic: the delayed
 * five give no gas to the manifold (0 %LEL: the four others burn theirs)
 * and the start succeeds with the gas trip on; the same cylinders as
 * `misfire' (gas, no ignition) fill it past the 20 %LEL warning. */
static void
test_test2_no_gas_against_misfire(void **state)
{
	as_scenario *sc = tu_scenario_mode("pid");
	const unsigned five = 1u << 0 | 1u << 2 | 1u << 4 | 1u << 6 | 1u << 8;
	char err[256];
	as_sim *s;
	as_fault f;

	(void)state;
	assert_int_equal(as_scenario_set(sc, "tank.pressure", "15.5 bar", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_set(sc, "tank.volume", "1.5 m3", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_set(sc, "fuel.logic", "crank", err,
	                                 sizeof err), 0);
	s = pressed(sc, five, 6.0);
	run(s, AS_RUN_OUTCOME, 0, 0);
	assert_true(as_sim_metrics(s)->success);
	assert_near(as_sim_metrics(s)->gas_peak_lel, 0.0, 0.0);
	as_sim_free(s);

	s = as_sim_new(sc, err, sizeof err);
	assert_non_null(s);
	memset(&f, 0, sizeof f);
	f.kind = AS_FAULT_MISFIRE;
	f.cylinders = five;
	f.trigger = AS_TRIG_ON;
	f.on = AS_EV_FUEL_ON;
	f.duration = 6.0;
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run(s, AS_RUN_OUTCOME, 0, 0);
	assert_true(as_sim_metrics(s)->gas_peak_lel >= 20.0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* The words: parsed, formatted back to the same fault, checked. */
static void
test_words(void **state)
{
	as_fault f, g;
	char err[256], text[256];

	(void)state;
	assert_int_equal(as_fault_parse("fuel-delay 2,4,5,7,9 0.5 s on fuel-on",
	                                9, 0, &f, err, sizeof err), 0);
	assert_int_equal(f.kind, AS_FAULT_FUEL_DELAY);
	assert_int_equal(f.cylinders, 0x15au);
	assert_near(f.value, 0.5, 0.0);
	assert_int_equal(f.trigger, AS_TRIG_ON);
	as_fault_format(&f, text, sizeof text);
	assert_string_equal(text, "fuel-delay 2,4,5,7,9 0.5 s on fuel-on");
	assert_int_equal(as_fault_parse(text, 9, 0, &g, err, sizeof err), 0);
	assert_memory_equal(&f, &g, sizeof f);
	assert_int_equal(as_fault_parse("fuel-delay all 500 ms", 9, 0, &f, err,
	                                sizeof err), 0);
	assert_int_equal(f.cylinders, 0x1ffu);
	assert_near(f.value, 0.5, 1e-15);
	assert_int_equal(as_fault_parse("fuel-delay 1,3", 9, 0, &f, err,
	                                sizeof err), -1);
	assert_non_null(strstr(err, "how long"));
	assert_int_equal(as_fault_parse("fuel-delay 10 1 s", 9, 0, &f, err,
	                                sizeof err), -1);
	assert_non_null(strstr(err, "no cylinder 10"));
	assert_int_equal(as_fault_parse("fuel-delay 1 0 s", 9, 0, &f, err,
	                                sizeof err), -1);
	assert_non_null(strstr(err, "out of range"));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_all_delayed_first_ignition),
		cmocka_unit_test(test_named_cylinders_first_burn),
		cmocka_unit_test(test_test2_no_gas_against_misfire),
		cmocka_unit_test(test_words),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
