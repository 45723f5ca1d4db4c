/*
 * step_span.c - steps in time or in crank angle, and their dense output
 * read back as (time, state).
 *
 * A step in crank angle integrates z = y with time in the angle's slot,
 * dz/dphi = f(t, y) / omega and dt/dphi = 1 / omega.  It is the same
 * model and the same Dormand-Prince pair; only the independent variable
 * differs, so its error estimate measures the same state error.  The one
 * new component is time, counted from the step's start: its allowance is
 * the angle's, turned into time at the speed of the start, plus the
 * relative tolerance of the time the step takes.  (Time since the run
 * began would give it rtol times several seconds: a phase error of a
 * tenth of a degree a step, which the speed's ripple turns into a speed
 * error five times today's.)
 */
#include "sim/step_span.h"
#include "sim/illinois.h"

#include <math.h>
#include <string.h>

#define TIME_EPS 1e-12   /* s: the stepper's own (stepper.c) */

void
span_of_time_step(step_span *sp, const as_sim *s, double h,
                  const double *y1, const double *f1, const rk_stages *k)
{
	sp->in_angle = 0;
	sp->t0 = s->t;
	sp->h = h;
	sp->phi0 = s->y[Y_PHI];
	sp->dphi = y1[Y_PHI] - s->y[Y_PHI];
	rk_poly_init(&sp->poly, s->ny, h, s->y, s->f, y1, f1, k);
}

/* dz/dphi: the model's right-hand side per radian of shaft travel. */
static int
rhs_in_angle(void *ctx, double phi, const double *z, double *dz)
{
	as_sim *s = ctx;
	double y[RK_MAX_DIM], f[RK_MAX_DIM], per_rad;

	if (!(z[Y_OMEGA] > 0.0))
		return -1;   /* the shaft would stand or turn back: no angle
		                step can pass that */
	memcpy(y, z, (size_t)s->ny * sizeof y[0]);
	y[Y_PHI] = phi;
	if (sim_rhs(s, s->t + z[Y_PHI], y, f) != 0)
		return -1;
	per_rad = 1.0 / z[Y_OMEGA];
	for (int i = 0; i < s->ny; i++)
		dz[i] = f[i] * per_rad;
	dz[Y_PHI] = per_rad;
	return 0;
}

double
angle_step(as_sim *s, double target, double *y1, double *f1,
           step_span *sp)
{
	double z0[RK_MAX_DIM], dz0[RK_MAX_DIM], z1[RK_MAX_DIM], dz1[RK_MAX_DIM];
	double atol[RK_MAX_DIM], w0 = s->y[Y_OMEGA], phi0 = s->y[Y_PHI];
	double dphi = target - phi0, err;
	rk_tol tol = { s->p.rtol, atol };
	rk_stages k;
	int n = s->ny;

	if (!(w0 > 0.0) || !(dphi > 0.0))
		return -1.0;
	memcpy(z0, s->y, (size_t)n * sizeof z0[0]);
	memcpy(atol, s->atol, (size_t)n * sizeof atol[0]);
	z0[Y_PHI] = 0.0;
	atol[Y_PHI] = s->atol[Y_PHI] / w0;
	for (int i = 0; i < n; i++)
		dz0[i] = s->f[i] / w0;
	dz0[Y_PHI] = 1.0 / w0;
	err = rk_step(rhs_in_angle, s, n, phi0, z0, dz0, dphi, &tol, z1, dz1,
	              &k);
	if (err < 0.0 || err > 1.0)
		return err;
	sp->in_angle = 1;
	sp->t0 = s->t;
	sp->h = z1[Y_PHI];
	sp->phi0 = phi0;
	sp->dphi = dphi;
	rk_poly_init(&sp->poly, n, dphi, z0, dz0, z1, dz1, &k);
	memcpy(y1, z1, (size_t)n * sizeof y1[0]);
	y1[Y_PHI] = target;
	for (int i = 0; i < n; i++)
		f1[i] = dz1[i] * z1[Y_OMEGA];
	f1[Y_PHI] = z1[Y_OMEGA];
	return err;
}

void
span_state(const step_span *sp, double th, double *t, double *y)
{
	rk_poly_eval(&sp->poly, th, y);
	if (sp->in_angle) {
		*t = sp->t0 + y[Y_PHI];
		y[Y_PHI] = sp->phi0 + th * sp->dphi;
	} else {
		*t = sp->t0 + th * sp->h;
	}
}

double
span_elapsed(const step_span *sp, double th)
{
	return sp->in_angle ? rk_poly_at(&sp->poly, Y_PHI, th) : th * sp->h;
}

/* The fraction at time t of a step from t0 over h, in time or (in_angle)
 * in crank angle with the time since t0 in slot tslot of p. */
static double
fraction_at(int in_angle, double t0, double h, const rk_poly *p, int tslot,
            double t)
{
	double th;
	illinois il;

	if (!(h > 0.0))
		return 1.0;
	th = (t - t0) / h;
	if (!(th > 0.0))
		return 0.0;
	if (th >= 1.0)
		return 1.0;
	if (!in_angle)
		return th;
	/* time rises with the angle (the shaft turns forward all through):
	 * Illinois steps on the time polynomial (which holds the time since
	 * the start), from the linear guess */
	t -= t0;
	illinois_init(&il, 0.0, -t, 1.0, h - t);
	for (int it = 0; it < 60 && il.b - il.a > 1e-15; it++) {
		double gc = rk_poly_at(p, tslot, th) - t;

		if (gc == 0.0 || fabs(gc) <= 1e-14 * (fabs(t) + 1.0))
			return th;
		illinois_keep(&il, th, gc);
		th = illinois_guess(&il);
	}
	return th;
}

double
span_fraction_at(const step_span *sp, double t)
{
	return fraction_at(sp->in_angle, sp->t0, sp->h, &sp->poly, Y_PHI, t);
}

/* The kept slots: the time since the start (a step in angle), the
 * bottle's air, the starter's. */
enum { KEEP_T, KEEP_MASS, KEEP_AIR };

void
span_keep(const step_span *sp, step_keep *k)
{
	static const int from[3] = { Y_PHI, Y_MASS, Y_AIR };

	k->valid = 1;
	k->in_angle = sp->in_angle;
	k->t0 = sp->t0;
	k->h = sp->h;
	k->poly.n = 3;
	for (int j = 0; j < 3; j++) {
		int i = from[j];
		k->poly.y0[j] = sp->poly.y0[i];
		k->poly.r2[j] = sp->poly.r2[i];
		k->poly.r3[j] = sp->poly.r3[i];
		k->poly.r4[j] = sp->poly.r4[i];
		k->poly.r5[j] = sp->poly.r5[i];
	}
}

int
sim_probe(const as_sim *s, double t, double *mass, double *air)
{
	const step_keep *k = &s->kept;
	double th;

	if (fabs(t - s->t) <= TIME_EPS) {
		*mass = s->y[Y_MASS];
		*air = s->y[Y_AIR];
		return 0;
	}
	if (!k->valid || !(t >= k->t0 - TIME_EPS && t <= s->t + TIME_EPS))
		return -1;
	th = fraction_at(k->in_angle, k->t0, k->h, &k->poly, KEEP_T, t);
	*mass = rk_poly_at(&k->poly, KEEP_MASS, th);
	*air = rk_poly_at(&k->poly, KEEP_AIR, th);
	return 0;
}
