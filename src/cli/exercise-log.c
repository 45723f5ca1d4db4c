/*
 * exercise-log.c - what the session keeps beside the starts' records for
 * the talk after an exercise: each blow-through (the debrief lists them,
 * the exercises grade the ones a re-purge required) and the instructor's
 * remarks (`remark TEXT').  Both are plain data in the exercise value
 * (exercise.h), so a snapshot, a restore and a replay carry them; and
 * the check of that value read back from a snapshot file.
 */
#include "cli/exercise.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli/ctx.h"
#include "cli/runs.h"

/* The starts made so far in the session, the one under way counted. */
static int
exl_starts(const cmd_ctx *ctx)
{
	return ctx->ses.runs != NULL ? ctx->ses.runs->n + ctx->ses.runs->pending : 0;
}

void
exercise_renew(cmd_exercise *ex)
{
	char trainee[sizeof ex->trainee], results[sizeof ex->results];
	ex_log log = ex->log;

	memcpy(trainee, ex->trainee, sizeof trainee);
	memcpy(results, ex->results, sizeof results);
	exercise_init(ex);
	memcpy(ex->trainee, trainee, sizeof trainee);
	memcpy(ex->results, results, sizeof results);
	ex->log = log;
	ex->log.nremarks = 0;   /* the old exercise's */
}

/* A blow-through seen for the first time: a record, if there is room. */
static void
exl_blow_new(cmd_ctx *ctx)
{
	ex_log *lg = &ctx->ses.ex.log;
	ex_blow *b;
	as_sample smp;

	lg->blows_total++;
	if (lg->nblows >= EX_BLOWS)
		return;
	b = &lg->blow[lg->nblows];
	memset(b, 0, sizeof *b);
	as_sim_sample(ctx->ses.sim, &smp);
	b->after_start = exl_starts(ctx);
	/* the state the purge button was pressed in: the last command's */
	b->required = lg->repurge_was;
	b->scored = ctx->ses.ex.state == EX_RUNNING;
	/* its own clock starts at 0; seen later, its start is not known */
	b->gas_from_lel = smp.t == 0.0 ? 100.0 * smp.gas_lel : NAN;
	b->bottle_from_bar = smp.t == 0.0 ? 1e-5 * smp.p_tank : NAN;
	lg->blow_cur = lg->nblows++;
}

/* The current blow-through's figures as they stand, and its end. */
static void
exl_blow_refresh(cmd_ctx *ctx, ex_blow *b)
{
	as_sample smp;
	int n = as_sim_event_count(ctx->ses.sim);

	as_sim_sample(ctx->ses.sim, &smp);
	b->t_s = smp.t;
	b->revs = smp.purge_revs;
	b->gas_lel = 100.0 * smp.gas_lel;
	b->bottle_bar = 1e-5 * smp.p_tank;
	b->air_kg = smp.air_used;
	for (int i = 0; i < n && b->state == EX_BLOW_UNDER_WAY; i++) {
		const as_event *ev = as_sim_event_at(ctx->ses.sim, i);

		if (ev->kind != AS_EV_BLOW_END && ev->kind != AS_EV_STOP)
			continue;
		snprintf(b->end, sizeof b->end, "%.119s", ev->text);
		/* the library's words for one that met its revolutions and
		 * gas level (the sequence's reason), else a stop or the time */
		b->state = ev->kind == AS_EV_BLOW_END &&
		           strncmp(ev->text, "blow-through done", 17) == 0 ?
		           EX_BLOW_DONE : EX_BLOW_SHORT;
	}
}

/*
 * After every command (exercise_after_command): a simulation not yet
 * looked at that is a blow-through gets a record, and the record of the
 * current one follows it.  The pending re-purge is kept for the next
 * blow-through, whose simulation is made fresh and no longer has it.
 */
void
exercise_log_after_command(cmd_ctx *ctx)
{
	ex_log *lg = &ctx->ses.ex.log;

	if (ctx->ses.sim == NULL)
		return;
	if (!lg->sim_seen) {
		lg->sim_seen = 1;
		lg->blow_cur = -1;
		if (as_sim_is_blow_through(ctx->ses.sim))
			exl_blow_new(ctx);
	}
	if (lg->blow_cur >= 0 && lg->blow_cur < lg->nblows)
		exl_blow_refresh(ctx, &lg->blow[lg->blow_cur]);
	lg->repurge_was = as_sim_repurge_pending(ctx->ses.sim);
}

void
exercise_blow_words(const ex_blow *b, char *buf, size_t len)
{
	static const char *const st[] = { "under way", "done", "ended short" };
	char from[96] = "", bar[32] = "";

	if (!isnan(b->gas_from_lel))
		snprintf(from, sizeof from, "; manifold %.2f %%LEL at its begin",
		         b->gas_from_lel);
	if (!isnan(b->bottle_from_bar))
		snprintf(bar, sizeof bar, "%.2f -> ", b->bottle_from_bar);
	snprintf(buf, len, "%s%s; by %.3f s of its own: %.2f rev, %.3f kg of "
	         "air, bottle %s%.2f bar, manifold %.2f %%LEL; %s",
	         st[b->state >= 0 && b->state <= 2 ? b->state : 0], from,
	         b->t_s, b->revs, b->air_kg, bar, b->bottle_bar, b->gas_lel,
	         b->required ? "required (a re-purge was pending)" :
	         "not required (no re-purge pending)");
}

