/*
 * snapshot.c - taking, keeping and restoring the session value, and the
 * automatic backtrack points hung on the simulation as a checkpoint.
 */
#include "cli/snapshot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/runs.h"

void
snap_free(session_snap *s)
{
	if (s == NULL)
		return;
	as_scenario_free(s->sc);
	as_scenario_free(s->loaded);
	as_sim_free(s->sim);
	runs_free(s->runs);
	memset(s, 0, sizeof *s);
}

/* A deep copy of in into *out; 0, or -1 with *out empty. */
static int
snap_copy(const session_snap *in, session_snap *out)
{
	*out = *in;
	out->sc = as_scenario_dup(in->sc);
	out->loaded = in->loaded != NULL ? as_scenario_dup(in->loaded) : NULL;
	out->sim = in->sim != NULL ? as_sim_dup(in->sim) : NULL;
	out->runs = in->runs != NULL ? runs_dup(in->runs) : NULL;
	if (out->sc == NULL || (in->loaded != NULL && out->loaded == NULL) ||
	    (in->sim != NULL && out->sim == NULL) ||
	    (in->runs != NULL && out->runs == NULL)) {
		snap_free(out);
		return -1;
	}
	return 0;
}

int
snap_take(const cmd_ctx *ctx, session_snap *out)
{
	session_snap view;

	memset(&view, 0, sizeof view);
	view.state = AS_SEQ_READY;
	if (ctx->ses.sim != NULL) {
		as_sample smp;

		as_sim_sample(ctx->ses.sim, &smp);
		view.t = smp.t;
		view.state = smp.state;
	}
	view.starts = ctx->ses.runs != NULL ? ctx->ses.runs->n : 0;
	view.taken = time(NULL);
	/* borrowed for the copy, which owns its own */
	view.sc = ctx->ses.sc;
	view.loaded = ctx->ses.loaded;
	view.sim = ctx->ses.sim;
	view.events_shown = ctx->ses.events_shown;
	view.runs = ctx->ses.runs;
	memcpy(view.campaigns, ctx->ses.campaigns, sizeof view.campaigns);
	view.ncampaigns = ctx->ses.ncampaigns;
	view.ex = ctx->ses.ex;
	return snap_copy(&view, out);
}

int
snap_restore(cmd_ctx *ctx, const session_snap *in)
{
	session_snap c;

	if (snap_copy(in, &c) != 0)
		return -1;
	ctx_set_scenario(ctx, c.sc);
	as_scenario_free(ctx->ses.loaded);
	ctx->ses.loaded = c.loaded;
	ctx_set_sim(ctx, c.sim);   /* hangs the trace and interrupt on it */
	ctx->ses.events_shown = c.events_shown;
	runs_free(ctx->ses.runs);
	ctx->ses.runs = c.runs;
	memcpy(ctx->ses.campaigns, c.campaigns, sizeof ctx->ses.campaigns);
	ctx->ses.ncampaigns = c.ncampaigns;
	/* after ctx_set_sim, which began the assessment's feed afresh: the
	 * score and the feed's place in the log as they were */
	ctx->ses.ex = c.ex;
	return 0;
}

snap_store *
snap_store_get(cmd_ctx *ctx)
{
	if (ctx->snaps == NULL) {
		ctx->snaps = calloc(1, sizeof *ctx->snaps);
		if (ctx->snaps != NULL)
			ctx->snaps->back_dt = SNAP_BACKTRACK_DT;
	}
	return ctx->snaps;
}

void
snap_store_free(snap_store *st)
{
	if (st == NULL)
		return;
	for (int i = 0; i < st->n; i++)
		snap_free(&st->named[i]);
	for (int i = 0; i < st->nback; i++)
		snap_free(&st->back[i]);
	free(st->named);
	free(st);
}

session_snap *
snap_find(snap_store *st, const char *name)
{
	for (int i = 0; st != NULL && i < st->n; i++)
		if (strcmp(st->named[i].name, name) == 0)
			return &st->named[i];
	return NULL;
}

int
snap_keep(snap_store *st, session_snap *s)
{
	session_snap *old = snap_find(st, s->name);

	if (old != NULL) {
		snap_free(old);
		*old = *s;
		return 0;
	}
	if (st->n == st->cap) {
		int cap = st->cap ? 2 * st->cap : 8;
		session_snap *v = realloc(st->named, (size_t)cap * sizeof *v);

		if (v == NULL) {
			snap_free(s);
			return -1;
		}
		st->named = v;
		st->cap = cap;
	}
	st->named[st->n++] = *s;
	return 0;
}

/* The checkpoint: a backtrack point at each mark, the oldest dropped
 * when the ring is full.  Out of memory skips the point. */
static void
snap_checkpoint(void *ud, const as_sim *sim)
{
	cmd_ctx *ctx = ud;
	snap_store *st = ctx->snaps;
	session_snap s;

	if (st == NULL || sim != ctx->ses.sim || snap_take(ctx, &s) != 0)
		return;
	snprintf(s.name, sizeof s.name, "%.0f s", s.t);
	if (st->nback == SNAP_BACKTRACK) {
		snap_free(&st->back[0]);
		memmove(&st->back[0], &st->back[1],
		        (SNAP_BACKTRACK - 1) * sizeof st->back[0]);
		st->nback--;
	}
	st->back[st->nback++] = s;
}

void
snap_attach(cmd_ctx *ctx, as_sim *sim)
{
	snap_store *st = snap_store_get(ctx);

	if (st == NULL || st->back_dt <= 0.0)
		as_sim_set_checkpoint(sim, NULL, NULL, 0.0);
	else
		as_sim_set_checkpoint(sim, snap_checkpoint, ctx, st->back_dt);
}
