/*
 * plot-sweep.c - `plot sweep METRIC': the last sweep's metric against its
 * first numeric parameter, a series per group of the other parameters (a
 * line through a grid run once a point, marks where points scatter), the
 * failed starts apart as the failure's marks with their own legend entry
 * (a failed start is never a vertex of a line); a sweep over words only
 * (modes) as a bar per value.  The data comes from plot-store.c.
 */
#include "cli/plot-cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "cli/plot-store.h"

/* Group keys a sweep plot tells apart before it draws by colour. */
#define SWEEP_MAX_KEYS 64

typedef struct sweep_groups {
	int n;
	char key[SWEEP_MAX_KEYS][128];
	int *of;                /* sw_rows: the group of each row */
} sweep_groups;

void
plot_param_axis(plot_axis *a, const char *col)
{
	const char *us = strrchr(col, '_');
	char name[48];

	/* "tank.pressure_bar": the parameter and its display unit, split
	 * where the name before the last '_' is a parameter */
	if (us != NULL && as_param_find(col) == NULL) {
		snprintf(name, sizeof name, "%.*s", (int)(us - col), col);
		if (as_param_find(name) != NULL) {
			plot_set_axis(a, name, us + 1);
			return;
		}
	}
	plot_set_axis(a, col, "");
}

int
plot_sweep_metric(cmd_ctx *ctx, const plot_req *o)
{
	const plot_store *ps = ctx->plots;
	char list[400] = "";
	int col = -1;

	if (ps == NULL || !ps->have_sweep) {
		ctx_error(ctx, "%s: no sweep has run in this session; 'sweep "
		          "PARAM=SPEC...' first", o->cmd);
		return -1;
	}
	for (int c = ps->sw_params; c < ps->sw_cols; c++) {
		size_t used = strlen(list);

		if (o->what != NULL && strcmp(ps->sw_name[c], o->what) == 0)
			col = c;
		if (used + strlen(ps->sw_name[c]) + 6 < sizeof list)
			snprintf(list + used, sizeof list - used, "%s%s",
			         used ? ", " : "", ps->sw_name[c]);
	}
	if (col < 0)
		ctx_error(ctx, "%s: %s%s%s a metric of the last sweep: %s", o->cmd,
		          o->what ? "'" : "name", o->what ? o->what : "",
		          o->what ? "' is not" : "", list);
	else if (o->against_set) {
		ctx_error(ctx, "%s: the sweep sets its axes; --against is for a "
		          "start's trace", o->cmd);
		col = -1;
	}
	return col;
}

int
plot_sweep_number_param(const plot_store *ps, int skip)
{
	for (int c = 0; c < ps->sw_params; c++) {
		int all = c != skip;

		for (long r = 0; all && r < ps->sw_rows; r++)
			all = !isnan(ps->sw_val[r * ps->sw_cols + c]);
		if (all)
			return c;
	}
	return -1;
}

/* "control.mode=pid tank.volume=1.5 m3": row r's parameters but skip. */
static void
sweep_key(const plot_store *ps, long r, int skip, char *key, size_t len)
{
	key[0] = '\0';
	for (int c = 0; c < ps->sw_params; c++) {
		size_t used = strlen(key);
		plot_axis a;

		if (c == skip)
			continue;
		plot_param_axis(&a, ps->sw_name[c]);
		snprintf(key + used, len - used, "%s%s=%s%s%s", used ? " " : "",
		         a.label, ps->sw_text[r * ps->sw_params + c],
		         a.unit[0] ? " " : "", a.unit);
	}
}

/* Each row's group by its key; -1 when there are more than
 * SWEEP_MAX_KEYS (or no memory). */
static int
sweep_group(const plot_store *ps, int skip, sweep_groups *g)
{
	g->n = 0;
	if ((g->of = malloc((size_t)ps->sw_rows * sizeof *g->of)) == NULL)
		return -1;
	for (long r = 0; r < ps->sw_rows; r++) {
		char key[128];
		int k;

		sweep_key(ps, r, skip, key, sizeof key);
		for (k = 0; k < g->n && strcmp(g->key[k], key) != 0; k++)
			;
		if (k == g->n) {
			if (g->n == SWEEP_MAX_KEYS)
				return -1;
			snprintf(g->key[g->n++], sizeof g->key[0], "%s", key);
		}
		g->of[r] = k;
	}
	return 0;
}

