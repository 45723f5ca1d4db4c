/*
 * runs.c - keeping the record of every start of the session as it reaches
 * its outcome (or is abandoned), for the `runs' command.
 */
#include "cli/runs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static runs_list *
runs_get(cmd_ctx *ctx)
{
	if (ctx->runs == NULL)
		ctx->runs = calloc(1, sizeof *ctx->runs);
	return ctx->runs;
}

static void
runs_add(cmd_ctx *ctx, const char *outcome)
{
	runs_list *rl = ctx->runs;
	const as_metrics *m = as_sim_metrics(ctx->sim);
	run_record *r;

	rl->pending = 0;
	if (rl->n == rl->cap) {
		int cap = rl->cap ? rl->cap * 2 : 16;
		run_record *nr = realloc(rl->r, (size_t)cap * sizeof *nr);

		if (nr == NULL)
			return;
		rl->r = nr;
		rl->cap = cap;
	}
	r = &rl->r[rl->n++];
	memset(r, 0, sizeof *r);
	r->number = rl->n;
	snprintf(r->scenario, sizeof r->scenario, "%s",
	         as_scenario_name(ctx->sc));
	snprintf(r->mode, sizeof r->mode, "%s", rl->mode);
	r->bottle_start_bar = m->bottle_start_bar;
	r->bottle_end_bar = m->bottle_end_bar;
	r->air_used_kg = m->air_used_kg;
	r->t_fuel_on_s = m->t_fuel_on_s;
	snprintf(r->outcome, sizeof r->outcome, "%s", outcome);
	snprintf(r->reason, sizeof r->reason, "%s", m->reason);
}

void
runs_free(runs_list *rl)
{
	if (rl == NULL)
		return;
	free(rl->r);
	free(rl);
}

runs_list *
runs_dup(const runs_list *rl)
{
	runs_list *d;

	if (rl == NULL || (d = malloc(sizeof *d)) == NULL)
		return NULL;
	*d = *rl;
	d->r = NULL;
	d->cap = rl->n;
	if (rl->n > 0) {
		d->r = malloc((size_t)rl->n * sizeof d->r[0]);
		if (d->r == NULL) {
			free(d);
			return NULL;
		}
		memcpy(d->r, rl->r, (size_t)rl->n * sizeof d->r[0]);
	}
	return d;
}

void
runs_begin(cmd_ctx *ctx)
{
	runs_list *rl = runs_get(ctx);

	if (rl == NULL)
		return;
	rl->pending = 1;
	if (as_scenario_format(ctx->sc, "control.mode", rl->mode,
	                       sizeof rl->mode) != 0)
		snprintf(rl->mode, sizeof rl->mode, "?");
}

void
runs_check(cmd_ctx *ctx)
{
	const as_metrics *m;

	if (ctx->runs == NULL || !ctx->runs->pending || ctx->sim == NULL)
		return;
	m = as_sim_metrics(ctx->sim);
	if (m->ended)
		runs_add(ctx, m->success ? "success" : "failure");
}

void
runs_abandon(cmd_ctx *ctx)
{
	runs_check(ctx);
	if (ctx->runs != NULL && ctx->runs->pending && ctx->sim != NULL)
		runs_add(ctx, "unfinished");
}
