/*
 * exhaust.c - purge volume, manifold mixing and the fuel of one charge.
 */
#include "model/exhaust.h"

#include <math.h>

static double
swept_total(const as_params *p)
{
	return M_PI / 4.0 * p->bore * p->bore * p->stroke * p->cylinders;
}

double
exhaust_pumped(const as_params *p, double revs)
{
	return revs * 0.5 * swept_total(p);
}

double
exhaust_purge_angle(const as_params *p)
{
	return 2.0 * M_PI * p->purge_factor * p->exhaust_volume /
	       (0.5 * swept_total(p));
}

double
exhaust_purge_fraction(const as_params *p, double revs)
{
	double need = p->purge_factor * p->exhaust_volume;

	return need > 0.0 ? exhaust_pumped(p, revs) / need : 1.0;
}

double
exhaust_mix(double c, double y, double v_in, double v_ex)
{
	return y + (c - y) * exp(-v_in / v_ex);
}

double
fuel_charge(const as_params *p, double rack, double omega)
{
	/* below 1 rad/s no charge is drawn at a meaningful rate; the floor
	 * only guards the division, fuel-on needs far more speed */
	double w = omega > 1.0 ? omega : 1.0;

	return p->fuel_k * rack * 4.0 * M_PI / (p->cylinders * w);
}
