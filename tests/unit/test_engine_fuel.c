/*
 * test_engine_fuel.c - the engine's fuel (engine.fuel): a diesel start has
 * no purge and takes its fuel at the fuel-on speed, so it is shorter than
 * the gas engine's by the purge time; a dual-fuel engine starts so and
 * changes over to gas after engine.changeover_delay, once its manifold is
 * fit for gas; the gas's rules (the re-purge interlock, the gas detector's
 * alarms, the trip, the manifold's unburned gas) hold only where there is
 * gas.
 */
#include "testutil.h"

#include <string.h>

#include "airstart/sim.h"

static int
count_kind(const as_sim *s, as_event_kind k)
{
	int n = 0;

	for (int i = 0; i < as_sim_event_count(s); i++)
		n += as_sim_event_at(s, i)->kind == k;
	return n;
}

static double
event_time(const as_sim *s, as_event_kind k)
{
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == k)
			return as_sim_event_at(s, i)->t;
	return NAN;
}

/* A start run for amount (AS_RUN_TIME) or to its outcome, or to the
 * event ev (AS_RUN_EVENT). */
static void
start_to(as_sim *s, as_run_kind kind, double amount)
{
	char err[256];
	int ev = kind == AS_RUN_EVENT ? (int)amount : 0;

	if (as_sim_start(s, err, sizeof err) != 0)
		fail_msg("start: %s", err);
	as_sim_run(s, kind, kind == AS_RUN_EVENT ? 0.0 : amount, ev, err,
	           sizeof err);
}

/* On from where s stands: amount s, or to the event until. */
static void
run_on(as_sim *s, as_run_kind kind, double amount, int until)
{
	char err[256] = "";
	as_status st = as_sim_run(s, kind, amount, (as_event_kind)until, err,
	                          sizeof err);

	if (st != AS_OK && !(st == AS_STOPPED && kind == AS_RUN_EVENT))
		fail_msg("run: status %d: %s", (int)st, err);
	if (kind == AS_RUN_EVENT && isnan(event_time(s, (as_event_kind)until)))
		fail_msg("run until %s: it never came",
		         as_event_name((as_event_kind)until));
}

/* The sequence's own events of a start, in their order, as names. */
static void
sequence_events(const as_sim *s, char *buf, size_t len)
{
	size_t o = 0;

	buf[0] = '\0';
	for (int i = 0; i < as_sim_event_count(s) && o < len; i++) {
		as_event_kind k = as_sim_event_at(s, i)->kind;

		if (k == AS_EV_VALVE_OPEN || k == AS_EV_VALVE_CLOSED ||
		    k == AS_EV_BREAKAWAY || k == AS_EV_AT_REST)
			continue;
		o += (size_t)snprintf(buf + o, len - o, "%s%s", o ? " " : "",
		                      as_event_name(k));
	}
}

/* No purge, fuel-on at the fuel-on speed's instant, the diesel the rack
 * delay after it, then the gas engine's success rule; under either fuel
 * logic. */
static void
test_diesel_events_in_order(void **state)
{
	static const char *const logics[] = { "time", "crank" };

	(void)state;
	for (int l = 0; l < 2; l++) {
		const char *kv[] = { "engine.fuel", "diesel", "fuel.logic",
		                     logics[l], NULL };
		as_sim *s = tu_sim_kv(kv);
		const as_metrics *m;
		char order[256];

		start_to(s, AS_RUN_OUTCOME, 0);
		m = as_sim_metrics(s);
		sequence_events(s, order, sizeof order);
		assert_string_equal(order, "start fuel-on-speed fuel-on diesel-on "
		                    "ignition disengage success");
		assert_true(m->success);
		assert_int_equal(count_kind(s, AS_EV_PURGE_COMPLETE), 0);
		assert_int_equal(count_kind(s, AS_EV_GAS_ADMITTED), 0);
		assert_true(m->t_fuel_on_s == m->t_fuel_on_speed_s);
		assert_near(event_time(s, AS_EV_DIESEL_ON) - m->t_fuel_on_s, 1.6,
		            1e-9);
		assert_true(isnan(m->purge_volumes));
		assert_true(isnan(m->gas_peak_lel));
		as_sim_free(s);
	}
}

/* The hand figure: up to the fuel-on speed both engines are the same
 * shaft on the same air, so the gas engine's fuel-on comes exactly
 * fuel.purge_time later (Eq. 2.1), and its success about that much later
 * too: the run from fuel-on to success (the rack delay, the first
 * charge's crank phase, the run-up) differs only as the speed at fuel-on
 * does (126 rpm after a 3 s purge against 80 rpm), by under 2 % of the
 * purge time (measured: 2.945 s earlier for 3 s, 5.036 s for 5 s). */
