/*
 * cmd-plot.c - `plot': pictures of the last start's trace, the last
 * compare, campaign and sweep (and, from plot-studies.c, sensitivity and
 * size), drawn to the output in braille (ASCII when the locale is not
 * UTF-8) or written as an SVG file.  The data comes from plot-store.c;
 * the drawing from src/plot.
 */
#include "cli/cmd.h"

#include <langinfo.h>
#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/files.h"
#include "airstart/params.h"
#include "cli/cmd-opt.h"
#include "cli/plot-cmd.h"
#include "cli/plot-raster.h"
#include "cli/plot-store.h"
#include "cli/runs.h"
#include "plot/plot.h"
#include "airstart/physics.h"
#include "view/trend.h"

static int plot_cmd(cmd_ctx *, int, char **);

static const char *const plot_axes[] = { "time", "revs", NULL };

static const cmd_opt plot_opt_against = {
	.name = "--against", .arg = "time|revs", .kind = CMD_OPT_WORD,
	.words = plot_axes,
	.help = "a start's trace against time in s (default) or the "
	        "revolutions since the button",
};
static const cmd_opt plot_opt_width = {
	.name = "--width", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = PLOT_MIN_WIDTH, .hi = 1000,
	.help = "the picture's width in characters (default 80)",
};
static const cmd_opt plot_opt_height = {
	.name = "--height", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = PLOT_MIN_HEIGHT, .hi = 1000,
	.help = "its height in characters (default 23)",
};
static const cmd_opt plot_opt_svg = {
	.name = "--svg", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "write the plot to FILE as an SVG picture (800 x 500 px) "
	        "instead of drawing it",
};
static const cmd_opt plot_opt_png = {
	.name = "--png", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "write the plot to FILE as a PNG picture (1600 x 1000 px, "
	        "the SVG rendered by librsvg)",
};
static const cmd_opt plot_opt_pdf = {
	.name = "--pdf", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "write the plot to FILE as a one-page PDF (800 x 500 pt, "
	        "the SVG rendered by librsvg and cairo)",
};
static const cmd_opt *const plot_opts[] = {
	&plot_opt_against, &plot_opt_width, &plot_opt_height, &plot_opt_svg,
	&plot_opt_png, &plot_opt_pdf, NULL
};

const cmd_entry cmd_plot_entry = {
	.flags = 0,
	"plot", NULL, "report", 1, -1,
	"WHAT [OPTION...]",
	"draw speed,bottle of the last start, compare, campaign, sweep METRIC, "
	"hist METRIC, cdf METRIC, map METRIC, sensitivity or size",
	plot_cmd,
	cpl_args_plot, plot_opts
};

#define PLOT_SVG_W 800
#define PLOT_SVG_H 500

/* What a trace can show, in the units shown. */
typedef struct plot_qty {
	const char *name, *label, *unit;
	double (*get)(const as_sample *s);
} plot_qty;

static double q_speed(const as_sample *s) { return s->speed * AS_RPM; }
static double q_bottle(const as_sample *s) { return s->p_tank / 1e5; }
static double q_pipe(const as_sample *s) { return s->p_pipe / 1e5; }
static double q_starter(const as_sample *s) { return s->p_starter / 1e5; }
static double q_valve(const as_sample *s) { return s->valve * 100.0; }
static double q_purge(const as_sample *s) { return s->purge * 100.0; }
static double q_gas(const as_sample *s) { return s->gas_lel * 100.0; }
static double q_air(const as_sample *s) { return s->air_used; }
static double q_flow(const as_sample *s) { return s->air_flow; }
/* onoff has no set point (INFINITY): left out as no point */
static double q_setpoint(const as_sample *s) { return s->setpoint / 1e5; }

static const plot_qty plot_qtys[] = {
	{ "speed", "speed", "rpm", q_speed },
	{ "bottle", "bottle", "bar", q_bottle },
	{ "pipe", "pipe", "bar", q_pipe },
	{ "starter", "starter", "bar", q_starter },
	{ "setpoint", "set point", "bar", q_setpoint },
	{ "valve", "valve", "%", q_valve },
	{ "purge", "purge", "%", q_purge },
	{ "gas", "gas", "% LEL", q_gas },
	{ "air", "air used", "kg", q_air },
	{ "flow", "air flow", "kg/s", q_flow },
};
#define PLOT_NQTY ((int)(sizeof plot_qtys / sizeof plot_qtys[0]))
#define PLOT_QTY_NAMES "speed, bottle, pipe, starter, setpoint, valve, " \
	"purge, gas, air or flow"

