/*
 * test_dispatch.c - the star: a logged event reaches the faults only
 * through the engine's dispatch, never from inside sim_log; faults on the
 * same event (an ON trigger and a condition's event atom) apply at that
 * event's instant in id order, whatever order they were added in; a copy
 * taken between commands holds no waiting events; an instant that logs
 * more events than the queue holds is an error that says how many, not a
 * silent loss; the alarm panel works as a value on its own, noting the
 * events it wants logged.
 */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"

static as_sim *
fresh(void)
{
	char err[512];
	as_scenario *sc = tu_nominal();
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (s == NULL)
		fail_msg("as_sim_new: %s", err);
	as_scenario_free(sc);
	return s;
}

static void
add(as_sim *s, int id, const char *words)
{
	char err[512];
	as_fault f;

	if (as_fault_parse(words, 9, 0.0, &f, err, sizeof err) != 0)
		fail_msg("parse '%s': %s", words, err);
	if (as_sim_fault_add_id(s, id, &f, err, sizeof err) != id)
		fail_msg("fault #%d '%s': %s", id, words, err);
}

static as_fault_state
state_of(const as_sim *s, int id, double *t_due)
{
	as_fault_info fi;

	assert_int_equal(as_sim_fault_find(s, id, &fi), 0);
	if (t_due != NULL)
		*t_due = fi.t_due;
	return fi.state;
}

/* sim_log only records: the fault waiting for the event is untouched
 * until the engine dispatches, then armed at the event's instant. */
static void
test_log_does_not_reach_the_table(void **st)
{
	as_sim *s = fresh();
	double due;

	(void)st;
	add(s, 1, "misfire 2 on ignition");
	assert_int_equal(state_of(s, 1, NULL), AS_FAULT_SCHEDULED);
	sim_log(s, AS_EV_IGNITION, "ignition logged by hand");
	assert_int_equal(s->pend.n, 1);
	assert_int_equal(state_of(s, 1, NULL), AS_FAULT_SCHEDULED);
	sim_dispatch(s);
	assert_int_equal(s->pend.n, 0);
	assert_int_equal(state_of(s, 1, &due), AS_FAULT_ARMED);
	assert_true(due == s->t);
	as_sim_free(s);
}

/* Three faults on fuel-on, added 3, 1, 2, two by ON trigger and one by a
 * condition's event atom: all three apply at the very instant fuel-on is
 * logged, their events right after it, in id order. */
static void
test_same_instant_in_id_order(void **st)
{
	char err[512];
	as_sim *s = fresh();
	int fuel = -1, seen = 0;
	double t_fuel;

	(void)st;
	add(s, 3, "starter-wear 0.9 on fuel-on");
	add(s, 1, "misfire 2 on fuel-on");
	add(s, 2, "leak 0.001 when event fuel-on");
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0.0, AS_EV_FUEL_ON, err,
	                            sizeof err), AS_STOPPED);
	/* the run stops at the step that logged it; the faults applied in
	 * that same step, before the run looked at its goal */
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == AS_EV_FUEL_ON)
			fuel = i;
	assert_true(fuel >= 0);
	t_fuel = as_sim_event_at(s, fuel)->t;
	for (int i = fuel + 1; i < as_sim_event_count(s); i++) {
		const as_event *e = as_sim_event_at(s, i);
		char want[16];

		if (e->kind != AS_EV_FAULT)
			continue;
		snprintf(want, sizeof want, "#%d ", seen + 1);
		assert_true(e->t == t_fuel);
		assert_memory_equal(e->text, want, strlen(want));
		seen++;
	}
	assert_int_equal(seen, 3);
	for (int id = 1; id <= 3; id++) {
		as_fault_info fi;

		assert_int_equal(as_sim_fault_find(s, id, &fi), 0);
		assert_int_equal(fi.state, AS_FAULT_ACTIVE);
		assert_true(fi.t_applied == t_fuel);
	}
	as_sim_free(s);
}

/* Every command drains: what a copy taken between two holds is the log,
 * and nothing waiting to be handed on. */
static void
test_copy_between_commands_holds_nothing_waiting(void **st)
{
	char err[512];
	as_sim *s = fresh(), *d;

	(void)st;
	add(s, 1, "misfire 2 on ignition");
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(s->pend.n, 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 0.5, 0, err, sizeof err),
	                 AS_OK);
	assert_true(as_sim_event_count(s) > 1);
	d = as_sim_dup(s);
	assert_non_null(d);
	assert_int_equal(d->pend.n, 0);
	assert_int_equal(d->pend.lost, 0);
	as_sim_free(d);
	as_sim_free(s);
}

