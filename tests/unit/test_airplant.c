/*
 * test_airplant.c - the compressor against hand calculations: its mass
 * delivery rate x air.density x time, the adiabatic charging law, the
 * pressure switch's cut-out and cut-in instants, and the plant carried
 * from one simulation to the next.
 *
 * Charging at a constant mass rate q with air at T_in into a receiver
 * that gives nothing: d(m c_v T)/dt = c_p T_in q, so m T grows by
 * kappa T_in q t and p = m R T / V by kappa R T_in q t / V, exactly.
 * Draining at a constant rate L with no charging is isentropic: p/p0 =
 * (m/m0)^kappa.
 */
#include "testutil.h"

#include <string.h>

#define BAR 1e5
#define P_ATM 101325.0
#define R_AIR 287.058
#define KAPPA 1.4
#define V_T 0.5
#define T_ROOM 318.0
#define Q (30.0 / 3600.0 * 1.2)   /* 30 m3/h of free air at 1.2 kg/m3 */

static double
mass_of(const as_sample *smp)
{
	return (smp->p_tank + P_ATM) * V_T / (R_AIR * smp->t_tank);
}

static const as_event *
find_event(const as_sim *s, as_event_kind k, int nth)
{
	for (int i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == k && nth-- == 0)
			return as_sim_event_at(s, i);
	return NULL;
}

static as_sim *
plant(const char *mode, const char *bar)
{
	/* adiabatic (tank.heat_tau 0), the limit these closed forms hold in;
	 * the exchange with the room is test_air's and test_heat's */
	const char *kv[] = { "compressor.mode", mode, "tank.pressure", bar,
	                     "tank.heat_tau", "0", NULL };

	return tu_sim_kv(kv);
}

/* Below the cut-out the receiver gains rate x density x time, and its
 * pressure the closed form above. */
static void
test_mass_rate(void **state)
{
	char err[256];
	as_sample a, b;
	as_sim *s = plant("on", "10 bar");
	double m0, t0;

	(void)state;
	as_sim_sample(s, &a);
	assert_near(a.p_tank, 10 * BAR, 1e-6);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 120.0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_sample(s, &b);
	assert_near(b.t, 120.0, 1e-9);
	assert_rel(mass_of(&b) - mass_of(&a), Q * 120.0, 1e-9);
	assert_rel(b.p_tank - a.p_tank,
	           KAPPA * R_AIR * T_ROOM * Q * 120.0 / V_T, 1e-9);
	/* the temperature: m T grows by kappa T_in q t */
	m0 = mass_of(&a);
	t0 = a.t_tank;
	assert_rel(b.t_tank, (m0 * t0 + KAPPA * T_ROOM * Q * 120.0) /
	           (m0 + Q * 120.0), 1e-9);
	assert_non_null(find_event(s, AS_EV_COMPRESSOR_ON, 0));
	as_sim_free(s);
}

/* Off: nothing moves. */
static void
test_off(void **state)
{
	char err[256];
	as_sample a, b;
	as_sim *s = plant("off", "10 bar");

	(void)state;
	as_sim_sample(s, &a);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 60.0, 0, err, sizeof err),
	                 AS_OK);
	as_sim_sample(s, &b);
	assert_true(b.p_tank == a.p_tank);
	assert_null(find_event(s, AS_EV_COMPRESSOR_ON, 0));
	as_sim_free(s);
}

/* Auto from 20 bar: runs at once (below the 21 bar cut-in), cuts out at
 * 25 bar at the closed-form instant, then a leak of L kg/s brings it
 * back at 21 bar at the isentropic instant. */
