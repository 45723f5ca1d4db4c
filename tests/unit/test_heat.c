/*
 * test_heat.c - the receivers' heat exchange with the room (tank.heat_tau)
 * in the running simulation, each against a closed form: at rest at
 * constant mass and volume T(t) = T_room + (T0 - T_room) exp(-t / tau)
 * and p = m R T / V, the receiver left cold by a start among them; a
 * start's own figures as the adiabatic model (Eq. 4.3) gives them, bit
 * for bit; the compressor charging against the energy balance with the
 * exchange; the receiver apart warming as the one in use does.
 */
#include "testutil.h"

#include <string.h>

#define R_AIR 287.058
#define KAPPA 1.4
#define T_ROOM 318.0
#define TAU 90.0
#define V_T 0.5
#define P_ATM 101325.0
#define Q (30.0 / 3600.0 * 1.2)   /* kg/s, the compressor's 30 m3/h */

static double
closed_t(double t0, double dt)
{
	return T_ROOM + (t0 - T_ROOM) * exp(-dt / TAU);
}

/* A simulation of the nominal scenario (plus kv) on a bottle at gauge
 * pressure pg (Pa) and temperature temp (K): colder than the room. */
static as_sim *
cold(const char *const *kv, double pg, double temp)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_bottle b;
	as_sim *s;

	for (; kv != NULL && kv[0] != NULL; kv += 2)
		if (as_scenario_set(sc, kv[0], kv[1], err, sizeof err) != 0)
			fail_msg("%s: %s", kv[0], err);
	as_bottle_full(sc, &b);
	b.pressure = pg;
	b.temperature = temp;
	b.r2_set = 1;
	b.r2_pressure = pg;
	b.r2_temperature = temp;
	s = as_sim_new_bottle(sc, &b, err, sizeof err);
	if (s == NULL)
		fail_msg("as_sim_new_bottle: %s", err);
	as_scenario_free(sc);
	return s;
}

static void
run_time(as_sim *s, double dt)
{
	char err[256];

	assert_int_equal(as_sim_run(s, AS_RUN_TIME, dt, 0, err, sizeof err),
	                 AS_OK);
}

/* At rest, compressor off, no leak: the mass stands, the temperature
 * relaxes to the room's by the closed form, and the pressure follows it
 * by the ideal gas law (p_abs / T constant). */
static void
test_rest_closed_form(void **state)
{
	as_sim *s = cold(NULL, 15e5, 277.0);
	as_sample a, b;
	double pa;

	(void)state;
	as_sim_sample(s, &a);
	pa = a.p_tank + P_ATM;
	for (int k = 1; k <= 4; k++) {
		run_time(s, 60.0);
		as_sim_sample(s, &b);
		assert_rel(b.t_tank, closed_t(277.0, 60.0 * k), 1e-7);
		assert_rel(b.p_tank + P_ATM, pa * b.t_tank / 277.0, 1e-7);
	}
	/* twenty minutes on: at the room's temperature to 1e-5 K */
	run_time(s, 1200.0);
	as_sim_sample(s, &b);
	assert_near(b.t_tank, T_ROOM, 1e-5);
	assert_rel(b.p_tank + P_ATM, pa * T_ROOM / 277.0, 1e-7);
	as_sim_free(s);
}

/* tank.heat_tau 0 is the adiabatic receiver: nothing moves at rest. */
static void
test_rest_adiabatic(void **state)
{
	const char *kv[] = { "tank.heat_tau", "0", NULL };
	as_sim *s = cold(kv, 15e5, 277.0);
	as_sample a, b;

	(void)state;
	as_sim_sample(s, &a);
	run_time(s, 600.0);
	as_sim_sample(s, &b);
	assert_true(b.t_tank == a.t_tank && b.p_tank == a.p_tank);
	as_sim_free(s);
}

