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

/* The squared loss of Eq. 4.9 at flow mdot, L = K T mdot^2 f, K from
 * air_consts.  Turbulent, it is written L = K T s^2 with s = mdot / X and
 * 1/sqrt(f) = X = -1.8 log10(R + 6.9/Re): s is nearly linear in the flow
 * (X moves with its logarithm), so a step that takes s as linear and the
 * square exactly lands much closer than one linear in L.  Laminar, L is
 * linear in the flow, K T 64 mdot / re_per_flow.  *ds receives ds/dmdot
 * (turbulent) or *dl dL/dmdot (laminar), *laminar which form holds. */
typedef struct loss_at {
	double loss;      /* Pa^2 */
	double s, ds;     /* turbulent: s, ds/dmdot */
	double dl;        /* dL/dmdot, Pa^2 s/kg */
	int laminar;
} loss_at;

static void
loss_eval(const air_consts *k, double kt, double mdot, loss_at *l)
{
	double re = k->re_per_flow * mdot;

	if (mdot <= 0.0) {
		l->loss = 0.0;
		l->s = 0.0;
		l->ds = 0.0;
		l->dl = 0.0;
		l->laminar = 1;
		return;
	}
	if (re < LAMINAR_RE) {
		/* mdot^2 f = 64 mdot / re_per_flow */
		l->dl = kt * 64.0 / k->re_per_flow;
		l->loss = l->dl * mdot;
		l->s = 0.0;
		l->ds = 0.0;
		l->laminar = 1;
		return;
	}
	{
		double q = k->rough_term + 6.9 / re;
		double x = -1.8 / M_LN10 * log(q);   /* log10, by the cheaper log */
		/* mdot dX/dmdot = 1.8/ln10 6.9/(Re q) */
		double m_dx = 1.8 / M_LN10 * 6.9 / (re * q);

		l->s = mdot / x;
		l->ds = (1.0 - m_dx / x) / x;
		l->loss = kt * l->s * l->s;
		l->dl = 2.0 * kt * l->s * l->ds;
		l->laminar = 0;
	}
}

/* The starter supply pressure P3 (Pa gauge) the valves make of pipe
 * outlet pressure p2 (abs), Eqs. 4.13, 4.16 on gauge pressure, and its
 * slope in p2: the opening, or 0 where the set point (or atmosphere, for
 * a pipe below it) holds P3. */
static double
supply(const as_params *p, const air_in *in, double p2, double *dp3)
{
	double p3 = in->valve * (p2 - p->p_atm_abs);

	*dp3 = in->valve;
	if (p3 > in->setpoint_g) {
		p3 = in->setpoint_g;
		*dp3 = 0.0;
	}
	if (p3 < 0.0) {
		p3 = 0.0;
		*dp3 = 0.0;
	}
	return p3;
}

static void
piece_for(const as_catalogue *cat, const cat_cell *cell, int engaged,
          double p3, cat_piece *pc)
{
	if (engaged)
		cat_piece_at(cat, cell, p3, pc);
	else
		/* pinion out: the starter runs free until the valve has shut,
		 * at its own free speed, whatever the engine does */
		cat_piece_free(cat, p3, pc);
}

/* The starter's state at p2 from the piece holding its P3. */
static void
state_at(const cat_piece *pc, double p2, double p3, air_out *o)
{
	double d = p3 - pc->base;

	o->p_pipe = p2;
	o->p_starter_g = p3;
	o->mdot = pc->f0 + d * (pc->f1 + d * pc->f2);
	o->torque = pc->t0 + d * pc->t1;
}

/* Where the solver accepts the model's root unevaluated: it differs from
 * the residual's root by the model's error, the curvature of s in the
 * flow times the flow's change squared, over the residual's slope
 * (~ 2 P2).  That curvature is some percent of the square's; taken as a
 * whole 1, a step of sqrt(1e-11) P1 leaves 1e-11 P1, a tenth of the
 * tolerance, with orders of magnitude to spare. */
#define ACCEPT_REL 3.1e-6

/* The loss as one evaluation models it around flow m0: laminar exactly,
 * dl m; turbulent K T (s + ds (m - m0))^2, s taken linear in the flow
 * (its curvature, from the logarithm's, is all the model leaves out). */
typedef struct loss_model {
	double kt, s, ds, m0, dl;
	int laminar;
} loss_model;

/* The root in P2 of the modelled residual P2^2 - P1^2 + L(mdot(P2)),
 * from x, with the demand exact on the catalogue's pieces: no logarithm
 * is taken, so crossing catalogue nodes and the set point costs only the
 * pieces.  pc caches the last piece found (any piece is right over its
 * range); *solved says whether the model's root was found (not where a
 * step had to fall back to Newton's, the model having no root near). */
