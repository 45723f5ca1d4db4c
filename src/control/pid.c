/*
 * pid.c - discrete PID with limited derivative (Eq. 6.31) and
 * conditional-integration anti-windup.
 *
 * Anti-windup by conditional integration (clamping): the integral is held
 * while the output is beyond a limit and the error would push it further.
 * Chosen over back-calculation because the limit is known exactly at each
 * sample (the torque the starter gives at the pipe pressure P2, Eq. 6.7),
 * it adds no tuning constant (back-calculation needs a tracking time), and
 * the thesis's overshoot comes from the long saturated run-up (Sections
 * 6.8.3, 7.2.3): holding the integral there removes exactly that.
 */
#include "control/pid.h"

#include <string.h>

void
pid_init(pid *c, double kp, double kd, double ki, double alpha, double t,
         int anti_windup)
{
	memset(c, 0, sizeof *c);
	c->kp = kp;
	c->kd = kd;
	c->ki = ki;
	c->alpha = alpha;
	c->t = t;
	c->anti_windup = anti_windup;
}

double
pid_sample(pid *c, double e, double lo, double hi)
{
	double de = c->primed ? e - c->e_prev : 0.0;
	double u, step;

	/* backward Euler of alpha dD/dt + D = Kd de/dt */
	c->d = (c->alpha * c->d + c->kd * de) / (c->alpha + c->t);
	u = -(c->kp * e + c->d + c->integral);
	step = c->ki * e * c->t;
	/* -step is the change the integral makes to u */
	if (!c->anti_windup || !((u >= hi && -step > 0.0) ||
	                         (u <= lo && -step < 0.0)))
		c->integral += step;
	c->e_prev = e;
	c->primed = 1;
	c->u = u;
	return u;
}