const char *
plot_quantity_name(int i)
{
	return i >= 0 && i < PLOT_NQTY ? plot_qtys[i].name : NULL;
}

static int
plot_options(cmd_ctx *ctx, const char *cmd, int argc, char **argv, int from,
             plot_req *o)
{
	cmd_optval v;

	for (int i = from; i < argc; i++) {
		if (strncmp(argv[i], "--", 2) == 0) {
			if (cmd_opt_read(ctx, cmd, plot_opts, argc, argv, &i, &v) !=
			    CMD_OK)
				return CMD_ERROR;
			if (v.opt == &plot_opt_width)
				o->width = (int)v.n;
			else if (v.opt == &plot_opt_height)
				o->height = (int)v.n;
			else if (v.opt == &plot_opt_svg)
				o->svg = v.text;
			else if (v.opt == &plot_opt_png)
				o->png = v.text;
			else if (v.opt == &plot_opt_pdf)
				o->pdf = v.text;
			else if (v.opt == &plot_opt_against) {
				o->revs = v.word == 1;
				o->against_set = 1;
			}
		} else if (o->what == NULL) {
			o->what = argv[i];
		} else {
			return ctx_error(ctx, "%s: the quantities are one list with commas "
			                 "('speed,bottle'), not '%s' apart", cmd,
			                 argv[i]);
		}
	}
	return CMD_OK;
}

static const plot_qty *
plot_find_qty(const char *name, size_t len)
{
	for (int i = 0; i < PLOT_NQTY; i++)
		if (strlen(plot_qtys[i].name) == len &&
		    strncmp(plot_qtys[i].name, name, len) == 0)
			return &plot_qtys[i];
	return NULL;
}

/* Parse "speed,bottle" into up to PLOT_NCOLOURS quantities on at most
 * two axes (a unit each).  The count, or -1 (reported). */
static int
plot_parse_qtys(cmd_ctx *ctx, const char *cmd, const char *list,
                const plot_qty **q, int *axis, plot_fig *f)
{
	const char *p = list;
	int n = 0, nunits = 0;
	const char *units[2] = { NULL, NULL };

	while (*p != '\0') {
		size_t len = strcspn(p, ",");
		const plot_qty *qq = plot_find_qty(p, len);
		int a;

		if (qq == NULL) {
			ctx_error(ctx, "%s: unknown quantity '%.*s'; use %s", cmd,
			          (int)len, p, PLOT_QTY_NAMES);
			return -1;
		}
		if (n == PLOT_NCOLOURS) {
			ctx_error(ctx, "%s: at most %d quantities", cmd,
			          PLOT_NCOLOURS);
			return -1;
		}
		for (a = 0; a < nunits; a++)
			if (strcmp(units[a], qq->unit) == 0)
				break;
		if (a == nunits) {
			if (nunits == 2) {
				ctx_error(ctx, "%s: at most two units in one plot (%s and "
				          "%s); plot %s separately", cmd, units[0],
				          units[1], qq->name);
				return -1;
			}
			units[nunits++] = qq->unit;
			plot_set_axis(&f->y[a], qq->label, qq->unit);
		} else if (strcmp(qq->unit, "bar") == 0) {
			/* pressures share one axis: it reads as what they are */
			plot_set_axis(&f->y[a], "pressure", "bar");
		} else {
			/* two quantities in one unit: the axis names both */
			char label[48];

			snprintf(label, sizeof label, "%.30s, %.15s", f->y[a].label,
			         qq->label);
			plot_set_axis(&f->y[a], label, qq->unit);
		}
		q[n] = qq;
		axis[n++] = a;
		p += len;
		if (*p == ',')
			p++;
	}
	if (n == 0)
		ctx_error(ctx, "%s: name a quantity: %s", cmd, PLOT_QTY_NAMES);
	return n > 0 ? n : -1;
}

/* Whether the output can show braille: the locale's character set, asked
 * as the dashboard asks (src/tui/term.c), and put back as it was. */
