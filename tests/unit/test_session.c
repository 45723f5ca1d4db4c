/*
 * test_session.c - what a live session relies on: the one bottle
 * consecutive starts draw on (and that a campaign draws on the same way),
 * refill, the operator stop after a success, the end of a start, and an
 * event log that neither overflows nor loses the event a run waits for.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"

static as_scenario *
big_bottle(void)
{
	char err[256];
	as_scenario *sc = tu_nominal();

	if (as_scenario_set(sc, "tank.volume", "1.5 m3", err, sizeof err) ||
	    as_scenario_set(sc, "tank.pressure", "30 bar", err, sizeof err))
		fail_msg("%s", err);
	return sc;
}

static as_sim *
started(const as_scenario *sc, const as_bottle *b)
{
	char err[256];
	as_sim *s = as_sim_new_bottle(sc, b, err, sizeof err);

	if (s == NULL || as_sim_start(s, err, sizeof err) != 0)
		fail_msg("start: %s", err);
	return s;
}

static void
run_or_fail(as_sim *s, as_run_kind k, double amount, as_event_kind until)
{
	char err[256] = "";

	if (as_sim_run(s, k, amount, until, err, sizeof err) >= AS_ERR_STATE)
		fail_msg("run: %s", err);
}

static const as_event *
last_event(const as_sim *s)
{
	return as_sim_event_at(s, as_sim_event_count(s) - 1);
}

/* Ideal-gas mass of the bottle, m = P V / (R T), P gauge in Pa. */
static double
gas_mass(const as_scenario *sc, double p_gauge, double temp)
{
	return (p_gauge + sc->p.p_atm_abs) * sc->p.tank_volume /
	       (sc->p.gas_constant * temp);
}

/* The second start begins at the pressure the first left, at the engine
 * room's temperature, holding the mass the gas law gives for that. */
static void
test_bottle_carry(void **state)
{
	as_scenario *sc = big_bottle();
	as_sim *s1, *s2;
	as_sample end1;
	as_bottle b, kept;

	(void)state;
	s1 = started(sc, NULL);
	run_or_fail(s1, AS_RUN_OUTCOME, 0, AS_EV_START);
	assert_true(as_sim_metrics(s1)->success);
	as_sim_sample(s1, &end1);
	as_sim_bottle(s1, 0, &b);
	as_sim_bottle(s1, 1, &kept);
	assert_int_equal(b.starts, 1);
	assert_near(b.pressure, end1.p_tank, 1e-6);
	assert_near(b.temperature, 318.0, 1e-9);  /* tank.temperature */
	assert_true(end1.t_tank < 318.0 - 1.0);   /* it had cooled */
	assert_near(kept.temperature, end1.t_tank, 1e-12);
	s2 = started(sc, &b);
	assert_rel(s2->y[Y_MASS], gas_mass(sc, end1.p_tank, 318.0), 1e-12);
	assert_near(as_sim_metrics(s2)->bottle_start_bar,
	            as_sim_metrics(s1)->bottle_end_bar, 1e-9);
	assert_non_null(strstr(as_sim_event_at(s2, 0)->text,
	                       "1 start given since filled"));
	as_sim_bottle(s2, 0, &b);
	assert_int_equal(b.starts, 2);
	as_sim_free(s1);
	as_sim_free(s2);
	as_scenario_free(sc);
}

/* A campaign is the same thing run start after start: its second start is
 * the live second start, bit for bit. */
