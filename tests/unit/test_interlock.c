/*
 * test_interlock.c - the start interlocks, the failed-ignition rule and
 * the blow-through, through the public API: each interlock blocks with its
 * reason and unblocks; with every cylinder misfiring the start ends
 * sequence.ignition_timeout after the gas is admitted (it used to crank
 * the whole 30 s and drain the bottle to about 2 bar) and asks for a
 * blow-through; `purge' clears it, the manifold gas falling as a well-mixed
 * volume flushed by pure air does; a whole-state copy carries it all.
 */
#include "testutil.h"

#include <string.h>

#include "airstart/campaign.h"

#define BAR 1e5

static as_sim *
sim_from(const as_scenario *sc, const as_bottle *b)
{
	char err[256];
	as_sim *s = as_sim_new_bottle(sc, b, err, sizeof err);

	if (s == NULL)
		fail_msg("as_sim_new_bottle: %s", err);
	return s;
}

static void
run_end(as_sim *s)
{
	char err[256] = "";
	as_status st = as_sim_run(s, AS_RUN_END, 0, AS_EV_START, err, sizeof err);

	if (st != AS_OK && st != AS_STOPPED)
		fail_msg("run: %s", err);
}

static const as_event *
first_event(const as_sim *s, as_event_kind k)
{
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == k)
			return as_sim_event_at(s, i);
	return NULL;
}

static as_interlock
interlock(const as_sim *s, as_interlock_id id)
{
	as_interlock il[AS_IL_COUNT];

	as_sim_interlocks(s, il, AS_IL_COUNT);
	return il[id];
}

/* A failed start with every cylinder misfiring; the sim at rest after. */
static as_sim *
misfired(const as_scenario *sc)
{
	char err[256];
	as_scenario *own = as_scenario_dup(sc);
	as_sim *s;

	/* the gas alarm's trip would end these starts before the rule they
	 * study: it is the safety system's other half (test_alarm_states) */
	assert_non_null(own);
	assert_int_equal(as_scenario_set(own, "exhaust.gas_trip", "off", err,
	                                 sizeof err), 0);
	s = sim_from(own, NULL);
	as_scenario_free(own);
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_end(s);
	return s;
}

/* The failed-ignition rule ends the start the timeout after the first
 * charge of gas meets its ignition.  That charge is closed after the gas
 * reaches the valves (fuel.rack_delay, 1.6 s, after fuel-on) and burns at
 * its top dead centre, within one revolution (0.75 s at the 80 rpm fuel-on
 * speed): so the failure lies in (t_gas + timeout, t_gas + 0.75 s +
 * timeout], and two timeouts on the same start differ by exactly their
 * difference (the same first charge).  Times from the event log, the
 * delays from the table's defaults, not from the code. */
static void
test_ignition_timeout(void **state)
{
	as_scenario *sc = tu_nominal();
	char err[256];
	double timeout[] = { 5.0, 2.0 }, t_fail[2];

	(void)state;
	for (int k = 0; k < 2; k++) {
		char v[64];
		as_sim *s;
		const as_event *fo, *gas, *fail;

		snprintf(v, sizeof v, "%g s", timeout[k]);
		assert_int_equal(as_scenario_set(sc, "sequence.ignition_timeout",
		                                 v, err, sizeof err), 0);
		s = misfired(sc);
		fo = first_event(s, AS_EV_FUEL_ON);
		gas = first_event(s, AS_EV_GAS_ADMITTED);
		fail = first_event(s, AS_EV_FAILURE);
		assert_non_null(fo);
		assert_non_null(gas);
		assert_non_null(fail);
		assert_near(gas->t, fo->t + 1.6, 1e-9);
		assert_true(fail->t > gas->t + timeout[k]);
		assert_true(fail->t <= gas->t + 0.75 + timeout[k]);
		t_fail[k] = fail->t;
		assert_near(as_sim_metrics(s)->t_end_s, fail->t, 1e-9);
		snprintf(v, sizeof v, "within %g s of the first charge of gas",
		         timeout[k]);
		assert_non_null(strstr(fail->text, v));
		assert_non_null(strstr(fail->text, "failed ignition"));
		assert_non_null(strstr(as_sim_metrics(s)->reason, "re-purge the "
		                       "exhaust manifold"));
		assert_false(as_sim_metrics(s)->success);
		/* 30 s of cranking left about 2 bar of the 24.9: cut off within
		 * seconds of the gas, at least a third of the bottle stays */
		assert_true(as_sim_metrics(s)->bottle_end_bar > 8.0);
		assert_true(as_sim_repurge_pending(s));
		as_sim_free(s);
	}
	/* a time event: the step lands on it */
	assert_near(t_fail[0] - t_fail[1], timeout[0] - timeout[1], 1e-9);
	as_scenario_free(sc);
}

