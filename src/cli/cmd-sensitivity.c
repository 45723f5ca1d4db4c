/*
 * cmd-sensitivity.c - `sensitivity METRIC [PARAM ...] [--by 10%]': the
 * library's one-at-a-time study (as_sensitivity_run) as a tornado table:
 * largest swing first, each run's change drawn about the base, '-' for
 * the parameter lowered, '+' for it raised ('*' where both go the same
 * way), in 80 columns, each range's shape said where it is not smooth;
 * with --sobol N the variance-based indices over the ensemble's bounds;
 * kept for `plot sensitivity', its picture.  The tables and answers are
 * cmd-sensitivity-csv.c's.
 */
#include "cli/cmd-sensitivity.h"
#include "cli/cmd-opt.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "cli/plot-store.h"

#define SENS_HALF 7               /* bar cells on each side of the base */

static int sens_exec(cmd_ctx *, int, char **);

static const cmd_opt sens_opt_by = {
	.name = "--by", .arg = "FRACTION", .kind = CMD_OPT_QTY,
	.qty = AS_QTY_FRACTION, .unit = "%",
	.help = "each parameter lowered and raised by this (default 10 %; "
	        "a bare number is in %)",
};
static const cmd_opt sens_opt_csv = {
	.name = "--csv", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "a row per start of the table (parameter, point, its value, "
	        "the metric) to FILE (- for standard output)",
};
static const cmd_opt sens_opt_summary = {
	.name = "--summary", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "a row per parameter (its ends, swing, rank, shape and Sobol "
	        "indices) to FILE (- for standard output)",
};
static const cmd_opt sens_opt_sobol = {
	.name = "--sobol", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = AS_SOBOL_MIN_N, .hi = AS_SOBOL_MAX_N, .what = "the rows",
	.why = "each row costs k + 2 starts",
	.help = "also the first-order and total Sobol indices over the "
	        "ensemble's bounds, Saltelli's N (k + 2) starts, 95 % intervals",
};
static const cmd_opt sens_opt_seed = {
	.name = "--seed", .arg = "S", .kind = CMD_OPT_LONG, .lo = 0,
	.hi = 2147483647,
	.help = "the seed of the Sobol sample and its bootstrap (default 1)",
};
static const cmd_opt sens_opt_threads = {
	.name = "--threads", .arg = "T", .kind = CMD_OPT_LONG, .lo = 1,
	.hi = 256,
	.help = "threads for the Sobol starts (default one per core; the "
	        "indices do not change)",
};
static const cmd_opt *const sens_opts[] = {
	&sens_opt_by, &sens_opt_csv, &sens_opt_summary, &sens_opt_sobol,
	&sens_opt_seed, &sens_opt_threads, NULL
};


const cmd_entry cmd_sensitivity_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"sensitivity", NULL, "campaigns", 1, -1, "METRIC [PARAM...]",
	"which parameter matters: each changed alone by --by F (10 %), "
	"METRIC (a start's number, or starts) largest change first; "
	"--sobol N: variance-based indices",
	sens_exec,
	cpl_args_sensitivity, sens_opts
};

static void
sens_number(char *buf, size_t len, double v, const char *unit)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else if (strcmp(unit, "starts") == 0)
		snprintf(buf, len, "%.0f start%s", v, v == 1.0 ? "" : "s");
	else
		snprintf(buf, len, "%.6g%s%s", v, unit[0] ? " " : "", unit);
}

/* The row's two changes about the base, scaled so the largest swing of
 * the table fills SENS_HALF cells. */
static void
sens_bar(char *buf, const as_sensitivity *s, const as_sens_row *r,
         double scale)
{
	double d[2] = { r->m_low - s->m_base, r->m_high - s->m_base };

	memset(buf, ' ', 2 * SENS_HALF + 1);
	buf[SENS_HALF] = '|';
	buf[2 * SENS_HALF + 1] = '\0';
	for (int k = 0; k < 2; k++) {
		int cells;

		/* an end that prints as the base is no change: no sign */
		if (!isfinite(d[k]) || scale <= 0.0 ||
		    (k ? r->dir_high : r->dir_low) == 0)
			continue;
		cells = (int)lround(fabs(d[k]) / scale * SENS_HALF);
		if (cells == 0 && d[k] != 0.0)
			cells = 1;
		for (int c = 1; c <= cells && c <= SENS_HALF; c++) {
			int at = d[k] < 0 ? SENS_HALF - c : SENS_HALF + c;

			/* where both runs go the same way, the larger shows both */
			buf[at] = buf[at] == ' ' ? (k ? '+' : '-') : '*';
		}
	}
}

/* The text, on the output, or on stderr when a table is there. */
void
sens_say(cmd_ctx *ctx, const sens_args *a, const char *fmt, ...)
{
	char buf[1024];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	if (a->to_err) {
		fputs(buf, ctx->io.err);
		fflush(ctx->io.err);
	} else {
		ctx_printf(ctx, "%s", buf);
	}
}

