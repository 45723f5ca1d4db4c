/*
 * sensitivity_shape.c - is a measure smooth over a parameter's range?
 * A tornado's bar is a slope only where the measure moves smoothly from
 * one end to the other: an ignition landing on another stroke makes the
 * air used jump, and a bar drawn from two ends of a jump says nothing of
 * the parameter.  This file judges the points one_param evaluated.
 */
#include "airstart/sensitivity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SHAPE_JUMP_RATIO 4.0    /* a step this many times the others' mean */
#define SHAPE_FIT_FRACTION 0.25 /* a parabola missing by this much of the
                                   range is not one */

int
as_sens_same_printed(double a, double b)
{
	char x[32], y[32];

	if (isnan(a) || isnan(b))
		return isnan(a) && isnan(b);
	snprintf(x, sizeof x, "%.6g", a);
	snprintf(y, sizeof y, "%.6g", b);
	return strcmp(x, y) == 0;
}

/* The largest miss of the least-squares parabola through m[0..n) at
 * t = 0 .. n-1 (all finite): the normal equations of 1, t, t^2 solved by
 * Cramer's rule, t centred so they are well conditioned. */
static double
parabola_miss(const double *m, int n)
{
	double s[5] = { 0 }, b[3] = { 0 }, c = (n - 1) / 2.0, det, q[3];
	double miss = 0.0;

	for (int j = 0; j < n; j++) {
		double t = j - c, p = 1.0;

		for (int e = 0; e < 5; e++, p *= t)
			s[e] += p;
		b[0] += m[j];
		b[1] += m[j] * t;
		b[2] += m[j] * t * t;
	}
	/* [s0 s1 s2; s1 s2 s3; s2 s3 s4] q = b */
	det = s[0] * (s[2] * s[4] - s[3] * s[3]) -
	      s[1] * (s[1] * s[4] - s[3] * s[2]) +
	      s[2] * (s[1] * s[3] - s[2] * s[2]);
	if (det == 0.0)
		return 0.0;
	q[0] = (b[0] * (s[2] * s[4] - s[3] * s[3]) -
	        s[1] * (b[1] * s[4] - s[3] * b[2]) +
	        s[2] * (b[1] * s[3] - s[2] * b[2])) / det;
	q[1] = (s[0] * (b[1] * s[4] - b[2] * s[3]) -
	        b[0] * (s[1] * s[4] - s[3] * s[2]) +
	        s[2] * (s[1] * b[2] - b[1] * s[2])) / det;
	q[2] = (s[0] * (s[2] * b[2] - s[3] * b[1]) -
	        s[1] * (s[1] * b[2] - b[1] * s[2]) +
	        b[0] * (s[1] * s[3] - s[2] * s[2])) / det;
	for (int j = 0; j < n; j++) {
		double t = j - c, e = fabs(m[j] - (q[0] + q[1] * t + q[2] * t * t));

		miss = e > miss ? e : miss;
	}
	return miss;
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

/* The steps more than SHAPE_JUMP_RATIO times the median step (the
 * largest AS_SENS_JUMPS, in order along the range) into at; their count.  The median, not the mean: two jumps in
 * eight steps must not hide each other. */
static int
shape_jumps(const double *m, int n, int *at)
{
	double d[AS_SENS_PTS], sorted[AS_SENS_PTS], med;
	int steps = n - 1, k = 0;

	if (steps < 3 || steps > AS_SENS_PTS)
		return 0;
	for (int j = 0; j < steps; j++)
		sorted[j] = d[j] = fabs(m[j + 1] - m[j]);
	qsort(sorted, (size_t)steps, sizeof sorted[0], cmp_double);
	med = steps % 2 ? sorted[steps / 2] :
	      (sorted[steps / 2 - 1] + sorted[steps / 2]) / 2.0;
	for (;;) {
		int best = -1;

		for (int j = 0; j < steps; j++)
			if (d[j] > SHAPE_JUMP_RATIO * med &&
			    !as_sens_same_printed(m[j], m[j + 1]) &&
			    (best < 0 || d[j] > d[best]))
				best = j;
		if (best < 0 || k == AS_SENS_JUMPS) {
			/* the largest kept, told in order along the range */
			for (int a = 1; a < k; a++)
				for (int b = a; b > 0 && at[b - 1] > at[b]; b--) {
					int t = at[b];

					at[b] = at[b - 1];
					at[b - 1] = t;
				}
			return k;
		}
		at[k++] = best;
		d[best] = 0.0;
	}
}

int
as_sens_shape(const double *m, int n, as_sens_row *r, int *at)
{
	double lo = INFINITY, hi = -INFINITY;
	int finite = 0, up = 0, down = 0;

	r->smooth = r->monotone = 1;
	r->jump = r->njump = 0;
	r->shape[0] = '\0';
	for (int j = 0; j < n; j++)
		if (isfinite(m[j])) {
			finite++;
			lo = m[j] < lo ? m[j] : lo;
			hi = m[j] > hi ? m[j] : hi;
		}
	if (finite < n) {
		r->smooth = r->monotone = 0;
		snprintf(r->shape, sizeof r->shape, "is not reached at %d of the "
		         "%d points", n - finite, n);
		return 0;
	}
	if (as_sens_same_printed(lo, hi))
		return 0;             /* no change to be printed: flat */
	for (int j = 0; j + 1 < n; j++)
		/* a step too small to print is neither way */
		if (!as_sens_same_printed(m[j], m[j + 1]))
			up |= m[j + 1] > m[j], down |= m[j + 1] < m[j];
	r->monotone = !(up && down);
	r->njump = shape_jumps(m, n, at);
	if (r->njump > 0) {
		r->smooth = 0;
		r->jump = 1;
		snprintf(r->shape, sizeof r->shape, "jumps");
		return r->njump;
	}
	if (n > 3 && parabola_miss(m, n) > SHAPE_FIT_FRACTION * (hi - lo)) {
		r->smooth = 0;
		snprintf(r->shape, sizeof r->shape, "is neither a line nor a "
		         "parabola over the range (it %s)",
		         r->monotone ? "bends sharply" : "zigzags");
	}
	return 0;
}
