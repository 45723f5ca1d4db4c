/*
 * test_air.c - friction curve, pipe friction factors, the bottle, the
 * catalogue interpolation and the pipe/starter loop, each against an
 * independent number; the receiver's heat exchange with the room against
 * its closed form.
 */
#include "testutil.h"

#include <string.h>

#include "model/params.h"
#include "model/friction.h"
#include "model/air.h"
#include "model/catalogue.h"
#include "sim/param_table.h"

static as_params P;

static int
setup(void **state)
{
	(void)state;
	params_defaults(&P);
	return 0;
}

/* Table B.1 by hand: ts 1400, tc 155, fv 116, ws 1 rad/s, delta 2. */
static void
test_friction_curve(void **state)
{
	(void)state;
	assert_near(friction_torque(&P, 0.0), 1400.0, 1e-9);
	assert_near(friction_breakaway(&P), 1400.0, 1e-9);
	assert_near(friction_torque(&P, 1.0), 155 + 1245 * exp(-1.0) + 116, 1e-9);
	assert_near(friction_torque(&P, -1.0), friction_torque(&P, 1.0), 0.0);
	/* at high speed the Stribeck term has died: Coulomb plus viscous */
	assert_near(friction_torque(&P, 15.7), 155 + 116 * 15.7, 1e-9);
	/* the scale of each term acts on that term only */
	P.f_viscous_scale = 2.0;
	assert_near(friction_torque(&P, 10.0), 155 + 2 * 1160, 1e-9);
	P.f_static_scale = 1.5;
	assert_near(friction_breakaway(&P), 2100.0, 1e-9);
	P.f_scale = 0.5;
	assert_near(friction_breakaway(&P), 1050.0, 1e-9);
	/* sliding friction opposes the direction and is continuous at zero */
	params_defaults(&P);
	assert_near(friction_sliding(&P, 2.0, 1), friction_torque(&P, 2.0), 1e-9);
	assert_near(friction_sliding(&P, -2.0, -1), -friction_torque(&P, 2.0), 1e-9);
	assert_near(friction_sliding(&P, 1e-9, 1), friction_sliding(&P, -1e-9, 1),
	            1e-6);
}

/* friction.stribeck_scale 0: the limit ws -> 0 of Eq. 3.42, by hand:
 * tau_s at rest, tau_c + f_v |w| at any speed however small, never nan. */
static void
test_friction_stribeck_limit(void **state)
{
	(void)state;
	P.f_stribeck_scale = 0.0;
	assert_near(friction_breakaway(&P), 1400.0, 0.0);
	assert_near(friction_torque(&P, 1e-9), 155 + 116e-9, 1e-9);
	assert_near(friction_torque(&P, -3.0), 155 + 348, 1e-9);
	assert_near(friction_sliding(&P, -3.0, -1), -(155 + 348), 1e-9);
	/* and the limit is approached: a tiny Stribeck speed gives the same */
	P.f_stribeck_scale = 1e-12;
	assert_near(friction_torque(&P, 1e-6), 155 + 116e-6, 1e-9);
}

/* Haaland (published form) stays within 2 % of Colebrook over the range
 * of Reynolds numbers this pipe sees; the misprinted form does not. */
static void
test_haaland_against_colebrook(void **state)
{
	double eps = P.pipe_roughness / P.pipe_diameter;
	double worst = 0.0, misprint_worst = 0.0;

	(void)state;
	for (double re = 4e3; re <= 1e8; re *= 1.2) {
		double c = pipe_colebrook(re, eps);
		double h = pipe_haaland(re, eps);
		double bad = -1.8 * log10(pow(eps / 3.7, 1.11) + 2.51 / re);
		double dev = fabs(h - c) / c;
		double dev_bad = fabs(1.0 / (bad * bad) - c) / c;

		/* Colebrook itself holds at its root */
		assert_near(1 / sqrt(c), -2 * log10(eps / 3.7 + 2.51 / (re * sqrt(c))),
		            1e-12);
		worst = fmax(worst, dev);
		misprint_worst = fmax(misprint_worst, dev_bad);
	}
	assert_true(worst < 0.02);
	assert_true(misprint_worst > 0.02);
	/* laminar: Poiseuille */
	assert_near(pipe_friction_factor(1000.0, eps), 0.064, 1e-15);
}