/* With the default rule (0.5 s) and the gas trip on, a start with every
 * cylinder misfiring ends by the failed-ignition rule, before the manifold
 * reaches the 40 %LEL trip; one or two misfiring cylinders do not trip the
 * rule (the next cylinder in the firing order burns). */
static void
test_ignition_rule_first(void **state)
{
	as_sim *s = tu_sim_with(NULL, NULL);
	char err[256];
	const as_event *fail;

	(void)state;
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_end(s);
	fail = first_event(s, AS_EV_FAILURE);
	assert_non_null(fail);
	assert_non_null(strstr(fail->text, "failed ignition"));
	assert_true(as_sim_repurge_pending(s));
	as_sim_free(s);
	for (int a = 0; a < 9; a++)
		for (int b = a; b < 9; b++) {
			s = tu_sim_with(NULL, NULL);
			as_sim_set_misfire(s, 1u << a | 1u << b);
			assert_int_equal(as_sim_start(s, err, sizeof err), 0);
			run_end(s);
			if (!as_sim_metrics(s)->success)
				fail_msg("misfire %d,%d: %s", a + 1, b + 1,
				         as_sim_metrics(s)->reason);
			as_sim_free(s);
		}
}

/* The re-purge interlock blocks the next start; a blow-through turns the
 * engine on air until both 3 rev are done and the gas is below 1 %LEL,
 * then clears it.  The manifold (0.175 m3) takes one swept volume
 * (pi/4 0.26^2 0.33 m3) of pure air per exhaust stroke: after N strokes
 * c = c0 exp(-N vd / V_ex), so the blow ends at the first N with c below
 * 1 %LEL (more than the 13.5 strokes of 3 rev from this much gas). */
static void
test_repurge_and_purge(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = misfired(sc), *p;
	as_bottle b;
	as_sample smp;
	as_interlock il;
	char err[256];
	double vd = M_PI / 4.0 * 0.26 * 0.26 * 0.33, c0, c;
	int n;

	(void)state;
	as_sim_bottle(s, 0, &b);
	assert_true(b.repurge);
	assert_true(b.gas_set);
	assert_int_equal(b.failed, 1);
	c0 = b.gas_lel;
	assert_true(c0 > 0.1);   /* the unburned gas stays in the manifold */
	p = sim_from(sc, &b);
	il = interlock(p, AS_IL_REPURGE);
	assert_true(il.active);
	assert_int_equal(as_sim_start(p, err, sizeof err), -1);
	assert_non_null(strstr(err, "repurge interlock"));
	assert_non_null(strstr(err, "'purge'"));

	/* the failed start left too little air to turn the engine past
	 * compression: fill the bottle first (the re-purge and the gas stay) */
	assert_int_equal(as_sim_refill(p, err, sizeof err), 0);
	assert_true(interlock(p, AS_IL_REPURGE).active);
	assert_int_equal(as_sim_blow_through(p, err, sizeof err), 0);
	assert_true(as_sim_is_blow_through(p));
	assert_int_equal(as_sim_run(p, AS_RUN_EVENT, 0, AS_EV_BLOW_END, err,
	                            sizeof err), AS_STOPPED);
	as_sim_sample(p, &smp);
	for (n = 0, c = c0; c >= 0.01; n++)
		c *= exp(-vd / 0.175);
	assert_true(n > 14);
	assert_rel(smp.gas_lel, c, 1e-9);
	assert_non_null(strstr(as_sim_event_at(p, as_sim_event_count(p) - 1)
	                       ->text, "blow-through done"));
	assert_false(as_sim_repurge_pending(p));
	/* no fuel-on, no ignition, no start counted */
	assert_null(first_event(p, AS_EV_FUEL_ON));
	assert_false(as_sim_metrics(p)->started);
	run_end(p);
	assert_int_equal(as_sim_can_start(p, err, sizeof err), 0);
	as_sim_bottle(p, 0, &b);
	assert_int_equal(b.starts, 0);   /* no start since the refill */
	assert_int_equal(b.purges, 1);
	assert_int_equal(b.failed, 0);   /* the refill counts anew */
	as_sim_free(p);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A blow-through that cannot get the gas down in the time limit ends
 * "not done" and the re-purge stays pending. */
static void
test_purge_time_limit(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = misfired(sc), *p;
	as_bottle b;
	char err[256];

	(void)state;
	as_sim_bottle(s, 0, &b);
	assert_int_equal(as_scenario_set(sc, "sequence.time_limit", "1 s", err,
	                                 sizeof err), 0);
	p = sim_from(sc, &b);
	assert_int_equal(as_sim_blow_through(p, err, sizeof err), 0);
	run_end(p);
	assert_non_null(strstr(first_event(p, AS_EV_BLOW_END)->text,
	                       "not done within 1 s"));
	assert_near(first_event(p, AS_EV_BLOW_END)->t, 1.0, 1e-9);
	assert_true(as_sim_repurge_pending(p));
	as_sim_free(p);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Low air: below the least starting pressure (the campaign's bisection,
 * an independent search) plus the 0.5 bar margin; the library's own
 * studies start there (as_sim_start), the operator's question refuses. */
static void
test_low_air(void **state)
{
	as_scenario *sc = tu_nominal();
	as_bottle b;
	as_interlock il;
	as_sim *s;
	char err[256];
	double least;

	(void)state;
	assert_int_equal(as_scenario_least_start(sc, &least, err, sizeof err), 0);
	as_bottle_full(sc, &b);
	b.pressure = least + 0.25 * BAR;
	s = sim_from(sc, &b);
	il = interlock(s, AS_IL_LOW_AIR);
	assert_true(il.active);
	assert_near(il.limit, least / BAR + 0.5, 1e-9);
	assert_near(il.value, least / BAR + 0.25, 1e-6);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "low-air interlock"));
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_free(s);

	b.pressure = least + 0.75 * BAR;
	s = sim_from(sc, &b);
	assert_false(interlock(s, AS_IL_LOW_AIR).active);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), 0);
	as_sim_free(s);

	b.pressure = least + 0.25 * BAR;
	assert_int_equal(as_scenario_set(sc, "interlock.low_air", "off", err,
	                                 sizeof err), 0);
	s = sim_from(sc, &b);
	il = interlock(s, AS_IL_LOW_AIR);
	assert_false(il.enabled);
	assert_false(il.active);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), 0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Turning: running on its own, and coasting after a stop. */
