/*
 * test_airmotor.c - the air-motor law of the starter catalogue, the free-
 * running starter after disengagement, the bottle's balance against the air
 * the starter drew, and the statements of the thesis the catalogue must
 * honour (air use with supply pressure, Eq. 6.20 for dual), each against
 * a hand calculation, a limiting case or a conservation law.
 */
#include "testutil.h"

#include <string.h>

#include "model/airmotor.h"
#include "model/air.h"
#include "model/catalogue.h"
#include "model/friction.h"
#include "sim/param_table.h"
#include "sim/scenario_impl.h"
#include "sim/engine_impl.h"
#include "../../tools/starter_model.h"

#define RPM_RAD (2.0 * M_PI / 60.0)

/* Round numbers, not the shipped ones: every expected value below is
 * worked out by hand from these. */
static as_airmotor
hand_motor(void)
{
	as_airmotor m;

	m.torque_ref = 4200.0;
	m.free_ref = 180.0 * RPM_RAD;
	m.free_exp = 0.1;
	m.p_ref = 14.2e5;
	m.displacement = 2e-3;
	m.leak_ref = 0.05;
	m.inlet_temp = 293.15;
	m.gov_start = 200.0 * RPM_RAD;
	m.gov_end = 230.0 * RPM_RAD;
	m.p_atm = 101325.0;
	m.gas_constant = 287.058;
	return m;
}

/* rho = (p + p_atm) / (R T): 1101325 / (287.058 x 293.15) at 10 bar.
 * The leak is an orifice, ~ sqrt(rho p): at 5 bar 0.05 x sqrt(9.1102 x
 * 5e5 / (20.0853 x 14.2e5)) = 0.0186532 kg/s.  At stall the motor draws
 * the leak alone. */
static void
test_density_leak_and_stall_flow(void **state)
{
	as_airmotor m = hand_motor();
	double t, f;

	(void)state;
	assert_near(airmotor_density(&m, 10e5), 13.087477, 1e-5);
	assert_near(airmotor_leak(&m, 14.2e5), 0.05, 1e-15);
	assert_near(airmotor_leak(&m, 5e5), 0.0186532, 1e-6);
	assert_near(airmotor_leak(&m, 0.0), 0.0, 0.0);
	for (double p = 1e5; p <= 32e5; p += 1e5) {
		airmotor_eval(&m, 0.0, p, &t, &f);
		assert_near(f, airmotor_leak(&m, p), 1e-15);
		assert_true(t > 0.0);
	}
	airmotor_eval(&m, 5.0, 0.0, &t, &f);
	assert_near(t, 0.0, 0.0);
	assert_near(f, 0.0, 0.0);
}

/* Without leakage the flow is inlet density x displacement x speed:
 * 2101325 / (287.058 x 293.15) x 2e-3 x 10 = 0.4994174 kg/s at 20 bar and
 * 10 rad/s; it doubles with speed and goes with absolute inlet pressure. */
static void
test_flow_is_density_times_speed(void **state)
{
	as_airmotor m = hand_motor();
	double t, f10, f20, f30;

	(void)state;
	m.leak_ref = 0.0;
	airmotor_eval(&m, 10.0, 20e5, &t, &f10);
	assert_near(f10, 0.4994174, 1e-6);
	airmotor_eval(&m, 5.0, 20e5, &t, &f20);
	assert_near(f20, 0.5 * f10, 1e-12);
	airmotor_eval(&m, 10.0, 30e5, &t, &f30);
	assert_near(f30 / f10, 3101325.0 / 2101325.0, 1e-12);
}

/* Stall torque in proportion to gauge pressure, 4200 x 25 / 14.2 =
 * 7394.366 N m; free speed 180 (25 / 14.2)^0.1 = 190.475 rpm; the torque
 * line falls linearly to zero there. */
static void
test_torque_line(void **state)
{
	as_airmotor m = hand_motor();
	double t, f, wf;

	(void)state;
	airmotor_eval(&m, 0.0, 14.2e5, &t, &f);
	assert_near(t, 4200.0, 1e-9);
	airmotor_eval(&m, 0.0, 25e5, &t, &f);
	assert_near(t, 7394.366, 1e-3);
	wf = airmotor_free_speed(&m, 25e5);
	assert_near(wf / RPM_RAD, 190.4749, 1e-3);
	airmotor_eval(&m, 0.5 * wf, 25e5, &t, &f);
	assert_near(t, 0.5 * 7394.366, 1e-3);
	airmotor_eval(&m, wf, 25e5, &t, &f);
	assert_near(t, 0.0, 1e-9);
	/* below the governor the motor runs free at exactly that speed */
	assert_near(airmotor_run_speed(&m, 25e5), wf, 1e-12);
}

