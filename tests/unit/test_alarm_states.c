/*
 * test_alarm_states.c - alarm records as an alarm panel keeps them:
 * raised (active), acknowledged, cleared, with the simulated time of each
 * transition equal to the time of the event logged for it, and the gas
 * level at the raising at or above the level (the sample, independent of
 * the record); the gas alarm's protective action ending a start with every
 * cylinder misfiring, and not with exhaust.gas_trip off, and on an engine
 * running after a success; each clearing only past its deadband (the
 * gas ripple with six cylinders misfiring raises each alarm once); ack of
 * one and of all; a re-raised alarm as a new record; a copy carrying the
 * table.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

/* The time of the last event of kind k whose text starts with prefix;
 * NAN when none. */
static double
event_time(const as_sim *s, as_event_kind k, const char *prefix)
{
	double t = NAN;

	for (int i = 0; i < as_sim_event_count(s); i++) {
		const as_event *e = as_sim_event_at(s, i);

		if (e->kind == k && strncmp(e->text, prefix, strlen(prefix)) == 0)
			t = e->t;
	}
	return t;
}

static int
count_kind(const as_sim *s, as_event_kind k)
{
	int n = 0;

	for (int i = 0; i < as_sim_event_count(s); i++)
		n += as_sim_event_at(s, i)->kind == k;
	return n;
}

static as_alarm_info
rec(const as_sim *s, int i)
{
	as_alarm_info a;

	assert_int_equal(as_sim_alarm_at(s, i, &a), 0);
	return a;
}

static void
run_to(as_sim *s, as_event_kind k)
{
	char err[256];

	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, k, err, sizeof err),
	                 AS_STOPPED);
}

/* Raised, acknowledged, cleared: each time is its event's time; the trip
 * ends the start at the gas alarm. */
static void
test_states_and_times(void **state)
{
	as_sim *s = tu_gas_study(NULL, NULL);
	char err[256];
	as_sample smp;
	as_alarm_info a, b;

	(void)state;
	assert_int_equal(as_sim_alarm_count(s), 0);
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_to(s, AS_EV_ALARM);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel >= 0.20);
	assert_int_equal(as_sim_alarm_count(s), 1);
	a = rec(s, 0);
	assert_int_equal(a.id, 1);
	assert_int_equal(a.kind, AS_AK_GAS_WARNING);
	assert_int_equal(a.state, AS_AL_ACTIVE);
	assert_true(a.t_raised == event_time(s, AS_EV_ALARM, "gas warning"));
	assert_true(a.t_raised == smp.t);
	assert_true(isnan(a.t_acked) && isnan(a.t_cleared));
	assert_string_equal(a.text, as_sim_event_at(s,
	                    as_sim_event_count(s) - 1)->text);

	/* acknowledged while it stands */
	assert_int_equal(as_sim_alarm_ack(s, 1, err, sizeof err), 1);
	a = rec(s, 0);
	assert_int_equal(a.state, AS_AL_ACKED);
	assert_true(a.t_acked == event_time(s, AS_EV_ALARM_ACK, "alarm 1 "));
	assert_true(a.t_acked == smp.t);
	assert_int_equal(as_sim_alarm_ack(s, 1, err, sizeof err), -1);
	assert_non_null(strstr(err, "already acknowledged"));

	/* the gas alarm: the level reached, and the start aborted at once */
	run_to(s, AS_EV_ALARM);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel >= 0.40);
	b = rec(s, 1);
	assert_int_equal(b.id, 2);
	assert_int_equal(b.kind, AS_AK_GAS);
	assert_true(b.t_raised == smp.t);
	assert_true(b.t_raised == event_time(s, AS_EV_ALARM, "gas alarm"));
	assert_int_equal(as_sim_state(s), AS_SEQ_FAILED);
	assert_true(as_sim_metrics(s)->t_end_s == b.t_raised);
	assert_true(event_time(s, AS_EV_FAILURE, "gas alarm") == b.t_raised);

	/* to rest: the coasting shaft pumps the manifold below the gas
	 * alarm's deadband (40 % of 40 %LEL: under 24 %LEL), not below the
	 * warning's (under 12 %LEL): the manifold still holds gas, and the
	 * warning stands until a blow-through */
	/* the start has ended: AS_OK, on until the shaft is at rest */
	assert_int_equal(as_sim_run(s, AS_RUN_END, 0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel < 0.24 && smp.gas_lel >= 0.12);
	assert_int_equal(as_sim_alarms(s) & (AS_ALARM_GAS |
	                 AS_ALARM_GAS_WARNING), AS_ALARM_GAS_WARNING);
	a = rec(s, 0);
	b = rec(s, 1);
	assert_int_equal(a.state, AS_AL_ACKED);
	assert_true(isnan(a.t_cleared));
	assert_true(isnan(event_time(s, AS_EV_ALARM_CLEARED,
	                             "gas warning cleared")));
	assert_int_equal(b.state, AS_AL_CLEARED_UNACKED);
	assert_true(b.t_cleared == event_time(s, AS_EV_ALARM_CLEARED,
	                                      "gas alarm cleared"));
	assert_true(isnan(b.t_acked));
	assert_true(b.t_cleared > b.t_raised);
	as_sim_free(s);
}