/* A start draws on the receiver adiabatically (Eq. 4.3): its figures
 * with the exchange are the adiabatic model's bit for bit; once the
 * release valve has shut after the outcome the receiver, left cold,
 * warms back by the closed form, and its pressure recovers at constant
 * mass. */
static void
test_after_start(void **state)
{
	const char *kv0[] = { "tank.heat_tau", "0", NULL };
	as_sim *s = tu_sim_kv(NULL), *o = tu_sim_kv(kv0);
	char err[256];
	as_sample a, b;
	const as_metrics *m, *mo;

	(void)state;
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_start(o, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	assert_int_equal(as_sim_run(o, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	m = as_sim_metrics(s);
	mo = as_sim_metrics(o);
	assert_true(m->bottle_end_bar == mo->bottle_end_bar);
	assert_true(m->air_used_kg == mo->air_used_kg);
	assert_true(m->bottle_end_bar < 15.1);
	assert_int_equal(as_sim_stop(s, err, sizeof err), 0);
	as_sim_sample(s, &a);
	assert_true(a.valve == 0.0 && a.t_tank < 280.0);
	run_time(s, 300.0);
	as_sim_sample(s, &b);
	assert_rel(b.t_tank, closed_t(a.t_tank, b.t - a.t), 1e-7);
	assert_rel(b.p_tank + P_ATM, (a.p_tank + P_ATM) * b.t_tank / a.t_tank,
	           1e-7);
	assert_true(b.p_tank - a.p_tank > 2e5);   /* about 2.3 bar back */
	as_sim_free(s);
	as_sim_free(o);
}

/* The compressor charging at q kg/s of air at the room's temperature
 * with the exchange: d(mT)/dt = kappa T_room q + m (T_room - T) / tau, m =
 * m0 + q t, is linear in u = m T: u = A + B t + (u0 - A) exp(-t / tau)
 * with B = q T_room, A = m0 T_room + tau q (kappa - 1) T_room; the
 * pressure is u R / V. */
static void
test_charging(void **state)
{
	const char *kv[] = { "compressor.mode", "on", NULL };
	as_sim *s = cold(kv, 10e5, 300.0);
	as_sample a, b;
	double m0, u0, A, B, u;

	(void)state;
	as_sim_sample(s, &a);
	m0 = (a.p_tank + P_ATM) * V_T / (R_AIR * a.t_tank);
	u0 = m0 * a.t_tank;
	A = m0 * T_ROOM + TAU * Q * (KAPPA - 1.0) * T_ROOM;
	B = Q * T_ROOM;
	run_time(s, 200.0);
	as_sim_sample(s, &b);
	u = A + B * 200.0 + (u0 - A) * exp(-200.0 / TAU);
	assert_rel(b.p_tank + P_ATM, u * R_AIR / V_T, 1e-7);
	assert_rel(b.t_tank, u / (m0 + Q * 200.0), 1e-7);
	/* warmer than the room (the compression's heat), cooler than the
	 * adiabatic receiver would be */
	assert_true(b.t_tank > T_ROOM);
	as_sim_free(s);
}

/* Two receivers: the one apart warms by the same closed form. */
static void
test_apart(void **state)
{
	const char *kv[] = { "tank.count", "2", NULL };
	as_sim *s = cold(kv, 15e5, 280.0);
	as_receivers r;

	(void)state;
	run_time(s, 120.0);
	as_sim_receivers(s, &r);
	assert_int_equal(r.count, 2);
	assert_rel(r.temp[0], closed_t(280.0, 120.0), 1e-7);
	assert_rel(r.temp[1], closed_t(280.0, 120.0), 1e-7);
	assert_rel(r.p[1] + P_ATM, (15e5 + P_ATM) * r.temp[1] / 280.0, 1e-7);
	as_sim_free(s);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_rest_closed_form),
		cmocka_unit_test(test_rest_adiabatic),
		cmocka_unit_test(test_after_start),
		cmocka_unit_test(test_charging),
		cmocka_unit_test(test_apart),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