/* Eq. 4.9 by hand for 0.6 kg/s at 318 K. */
static void
test_pipe_loss(void **state)
{
	double mdot = 0.6, d = 0.036;
	double re = 4 * mdot / (M_PI * d * 1.983e-5);
	double f = pipe_haaland(re, 45e-6 / d);
	double by_hand = 16 * 287.058 * 318 * mdot * mdot * f * 35 /
	                 (M_PI * M_PI * pow(d, 5));

	(void)state;
	assert_rel(pipe_reynolds(&P, mdot), re, 1e-12);
	assert_true(re > 1e5);   /* turbulent, as Section 4.2.1 says */
	assert_rel(pipe_loss_sq(&P, 318, mdot), by_hand, 1e-12);
}

static void
fill_linear_catalogue(as_catalogue *c)
{
	memset(c, 0, sizeof *c);
	c->n_speed = 3;
	c->n_pressure = 2;
	c->speed[0] = 0;
	c->speed[1] = 5;
	c->speed[2] = 10;
	c->pressure[0] = 5e5;
	c->pressure[1] = 10e5;
	for (int ip = 0; ip < 2; ip++) {
		for (int is = 0; is < 3; is++) {
			double p = c->pressure[ip] / 1e5, w = c->speed[is];
			c->torque[ip * 3 + is] = 100 * p * (1 - w / 20);
			c->flow[ip * 3 + is] = 0.01 * p * (1 + w);
		}
	}
}

static void
test_catalogue_interpolation(void **state)
{
	as_catalogue c;
	char err[200];

	(void)state;
	fill_linear_catalogue(&c);
	assert_int_equal(cat_validate(&c, err, sizeof err), 0);
	/* exact at nodes */
	assert_near(cat_torque(&c, 5, 10e5), 1000 * 0.75, 1e-12);
	assert_near(cat_flow(&c, 10, 5e5), 0.05 * 11, 1e-12);
	/* bilinear: the torque table is bilinear in (w, p), so exact inside */
	assert_near(cat_torque(&c, 7.5, 7.5e5), 750 * (1 - 7.5 / 20), 1e-9);
	/* below the first pressure node: linear to zero at zero gauge */
	assert_near(cat_torque(&c, 0, 2.5e5), 0.5 * 500, 1e-12);
	assert_near(cat_torque(&c, 0, 0), 0.0, 0.0);
	/* held at the edges */
	assert_near(cat_torque(&c, 50, 10e5), cat_torque(&c, 10, 10e5), 0.0);
	/* a non-ascending axis is refused */
	c.speed[2] = 4;
	assert_int_equal(cat_validate(&c, err, sizeof err), -1);
}

/* The adiabatic bottle: P / rho^kappa stays constant as it empties. */
static void
test_bottle_isentropic(void **state)
{
	double m = tank_initial_mass(&P), t = P.tank_temperature;
	double p0 = tank_pressure(&P, m, t), inv0 = p0 / pow(m, P.kappa);
	const double mdot = 0.8, dt = 1e-4;

	(void)state;
	assert_rel(p0, P.tank_pressure + P.p_atm_abs, 1e-14);
	for (int i = 0; i < 50000; i++) {
		/* RK2 on (m, T); the invariant is checked, not integrated */
		double tm = tank_dtemp(&P, m, t, mdot);
		double mh = m - 0.5 * dt * mdot, th = t + 0.5 * dt * tm;
		t += dt * tank_dtemp(&P, mh, th, mdot);
		m -= dt * mdot;
	}
	assert_rel(tank_pressure(&P, m, t) / pow(m, P.kappa), inv0, 1e-7);
}

