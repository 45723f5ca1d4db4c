/*
 * air.c - bottle, pipe friction and the pipe/starter algebraic loop.
 *
 * The loop: the starter's air demand depends on its supply pressure P3,
 * P3 on the pipe-outlet pressure P2 through the valves (Eqs. 4.13, 4.16,
 * applied to gauge pressure, so a closed valve leaves the starter at
 * atmosphere), and P2 on the demand through the pipe loss (Eq. 4.9).
 * Engaged, the starter turns at the engine's speed (through the gear);
 * disengaged, it runs at the free speed its catalogue gives at P3.
 */
#include "model/air.h"

#include <math.h>
#include <stddef.h>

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

void
air_consts_init(air_consts *k, const as_params *p)
{
	double d = p->pipe_diameter;

	k->rel_roughness = p->pipe_roughness / d;
	k->rough_term = pow(k->rel_roughness / 3.7, 1.11);
	k->re_per_flow = 4.0 / (M_PI * d * p->viscosity);
	k->loss_per_rt = 16.0 * p->gas_constant * p->pipe_length /
	                 (M_PI * M_PI * d * d * d * d * d);
}

/* The squared loss of Eq. 4.9 and its slope in mdot, with the constants
 * worked out once: the hot path of the loop. */
static double
loss_sq(const air_consts *k, double t_tank, double mdot, double *dloss)
{
	double re = k->re_per_flow * mdot, g, dg;

	if (mdot <= 0.0) {
		*dloss = 0.0;
		return 0.0;
	}
	if (re < LAMINAR_RE) {
		/* mdot^2 f = 64 mdot / (re_per_flow) */
		g = 64.0 * mdot / k->re_per_flow;
		dg = 64.0 / k->re_per_flow;
	} else {
		/* f = 1/X^2, X = -1.8 log10(R + 6.9/Re) */
		double q = k->rough_term + 6.9 / re;
		double x = -1.8 / M_LN10 * log(q);   /* log10, by the cheaper log */
		double dx = 1.8 / M_LN10 * 6.9 / (re * mdot * q);
		double f = 1.0 / (x * x);
		g = mdot * mdot * f;
		dg = 2.0 * mdot * f - 2.0 * mdot * mdot * f / x * dx;
	}
	*dloss = k->loss_per_rt * t_tank * dg;
	return k->loss_per_rt * t_tank * g;
}

/* Starter state for a pipe-outlet pressure p2 (abs); *dflow and *dtorque
 * receive the flow's and the torque's slopes in P2 (through dP3/dP2: the
 * valve opening, or 0 where the set point holds P3). */
static double
demand(const as_params *p, const as_catalogue *cat, const cat_cell *cell,
       const air_in *in, double p2, air_out *o, double *dflow,
       double *dtorque)
{
	double p3 = in->valve * (p2 - p->p_atm_abs), dp3 = in->valve;
	double torque, flow, df, dt = 0.0;

	if (p3 > in->setpoint_g) {
		p3 = in->setpoint_g;
		dp3 = 0.0;
	}
	if (p3 < 0.0) {
		p3 = 0.0;
		dp3 = 0.0;
	}
	if (in->engaged) {
		cat_eval_at(cat, cell, p3, &torque, &flow, &df, &dt);
	} else {
		/* pinion out: the starter runs free until the valve has shut,
		 * at its own free speed, whatever the engine does */
		torque = 0.0;
		cat_eval_free(cat, p3, &flow, &df);
	}
	o->p_pipe = p2;
	o->p_starter_g = p3;
	o->mdot = flow;
	o->torque = torque;
	*dflow = df * dp3;
	*dtorque = dt * dp3;
	return flow;
}

/* F(P2) = P2^2 - P1^2 + loss(mdot(P2)), increasing in P2; *dres = F';
 * d (may be NULL) receives the flow's and torque's slopes in P2. */
typedef struct air_slopes {
	double flow, torque;
} air_slopes;

