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
	double mean_f2sq;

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
	em->kappa = p->kappa;
	em->p_atm = p->p_atm_abs;
	em->ivc = p->ivc;
	em->evo = p->evo;
	em->comb_start = p->comb_start;
	em->comb_dur = p->comb_duration;
	em->wa = p->wiebe_a;
	em->wm = p->wiebe_m;
	em->wm_int = p->wiebe_m == floor(p->wiebe_m) && p->wiebe_m >= 0.0 &&
	             p->wiebe_m <= 16.0 ? (int)p->wiebe_m : -1;
	em->wnorm = 1.0 / (1.0 - exp(-p->wiebe_a));
	/* no table (a geometry off the grid rule): piston_eval takes the
	 * exact path; with one, the mean of f2^2 comes with it */
	if (crank_table_build(&em->tab, &em->g, em->kappa, em->n) == 0)
		mean_f2sq = em->tab.mean_f2sq;
	else
		mean_f2sq = crank_mean_f2_squared(&em->g);
	em->i_base = p->inertia - em->n * em->mp * mean_f2sq;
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
	/* pow was two thirds of this function's cost; the usual m is whole */
	if (em->wm_int >= 0) {
		ym = 1.0;
		for (int k = 0; k < em->wm_int; k++)
			ym *= y;
	} else {
		ym = pow(y, em->wm);
	}
	return em->wnorm * em->wa * (em->wm + 1.0) / em->comb_dur * ym *
	       exp(-em->wa * ym * y);
}

void
piston_eval_exact(const engine_model *em, double phi, double omega,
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

/* dE/dt of burning cylinder i (Eq. 3.13 in E = P V^kappa), at its
 * interval k of the revolution, with the table's V^(kappa-1). */
static double
burn_rate(const engine_model *em, const ct_at *at, int i, int k,
          const cyl_state *c, double omega)
{
	const crank_table *t = &em->tab;
	/* the cylinder's angle in its cycle from the shaft's interval of
	 * [0, 4 pi): cyl_phase without its fmod */
	double th = (at->k2 + at->x) * t->h + em->offset[i], u, y;

	if (th >= CYCLE)
		th -= CYCLE;
	u = th - em->comb_start;
	if (u < 0.0)
		u += CYCLE;
	/* past the window (a step's stages reach beyond its end) nothing is
	 * released, as wiebe_slope would say: spare the interpolation */
	y = u / em->comb_dur;
	if (y <= 0.0 || y > 1.0)
		return 0.0;
	return (em->kappa - 1.0) * ct_interp_half(t, at, k, t->w[0], 3, 1.0) *
	       c->q_in * wiebe_slope(em, u) * omega;
}

/* The gas torque of the closed cylinders from the table, and with rates
 * set (a constant at each call site, so the loop is made twice, without
 * the tests of de) their dE/dt into de. */
static inline double
closed_torque(const engine_model *em, const ct_at *at, const cyl_state *cyl,
              const double *e, double *de, int rates, double omega)
{
	const crank_table *t = &em->tab;
	const ct_node *node = t->node;
	const int *off = t->off;
	int n = t->grid, ncyl = em->n;
	double tq = 0.0, p_atm = em->p_atm;

	for (int i = 0; i < ncyl; i++) {
		double pl[2];   /* V^-kappa, lever A_p f2 */
		int k;

		if (rates)
			de[i] = 0.0;
		if (!cyl[i].closed)
			continue;
		k = at->k + off[i];
		if (k >= n)
			k -= n;
		ct_interp_node(at, &node[k], pl);
		tq += pl[1] * (e[i] * pl[0] - p_atm);
		if (rates && cyl[i].burning)
			de[i] = burn_rate(em, at, i, k, &cyl[i], omega);
	}
	return tq;
}

/* Today's formulas traded for the table when the engine has one: the
 * shaft's interval and weights once, then for a closed cylinder one paired
 * interpolation, V^-kappa and the lever, at its own interval (its offset
 * is a whole number of intervals); an open one costs nothing, its mass
 * terms being in the tabulated sums. */
void
piston_eval(const engine_model *em, double phi, double omega,
            const cyl_state *cyl, const double *e, double *de,
            double *torque, double *inertia)
{
	ct_at at;
	double tq, s23[2];

	if (em->tab.grid == 0) {
		piston_eval_exact(em, phi, omega, cyl, e, de, torque, inertia);
		return;
	}
	ct_locate(&em->tab, phi, &at);
	if (de)
		tq = closed_torque(em, &at, cyl, e, de, 1, omega);
	else
		tq = closed_torque(em, &at, cyl, e, NULL, 0, omega);
	ct_sums(&em->tab, &at, s23);   /* sum f2^2, sum f2 f3 */
	*torque = tq - em->mp * s23[1] * omega * omega;
	*inertia = em->i_base + em->mp * s23[0];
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