/* More events at one instant than the queue holds: the log keeps them
 * all, the first SIM_PENDING_MAX are dispatched, and the drain says how
 * many were not, once. */
static void
test_cascade_bound_is_reported(void **st)
{
	char err[512];
	as_sim *s = fresh();
	int n0 = as_sim_event_count(s);

	(void)st;
	add(s, 1, "misfire 2 on ignition");
	for (int i = 0; i < SIM_PENDING_MAX + 3; i++)
		sim_log(s, AS_EV_IGNITION, "storm %d", i);
	assert_int_equal(as_sim_event_count(s), n0 + SIM_PENDING_MAX + 3);
	assert_int_equal(sim_drain(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "3 events"));
	assert_non_null(strstr(err, "at most 64"));
	assert_int_equal(state_of(s, 1, NULL), AS_FAULT_ARMED);
	/* said once: the next command is clean */
	assert_int_equal(sim_drain(s, err, sizeof err), 0);
	/* a run that meets an overflow stops with it */
	for (int i = 0; i < SIM_PENDING_MAX + 1; i++)
		sim_log(s, AS_EV_ALARM, "storm %d", i);
	assert_int_equal(as_sim_start(s, err, sizeof err), -1);
	assert_non_null(strstr(err, "event cascade"));
	as_sim_free(s);
}

/* The alarm panel on its own, with no simulation: a jump of the
 * manifold's gas past both levels raises the alarm, then the warning, and
 * asks for the trip; the panel notes the events and logs nothing.  A fall
 * clears both, alarm first. */
static void
test_alarm_panel_alone(void **st)
{
	as_scenario *sc = tu_nominal();
	sim_alarms al;
	sim_fx fx;

	(void)st;
	memset(&al, 0, sizeof al);
	fx_init(&fx);
	assert_int_equal(alarms_check_gas(&al, &sc->p, 2.5,
	                                  sc->p.gas_alarm + 0.01, &fx), 1);
	assert_int_equal(fx.n, 2);
	assert_int_equal(fx.note[0].kind, AS_EV_ALARM);
	assert_non_null(strstr(fx.note[0].text, "gas alarm"));
	assert_non_null(strstr(fx.note[1].text, "gas warning"));
	assert_int_equal(al.n, 2);
	assert_true(al.rec[0].t_raised == 2.5);
	assert_int_equal(al.bits, (1u << AS_AK_GAS) | (1u << AS_AK_GAS_WARNING));
	fx_init(&fx);
	assert_int_equal(alarms_check_gas(&al, &sc->p, 3.0, 0.0, &fx), 0);
	assert_int_equal(fx.n, 2);
	assert_int_equal(fx.note[0].kind, AS_EV_ALARM_CLEARED);
	assert_non_null(strstr(fx.note[0].text, "gas alarm cleared"));
	assert_int_equal(al.bits, 0u);
	/* six low-air alarms raised and cleared: eight records */
	alarms_init_air(&al, 10e5, NAN, 0.05);
	for (int i = 0; i < 6; i++) {
		fx_init(&fx);
		alarms_check_air(&al, 5.0 + i, 5e5, &fx);
		assert_int_equal(fx.n, 1);
		fx_init(&fx);
		alarms_check_air(&al, 5.5 + i, 12e5, &fx);
		assert_int_equal(fx.n, 1);
	}
	assert_int_equal(al.n, 8);
	/* acknowledging all: one note per record, as many a call as the
	 * notes hold, the rest in the next, none left after */
	fx_init(&fx);
	assert_int_equal(alarms_ack(&al, 20.0, -1, &fx, NULL, 0),
	                 SIM_FX_NOTES);
	assert_int_equal(fx.n, SIM_FX_NOTES);
	assert_int_equal(fx.note[0].kind, AS_EV_ALARM_ACK);
	assert_int_equal(fx.lost, 0);
	fx_init(&fx);
	assert_int_equal(alarms_ack(&al, 20.0, -1, &fx, NULL, 0),
	                 8 - SIM_FX_NOTES);
	fx_init(&fx);
	assert_int_equal(alarms_ack(&al, 20.0, -1, &fx, NULL, 0), 0);
	for (int i = 0; i < al.n; i++)
		assert_int_equal(al.rec[i].state, AS_AL_CLEARED);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_log_does_not_reach_the_table),
		cmocka_unit_test(test_same_instant_in_id_order),
		cmocka_unit_test(test_copy_between_commands_holds_nothing_waiting),
		cmocka_unit_test(test_cascade_bound_is_reported),
		cmocka_unit_test(test_alarm_panel_alone),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