static void
test_hysteresis(void **state)
{
	char err[256];
	as_sim *s = plant("auto", "20 bar");
	const as_event *off, *on;
	as_fault f;
	as_sample a;
	double t_out = 5.0 * BAR * V_T / (KAPPA * R_AIR * T_ROOM * Q);
	double L = 0.02, m0, m_in, t_in;

	(void)state;
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, t_out + 10.0, 0, err,
	                            sizeof err), AS_OK);
	off = find_event(s, AS_EV_COMPRESSOR_OFF, 0);
	assert_non_null(off);
	assert_near(off->t, t_out, 1e-6);
	as_sim_sample(s, &a);
	assert_near(a.p_tank, 25.0 * BAR, 1e-3);   /* stopped there */
	/* the leak from here: isentropic to the cut-in */
	m0 = mass_of(&a);
	m_in = m0 * pow((21.0 * BAR + P_ATM) / (a.p_tank + P_ATM), 1.0 / KAPPA);
	t_in = a.t + (m0 - m_in) / L;
	assert_int_equal(as_fault_parse("leak 0.02 kg/s", 9, a.t, &f, err,
	                                sizeof err), 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, t_in - a.t + 5.0, 0, err,
	                            sizeof err), AS_OK);
	on = find_event(s, AS_EV_COMPRESSOR_ON, 1);   /* the second */
	assert_non_null(on);
	assert_near(on->t, t_in, 1e-6);
	assert_non_null(strstr(on->text, "cut in at 21.00 bar"));
	as_sim_free(s);
}

/* Switched on above the cut-out it stays stopped; off stops it. */
static void
test_switch(void **state)
{
	char err[256];
	as_compressor_info ci;
	as_sim *s = plant("off", "25.5 bar");

	(void)state;
	assert_int_equal(as_sim_compressor(s, 1, err, sizeof err), 0);
	as_sim_compressor_info(s, &ci);
	assert_int_equal(ci.mode, 1);
	assert_int_equal(ci.running, 0);
	as_sim_free(s);
	s = plant("off", "15 bar");
	assert_int_equal(as_sim_compressor(s, 2, err, sizeof err), 0);
	as_sim_compressor_info(s, &ci);
	assert_int_equal(ci.running, 1);
	assert_int_equal(as_sim_compressor(s, 0, err, sizeof err), 0);
	as_sim_compressor_info(s, &ci);
	assert_int_equal(ci.running, 0);
	assert_non_null(find_event(s, AS_EV_COMPRESSOR_OFF, 0));
	assert_int_equal(as_sim_compressor(s, 3, err, sizeof err), -1);
	assert_non_null(strstr(err, "allowed off, on, auto"));
	as_sim_free(s);
}

/* The plant rides with the bottle: a simulation made from it is charged
 * as the first left it, the compressor still running. */
static void
test_carried(void **state)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_compressor_info ci;
	as_bottle b;
	as_sample a, c;
	as_sim *s, *n;

	(void)state;
	assert_int_equal(as_scenario_set(sc, "tank.pressure", "10 bar", err,
	                                 sizeof err), 0);
	s = as_sim_new(sc, err, sizeof err);
	assert_non_null(s);
	assert_int_equal(as_sim_compressor(s, 1, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_TIME, 60.0, 0, err, sizeof err);
	as_sim_bottle(s, 1, &b);
	assert_int_equal(b.own, 1);
	assert_int_equal(b.compressor_running, 1);
	as_sim_sample(s, &a);
	n = as_sim_new_bottle(sc, &b, err, sizeof err);   /* mode off there */
	assert_non_null(n);
	as_sim_sample(n, &c);
	assert_near(c.p_tank, a.p_tank, 1e-6);
	as_sim_compressor_info(n, &ci);
	assert_int_equal(ci.running, 0);   /* the scenario's mode is off */
	as_sim_free(n);
	assert_int_equal(as_scenario_set(sc, "compressor.mode", "on", err,
	                                 sizeof err), 0);
	n = as_sim_new_bottle(sc, &b, err, sizeof err);
	as_sim_compressor_info(n, &ci);
	assert_int_equal(ci.running, 1);
	assert_null(find_event(n, AS_EV_COMPRESSOR_ON, 0));   /* ran on */
	as_sim_free(n);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A switch without a differential is refused with both names. */
static void
test_differential(void **state)
{
	char err[512];
	as_scenario *sc = tu_nominal();

	(void)state;
	assert_int_not_equal(as_scenario_set(sc, "compressor.cut_in", "25 bar",
	                                     err, sizeof err), 0);
	assert_non_null(strstr(err, "compressor.cut_out"));
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_mass_rate),
		cmocka_unit_test(test_off),
		cmocka_unit_test(test_hysteresis),
		cmocka_unit_test(test_switch),
		cmocka_unit_test(test_carried),
		cmocka_unit_test(test_differential),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
