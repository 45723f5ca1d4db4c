/*
 * plot-map.c - `plot map METRIC': the last sweep's metric over its two
 * numeric parameters as a heat map, a cell per pair of their values, the
 * mean over the cell's successful starts; a cell whose starts all failed
 * is the failure's mark, never a colour of the value.  The data comes
 * from plot-store.c, the drawing from src/plot/map.c.
 */
#include "cli/plot-cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli/plot-store.h"

#define MAP_MAX_X 60
#define MAP_MAX_Y 40

/* The distinct values of column c, ascending, into v (at most max):
 * their count, or -1 when there are more. */
static int
map_values(const plot_store *ps, int c, double *v, int max)
{
	int n = 0;

	for (long r = 0; r < ps->sw_rows; r++) {
		double x = ps->sw_val[r * ps->sw_cols + c];
		int i = 0;

		while (i < n && v[i] < x)
			i++;
		if (i < n && v[i] == x)
			continue;
		if (n == max)
			return -1;
		memmove(v + i + 1, v + i, (size_t)(n - i) * sizeof *v);
		v[i] = x;
		n++;
	}
	return n;
}

static int
map_index(const double *v, int n, double x)
{
	for (int i = 0; i < n; i++)
		if (v[i] == x)
			return i;
	return -1;
}

/* The cells' means and failures from the rows. */
static int
map_fill(const plot_store *ps, int col, int xc, int yc, plot_map *m)
{
	int cells = m->nx * m->ny;
	double *sum = calloc((size_t)cells, sizeof *sum);
	long *n = calloc((size_t)cells, sizeof *n), *all = calloc((size_t)cells,
	                                                          sizeof *all);

	if (sum == NULL || n == NULL || all == NULL) {
		free(sum);
		free(n);
		free(all);
		return -1;
	}
	for (long r = 0; r < ps->sw_rows; r++) {
		const double *row = &ps->sw_val[r * ps->sw_cols];
		int at = map_index(m->y, m->ny, row[yc]) * m->nx +
		         map_index(m->x, m->nx, row[xc]);

		all[at]++;
		if (ps->sw_ok[r] && !isnan(row[col])) {
			sum[at] += row[col];
			n[at]++;
		}
	}
	for (int i = 0; i < cells; i++) {
		if (n[i] > 0)
			m->v[i] = sum[i] / (double)n[i];
		m->fail[i] = all[i] > 0 && n[i] == 0;
	}
	free(sum);
	free(n);
	free(all);
	return 0;
}

int
plot_sweep_map(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	double xv[MAP_MAX_X], yv[MAP_MAX_Y];
	int col, xc, yc, nx, ny;
	plot_map *m;

	if ((col = plot_sweep_metric(ctx, o)) < 0)
		return CMD_ERROR;
	xc = plot_sweep_number_param(ps, -1);
	yc = xc < 0 ? -1 : plot_sweep_number_param(ps, xc);
	if (yc < 0 || ps->sw_params != 2)
		return ctx_error(ctx, "%s: a map is of a sweep over two numeric "
		                 "parameters; the last swept %d parameter%s, %s",
		                 o->cmd, ps->sw_params, ps->sw_params == 1 ? "" : "s",
		                 yc < 0 ? "not two numbers" : "more than two");
	if ((nx = map_values(ps, xc, xv, MAP_MAX_X)) < 0 ||
	    (ny = map_values(ps, yc, yv, MAP_MAX_Y)) < 0)
		return ctx_error(ctx, "%s: more than %d x %d values of %s and %s "
		                 "(drawn ones?); a map needs them on a grid "
		                 "(A..B/N or a list)", o->cmd, MAP_MAX_X, MAP_MAX_Y,
		                 ps->sw_name[xc], ps->sw_name[yc]);
	if ((m = plot_map_new(f, nx, ny)) == NULL)
		return ctx_error(ctx, "plot: out of memory");
	memcpy(m->x, xv, (size_t)nx * sizeof *xv);
	memcpy(m->y, yv, (size_t)ny * sizeof *yv);
	if (map_fill(ps, col, xc, yc, m) != 0)
		return ctx_error(ctx, "plot: out of memory");
	plot_param_axis(&f->x, ps->sw_name[xc]);
	plot_param_axis(&f->y[0], ps->sw_name[yc]);
	plot_set_axis(&m->value, ps->sw_name[col], "");
	snprintf(f->title, sizeof f->title, "sweep: %s over %s and %s%s",
	         ps->sw_name[col], f->x.label, f->y[0].label,
	         ps->sw_once ? "" : " (mean of each cell's successful starts)");
	return CMD_OK;
}