static int
plot_utf8(void)
{
	const char *cur = setlocale(LC_CTYPE, NULL), *cs;
	char *was = cur != NULL ? strdup(cur) : NULL;
	int utf8;

	setlocale(LC_CTYPE, "");
	cs = nl_langinfo(CODESET);
	utf8 = cs != NULL && strcmp(cs, "UTF-8") == 0;
	if (was != NULL) {
		setlocale(LC_CTYPE, was);
		free(was);
	}
	return utf8;
}

static int
plot_svg_fn(FILE *fp, const void *ud)
{
	return plot_write_svg(fp, ud, PLOT_SVG_W, PLOT_SVG_H);
}
/* f as PNG (pdf 0) or PDF to path: its SVG, rendered. */
static int
plot_raster(cmd_ctx *ctx, const char *cmd, const plot_fig *f,
            const char *path, int pdf)
{
	char *svg = NULL, err[600];
	size_t len = 0;
	FILE *mem = open_memstream(&svg, &len);
	int rc;

	if (mem == NULL)
		return ctx_error(ctx, "%s: out of memory", cmd);
	rc = plot_write_svg(mem, f, PLOT_SVG_W, PLOT_SVG_H);
	if (fclose(mem) != 0 || rc != 0) {
		free(svg);
		return ctx_error(ctx, "%s: out of memory", cmd);
	}
	rc = plot_raster_write(path, pdf, svg, len, PLOT_SVG_W, PLOT_SVG_H, err,
	                       sizeof err);
	free(svg);
	if (rc != 0)
		return ctx_error(ctx, "%s: %s", cmd, err);
	ctx_info(ctx, "%s: wrote %s (%d series, %d points)\n", cmd, path,
	         f->nseries, plot_points(f));
	return CMD_OK;
}

/* Draw f, or write it as SVG, PNG and PDF (each one asked). */
static int
plot_emit(cmd_ctx *ctx, const char *cmd, const plot_fig *f,
          const plot_req *o)
{
	char err[600];
	plot_text_opts t;
	char *text;

	if (o->svg != NULL || o->png != NULL || o->pdf != NULL) {
		if (o->svg != NULL) {
			if (as_file_write(o->svg, plot_svg_fn, f, err, sizeof err) != 0)
				return ctx_error(ctx, "%s: %s", cmd, err);
			ctx_info(ctx, "%s: wrote %s (%d series, %d points)\n", cmd,
			         o->svg, f->nseries, plot_points(f));
		}
		if (o->png != NULL && plot_raster(ctx, cmd, f, o->png, 0) != CMD_OK)
			return CMD_ERROR;
		if (o->pdf != NULL && plot_raster(ctx, cmd, f, o->pdf, 1) != CMD_OK)
			return CMD_ERROR;
		return CMD_OK;
	}
	t.width = o->width;
	t.height = o->height;
	t.utf8 = plot_utf8();
	t.colour = t.utf8 && isatty(fileno(ctx->io.out));
	if ((text = plot_render_text(f, &t, err, sizeof err)) == NULL)
		return ctx_error(ctx, "%s: %s", cmd, err);
	ctx_printf(ctx, "%s", text);
	free(text);
	return CMD_OK;
}

/* "speed and bottle": the quantities drawn, by their names. */
static void
plot_qty_list(char *buf, size_t len, const plot_qty *const *q, int n)
{
	buf[0] = '\0';
	for (int k = 0; k < n; k++) {
		size_t used = strlen(buf);

		snprintf(buf + used, len - used, "%s%s",
		         k == 0 ? "" : k + 1 == n ? " and " : ", ", q[k]->label);
	}
}

/* The revolutions at time t: those of the first sample at or after it. */
static double
plot_revs_at(const plot_store *ps, double t)
{
	for (int i = 0; i < ps->n; i++)
		if (ps->rec[i].t >= t)
			return ps->rec[i].purge_revs;
	return ps->rec[ps->n - 1].purge_revs;
}

/* The start's events that the dashboard's trend axis marks, by its
 * letters (src/view/trend_axis.c), at their time or revolutions. */
static void
plot_trace_events(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	int n = as_sim_event_count(ctx->ses.sim);

	for (int i = 0; i < n; i++) {
		const as_event *e = as_sim_event_at(ctx->ses.sim, i);
		char tag = view_trend_event_tag((int)e->kind);

		if (tag == 0 || e->t < ps->rec[0].t || e->t > ps->rec[ps->n - 1].t)
			continue;
		plot_add_event(f, o->revs ? plot_revs_at(ps, e->t) : e->t, tag,
		               as_event_name(e->kind));
	}
}

