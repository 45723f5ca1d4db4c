/*
 * smc.c - continuous sliding-mode control, Eqs. 6.13, 6.35, 6.40, 6.45.
 */
#include "control/smc.h"

#include <math.h>

/* 1 / (1 + exp(x)) without overflow for large x */
static double
logistic_neg(double x)
{
	return x > 700.0 ? 0.0 : 1.0 / (1.0 + exp(x));
}

double
smc_rho2(const smc_gains *g, double phi, double phi_p)
{
	double start = 1.5 * logistic_neg(-6.0 * (phi - 0.4)) +
	               0.4 * logistic_neg(2.0 * (phi - 1.5 * M_PI)) - 0.4;

	return g->piston_amp * start +
	       g->comb_amp * logistic_neg(-6.0 * (phi - phi_p));
}

double
smc_torque(const smc_gains *g, double e, double rho1, double rho2)
{
	double sigma = rho1 + rho2;                          /* Eq. 6.40 */
	double psi = (1.0 + g->eps1) * tanh(e / g->eps2);    /* Eq. 6.45 */

	return -g->inertia * g->l * e - (g->inertia * g->k + sigma) * psi;
}
