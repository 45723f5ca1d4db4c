/*
 * cmd-ensemble.c - `--ensemble N [--ensemble-seed S]' of campaign, size
 * and sweep: the options and the header that says what was varied and by
 * how much.  The campaign's ensemble is printed by
 * cmd-ensemble-campaign.c, the size's by cmd-ensemble-size.c, the
 * sweep's by cmd-ensemble-sweep.c.
 */
#include "cli/cmd-ensemble.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/ensemble.h"
#include "cli/cmd.h"
#include "cli/cmd-ensemble-impl.h"
#include "cli/report-html.h"

void
cmd_ens_init(cmd_ens *e)
{
	memset(e, 0, sizeof *e);
	e->seed = 1;
}

int
cmd_ens_take(cmd_ens *e, const cmd_optval *v)
{
	if (v->opt == &cmd_opt_ensemble) {
		e->members = v->n;
		return 1;
	}
	if (v->opt == &cmd_opt_ensemble_seed) {
		e->seed = v->n;
		e->seed_given = 1;
		return 1;
	}
	return 0;
}

int
cmd_ens_check(cmd_ctx *ctx, const char *cmd, const cmd_ens *e)
{
	if (e->seed_given && e->members == 0)
		return ctx_error(ctx, "%s: --ensemble-seed draws an ensemble's "
		                 "members: give --ensemble N with it", cmd);
	return CMD_OK;
}

void
ens_opts(cmd_ctx *ctx, const cmd_ens *e, const char *cmd, ens_progress *p,
         as_ens_opts *o)
{
	as_ens_opts_default(o, (int)e->members);
	o->seed = (uint64_t)e->seed;
	o->interrupt = ctx->interrupt;
	p->ctx = ctx;
	p->cmd = cmd;
	p->last_pct = -1;
	report_keep_ensemble(ctx, cmd, e->members, e->seed); /* for the page */
	/* on a terminal only, over itself, as the sweep shows its runs */
	if (ctx->io.interactive && ctx->io.source == NULL && !ctx->io.quiet &&
	    isatty(fileno(ctx->io.err))) {
		o->progress = ens_show_progress;
		o->ud = p;
	}
}

void
ens_show_progress(void *ud, int done, int total)
{
	ens_progress *p = ud;
	int pct = total > 0 ? (int)(100L * done / total) : 100;

	if (pct == p->last_pct && done != total)
		return;
	p->last_pct = pct;
	fprintf(p->ctx->io.err, "\r%s --ensemble: %d of %d %s (%d %%)%s", p->cmd,
	        done, total, strcmp(p->cmd, "sweep") == 0 ? "runs" : "members",
	        pct, done == total ? "\n" : "");
	fflush(p->ctx->io.err);
}

void
ens_header(cmd_ctx *ctx, const cmd_ens *e, int done, int to_err)
{
	char text[2048];
	int n, len;
	const as_ens_bound *b;
	as_ens_opts o;

	as_ens_opts_default(&o, (int)e->members);
	b = as_ens_table(&o, &n);
	char count[48];

	/* interrupted: the members that completed, of those asked for */
	if (done < e->members)
		snprintf(count, sizeof count, "%d of %ld", done, e->members);
	else
		snprintf(count, sizeof count, "%ld", e->members);
	len = snprintf(text, sizeof text, "ensemble: %s members, ensemble "
	               "seed %ld; each a copy of the scenario as run (the faults "
	               "above), times factors drawn uniformly per member:\n", count,
	               e->seed);
	for (int k = 0; k < n && len < (int)sizeof text; k++)
		len += snprintf(text + len, sizeof text - (size_t)len,
		                "  %-21s x%.2f .. x%.2f (+-%2.0f %%)  %s\n",
		                b[k].name, 1.0 - b[k].half, 1.0 + b[k].half,
		                100.0 * b[k].half, b[k].why);
	if (to_err) {
		fputs(text, ctx->io.err);
		fflush(ctx->io.err);
	} else {
		ctx_printf(ctx, "%s", text);
	}
}

/* The factors of member i as CSV fields after its number. */
void
ens_csv_factors(char *buf, size_t len, const double *f, int n)
{
	int at = 0;

	buf[0] = '\0';
	for (int k = 0; k < n && at < (int)len; k++)
		at += snprintf(buf + at, len - (size_t)at, ",%.6f", f[k]);
}

/* A factor's column: NAME_factor, a multiplier of the scenario's own
 * value, never NAME alone, which would read as a value in its unit. */
void
ens_csv_names_buf(char *buf, size_t len)
{
	int n, at = 0;
	as_ens_opts o;
	const as_ens_bound *b;

	as_ens_opts_default(&o, 2);
	b = as_ens_table(&o, &n);
	buf[0] = '\0';
	for (int k = 0; k < n && at < (int)len; k++)
		at += snprintf(buf + at, len - (size_t)at, ",%s_factor", b[k].name);
}

void
ens_csv_factor_header(FILE *fp)
{
	char names[2048];

	ens_csv_names_buf(names, sizeof names);
	fputs(names, fp);
}

void
ens_csv_factor_cells(FILE *fp, const double *f, int n)
{
	char cells[2048];

	ens_csv_factors(cells, sizeof cells, f, n);
	fputs(cells, fp);
}

/* Ctrl-C: what completed is printed as a smaller ensemble. */
int
ens_failed(cmd_ctx *ctx, const char *cmd, int st, const char *err)
{
	if (st == AS_CAMPAIGN_INTERRUPTED) {
		ctx_printf(ctx, "%s%s --ensemble: %s\n", ctx->io.interactive ? "\n" :
		           "", cmd, err);
		return 0;
	}
	ctx_error(ctx, "%s --ensemble: %s", cmd, err);
	return 1;
}
