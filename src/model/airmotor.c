/*
 * airmotor.c - the geared air motor's torque and air flow (airmotor.h).
 */
#include "model/airmotor.h"

#include <math.h>

double
airmotor_density(const as_airmotor *m, double p)
{
	return (p + m->p_atm) / (m->gas_constant * m->inlet_temp);
}

double
airmotor_leak(const as_airmotor *m, double p)
{
	/* an orifice of fixed area: mdot ~ sqrt(rho dp), taken at p_ref */
	double ref = airmotor_density(m, m->p_ref) * m->p_ref;

	if (!(p > 0.0))
		return 0.0;
	return m->leak_ref * sqrt(airmotor_density(m, p) * p / ref);
}

double
airmotor_stall_torque(const as_airmotor *m, double p)
{
	if (!(p > 0.0))
		return 0.0;
	return m->torque_ref * p / m->p_ref;
}

double
airmotor_free_speed(const as_airmotor *m, double p)
{
	return p > 0.0 ? m->free_ref * pow(p / m->p_ref, m->free_exp) : 0.0;
}

double
airmotor_governor(const as_airmotor *m, double w)
{
	if (w <= m->gov_start)
		return 1.0;
	if (w >= m->gov_end)
		return 0.0;
	return (m->gov_end - w) / (m->gov_end - m->gov_start);
}

double
airmotor_run_speed(const as_airmotor *m, double p)
{
	double lo, hi;

	if (airmotor_free_speed(m, p) <= m->gov_start)
		return airmotor_free_speed(m, p);
	/* w - free(p g(w)) rises with w from below zero at gov_start to
	 * gov_end at gov_end: one root, found by bisection */
	lo = m->gov_start;
	hi = m->gov_end;
	for (int i = 0; i < 80; i++) {
		double mid = 0.5 * (lo + hi);
		if (mid < airmotor_free_speed(m, p * airmotor_governor(m, mid)))
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

void
airmotor_eval(const as_airmotor *m, double w, double p, double *torque,
              double *flow)
{
	double run = airmotor_run_speed(m, p);
	double wm = w < run ? w : run;   /* the clutch overruns above */
	double pe = p * airmotor_governor(m, wm);
	double wf = airmotor_free_speed(m, pe);

	if (wm < 0.0)
		wm = 0.0;
	*torque = 0.0;
	if (pe > 0.0 && wm < wf)
		*torque = airmotor_stall_torque(m, pe) * (1.0 - wm / wf);
	*flow = pe > 0.0 ? airmotor_density(m, pe) * m->displacement * wm +
	                   airmotor_leak(m, pe) : 0.0;
}

void
airmotor_fill(const as_airmotor *m, const double *speeds, int ns,
              const double *pressures, int np, as_catalogue *c)
{
	c->n_speed = ns;
	c->n_pressure = np;
	for (int is = 0; is < ns; is++)
		c->speed[is] = speeds[is];
	for (int ip = 0; ip < np; ip++) {
		c->pressure[ip] = pressures[ip];
		for (int is = 0; is < ns; is++)
			airmotor_eval(m, speeds[is], pressures[ip],
			              &c->torque[ip * ns + is], &c->flow[ip * ns + is]);
	}
}