static void
test_turning(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = sim_from(sc, NULL);
	char err[256];

	(void)state;
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err,
	                            sizeof err), AS_STOPPED);
	assert_true(as_sim_metrics(s)->success);
	assert_true(interlock(s, AS_IL_TURNING).active);
	assert_true(interlock(s, AS_IL_TURNING).value > 100.0);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "turning interlock: the engine is running "
	                       "on its own"));
	assert_int_equal(as_sim_turning_gear(s, 1, err, sizeof err), -1);
	assert_non_null(strstr(err, "turning"));
	assert_int_equal(as_sim_stop(s, err, sizeof err), 0);
	run_end(s);
	assert_false(interlock(s, AS_IL_TURNING).active);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), 0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Turning gear: engaged it refuses the start and the blow-through; out,
 * both go; switched off it refuses nothing. */
static void
test_turning_gear(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = sim_from(sc, NULL), *t;
	as_bottle b;
	char err[256];

	(void)state;
	assert_int_equal(as_sim_turning_gear(s, 1, err, sizeof err), 0);
	assert_true(as_sim_turning_gear_engaged(s));
	assert_int_equal(as_sim_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "turning-gear interlock"));
	assert_int_equal(as_sim_blow_through(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "turning-gear interlock"));
	/* the next simulation carries it */
	as_sim_bottle(s, 0, &b);
	t = sim_from(sc, &b);
	assert_true(interlock(t, AS_IL_TURNING_GEAR).active);
	as_sim_free(t);
	assert_int_equal(as_sim_turning_gear(s, 0, err, sizeof err), 0);
	assert_false(interlock(s, AS_IL_TURNING_GEAR).active);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	/* engaging while a start draws air is refused */
	assert_int_equal(as_sim_turning_gear(s, 1, err, sizeof err), -1);
	as_sim_free(s);

	assert_int_equal(as_scenario_set(sc, "interlock.turning_gear", "off",
	                                 err, sizeof err), 0);
	s = sim_from(sc, NULL);
	assert_int_equal(as_sim_turning_gear(s, 1, err, sizeof err), 0);
	assert_false(interlock(s, AS_IL_TURNING_GEAR).active);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Attempts: a start from 1.5 bar cannot break the shaft away and fails at
 * once; three in a row on the bottle block the fourth; a refill counts
 * anew, an operator stop is no attempt, a success resets the count. */