static void
test_campaign_same_bottle(void **state)
{
	as_scenario *sc = big_bottle();
	as_campaign_opts o;
	as_campaign c;
	as_sim *s1, *s2;
	as_bottle b;
	char err[256];

	(void)state;
	as_campaign_opts_default(&o);
	o.max_starts = 2;
	if (as_campaign_run(sc, &o, &c, err, sizeof err) != 0)
		fail_msg("campaign: %s", err);
	assert_int_equal(c.n, 2);
	s1 = started(sc, NULL);
	run_or_fail(s1, AS_RUN_OUTCOME, 0, AS_EV_START);
	as_sim_bottle(s1, 0, &b);
	s2 = started(sc, &b);
	run_or_fail(s2, AS_RUN_OUTCOME, 0, AS_EV_START);
	assert_near(c.starts[1].p_start, b.pressure, 1e-6);
	assert_true(c.starts[1].m.air_used_kg ==
	            as_sim_metrics(s2)->air_used_kg);
	assert_true(c.starts[1].m.bottle_end_bar ==
	            as_sim_metrics(s2)->bottle_end_bar);
	as_campaign_free(&c);
	as_sim_free(s1);
	as_sim_free(s2);
	as_scenario_free(sc);
}

/* Refill: back to tank.pressure with no starts given, refused while a
 * start draws air; the ended start's own figures do not move. */
static void
test_refill(void **state)
{
	as_scenario *sc = big_bottle();
	as_sim *s = started(sc, NULL);
	double end_bar;
	as_bottle b;
	char err[256];

	(void)state;
	assert_int_equal(as_sim_refill(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "between starts"));
	run_or_fail(s, AS_RUN_OUTCOME, 0, AS_EV_START);
	end_bar = as_sim_metrics(s)->bottle_end_bar;
	assert_int_equal(as_sim_refill(s, err, sizeof err), 0);
	as_sim_bottle(s, 0, &b);
	assert_near(b.pressure, 30e5, 1e-6);
	assert_int_equal(b.starts, 0);
	run_or_fail(s, AS_RUN_TIME, 1.0, AS_EV_START);
	assert_true(as_sim_metrics(s)->bottle_end_bar == end_bar);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Stop after a success: the gas goes off, the outcome stays, the engine
 * coasts to rest, and no start is possible until it is there. */
static void
test_stop_after_success(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = started(sc, NULL);
	char err[256];

	(void)state;
	run_or_fail(s, AS_RUN_OUTCOME, 0, AS_EV_START);
	assert_true(as_sim_metrics(s)->success);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "running on its own"));
	assert_int_equal(as_sim_stop(s, err, sizeof err), 0);
	assert_int_equal(last_event(s)->kind, AS_EV_STOP);
	assert_int_equal(as_sim_state(s), AS_SEQ_STOPPED);
	assert_true(as_sim_metrics(s)->success);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "wait for it to stop"));
	run_or_fail(s, AS_RUN_END, 0, AS_EV_START);
	assert_int_equal(last_event(s)->kind, AS_EV_AT_REST);
	assert_near(s->y[Y_OMEGA], 0.0, 0.0);
	assert_true(s->gov.rack == 0.0);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_stop(s, err, sizeof err), -1);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A failed start's end is the engine at rest, ready for the next; after
 * its end a run goes on in time, AS_RUN_ON_S seconds. */
static void
test_failed_start_rests(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = as_sim_new(sc, NULL, 0);
	char err[256];
	double t;

	(void)state;
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_or_fail(s, AS_RUN_END, 0, AS_EV_START);
	assert_false(as_sim_metrics(s)->success);
	assert_true(s->stuck);
	/* every cylinder misfiring ends the start by the failed-ignition
	 * rule, which asks for a blow-through first; with that interlock off
	 * nothing else holds the engine: it is at rest */
	assert_int_equal(as_sim_can_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "repurge"));
	s->p.il_repurge = 0;
	assert_int_equal(as_sim_can_start(s, err, sizeof err), 0);
	/* at rest after the end, with nothing pending, nothing can come */
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_ALARM, err,
	                            sizeof err), AS_ERR_STATE);
	assert_non_null(strstr(err, "at rest"));
	t = s->t;
	assert_int_equal(as_sim_run(s, AS_RUN_END, 0, AS_EV_START, err,
	                            sizeof err), AS_OK);
	assert_near(s->t - t, 10.0, 1e-9);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A time request that meets the outcome stops once the release valve has
 * shut: the start's air is whole there (a later run adds nothing). */
