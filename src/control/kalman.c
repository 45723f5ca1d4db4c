/*
 * kalman.c - two-state (speed, acceleration) Kalman filter.
 */
#include "control/kalman.h"

#include <string.h>

void
kalman_init(kalman *k, double t, double a, double sigma, double b)
{
	memset(k, 0, sizeof *k);
	k->t = t;
	k->r = 0.5 * a * a + sigma * sigma;
	if (k->r < 1e-9)
		k->r = 1e-9;
	k->q = b * b * b * b * k->r * t;
}

double
kalman_step(kalman *k, double y)
{
	double t = k->t, p00, p01, p11, s, g0, g1, inn;

	if (!k->primed) {
		k->x[0] = y;
		k->x[1] = 0.0;
		k->p[0][0] = k->r;
		k->p[0][1] = k->p[1][0] = 0.0;
		k->p[1][1] = k->r / (t * t);
		k->primed = 1;
		return y;
	}
	/* predict */
	k->x[0] += t * k->x[1];
	p00 = k->p[0][0] + 2.0 * t * k->p[0][1] + t * t * k->p[1][1] +
	      k->q * t * t * t / 3.0;
	p01 = k->p[0][1] + t * k->p[1][1] + k->q * t * t / 2.0;
	p11 = k->p[1][1] + k->q * t;
	/* update with the speed measurement */
	s = p00 + k->r;
	g0 = p00 / s;
	g1 = p01 / s;
	inn = y - k->x[0];
	k->x[0] += g0 * inn;
	k->x[1] += g1 * inn;
	k->p[0][0] = (1.0 - g0) * p00;
	k->p[0][1] = k->p[1][0] = (1.0 - g0) * p01;
	k->p[1][1] = p11 - g1 * p01;
	return k->x[0];
}