/* The room's heat: dT/dt = (T_room - T) / tau, by hand at tau 90 s; zero
 * at the room's temperature and with tank.heat_tau 0 (adiabatic); and
 * integrated at constant mass it follows the closed form
 * T_room + (T0 - T_room) exp(-t / tau). */
static void
test_bottle_heat(void **state)
{
	double t = 277.0, t_room = 318.0, tau = 90.0, dt = 1e-3;

	(void)state;
	P.tank_heat_tau = tau;
	assert_rel(tank_dtemp_heat(&P, 277.0, 318.0), 41.0 / 90.0, 1e-15);
	assert_true(tank_dtemp_heat(&P, 318.0, 318.0) == 0.0);
	for (int i = 0; i < 300000; i++) {   /* RK2 over 300 s */
		double k1 = tank_dtemp_heat(&P, t, t_room);
		t += dt * tank_dtemp_heat(&P, t + 0.5 * dt * k1, t_room);
	}
	assert_rel(t, t_room + (277.0 - t_room) * exp(-300.0 / tau), 1e-9);
	P.tank_heat_tau = 0.0;
	assert_true(tank_dtemp_heat(&P, 277.0, 318.0) == 0.0);
}

/* The algebraic loop's solution satisfies Eq. 4.9 with the starter's
 * demand at the pressure found, and a closed valve passes nothing. */
static void
test_air_loop(void **state)
{
	as_catalogue c;
	air_in in = { 20e5 + 101325, 318, 1.0, INFINITY, 5.0, 1 };
	air_out out;
	air_consts k;

	(void)state;
	fill_linear_catalogue(&c);
	P.pipe_length = 500.0;  /* a long pipe, for a loss worth finding */
	air_consts_init(&k, &P);
	air_solve(&P, &c, &k, &in, &out);
	assert_true(out.p_pipe < in.p_tank && out.p_pipe > P.p_atm_abs);
	assert_rel(out.p_pipe * out.p_pipe,
	           in.p_tank * in.p_tank - pipe_loss_sq(&P, 318, out.mdot), 1e-9);
	assert_rel(out.mdot, cat_flow(&c, 5.0, out.p_starter_g), 1e-12);
	assert_near(out.p_starter_g, out.p_pipe - P.p_atm_abs, 1e-6);
	/* a pressure-control valve holds the set point */
	in.setpoint_g = 6e5;
	air_solve(&P, &c, &k, &in, &out);
	assert_near(out.p_starter_g, 6e5, 1e-9);
	/* closed: no flow, the starter at atmosphere */
	in.valve = 0.0;
	air_solve(&P, &c, &k, &in, &out);
	assert_near(out.mdot, 0.0, 0.0);
	assert_near(out.p_starter_g, 0.0, 0.0);
	assert_near(out.torque, 0.0, 0.0);
}

/* Across bottles, speeds and valve openings the loop's answer is one
 * state: the flow and torque the catalogue gives at the starter pressure
 * found to 1e-10, and Eq. 4.9 at the flow to 1e-9 of P1^2 (the loop's
 * tolerance is 1e-10 of P1 in P2; the loop carries its last
 * Newton step along the catalogue's slopes instead of evaluating it: this
 * checks the carried state against the tables). */
static void
test_air_loop_state_consistent(void **state)
{
	as_catalogue c;
	air_consts k;

	(void)state;
	fill_linear_catalogue(&c);
	P.pipe_length = 120.0;
	air_consts_init(&k, &P);
	for (double bar = 5.0; bar <= 30.0; bar += 2.5)
		for (double w = 0.5; w < 30.0; w += 3.7)
			for (double v = 0.1; v <= 1.0; v += 0.3) {
				air_in in = { bar * 1e5 + P.p_atm_abs, 300.0, v,
				              INFINITY, w, 1 };
				air_out o;

				air_solve(&P, &c, &k, &in, &o);
				assert_rel(o.mdot, cat_flow(&c, w, o.p_starter_g),
				           1e-10);
				assert_rel(o.torque, cat_torque(&c, w, o.p_starter_g),
				           1e-10);
				assert_rel(o.p_pipe * o.p_pipe +
				           pipe_loss_sq(&P, 300.0, o.mdot),
				           in.p_tank * in.p_tank, 1e-9);
			}
}