static void
sens_table(cmd_ctx *ctx, const sens_args *a, const as_sensitivity *s)
{
	char lo[48], hi[48], bar[2 * SENS_HALF + 2], base[48];
	char h_lo[24], h_hi[24];
	double scale = 0.0;
	int rough = 0;

	for (int i = 0; i < s->n; i++)
		if (isfinite(s->row[i].swing) && s->row[i].swing > scale)
			scale = s->row[i].swing;
	sens_number(base, sizeof base, s->m_base, s->unit);
	sens_say(ctx, a, "sensitivity of %s to each parameter alone, -%g %% and "
	    "+%g %%: %s at the scenario as set (%d starts simulated)\n",
	    s->metric, s->by * 100.0, s->by * 100.0, base, s->sims);
	snprintf(h_lo, sizeof h_lo, "at -%g %%", s->by * 100.0);
	snprintf(h_hi, sizeof h_hi, "at +%g %%", s->by * 100.0);
	sens_say(ctx, a, "%-21s %-13s %-13s %-13s %s\n", "parameter", "as set",
	    h_lo, h_hi, "change (-/+)");
	for (int i = 0; i < s->n; i++) {
		const as_sens_row *r = &s->row[i];

		sens_number(lo, sizeof lo, r->m_low, s->unit);
		sens_number(hi, sizeof hi, r->m_high, s->unit);
		sens_bar(bar, s, r, scale);
		sens_say(ctx, a, "%-21s %-13s %-13s %-13s %s\n", r->param, r->base, lo,
		    hi, bar);
		if (r->note[0])
			sens_say(ctx, a, "  %s: %s\n", r->param, r->note);
		if (r->shape[0])
			sens_say(ctx, a, "  %s: %s\n", r->param, r->shape);
		rough += r->smooth == 0 && r->shape[0];
	}
	sens_say(ctx, a, "change: left lower, right higher than as set; - with the "
	    "parameter lowered, + raised, * both; none: no change to the digits "
	    "shown\n");
	if (rough > 0)
		sens_say(ctx, a, "%d of %d parameters %s not smooth over the range "
		    "(%d points each): %s; --sobol N ranks by variance "
		    "instead\n", rough, s->n, rough == 1 ? "is" : "are",
		    AS_SENS_PTS, rough == 1 ? "its bar is two samples, not a "
		    "slope" : "their bars are two samples, not slopes");
}

static int
sens_parse(cmd_ctx *ctx, int argc, char **argv, sens_args *a)
{
	cmd_optval v;

	memset(a, 0, sizeof *a);
	a->by = 0.1;
	a->seed = 1;
	for (int i = 2; i < argc; i++) {
		if (argv[i][0] != '-') {
			if (a->n == AS_SENS_MAX)
				return ctx_error(ctx, "sensitivity: at most %d "
				                 "parameters", AS_SENS_MAX);
			a->params[a->n++] = argv[i];
			continue;
		}
		if (cmd_opt_read(ctx, "sensitivity", sens_opts, argc, argv, &i,
		                 &v) != CMD_OK)
			return CMD_ERROR;
		if (v.opt == &sens_opt_by)
			a->by = v.si;
		else if (v.opt == &sens_opt_csv)
			a->csv = v.text;
		else if (v.opt == &sens_opt_summary)
			a->summary = v.text;
		else if (v.opt == &sens_opt_sobol)
			a->sobol = v.n;
		else if (v.opt == &sens_opt_seed)
			a->seed = v.n;
		else
			a->threads = v.n;
	}
	if (a->csv != NULL && a->summary != NULL && strcmp(a->csv, "-") == 0 &&
	    strcmp(a->summary, "-") == 0)
		return ctx_error(ctx, "sensitivity: --csv - and --summary - are "
		                 "two tables: one file each (one may be -)");
	a->to_err = (a->csv != NULL && strcmp(a->csv, "-") == 0) ||
	            (a->summary != NULL && strcmp(a->summary, "-") == 0);
	return CMD_OK;
}

/* With --sobol and no parameter named, the table varies the ensemble's
 * bounded inputs too, so every index has its row. */
static void
sens_with_bounds(sens_args *a)
{
	if (a->n > 0 || a->sobol == 0)
		return;
	for (int i = 0; as_sens_default_params[i] != NULL; i++)
		a->params[a->n++] = as_sens_default_params[i];
	for (int b = 0; b < as_ens_bound_count() && a->n < AS_SENS_MAX; b++) {
		int seen = 0;

		for (int i = 0; i < a->n; i++)
			seen |= strcmp(a->params[i], as_ens_bounds[b].name) == 0;
		if (!seen)
			a->params[a->n++] = as_ens_bounds[b].name;
	}
}

static int
sens_exec(cmd_ctx *ctx, int argc, char **argv)
{
	as_sensitivity *s = malloc(sizeof *s);   /* tens of kB each */
	as_sens_sobol *so = malloc(sizeof *so);
	sens_result res = { s, NULL };
	sens_args a;
	char err[512];
	int st = CMD_ERROR, cut = 0, bad;

	if (s == NULL || so == NULL) {
		free(s), free(so);
		return ctx_error(ctx, "sensitivity: out of memory");
	}
	if (sens_parse(ctx, argc, argv, &a) != CMD_OK)
		goto out;
	sens_with_bounds(&a);
	if (as_sensitivity_run(ctx->ses.sc, argv[1], a.params, a.n, a.by, s,
	                       err, sizeof err) != 0) {
		ctx_error(ctx, "sensitivity: %s", err);
		goto out;
	}
	if (a.sobol > 0) {
		if (sens_sobol(ctx, &a, argv[1], so, &cut) != CMD_OK)
			goto out;
		res.sobol = cut ? NULL : so;
	}
	plot_store_sensitivity(ctx, s);   /* for `plot sensitivity' */
	if (sens_write_tables(ctx, &res, a.csv, a.summary) != CMD_OK)
		goto out;
	bad = sens_store_answers(ctx, &res);
	if (bad & 1)
		sens_say(ctx, &a, "sensitivity: a parameter's name is too long "
		         "for its answers' names (%d characters at most): those "
		         "are not stored\n", ANSWER_NAME_MAX - 1);
	if (bad & 2)
		sens_say(ctx, &a, "sensitivity: the session's answers are full "
		         "(%d): some of these are not stored\n", ANSWERS_MAX);
	sens_table(ctx, &a, s);
	if (res.sobol != NULL)
		sens_sobol_table(ctx, &a, res.sobol);
	st = CMD_OK;
out:
	free(s), free(so);
	return st;
}