/* The free speed rises with pressure; the governor caps it inside its band
 * and, starting above the disengagement speed, never changes the torque
 * while the pinion is in. */
static void
test_free_speed_and_governor(void **state)
{
	as_airmotor m = hand_motor(), nogov = hand_motor();
	double prev = 0.0;

	(void)state;
	nogov.gov_start = nogov.gov_end = 1e9;
	for (double p = 1e5; p <= 60e5; p += 1e5) {
		double run = airmotor_run_speed(&m, p);
		assert_true(run > prev);
		assert_true(run < m.gov_end);
		prev = run;
		for (double w = 0.0; w < 150.0 * RPM_RAD; w += 1.0) {
			double t1, f1, t2, f2;
			airmotor_eval(&m, w, p, &t1, &f1);
			airmotor_eval(&nogov, w, p, &t2, &f2);
			assert_near(t1, t2, 0.0);
			assert_near(f1, f2, 0.0);
		}
	}
	/* at 60 bar the free speed 180 (60/14.2)^0.1 = 208.6 rpm is above
	 * the governor's start: it runs at the speed where the throttled
	 * supply's free speed equals its own */
	{
		double run = airmotor_run_speed(&m, 60e5);
		double pe = 60e5 * airmotor_governor(&m, run);
		assert_true(run > m.gov_start);
		assert_near(airmotor_free_speed(&m, pe), run, 1e-9);
	}
	/* the shipped governor is above the disengagement speed */
	{
		as_airmotor s = starter_model_default();
		as_params p;
		params_defaults(&p);
		assert_true(s.gov_start > p.disengage_speed);
	}
}

/* Driven faster than its free-running speed the clutch overruns: no
 * torque, and the air the motor draws at its own speed. */
static void
test_overrunning_clutch(void **state)
{
	as_airmotor m = hand_motor();
	double run = airmotor_run_speed(&m, 20e5), t, f, t0, f0;

	(void)state;
	airmotor_eval(&m, run, 20e5, &t0, &f0);
	airmotor_eval(&m, 2.0 * run, 20e5, &t, &f);
	assert_near(t, 0.0, 0.0);
	assert_near(f, f0, 1e-15);
	assert_near(t0, 0.0, 1e-9);
}

/* No motor gives more shaft power than the isothermal expansion of the air
 * it draws, mdot R T ln(P_in / P_atm): the shipped constants obey it from
 * the catalogue's first pressure node (1 bar) up, on and between the
 * speed nodes.  (Below 1 bar the table fades linearly to nothing.) */
static void
test_shipped_law_within_energy_bound(void **state)
{
	as_airmotor m = starter_model_default();

	(void)state;
	for (double p = 1e5; p <= 32e5; p += 0.25e5) {
		double work = m.gas_constant * m.inlet_temp *
		              log((p + m.p_atm) / m.p_atm);
		for (double w = 0.0; w <= 250.0 * RPM_RAD; w += 0.5) {
			double t, f;
			airmotor_eval(&m, w, p, &t, &f);
			assert_true(t * w <= f * work);
		}
	}
}

/* The shipped CSV is what tools/gen-catalogue prints from the shipped
 * constants (to the CSV's printed precision): regenerated, not edited. */
static void
test_shipped_csv_is_the_law(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_airmotor m = starter_model_default();
	static as_catalogue c;

	(void)state;
	assert_non_null(sc);
	starter_model_fill(&m, &c);
	assert_int_equal(sc->cat.n_speed, c.n_speed);
	assert_int_equal(sc->cat.n_pressure, c.n_pressure);
	for (int k = 0; k < c.n_speed * c.n_pressure; k++) {
		assert_near(sc->cat.torque[k], c.torque[k], 0.051);
		assert_near(sc->cat.flow[k], c.flow[k], 5.1e-6);
	}
	/* the table's free-running speed and flow follow the law's to within
	 * a third of the 10 rpm speed step (the governor's band, where the
	 * torque is not linear in speed, is the worst) */
	for (double p = 2e5; p <= 32e5; p += 0.5e5) {
		double wl = airmotor_run_speed(&m, p), t, fl, ft, d;
		airmotor_eval(&m, wl, p, &t, &fl);
		assert_near(cat_free_speed(&sc->cat, p, NULL), wl, 3.3 * RPM_RAD);
		cat_eval_free(&sc->cat, p, &ft, &d);
		assert_rel(ft, fl, 0.03);
	}
	as_scenario_free(sc);
}

/* A hand table: speeds 0, 10, 20, 30 rad/s; at 1 bar the torque line
 * 900, 600, 300, 0 meets zero at 30; at 2 bar 1500, 900, 300, 0 has its
 * line (cell 10-20, slope 60 per rad/s) meet zero at 25, though the
 * zero node is at 30.  Flow 0.01 w at 1 bar, 0.02 w at 2 bar. */
