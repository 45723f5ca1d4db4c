/*
 * friction.c - steady-velocity friction of the whole engine (Eq. 3.42).
 *
 * The static term is the break-away torque: at zero speed the expression
 * gives exactly tau_s, so stiction (handled by the engine's stuck mode) and
 * sliding friction meet without a jump.
 */
#include "model/friction.h"

#include <math.h>

/* The speed-independent part: tc + (ts - tc) exp(-(|w|/ws)^delta). */
static double
dry_part(const as_params *p, double omega)
{
	double ts = p->f_static * p->f_static_scale;
	double tc = p->f_coulomb * p->f_coulomb_scale;
	double ws = p->f_stribeck * p->f_stribeck_scale;
	double u, stribeck;

	/* friction.stribeck_scale 0 is the limit ws -> 0: the static torque
	 * at rest only, Coulomb friction at any speed (0/0 would be nan) */
	if (ws <= 0.0)
		return omega == 0.0 ? ts : tc;
	u = fabs(omega) / ws;
	/* delta = 2 is the thesis's choice; spare pow() its cost there */
	stribeck = exp(p->f_delta == 2.0 ? -u * u : -pow(u, p->f_delta));

	return tc + (ts - tc) * stribeck;
}

double
friction_torque(const as_params *p, double omega)
{
	double fv = p->f_viscous * p->f_viscous_scale;

	return p->f_scale * (dry_part(p, omega) + fv * fabs(omega));
}

double
friction_sliding(const as_params *p, double omega, int dir)
{
	double fv = p->f_viscous * p->f_viscous_scale;

	return p->f_scale * (dir * dry_part(p, omega) + fv * omega);
}

double
friction_breakaway(const as_params *p)
{
	return friction_torque(p, 0.0);
}
