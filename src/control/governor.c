/*
 * governor.c - PI speed governor with conditional integration.
 */
#include "control/governor.h"

#include <string.h>

void
governor_init(governor *g)
{
	memset(g, 0, sizeof *g);
}

void
governor_enable(governor *g, double t)
{
	g->active = 1;
	g->integral = 0.0;
	g->t_last = t;
}

double
governor_sample(governor *g, const as_params *p, double t, double omega)
{
	double e = p->gov_speed - omega;
	double dt = t - g->t_last;
	double z;

	if (!g->active) {
		g->rack = 0.0;
		return 0.0;
	}
	z = p->gov_kp * e + g->integral;
	/* integrate unless that would push further into a stop */
	if (!((z >= p->rack_max && e > 0.0) || (z <= 0.0 && e < 0.0)))
		g->integral += p->gov_ki * e * dt;
	g->t_last = t;
	z = p->gov_kp * e + g->integral;
	if (z > p->rack_max)
		z = p->rack_max;
	if (z < 0.0)
		z = 0.0;
	g->rack = z;
	return z;
}
