/*
 * test_alarms.c - the engine's alarms through the public API: a start on
 * which every cylinder misfires raises the gas warning and then the gas
 * alarm, each once (the hysteresis keeps them from chattering), at the
 * levels of the parameter table; the clean exhaust of cylinders firing
 * again afterwards flushes the manifold and clears them.
 * The low-air alarm stands from the start for a bottle below the least
 * pressure that breaks the shaft away, and not for the nominal bottle.
 */
#include "testutil.h"

#include <string.h>

#include <math.h>

#include "airstart/campaign.h"
#include "airstart/scenario.h"
#include "airstart/sim.h"

/*
 * The most one exhaust stroke can add to the manifold's gas, in LEL: the
 * manifold (0.175 m3) takes one swept volume (pi/4 0.26^2 0.33 m3) of a
 * charge at fraction y and loses as much mixture, so c rises by at most
 * (y - c)(1 - exp(-vd / V_ex)).  The richest charge of a start has the
 * rack at its stop (1.5) at the fuel-on speed (8.38 rad/s):
 * m_f = 0.0034 kg/s * 1.5 * 4 pi / (9 * 8.38 rad/s) of gas at 0.68 kg/m3,
 * y = m_f / 0.68 / vd, or y / 0.044 in LEL.  Hand figures, not the model's.
 */
static double
max_stroke_rise(double level)
{
	double vd = M_PI / 4.0 * 0.26 * 0.26 * 0.33;
	double mf = 0.0034 * 1.5 * 4.0 * M_PI / (9.0 * 8.38);
	double y = mf / 0.68 / vd / 0.044;

	return (y - level) * (1.0 - exp(-vd / 0.175));
}

/* Events of kind k whose text starts with prefix. */
static int
count_events(const as_sim *s, as_event_kind k, const char *prefix)
{
	int n = 0;

	for (int i = 0; i < as_sim_event_count(s); i++) {
		const as_event *e = as_sim_event_at(s, i);

		if (e->kind == k && strncmp(e->text, prefix, strlen(prefix)) == 0)
			n++;
	}
	return n;
}

static void
test_names(void **state)
{
	(void)state;
	assert_string_equal(as_event_name(AS_EV_ALARM), "alarm");
	assert_string_equal(as_event_name(AS_EV_ALARM_CLEARED), "alarm-cleared");
	assert_int_equal(as_event_parse("alarm"), AS_EV_ALARM);
	assert_int_equal(as_event_parse("alarm-cleared"), AS_EV_ALARM_CLEARED);
}

static void
test_misfire_raises_and_purge_clears(void **state)
{
	/* the gas alarm's protective action would end the start: off, to see
	 * the clean exhaust clear the alarms (test_alarm_states.c tests it) */
	as_sim *s = tu_gas_study("exhaust.gas_trip", "off");
	char err[256];
	as_sample smp;

	(void)state;
	assert_int_equal(as_sim_alarms(s), 0);
	as_sim_set_misfire(s, 0x1ffu);           /* all nine cylinders */
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_ALARM, err,
	                            sizeof err), AS_STOPPED);
	/* the warning first, at 20 %LEL or at most one stroke above it */
	as_sim_sample(s, &smp);
	assert_int_equal(as_sim_alarms(s), AS_ALARM_GAS_WARNING);
	assert_true(smp.gas_lel >= 0.20);
	assert_true(smp.gas_lel < 0.20 + max_stroke_rise(0.20));
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_ALARM, err,
	                            sizeof err), AS_STOPPED);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel >= 0.40);
	assert_true(smp.gas_lel < 0.40 + max_stroke_rise(0.40));
	assert_int_equal(as_sim_alarms(s), AS_ALARM_GAS_WARNING | AS_ALARM_GAS);

	/* the cylinders fire again: their clean exhaust flushes the gas out
	 * (a coasting shaft would not: the charges it holds are gas too) */
	as_sim_set_misfire(s, 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	assert_true(as_sim_metrics(s)->success);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 10.0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel < 0.8 * 0.20);
	assert_int_equal(as_sim_alarms(s), 0);
	/* each raised and cleared exactly once: no chatter */
	assert_int_equal(count_events(s, AS_EV_ALARM, "gas warning"), 1);
	assert_int_equal(count_events(s, AS_EV_ALARM, "gas alarm"), 1);
	assert_int_equal(count_events(s, AS_EV_ALARM_CLEARED, "gas warning"), 1);
	assert_int_equal(count_events(s, AS_EV_ALARM_CLEARED, "gas alarm"), 1);
	as_sim_free(s);
}

/* The levels come from the parameter table. */
static void
test_levels_are_parameters(void **state)
{
	as_sim *s = tu_sim_with("exhaust.gas_warning", "10 %");
	char err[256];
	as_sample smp;

	(void)state;
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_ALARM, err,
	                            sizeof err), AS_STOPPED);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel >= 0.10);
	assert_true(smp.gas_lel < 0.10 + max_stroke_rise(0.10));
	as_sim_free(s);
}