/* A catalogue with curvature in both axes and a torque line that falls
 * to zero inside the grid, so the free-running starter's speed moves
 * through speed cells with pressure. */
static void
fill_curved_catalogue(as_catalogue *c)
{
	memset(c, 0, sizeof *c);
	c->n_speed = 7;
	c->n_pressure = 6;
	for (int is = 0; is < c->n_speed; is++)
		c->speed[is] = 4.0 * is;
	for (int ip = 0; ip < c->n_pressure; ip++)
		c->pressure[ip] = (2.0 + 5.0 * ip + 0.3 * ip * ip) * 1e5;
	for (int ip = 0; ip < c->n_pressure; ip++) {
		for (int is = 0; is < c->n_speed; is++) {
			double p = c->pressure[ip] / 1e5, w = c->speed[is];
			double t = 60.0 * p * (1.0 - w / (12.0 + 0.5 * p));
			c->torque[ip * 7 + is] = t > 0.0 ? t : 0.0;
			c->flow[ip * 7 + is] = 0.004 * p * (1.0 + 0.3 * w) +
			                       1e-5 * p * p;
		}
	}
	cat_prepare(c);
}

/* The loop's residual written out from Eqs. 4.9-4.13 and the catalogue's
 * own evaluation: P2^2 - P1^2 + 16 R T mdot^2 f L / (pi^2 D^5), f laminar
 * 64/Re or Haaland's with log10, mdot at the starter pressure the valves
 * give. */
static double
direct_residual(const as_catalogue *c, const air_in *in, double p2)
{
	double p3 = in->valve * (p2 - P.p_atm_abs), m, t, dm, re, f, d;

	if (p3 > in->setpoint_g)
		p3 = in->setpoint_g;
	if (p3 < 0.0)
		p3 = 0.0;
	if (in->engaged)
		cat_eval(c, in->omega, p3, &t, &m);
	else
		cat_eval_free(c, p3, &m, &dm);
	d = P.pipe_diameter;
	re = 4.0 * m / (M_PI * d * P.viscosity);
	if (m <= 0.0)
		f = 0.0;
	else if (re < 2300.0)
		f = 64.0 / re;
	else {
		double x = -1.8 * log10(pow(P.pipe_roughness / d / 3.7, 1.11) +
		                        6.9 / re);
		f = 1.0 / (x * x);
	}
	return p2 * p2 - in->p_tank * in->p_tank +
	       16.0 * P.gas_constant * in->t_tank * m * m * f * P.pipe_length /
	       (M_PI * M_PI * d * d * d * d * d);
}

/* Bisection on the direct residual to 1e-14 of P1 (or onto its jump
 * from laminar to turbulent flow, where it has no root). */
static double
bisected_root(const as_catalogue *c, const air_in *in)
{
	double a = P.p_atm_abs, b = in->p_tank;

	if (direct_residual(c, in, b) <= 0.0)
		return b;
	while (b - a > 1e-14 * in->p_tank) {
		double m = 0.5 * (a + b);
		if (!(m > a && m < b))
			break;
		if (direct_residual(c, in, m) < 0.0)
			a = m;
		else
			b = m;
	}
	return 0.5 * (a + b);
}

static double
uniform(unsigned long *seed, double lo, double hi)
{
	*seed = *seed * 6364136223846793005UL + 1442695040888963407UL;
	return lo + (hi - lo) * (double)(*seed >> 11) / 9007199254740992.0;
}

/* Many random inputs across bottle pressures, speeds, valve openings
 * (down to laminar flow), set points, engaged and free-running, two
 * catalogues and two pipes: P2 within the loop's tolerance (1e-10 of P1)
 * of the bisected root, and the state the catalogue's at that P2. */