static void
test_diesel_shorter_by_purge_time(void **state)
{
	static const char *const tp[] = { "3 s", "5 s" };
	static const double tps[] = { 3.0, 5.0 };

	(void)state;
	for (int i = 0; i < 2; i++) {
		const char *kg[] = { "fuel.purge_time", tp[i], NULL };
		const char *kd[] = { "fuel.purge_time", tp[i], "engine.fuel",
		                     "diesel", NULL };
		as_sim *g = tu_sim_kv(kg), *d = tu_sim_kv(kd);
		double dt_fo, dt_end;

		start_to(g, AS_RUN_OUTCOME, 0);
		start_to(d, AS_RUN_OUTCOME, 0);
		assert_true(as_sim_metrics(g)->success);
		assert_true(as_sim_metrics(d)->success);
		dt_fo = as_sim_metrics(g)->t_fuel_on_s -
		        as_sim_metrics(d)->t_fuel_on_s;
		dt_end = as_sim_metrics(g)->t_end_s - as_sim_metrics(d)->t_end_s;
		print_message("purge time %.1f s: fuel-on %.6f s, success %.6f s "
		              "earlier (gas %.4f s, diesel %.4f s)\n", tps[i],
		              dt_fo, dt_end, as_sim_metrics(g)->t_end_s,
		              as_sim_metrics(d)->t_end_s);
		assert_near(dt_fo, tps[i], 1e-9);
		assert_near(dt_end, tps[i], 0.03 * tps[i]);
		/* and the air of the purge is saved */
		assert_true(as_sim_metrics(d)->air_used_kg <
		            as_sim_metrics(g)->air_used_kg);
		as_sim_free(g);
		as_sim_free(d);
	}
}

/* The changeover comes engine.changeover_delay after the success, the
 * manifold being clean; it is the parameter, not a constant. */
static void
test_dual_fuel_changeover_after_delay(void **state)
{
	static const char *const delays[] = { "10 s", "25 s" };
	static const double ds[] = { 10.0, 25.0 };

	(void)state;
	for (int i = 0; i < 2; i++) {
		const char *kv[] = { "engine.fuel", "dual-fuel",
		                     "engine.changeover_delay", delays[i], NULL };
		as_sim *s = tu_sim_kv(kv);
		char order[256];

		start_to(s, AS_RUN_OUTCOME, 0);
		run_on(s, AS_RUN_TIME, 40.0, 0);
		sequence_events(s, order, sizeof order);
		assert_string_equal(order, "start fuel-on-speed fuel-on diesel-on "
		                    "ignition disengage success changeover");
		assert_near(event_time(s, AS_EV_CHANGEOVER),
		            as_sim_metrics(s)->t_end_s + ds[i], 1e-9);
		assert_int_equal(count_kind(s, AS_EV_PURGE_COMPLETE), 0);
		as_sim_free(s);
	}
}

/* Gas left in the manifold by an earlier run on gas holds the changeover
 * back until the running engine has carried it out below
 * purge.until_lel; the engine starts on diesel all the same (no
 * blow-through is asked of a start on diesel). */
static void
test_dual_fuel_changeover_waits_for_a_clean_manifold(void **state)
{
	const char *kv[] = { "engine.fuel", "dual-fuel",
	                     "engine.changeover_delay", "0.2 s",
	                     "exhaust.gas", "30 %", "purge.until_lel", "0.1 %",
	                     NULL };
	as_sim *s = tu_sim_kv(kv);
	double t_co;
	as_sample smp;

	(void)state;
	start_to(s, AS_RUN_OUTCOME, 0);
	run_on(s, AS_RUN_EVENT, 0, AS_EV_CHANGEOVER);
	t_co = event_time(s, AS_EV_CHANGEOVER);
	assert_true(as_sim_metrics(s)->success);
	assert_true(t_co > as_sim_metrics(s)->t_end_s + 0.2 + 0.1);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel < 0.001);
	as_sim_free(s);
}

/* A misfiring cylinder sends its charge to the manifold: diesel, which
 * the gas detector does not read, before the changeover; gas after. */
static void
test_dual_fuel_gas_rules_from_the_changeover(void **state)
{
	const char *kv[] = { "engine.fuel", "dual-fuel",
	                     "engine.changeover_delay", "5 s",
	                     "exhaust.gas_trip", "off", NULL };
	as_sim *s = tu_sim_kv(kv);
	as_sample smp;

	(void)state;
	as_sim_set_misfire(s, 1u);
	start_to(s, AS_RUN_OUTCOME, 0);
	run_on(s, AS_RUN_EVENT, 0, AS_EV_CHANGEOVER);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel == 0.0);
	assert_true(as_sim_metrics(s)->success);
	run_on(s, AS_RUN_TIME, 3.0, 0);
	as_sim_sample(s, &smp);
	assert_true(smp.gas_lel > 0.01);
	as_sim_free(s);
}

