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
	session_free(&s->ses);
	memset(s, 0, sizeof *s);
}

int
snap_take(const cmd_ctx *ctx, session_snap *out)
{
	memset(out, 0, sizeof *out);
	out->state = AS_SEQ_READY;
	if (ctx->ses.sim != NULL) {
		as_sample smp;

		as_sim_sample(ctx->ses.sim, &smp);
		out->t = smp.t;
		out->state = smp.state;
	}
	out->starts = ctx->ses.runs != NULL ? ctx->ses.runs->n : 0;
	out->taken = time(NULL);
	if (session_dup(&ctx->ses, &out->ses) != 0) {
		memset(out, 0, sizeof *out);
		return -1;
	}
	return 0;
}

int
snap_restore(cmd_ctx *ctx, const session_snap *in)
{
	cmd_session c, old;
	cmd_exercise ex;

	if (session_dup(&in->ses, &c) != 0 || c.sc == NULL) {
		session_free(&c);
		return -1;
	}
	old = ctx->ses;
	ctx->ses = c;
	session_free(&old);
	/* the assessment as the snapshot holds it, not begun afresh */
	ex = ctx->ses.ex;
	ctx_hang_sim(ctx);
	ctx->ses.ex = ex;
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