void
exercise_remark_when(const ex_remark *r, char *buf, size_t len)
{
	char ex[48] = "";

	if (!isnan(r->elapsed_s))
		snprintf(ex, sizeof ex, " (exercise %.3f s)", r->elapsed_s);
	if (isnan(r->t_s))
		snprintf(buf, len, "before any start%s", ex);
	else if (r->blow > 0)
		snprintf(buf, len, "at %.3f s of blow-through %d%s", r->t_s,
		         r->blow, ex);
	else if (r->start == 0)
		snprintf(buf, len, "at %.3f s at rest%s", r->t_s, ex);
	else
		snprintf(buf, len, "at %.3f s of start %d%s", r->t_s, r->start,
		         ex);
}

int
exercise_remark(cmd_ctx *ctx, const char *text, char *err, size_t errlen)
{
	ex_log *lg = &ctx->ses.ex.log;
	ex_remark *r;
	as_sample smp;

	if (lg->nremarks >= EX_REMARKS) {
		snprintf(err, errlen, "at most %d remarks an exercise",
		         EX_REMARKS);
		return -1;
	}
	if (strlen(text) > EX_REMARK_LEN) {
		snprintf(err, errlen, "a remark of at most %d characters",
		         EX_REMARK_LEN);
		return -1;
	}
	r = &lg->remark[lg->nremarks++];
	memset(r, 0, sizeof *r);
	r->start = exl_starts(ctx);
	r->blow = lg->sim_seen && lg->blow_cur >= 0 ? lg->blow_cur + 1 : 0;
	r->t_s = NAN;
	if (ctx->ses.sim != NULL) {
		as_sim_sample(ctx->ses.sim, &smp);
		r->t_s = smp.t;
	}
	r->elapsed_s = ctx->ses.ex.state == EX_RUNNING ||
	               ctx->ses.ex.state == EX_ENDED ? ctx->ses.ex.as.elapsed : NAN;
	snprintf(r->text, sizeof r->text, "%s", text);
	return 0;
}

/* Whether the len bytes at s hold their terminating NUL. */
static int
exl_text(const char *s, size_t len)
{
	return memchr(s, '\0', len) != NULL;
}

static int
exl_log_valid(const ex_log *lg, char *err, size_t errlen)
{
	if (lg->nblows < 0 || lg->nblows > EX_BLOWS ||
	    lg->blows_total < lg->nblows || lg->blow_cur < -1 ||
	    lg->blow_cur >= lg->nblows || lg->nremarks < 0 ||
	    lg->nremarks > EX_REMARKS) {
		snprintf(err, errlen, "blow-through or remark counts out of "
		         "bounds (%d kept of %d, current %d, %d remarks)",
		         lg->nblows, lg->blows_total, lg->blow_cur, lg->nremarks);
		return -1;
	}
	for (int i = 0; i < lg->nblows; i++)
		if (lg->blow[i].state < EX_BLOW_UNDER_WAY ||
		    lg->blow[i].state > EX_BLOW_SHORT ||
		    !exl_text(lg->blow[i].end, sizeof lg->blow[i].end)) {
			snprintf(err, errlen, "blow-through %d: a bad state or an "
			         "unterminated text", i + 1);
			return -1;
		}
	for (int i = 0; i < lg->nremarks; i++)
		if (!exl_text(lg->remark[i].text, sizeof lg->remark[i].text)) {
			snprintf(err, errlen, "remark %d: unterminated", i + 1);
			return -1;
		}
	return 0;
}

int
exercise_valid(const cmd_exercise *ex, char *err, size_t errlen)
{
	int ok = ex->state >= EX_NONE && ex->state <= EX_ENDED &&
	         ex->nfaults >= 0 && ex->nfaults <= EX_FAULTS &&
	         ex->nobjectives >= 0 && ex->nobjectives <= EX_OBJECTIVES &&
	         ex->nallow >= 0 && ex->nallow <= EX_ALLOW &&
	         ex->events_fed >= 0;

	if (!ok) {
		snprintf(err, errlen, "exercise state %d, %d faults, %d "
		         "objectives, %d allowed commands: out of bounds",
		         ex->state, ex->nfaults, ex->nobjectives, ex->nallow);
		return -1;
	}
	ok = exl_text(ex->file, sizeof ex->file) &&
	     exl_text(ex->title, sizeof ex->title) &&
	     exl_text(ex->trainee, sizeof ex->trainee) &&
	     exl_text(ex->results, sizeof ex->results) &&
	     exl_text(ex->plant, sizeof ex->plant);
	for (int i = 0; ok && i < EX_OBJECTIVES; i++)
		ok = exl_text(ex->objective[i], sizeof ex->objective[i]);
	for (int i = 0; ok && i < ex->nfaults; i++)
		ok = exl_text(ex->fault[i].name, sizeof ex->fault[i].name);
	for (int i = 0; ok && i < ex->nallow; i++)
		ok = exl_text(ex->allow[i], sizeof ex->allow[i]);
	if (!ok) {
		snprintf(err, errlen, "an unterminated text");
		return -1;
	}
	for (int i = 0; i < AS_PLANT_MAX_ENGINES; i++)
		if (ex->pf.fed[i] < 0 || (ex->pf.running[i] & ~1) != 0 ||
		    (ex->pf.gas_seen[i] & ~1) != 0 ||
		    !isfinite(ex->pf.t0[i])) {
			snprintf(err, errlen, "the plant's feed of engine %d: %d "
			         "events, running %d", i + 1, ex->pf.fed[i],
			         ex->pf.running[i]);
			return -1;
		}
	if (as_assess_valid(&ex->as, err, errlen) != 0)
		return -1;
	return exl_log_valid(&ex->log, err, errlen);
}