static const as_interlock *
find_il(const as_interlock *il, as_interlock_id id)
{
	for (int i = 0; i < AS_IL_COUNT; i++)
		if (il[i].id == id)
			return &il[i];
	return NULL;
}

/* A diesel's interlock list has no re-purge (it has no gas to blow
 * through); the gas and dual-fuel engines have one; the others are the
 * same for every fuel. */
static void
test_diesel_has_no_repurge_interlock(void **state)
{
	static const char *const fuels[] = { "gas", "diesel", "dual-fuel" };

	(void)state;
	for (int f = 0; f < 3; f++) {
		as_sim *s = tu_sim_with("engine.fuel", fuels[f]);
		as_interlock il[AS_IL_COUNT];

		as_sim_interlocks(s, il, AS_IL_COUNT);
		assert_int_equal(find_il(il, AS_IL_REPURGE)->applies, f != 1);
		assert_int_equal(find_il(il, AS_IL_REPURGE)->enabled, f != 1);
		assert_int_equal(find_il(il, AS_IL_LOW_AIR)->applies, 1);
		assert_int_equal(find_il(il, AS_IL_SHUTDOWN)->applies, 1);
		as_sim_free(s);
	}
}

/* Every cylinder misfiring: the gas engine's manifold fills, the gas
 * alarm rises and a failed ignition leaves a re-purge pending; a
 * diesel's raises no gas alarm and owes no blow-through. */
static void
test_diesel_misfire_raises_no_gas_alarm(void **state)
{
	static const char *const fuels[] = { "gas", "diesel" };

	(void)state;
	for (int f = 0; f < 2; f++) {
		as_sim *s = tu_sim_with("engine.fuel", fuels[f]);

		as_sim_set_misfire(s, (1u << 9) - 1u);
		start_to(s, AS_RUN_OUTCOME, 0);
		assert_false(as_sim_metrics(s)->success);
		assert_int_equal((as_sim_alarms(s) & (1u << AS_AK_GAS_WARNING)) !=
		                 0 || as_sim_alarm_count(s) > 0, f == 0);
		assert_int_equal(as_sim_repurge_pending(s) != 0, f == 0);
		if (f == 1) {
			assert_int_equal(as_sim_alarm_count(s), 0);
			assert_non_null(strstr(as_sim_metrics(s)->reason,
			                       "diesel"));
		}
		as_sim_free(s);
	}
}

/* What cannot be for a diesel is refused with its reason: an initial
 * manifold gas, and waiting for gas or a purge. */
static void
test_diesel_refuses_gas_words(void **state)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_sim *s;

	(void)state;
	assert_int_equal(as_scenario_set(sc, "exhaust.gas", "5 %", err,
	                                 sizeof err), 0);
	assert_int_not_equal(as_scenario_set(sc, "engine.fuel", "diesel", err,
	                                     sizeof err), 0);
	assert_non_null(strstr(err, "diesel engine has no gas"));
	as_scenario_free(sc);

	s = tu_sim_with("engine.fuel", "diesel");
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_not_equal(as_sim_event_possible(s, AS_EV_GAS_ADMITTED, err,
	                                           sizeof err), 0);
	assert_non_null(strstr(err, "diesel"));
	assert_int_not_equal(as_sim_event_possible(s, AS_EV_CHANGEOVER, err,
	                                           sizeof err), 0);
	assert_int_equal(as_sim_event_possible(s, AS_EV_DIESEL_ON, err,
	                                       sizeof err), 0);
	as_sim_free(s);
	s = tu_sim_with("engine.fuel", "gas");
	assert_int_not_equal(as_sim_event_possible(s, AS_EV_DIESEL_ON, err,
	                                           sizeof err), 0);
	as_sim_free(s);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_diesel_events_in_order),
		cmocka_unit_test(test_diesel_shorter_by_purge_time),
		cmocka_unit_test(test_dual_fuel_changeover_after_delay),
		cmocka_unit_test(test_dual_fuel_changeover_waits_for_a_clean_manifold),
		cmocka_unit_test(test_dual_fuel_gas_rules_from_the_changeover),
		cmocka_unit_test(test_diesel_has_no_repurge_interlock),
		cmocka_unit_test(test_diesel_misfire_raises_no_gas_alarm),
		cmocka_unit_test(test_diesel_refuses_gas_words),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