static void
test_time_request_whole_air(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = started(sc, NULL);
	double air;

	(void)state;
	run_or_fail(s, AS_RUN_TIME, 60.0, AS_EV_START);
	assert_true(as_sim_metrics(s)->ended);
	assert_int_equal(last_event(s)->kind, AS_EV_VALVE_CLOSED);
	air = as_sim_metrics(s)->air_used_kg;
	run_or_fail(s, AS_RUN_TIME, 5.0, AS_EV_START);
	assert_true(as_sim_metrics(s)->air_used_kg == air);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* 300 faults injected and cleared at rest log 600 events before the
 * button: the log grows, `run until fuel-on' still stops there, and a
 * copy holds its own log and continues bit for bit. */
static void
test_log_unbounded(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = as_sim_new(sc, NULL, 0), *d;
	as_fault f;
	char err[256];
	int i, n;

	(void)state;
	memset(&f, 0, sizeof f);
	f.kind = AS_FAULT_LEAK;
	f.value = 0.001;
	f.trigger = AS_TRIG_NOW;
	for (i = 0; i < 300; i++) {
		assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
		assert_int_equal(as_sim_fault_clear(s, -1, err, sizeof err), 1);
	}
	assert_int_equal(as_sim_event_count(s), 600);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_FUEL_ON, err,
	                            sizeof err), AS_STOPPED);
	assert_int_equal(last_event(s)->kind, AS_EV_FUEL_ON);
	assert_false(as_sim_metrics(s)->ended);
	d = as_sim_dup(s);
	assert_non_null(d);
	assert_true(d->events != s->events);
	run_or_fail(s, AS_RUN_OUTCOME, 0, AS_EV_START);
	run_or_fail(d, AS_RUN_OUTCOME, 0, AS_EV_START);
	n = as_sim_event_count(s);
	assert_int_equal(as_sim_event_count(d), n);
	for (i = 0; i < n; i++)
		assert_memory_equal(as_sim_event_at(d, i), as_sim_event_at(s, i),
		                    sizeof(as_event));
	assert_memory_equal(d->y, s->y, sizeof s->y);
	as_sim_free(s);
	as_sim_free(d);
	as_scenario_free(sc);
}

/* An event that cannot come is refused before anything runs. */
static void
test_event_cannot_come(void **state)
{
	as_scenario *sc = tu_nominal();   /* fuel.logic time */
	as_sim *s = started(sc, NULL);
	char err[256];
	int i;

	(void)state;
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_PURGE_COMPLETE,
	                            err, sizeof err), AS_ERR_STATE);
	assert_non_null(strstr(err, "crank fuel logic"));
	assert_near(s->t, 0.0, 0.0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_STOP, err,
	                            sizeof err), AS_ERR_STATE);
	run_or_fail(s, AS_RUN_EVENT, 0, AS_EV_FUEL_ON);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_FUEL_ON, err,
	                            sizeof err), AS_ERR_STATE);
	assert_non_null(strstr(err, "comes once"));
	as_sim_free(s);
	/* under the crank logic the purge is the PLC's condition: it comes */
	if (as_scenario_set(sc, "fuel.logic", "crank", err, sizeof err) != 0)
		fail_msg("%s", err);
	s = started(sc, NULL);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_PURGE_COMPLETE,
	                            err, sizeof err), AS_STOPPED);
	assert_false(as_sim_metrics(s)->ended);
	/* the fuel-on it allows is logged at the same instant */
	for (i = as_sim_event_count(s) - 1; i >= 0; i--)
		if (as_sim_event_at(s, i)->kind == AS_EV_PURGE_COMPLETE)
			break;
	assert_true(i >= 0);
	assert_near(as_sim_event_at(s, i)->t, s->t, 0.0);
	as_sim_free(s);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_bottle_carry),
		cmocka_unit_test(test_campaign_same_bottle),
		cmocka_unit_test(test_refill),
		cmocka_unit_test(test_stop_after_success),
		cmocka_unit_test(test_failed_start_rests),
		cmocka_unit_test(test_time_request_whole_air),
		cmocka_unit_test(test_log_unbounded),
		cmocka_unit_test(test_event_cannot_come),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