static int
plot_trace(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	const plot_qty *q[PLOT_MAX_SERIES];
	int axis[PLOT_MAX_SERIES], n, number;
	char what[160];

	if (ctx->ses.sim == NULL || ps == NULL || ps->n == 0)
		return ctx_error(ctx, "plot: no start has run in this session; "
		                 "'start' and 'run' first");
	number = ctx->ses.runs != NULL ? ctx->ses.runs->n + (ctx->ses.runs->pending != 0)
	                           : 1;
	if ((n = plot_parse_qtys(ctx, "plot", o->what, q, axis, f)) < 0)
		return CMD_ERROR;
	if (o->revs)
		plot_set_axis(&f->x, "revolutions", "rev");
	else
		plot_set_axis(&f->x, "time", "s");
	for (int k = 0; k < n; k++) {
		char name[48];

		snprintf(name, sizeof name, "%s (%s)", q[k]->label, q[k]->unit);
		plot_add_series(f, name, axis[k], PLOT_LINE);
		for (int i = 0; i < ps->n; i++) {
			const as_sample *s = &ps->rec[i];

			if (plot_add_point(f, k, o->revs ? s->purge_revs : s->t,
			                   q[k]->get(s)) != 0)
				return ctx_error(ctx, "plot: out of memory");
		}
	}
	plot_drop_empty(f);
	/* the title names what is drawn: what had no value is not */
	for (int k = 0, m = 0; k < n; k++)
		for (int j = 0; j < f->nseries; j++)
			if (strncmp(f->s[j].name, q[k]->label,
			            strlen(q[k]->label)) == 0 &&
			    f->s[j].name[strlen(q[k]->label)] == ' ')
				q[m++] = q[k], j = f->nseries;
	plot_qty_list(what, sizeof what, q, f->nseries);
	snprintf(f->title, sizeof f->title, "start %d: %s against %s",
	         number > 0 ? number : 1, what,
	         o->revs ? "revolutions" : "time");
	plot_trace_events(ctx, o, f);
	return CMD_OK;
}

static int
plot_compare(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	const plot_qty *q;
	const char *name = o->what != NULL ? o->what : "speed";
	int time = o->against_set && !o->revs;

	if (ps == NULL || !ps->have_compare)
		return ctx_error(ctx, "plot compare: no compare has run in this "
		                 "session; 'compare MODES' first");
	if ((q = plot_find_qty(name, strlen(name))) == NULL)
		return ctx_error(ctx, "plot compare: unknown quantity '%s'; use "
		                 "one of %s", name, PLOT_QTY_NAMES);
	/* the columns are modes, or designs (`compare tank.volume=1,1.5') */
	snprintf(f->title, sizeof f->title, "compare: %s by %s", q->label,
	         ps->cmp_kind[0] ? ps->cmp_kind : "mode");
	/* compare runs by revolutions: they are the natural x */
	if (time)
		plot_set_axis(&f->x, "time", "s");
	else
		plot_set_axis(&f->x, "revolutions", "rev");
	f->x.whole = !time;
	plot_set_axis(&f->y[0], q->label, q->unit);
	for (int m = 0; m < ps->nmodes; m++) {
		as_sample *tr;
		double t_end = 0.0;
		int n;

		plot_add_series(f, ps->mode[m], 0, PLOT_LINE);
		for (int r = 0; r <= ps->nrevs; r++) {
			size_t at = (size_t)r * (size_t)ps->nmodes + (size_t)m;

			if (ps->cmp_valid[at])
				t_end = ps->cmp_rows[at].t;
		}
		/* the column run again, a sample every PLOT_REC_DT */
		if ((n = plot_store_compare_trace(ps, m, t_end, &tr)) > 0) {
			for (int i = 0; i < n; i++)
				if (plot_add_point(f, m, time ? tr[i].t : tr[i].purge_revs,
				                   q->get(&tr[i])) != 0) {
					free(tr);
					return ctx_error(ctx, "plot: out of memory");
				}
			free(tr);
			continue;
		}
		for (int r = 0; r <= ps->nrevs; r++) {
			size_t at = (size_t)r * (size_t)ps->nmodes + (size_t)m;
			const as_sample *s = &ps->cmp_rows[at];

			if (ps->cmp_valid[at] &&
			    plot_add_point(f, m, time ? s->t : (double)r,
			                   q->get(s)) != 0)
				return ctx_error(ctx, "plot: out of memory");
		}
	}
	return CMD_OK;
}

