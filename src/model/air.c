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
	double x, m_dx;   /* turbulent: X and mdot dX/dmdot */
	double dl;        /* laminar: dL/dmdot, Pa^2 s/kg */
	int laminar;
} loss_at;

/* ln q by the library at an anchor q0, and near it (within 4 %) from
 * it (the anchor carried from solve to solve in air_hint, moved when q
 * leaves it): ln q = ln q0 + 2 atanh z, z = (q - q0) / (q + q0), |z| < 0.0205,
 * by its series to z^7; the first term left out, 2 z^9 / 9, is under
 * 1.5e-16, below the library's own rounding of ln q (|ln q| > 1). */
typedef struct log_near {
	double q0, ln_q0;
	int have;
} log_near;

static double
ln_near(log_near *b, double q)
{
	double z, z2;

	if (!b->have || !(fabs(q - b->q0) <= 0.04 * b->q0)) {
		b->q0 = q;
		b->ln_q0 = log(q);
		b->have = 1;
		return b->ln_q0;
	}
	z = (q - b->q0) / (q + b->q0);
	z2 = z * z;
	return b->ln_q0 +
	       2.0 * z * (1.0 + z2 * (1.0 / 3.0 + z2 * (0.2 + z2 / 7.0)));
}

static void
loss_eval(const air_consts *k, double kt, double mdot, log_near *lb,
          loss_at *l)
{
	double re = k->re_per_flow * mdot;

	l->s = l->ds = l->x = l->m_dx = 0.0;
	if (mdot <= 0.0) {
		l->loss = 0.0;
		l->dl = 0.0;
		l->laminar = 1;
		return;
	}
	if (re < LAMINAR_RE) {
		/* mdot^2 f = 64 mdot / re_per_flow */
		l->dl = kt * 64.0 / k->re_per_flow;
		l->loss = l->dl * mdot;
		l->laminar = 1;
		return;
	}
	{
		/* divisions are the solve's critical path: 6.9/Re and 1/X once */
		double w = 6.9 / re, q = k->rough_term + w;
		double x = -1.8 / M_LN10 * ln_near(lb, q);   /* log10 by ln */
		double inv_x = 1.0 / x;

		l->x = x;
		/* mdot dX/dmdot = 1.8/ln10 6.9/(Re q) */
		l->m_dx = 1.8 / M_LN10 * w / q;
		l->s = mdot * inv_x;
		l->ds = (1.0 - l->m_dx * inv_x) * inv_x;
		l->loss = kt * l->s * l->s;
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

int
air_solve_from(const as_params *p, const as_catalogue *cat,
               const air_consts *k, const air_in *in, air_hint *h,
               air_out *out)
{
	double p1 = in->p_tank, patm = p->p_atm_abs, tol = 1e-10 * p1;
	double kt = k->loss_per_rt * in->t_tank, a, b, x, dp3, p3;
	int it;
	cat_cell cell = { 0, 0.0 };
	cat_piece pc;
	log_near lb = { h->q0, h->ln_q0, h->q0 > 0.0 };

	if (in->valve <= 0.0 || p1 <= patm) {
		out->p_pipe = p1;
		out->p_starter_g = supply(p, in, p1, &dp3);
		out->mdot = 0.0;
		out->torque = 0.0;
		h->p2 = p1;
		return 0;
	}
	if (in->engaged)
		cat_speed_cell(cat, in->omega, &cell);
	/* F(P2) = P2^2 - P1^2 + L(mdot(P2)) rises with P2; at P1 it is the
	 * loss, >= 0, and at atmosphere (no flow) P_atm^2 - P1^2 < 0: the
	 * root is bracketed in [a, b] before anything is evaluated.  The
	 * first iterate is where the last solve ended, when inside, else
	 * P1. */
	a = patm;
	b = p1;
	x = h->p2 > patm && h->p2 < p1 ? h->p2 : p1;
	p3 = supply(p, in, x, &dp3);
	piece_for(cat, &cell, in->engaged, p3, &pc);
	for (it = 1; it <= 100; it++) {
		double d = p3 - pc.base, m, dm, ddm, f, df, c2, disc, u, next;
		double p3n, dp3n;
		loss_at l;

		/* the flow and its first two slopes in P2, on the piece */
		m = pc.f0 + d * (pc.f1 + d * pc.f2);
		dm = (pc.f1 + 2.0 * d * pc.f2) * dp3;
		ddm = 2.0 * pc.f2 * dp3 * dp3;
		loss_eval(k, kt, m, &lb, &l);
		f = x * x - p1 * p1 + l.loss;
		if (f == 0.0)
			break;
		if (f < 0.0)
			a = x;
		else
			b = x;
		/* F(x + u) ~ f + df u + c2 u^2: the square exact; turbulent,
		 * s taken linear in the flow, laminar, L exact in it; the
		 * demand exact on the piece (to second order where it is
		 * quadratic) */
		if (l.laminar) {
			df = 2.0 * x + l.dl * dm;
			c2 = 1.0 + 0.5 * l.dl * ddm;
		} else {
			double sl = l.ds * dm;   /* ds/dP2 */
			df = 2.0 * x + 2.0 * kt * l.s * sl;
			c2 = 1.0 + kt * (sl * sl + l.s * l.ds * ddm);
		}
		disc = df * df - 4.0 * c2 * f;
		if (df > 0.0)
			u = disc >= 0.0 ? -2.0 * f / (df + sqrt(disc)) : -f / df;
		else
			u = 0.0;   /* the demand falls with pressure: bisect */
		next = x + u;
		if (df > 0.0 && fabs(u) <= tol) {
			/* x is the root to within tol, next closer still */
			if (next > a && next < b) {
				x = next;
				p3 = supply(p, in, x, &dp3);
			}
			break;
		}
		if (!(df > 0.0 && next > a && next < b)) {
			/* the step left the bracket (a jump from laminar to
			 * turbulent flow, a kink far off): bisect */
			if (b - a <= tol)
				break;
			next = 0.5 * (a + b);
			disc = -1.0;   /* not a step to accept */
		}
		p3n = supply(p, in, next, &dp3n);
		if (disc >= 0.0 && dp3n == dp3 && p3n >= pc.lo &&
		    p3n <= pc.hi) {
			/* next on the same smooth piece: the model's root.  It
			 * is exact where the loss is exact in the flow (laminar
			 * on a linear piece) or the flow does not move (a set
			 * point holding P3, a held table); else it errs by the
			 * part of s the model leaves out, s'' dm^2 / 2, which
			 * moves the loss by K T s s'' dm^2 and P2 by that over
			 * F' >= 2 P2.  On a quadratic piece (the free-running
			 * starter) the model's s, quadratic in u, has its square
			 * cut after u^2: K T 2 s' (s'' / 2) u^3 more, s' = ds
			 * dm, s'' = ds ddm.  Their sum taken twice over and ten
			 * times under the tolerance (the curvature changing
			 * little over a change of the flow of at most a
			 * quarter), next is the root with no evaluation */
			double dn = p3n - pc.base;
			double mn = pc.f0 + dn * (pc.f1 + dn * pc.f2), dmn = mn - m;
			int lam = !(mn > 0.0) ||
			          !(k->re_per_flow * mn >= LAMINAR_RE);
			int done = 0;

			if (lam != l.laminar)
				done = 0;
			else if ((l.laminar && pc.f2 == 0.0) || dmn == 0.0)
				done = 1;
			else if (!l.laminar && fabs(dmn) <= 0.25 * m) {
				/* s'' from X's slopes: mdot^2 X'' = -mdot X'
				 * (2 - 6.9/(Re q)) */
				double dds = l.m_dx * l.m_dx / (m * l.x * l.x) *
				             (2.0 / l.x - M_LN10 / 1.8);
				double err = kt * (fabs(l.s * dds) * dmn * dmn +
				                   fabs(l.ds * l.ds * dm * ddm * u) *
				                   u * u);
				done = 10.0 * err <= tol * next;
			}
			if (done) {
				x = next;
				p3 = p3n;
				break;
			}
		} else if (!(p3n >= pc.lo && p3n <= pc.hi)) {
			piece_for(cat, &cell, in->engaged, p3n, &pc);
		}
		x = next;
		p3 = p3n;
		dp3 = dp3n;
	}
	if (it > 100)
		it = 100;   /* bisected onto a jump in F: x within tol of it */
	if (!(p3 >= pc.lo && p3 <= pc.hi))
		piece_for(cat, &cell, in->engaged, p3, &pc);
	state_at(&pc, x, p3, out);
	h->p2 = x;
	if (lb.have) {
		h->q0 = lb.q0;
		h->ln_q0 = lb.ln_q0;
	}
	return it;
}

int
air_solve(const as_params *p, const as_catalogue *cat, const air_consts *k,
          const air_in *in, air_out *out)
{
	air_hint none = { 0.0, 0.0, 0.0 };

	return air_solve_from(p, cat, k, in, &none, out);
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
tank_heat_tau(const as_params *p, double volume)
{
	/* tau = m c_v / (h A): m grows as D^3, A as D^2, and h of the
	 * turbulent natural convection not at all with the size (Nu as
	 * Ra^(1/3), Ra as H^3), so tau grows as D, V^(1/3) at one shape */
	if (!(p->tank_heat_volume > 0.0) || !(volume > 0.0))
		return p->tank_heat_tau;
	return p->tank_heat_tau * cbrt(volume / p->tank_heat_volume);
}

double
tank_dtemp_heat_tau(double tau, double temp, double t_room)
{
	if (!(tau > 0.0))
		return 0.0;
	return (t_room - temp) / tau;
}

double
tank_dtemp_heat(const as_params *p, double temp, double t_room)
{
	return tank_dtemp_heat_tau(tank_heat_tau(p, p->tank_volume), temp,
	                           t_room);
}

double
tank_dtemp_charge(const as_params *p, double mass, double temp,
                  double mdot_in, double t_in)
{
	return mdot_in * (p->kappa * t_in - temp) / mass;
}