static double
residual(const as_params *p, const as_catalogue *cat, const cat_cell *cell,
         const air_consts *k, const air_in *in, double p2, air_out *o,
         double *dres, air_slopes *d)
{
	double dflow, dloss, dtorque;
	double flow = demand(p, cat, cell, in, p2, o, &dflow, &dtorque);
	double loss = loss_sq(k, in->t_tank, flow, &dloss);

	if (d != NULL) {
		d->flow = dflow;
		d->torque = dtorque;
	}
	*dres = 2.0 * p2 + dloss * dflow;
	return p2 * p2 - in->p_tank * in->p_tank + loss;
}

/* The starter's state carried from P2 = x to the Newton iterate next along
 * its slopes: the catalogue is linear in pressure within a cell, so for a
 * step this small the carried state is that of next to far below the
 * loop's tolerance, and the residual there need not be evaluated. */
static void
carry(const as_params *p, const air_in *in, const air_slopes *d, double x,
      double next, air_out *o)
{
	double p3 = in->valve * (next - p->p_atm_abs);

	if (p3 > in->setpoint_g)
		p3 = in->setpoint_g;
	if (p3 < 0.0)
		p3 = 0.0;
	o->p_pipe = next;
	o->p_starter_g = p3;
	o->mdot += d->flow * (next - x);
	o->torque += d->torque * (next - x);
}

int
air_solve(const as_params *p, const as_catalogue *cat, const air_consts *k,
          const air_in *in, air_out *out)
{
	double p1 = in->p_tank, a, b, x, r, dr, tol = 1e-10 * p1;
	double carry_tol = 1e-5 * p1;
	int it;
	cat_cell cell;

	cat_speed_cell(cat, in->omega, &cell);

	if (in->valve <= 0.0 || p1 <= p->p_atm_abs) {
		residual(p, cat, &cell, k, in, p1, out, &dr, NULL);
		out->mdot = 0.0;
		out->torque = 0.0;
		return 0;
	}
	/* b = P1 has the largest demand, so the residual there is >= 0; one
	 * fixed-point step from it, P2 = sqrt(P1^2 - loss(mdot(P1))), charges
	 * the loss at too high a flow and so lands at or below the root: a
	 * tight bracket [a, b] from the start, refined by Newton steps that
	 * fall back to bisection when they would leave it */
	b = p1;
	r = residual(p, cat, &cell, k, in, b, out, &dr, NULL);
	if (r <= 0.0)
		return 1;
	a = p1 * p1 - r;
	a = a > p->p_atm_abs * p->p_atm_abs ? sqrt(a) : p->p_atm_abs;
	/* start from the root of P2^2 - P1^2 + (the loss linearised at b):
	 * the square taken exactly, only the loss's curvature left.  The loss
	 * is convex in P2 where the valve passes it (~ mdot^2, mdot rising
	 * with P2), so its tangent lies under it and this start, like the
	 * Newton steps after it, sits at or above the root: no overshoot.
	 * F(b) = loss(b) = r and F'(b) = 2 P1 + loss'(b) = dr. */
	{
		double sl = dr - 2.0 * p1;
		double disc = sl * sl + 4.0 * (p1 * p1 - r + sl * p1);
		x = disc > 0.0 ? 0.5 * (sqrt(disc) - sl) : 0.5 * (a + b);
	}
	if (!(x > a && x < b))
		x = 0.5 * (a + b);
	for (it = 2; it < 100; it++) {
		air_slopes d;
		double next;

		r = residual(p, cat, &cell, k, in, x, out, &dr, &d);
		if (r == 0.0)
			break;
		if (r < 0.0)
			a = x;
		else
			b = x;
		next = x - r / dr;
		if (fabs(next - x) <= tol)
			break;   /* x is the root to within tol; out holds it */
		if (fabs(next - x) <= carry_tol && next > a && next < b) {
			/* Newton's next error is of the order of this step
			 * squared: far inside tol; the state is carried there */
			carry(p, in, &d, x, next, out);
			break;
		}
		if (!(next > a && next < b))
			next = 0.5 * (a + b);
		if (b - a <= tol)
			break;
		x = next;
	}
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

double
tank_dtemp_charge(const as_params *p, double mass, double temp,
                  double mdot_in, double t_in)
{
	return mdot_in * (p->kappa * t_in - temp) / mass;
}
