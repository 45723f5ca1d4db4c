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

/* Room for n more items of size sz in the pool *base (*count used of
 * *cap); 0, or -1 out of memory with the pool as it was. */
static int
pool_room(void **base, int count, int *cap, int n, size_t sz)
{
	void *nb;
	int c = *cap;

	if (count + n <= c)
		return 0;
	while (count + n > c)
		c = c ? 2 * c : 64;
	if ((nb = realloc(*base, (size_t)c * sz)) == NULL)
		return -1;
	*base = nb;
	*cap = c;
	return 0;
}

/* The last record's events and alarms from the simulation as it is now:
 * its runs are the pools' ends, so they are written over (out of memory,
 * what did not fit is left out: the list is a convenience). */
static void
runs_refresh(runs_list *rl, run_record *r, const as_sim *s)
{
	int n = as_sim_event_count(s), na = as_sim_alarm_count(s);

	r->events_total = n;
	if (n > RUN_EVENTS_MAX)
		n = RUN_EVENTS_MAX;
	if (na > AS_MAX_ALARMS)
		na = AS_MAX_ALARMS;
	rl->nev = r->ev0;
	if (pool_room((void **)&rl->ev, rl->nev, &rl->cap_ev, n,
	              sizeof rl->ev[0]) != 0)
		n = 0;
	for (int i = 0; i < n; i++)
		rl->ev[rl->nev + i] = *as_sim_event_at(s, i);
	r->n_events = n;
	rl->nev += n;
	rl->nal = r->al0;
	if (pool_room((void **)&rl->al, rl->nal, &rl->cap_al, na,
	              sizeof rl->al[0]) != 0)
		na = 0;
	for (int i = 0; i < na; i++)
		as_sim_alarm_at(s, i, &rl->al[rl->nal + i]);
	r->n_alarms = na;
	rl->nal += na;
}

const as_event *
runs_event(const runs_list *rl, const run_record *r, int i)
{
	return &rl->ev[r->ev0 + i];
}

const as_alarm_info *
runs_alarm(const runs_list *rl, const run_record *r, int i)
{
	return &rl->al[r->al0 + i];
}

int
runs_valid(const runs_list *rl, char *err, size_t errlen)
{
	int ev = 0, al = 0;

	if (rl->n < 0 || rl->nev < 0 || rl->nal < 0 ||
	    (rl->n > 0 && rl->r == NULL) || (rl->nev > 0 && rl->ev == NULL) ||
	    (rl->nal > 0 && rl->al == NULL)) {
		snprintf(err, errlen, "%d starts, %d events, %d alarms: not "
		         "what the records hold", rl->n, rl->nev, rl->nal);
		return -1;
	}
	for (int i = 0; i < rl->n; i++) {
		const run_record *r = &rl->r[i];

		if (r->ev0 != ev || r->n_events < 0 ||
		    r->n_events > RUN_EVENTS_MAX ||
		    r->n_events > rl->nev - ev || r->al0 != al ||
		    r->n_alarms < 0 || r->n_alarms > AS_MAX_ALARMS ||
		    r->n_alarms > rl->nal - al) {
			snprintf(err, errlen, "start %d: its events or alarms lie "
			         "outside the kept ones", i + 1);
			return -1;
		}
		ev += r->n_events;
		al += r->n_alarms;
	}
	if (ev != rl->nev || al != rl->nal) {
		snprintf(err, errlen, "%d events and %d alarms kept, %d and %d "
		         "belong to a start", rl->nev, rl->nal, ev, al);
		return -1;
	}
	return 0;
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
	r->ev0 = rl->nev;
	r->al0 = rl->nal;
	runs_refresh(rl, r, ctx->sim);
	rl->last_sim = ctx->sim;
}

void
runs_free(runs_list *rl)
{
	if (rl == NULL)
		return;
	free(rl->r);
	free(rl->ev);
	free(rl->al);
	free(rl);
}

/* A copy of the n items of size sz at p (NULL for none); -1 out of
 * memory. */
static int
copy_out(void **dst, const void *p, int n, size_t sz)
{
	*dst = NULL;
	if (n <= 0)
		return 0;
	if ((*dst = malloc((size_t)n * sz)) == NULL)
		return -1;
	memcpy(*dst, p, (size_t)n * sz);
	return 0;
}

runs_list *
runs_dup(const runs_list *rl)
{
	runs_list *d;

	if (rl == NULL || (d = malloc(sizeof *d)) == NULL)
		return NULL;
	*d = *rl;
	d->last_sim = NULL;   /* the copy's simulation is another one */
	d->cap = rl->n;
	d->cap_ev = rl->nev;
	d->cap_al = rl->nal;
	d->ev = NULL;
	d->al = NULL;
	if (copy_out((void **)&d->r, rl->r, rl->n, sizeof rl->r[0]) != 0 ||
	    copy_out((void **)&d->ev, rl->ev, rl->nev, sizeof rl->ev[0]) != 0 ||
	    copy_out((void **)&d->al, rl->al, rl->nal, sizeof rl->al[0]) != 0) {
		runs_free(d);
		return NULL;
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
		runs_refresh(ctx->runs, &ctx->runs->r[ctx->runs->n - 1],
		             ctx->sim);
	if (ctx->runs == NULL || !ctx->runs->pending || ctx->sim == NULL)
		return;
	/* once, when the start's air figures are final (the release valve
	 * shut behind the outcome), whichever view ran it: a dashboard frame
	 * that ends between the outcome and the valve's closing must not
	 * record air still flowing */
	m = as_sim_metrics(ctx->sim);
	if (m->ended && as_sim_air_final(ctx->sim))
		runs_add(ctx, m->success ? "success" : "failure");
}

void
runs_abandon(cmd_ctx *ctx)
{
	const as_metrics *m;

	runs_check(ctx);
	if (ctx->runs == NULL || !ctx->runs->pending || ctx->sim == NULL)
		return;
	/* dropped with its valve still closing: its outcome, the figures as
	 * far as they came */
	m = as_sim_metrics(ctx->sim);
	runs_add(ctx, !m->ended ? "unfinished" : m->success ? "success" :
	         "failure");
}