static void
test_air_loop_against_bisection(void **state)
{
	as_catalogue cats[2];
	unsigned long seed = 12345;
	int laminar = 0, held = 0, faded = 0, free_runs = 0;
	long evals = 0, evals_near = 0;
	air_hint last = { 0.0, 0.0, 0.0 };

	(void)state;
	fill_linear_catalogue(&cats[0]);
	cat_prepare(&cats[0]);
	fill_curved_catalogue(&cats[1]);
	for (int n = 0; n < 6000; n++) {
		const as_catalogue *c = &cats[n % 2];
		air_consts k;
		air_in in;
		air_out o;
		double root, t, m, dm;

		P.pipe_length = n % 3 == 0 ? 400.0 : 40.0;
		air_consts_init(&k, &P);
		in.p_tank = P.p_atm_abs + uniform(&seed, 0.05, 32.0) * 1e5;
		in.t_tank = uniform(&seed, 240.0, 330.0);
		in.valve = pow(10.0, uniform(&seed, -4.5, 0.0));
		if (n % 7 == 0)
			in.valve = 1.0;
		in.setpoint_g = n % 4 == 0 ? uniform(&seed, 1e5, 25e5) : INFINITY;
		in.omega = uniform(&seed, -1.0, 30.0);
		in.engaged = n % 5 != 0;
		evals += air_solve(&P, c, &k, &in, &o);
		root = bisected_root(c, &in);
		assert_near(o.p_pipe, root, 1e-10 * in.p_tank);
		/* from any hint the same root: P2 inside the bracket, at
		 * either end, outside it, not a number; the logarithm's
		 * anchor where the last solve left it or none */
		for (int g = 0; g < 4; g++) {
			const double guess[4] = {
				uniform(&seed, P.p_atm_abs, in.p_tank),
				root * (1.0 + uniform(&seed, -1e-5, 1e-5)),
				g % 2 ? in.p_tank : -1.0, NAN };
			air_hint h = last;
			air_out og;
			int e;

			h.p2 = guess[(n + g) % 4];
			if (g == 3)
				h.q0 = h.ln_q0 = 0.0;
			e = air_solve_from(&P, c, &k, &in, &h, &og);
			assert_near(og.p_pipe, root, 1e-10 * in.p_tank);
			assert_near(og.mdot, o.mdot, 1e-8 * (1.0 + o.mdot));
			assert_true(h.p2 == og.p_pipe || h.p2 == in.p_tank);
			assert_true(h.q0 == 0.0 || h.ln_q0 == log(h.q0));
			if ((n + g) % 4 == 1)
				evals_near += e;
			if (g == 0)
				last = h;
		}
		assert_true(o.p_starter_g >= 0.0);
		if (in.engaged) {
			cat_eval(c, in.omega, o.p_starter_g, &t, &m);
			assert_near(o.torque, t, 1e-12 * (1.0 + fabs(t)));
		} else {
			cat_eval_free(c, o.p_starter_g, &m, &dm);
			assert_near(o.torque, 0.0, 0.0);
			free_runs++;
		}
		assert_near(o.mdot, m, 1e-12 * (1.0 + m));
		laminar += m > 0.0 &&
		           4.0 * m / (M_PI * P.pipe_diameter * P.viscosity) < 2300.0;
		held += o.p_starter_g == in.setpoint_g;
		faded += o.p_starter_g > 0.0 && o.p_starter_g < c->pressure[0];
	}
	/* the draw reached every regime */
	assert_true(laminar > 50 && held > 50 && faded > 50 && free_runs > 500);
	/* a guess within 1e-5 of the root (the last stage's lies about as
	 * close) takes one evaluation, to within a per cent of the solves;
	 * from P1 these take 1.44 a solve */
	assert_true(evals_near <= 6000 + 6000 / 100 &&
	            evals >= evals_near + 6000 / 5);
}

