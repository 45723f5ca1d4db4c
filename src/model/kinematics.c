/*
 * kinematics.c - crank and connecting-rod geometry of one cylinder.
 *
 * Written in sin/cos of the crank angle: with s = sin(phi), c = cos(phi),
 * sin(2 phi) = 2 s c, cos(2 phi) = c^2 - s^2 and S = sqrt(1 - lambda^2 s^2),
 *   x  = r [1 - c + (1 - S) / lambda]                        (Eq. 3.5)
 *   f2 = r [s + lambda s c / S]                               (Eq. 3.6)
 *   f3 = r [c + lambda (c^2 - s^2) / S + lambda^3 s^2 c^2 / S^3]  (Eq. 3.7)
 *   V  = Vc + A_p x          (Eq. 3.16, since Vd / (2 r) = A_p)
 * and, for the crank-angle tables (crank_table.c), two more derivatives
 * with q = c^2 - s^2:
 *   f4 = r [-s - 4 lambda s c / S + 3 lambda^3 s c q / S^3
 *           + 3 lambda^5 s^3 c^3 / S^5]
 *   f5 = r [-c - 4 lambda q / S + lambda^3 (3 q^2 - 16 s^2 c^2) / S^3
 *           + 18 lambda^5 s^2 c^2 q / S^5 + 15 lambda^7 s^4 c^4 / S^7]
 * (each the derivative of the one before, using dS/dphi = -lambda^2 s c/S).
 */
#include "model/kinematics.h"

#include <math.h>

void
crank_geom_init(crank_geom *g, const as_params *p)
{
	g->r = p->stroke / 2.0;
	g->lambda = p->rod_ratio;
	g->inv_lambda = 1.0 / p->rod_ratio;
	g->area = M_PI / 4.0 * p->bore * p->bore;
	g->vd = g->area * p->stroke;
	g->vc = g->vd / (p->compression_ratio - 1.0);
}

void
crank_eval(const crank_geom *g, double s, double c, crank_point *out)
{
	double l = g->lambda;
	double S = sqrt(1.0 - l * l * s * s), iS = 1.0 / S;  /* one division */
	double sc = s * c;

	out->x = g->r * (1.0 - c + (1.0 - S) * g->inv_lambda);
	out->f2 = g->r * (s + l * sc * iS);
	out->f3 = g->r * (c + l * (c * c - s * s) * iS
	                  + l * l * l * sc * sc * iS * iS * iS);
	out->volume = g->vc + g->area * out->x;
}

void
crank_eval_higher(const crank_geom *g, double s, double c, double *f4,
                  double *f5)
{
	double l = g->lambda, l2 = l * l, l3 = l2 * l, l5 = l3 * l2;
	double iS = 1.0 / sqrt(1.0 - l2 * s * s), iS2 = iS * iS;
	double iS3 = iS2 * iS, iS5 = iS3 * iS2, iS7 = iS5 * iS2;
	double sc = s * c, q = c * c - s * s, sc2 = sc * sc;

	*f4 = g->r * (-s - 4.0 * l * sc * iS + 3.0 * l3 * sc * q * iS3
	              + 3.0 * l5 * sc2 * sc * iS5);
	*f5 = g->r * (-c - 4.0 * l * q * iS
	              + l3 * (3.0 * q * q - 16.0 * sc2) * iS3
	              + 18.0 * l5 * sc2 * q * iS5 + 15.0 * l5 * l2 * sc2 * sc2 * iS7);
}

void
crank_eval_angle(const crank_geom *g, double phi, crank_point *out)
{
	crank_eval(g, sin(phi), cos(phi), out);
}

/* The trapezoidal rule over one period: f2^2 is smooth and periodic, for
 * which it converges faster than any power of the panel width. */
double
crank_mean_f2_squared(const crank_geom *g)
{
	const int n = 720;
	double sum = 0.0;
	crank_point pt;

	for (int i = 0; i < n; i++) {
		crank_eval_angle(g, 2.0 * M_PI * i / n, &pt);
		sum += pt.f2 * pt.f2;
	}
	return sum / n;
}
