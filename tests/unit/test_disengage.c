/*
 * test_disengage.c - when the starter comes out (control/sequence.c): at
 * the disengagement speed once the engine has fired, never before.  The
 * state machine alone, the nominal start, and the on/off start from a
 * 100 m3 receiver at 40 bar that used to pass the disengagement speed
 * while purging and stall before its gas came.
 */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "airstart/metrics.h"
#include "airstart/physics.h"
#include "sim/engine_impl.h"

#define RPM(x) ((x) / AS_RPM)

/* The speed the starter-disengaged event says, rpm (NAN: no event). */
static double
disengage_rpm(const as_sim *s)
{
	for (int i = 0; i < as_sim_event_count(s); i++) {
		const as_event *e = as_sim_event_at(s, i);
		const char *at = strstr(e->text, " at ");

		if (e->kind == AS_EV_DISENGAGE && at != NULL)
			return strtod(at + 4, NULL);
	}
	return NAN;
}

/* The sequence on its own: the speed through omega_d before any
 * combustion is no reason to disengage; a combustion at or above it is;
 * one above the success speed is the start's success as well. */
static void
test_sequence_waits_for_combustion(void **state)
{
	as_sim *s = tu_sim_kv(NULL);
	const as_params *p = &s->p;
	double w_d = p->disengage_speed;
	double w_ok = p->success_fraction * p->gov_speed;
	seq q;
	unsigned act;

	(void)state;
	seq_init(&q);
	seq_feed(&q, p, SEQ_START, 0.0, 0.0, NULL);
	seq_feed(&q, p, SEQ_SPEED_FUEL_ON, 1.0, p->on_speed, NULL);
	assert_false(seq_may_disengage(&q));
	act = seq_feed(&q, p, SEQ_SPEED_DISENGAGE, 2.0, w_d, NULL);
	assert_int_equal(act, 0);
	assert_true(q.engaged);
	seq_feed(&q, p, SEQ_PURGE_MET, 3.0, 1.05 * w_d, NULL);
	assert_true(q.fuel_on);
	assert_true(q.engaged);
	seq_feed(&q, p, SEQ_GAS_DUE, 4.6, 1.05 * w_d, NULL);
	act = seq_feed(&q, p, SEQ_COMBUSTION, 5.0, 1.05 * w_d, NULL);
	assert_true(act & SEQ_ACT_DISENGAGE);
	assert_true(act & SEQ_ACT_CLOSE_VALVE);
	assert_false(act & SEQ_ACT_SUCCESS);
	assert_false(q.engaged);
	assert_int_equal(q.state, AS_SEQ_RUNNING);

	/* fired below omega_d: engaged on, out at the crossing */
	seq_init(&q);
	seq_feed(&q, p, SEQ_START, 0.0, 0.0, NULL);
	seq_feed(&q, p, SEQ_SPEED_FUEL_ON, 1.0, p->on_speed, NULL);
	seq_feed(&q, p, SEQ_PURGE_MET, 3.0, p->on_speed, NULL);
	seq_feed(&q, p, SEQ_GAS_DUE, 4.6, p->on_speed, NULL);
	act = seq_feed(&q, p, SEQ_COMBUSTION, 5.0, p->on_speed, NULL);
	assert_int_equal(act, 0);
	assert_true(seq_may_disengage(&q));
	assert_int_equal(q.state, AS_SEQ_FIRING);
	act = seq_feed(&q, p, SEQ_SPEED_DISENGAGE, 5.5, w_d, NULL);
	assert_int_equal(act, SEQ_ACT_DISENGAGE | SEQ_ACT_CLOSE_VALVE);
	assert_false(seq_may_disengage(&q));

	/* fired above the success speed: the crossing is behind it */
	seq_init(&q);
	seq_feed(&q, p, SEQ_START, 0.0, 0.0, NULL);
	seq_feed(&q, p, SEQ_SPEED_FUEL_ON, 1.0, p->on_speed, NULL);
	seq_feed(&q, p, SEQ_PURGE_MET, 3.0, w_ok, NULL);
	seq_feed(&q, p, SEQ_GAS_DUE, 4.6, w_ok, NULL);
	act = seq_feed(&q, p, SEQ_COMBUSTION, 5.0, 1.01 * w_ok, NULL);
	assert_true(act & SEQ_ACT_DISENGAGE);
	assert_true(act & SEQ_ACT_SUCCESS);
	assert_true(q.ended);
	assert_true(q.success);
	assert_non_null(strstr(q.reason, "running on its own"));
	as_sim_free(s);
}

/* A start of the nominal scenario with kv set, run to its outcome. */
static as_sim *
start_run(const char *const *kv)
{
	char err[256];
	as_sim *s = tu_sim_kv(kv);

	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	if (as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) >=
	    AS_ERR_STATE)
		fail_msg("run: %s", err);
	return s;
}

/* Fuel on, then the first combustion, then the starter out at omega_d,
 * and the engine on to its success. */
static void
assert_ordered_success(const as_sim *s)
{
	const as_metrics *m = as_sim_metrics(s);

	if (!m->success)
		fail_msg("no success: %s", m->reason);
	assert_true(m->t_fuel_on_s < m->t_ignition_s);
	assert_true(m->t_ignition_s <= m->t_disengage_s);
	assert_true(m->t_disengage_s < m->t_end_s);
}

/* The nominal start: fired below omega_d, out at it (150 rpm). */
static void
test_nominal(void **state)
{
	as_sim *s = start_run(NULL);

	(void)state;
	assert_ordered_success(s);
	assert_true(as_sim_metrics(s)->t_ignition_s <
	            as_sim_metrics(s)->t_disengage_s);
	assert_near(disengage_rpm(s), s->p.disengage_speed * AS_RPM, 0.1);
	as_sim_free(s);
}

/* 100 m3 at 40 bar on the on/off valve: the starter drives the engine
 * past 150 rpm while purging; it stays in through fuel-on and the rack
 * delay, comes out no earlier than the first combustion, and the start
 * succeeds (it stalled at 4.69 s when the speed alone decided). */
static void
test_large_receiver_onoff(void **state)
{
	const char *kv[] = { "tank.volume", "100 m3", "tank.pressure",
	                     "40 bar", "control.mode", "onoff", NULL };
	as_sim *s = start_run(kv);
	const as_metrics *m = as_sim_metrics(s);

	(void)state;
	assert_ordered_success(s);
	assert_true(m->max_purge_rpm > s->p.disengage_speed * AS_RPM);
	assert_true(disengage_rpm(s) >= s->p.disengage_speed * AS_RPM - 0.1);
	as_sim_free(s);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sequence_waits_for_combustion),
		cmocka_unit_test(test_nominal),
		cmocka_unit_test(test_large_receiver_onoff),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