/* Edge cases one by one, each against its own number. */
static void
test_air_loop_edges(void **state)
{
	as_catalogue c;
	air_consts k;
	air_in in = { 20e5 + 101325, 300.0, 1.0, INFINITY, 5.0, 1 };
	air_out o, o2;
	double t, m, dm;

	(void)state;
	fill_curved_catalogue(&c);
	P.pipe_length = 200.0;
	air_consts_init(&k, &P);
	/* valve shut: nothing flows, the pipe at the bottle's pressure */
	in.valve = 0.0;
	assert_int_equal(air_solve(&P, &c, &k, &in, &o), 0);
	assert_true(o.mdot == 0.0 && o.torque == 0.0 && o.p_starter_g == 0.0);
	assert_true(o.p_pipe == in.p_tank);
	/* a bottle at or below atmosphere feeds nothing */
	in.valve = 1.0;
	in.p_tank = P.p_atm_abs;
	assert_int_equal(air_solve(&P, &c, &k, &in, &o), 0);
	assert_true(o.mdot == 0.0 && o.torque == 0.0 && o.p_starter_g == 0.0);
	in.p_tank = 0.5 * P.p_atm_abs;
	assert_int_equal(air_solve(&P, &c, &k, &in, &o), 0);
	assert_true(o.mdot == 0.0 && o.p_starter_g == 0.0);
	/* a set point holding P3: the flow is the set point's, and P2 the
	 * closed form sqrt(P1^2 - loss) */
	in.p_tank = 20e5 + 101325;
	in.setpoint_g = 7e5;
	air_solve(&P, &c, &k, &in, &o);
	assert_true(o.p_starter_g == 7e5);
	cat_eval(&c, 5.0, 7e5, &t, &m);
	assert_near(o.mdot, m, 1e-12 * m);
	assert_near(o.torque, t, 1e-12 * t);
	assert_near(o.p_pipe, sqrt(in.p_tank * in.p_tank -
	                           pipe_loss_sq(&P, 300.0, m)), 1e-10 * in.p_tank);
	/* disengaged: the starter runs free, no torque, the free flow */
	in.setpoint_g = INFINITY;
	in.engaged = 0;
	air_solve(&P, &c, &k, &in, &o);
	cat_eval_free(&c, o.p_starter_g, &m, &dm);
	assert_near(o.torque, 0.0, 0.0);
	assert_near(o.mdot, m, 1e-12 * m);
	assert_near(o.p_pipe, bisected_root(&c, &in), 1e-10 * in.p_tank);
	/* below the first catalogue row the demand fades to zero with P3 */
	in.engaged = 1;
	in.valve = 0.05;
	air_solve(&P, &c, &k, &in, &o);
	assert_true(o.p_starter_g > 0.0 && o.p_starter_g < c.pressure[0]);
	cat_eval(&c, 5.0, o.p_starter_g, &t, &m);
	assert_near(o.mdot, m, 1e-12 * m);
	assert_near(o.p_pipe, bisected_root(&c, &in), 1e-10 * in.p_tank);
	/* laminar flow in the pipe */
	in.valve = 2e-4;
	air_solve(&P, &c, &k, &in, &o);
	assert_true(pipe_reynolds(&P, o.mdot) < 2300.0 && o.mdot > 0.0);
	assert_near(o.p_pipe, bisected_root(&c, &in), 1e-10 * in.p_tank);
	/* a pure function: the same inputs after other calls give the same
	 * bits */
	in.valve = 0.7;
	air_solve(&P, &c, &k, &in, &o);
	for (int i = 0; i < 20; i++) {
		air_in other = in;
		other.p_tank = (3.0 + i) * 1e5;
		other.valve = 0.05 * (i + 1);
		other.engaged = i % 2;
		air_solve(&P, &c, &k, &other, &o2);
	}
	air_solve(&P, &c, &k, &in, &o2);
	assert_memory_equal(&o, &o2, sizeof o);
}

/* x and y agree to within tol of the larger of their sizes (the pieces'
 * numbers are products of the same few numbers, a few roundings apart). */
static int
close_enough(double x, double y, double tol)
{
	double scale = fmax(fabs(x), fabs(y));

	if (isinf(x) || isinf(y))
		return x == y;
	return fabs(x - y) <= tol * scale;
}
/* macros, so that a failure names the line of the comparison */
#define assert_close(x, y, tol) assert_true(close_enough(x, y, tol))
#define assert_abs(x, y, tol) assert_true(fabs((x) - (y)) <= (tol))

