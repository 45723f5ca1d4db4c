/*
 * test_decel.c - the "never decelerates" measure decel_rpm: the speed
 * sampled at every intake-valve closing (the same phase of the piston-
 * torque ripple) from the first combustion to the outcome.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"

/* A start of sc; with mask != 0 those cylinders misfire from event on. */
static as_sim *
run_start(const as_scenario *sc, unsigned mask, as_event_kind on)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);
	as_fault f;

	if (!s)
		fail_msg("as_sim_new: %s", err);
	if (mask != 0) {
		memset(&f, 0, sizeof f);
		f.kind = AS_FAULT_MISFIRE;
		f.cylinders = mask;
		f.trigger = AS_TRIG_ON;
		f.on = on;
		if (as_sim_fault_add(s, &f, err, sizeof err) < 0)
			fail_msg("fault: %s", err);
	}
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	return s;
}

/* The nominal start: the strobed speed only rises once it fires, though
 * the raw speed ripples by several rpm every compression. */
static void
test_nominal_never_decelerates(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = run_start(sc, 0, AS_EV_START);
	const as_metrics *m = as_sim_metrics(s);

	(void)state;
	assert_true(m->success);
	assert_near(m->decel_rpm, 0.0, 0.0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Every cylinder misfires from disengagement on: the engine, on its own,
 * coasts from near 150 rpm down to the 80 rpm stall, losing speed at
 * every sample.  The largest single fall is real and no more than the
 * whole fall from the top speed to the stall. */
static void
test_misfire_after_ignition_decelerates(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = run_start(sc, 0x1ffu, AS_EV_DISENGAGE);
	const as_metrics *m = as_sim_metrics(s);

	(void)state;
	assert_false(m->success);
	assert_true(isfinite(m->t_ignition_s));
	assert_true(m->decel_rpm > 1.0);
	assert_true(m->decel_rpm < m->max_rpm - 80.0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* No combustion, nothing to measure: not reached. */
static void
test_no_ignition_not_reached(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = run_start(sc, 0x1ffu, AS_EV_START);

	(void)state;
	assert_true(isnan(as_sim_metrics(s)->t_ignition_s));
	assert_true(isnan(as_sim_metrics(s)->decel_rpm));
	as_sim_free(s);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nominal_never_decelerates),
		cmocka_unit_test(test_misfire_after_ignition_decelerates),
		cmocka_unit_test(test_no_ignition_not_reached),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