static double
model_root(const as_params *p, const as_catalogue *cat, const cat_cell *cell,
           const air_in *in, const loss_model *lm, double x, double tol,
           cat_piece *pc, int *solved)
{
	double p1 = in->p_tank;

	*solved = 0;

	for (int j = 0; j < 8; j++) {
		double dp3, p3 = supply(p, in, x, &dp3), d, m, dm, ddm, g, dg, c2;
		double disc, u, next, dp3n, p3n;

		if (!(p3 >= pc->lo && p3 <= pc->hi))
			piece_for(cat, cell, in->engaged, p3, pc);
		d = p3 - pc->base;
		m = pc->f0 + d * (pc->f1 + d * pc->f2);
		dm = (pc->f1 + 2.0 * d * pc->f2) * dp3;
		ddm = 2.0 * pc->f2 * dp3 * dp3;
		/* g(x + u) ~ g + dg u + c2 u^2, exact where the piece is
		 * linear and the step stays on it */
		if (lm->laminar) {
			g = x * x - p1 * p1 + lm->dl * m;
			dg = 2.0 * x + lm->dl * dm;
			c2 = 1.0 + 0.5 * lm->dl * ddm;
		} else {
			double sv = lm->s + lm->ds * (m - lm->m0);
			double sl = lm->ds * dm;
			g = x * x - p1 * p1 + lm->kt * sv * sv;
			dg = 2.0 * x + 2.0 * lm->kt * sv * sl;
			c2 = 1.0 + lm->kt * (sl * sl + sv * lm->ds * ddm);
		}
		if (!(dg > 0.0))
			return x;   /* the caller's bracket takes over */
		disc = dg * dg - 4.0 * c2 * g;
		u = disc >= 0.0 ? -2.0 * g / (dg + sqrt(disc)) : -g / dg;
		next = x + u;
		p3n = supply(p, in, next, &dp3n);
		/* on the same piece: exact if it is linear, else its next
		 * step's error (~ the cube of this one) is negligible */
		if (fabs(u) <= tol ||
		    (disc >= 0.0 && dp3n == dp3 && p3n >= pc->lo &&
		     p3n <= pc->hi &&
		     (pc->f2 == 0.0 || fabs(u) <= ACCEPT_REL * p1))) {
			*solved = 1;
			return next;
		}
		x = next;
	}
	return x;
}

int
air_solve(const as_params *p, const as_catalogue *cat, const air_consts *k,
          const air_in *in, air_out *out)
{
	double p1 = in->p_tank, patm = p->p_atm_abs, tol = 1e-10 * p1;
	double a, b, x, dp3, p3;
	int it;
	cat_cell cell = { 0, 0.0 };
	cat_piece pc;
	loss_model lm;

	if (in->valve <= 0.0 || p1 <= patm) {
		out->p_pipe = p1;
		out->p_starter_g = supply(p, in, p1, &dp3);
		out->mdot = 0.0;
		out->torque = 0.0;
		return 0;
	}
	if (in->engaged)
		cat_speed_cell(cat, in->omega, &cell);
	lm.kt = k->loss_per_rt * in->t_tank;
	/* F(P2) = P2^2 - P1^2 + L(mdot(P2)) rises with P2; at P1 it is the
	 * loss, >= 0, and at atmosphere (no flow) P_atm^2 - P1^2 < 0: the
	 * root is bracketed in [a, b] before anything is evaluated.  Each
	 * evaluation (one logarithm) models the loss; the model's root, found
	 * on the catalogue's pieces without another, is the next iterate.
	 * The first is P1. */
	a = patm;
	b = p1;
	x = p1;
	p3 = supply(p, in, x, &dp3);
	piece_for(cat, &cell, in->engaged, p3, &pc);
	for (it = 1; it <= 100; it++) {
		double d, m, f, next, u, p3n, dp3n;
		int solved;
		loss_at l;

		p3 = supply(p, in, x, &dp3);
		if (!(p3 >= pc.lo && p3 <= pc.hi))
			piece_for(cat, &cell, in->engaged, p3, &pc);
		d = p3 - pc.base;
		m = pc.f0 + d * (pc.f1 + d * pc.f2);
		loss_eval(k, lm.kt, m, &l);
		f = x * x - p1 * p1 + l.loss;
		if (f == 0.0)
			break;
		if (f < 0.0)
			a = x;
		else
			b = x;
		lm.s = l.s;
		lm.ds = l.ds;
		lm.m0 = m;
		lm.dl = l.dl;
		lm.laminar = l.laminar;
		next = model_root(p, cat, &cell, in, &lm, x, tol, &pc, &solved);
		u = next - x;
		if (solved && fabs(u) <= tol) {
			/* x is the root to within tol, next closer still */
			if (next > a && next < b)
				x = next;
			break;
		}
		if (!(next > a && next < b) || (!solved && fabs(u) <= tol)) {
			/* the model failed here (a jump from laminar to
			 * turbulent flow, a table falling in pressure, no
			 * root near) */
			if (b - a <= tol)
				break;
			x = 0.5 * (a + b);
			continue;
		}
		p3n = supply(p, in, next, &dp3n);
		if (!(p3n >= pc.lo && p3n <= pc.hi))
			piece_for(cat, &cell, in->engaged, p3n, &pc);
		{
			double dn = p3n - pc.base;
			double mn = pc.f0 + dn * (pc.f1 + dn * pc.f2);
			int lam = !(mn > 0.0) ||
			          !(k->re_per_flow * mn >= LAMINAR_RE);
			/* the model is exact if laminar, or at the same flow
			 * (a set point holding P3) */
			int exact = lm.laminar || mn == lm.m0;

			if (solved && lam == lm.laminar &&
			    (exact || fabs(u) <= ACCEPT_REL * p1)) {
				x = next;
				break;
			}
		}
		x = next;
	}
	if (it > 100)
		it = 100;   /* bisected onto a jump in F: x within tol of it */
	p3 = supply(p, in, x, &dp3);
	if (!(p3 >= pc.lo && p3 <= pc.hi))
		piece_for(cat, &cell, in->engaged, p3, &pc);
	state_at(&pc, x, p3, out);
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
