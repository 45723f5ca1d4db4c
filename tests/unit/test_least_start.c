/*
 * test_least_start.c - the least starting pressure and the low-air alarm
 * that stands below it.
 *  - The number is checked against its definition with starts of its own:
 *    from it a start succeeds, from 2 tolerances below it one fails.
 *  - A scenario that has been asked keeps the answer for its parameters,
 *    the bottle pressure aside; simulations made from it (or a copy) raise
 *    low air at that level, one made after any other change or from a
 *    scenario never asked at the break-away level.
 *  - The alarm: a bottle 0.5 bar below the level is in low air from the
 *    start, one 0.5 bar above it is not, and a start from there raises it
 *    when the bottle falls through the level (the next start would fail).
 */
#include "testutil.h"

#include <string.h>

#include "airstart/campaign.h"
#include "airstart/scenario.h"
#include "airstart/sim.h"

#define BAR 1e5

static void
test_definition(void **state)
{
	char err[256];
	double pa, pb;
	as_scenario *sc = tu_nominal(), *pid = tu_scenario_mode("pid");

	(void)state;
	assert_int_equal(as_least_start_pressure(sc, &pa, err, sizeof err), 0);
	assert_true(pa > 2 * BAR && pa < 24.9 * BAR);
	assert_int_equal(tu_succeeds_from(sc, pa / BAR), 1);
	assert_int_equal(tu_succeeds_from(sc, (pa - 2 * AS_LEAST_START_TOL) / BAR), 0);
	assert_int_equal(as_least_start_pressure(pid, &pb, err, sizeof err), 0);
	assert_int_equal(tu_succeeds_from(pid, pb / BAR), 1);
	assert_int_equal(tu_succeeds_from(pid, (pb - 2 * AS_LEAST_START_TOL) / BAR),
	                 0);
	/* an engine no pressure turns: no level, no alarm */
	assert_int_equal(as_scenario_set(sc, "friction.scale", "10", err,
	                                 sizeof err), 0);
	assert_int_equal(as_least_start_pressure(sc, &pa, err, sizeof err), 0);
	assert_true(isinf(pa));
	as_scenario_free(sc);
	as_scenario_free(pid);
}

static as_sim *
new_sim(const as_scenario *sc)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	assert_non_null(s);
	return s;
}

static void
test_cache(void **state)
{
	char err[256];
	double pa, again, brk;
	as_scenario *sc = tu_nominal(), *copy;
	as_sim *s;

	(void)state;
	s = new_sim(sc);
	brk = as_sim_low_air_pressure(s);
	assert_false(as_sim_low_air_is_least_start(s));
	as_sim_free(s);
	assert_int_equal(as_scenario_least_start(sc, &pa, err, sizeof err), 0);
	assert_true(pa > brk);
	s = new_sim(sc);
	assert_true(as_sim_low_air_is_least_start(s));
	assert_near(as_sim_low_air_pressure(s), pa, 0);
	as_sim_free(s);
	/* the bottle pressure does not change the answer; a copy keeps it */
	assert_int_equal(as_scenario_set(sc, "tank.pressure", "20 bar", err,
	                                 sizeof err), 0);
	copy = as_scenario_dup(sc);
	s = new_sim(copy);
	assert_near(as_sim_low_air_pressure(s), pa, 0);
	as_sim_free(s);
	assert_int_equal(as_scenario_least_start(copy, &again, err,
	                                         sizeof err), 0);
	assert_near(again, pa, 0);
	/* any other change: the break-away level until asked again */
	assert_int_equal(as_scenario_set(copy, "control.mode", "pid", err,
	                                 sizeof err), 0);
	s = new_sim(copy);
	assert_false(as_sim_low_air_is_least_start(s));
	assert_near(as_sim_low_air_pressure(s), brk, 0);
	as_sim_free(s);
	as_scenario_free(copy);
	as_scenario_free(sc);
}

static int
low_air_events(const as_sim *s)
{
	int i, n = 0;

	for (i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == AS_EV_ALARM &&
		    strncmp(as_sim_event_at(s, i)->text, "low air", 7) == 0)
			n++;
	return n;
}

static void
test_alarm_at_least_start(void **state)
{
	char err[256], v[64];
	double pa;
	as_scenario *sc = tu_nominal();
	as_sim *s;

	(void)state;
	assert_int_equal(as_scenario_least_start(sc, &pa, err, sizeof err), 0);
	snprintf(v, sizeof v, "%.6f bar", pa / BAR - 0.5);
	assert_int_equal(as_scenario_set(sc, "tank.pressure", v, err,
	                                 sizeof err), 0);
	s = new_sim(sc);
	assert_int_equal(as_sim_alarms(s) & AS_ALARM_LOW_AIR, AS_ALARM_LOW_AIR);
	assert_int_equal(low_air_events(s), 1);
	assert_non_null(strstr(as_sim_event_at(s, 0)->text, "a start needs"));
	as_sim_free(s);
	snprintf(v, sizeof v, "%.6f bar", pa / BAR + 0.5);
	assert_int_equal(as_scenario_set(sc, "tank.pressure", v, err,
	                                 sizeof err), 0);
	s = new_sim(sc);
	assert_int_equal(as_sim_alarms(s) & AS_ALARM_LOW_AIR, 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	assert_true(as_sim_metrics(s)->success);
	assert_true(as_sim_metrics(s)->bottle_end_bar < pa / BAR);
	assert_int_equal(as_sim_alarms(s) & AS_ALARM_LOW_AIR, AS_ALARM_LOW_AIR);
	assert_int_equal(low_air_events(s), 1);
	as_sim_free(s);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_definition),
		cmocka_unit_test(test_cache),
		cmocka_unit_test(test_alarm_at_least_start),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
