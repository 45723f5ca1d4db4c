/*
 * cmd-sensitivity.c - `sensitivity METRIC [PARAM ...] [--by 10%]': the
 * library's one-at-a-time study (as_sensitivity_run) as a tornado table:
 * largest swing first, each run's change drawn about the base, '-' for
 * the parameter lowered, '+' for it raised ('*' where both go the same
 * way), in 80 columns; kept for `plot sensitivity', its picture.
 */
#include "cli/cmd.h"
#include "cli/cmd-opt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/sensitivity.h"
#include "cli/plot-store.h"

#define SENS_HALF 7               /* bar cells on each side of the base */

static int sens_exec(cmd_ctx *, int, char **);

static const cmd_opt sens_opt_by = {
	.name = "--by", .arg = "FRACTION", .kind = CMD_OPT_QTY,
	.qty = AS_QTY_FRACTION, .unit = "%",
	.help = "each parameter lowered and raised by this (default 10 %; "
	        "a number with % or a bare fraction below 1)",
};
static const cmd_opt *const sens_opts[] = { &sens_opt_by, NULL };

const cmd_entry cmd_sensitivity_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"sensitivity", NULL, "campaigns", 1, -1, "METRIC [PARAM...]",
	"which parameter matters: each changed alone by --by F (10 %), "
	"METRIC (a start's number, or starts) largest change first",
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

static int
sens_exec(cmd_ctx *ctx, int argc, char **argv)
{
	const char *params[AS_SENS_MAX];
	char err[512], lo[48], hi[48], bar[2 * SENS_HALF + 2], base[48];
	char h_lo[24], h_hi[24];
	as_sensitivity s;
	double by = 0.1, scale = 0.0;
	cmd_optval v;
	int n = 0;

	for (int i = 2; i < argc; i++) {
		if (argv[i][0] == '-') {
			/* --by is its one option */
			if (cmd_opt_read(ctx, "sensitivity", sens_opts, argc, argv,
			                 &i, &v) != CMD_OK)
				return CMD_ERROR;
			by = v.si;
		} else if (n == AS_SENS_MAX) {
			return ctx_error(ctx, "sensitivity: at most %d parameters",
			                 AS_SENS_MAX);
		} else {
			params[n++] = argv[i];
		}
	}
	if (as_sensitivity_run(ctx->ses.sc, argv[1], params, n, by, &s, err,
	                       sizeof err) != 0)
		return ctx_error(ctx, "sensitivity: %s", err);
	plot_store_sensitivity(ctx, &s);   /* for `plot sensitivity' */
	for (int i = 0; i < s.n; i++)
		if (isfinite(s.row[i].swing) && s.row[i].swing > scale)
			scale = s.row[i].swing;
	sens_number(base, sizeof base, s.m_base, s.unit);
	ctx_printf(ctx, "sensitivity of %s to each parameter alone, -%g %% and "
	           "+%g %%: %s at the scenario as set (%d starts simulated)\n",
	           s.metric, by * 100.0, by * 100.0, base, s.sims);
	snprintf(h_lo, sizeof h_lo, "at -%g %%", by * 100.0);
	snprintf(h_hi, sizeof h_hi, "at +%g %%", by * 100.0);
	ctx_printf(ctx, "%-21s %-13s %-13s %-13s %s\n", "parameter", "as set",
	           h_lo, h_hi, "change (-/+)");
	for (int i = 0; i < s.n; i++) {
		const as_sens_row *r = &s.row[i];

		sens_number(lo, sizeof lo, r->m_low, s.unit);
		sens_number(hi, sizeof hi, r->m_high, s.unit);
		sens_bar(bar, &s, r, scale);
		ctx_printf(ctx, "%-21s %-13s %-13s %-13s %s\n", r->param, r->base,
		           lo, hi, bar);
		if (r->note[0])
			ctx_printf(ctx, "  %s: %s\n", r->param, r->note);
		if (r->shape[0])
			ctx_printf(ctx, "  %s: %s\n", r->param, r->shape);
	}
	ctx_printf(ctx, "change: left lower, right higher than as set; - with "
	           "the parameter lowered, + raised, * both\n");
	return CMD_OK;
}