static void
hand_table(as_catalogue *c)
{
	static const double t1[] = { 900, 600, 300, 0 }, t2[] = { 1500, 900, 300, 0 };

	memset(c, 0, sizeof *c);
	c->n_speed = 4;
	c->n_pressure = 2;
	for (int i = 0; i < 4; i++) {
		c->speed[i] = 10.0 * i;
		c->torque[i] = t1[i];
		c->torque[4 + i] = t2[i];
		c->flow[i] = 0.01 * c->speed[i];
		c->flow[4 + i] = 0.02 * c->speed[i];
	}
	c->pressure[0] = 1e5;
	c->pressure[1] = 2e5;
}

/* At 1.5 bar: free speed (30 + 25) / 2 = 27.5 rad/s, slope -5e-5 rad/s
 * per Pa; flow there 0.015 x 27.5 = 0.4125 kg/s, and its total slope in
 * pressure 0.01 x 27.5 / 1e5 + 0.015 x (-5e-5) = 2.0e-6 kg/(s Pa). */
static void
test_catalogue_free_speed(void **state)
{
	static as_catalogue c;
	double d, f, df, fp, fm, dd;

	(void)state;
	hand_table(&c);
	assert_near(cat_free_speed(&c, 1e5, NULL), 30.0, 1e-12);
	assert_near(cat_free_speed(&c, 2e5, NULL), 25.0, 1e-12);
	assert_near(cat_free_speed(&c, 1.5e5, &d), 27.5, 1e-12);
	assert_near(d, -5e-5, 1e-15);
	/* held beyond the grid, and below its first pressure */
	assert_near(cat_free_speed(&c, 5e5, NULL), 25.0, 1e-12);
	assert_near(cat_free_speed(&c, 0.5e5, NULL), 30.0, 1e-12);
	cat_eval_free(&c, 1.5e5, &f, &df);
	assert_near(f, 0.4125, 1e-12);
	assert_near(df, 2.0e-6, 1e-12);
	/* the slope against a central difference */
	cat_eval_free(&c, 1.5e5 + 10.0, &fp, &dd);
	cat_eval_free(&c, 1.5e5 - 10.0, &fm, &dd);
	assert_near((fp - fm) / 20.0, df, 1e-10);
	/* a row whose torque never reaches zero runs at the last node */
	c.torque[3] = 100.0;
	assert_near(cat_free_speed(&c, 1e5, NULL), 30.0, 1e-12);
	cat_eval_free(&c, 0.0, &f, &df);
	assert_near(f, 0.0, 0.0);
}

/* Disengaged, the starter draws the flow of its own free speed whatever
 * the engine's speed, gives no torque, and the pipe loop still closes:
 * P1^2 - P2^2 = the loss of Eq. 4.9 at that flow. */
static void
test_air_solve_disengaged(void **state)
{
	static as_catalogue c;
	as_params p;
	air_consts k;
	air_in in;
	air_out o;
	double f, df;

	(void)state;
	params_defaults(&p);
	hand_table(&c);
	air_consts_init(&k, &p);
	in.p_tank = 1.5e5 + p.p_atm_abs + 0.3e5;
	in.t_tank = 300.0;
	in.valve = 0.5;
	in.setpoint_g = INFINITY;
	in.omega = 5.0;
	in.engaged = 0;
	air_solve(&p, &c, &k, &in, &o);
	cat_eval_free(&c, o.p_starter_g, &f, &df);
	assert_near(o.torque, 0.0, 0.0);
	assert_near(o.mdot, f, 1e-12);
	assert_true(o.mdot > cat_flow(&c, in.omega, o.p_starter_g) * 2.0);
	assert_rel(in.p_tank * in.p_tank - o.p_pipe * o.p_pipe,
	           pipe_loss_sq(&p, in.t_tank, o.mdot), 1e-8);
	/* engaged, the same supply at the same engine speed draws the
	 * engine-speed flow */
	in.engaged = 1;
	air_solve(&p, &c, &k, &in, &o);
	assert_near(o.mdot, cat_flow(&c, in.omega, o.p_starter_g), 1e-12);
}

static as_sim *
run_to_end(as_scenario *sc)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	assert_non_null(s);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	return s;
}

/* The bottle discharges adiabatically: whatever the flow did, the gas
 * left in it has P ~ m^kappa.  With m_end = m_0 - (air the starter drew,
 * integrated apart from the bottle's mass), the end pressure follows:
 * mass and energy balance of the bottle against the starter, through the
 * free-running phase after disengagement (the run ends with the valve
 * shut). */