/* Sort series s by x; whether its x values are all different. */
static int
sort_unique(plot_series *s)
{
	for (int i = 1; i < s->n; i++)   /* insertion sort: few points */
		for (int j = i; j > 0 && s->x[j - 1] > s->x[j]; j--) {
			double tx = s->x[j], ty = s->y[j];

			s->x[j] = s->x[j - 1];
			s->y[j] = s->y[j - 1];
			s->x[j - 1] = tx;
			s->y[j - 1] = ty;
		}
	for (int i = 1; i < s->n; i++)
		if (s->x[i] == s->x[i - 1])
			return 0;
	return 1;
}

long
plot_sweep_failed(const plot_store *ps)
{
	long n = 0;

	for (long r = 0; r < ps->sw_rows; r++)
		n += !ps->sw_ok[r];
	return n;
}

int
plot_sweep_failures(plot_fig *f, const plot_store *ps)
{
	char name[96];
	long nf = plot_sweep_failed(ps);
	int k;

	if (nf == 0)
		return -1;
	snprintf(name, sizeof name, "start failed (%ld of %ld)", nf,
	         ps->sw_rows);
	k = plot_add_series(f, name, 0, PLOT_MARKS);
	plot_series_outcome(f, k, PLOT_OUT_FAILURE);
	return k;
}

/* A sweep over words alone: a bar per value, the mean over its
 * successful starts; a value whose starts all failed has no bar and says
 * so in its name. */
static int
sweep_bars(cmd_ctx *ctx, const plot_req *o, plot_fig *f, int col)
{
	const plot_store *ps = ctx->plots;
	sweep_groups g;
	int bar;

	if (sweep_group(ps, -1, &g) != 0 || g.n > PLOT_MAX_CATS) {
		free(g.of);
		return ctx_error(ctx, "%s: more than %d values of the words "
		                 "swept; a bar chart holds %d", o->cmd,
		                 PLOT_MAX_CATS, PLOT_MAX_CATS);
	}
	plot_set_axis(&f->x, ps->sw_name[col], "");
	snprintf(f->title, sizeof f->title, "sweep: %s by %s",
	         ps->sw_name[col], ps->sw_name[0]);
	bar = plot_add_series(f, "mean over the successful starts", 0,
	                      PLOT_BARS);
	f->centre = 0.0;
	for (int k = 0; k < g.n; k++) {
		double sum = 0.0;
		long n = 0, nf = 0, all = 0;
		char cat[96];

		for (long r = 0; r < ps->sw_rows; r++) {
			double v = ps->sw_val[r * ps->sw_cols + col];

			if (g.of[r] != k)
				continue;
			all++;
			if (!ps->sw_ok[r])
				nf++;
			else if (!isnan(v))
				sum += v, n++;
		}
		if (nf == all)
			snprintf(cat, sizeof cat, "%.30s: failed", g.key[k]);
		else if (nf > 0)
			snprintf(cat, sizeof cat, "%.26s (%ld of %ld failed)",
			         g.key[k], nf, all);
		else
			snprintf(cat, sizeof cat, "%.46s", g.key[k]);
		plot_add_cat(f, cat);
		if (n > 0 && plot_add_point(f, bar, sum / (double)n, k) != 0) {
			free(g.of);
			return ctx_error(ctx, "plot: out of memory");
		}
	}
	free(g.of);
	return CMD_OK;
}