/* The %LEL a "gas alarm: X %LEL ..." reason names. */
static double
reason_lel(const char *reason)
{
	const char *p = "gas alarm: ";

	assert_true(strncmp(reason, p, strlen(p)) == 0);
	return strtod(reason + strlen(p), NULL);
}

/* Every cylinder misfiring: the trip ends the start, with its reason;
 * with exhaust.gas_trip off it cranks on until the failed-ignition rule
 * ends it, later. */
static void
test_trip(void **state)
{
	/* o: no trip, and a failed-ignition rule that waits 2 s */
	const char *kv[] = { "exhaust.gas_trip", "off",
	                     "sequence.ignition_timeout", "2 s", NULL };
	as_sim *s = tu_gas_study(NULL, NULL), *o = tu_sim_kv(kv);
	char err[256];
	const as_metrics *m;

	(void)state;
	as_sim_set_misfire(s, 0x1ffu);
	as_sim_set_misfire(o, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_start(o, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	m = as_sim_metrics(s);
	assert_false(m->success);
	assert_non_null(strstr(m->reason, "gas shut off, start aborted"));
	assert_true(reason_lel(m->reason) >= 40.0);
	/* the manifold holds gas: the next start waits for a blow-through,
	 * and the interlock says it was the trip */
	assert_true(as_sim_repurge_pending(s));
	{
		as_interlock il[AS_IL_COUNT];

		as_sim_interlocks(s, il, AS_IL_COUNT);
		assert_true(il[AS_IL_REPURGE].active);
		assert_non_null(strstr(il[AS_IL_REPURGE].reason, "the gas trip"));
	}
	assert_true(m->t_end_s > m->t_fuel_on_s);

	assert_int_equal(as_sim_run(o, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	m = as_sim_metrics(o);
	assert_false(m->success);
	assert_null(strstr(m->reason, "gas alarm"));
	assert_non_null(strstr(m->reason, "no combustion within"));
	assert_true(as_sim_alarms(o) & AS_ALARM_GAS ||
	            count_kind(o, AS_EV_ALARM) >= 2);
	assert_true(m->t_end_s > as_sim_metrics(s)->t_end_s);
	as_sim_free(s);
	as_sim_free(o);
}

/* The protections act whenever gas is admitted: an engine running on its
 * own after a success that loses its ignition on six cylinders reaches
 * the gas alarm, and the trip shuts its gas off (it coasts to rest, no
 * longer RUNNING), latches the shutdown by the gas trip with its reason
 * logged, and leaves the start's outcome a success; with
 * exhaust.gas_trip off the same engine runs on. */
static void
test_trip_running(void **state)
{
	as_sim *s = tu_gas_study(NULL, NULL);
	as_sim *o = tu_gas_study("exhaust.gas_trip", "off");
	as_sim *both[2] = { s, o };
	char err[256];
	double t_alarm;
	as_sample smp;

	(void)state;
	for (int i = 0; i < 2; i++) {
		assert_int_equal(as_sim_start(both[i], err, sizeof err), 0);
		assert_int_equal(as_sim_run(both[i], AS_RUN_OUTCOME, 0, 0, err,
		                            sizeof err), AS_STOPPED);
		assert_true(as_sim_metrics(both[i])->success);
		as_sim_set_misfire(both[i], 0x3fu);   /* cylinders 1-6 */
		assert_int_equal(as_sim_run(both[i], AS_RUN_TIME, 20.0, 0, err,
		                            sizeof err), AS_OK);
	}
	t_alarm = event_time(s, AS_EV_ALARM, "gas alarm");
	assert_false(isnan(t_alarm));
	assert_true(event_time(s, AS_EV_SHUTDOWN, "gas trip") == t_alarm);
	assert_int_equal(as_sim_state(s), AS_SEQ_STOPPED);
	assert_string_equal(as_sim_shutdown_cause(s), "the gas trip");
	assert_true(as_sim_repurge_pending(s));
	assert_true(as_sim_metrics(s)->success);   /* the outcome stays */
	assert_int_equal(count_kind(s, AS_EV_STOP), 0);   /* no operator */
	as_sim_sample(s, &smp);
	assert_true(smp.speed * AS_RPM < 50.0);   /* coasting down */

	assert_false(isnan(event_time(o, AS_EV_ALARM, "gas alarm")));
	assert_int_equal(as_sim_state(o), AS_SEQ_RUNNING);
	assert_int_equal(count_kind(o, AS_EV_SHUTDOWN), 0);
	as_sim_free(s);
	as_sim_free(o);
}

/* Alarms have a deadband: an engine running on its own with six
 * cylinders misfiring (the gas trip off, so the gas stands) ripples its
 * manifold gas by about a quarter of its level with every engine cycle
 * (40-55 %LEL, dipping to 30 %LEL and 15 %LEL just after each level is
 * first crossed): with alarm.gas_deadband at its 40 % each alarm is raised
 * once and never cleared; with a deadband of 10 % (clearing at 36 and 18
 * %LEL) the same gas raises, clears and raises them again within a
 * second. */
static void
test_deadband(void **state)
{
	const char *narrow[] = { "sequence.ignition_timeout", "600 s",
	                         "exhaust.gas_trip", "off",
	                         "alarm.gas_deadband", "10 %", NULL };
	as_sim *s = tu_gas_study("exhaust.gas_trip", "off");
	as_sim *n = tu_sim_kv(narrow);
	as_sim *both[2] = { s, n };
	char err[256];

	(void)state;
	for (int i = 0; i < 2; i++) {
		assert_int_equal(as_sim_start(both[i], err, sizeof err), 0);
		assert_int_equal(as_sim_run(both[i], AS_RUN_OUTCOME, 0, 0, err,
		                            sizeof err), AS_STOPPED);
		as_sim_set_misfire(both[i], 0x3fu);
		assert_int_equal(as_sim_run(both[i], AS_RUN_TIME, 20.0, 0, err,
		                            sizeof err), AS_OK);
		assert_int_equal(as_sim_state(both[i]), AS_SEQ_RUNNING);
	}
	assert_int_equal(count_kind(s, AS_EV_ALARM), 2);   /* each once */
	assert_int_equal(count_kind(s, AS_EV_ALARM_CLEARED), 0);
	assert_int_equal(as_sim_alarms(s) & (AS_ALARM_GAS |
	                 AS_ALARM_GAS_WARNING), AS_ALARM_GAS |
	                 AS_ALARM_GAS_WARNING);
	assert_int_equal(as_sim_alarm_count(s), 2);
	/* the narrow deadband chatters: a clearing, and a raising again
	 * within a second of it */
	assert_true(count_kind(n, AS_EV_ALARM) > 2);
	assert_true(count_kind(n, AS_EV_ALARM_CLEARED) >= 1);
	assert_true(event_time(n, AS_EV_ALARM, "gas") -
	            event_time(n, AS_EV_ALARM_CLEARED, "gas") < 1.0);
	as_sim_free(s);
	as_sim_free(n);
}

/* ack all acknowledges each unacknowledged record once, with an event;
 * bad ids are refused with a reason, nothing changed. */
static void
test_ack_all(void **state)
{
	as_sim *s = tu_gas_study(NULL, NULL);
	char err[256];
	int n_ack;

	(void)state;
	assert_int_equal(as_sim_alarm_ack(s, -1, err, sizeof err), 0);
	assert_int_equal(as_sim_alarm_ack(s, 1, err, sizeof err), -1);
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_END, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	assert_true(as_sim_alarm_count(s) >= 2);
	assert_int_equal(as_sim_alarm_ack(s, 99, err, sizeof err), -1);
	assert_non_null(strstr(err, "no alarm 99"));
	assert_int_equal(count_kind(s, AS_EV_ALARM_ACK), 0);
	assert_int_equal(as_sim_alarm_ack(s, 2, err, sizeof err), 1);
	n_ack = as_sim_alarm_ack(s, -1, err, sizeof err);
	assert_int_equal(n_ack, as_sim_alarm_count(s) - 1);
	assert_int_equal(count_kind(s, AS_EV_ALARM_ACK), as_sim_alarm_count(s));
	for (int i = 0; i < as_sim_alarm_count(s); i++) {
		as_alarm_info a = rec(s, i);

		assert_false(isnan(a.t_acked));
		assert_true(a.state == AS_AL_ACKED || a.state == AS_AL_CLEARED);
		assert_int_equal(a.state == AS_AL_CLEARED, !isnan(a.t_cleared));
	}
	assert_int_equal(as_sim_alarm_ack(s, -1, err, sizeof err), 0);
	as_sim_free(s);
}

/* A warning that cleared and comes back is a second record. */
static void
test_reraised_is_new(void **state)
{
	as_sim *s = tu_gas_study("exhaust.gas_trip", "off");
	char err[256];
	int n;

	(void)state;
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_to(s, AS_EV_ALARM);
	as_sim_set_misfire(s, 0);   /* fires again: the gas flushes out */
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 10.0, 0, err, sizeof err),
	                 AS_OK);
	assert_int_equal(as_sim_alarms(s) & AS_ALARM_GAS_WARNING, 0);
	n = as_sim_alarm_count(s);
	as_sim_set_misfire(s, 0x1ffu);   /* running on its own: dead again */
	run_to(s, AS_EV_ALARM);
	assert_int_equal(as_sim_alarm_count(s), n + 1);
	assert_int_equal(rec(s, n).kind, AS_AK_GAS_WARNING);
	assert_int_equal(rec(s, n).state, AS_AL_ACTIVE);
	assert_int_equal(rec(s, n).id, rec(s, n - 1).id + 1);
	assert_int_equal(rec(s, 0).kind, AS_AK_GAS_WARNING);
	assert_int_equal(rec(s, 0).state, AS_AL_CLEARED_UNACKED);
	as_sim_free(s);
}

/* as_sim_dup carries the table bit for bit, and the two go on alike. */
static void
test_dup(void **state)
{
	as_sim *s = tu_gas_study(NULL, NULL), *d;
	char err[256];
	as_alarm_info a, b;

	(void)state;
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	run_to(s, AS_EV_ALARM);
	assert_int_equal(as_sim_alarm_ack(s, -1, err, sizeof err), 1);
	run_to(s, AS_EV_ALARM);
	d = as_sim_dup(s);
	assert_non_null(d);
	assert_int_equal(as_sim_alarm_count(d), as_sim_alarm_count(s));
	for (int i = 0; i < as_sim_alarm_count(s); i++) {
		a = rec(s, i);
		b = rec(d, i);
		assert_memory_equal(&a, &b, sizeof a);
	}
	/* an ack in the copy leaves the original alone */
	assert_int_equal(as_sim_alarm_ack(d, 2, err, sizeof err), 1);
	assert_int_equal(rec(s, 1).state, AS_AL_ACTIVE);
	assert_int_equal(as_sim_alarm_ack(s, 2, err, sizeof err), 1);
	assert_int_equal(as_sim_run(s, AS_RUN_END, 0, 0, err, sizeof err),
	                 AS_OK);
	assert_int_equal(as_sim_run(d, AS_RUN_END, 0, 0, err, sizeof err),
	                 AS_OK);
	assert_int_equal(as_sim_alarm_count(d), as_sim_alarm_count(s));
	for (int i = 0; i < as_sim_alarm_count(s); i++) {
		a = rec(s, i);
		b = rec(d, i);
		assert_memory_equal(&a, &b, sizeof a);
	}
	as_sim_free(s);
	as_sim_free(d);
}

static void
test_names(void **state)
{
	(void)state;
	assert_string_equal(as_event_name(AS_EV_ALARM_ACK), "alarm-ack");
	assert_int_equal(as_event_parse("alarm-ack"), AS_EV_ALARM_ACK);
	assert_string_equal(as_alarm_kind_name(AS_AK_GAS), "gas-alarm");
	assert_string_equal(as_alarm_state_name(AS_AL_CLEARED_UNACKED),
	                    "cleared, unacknowledged");
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_names),
		cmocka_unit_test(test_states_and_times),
		cmocka_unit_test(test_trip),
		cmocka_unit_test(test_trip_running),
		cmocka_unit_test(test_deadband),
		cmocka_unit_test(test_ack_all),
		cmocka_unit_test(test_reraised_is_new),
		cmocka_unit_test(test_dup),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
