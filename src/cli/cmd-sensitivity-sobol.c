/*
 * cmd-sensitivity-sobol.c - `sensitivity --sobol N': the library's
 * variance-based indices (as_sens_sobol_run) run with the sweep's kind of
 * progress line, and their table, largest total index first.
 */
#include "cli/cmd-sensitivity.h"

#include <math.h>
#include <stdio.h>
#include <unistd.h>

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

/* The Sobol indices into so: CMD_OK, CMD_ERROR (said), or CMD_OK with
 * *cut set when Ctrl-C stopped them (the table still stands). */
int
sens_sobol(cmd_ctx *ctx, const sens_args *a, const char *metric,
           as_sens_sobol *so, int *cut)
{
	sens_progress prog = { ctx, -1 };
	as_sens_sobol_opts o = { .n = (int)a->sobol, .seed = (uint64_t)a->seed,
	                         .threads = (int)a->threads,
	                         .interrupt = ctx->interrupt };
	char err[512];
	int rc;

	if (ctx->io.interactive && ctx->io.source == NULL && !ctx->io.quiet &&
	    isatty(fileno(ctx->io.err))) {
		o.progress = sens_show_progress;
		o.ud = &prog;
	}
	rc = as_sens_sobol_run(ctx->ses.sc, metric, a->params, a->n, &o, so,
	                       err, sizeof err);
	*cut = rc == AS_CAMPAIGN_INTERRUPTED;
	if (rc != 0 && !*cut)
		return ctx_error(ctx, "sensitivity: %s", err);
	if (*cut)
		sens_say(ctx, a, "%ssensitivity --sobol: %s: no indices\n",
		    o.progress != NULL ? "\n" : "", err);
	return CMD_OK;
}

void
sens_sobol_table(cmd_ctx *ctx, const sens_args *a, const as_sens_sobol *so)
{
	int neg = 0;

	sens_say(ctx, a, "Sobol indices of %s over the ensemble's bounds: Saltelli, "
	    "N %d (%d starts, %d inputs; %d rows used), %g %% bootstrap "
	    "intervals\n", so->metric, so->s.n, so->sims, so->k, so->s.used,
	    so->s.level * 100.0);
	sens_say(ctx, a, "%-21s %-8s %-25s %s\n", "parameter", "bound",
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
		sens_say(ctx, a, "%-21s %-8s %-25s %s\n", so->param[q], b, s1, st);
		neg += x->s1 < 0.0;
	}
	sens_say(ctx, a, "ranked by ST, the share of the variance of %s (sd %.4g "
	    "%s) each parameter takes part in, alone (S1) or with others\n",
	    so->metric, sqrt(so->s.var), so->unit);
	if (neg > 0)
		sens_say(ctx, a, "an S1 below 0 is the estimator's noise about a small "
		    "index: a larger N narrows it\n");
	if (so->unbounded[0])
		sens_say(ctx, a, "not in the indices (no bound the ensemble states): "
		    "%s\n", so->unbounded);
}