static void
test_bottle_balance(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_sim *s;
	const as_metrics *mt;
	double m0, m1, p0, p1;

	(void)state;
	assert_non_null(sc);
	s = run_to_end(sc);
	mt = as_sim_metrics(s);
	assert_true(mt->success);
	assert_true(mt->t_end_s > mt->t_disengage_s);
	m0 = tank_initial_mass(&sc->p);
	m1 = m0 - mt->air_used_kg;
	p0 = sc->p.tank_pressure + sc->p.p_atm_abs;
	p1 = p0 * pow(m1 / m0, sc->p.kappa);
	assert_rel(mt->bottle_end_bar * 1e5 + sc->p.p_atm_abs, p1, 1e-6);
	as_sim_free(s);
	as_scenario_free(sc);
}

static double
air_onoff_crank(double bar)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_sim *s;
	double air;

	assert_non_null(sc);
	sc->p.tank_volume = 1.5;
	sc->p.tank_pressure = bar * 1e5;
	sc->p.control_mode = AS_MODE_ONOFF;
	sc->p.fuel_logic = AS_FUEL_CRANK;
	s = run_to_end(sc);
	assert_true(as_sim_metrics(s)->success);
	air = as_sim_metrics(s)->air_used_kg;
	as_sim_free(s);
	as_scenario_free(sc);
	return air;
}

/* An air motor draws with its inlet pressure: over the same revolutions
 * (crank purge) a start from 30 bar takes well over the 20 bar one's air
 * (inlet density ratio about 1.5; the old governed catalogue gave 1.14). */
static void
test_air_rises_with_supply(void **state)
{
	double a30 = air_onoff_crank(30.0), a20 = air_onoff_crank(20.0);

	(void)state;
	assert_true(a30 >= 1.25 * a20);
}

static double
purge_max(int mode, double bar)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_sim *s;
	double v;

	assert_non_null(sc);
	sc->p.tank_pressure = bar * 1e5;
	sc->p.control_mode = mode;
	sc->p.setpoint = 14.2e5;
	s = run_to_end(sc);
	v = as_sim_metrics(s)->max_purge_rpm;
	as_sim_free(s);
	as_scenario_free(sc);
	return v;
}

/* Section 6.4: the purge speed is set by the starter against friction and
 * so follows the bottle; Section 6.7: the 14.2 bar valve purges slower
 * than the on/off valve. */
static void
test_purge_speed_follows_supply(void **state)
{
	double on30 = purge_max(AS_MODE_ONOFF, 30.0);
	double on20 = purge_max(AS_MODE_ONOFF, 20.0);
	double fix = purge_max(AS_MODE_FIXED, 24.9);
	double on = purge_max(AS_MODE_ONOFF, 24.9);

	(void)state;
	assert_true(on30 > on20 + 5.0);
	assert_true(fix < on - 3.0);
	assert_true(on30 < 150.0);   /* never at disengagement before fuel */
}

/* Eq. 6.20 on the model's own catalogue: dual's low set point is the
 * pressure whose torque at the reference, 8.38 rad/s + 5 rpm = 8.903599
 * rad/s, is 1.2 x friction, 1.2 (155 + 1245 exp(-8.903599^2) + 116 x
 * 8.903599) = 1425.381 N m. */
static void
test_dual_low_setpoint_is_eq_6_20(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_sim *s;
	double w_ref = 8.38 + 5.0 * RPM_RAD;

	(void)state;
	assert_non_null(sc);
	assert_near(sc->p.setpoint_low, 0.0, 0.0);   /* default: computed */
	sc->p.control_mode = AS_MODE_DUAL;
	s = as_sim_new(sc, err, sizeof err);
	assert_non_null(s);
	assert_near(cat_torque(&s->model->cat, w_ref, s->p.setpoint_low), 1425.381, 0.001);
	assert_true(s->p.setpoint_low > 1e5 && s->p.setpoint_low < 14.2e5);
	as_sim_free(s);
	/* a set value is kept */
	sc->p.setpoint_low = 4.5e5;
	s = as_sim_new(sc, err, sizeof err);
	assert_near(s->p.setpoint_low, 4.5e5, 0.0);
	as_sim_free(s);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_density_leak_and_stall_flow),
		cmocka_unit_test(test_flow_is_density_times_speed),
		cmocka_unit_test(test_torque_line),
		cmocka_unit_test(test_free_speed_and_governor),
		cmocka_unit_test(test_overrunning_clutch),
		cmocka_unit_test(test_shipped_law_within_energy_bound),
		cmocka_unit_test(test_shipped_csv_is_the_law),
		cmocka_unit_test(test_catalogue_free_speed),
		cmocka_unit_test(test_air_solve_disengaged),
		cmocka_unit_test(test_bottle_balance),
		cmocka_unit_test(test_air_rises_with_supply),
		cmocka_unit_test(test_purge_speed_follows_supply),
		cmocka_unit_test(test_dual_low_setpoint_is_eq_6_20),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
