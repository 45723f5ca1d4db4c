/*
 * report-html-keep.c - what the report page needs of a study that the
 * study's own results do not hold: how the designs of the last `compare'
 * differ (the compare keeps only their labels and starts), and which
 * ensemble ran last.  The studies hand it over as they finish; out of
 * memory only leaves it out of the page.
 */
#include "cli/report-html.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"

static report_keep *
rk_get(cmd_ctx *ctx)
{
	if (ctx->report == NULL)
		ctx->report = calloc(1, sizeof *ctx->report);
	return ctx->report;
}

/* Whether parameter name reads the same in every design. */
static int
rk_same(int n, const as_scenario *const scs[], const char *name)
{
	char a[640], b[640];

	if (as_scenario_format(scs[0], name, a, sizeof a) != 0)
		return 1;
	for (int k = 1; k < n; k++)
		if (as_scenario_format(scs[k], name, b, sizeof b) != 0 ||
		    strcmp(a, b) != 0)
			return 0;
	return 1;
}

static void
rk_diff_row(report_keep *rk, int n, const as_scenario *const scs[],
            const char *name)
{
	int r = rk->ndiffs++;

	snprintf(rk->param[r], sizeof rk->param[r], "%s", name);
	for (int k = 0; k < n; k++) {
		char *v = rk->value[r][k];

		if (strcmp(name, "faults") == 0)
			as_scenario_faults_line(scs[k], v, sizeof rk->value[r][k]);
		else if (as_scenario_show(scs[k], name, v,
		                          sizeof rk->value[r][k]) != 0)
			snprintf(v, sizeof rk->value[r][k], "?");
	}
}

void
report_keep_designs(cmd_ctx *ctx, int n, const as_scenario *const scs[],
                    const char *const labels[])
{
	report_keep *rk = rk_get(ctx);
	char fa[640], fb[640];

	if (rk == NULL)
		return;
	if (n > AS_COMPARE_MAX)
		n = AS_COMPARE_MAX;
	rk->ndesigns = n;
	rk->ndiffs = rk->ndiffs_all = 0;
	for (int k = 0; k < n; k++)
		snprintf(rk->label[k], sizeof rk->label[k], "%s", labels[k]);
	for (int i = 0; i < as_param_count() && n > 1; i++) {
		const char *name = as_param_at(i)->name;

		if (rk_same(n, scs, name))
			continue;
		if (rk->ndiffs < RK_DIFFS)
			rk_diff_row(rk, n, scs, name);
		rk->ndiffs_all++;
	}
	/* the faults are part of a design file too */
	as_scenario_faults_line(scs[0], fa, sizeof fa);
	for (int k = 1; k < n; k++) {
		as_scenario_faults_line(scs[k], fb, sizeof fb);
		if (strcmp(fa, fb) != 0) {
			if (rk->ndiffs < RK_DIFFS)
				rk_diff_row(rk, n, scs, "faults");
			rk->ndiffs_all++;
			break;
		}
	}
}

void
report_keep_ensemble(cmd_ctx *ctx, const char *cmd, long members,
                     long seed)
{
	report_keep *rk = rk_get(ctx);

	if (rk == NULL)
		return;
	snprintf(rk->ens_cmd, sizeof rk->ens_cmd, "%s", cmd);
	rk->ens_members = members;
	rk->ens_seed = seed;
	rk->have_ens = 1;
}

void
report_keep_free(report_keep *rk)
{
	free(rk);
}