/* A start from bottle pressure pa (Pa gauge): 1 when the shaft breaks
 * away within 5 s, 0 when it does not. */
static int
breaks_away(double pa)
{
	char v[64], err[256];
	as_sim *s;
	int i, n = 0;

	snprintf(v, sizeof v, "%.6f bar", pa * 1e-5);
	s = tu_sim_with("tank.pressure", v);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_TIME, 5.0, 0, err, sizeof err);
	for (i = 0; i < as_sim_event_count(s); i++)
		n += as_sim_event_at(s, i)->kind == AS_EV_BREAKAWAY;
	as_sim_free(s);
	return n > 0;
}

static void
test_low_air(void **state)
{
	as_sim *s = tu_sim_with(NULL, NULL);
	double p_low = as_sim_low_air_pressure(s);

	(void)state;
	/* a scenario never asked for its least starting pressure: the level
	 * is the break-away supply, checked against what a start does (the
	 * shaft turns from 3 % above it and not from 3 % below it) */
	assert_false(as_sim_low_air_is_least_start(s));
	assert_true(isfinite(p_low) && p_low > 0);
	/* Table B.1's 1400 N m break-away against the catalogue's stall
	 * torque, 4260 N m x p / 14.2 bar: 1400 x 14.2 / 4260 = 4.667 bar */
	assert_near(p_low * 1e-5, 4.6667, 0.001);
	assert_int_equal(as_sim_alarms(s) & AS_ALARM_LOW_AIR, 0);
	as_sim_free(s);
	assert_int_equal(breaks_away(1.03 * p_low), 1);
	assert_int_equal(breaks_away(0.97 * p_low), 0);
	s = tu_sim_with("tank.pressure", "1.5 bar");
	assert_int_equal(as_sim_alarms(s), AS_ALARM_LOW_AIR);
	assert_int_equal(as_sim_event_count(s), 1);
	assert_int_equal(as_sim_event_at(s, 0)->kind, AS_EV_ALARM);
	as_sim_free(s);
}

/* Where the bottle crosses a level on a fine trace: the first sample
 * below it, and the one before. */
typedef struct level_watch {
	double level, t_prev, p_prev, t_cross;
} level_watch;

static void
watch_bottle(void *ud, const as_sample *smp)
{
	level_watch *w = ud;

	if (isnan(w->t_cross) && smp->p_tank < w->level && !isnan(w->p_prev))
		w->t_cross = w->t_prev + (w->p_prev - w->level) /
		             (w->p_prev - smp->p_tank) * (smp->t - w->t_prev);
	w->t_prev = smp->t;
	w->p_prev = smp->p_tank;
}

/* The time of the low-air alarm of a start from 16 bar with the largest
 * step max_step, the level the least starting pressure (14.4 bar, as at
 * the prompt); *cross the crossing on a trace every 0.1 ms. */
static double
low_air_time(const char *max_step, double *cross)
{
	as_scenario *sc = tu_nominal();
	level_watch w = { 0.0, NAN, NAN, NAN };
	char err[256];
	double t = NAN, least;
	as_sim *s;

	assert_int_equal(as_scenario_set(sc, "tank.pressure", "16 bar", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_set(sc, "solver.max_step", max_step, err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_least_start(sc, &least, err, sizeof err), 0);
	s = as_sim_new(sc, err, sizeof err);
	assert_non_null(s);
	as_scenario_free(sc);
	w.level = as_sim_low_air_pressure(s);
	assert_near(w.level, least, 1e-6);
	as_sim_set_trace(s, watch_bottle, &w, 1e-4);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_TIME, 10.0, 0, err, sizeof err);
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == AS_EV_ALARM && isnan(t))
			t = as_sim_event_at(s, i)->t;
	as_sim_free(s);
	*cross = w.t_cross;
	return t;
}

/* The bottle falling through the low-air level raises the alarm at the
 * crossing (a root of the stepper), not at the end of the step that
 * passes it: at the trace's crossing, whatever the step size. */
static void
test_low_air_at_crossing(void **state)
{
	double cross5, cross20;
	double t5 = low_air_time("5 deg", &cross5);
	double t20 = low_air_time("20 deg", &cross20);

	(void)state;
	assert_true(isfinite(cross20) && cross20 > 0.1);
	assert_near(t20, cross20, 2e-4);
	assert_near(t5, cross5, 2e-4);
	assert_near(t5, t20, 1e-5);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_names),
		cmocka_unit_test(test_misfire_raises_and_purge_clears),
		cmocka_unit_test(test_levels_are_parameters),
		cmocka_unit_test(test_low_air),
		cmocka_unit_test(test_low_air_at_crossing),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