int
plot_sweep(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	int col, xc, fail, room;
	sweep_groups g;

	if ((col = plot_sweep_metric(ctx, o)) < 0)
		return CMD_ERROR;
	if ((xc = plot_sweep_number_param(ps, -1)) < 0)
		return sweep_bars(ctx, o, f, col);
	room = PLOT_NCOLOURS - (plot_sweep_failed(ps) > 0);
	if (sweep_group(ps, xc, &g) != 0 || g.n > room) {
		free(g.of);
		return plot_sweep_coloured(ctx, o, f, col, xc);
	}
	plot_param_axis(&f->x, ps->sw_name[xc]);
	plot_set_axis(&f->y[0], ps->sw_name[col], "");
	snprintf(f->title, sizeof f->title, "sweep: %s against %s",
	         ps->sw_name[col], f->x.label);
	for (int k = 0; k < g.n; k++)
		plot_add_series(f, g.key[k][0] ? g.key[k] : ps->sw_name[col], 0,
		                PLOT_LINE);
	fail = plot_sweep_failures(f, ps);
	for (long r = 0; r < ps->sw_rows; r++) {
		const double *row = &ps->sw_val[r * ps->sw_cols];

		/* a failed start's value (the air it did use) is a mark of the
		 * failure's, never a vertex of its group's line */
		if (plot_add_point(f, ps->sw_ok[r] ? g.of[r] : fail, row[xc],
		                   row[col]) != 0) {
			free(g.of);
			return ctx_error(ctx, "plot: out of memory");
		}
	}
	free(g.of);
	/* a line through a grid run once a point; marks for draws and
	 * repeats, which scatter */
	for (int k = 0; k < g.n; k++)
		if (!sort_unique(&f->s[k]) || !ps->sw_once)
			f->s[k].style = PLOT_MARKS;
	return CMD_OK;
}

/* The bin of v among n equal bins over [lo, hi]. */
static int
colour_bin(double v, double lo, double hi, int n)
{
	int b = hi > lo ? (int)floor((v - lo) / (hi - lo) * n) : 0;

	return b < 0 ? 0 : b >= n ? n - 1 : b;
}

int
plot_sweep_coloured(cmd_ctx *ctx, const plot_req *o, plot_fig *f, int col,
                    int xc)
{
	const plot_store *ps = ctx->plots;
	int cc = plot_sweep_number_param(ps, xc), nb = 6, fail, k0;
	double lo = INFINITY, hi = -INFINITY;
	plot_axis ca;

	/* too many groups for a line each: the points coloured by the next
	 * numeric parameter, in bins of its range (a legend entry a bin) */
	if (cc < 0)
		return ctx_error(ctx, "%s: more than %d groups of the other "
		                 "parameters and none of them a number to colour "
		                 "the points by; sweep fewer words",
		                 o->cmd, PLOT_NCOLOURS - 1);
	for (long r = 0; r < ps->sw_rows; r++) {
		lo = fmin(lo, ps->sw_val[r * ps->sw_cols + cc]);
		hi = fmax(hi, ps->sw_val[r * ps->sw_cols + cc]);
	}
	plot_param_axis(&f->x, ps->sw_name[xc]);
	plot_param_axis(&ca, ps->sw_name[cc]);
	plot_set_axis(&f->y[0], ps->sw_name[col], "");
	snprintf(f->title, sizeof f->title, "sweep: %s against %s, coloured "
	         "by %s", ps->sw_name[col], f->x.label, ca.label);
	if (hi == lo)
		nb = 1;
	for (int b = 0; b < nb; b++) {
		char name[96];
		double a = lo + (hi - lo) * b / nb, z = lo + (hi - lo) * (b + 1) / nb;

		snprintf(name, sizeof name, "%.24s %.4g..%.4g%s%s", ca.label, a, z,
		         ca.unit[0] ? " " : "", ca.unit);
		k0 = plot_add_series(f, name, 0, PLOT_MARKS);
		f->s[k0].mark = (char)('0' + b);
		/* the SVG's colours in order along the map's ramp: low dark */
		plot_map_colour(nb > 1 ? (double)b / (nb - 1) : 0.5,
		                f->s[k0].colour);
	}
	fail = plot_sweep_failures(f, ps);
	for (long r = 0; r < ps->sw_rows; r++) {
		const double *row = &ps->sw_val[r * ps->sw_cols];
		int k = ps->sw_ok[r] ? colour_bin(row[cc], lo, hi, nb) : fail;

		if (plot_add_point(f, k, row[xc], row[col]) != 0)
			return ctx_error(ctx, "plot: out of memory");
	}
	return CMD_OK;
}
