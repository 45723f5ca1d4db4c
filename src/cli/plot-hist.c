/*
 * plot-hist.c - the distribution of a metric over the last sweep's
 * successful starts (a Monte Carlo's, most often): `plot hist METRIC' as
 * a histogram (starts per bin, bins on nice steps) and `plot cdf METRIC'
 * as the empirical distribution function (the fraction of the successful
 * starts at or below each value).  Failed starts have no place on a
 * value's axis: the legend counts them.
 */
#include "cli/plot-cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli/plot-store.h"

#define HIST_MAX_BINS 40
#define CDF_STEPS 2000

/* The metric's values over the successful starts, malloc'd; their count
 * in *n (0: none).  NULL when out of memory (reported). */
static double *
hist_values(cmd_ctx *ctx, int col, long *n)
{
	const plot_store *ps = ctx->plots;
	double *v = malloc((size_t)(ps->sw_rows > 0 ? ps->sw_rows : 1) *
	                   sizeof *v);

	*n = 0;
	if (v == NULL) {
		ctx_error(ctx, "plot: out of memory");
		return NULL;
	}
	for (long r = 0; r < ps->sw_rows; r++) {
		double x = ps->sw_val[r * ps->sw_cols + col];

		if (ps->sw_ok[r] && isfinite(x))
			v[(*n)++] = x;
	}
	return v;
}

/* What both pictures share: the metric, the axes, the failures' entry. */
static int
hist_begin(cmd_ctx *ctx, const plot_req *o, plot_fig *f, const char *kind,
           int *col)
{
	const plot_store *ps;

	if ((*col = plot_sweep_metric(ctx, o)) < 0)
		return CMD_ERROR;
	ps = ctx->plots;
	snprintf(f->title, sizeof f->title, "%s of %s over %ld successful "
	         "start%s", kind, ps->sw_name[*col],
	         ps->sw_rows - plot_sweep_failed(ps),
	         ps->sw_rows - plot_sweep_failed(ps) == 1 ? "" : "s");
	plot_set_axis(&f->x, ps->sw_name[*col], "");
	return CMD_OK;
}

int
plot_hist(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	long n, count[HIST_MAX_BINS] = { 0 };
	double *v, lo = INFINITY, hi = -INFINITY;
	plot_scale sc;
	int col, k, nb;

	if (hist_begin(ctx, o, f, "histogram", &col) != CMD_OK)
		return CMD_ERROR;
	if ((v = hist_values(ctx, col, &n)) == NULL)
		return CMD_ERROR;
	for (long i = 0; i < n; i++) {
		lo = fmin(lo, v[i]);
		hi = fmax(hi, v[i]);
	}
	/* about the square root of the starts in bins, on nice steps */
	nb = (int)ceil(sqrt((double)n));
	nb = nb < 5 ? 5 : nb > HIST_MAX_BINS - 1 ? HIST_MAX_BINS - 1 : nb;
	plot_nice_scale(lo, hi, nb + 1, &sc);
	nb = (int)floor((sc.hi - sc.lo) / sc.step + 0.5);
	if (nb < 1 || nb > HIST_MAX_BINS)
		nb = 1;
	for (long i = 0; i < n; i++) {
		int b = (int)floor((v[i] - sc.lo) / sc.step);

		count[b < 0 ? 0 : b >= nb ? nb - 1 : b]++;
	}
	free(v);
	plot_set_axis(&f->y[0], "starts", "");
	f->y[0].whole = 1;
	k = plot_add_series(f, "starts in the bin", 0, PLOT_LINE);
	f->s[k].fill = 1;
	/* the bars' outline: up and across each bin, down at the end */
	if (n > 0 && plot_add_point(f, k, sc.lo, 0) != 0)
		return ctx_error(ctx, "plot: out of memory");
	for (int b = 0; n > 0 && b < nb; b++) {
		/* each edge computed once, so neighbours meet exactly */
		double x0 = sc.lo + b * sc.step, x1 = sc.lo + (b + 1) * sc.step;

		if (plot_add_point(f, k, x0, (double)count[b]) != 0 ||
		    plot_add_point(f, k, x1, (double)count[b]) != 0)
			return ctx_error(ctx, "plot: out of memory");
	}
	if (n > 0 && plot_add_point(f, k, sc.lo + nb * sc.step, 0) != 0)
		return ctx_error(ctx, "plot: out of memory");
	plot_sweep_failures(f, ctx->plots);
	return CMD_OK;
}

static int
by_value(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

int
plot_cdf(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	long n;
	double *v, eps, below = 0.0, last = -INFINITY;
	int col, k;

	if (hist_begin(ctx, o, f, "distribution", &col) != CMD_OK)
		return CMD_ERROR;
	if ((v = hist_values(ctx, col, &n)) == NULL)
		return CMD_ERROR;
	qsort(v, (size_t)n, sizeof *v, by_value);
	plot_set_axis(&f->y[0], "fraction of the successful starts", "");
	k = plot_add_series(f, "at or below the value", 0, PLOT_LINE);
	/* a step up at each value (ties one step); past CDF_STEPS starts a
	 * step only where x has moved a 1/CDF_STEPS of the range, which no
	 * picture tells from every step and keeps a 10^5-start SVG small */
	eps = n > CDF_STEPS ? (v[n - 1] - v[0]) / CDF_STEPS : 0.0;
	for (long i = 0; i < n; i++) {
		double y = (double)(i + 1) / n;

		if (i + 1 < n && v[i + 1] - last <= eps)
			continue;
		if (plot_add_point(f, k, v[i], below) != 0 ||
		    plot_add_point(f, k, v[i], y) != 0) {
			free(v);
			return ctx_error(ctx, "plot: out of memory");
		}
		below = y;
		last = v[i];
	}
	free(v);
	plot_sweep_failures(f, ctx->plots);
	return CMD_OK;
}
