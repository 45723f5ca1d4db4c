/*
 * plot.c - the figure's data: series and their points, the ranges they
 * span, and "nice" axis scales (ticks at 1, 2 or 5 times a power of ten,
 * the steps a reader counts in without effort).
 */
#include "plot/plot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void
plot_init(plot_fig *f, const char *title)
{
	memset(f, 0, sizeof *f);
	snprintf(f->title, sizeof f->title, "%s", title != NULL ? title : "");
}

void
plot_set_axis(plot_axis *a, const char *label, const char *unit)
{
	snprintf(a->label, sizeof a->label, "%s", label != NULL ? label : "");
	snprintf(a->unit, sizeof a->unit, "%s", unit != NULL ? unit : "");
}

int
plot_add_series(plot_fig *f, const char *name, int axis, int style)
{
	plot_series *s;

	if (f->nseries >= PLOT_MAX_SERIES)
		return -1;
	s = &f->s[f->nseries];
	memset(s, 0, sizeof *s);
	snprintf(s->name, sizeof s->name, "%s", name);
	s->axis = axis != 0;
	s->style = style;
	s->pal = f->nseries % PLOT_NCOLOURS;
	return f->nseries++;
}

void
plot_series_outcome(plot_fig *f, int k, int outcome)
{
	plot_series *s;

	if (k < 0 || k >= f->nseries)
		return;
	s = &f->s[k];
	s->outcome = outcome;
	if (outcome == PLOT_OUT_SUCCESS) {
		s->pal = PLOT_PAL_SUCCESS;
		if (s->style == PLOT_MARKS)
			s->mark = 'o';
	} else if (outcome == PLOT_OUT_FAILURE) {
		s->pal = PLOT_PAL_FAILURE;
		s->style = PLOT_MARKS;
		s->mark = 'X';
	}
}

int
plot_add_point(plot_fig *f, int k, double x, double y)
{
	plot_series *s;

	if (k < 0 || k >= f->nseries)
		return -1;
	if (!isfinite(x) || !isfinite(y))
		return 0;
	s = &f->s[k];
	if (s->n == s->cap) {
		int cap = s->cap ? s->cap * 2 : 64;
		double *nx = realloc(s->x, (size_t)cap * sizeof *nx);

		if (nx == NULL)
			return -1;
		s->x = nx;
		double *ny = realloc(s->y, (size_t)cap * sizeof *ny);
		if (ny == NULL)
			return -1;
		s->y = ny;
		s->cap = cap;
	}
	s->x[s->n] = x;
	s->y[s->n] = y;
	s->n++;
	return 0;
}

void
plot_free(plot_fig *f)
{
	for (int k = 0; k < f->nseries; k++) {
		free(f->s[k].x);
		free(f->s[k].y);
	}
	if (f->map != NULL) {
		free(f->map->x);
		free(f->map->y);
		free(f->map->v);
		free(f->map->fail);
		free(f->map);
	}
	memset(f, 0, sizeof *f);
}

void
plot_drop_empty(plot_fig *f)
{
	int n = 0, on[2] = { 0, 0 };

	if (plot_points(f) == 0)
		return;
	for (int k = 0; k < f->nseries; k++) {
		if (f->s[k].n == 0) {
			free(f->s[k].x);
			free(f->s[k].y);
			continue;
		}
		f->s[n++] = f->s[k];
		on[f->s[n - 1].axis] = 1;
	}
	f->nseries = n;
	if (!on[0] && on[1]) {
		f->y[0] = f->y[1];
		for (int k = 0; k < n; k++)
			f->s[k].axis = 0;
	}
	if (!on[1])
		memset(&f->y[1], 0, sizeof f->y[1]);
}

int
plot_legend_entries(const plot_fig *f)
{
	int n = 0;

	for (int k = 0; k < f->nseries; k++)
		n += f->s[k].name[0] != '\0';
	return n;
}

int
plot_points(const plot_fig *f)
{
	int n = 0;

	if (f->map != NULL)   /* a map's points: its cells with a value */
		for (int i = 0; i < f->map->nx * f->map->ny; i++)
			n += !isnan(f->map->v[i]) || f->map->fail[i];

	for (int k = 0; k < f->nseries; k++)
		n += f->s[k].n;
	return n;
}

int
plot_uses_right(const plot_fig *f)
{
	for (int k = 0; k < f->nseries; k++)
		if (f->s[k].axis == 1)
			return 1;
	return 0;
}

