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
#include "cli/plot-store.h"
#include "cli/runs.h"
#include "plot/plot.h"
#include "airstart/physics.h"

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
static const cmd_opt *const plot_opts[] = {
	&plot_opt_against, &plot_opt_width, &plot_opt_height, &plot_opt_svg,
	NULL
};

const cmd_entry cmd_plot_entry = {
	.flags = 0,
	"plot", NULL, "report", 1, -1,
	"WHAT [OPTION...]",
	"draw speed,bottle of the last start, compare, campaign, sweep METRIC, "
	"sensitivity or size",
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

/* Parse "speed,bottle" into up to PLOT_MAX_SERIES quantities on at most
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
		if (n == PLOT_MAX_SERIES) {
			ctx_error(ctx, "%s: at most %d quantities", cmd,
			          PLOT_MAX_SERIES);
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
		} else if (strcmp(f->y[a].label, qq->label) != 0) {
			/* two quantities in one unit: the axis is the unit's */
			plot_set_axis(&f->y[a], a == 0 ? "left" : "right", qq->unit);
			if (strcmp(qq->unit, "bar") == 0)
				plot_set_axis(&f->y[a], "pressure", "bar");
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
/* Draw f, or write it as SVG. */
static int
plot_emit(cmd_ctx *ctx, const char *cmd, const plot_fig *f,
          const plot_req *o)
{
	char err[600];
	plot_text_opts t;
	char *text;

	if (o->svg != NULL) {
		if (as_file_write(o->svg, plot_svg_fn, f, err, sizeof err) != 0)
			return ctx_error(ctx, "%s: %s", cmd, err);
		ctx_info(ctx, "%s: wrote %s (%d series, %d points)\n", cmd, o->svg,
		         f->nseries, plot_points(f));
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

static int
plot_trace(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	const plot_qty *q[PLOT_MAX_SERIES];
	int axis[PLOT_MAX_SERIES], n, number;

	if (ctx->ses.sim == NULL || ps == NULL || ps->n == 0)
		return ctx_error(ctx, "plot: no start has run in this session; "
		                 "'start' and 'run' first");
	number = ctx->ses.runs != NULL ? ctx->ses.runs->n + (ctx->ses.runs->pending != 0)
	                           : 1;
	if ((n = plot_parse_qtys(ctx, "plot", o->what, q, axis, f)) < 0)
		return CMD_ERROR;
	snprintf(f->title, sizeof f->title, "start %d: %s",
	         number > 0 ? number : 1, o->what);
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
	/* a row per revolution: revolutions are the natural x */
	if (time)
		plot_set_axis(&f->x, "time", "s");
	else
		plot_set_axis(&f->x, "revolutions", "rev");
	f->x.whole = !time;
	plot_set_axis(&f->y[0], q->label, q->unit);
	for (int m = 0; m < ps->nmodes; m++) {
		plot_add_series(f, ps->mode[m], 0, PLOT_LINE);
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
	f->s[ok].mark = 'o';
	f->s[bad].mark = 'X';
	for (int i = 0; i < ps->camp_n; i++)
		if (plot_add_point(f, all, i + 1, ps->camp_bar[i]) != 0 ||
		    plot_add_point(f, ps->camp_ok[i] ? ok : bad, i + 1,
		                   ps->camp_bar[i]) != 0)
			return ctx_error(ctx, "plot: out of memory");
	return CMD_OK;
}

/* "tank.pressure_bar": the parameter and its display unit, split where
 * the name before the last '_' is a parameter ("control.mode" has none). */
static void
plot_param_axis(plot_axis *a, const char *col)
{
	const char *us = strrchr(col, '_');
	char name[48];

	if (us != NULL && as_param_find(col) == NULL) {
		snprintf(name, sizeof name, "%.*s", (int)(us - col), col);
		if (as_param_find(name) != NULL) {
			plot_set_axis(a, name, us + 1);
			return;
		}
	}
	plot_set_axis(a, col, "");
}

static int
plot_sweep_group(char keys[PLOT_MAX_SERIES][128], int *nkeys,
                 const char *key)
{
	for (int g = 0; g < *nkeys; g++)
		if (strcmp(keys[g], key) == 0)
			return g;
	if (*nkeys == PLOT_MAX_SERIES)
		return -1;
	snprintf(keys[*nkeys], sizeof keys[0], "%s", key);
	return (*nkeys)++;
}

/* Sort series k by x; whether its x values are all different. */
static int
plot_sort_unique(plot_series *s)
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

static int
plot_sweep(cmd_ctx *ctx, const plot_req *o, plot_fig *f)
{
	const plot_store *ps = ctx->plots;
	char keys[PLOT_MAX_SERIES][128], list[400] = "";
	int col = -1, xc = -1, nkeys = 0;

	if (ps == NULL || !ps->have_sweep)
		return ctx_error(ctx, "plot sweep: no sweep has run in this "
		                 "session; 'sweep PARAM=SPEC...' first");
	for (int c = ps->sw_params; c < ps->sw_cols; c++) {
		size_t used = strlen(list);

		if (o->what != NULL && strcmp(ps->sw_name[c], o->what) == 0)
			col = c;
		if (used + strlen(ps->sw_name[c]) + 6 < sizeof list)
			snprintf(list + used, sizeof list - used, "%s%s",
			         used ? ", " : "", ps->sw_name[c]);
	}
	if (col < 0)
		return ctx_error(ctx, "plot sweep: %s%s%s a metric of the last "
		                 "sweep: %s", o->what ? "'" : "name",
		                 o->what ? o->what : "", o->what ? "' is not" : "",
		                 list);
	if (o->against_set)
		return ctx_error(ctx, "plot sweep: the swept parameter is its x "
		                 "axis; --against is for a start's trace");
	/* x: the first parameter with a number in every row */
	for (int c = 0; c < ps->sw_params && xc < 0; c++) {
		xc = c;
		for (long r = 0; r < ps->sw_rows; r++)
			if (isnan(ps->sw_val[r * ps->sw_cols + c]))
				xc = -1;
	}
	if (xc < 0)
		return ctx_error(ctx, "plot sweep: no swept parameter is a number "
		                 "for the x axis");
	plot_param_axis(&f->x, ps->sw_name[xc]);
	plot_set_axis(&f->y[0], ps->sw_name[col], "");
	snprintf(f->title, sizeof f->title, "sweep: %s against %s",
	         ps->sw_name[col], f->x.label);
	for (long r = 0; r < ps->sw_rows; r++) {
		char key[128] = "";
		int g;

		/* the other parameters' values name the row's group */
		for (int c = 0; c < ps->sw_params; c++) {
			size_t used = strlen(key);
			char name[48];
			plot_axis a;

			if (c == xc)
				continue;
			plot_param_axis(&a, ps->sw_name[c]);
			snprintf(name, sizeof name, "%s", a.label);
			snprintf(key + used, sizeof key - used, "%s%s=%s%s%s",
			         used ? " " : "", name,
			         ps->sw_text[r * ps->sw_params + c],
			         a.unit[0] ? " " : "", a.unit);
		}
		if ((g = plot_sweep_group(keys, &nkeys, key)) < 0)
			return ctx_error(ctx, "plot sweep: more than %d groups of the "
			                 "other parameters; at most %d series in one "
			                 "plot", PLOT_MAX_SERIES, PLOT_MAX_SERIES);
		if (g == f->nseries)
			plot_add_series(f, key[0] ? key : ps->sw_name[col], 0,
			                PLOT_LINE);
		if (plot_add_point(f, g, ps->sw_val[r * ps->sw_cols + xc],
		                   ps->sw_val[r * ps->sw_cols + col]) != 0)
			return ctx_error(ctx, "plot: out of memory");
	}
	/* a line through a grid run once a point; marks for draws and
	 * repeats, which scatter */
	for (int k = 0; k < f->nseries; k++)
		if (!plot_sort_unique(&f->s[k]) || !ps->sw_once)
			f->s[k].style = PLOT_MARKS;
	return CMD_OK;
}

static const char *const plot_kind_cmd[] = {
	"plot", "plot compare", "plot campaign", "plot sweep",
	"plot sensitivity", "plot size"
};

int
plot_build(cmd_ctx *ctx, int argc, char **argv, plot_req *o, plot_fig *f)
{
	/* 80 x 24 with the prompt's line below it */
	plot_req def = { 80, 23, 0, 0, NULL, NULL, "plot" };
	int kind = 0, st;

	*o = def;
	plot_init(f, "");
	if (argc > 1 && strcmp(argv[1], "compare") == 0)
		kind = 1;
	else if (argc > 1 && strcmp(argv[1], "campaign") == 0)
		kind = 2;
	else if (argc > 1 && strcmp(argv[1], "sweep") == 0)
		kind = 3;
	else if (argc > 1 && strcmp(argv[1], "sensitivity") == 0)
		kind = 4;
	else if (argc > 1 && strcmp(argv[1], "size") == 0)
		kind = 5;
	o->cmd = plot_kind_cmd[kind];
	st = plot_options(ctx, o->cmd, argc, argv, kind ? 2 : 1, o);
	if (st == CMD_OK) {
		if (kind == 0 && o->what == NULL)
			st = cmd_usage(ctx, &cmd_plot_entry);
		else
			st = kind == 1 ? plot_compare(ctx, o, f) :
			     kind == 2 ? plot_campaign(ctx, o, f) :
			     kind == 3 ? plot_sweep(ctx, o, f) :
			     kind == 4 ? plot_sensitivity(ctx, o, f) :
			     kind == 5 ? plot_size(ctx, o, f) : plot_trace(ctx, o, f);
	}
	if (st == CMD_OK && plot_points(f) == 0)
		st = ctx_error(ctx, "%s: nothing to plot: no point has a value "
		               "(%s)", plot_kind_cmd[kind], kind == 3 ?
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