static int
plot_campaign(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	int all, ok, bad;

	if (ps == NULL || !ps->have_campaign)
		return ctx_error(ctx, "plot campaign: no campaign has run in this "
		                 "session; 'campaign' first");
	if (o->what != NULL)
		return ctx_error(ctx, "plot campaign: takes no quantity (it "
		                 "plots the bottle before each start), not '%s'",
		                 o->what);
	if (o->against_set)
		return ctx_error(ctx, "plot campaign: the starts are its x axis; "
		                 "--against is for a start's trace");
	snprintf(f->title, sizeof f->title, "campaign%s%s: bottle before each "
	         "start", ps->camp_mode[0] ? ", " : "", ps->camp_mode);
	plot_set_axis(&f->x, "start", "");
	f->x.whole = 1;
	plot_set_axis(&f->y[0], "bottle", "bar");
	all = plot_add_series(f, "bottle before the start (bar)", 0,
	                      PLOT_LINE);
	ok = plot_add_series(f, "start succeeded", 0, PLOT_MARKS);
	bad = plot_add_series(f, "start failed", 0, PLOT_MARKS);
	f->s[all].mark = '.';
	plot_series_outcome(f, ok, PLOT_OUT_SUCCESS);
	plot_series_outcome(f, bad, PLOT_OUT_FAILURE);
	for (int i = 0; i < ps->camp_n; i++)
		if (plot_add_point(f, all, i + 1, ps->camp_bar[i]) != 0 ||
		    plot_add_point(f, ps->camp_ok[i] ? ok : bad, i + 1,
		                   ps->camp_bar[i]) != 0)
			return ctx_error(ctx, "plot: out of memory");
	return CMD_OK;
}

static const char *const plot_kind_cmd[] = {
	"plot", "plot compare", "plot campaign", "plot sweep",
	"plot sensitivity", "plot size", "plot hist", "plot cdf", "plot map"
};
#define PLOT_NKINDS ((int)(sizeof plot_kind_cmd / sizeof plot_kind_cmd[0]))

static int (*const plot_kind_fn[])(cmd_ctx *, const plot_req *,
                                   plot_fig *) = {
	plot_trace, plot_compare, plot_campaign, plot_sweep,
	plot_sensitivity, plot_size, plot_hist, plot_cdf, plot_sweep_map
};

int
plot_build(cmd_ctx *ctx, int argc, char **argv, plot_req *o, plot_fig *f)
{
	/* 80 x 24 with the prompt's line below it */
	plot_req def = { 80, 23, 0, 0, NULL, NULL, NULL, NULL, "plot" };
	int kind = 0, st;

	*o = def;
	plot_init(f, "");
	for (int k = 1; argc > 1 && k < PLOT_NKINDS; k++)
		if (strcmp(argv[1], plot_kind_cmd[k] + 5) == 0)
			kind = k;
	o->cmd = plot_kind_cmd[kind];
	st = plot_options(ctx, o->cmd, argc, argv, kind ? 2 : 1, o);
	if (st == CMD_OK) {
		if (kind == 0 && o->what == NULL)
			st = cmd_usage(ctx, &cmd_plot_entry);
		else
			st = plot_kind_fn[kind](ctx, o, f);
	}
	if (st == CMD_OK && plot_points(f) == 0)
		st = ctx_error(ctx, "%s: nothing to plot: no point has a value "
		               "(%s)", plot_kind_cmd[kind], kind == 3 || kind >= 6 ?
		               "a word metric has no number" : kind == 4 ?
		               "no parameter's runs reached the measure" :
		               "onoff has no set point");
	if (st != CMD_OK)
		plot_free(f);
	return st;
}

static int
plot_cmd(cmd_ctx *ctx, int argc, char **argv)
{
	plot_req o;
	plot_fig f;
	int st;

	if ((st = plot_build(ctx, argc, argv, &o, &f)) != CMD_OK)
		return st;
	st = plot_emit(ctx, o.cmd, &f, &o);
	plot_free(&f);
	return st;
}