static double
piece_flow(const cat_piece *pc, double p)
{
	double d = p - pc->base;

	return pc->f0 + d * (pc->f1 + d * pc->f2);
}

static double
piece_torque(const cat_piece *pc, double p)
{
	return pc->t0 + (p - pc->base) * pc->t1;
}

/* The pipe loop's lookups on a prepared table (reciprocals multiplied)
 * and on the same table unprepared (divided): the same cell and piece to
 * a few ulps, at random speeds and pressures on an even and an uneven
 * axis, off both ends too. */
static void
test_prepared_lookups_match(void **state)
{
	as_catalogue cats[3], raw;
	unsigned long seed = 777;
	double fmax_f = 0.0, fmax_t = 0.0;

	(void)state;
	fill_linear_catalogue(&cats[0]);
	fill_curved_catalogue(&cats[1]);   /* uneven pressures */
	cats[2] = cats[1];                 /* and uneven speeds */
	for (int is = 0; is < cats[2].n_speed; is++)
		cats[2].speed[is] = 4.0 * is + 0.5 * is * is;
	for (int n = 0; n < 6000; n++) {
		as_catalogue *c = &cats[n % 3];
		double w = uniform(&seed, -2.0, 30.0);
		double p = uniform(&seed, -0.5, 40.0) * 1e5;
		cat_cell a, b;
		cat_piece pa, pb;

		cat_prepare(c);
		raw = *c;
		raw.prepared = 0;
		for (int k = 0; k < c->n_speed * c->n_pressure; k++) {
			fmax_f = fmax(fmax_f, c->flow[k]);
			fmax_t = fmax(fmax_t, c->torque[k]);
		}
		cat_speed_cell(c, w, &a);
		cat_speed_cell(&raw, w, &b);
		assert_int_equal(a.i, b.i);
		assert_close(a.w, b.w, 4e-16);
		assert_true(a.w >= 0.0 && a.w <= 1.0);
		cat_piece_at(c, &a, p, &pa);
		cat_piece_at(&raw, &b, p, &pb);
		assert_true(pa.lo == pb.lo && pa.hi == pb.hi && pa.base == pb.base);
		/* what the loop takes of a piece: the flow and torque at p, to
		 * ulps of the table's largest (a weight next to 1 leaves 1 - w
		 * with few digits, so a term can differ by more of itself) */
		assert_abs(piece_flow(&pa, p), piece_flow(&pb, p), 1e-15 * fmax_f);
		assert_abs(piece_torque(&pa, p), piece_torque(&pb, p),
		           1e-15 * fmax_t);
		/* the free-running starter (unprepared, its free speeds found
		 * again: the same numbers cat_prepare keeps); its bounds come
		 * from the free speed's slope, a few ulps apart */
		cat_piece_free(c, p, &pa);
		cat_piece_free(&raw, p, &pb);
		assert_true(pa.base == pb.base);
		assert_close(pa.lo, pb.lo, 1e-15);
		assert_close(pa.hi, pb.hi, 1e-15);
		assert_abs(piece_flow(&pa, p), piece_flow(&pb, p), 1e-15 * fmax_f);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(test_friction_curve, setup),
		cmocka_unit_test_setup(test_friction_stribeck_limit, setup),
		cmocka_unit_test_setup(test_haaland_against_colebrook, setup),
		cmocka_unit_test_setup(test_pipe_loss, setup),
		cmocka_unit_test_setup(test_air_loop_state_consistent, setup),
		cmocka_unit_test_setup(test_catalogue_interpolation, setup),
		cmocka_unit_test_setup(test_bottle_isentropic, setup),
		cmocka_unit_test_setup(test_bottle_heat, setup),
		cmocka_unit_test_setup(test_air_loop, setup),
		cmocka_unit_test_setup(test_air_loop_against_bisection, setup),
		cmocka_unit_test_setup(test_air_loop_edges, setup),
		cmocka_unit_test_setup(test_prepared_lookups_match, setup),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
