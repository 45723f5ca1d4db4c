/*
 * cylinder.c - piston torque of n cylinders from gas and mass forces.
 *
 * Decisions (README, "Model decisions"):
 *  - gauge pressure acts on the piston (Eq. 3.14 with the crankcase at
 *    atmosphere), so an open cylinder gives no torque;
 *  - the reciprocating mass force opposes the piston's acceleration
 *    (d'Alembert: F_rod = F_gas - m_p a_p), which is Eq. 3.26 with the sign
 *    turned; with it goes the angle-dependent inertia m_p f2^2, so that
 *    kinetic plus gas energy is conserved when nothing else acts.  The
 *    shaft inertia parameter is the mean total, so the mean of the added
 *    term is taken off it.
 */
#include "model/cylinder.h"

#include <math.h>
#include <stddef.h>

#define CYCLE (4.0 * M_PI)

void
engine_model_init(engine_model *em, const as_params *p)
{
	crank_geom_init(&em->g, p);
	em->n = p->cylinders;
	for (int i = 0; i < em->n; i++) {
		/* Eq. 3.34 counts i from 1 and so puts cylinder 1 at 4pi/n; the
		 * cylinder-1 angle is meant, so offsets start at zero */
		em->offset[i] = i * CYCLE / em->n;
		em->off_sin[i] = sin(em->offset[i]);
		em->off_cos[i] = cos(em->offset[i]);
	}
	em->mp = p->piston_mass;
	em->i_base = p->inertia - em->n * em->mp * crank_mean_f2_squared(&em->g);
	em->kappa = p->kappa;
	em->p_atm = p->p_atm_abs;
	em->ivc = p->ivc;
	em->evo = p->evo;
	em->comb_start = p->comb_start;
	em->comb_dur = p->comb_duration;
	em->wa = p->wiebe_a;
	em->wm = p->wiebe_m;
	em->wnorm = 1.0 / (1.0 - exp(-p->wiebe_a));
}

double
cyl_phase(const engine_model *em, int i, double phi)
{
	double th = fmod(phi + em->offset[i], CYCLE);

	return th < 0.0 ? th + CYCLE : th;
}

int
cyl_is_closed(const engine_model *em, double theta)
{
	double since_close = fmod(theta - em->ivc + 2.0 * CYCLE, CYCLE);
	double closed_span = fmod(em->evo - em->ivc + 2.0 * CYCLE, CYCLE);

	return since_close < closed_span;
}

double
cyl_charge_invariant(const engine_model *em, double theta)
{
	crank_point pt;

	crank_eval_angle(&em->g, theta, &pt);
	return em->p_atm * pow(pt.volume, em->kappa);
}

double
wiebe_fraction(const engine_model *em, double u)
{
	double y = u / em->comb_dur;

	if (y <= 0.0)
		return 0.0;
	if (y >= 1.0)
		return 1.0;
	return em->wnorm * (1.0 - exp(-em->wa * pow(y, em->wm + 1.0)));
}

double
wiebe_slope(const engine_model *em, double u)
{
	double y = u / em->comb_dur, ym;

	if (y <= 0.0 || y > 1.0)
		return 0.0;
	ym = pow(y, em->wm);
	return em->wnorm * em->wa * (em->wm + 1.0) / em->comb_dur * ym *
	       exp(-em->wa * ym * y);
}

void
piston_eval(const engine_model *em, double phi, double omega,
            const cyl_state *cyl, const double *e, double *de,
            double *torque, double *inertia)
{
	double s1 = sin(phi), c1 = cos(phi);
	double tq = 0.0, rec = 0.0, w2 = omega * omega;

	for (int i = 0; i < em->n; i++) {
		double s = s1 * em->off_cos[i] + c1 * em->off_sin[i];
		double c = c1 * em->off_cos[i] - s1 * em->off_sin[i];
		crank_point pt;

		crank_eval(&em->g, s, c, &pt);
		if (de)
			de[i] = 0.0;
		if (cyl[i].closed) {
			double vk1 = exp((em->kappa - 1.0) * log(pt.volume));
			double p = e[i] / (vk1 * pt.volume);

			tq += em->g.area * (p - em->p_atm) * pt.f2;
			if (cyl[i].burning && de) {
				double u = cyl_phase(em, i, phi) - em->comb_start;
				if (u < 0.0)
					u += CYCLE;
				de[i] = (em->kappa - 1.0) * vk1 * cyl[i].q_in *
				        wiebe_slope(em, u) * omega;
			}
		}
		tq -= em->mp * pt.f3 * pt.f2 * w2;
		rec += pt.f2 * pt.f2;
	}
	*torque = tq;
	*inertia = em->i_base + em->mp * rec;
}

double
cyl_pressure_g(const engine_model *em, int i, double phi,
               const cyl_state *cyl, const double *e)
{
	crank_point pt;

	if (!cyl[i].closed)
		return 0.0;
	crank_eval_angle(&em->g, cyl_phase(em, i, phi), &pt);
	return e[i] / pow(pt.volume, em->kappa) - em->p_atm;
}

double
piston_ripple(const engine_model *em, double omega)
{
	enum { N = 2880 };   /* a quarter degree over the 4 pi cycle */
	cyl_state cyl[AS_MAX_CYLINDERS];
	double e[AS_MAX_CYLINDERS], tq[N], mean = 0.0, energy = 0.0;
	double lo = 0.0, hi = 0.0, inertia = 0.0;
	double e_ivc = cyl_charge_invariant(em, em->ivc);

	for (int i = 0; i < em->n; i++) {
		cyl[i] = (cyl_state){ 0 };
		e[i] = e_ivc;
	}
	for (int k = 0; k < N; k++) {
		double phi = k * CYCLE / N, in;

		for (int i = 0; i < em->n; i++)
			cyl[i].closed = cyl_is_closed(em, cyl_phase(em, i, phi));
		piston_eval(em, phi, omega, cyl, e, NULL, &tq[k], &in);
		mean += tq[k] / N;
		inertia += in / N;
	}
	for (int k = 0; k < N; k++) {
		energy += (tq[k] - mean) * CYCLE / N;
		lo = energy < lo ? energy : lo;
		hi = energy > hi ? energy : hi;
	}
	return (hi - lo) / (2.0 * inertia * omega);
}
