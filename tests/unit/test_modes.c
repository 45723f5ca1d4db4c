/*
 * test_modes.c - the one table of control modes (src/control/modes.c):
 * each property it claims for a mode is checked against what a start in
 * that mode does, so the table cannot say one thing while the engine
 * does another:
 *   regulated   the start's event names a pressure-control valve
 *   feedback    a speed-sensor bias changes the start
 *   torque      an allocation error (q = 0.7) changes the start
 * and the parameter table offers exactly the table's modes.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/sim.h"

/* A start of the nominal scenario in mode, with fault kind (< 0: none),
 * to its outcome; its metrics and first event's text into m, first. */
static void
start_in(const char *mode, int kind, as_metrics *m, char *first, size_t len)
{
	as_scenario *sc = tu_scenario_mode(mode);
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);
	as_fault f;

	if (!s)
		fail_msg("as_sim_new: %s", err);
	if (kind >= 0) {
		memset(&f, 0, sizeof f);
		f.kind = (as_fault_kind)kind;
		f.trigger = AS_TRIG_NOW;
		f.term = AS_SENSOR_BIAS;
		f.value = kind == AS_FAULT_SENSOR ? 10.0 * M_PI / 30.0 : 0.7;
		if (as_sim_fault_add(s, &f, err, sizeof err) < 0)
			fail_msg("fault: %s", err);
	}
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	*m = *as_sim_metrics(s);
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == AS_EV_START) {
			snprintf(first, len, "%s", as_sim_event_at(s, i)->text);
			break;
		}
	as_sim_free(s);
	as_scenario_free(sc);
}

static int
differs(const as_metrics *a, const as_metrics *b)
{
	return a->t_disengage_s != b->t_disengage_s ||
	       a->air_used_kg != b->air_used_kg;
}

static void
test_table_matches_engine(void **state)
{
	const as_param_info *pi = as_param_find("control.mode");
	int n = 0;

	(void)state;
	assert_non_null(pi);
	assert_non_null(pi->choices);
	for (int i = 0; pi->choices[i] != NULL; i++, n++) {
		const char *mode = pi->choices[i];
		int fl = as_mode_flags(mode);
		as_metrics base, biased, skewed;
		char ev[200] = "", dummy[200];

		assert_true(fl >= 0);
		start_in(mode, -1, &base, ev, sizeof ev);
		if (((unsigned)fl & AS_MODEF_REGULATED) != 0)
			assert_non_null(strstr(ev, "pressure-control valve"));
		else
			assert_non_null(strstr(ev, "on/off valve"));
		start_in(mode, AS_FAULT_SENSOR, &biased, dummy, sizeof dummy);
		assert_int_equal(differs(&base, &biased),
		                 ((unsigned)fl & AS_MODEF_FEEDBACK) != 0);
		start_in(mode, AS_FAULT_ALLOCATION, &skewed, dummy, sizeof dummy);
		assert_int_equal(differs(&base, &skewed),
		                 ((unsigned)fl & AS_MODEF_TORQUE) != 0);
		/* a torque or a sampled controller needs a valve to set */
		if (((unsigned)fl & (AS_MODEF_FEEDBACK | AS_MODEF_TORQUE)) != 0)
			assert_true(((unsigned)fl & AS_MODEF_REGULATED) != 0);
	}
	assert_int_equal(n, 6);
	assert_int_equal(as_mode_flags("pid-awx"), -1);
	assert_int_equal(as_mode_flags(""), -1);
}

/* The lists `help inject' prints come from the table. */
static void
test_lists(void **state)
{
	char buf[96];

	(void)state;
	assert_int_equal(as_mode_list(AS_MODEF_TORQUE, buf, sizeof buf), 3);
	assert_string_equal(buf, "pid, pid-aw and smc");
	assert_int_equal(as_mode_list(AS_MODEF_FEEDBACK, buf, sizeof buf), 4);
	assert_string_equal(buf, "dual, pid, pid-aw and smc");
	assert_int_equal(as_mode_list(AS_MODEF_INTEGRATING, buf, sizeof buf),
	                 2);
	assert_string_equal(buf, "pid and pid-aw");
	assert_int_equal(as_mode_list(AS_MODEF_REGULATED, buf, sizeof buf), 5);
	assert_int_equal(as_mode_list(0, buf, sizeof buf), 6);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_table_matches_engine),
		cmocka_unit_test(test_lists),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