int
plot_range(const plot_fig *f, int axis, double *lo, double *hi)
{
	int any = 0;

	*lo = *hi = 0.0;
	for (int k = 0; k < f->nseries; k++) {
		const plot_series *s = &f->s[k];

		if (axis >= 0 && s->axis != axis)
			continue;
		for (int i = 0; i < s->n; i++) {
			double v = axis < 0 ? s->x[i] : s->y[i];

			if (!any || v < *lo)
				*lo = v;
			if (!any || v > *hi)
				*hi = v;
			any = 1;
		}
	}
	return any ? 0 : -1;
}

int
plot_add_cat(plot_fig *f, const char *name)
{
	if (f->ncat >= PLOT_MAX_CATS)
		return -1;
	snprintf(f->cat[f->ncat], sizeof f->cat[0], "%s", name);
	return f->ncat++;
}

int
plot_bar_range(const plot_fig *f, double *lo, double *hi)
{
	if (f->ncat <= 0)
		return -1;
	/* the centre is where every bar begins: always on the axis */
	if (plot_range(f, -1, lo, hi) != 0)
		*lo = *hi = f->centre;
	*lo = fmin(*lo, f->centre);
	*hi = fmax(*hi, f->centre);
	return 0;
}

/* The nice step for about `want' intervals over span: 1, 2 or 5 times a
 * power of ten, the smallest that gives no more than want. */
static double
plot_nice_step(double span, int want)
{
	double raw = span / want, p = pow(10.0, floor(log10(raw))), f = raw / p;

	if (f <= 1.0)
		return p;
	if (f <= 2.0)
		return 2.0 * p;
	if (f <= 5.0)
		return 5.0 * p;
	return 10.0 * p;
}

void
plot_nice_scale(double lo, double hi, int max_ticks, plot_scale *out)
{
	double step, a, b;
	int n, want;

	if (max_ticks < 2)
		max_ticks = 2;
	if (max_ticks > PLOT_MAX_TICKS)
		max_ticks = PLOT_MAX_TICKS;
	if (!isfinite(lo) || !isfinite(hi)) {
		lo = 0.0;
		hi = 1.0;
	}
	if (hi < lo) {
		double t = lo;
		lo = hi;
		hi = t;
	}
	/* a flat series still needs an axis with some height: one unit
	 * around it, or a tenth of its size */
	if (hi - lo < 1e-12 * (fabs(lo) + fabs(hi)) || hi == lo) {
		double d = fabs(lo) > 0.0 ? fabs(lo) * 0.1 : 1.0;
		lo -= d;
		hi += d;
	}
	/* fewer intervals until the ends, rounded out to the step, fit */
	for (want = max_ticks - 1; ; want--) {
		step = plot_nice_step(hi - lo, want > 0 ? want : 1);
		a = floor(lo / step + 1e-9) * step;
		b = ceil(hi / step - 1e-9) * step;
		n = (int)floor((b - a) / step + 0.5) + 1;
		if (n <= max_ticks || want <= 1)
			break;
	}
	while (n > max_ticks) {   /* only with want 1: double the step */
		step *= 2.0;
		a = floor(lo / step + 1e-9) * step;
		b = ceil(hi / step - 1e-9) * step;
		n = (int)floor((b - a) / step + 0.5) + 1;
	}
	out->lo = a;
	out->hi = b;
	out->step = step;
	out->n = n;
	for (int i = 0; i < n; i++) {
		double v = a + i * step;
		/* -0 and 1e-17 read as 0 */
		out->tick[i] = fabs(v) < step * 1e-9 ? 0.0 : v;
	}
}

void
plot_scale_whole(plot_scale *s)
{
	double lo, hi;

	if (s->step >= 1.0)
		return;
	lo = floor(s->lo + 1e-9);
	hi = ceil(s->hi - 1e-9);
	if (hi <= lo)
		hi = lo + 1.0;
	/* a step under 1 means few whole numbers in the range: every one
	 * fits as a tick; half a count beyond the ends keeps a mark on the
	 * first and the last whole on the canvas */
	s->lo = lo - 0.5;
	s->hi = hi + 0.5;
	s->step = 1.0;
	s->n = (int)(hi - lo) + 1;
	if (s->n > PLOT_MAX_TICKS)
		s->n = PLOT_MAX_TICKS;
	for (int i = 0; i < s->n; i++)
		s->tick[i] = lo + i;
}

void
plot_tick_label(double v, double step, char *buf, size_t len)
{
	int dec = 0;

	/* as many decimals as the step has, so 0.25 steps show 0.25, 0.5 */
	for (double s = step; dec < 6 && fabs(s - floor(s + 0.5)) > 1e-6 * s;
	     s *= 10.0)
		dec++;
	if (fabs(v) >= 1e6 || (fabs(v) > 0.0 && fabs(v) < 1e-4))
		snprintf(buf, len, "%.3g", v);
	else
		snprintf(buf, len, "%.*f", dec, v);
}
