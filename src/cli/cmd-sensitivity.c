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
#include <string.h>
#include <unistd.h>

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

typedef struct sens_args {
	const char *params[AS_SENS_MAX];
	int n;
	double by;
	const char *csv, *summary;
	long sobol, seed, threads;
	int to_err;            /* a table on the output: the text to stderr */
} sens_args;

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
static void CTX_PRINTFLIKE(3, 4)
say(cmd_ctx *ctx, const sens_args *a, const char *fmt, ...)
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
	say(ctx, a, "sensitivity of %s to each parameter alone, -%g %% and "
	    "+%g %%: %s at the scenario as set (%d starts simulated)\n",
	    s->metric, s->by * 100.0, s->by * 100.0, base, s->sims);
	snprintf(h_lo, sizeof h_lo, "at -%g %%", s->by * 100.0);
	snprintf(h_hi, sizeof h_hi, "at +%g %%", s->by * 100.0);
	say(ctx, a, "%-21s %-13s %-13s %-13s %s\n", "parameter", "as set",
	    h_lo, h_hi, "change (-/+)");
	for (int i = 0; i < s->n; i++) {
		const as_sens_row *r = &s->row[i];

		sens_number(lo, sizeof lo, r->m_low, s->unit);
		sens_number(hi, sizeof hi, r->m_high, s->unit);
		sens_bar(bar, s, r, scale);
		say(ctx, a, "%-21s %-13s %-13s %-13s %s\n", r->param, r->base, lo,
		    hi, bar);
		if (r->note[0])
			say(ctx, a, "  %s: %s\n", r->param, r->note);
		if (r->shape[0])
			say(ctx, a, "  %s: %s\n", r->param, r->shape);
		rough += r->smooth == 0 && r->shape[0];
	}
	say(ctx, a, "change: left lower, right higher than as set; - with the "
	    "parameter lowered, + raised, * both; none: no change to the digits "
	    "shown\n");
	if (rough > 0)
		say(ctx, a, "%d of %d parameters %s not smooth over the range "
		    "(%d points each): %s; --sobol N ranks by variance "
		    "instead\n", rough, s->n, rough == 1 ? "is" : "are",
		    AS_SENS_PTS, rough == 1 ? "its bar is two samples, not a "
		    "slope" : "their bars are two samples, not slopes");
}

static void
sobol_table(cmd_ctx *ctx, const sens_args *a, const as_sens_sobol *so)
{
	int neg = 0;

	say(ctx, a, "Sobol indices of %s over the ensemble's bounds: Saltelli, "
	    "N %d (%d starts, %d inputs; %d rows used), %g %% bootstrap "
	    "intervals\n", so->metric, so->s.n, so->sims, so->k, so->s.used,
	    so->s.level * 100.0);
	say(ctx, a, "%-21s %-8s %-25s %s\n", "parameter", "bound",
	    "S1 (first order)", "ST (total)");
	for (int t = 0; t < so->k; t++) {
		int q = so->rank[t];
		const as_sobol_index *x = &so->s.ix[q];
		char b[32], s1[48], st[48];

		snprintf(b, sizeof b, "+-%g %%", so->half[q] * 100.0);
		snprintf(s1, sizeof s1, "%.3f [%.3f, %.3f]", x->s1, x->s1_lo,
		         x->s1_hi);
		snprintf(st, sizeof st, "%.3f [%.3f, %.3f]", x->st, x->st_lo,
		         x->st_hi);
		say(ctx, a, "%-21s %-8s %-25s %s\n", so->param[q], b, s1, st);
		neg += x->s1 < 0.0;
	}
	say(ctx, a, "ranked by ST, the share of the variance of %s (sd %.4g "
	    "%s) each parameter takes part in, alone (S1) or with others\n",
	    so->metric, sqrt(so->s.var), so->unit);
	if (neg > 0)
		say(ctx, a, "an S1 below 0 is the estimator's noise about a small "
		    "index: a larger N narrows it\n");
	if (so->unbounded[0])
		say(ctx, a, "not in the indices (no bound the ensemble states): "
		    "%s\n", so->unbounded);
}

typedef struct sens_progress {
	cmd_ctx *ctx;
	int last_pct;
} sens_progress;

/* On a terminal only, and over itself, as the sweep shows its runs. */
static void
sens_show_progress(void *ud, int done, int total)
{
	sens_progress *p = ud;
	int pct = total > 0 ? (int)(100L * done / total) : 100;

	if (pct == p->last_pct && done != total)
		return;
	p->last_pct = pct;
	fprintf(p->ctx->io.err, "\rsensitivity --sobol: %d of %d starts "
	        "(%d %%)%s", done, total, pct, done == total ? "\n" : "");
	fflush(p->ctx->io.err);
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
static int
sens_with_bounds(sens_args *a)
{
	if (a->n > 0 || a->sobol == 0)
		return 0;
	for (int i = 0; as_sens_default_params[i] != NULL; i++)
		a->params[a->n++] = as_sens_default_params[i];
	for (int b = 0; b < as_ens_bound_count() && a->n < AS_SENS_MAX; b++) {
		int seen = 0;

		for (int i = 0; i < a->n; i++)
			seen |= strcmp(a->params[i], as_ens_bounds[b].name) == 0;
		if (!seen)
			a->params[a->n++] = as_ens_bounds[b].name;
	}
	return 0;
}

static int
sens_exec(cmd_ctx *ctx, int argc, char **argv)
{
	static as_sensitivity s;     /* large: off the stack */
	static as_sens_sobol so;
	sens_progress prog = { ctx, -1 };
	sens_result res = { &s, NULL };
	sens_args a;
	char err[512];

	if (sens_parse(ctx, argc, argv, &a) != CMD_OK)
		return CMD_ERROR;
	sens_with_bounds(&a);
	if (as_sensitivity_run(ctx->ses.sc, argv[1], a.params, a.n, a.by, &s,
	                       err, sizeof err) != 0)
		return ctx_error(ctx, "sensitivity: %s", err);
	if (a.sobol > 0) {
		as_sens_sobol_opts o = { .n = (int)a.sobol,
		                         .seed = (uint64_t)a.seed,
		                         .threads = (int)a.threads,
		                         .interrupt = ctx->interrupt };
		int rc;

		if (ctx->io.interactive && ctx->io.source == NULL &&
		    !ctx->io.quiet && isatty(fileno(ctx->io.err))) {
			o.progress = sens_show_progress;
			o.ud = &prog;
		}
		rc = as_sens_sobol_run(ctx->ses.sc, argv[1], a.params, a.n, &o,
		                       &so, err, sizeof err);
		if (rc != 0)
			return ctx_error(ctx, "sensitivity: %s", err);
		res.sobol = &so;
	}
	plot_store_sensitivity(ctx, &s);   /* for `plot sensitivity' */
	if (sens_write_tables(ctx, &res, a.csv, a.summary) != CMD_OK)
		return CMD_ERROR;
	if (sens_store_answers(ctx, &res) != 0)
		say(ctx, &a, "sensitivity: a parameter's name is too long for "
		    "its answers' names (%d characters at most): those are not "
		    "stored\n", ANSWER_NAME_MAX - 1);
	sens_table(ctx, &a, &s);
	if (res.sobol != NULL)
		sobol_table(ctx, &a, res.sobol);
	return CMD_OK;
}