static void
test_attempts(void **state)
{
	as_scenario *sc = tu_nominal();
	as_bottle b;
	as_sim *s;
	char err[256];

	(void)state;
	as_bottle_full(sc, &b);
	b.pressure = 1.5 * BAR;
	for (int k = 1; k <= 3; k++) {
		s = sim_from(sc, &b);
		assert_int_equal(as_sim_start(s, err, sizeof err), 0);
		run_end(s);
		assert_false(as_sim_metrics(s)->success);
		as_sim_bottle(s, 0, &b);
		assert_int_equal(b.failed, k);
		assert_int_equal(interlock(s, AS_IL_ATTEMPTS).active, k >= 3);
		as_sim_free(s);
	}
	s = sim_from(sc, &b);
	assert_near(interlock(s, AS_IL_ATTEMPTS).value, 3.0, 0.0);
	assert_near(interlock(s, AS_IL_ATTEMPTS).limit, 3.0, 0.0);
	assert_int_equal(as_sim_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "attempts interlock: 3 consecutive failed"));
	assert_int_equal(as_sim_refill(s, err, sizeof err), 0);
	assert_false(interlock(s, AS_IL_ATTEMPTS).active);
	/* stopped by the operator: not counted */
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 0.5, AS_EV_START, err,
	                            sizeof err), AS_OK);
	assert_int_equal(as_sim_stop(s, err, sizeof err), 0);
	as_sim_bottle(s, 0, &b);
	assert_int_equal(b.failed, 0);
	as_sim_free(s);
	/* two failures, then a success from a full bottle that keeps them */
	as_bottle_full(sc, &b);
	b.failed = 2;
	s = sim_from(sc, &b);
	assert_false(interlock(s, AS_IL_ATTEMPTS).active);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_end(s);
	assert_true(as_sim_metrics(s)->success);
	as_sim_bottle(s, 0, &b);
	assert_int_equal(b.failed, 0);
	as_sim_free(s);
	/* off: 0 */
	assert_int_equal(as_scenario_set(sc, "interlock.max_attempts", "0",
	                                 err, sizeof err), 0);
	b.failed = 50;
	s = sim_from(sc, &b);
	assert_false(interlock(s, AS_IL_ATTEMPTS).enabled);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), 0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A whole-state copy carries the interlock state, and a blow-through
 * from the copy continues bit for bit as from the original. */
static void
test_dup_carries(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *f = misfired(sc), *a, *d;
	as_interlock ia[AS_IL_COUNT], id[AS_IL_COUNT];
	as_bottle b, bd;
	as_sample sa, sd;
	char err[256];

	(void)state;
	as_sim_bottle(f, 0, &b);
	a = sim_from(sc, &b);
	d = as_sim_dup(a);
	assert_non_null(d);
	as_sim_interlocks(a, ia, AS_IL_COUNT);
	as_sim_interlocks(d, id, AS_IL_COUNT);
	for (int i = 0; i < AS_IL_COUNT; i++) {
		assert_int_equal(ia[i].active, id[i].active);
		assert_memory_equal(&ia[i].value, &id[i].value, sizeof(double));
		assert_string_equal(ia[i].reason, id[i].reason);
	}
	as_sim_bottle(a, 1, &b);
	as_sim_bottle(d, 1, &bd);
	assert_memory_equal(&b, &bd, sizeof b);
	assert_int_equal(as_sim_blow_through(a, err, sizeof err), 0);
	assert_int_equal(as_sim_blow_through(d, err, sizeof err), 0);
	run_end(a);
	run_end(d);
	as_sim_sample(a, &sa);
	as_sim_sample(d, &sd);
	assert_true(sa.t == sd.t && sa.crank_angle == sd.crank_angle &&
	            sa.p_tank == sd.p_tank && sa.gas_lel == sd.gas_lel &&
	            sa.air_used == sd.air_used && sa.state == sd.state);
	assert_int_equal(as_sim_repurge_pending(a), as_sim_repurge_pending(d));
	as_sim_free(a);
	as_sim_free(d);
	as_sim_free(f);
	as_scenario_free(sc);
}

/* The emergency stop ends a start under way and latches a shutdown that
 * refuses the next start with its reason; the reset is refused while the
 * shaft turns, clears it at rest, and is logged both ways.  The latch
 * rides with the bottle into the next simulation; with
 * interlock.shutdown off it refuses nothing. */
