/*
 * runs.c - keeping the record of every start of the session as it reaches
 * its outcome (or is abandoned), for the `runs' command.
 */
#include "cli/runs.h"

#include "airstart/params.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static runs_list *
runs_get(cmd_ctx *ctx)
{
	if (ctx->runs == NULL)
		ctx->runs = calloc(1, sizeof *ctx->runs);
	return ctx->runs;
}

/* The settings of ctx->sc that differ from the scenario as loaded, as
 * "name value (scenario value); ...". */
static void
runs_settings(const cmd_ctx *ctx, char *buf, size_t len)
{
	char now[256], was[256];
	size_t used = 0;

	buf[0] = '\0';
	if (ctx->loaded == NULL)
		return;
	for (int i = 0; i < as_param_count() && used + 1 < len; i++) {
		const char *name = as_param_at(i)->name;
		int k;

		if (as_scenario_same_at(ctx->sc, ctx->loaded, i) ||
		    as_scenario_format(ctx->sc, name, now, sizeof now) != 0 ||
		    as_scenario_format(ctx->loaded, name, was, sizeof was) != 0 ||
		    strcmp(now, was) == 0)
			continue;
		k = snprintf(buf + used, len - used, "%s%s %s (scenario %s)",
		             used ? "; " : "", name, now, was);
		if (k < 0 || (size_t)k >= len - used) {
			buf[used] = '\0';   /* the whole entry or none */
			break;
		}
		used += (size_t)k;
	}
}

/* The record's events and alarms from the simulation as it is now. */
static void
runs_refresh(run_record *r, const as_sim *s)
{
	int n = as_sim_event_count(s);

	r->events_total = n;
	r->n_events = n < RUN_EVENTS_MAX ? n : RUN_EVENTS_MAX;
	for (int i = 0; i < r->n_events; i++)
		r->events[i] = *as_sim_event_at(s, i);
	r->n_alarms = as_sim_alarm_count(s);
	if (r->n_alarms > AS_MAX_ALARMS)
		r->n_alarms = AS_MAX_ALARMS;
	for (int i = 0; i < r->n_alarms; i++)
		as_sim_alarm_at(s, i, &r->alarms[i]);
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
	r->m = *m;
	r->score = ctx->ex.state == EX_RUNNING || ctx->ex.state == EX_ENDED ?
	           as_assess_score(&ctx->ex.as) : NAN;
	runs_settings(ctx, r->settings, sizeof r->settings);
	(void)as_scenario_faults_line(ctx->sc, r->faults, sizeof r->faults);
	runs_refresh(r, ctx->sim);
	rl->last_sim = ctx->sim;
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
	d->last_sim = NULL;   /* the copy's simulation is another one */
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

	/* the last start recorded, still the current one: its alarms are
	 * acknowledged and cleared after the outcome */
	if (ctx->runs != NULL && ctx->runs->n > 0 && ctx->sim != NULL &&
	    ctx->runs->last_sim == (const void *)ctx->sim)
		runs_refresh(&ctx->runs->r[ctx->runs->n - 1], ctx->sim);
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
