/*
 * notch.c - cascaded notch filter (Eq. 6.15), Tustin with prewarping.
 *
 * Damping ratios: the thesis keeps the outer centres less damped than the
 * middle one for a steeper edge and less phase lag (Section 6.5).  The
 * notch depth of each section is zn/zd; the defaults (control.notch_*)
 * 0.03 / 0.5 and 0.03 / 0.3 give
 * -24 dB and -20 dB at the centres on their own, deeper with the
 * neighbouring sections, and the low-frequency lag 2 (zd - zn) / w_i per
 * section stays near the thesis's 0.1 s in all.
 */
#include "control/notch.h"

#include <complex.h>
#include <math.h>
#include <string.h>

int
notch_add(notch *f, double w0, double zn, double zd)
{
	double k, k2, w2, a0;
	biquad *q;

	if (f->n >= NOTCH_SECTIONS || !(w0 > 0.0) || !(w0 * f->t < M_PI))
		return -1;
	/* s = k (z - 1) / (z + 1) with k prewarped so that s = j w0 maps to
	 * z = exp(j w0 t) */
	k = w0 / tan(0.5 * w0 * f->t);
	k2 = k * k;
	w2 = w0 * w0;
	q = &f->sec[f->n];
	memset(q, 0, sizeof *q);
	a0 = k2 + 2.0 * zd * w0 * k + w2;
	q->b0 = (k2 + 2.0 * zn * w0 * k + w2) / a0;
	q->b1 = 2.0 * (w2 - k2) / a0;
	q->b2 = (k2 - 2.0 * zn * w0 * k + w2) / a0;
	q->a1 = 2.0 * (w2 - k2) / a0;
	q->a2 = (k2 - 2.0 * zd * w0 * k + w2) / a0;
	f->centre[f->n] = w0;
	f->n++;
	return 0;
}

void
notch_design(notch *f, int cylinders, double w_ref, double a, double t,
             const notch_damping *dmp)
{
	const double speed[NOTCH_SECTIONS] = { w_ref - a, w_ref, w_ref + a };
	const double zd[NOTCH_SECTIONS] = { dmp->zd_outer, dmp->zd_mid,
	                                    dmp->zd_outer };

	memset(f, 0, sizeof *f);
	f->t = t;
	for (int i = 0; i < NOTCH_SECTIONS; i++)
		notch_add(f, 0.5 * cylinders * speed[i], dmp->zn, zd[i]);  /* Eq. 6.16 */
}

static double
biquad_step(biquad *q, double x)
{
	double y = q->b0 * x + q->s1;

	q->s1 = q->b1 * x - q->a1 * y + q->s2;
	q->s2 = q->b2 * x - q->a2 * y;
	return y;
}

double
notch_step(notch *f, double x)
{
	if (!f->primed) {
		/* at rest on x: y = x with DC gain 1 */
		for (int i = 0; i < f->n; i++) {
			f->sec[i].s2 = (f->sec[i].b2 - f->sec[i].a2) * x;
			f->sec[i].s1 = (1.0 - f->sec[i].b0) * x;
		}
		f->primed = 1;
	}
	for (int i = 0; i < f->n; i++)
		x = biquad_step(&f->sec[i], x);
	return x;
}

double
notch_gain(const notch *f, double w)
{
	double complex z = cexp(I * w * f->t), h = 1.0;

	for (int i = 0; i < f->n; i++) {
		const biquad *q = &f->sec[i];
		double complex zi = 1.0 / z;
		h *= (q->b0 + q->b1 * zi + q->b2 * zi * zi) /
		     (1.0 + q->a1 * zi + q->a2 * zi * zi);
	}
	return cabs(h);
}
