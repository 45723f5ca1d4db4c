/*
 * actuator.c - delayed, rate-limited actuator.
 */
#include "model/actuator.h"

#include <math.h>
#include <string.h>

/* A time within this of a kink counts as at the kink: the engine lands on
 * kinks by computing h = t_kink - t, which rounds. */
#define TIME_EPS 1e-12

void
actuator_init(actuator *a, double value, double up_rate, double down_rate,
              double delay)
{
	memset(a, 0, sizeof *a);
	a->xs = value;
	a->target = value;
	a->up_rate = up_rate;
	a->down_rate = down_rate;
	a->delay = delay;
}

void
actuator_command(actuator *a, double t, double target)
{
	if (a->npend == ACT_MAX_PENDING) {
		memmove(a->pend_t, a->pend_t + 1, (ACT_MAX_PENDING - 1) * sizeof(double));
		memmove(a->pend_x, a->pend_x + 1, (ACT_MAX_PENDING - 1) * sizeof(double));
		a->npend--;
	}
	a->pend_t[a->npend] = t + a->delay;
	a->pend_x[a->npend] = target;
	a->npend++;
}

static double
arrival(const actuator *a)
{
	double d = a->target - a->xs;

	if (d == 0.0)
		return a->ts;
	return a->ts + fabs(d) / (d > 0.0 ? a->up_rate : a->down_rate);
}

double
actuator_value(const actuator *a, double t)
{
	double d = a->target - a->xs, dt = t - a->ts, x;

	if (d == 0.0 || dt <= 0.0)
		return a->xs;
	x = a->xs + (d > 0.0 ? a->up_rate : -a->down_rate) * dt;
	return d > 0.0 ? fmin(x, a->target) : fmax(x, a->target);
}

double
actuator_next_time(const actuator *a, double t)
{
	double next = INFINITY, arr = arrival(a);

	if (arr > t + TIME_EPS)
		next = arr;
	if (a->npend > 0 && a->pend_t[0] > t + TIME_EPS && a->pend_t[0] < next)
		next = a->pend_t[0];
	return next;
}

int
actuator_update(actuator *a, double t)
{
	double arr = arrival(a);
	int was_moving = a->target != a->xs;
	int ended = was_moving && fabs(arr - t) <= TIME_EPS * fmax(1.0, t);

	if (was_moving && arr <= t + TIME_EPS) {
		a->xs = a->target;   /* land exactly on the stop */
		a->ts = t;
	}
	while (a->npend > 0 && a->pend_t[0] <= t + TIME_EPS) {
		double now = actuator_value(a, t);

		a->xs = now;
		a->ts = t;
		a->target = a->pend_x[0];
		/* only the commands still pending move up */
		memmove(a->pend_t, a->pend_t + 1, (size_t)(a->npend - 1) * sizeof(double));
		memmove(a->pend_x, a->pend_x + 1, (size_t)(a->npend - 1) * sizeof(double));
		a->npend--;
	}
	return ended && a->xs == a->target;
}

int
actuator_busy(const actuator *a, double t)
{
	return a->npend > 0 || actuator_value(a, t) != a->target;
}
