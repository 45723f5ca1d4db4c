/*
 * air.c - bottle, pipe friction and the pipe/starter algebraic loop.
 *
 * The loop: the starter's air demand depends on its supply pressure P3,
 * P3 on the pipe-outlet pressure P2 through the valves (Eqs. 4.13, 4.16,
 * applied to gauge pressure, so a closed valve leaves the starter at
 * atmosphere), and P2 on the demand through the pipe loss (Eq. 4.9).
 */
#include "model/air.h"

#include <math.h>

#define LAMINAR_RE 2300.0

double
pipe_haaland(double re, double rel_roughness)
{
	double x = pow(rel_roughness / 3.7, 1.11) + 6.9 / re;
	double inv_sqrt_f = -1.8 * log10(x);

	return 1.0 / (inv_sqrt_f * inv_sqrt_f);
}

double
pipe_colebrook(double re, double rel_roughness)
{
	/* x = 1/sqrt(f) is a contraction fixed point for turbulent Re */
	double x = 1.0 / sqrt(pipe_haaland(re, rel_roughness));

	for (int i = 0; i < 200; i++) {
		double next = -2.0 * log10(rel_roughness / 3.7 + 2.51 * x / re);
		if (fabs(next - x) <= 1e-15 * fabs(x)) {
			x = next;
			break;
		}
		x = next;
	}
	return 1.0 / (x * x);
}

double
pipe_friction_factor(double re, double rel_roughness)
{
	if (re < LAMINAR_RE)
		return 64.0 / (re > 1e-300 ? re : 1e-300);
	return pipe_haaland(re, rel_roughness);
}

double
pipe_reynolds(const as_params *p, double mdot)
{
	return 4.0 * fabs(mdot) / (M_PI * p->pipe_diameter * p->viscosity);
}

double
pipe_loss_sq(const as_params *p, double t_tank, double mdot)
{
	double d = p->pipe_diameter;
	double re = pipe_reynolds(p, mdot);
	double f;

	if (mdot == 0.0)
		return 0.0;
	f = pipe_friction_factor(re, p->pipe_roughness / d);
	return 16.0 * p->gas_constant * t_tank * mdot * mdot * f *
	       p->pipe_length / (M_PI * M_PI * d * d * d * d * d);
}

/* Starter state for a pipe-outlet pressure p2 (abs). */
static void
demand(const as_params *p, const as_catalogue *cat, const air_in *in,
       double p2, air_out *o)
{
	double p3 = in->valve * (p2 - p->p_atm_abs);
	double torque, flow;

	if (p3 > in->setpoint_g)
		p3 = in->setpoint_g;
	if (p3 < 0.0)
		p3 = 0.0;
	cat_eval(cat, in->omega, p3, &torque, &flow);
	o->p_pipe = p2;
	o->p_starter_g = p3;
	o->mdot = flow;
	o->torque = in->engaged ? torque : 0.0;
}

static double
residual(const as_params *p, const as_catalogue *cat, const air_in *in,
         double p2, air_out *o)
{
	demand(p, cat, in, p2, o);
	return p2 * p2 - in->p_tank * in->p_tank
	       + pipe_loss_sq(p, in->t_tank, o->mdot);
}

int
air_solve(const as_params *p, const as_catalogue *cat, const air_in *in,
          air_out *out)
{
	double a = p->p_atm_abs, b = in->p_tank;
	double ra, rb, tol = 1e-10 * in->p_tank;
	int side = 0, it;

	if (in->valve <= 0.0 || b <= a) {
		demand(p, cat, in, b, out);
		out->mdot = 0.0;
		out->torque = 0.0;
		return 0;
	}
	ra = residual(p, cat, in, a, out);
	rb = residual(p, cat, in, b, out);
	if (rb <= 0.0)
		return 1; /* no flow at full bottle pressure: P2 = P1 */
	/* Illinois: regula falsi that halves the stale end's residual */
	for (it = 2; it < 100 && b - a > tol; it++) {
		double c = (a * rb - b * ra) / (rb - ra);
		double rc;

		if (!(c > a && c < b))
			c = 0.5 * (a + b);
		rc = residual(p, cat, in, c, out);
		if (rc == 0.0)
			return it;
		if ((rc < 0.0) == (ra < 0.0)) {
			a = c;
			ra = rc;
			if (side == -1)
				rb *= 0.5;
			side = -1;
		} else {
			b = c;
			rb = rc;
			if (side == 1)
				ra *= 0.5;
			side = 1;
		}
	}
	residual(p, cat, in, 0.5 * (a + b), out);
	return it;
}

double
tank_pressure(const as_params *p, double mass, double temp)
{
	return mass * p->gas_constant * temp / p->tank_volume;
}

double
tank_initial_mass(const as_params *p)
{
	return (p->tank_pressure + p->p_atm_abs) * p->tank_volume /
	       (p->gas_constant * p->tank_temperature);
}

double
tank_dtemp(const as_params *p, double mass, double temp, double mdot)
{
	return -(p->kappa - 1.0) * mdot / mass * temp;
}
