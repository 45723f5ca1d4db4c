/*
 * plot-studies.c - the figures of the two studies `plot' draws: the last
 * `sensitivity' as a tornado (a row per parameter, largest swing on top,
 * its two runs as bars out from the centre line at the measure as set),
 * and the last `size' as its search (the starts each tried volume gave,
 * a line per mode, the starts asked for as a level line and each mode's
 * chosen volume marked on it).  The data comes from plot-store.c.
 */
#include "cli/plot-cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli/plot-store.h"

/* A study takes no quantity and has its own x axis. */
static int
plot_study_args(cmd_ctx *ctx, const plot_req *o, const char *what)
{
	if (o->what != NULL)
		return ctx_error(ctx, "%s: takes no quantity (it plots %s), not "
		                 "'%s'", o->cmd, what, o->what);
	if (o->against_set)
		return ctx_error(ctx, "%s: --against is for a start's trace",
		                 o->cmd);
	return CMD_OK;
}

/* "4.11548 kg", "2 starts": the measure as the sensitivity table says it. */
static void
plot_measure(char *buf, size_t len, double v, const char *unit)
{
	if (strcmp(unit, "starts") == 0)
		snprintf(buf, len, "%.0f start%s", v, v == 1.0 ? "" : "s");
	else
		snprintf(buf, len, "%.6g%s%s", v, unit[0] ? " " : "", unit);
}

int
plot_sensitivity(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	const as_sensitivity *s;
	char name[48], base[40];
	int lo, hi;

	if (ps == NULL || !ps->have_sens)
		return ctx_error(ctx, "plot sensitivity: no sensitivity has run in "
		                 "this session; 'sensitivity METRIC' first");
	if (plot_study_args(ctx, o, "the last sensitivity's measure") != 0)
		return CMD_ERROR;
	s = &ps->sens;
	snprintf(f->title, sizeof f->title, "sensitivity of %s: each parameter "
	         "-%g %% and +%g %% alone", s->metric, s->by * 100.0,
	         s->by * 100.0);
	/* "starts" is its own unit: the axis says it once */
	plot_set_axis(&f->x, s->metric, strcmp(s->unit, s->metric) == 0 ? "" :
	              s->unit);
	f->x.whole = strcmp(s->metric, "starts") == 0;
	f->centre = s->m_base;
	plot_measure(base, sizeof base, s->m_base, s->unit);
	snprintf(f->centre_name, sizeof f->centre_name, "as set %s", base);
	snprintf(name, sizeof name, "at -%g %%", s->by * 100.0);
	lo = plot_add_series(f, name, 0, PLOT_BARS);
	snprintf(name, sizeof name, "at +%g %%", s->by * 100.0);
	hi = plot_add_series(f, name, 0, PLOT_BARS);
	/* the table's characters: - lowered, + raised */
	f->s[lo].mark = '-';
	f->s[hi].mark = '+';
	for (int i = 0; i < s->n; i++) {
		/* a side not reached (NAN) is no point: its bar is missing */
		if (plot_add_cat(f, s->row[i].param) < 0 ||
		    plot_add_point(f, lo, s->row[i].m_low, i) != 0 ||
		    plot_add_point(f, hi, s->row[i].m_high, i) != 0)
			return ctx_error(ctx, "plot: out of memory");
	}
	return CMD_OK;
}

static int
by_volume(const void *a, const void *b)
{
	const as_size_probe *x = a, *y = b;

	return x->volume < y->volume ? -1 : x->volume > y->volume;
}

int
plot_size(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	double vlo = INFINITY, vhi = -INFINITY;
	char name[48];
	int need, chosen = -1;

	if (ps == NULL || !ps->have_size)
		return ctx_error(ctx, "plot size: no size has run in this session; "
		                 "'size N [MODE...]' first");
	if (plot_study_args(ctx, o, "the starts of each volume tried") != 0)
		return CMD_ERROR;
	/* a line per mode, the level line and the chosen marks */
	if (ps->size_n > PLOT_NCOLOURS - 2)
		return ctx_error(ctx, "plot size: the last size sized %d modes; a "
		                 "plot holds %d (size them %d at a time)",
		                 ps->size_n, PLOT_NCOLOURS - 2,
		                 PLOT_NCOLOURS - 2);
	snprintf(f->title, sizeof f->title, "size: least tank.volume for %d "
	         "consecutive starts from %s", ps->size_starts, ps->size_from);
	plot_set_axis(&f->x, "tank.volume", "m3");
	plot_set_axis(&f->y[0], "successful starts in a row", "");
	f->y[0].whole = 1;
	for (int m = 0; m < ps->size_n; m++) {
		const as_size_result *r = &ps->size_res[m];
		as_size_probe p[AS_SIZE_PROBES];

		if (r->found)
			snprintf(name, sizeof name, "%.20s: %.4f m3", ps->size_mode[m],
			         r->volume);
		else
			snprintf(name, sizeof name, "%.20s: not possible",
			         ps->size_mode[m]);
		plot_add_series(f, name, 0, PLOT_LINE);
		/* in the order of volume: the starts rise with it */
		memcpy(p, r->probe, (size_t)r->nprobes * sizeof p[0]);
		qsort(p, (size_t)r->nprobes, sizeof p[0], by_volume);
		for (int i = 0; i < r->nprobes; i++) {
			if (plot_add_point(f, m, p[i].volume, p[i].starts) != 0)
				return ctx_error(ctx, "plot: out of memory");
			vlo = fmin(vlo, p[i].volume);
			vhi = fmax(vhi, p[i].volume);
		}
	}
	snprintf(name, sizeof name, "%d start%s asked", ps->size_starts,
	         ps->size_starts == 1 ? "" : "s");
	need = plot_add_series(f, name, 0, PLOT_LINE);
	if (isfinite(vlo) && (plot_add_point(f, need, vlo, ps->size_starts) ||
	                      plot_add_point(f, need, vhi, ps->size_starts)))
		return ctx_error(ctx, "plot: out of memory");
	/* on the level line, each mode's volume in the mode's colour: V, a
	 * letter no series uses */
	for (int m = 0; m < ps->size_n; m++) {
		if (!ps->size_res[m].found)
			continue;
		if (f->nseries == PLOT_MAX_SERIES)
			break;
		/* one legend entry says what V is; the colour says whose */
		chosen = plot_add_series(f, chosen < 0 ? "volume chosen" : "", 0,
		                         PLOT_MARKS);
		f->s[chosen].mark = 'V';
		f->s[chosen].pal = f->s[m].pal;
		if (plot_add_point(f, chosen, ps->size_res[m].volume,
		                   ps->size_starts) != 0)
			return ctx_error(ctx, "plot: out of memory");
	}
	/* the level line is the figure's reference: in a colour no mode
	 * has, drawn over the modes' lines where they reach it */
	f->s[need].pal = PLOT_NCOLOURS - 1;
	return CMD_OK;
}
