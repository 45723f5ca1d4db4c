/*
 * cmd-ensemble.c - `--ensemble N [--ensemble-seed S]' of campaign and
 * size: the options, the header that says what was varied and by how
 * much, and the campaign's spread (starts per receiver as counts of
 * members, the air per start).  The size's ensemble is printed by
 * cmd-ensemble-size.c, the sweep's by cmd-ensemble-sweep.c.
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

void
ens_csv_names(cmd_ctx *ctx)
{
	int n;
	as_ens_opts o;
	const as_ens_bound *b;

	as_ens_opts_default(&o, 2);
	b = as_ens_table(&o, &n);
	for (int k = 0; k < n; k++)
		ctx_printf(ctx, ",%s", b[k].name);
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

static void
ens_campaign_csv(cmd_ctx *ctx, const as_ens_campaign *c,
                 const as_ens_bin *bins, int nbins)
{
	char f[1024];

	ctx_printf(ctx, "member");
	ens_csv_names(ctx);
	ctx_printf(ctx, ",starts_ok,starts,air_used_kg,air_per_start_kg\n");
	for (int i = 0; i < c->n; i++) {
		ens_csv_factors(f, sizeof f, c->factor + (size_t)i *
		                (size_t)c->nbounds, c->nbounds);
		ctx_printf(ctx, "%d%s,%d,%d,%.6g,%.6g\n", i + 1, f,
		           c->starts_ok[i], c->starts[i], c->air_kg[i],
		           c->air_per_start_kg[i]);
	}
	ctx_printf(ctx, "\nstarts_ok,members,fraction\n");
	for (int b = 0; b < nbins; b++)
		ctx_printf(ctx, "%d,%d,%.6g\n", bins[b].value, bins[b].count,
		           (double)bins[b].count / c->n);
}

static void
ens_campaign_table(cmd_ctx *ctx, const as_ens_campaign *c,
                   const as_ens_bin *bins, int nbins, int max)
{
	const double *a = c->air_per_start_kg;
	int at_max = 0;

	ctx_printf(ctx, "starts per receiver:");
	for (int b = 0; b < nbins; b++)
		ctx_printf(ctx, "%s %d in %.0f %% (%d/%d)", b ? "," : "",
		           bins[b].value, 100.0 * bins[b].count / c->n,
		           bins[b].count, c->n);
	if (isnan(as_ens_quantile(a, c->n, 0.5)))
		ctx_printf(ctx, "\nair per start: - (no member started)\n");
	else
		ctx_printf(ctx, "\nair per start: min %.3f kg, median %.3f kg, "
		           "max %.3f kg (each member's successful starts' mean)\n",
		           as_ens_quantile(a, c->n, 1e-9),
		           as_ens_quantile(a, c->n, 0.5),
		           as_ens_quantile(a, c->n, 1.0));
	/* a member that ran --max starts was cut there: its count is a floor
	 * (one that ended without a failure was refused by the low-air
	 * interlock, as the start button would) */
	for (int i = 0; i < c->n; i++)
		at_max += c->starts[i] >= max;
	if (at_max > 0)
		ctx_printf(ctx, "%d of %d members reached --max %d starts without "
		           "a failure: the receiver holds at least that\n", at_max,
		           c->n, max);
}

int
cmd_ens_campaign(cmd_ctx *ctx, const cmd_ens *e, const as_campaign_opts *o,
                 int no_faults, int csv)
{
	as_scenario *own;
	const as_scenario *sc = cmd_fault_scenario(ctx, "campaign", no_faults,
	                                           &own);
	as_ens_bin *bins = NULL;
	as_ens_campaign c;
	ens_progress prog;
	as_ens_opts eo;
	char err[512];
	int st, nbins;

	if (sc == NULL)
		return CMD_ERROR;
	ens_opts(ctx, e, "campaign", &prog, &eo);
	st = as_ens_campaign_run(sc, o, &eo, &c, err, sizeof err);
	if (st != 0 && ens_failed(ctx, "campaign", st, err)) {
		as_scenario_free(own);
		as_ens_campaign_free(&c);
		return CMD_ERROR;
	}
	cmd_faults_line(ctx, sc, no_faults, csv);
	as_scenario_free(own);
	ens_header(ctx, e, c.n, csv);
	/* a bin per member at most: every count is kept */
	bins = calloc((size_t)c.n + 1, sizeof *bins);
	if (bins == NULL) {
		as_ens_campaign_free(&c);
		return ctx_error(ctx, "campaign --ensemble: out of memory");
	}
	nbins = as_ens_histogram(c.starts_ok, c.n, bins, c.n);
	if (c.n == 0)
		ctx_printf(ctx, "campaign --ensemble: no member completed\n");
	else if (csv)
		ens_campaign_csv(ctx, &c, bins, nbins);
	else
		ens_campaign_table(ctx, &c, bins, nbins, o->max_starts);
	free(bins);
	as_ens_campaign_free(&c);
	return CMD_OK;
}
