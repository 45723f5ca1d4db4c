/*
 * test_faults.c - the speed-sensor and allocation faults: what the
 * controller reads under noise, bias and dropout, that a fault from the
 * start button on is the same start as the parameter it stands for, and
 * that clearing restores the scenario's values exactly.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"

#define RPM_SI (2.0 * M_PI / 60.0)   /* rad/s per rpm */

static as_fault
fault_now(as_fault_kind kind, int term, double value)
{
	as_fault f;

	memset(&f, 0, sizeof f);
	f.kind = kind;
	f.term = term;
	f.value = value;
	f.trigger = AS_TRIG_NOW;
	return f;
}

/* A start of sc with fault f (kind < 0: none) applied before the button. */
static as_sim *
start_with(const as_scenario *sc, int kind, int term, double value)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (!s)
		fail_msg("as_sim_new: %s", err);
	if (kind >= 0) {
		as_fault f = fault_now((as_fault_kind)kind, term, value);

		if (as_sim_fault_add(s, &f, err, sizeof err) < 0)
			fail_msg("fault: %s", err);
	}
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	return s;
}

/* Noise from a fault on a noiseless sensor draws the same numbers as the
 * same noise set as control.sensor_noise (sqrt(0 + sd^2) is sd exactly),
 * and an allocation fault is control.allocation_q: the same start, bit
 * for bit. */
static void
test_fault_equals_parameter(void **state)
{
	as_scenario *sc = tu_scenario_mode("pid"), *set = as_scenario_dup(sc);
	as_sim *a, *b;

	(void)state;
	set->p.sensor_noise = 3.0 * RPM_SI;
	a = start_with(sc, AS_FAULT_SENSOR, AS_SENSOR_NOISE, 3.0 * RPM_SI);
	b = start_with(set, -1, 0, 0);
	assert_memory_equal(as_sim_metrics(a), as_sim_metrics(b),
	                    sizeof(as_metrics));
	as_sim_free(a);
	as_sim_free(b);

	set->p.sensor_noise = 0.0;
	set->p.allocation_q = 0.7;
	a = start_with(sc, AS_FAULT_ALLOCATION, 0, 0.7);
	b = start_with(set, -1, 0, 0);
	assert_memory_equal(as_sim_metrics(a), as_sim_metrics(b),
	                    sizeof(as_metrics));
	as_sim_free(a);
	as_sim_free(b);
	as_scenario_free(sc);
	as_scenario_free(set);
}

/* The PID holds the speed it reads at the reference: a sensor reading B
 * rpm high holds the engine about B rpm lower while it purges, and one
 * reading low holds it higher. */
static void
test_bias_shifts_held_speed(void **state)
{
	as_scenario *sc = tu_scenario_mode("pid");
	as_sim *n = start_with(sc, -1, 0, 0);
	as_sim *lo = start_with(sc, AS_FAULT_SENSOR, AS_SENSOR_BIAS,
	                        10.0 * RPM_SI);
	as_sim *hi = start_with(sc, AS_FAULT_SENSOR, AS_SENSOR_BIAS,
	                        -10.0 * RPM_SI);
	double ref = as_sim_metrics(n)->max_purge_rpm;
	double down = ref - as_sim_metrics(lo)->max_purge_rpm;
	double up = as_sim_metrics(hi)->max_purge_rpm - ref;

	(void)state;
	assert_true(down > 5.0 && down < 15.0);
	assert_true(up > 5.0 && up < 15.0);
	as_sim_free(n);
	as_sim_free(lo);
	as_sim_free(hi);
	as_scenario_free(sc);
}

/* A sensor dead from the button on holds its only reading, 0: the PID
 * sees a shaft that never turns and opens the set point all the way, so
 * the start uses more air and purges faster than a healthy one. */
static void
test_dropout_holds_reading(void **state)
{
	as_scenario *sc = tu_scenario_mode("pid");
	as_sim *n = start_with(sc, -1, 0, 0);
	as_sim *d = start_with(sc, AS_FAULT_SENSOR, AS_SENSOR_DROPOUT, 0);

	(void)state;
	assert_near(d->ctl.w_meas, 0.0, 0.0);
	assert_true(as_sim_metrics(d)->air_used_kg >
	            1.2 * as_sim_metrics(n)->air_used_kg);
	assert_true(as_sim_metrics(d)->max_purge_rpm >
	            as_sim_metrics(n)->max_purge_rpm + 10.0);
	as_sim_free(n);
	as_sim_free(d);
	as_scenario_free(sc);
}

/* Clearing undoes every sensor and allocation effect; out-of-range
 * values are refused and change nothing. */
static void
test_clear_restores(void **state)
{
	as_scenario *sc = tu_scenario_mode("pid");
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);
	as_fault f;

	(void)state;
	assert_non_null(s);
	f = fault_now(AS_FAULT_ALLOCATION, 0, 1.3);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	f = fault_now(AS_FAULT_SENSOR, AS_SENSOR_BIAS, 1.0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	f = fault_now(AS_FAULT_SENSOR, AS_SENSOR_NOISE, 0.3);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	f = fault_now(AS_FAULT_SENSOR, AS_SENSOR_NOISE, 0.4);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	f = fault_now(AS_FAULT_SENSOR, AS_SENSOR_DROPOUT, 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_near(s->p.allocation_q, 1.3, 0.0);
	assert_near(s->faults.sensor_bias, 2.0, 1e-15);
	assert_near(s->faults.sensor_noise, 0.5, 1e-15);   /* in quadrature */
	assert_int_equal(s->faults.sensor_dropout, 1);

	f = fault_now(AS_FAULT_ALLOCATION, 0, 20.0);
	assert_int_equal(as_sim_fault_add(s, &f, err, sizeof err), -1);
	f = fault_now(AS_FAULT_SENSOR, AS_SENSOR_NOISE, -1.0);
	assert_int_equal(as_sim_fault_add(s, &f, err, sizeof err), -1);
	assert_int_equal(as_sim_fault_count(s), 6);

	assert_int_equal(as_sim_fault_clear(s, -1, err, sizeof err), 6);
	assert_near(s->p.allocation_q, sc->p.allocation_q, 0.0);
	assert_near(s->faults.sensor_bias, 0.0, 0.0);
	assert_near(s->faults.sensor_noise, 0.0, 0.0);
	assert_int_equal(s->faults.sensor_dropout, 0);
	as_sim_free(s);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_fault_equals_parameter),
		cmocka_unit_test(test_bias_shifts_held_speed),
		cmocka_unit_test(test_dropout_holds_reading),
		cmocka_unit_test(test_clear_restores),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