static void
test_shutdown(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = sim_from(sc, NULL), *next;
	as_bottle b;
	char err[256];

	(void)state;
	assert_false(interlock(s, AS_IL_SHUTDOWN).active);
	assert_null(as_sim_shutdown_cause(s));
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 2.0, 0, err, sizeof err),
	                 AS_OK);
	assert_int_equal(as_sim_shutdown(s, err, sizeof err), 0);
	assert_non_null(first_event(s, AS_EV_STOP));
	assert_non_null(first_event(s, AS_EV_SHUTDOWN));
	assert_string_equal(as_sim_shutdown_cause(s), "the emergency stop");
	/* a second press changes nothing and says so */
	assert_int_equal(as_sim_shutdown(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "already latched"));
	/* turning: no reset */
	assert_int_equal(as_sim_shutdown_reset(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "turning"));
	run_end(s);
	assert_true(interlock(s, AS_IL_SHUTDOWN).active);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "shutdown interlock: shutdown by the "
	                       "emergency stop is latched"));
	/* the latch rides with the bottle to the next start */
	as_sim_bottle(s, 0, &b);
	next = sim_from(sc, &b);
	assert_int_equal(as_sim_start(next, err, sizeof err), -1);
	assert_non_null(strstr(err, "shutdown interlock"));
	assert_int_equal(as_sim_shutdown_reset(next, err, sizeof err), 0);
	assert_null(as_sim_shutdown_cause(next));
	assert_int_equal(as_sim_shutdown_reset(next, err, sizeof err), -1);
	assert_non_null(strstr(err, "no shutdown is latched"));
	assert_int_equal(as_sim_can_start(next, err, sizeof err), 0);
	as_sim_free(next);
	/* switched off, the latch stands but refuses nothing */
	assert_int_equal(as_scenario_set(sc, "interlock.shutdown", "off", err,
	                                 sizeof err), 0);
	next = sim_from(sc, &b);
	assert_false(interlock(next, AS_IL_SHUTDOWN).enabled);
	assert_false(interlock(next, AS_IL_SHUTDOWN).active);
	assert_string_equal(as_sim_shutdown_cause(next), "the emergency stop");
	as_sim_free(next);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* The gas trip's protective action latches a shutdown besides the
 * re-purge: a blow-through clears the re-purge, and the start is still
 * refused until the shutdown is reset. */
static void
test_gas_trip_latches(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = sim_from(sc, NULL), *p;
	as_bottle b;
	char err[256];

	(void)state;
	as_sim_set_misfire(s, 0x1ffu);
	/* the failed-ignition rule would end it before the trip */
	assert_int_equal(as_scenario_set(sc, "sequence.ignition_timeout", "60 s",
	                                 err, sizeof err), 0);
	as_sim_free(s);
	s = sim_from(sc, NULL);
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_end(s);
	assert_non_null(strstr(as_sim_metrics(s)->reason, "start aborted"));
	assert_string_equal(as_sim_shutdown_cause(s), "the gas trip");
	assert_true(interlock(s, AS_IL_SHUTDOWN).active);
	assert_true(interlock(s, AS_IL_REPURGE).active);
	/* the refusal names the shutdown first, the re-purge beside it */
	assert_int_equal(as_sim_can_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "shutdown interlock"));
	assert_non_null(strstr(err, "also blocking: repurge"));
	as_sim_bottle(s, 0, &b);
	p = sim_from(sc, &b);
	assert_int_equal(as_sim_blow_through(p, err, sizeof err), 0);
	run_end(p);
	assert_false(interlock(p, AS_IL_REPURGE).active);
	assert_true(interlock(p, AS_IL_SHUTDOWN).active);
	assert_int_equal(as_sim_shutdown_reset(p, err, sizeof err), 0);
	as_sim_bottle(p, 0, &b);
	as_sim_free(p);
	p = sim_from(sc, &b);
	assert_int_equal(as_sim_can_start(p, err, sizeof err), 0);
	as_sim_free(p);
	as_sim_free(s);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ignition_timeout),
		cmocka_unit_test(test_ignition_rule_first),
		cmocka_unit_test(test_repurge_and_purge),
		cmocka_unit_test(test_purge_time_limit),
		cmocka_unit_test(test_low_air),
		cmocka_unit_test(test_turning),
		cmocka_unit_test(test_turning_gear),
		cmocka_unit_test(test_attempts),
		cmocka_unit_test(test_dup_carries),
		cmocka_unit_test(test_shutdown),
		cmocka_unit_test(test_gas_trip_latches),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
