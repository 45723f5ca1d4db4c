/*
 * allocation.c - inverse of the starter torque table in pressure.
 */
#include "control/allocation.h"

#include <math.h>

double
alloc_pressure(const as_catalogue *c, double tau, double w)
{
	int np = c->n_pressure;
	double p_lo = 0.0, t_lo = 0.0, slope;

	if (!(tau > 0.0))
		return 0.0;
	for (int i = 0; i < np; i++) {
		double p_hi = c->pressure[i], t_hi = cat_torque(c, w, p_hi);

		if (t_hi >= tau && t_hi > t_lo)
			return p_lo + (tau - t_lo) * (p_hi - p_lo) / (t_hi - t_lo);
		p_lo = p_hi;
		t_lo = t_hi;
	}
	slope = (t_lo - cat_torque(c, w, c->pressure[np - 2])) /
	        (c->pressure[np - 1] - c->pressure[np - 2]);
	if (!(slope > 0.0))
		return INFINITY;
	return p_lo + (tau - t_lo) / slope;
}

double
alloc_setpoint(const as_catalogue *c, double tau, double w, double q,
               double p2)
{
	double u = q * alloc_pressure(c, tau, w);   /* Eq. 7.1 */

	if (!(u < p2))                              /* Eq. 6.7 */
		u = p2;
	return u > 0.0 ? u : 0.0;
}
