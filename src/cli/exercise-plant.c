/*
 * exercise-plant.c - what feeds an exercise's assessment from a plant
 * (`exercise plant'): every engine's events in the order of the plant's
 * clock, the starts a sequence's retry replaced within a command among
 * them, each engine's gas at the exercise's abort level (its gas watch),
 * its alarm records, and the plant's figures (engines running, the least
 * receiver).  The rules are the library's (src/sim/assess.c).
 */
#include "cli/exercise.h"

#include <math.h>
#include <string.h>

#include "airstart/pms.h"
#include "cli/ctx.h"

/* Engine i's clock's offset on the plant's: an engine runs on with the
 * plant, its clock read at the plant's time less the time of its
 * button. */
static double
ex_engine_t0(const as_plant *p, int i)
{
	as_sample smp;

	as_sim_sample(as_plant_sim(p, i), &smp);
	return as_plant_time(p) - smp.t;
}

static int
ex_running_now(const as_plant *p)
{
	int n = 0;

	for (int i = 0; i < as_plant_desc_engines(as_plant_desc_of(p)); i++)
		n += as_sim_state(as_plant_sim(p, i)) == AS_SEQ_RUNNING;
	return n;
}

/* Pa: the least gauge pressure of the plant's receivers. */
static double
ex_least_receiver(const as_plant *p)
{
	double least = INFINITY;

	for (int r = 0; r < as_plant_desc_receivers(as_plant_desc_of(p)); r++) {
		double pg, t, m;

		as_plant_receiver_state(p, r, &pg, &t, &m);
		least = fmin(least, pg);
	}
	return least;
}

/* Whether an engine runs after event kind k (was: before it). */
static int
ex_runs_after(as_event_kind k, int was)
{
	switch (k) {
	case AS_EV_SUCCESS:
		return 1;
	case AS_EV_FAILURE:
	case AS_EV_STOP:
	case AS_EV_SHUTDOWN:
	case AS_EV_AT_REST:
		return 0;
	default:
		return was;
	}
}

/* A simulation of a plant's engine whose events the assessment reads:
 * the engine's current one, or a start a sequence's retry replaced
 * within the command (the plant keeps it, as_plant_attempt_at). */
typedef struct ex_src {
	const as_sim *s;
	int engine;
	double t0;      /* s: the plant's time at its clock's zero */
	int fed;        /* its events read */
	int fresh;      /* not read before: its engine's records begin again
	                   at its first event */
	int gas_seen;   /* its gas watch's note judged */
} ex_src;

#define EX_SRCS (AS_PLANT_MAX_ENGINES + 32)

/* Simulation s of engine e, its clock's zero at t0: the one the feed
 * read last (go on from where it stopped), another (from its first
 * event: the engine's current one always, a kept one when later), or a
 * kept one read whole before (none: 0). */
static int
ex_src_of(const ex_plant_feed *pf, const as_sim *s, int e, double t0,
          int current, ex_src *out)
{
	int same = fabs(t0 - pf->t0[e]) <= 1e-6 &&
	           pf->fed[e] <= as_sim_event_count(s);

	if (!same && !current && !(t0 > pf->t0[e]))
		return 0;
	*out = (ex_src){ s, e, t0, same ? pf->fed[e] : 0, !same,
	                 same ? pf->gas_seen[e] : 0 };
	return 1;
}

/* The simulations to read, each engine's in the order of their buttons
 * (the kept ones first, then its current one); an engine whose first is
 * fresh has not run since the last look. */
static int
ex_plant_sources(cmd_ctx *ctx, ex_src *src)
{
	const as_plant *p = ctx->ses.plant;
	ex_plant_feed *pf = &ctx->ses.ex.pf;
	int ne = as_plant_desc_engines(as_plant_desc_of(p)), n = 0, e, att;
	int first[AS_PLANT_MAX_ENGINES] = { 0 };
	const as_sim *s;
	double t0;

	for (int k = 0; n < EX_SRCS - ne &&
	     (s = as_plant_attempt_at(p, k, &e, &att, &t0)) != NULL; k++)
		if (e < ne && ex_src_of(pf, s, e, t0, 0, &src[n])) {
			first[e] = first[e] ? first[e] : 1 + src[n].fresh;
			n++;
		}
	for (int i = 0; i < ne; i++)
		if (ex_src_of(pf, as_plant_sim(p, i), i, ex_engine_t0(p, i), 1,
		              &src[n])) {
			first[i] = first[i] ? first[i] : 1 + src[n].fresh;
			n++;
		}
	for (int i = 0; i < ne; i++)
		if (first[i] == 2)
			pf->running[i] = 0;
	return n;
}

/* Source x's gas watch (the exercise's abort level, as_plant_gas_watch)
 * noted its manifold at or above the level with its gas admitted at or
 * before plant time t: the abort condition, judged once, by the
 * engine's own gas at that exhaust stroke. */
static void
ex_engine_gas(cmd_ctx *ctx, ex_src *x, double t)
{
	double th, lel;

	if (x->gas_seen || x->fresh ||
	    !as_sim_gas_watch_hit(x->s, &th, &lel) || x->t0 + th > t)
		return;
	x->gas_seen = 1;
	as_assess_engine_gas(&ctx->ses.ex.as, x->engine,
	                     as_plant_desc_engine(as_plant_desc_of(ctx->ses.plant),
	                                          x->engine)->name,
	                     lel, x->t0 + th);
}

/* Every engine's alarm records, each judged by its own ids, a late one
 * named by its engine. */
static void
ex_engine_alarms(cmd_ctx *ctx)
{
	const as_plant *p = ctx->ses.plant;
	const as_plant_desc *d = as_plant_desc_of(p);
	as_alarm_info al;

	for (int i = 0; i < as_plant_desc_engines(d); i++) {
		const as_sim *s = as_plant_sim(p, i);
		as_sample smp;

		as_sim_sample(s, &smp);
		for (int k = 0; k < as_sim_alarm_count(s); k++)
			if (as_sim_alarm_at(s, k, &al) == 0)
				as_assess_engine_alarm(&ctx->ses.ex.as, i,
				                       as_plant_desc_engine(d, i)->name,
				                       &al, smp.t);
	}
}

/* Every engine watches its gas at the exercise's abort level (the
 * engines the next command's presses make too); what a watch noted
 * before now is not scored. */
static void
ex_plant_watch(cmd_ctx *ctx)
{
	as_plant *p = ctx->ses.plant;
	double t, lel;

	as_plant_gas_watch(p, ctx->ses.ex.as.abort_lel);
	for (int i = 0; i < as_plant_desc_engines(as_plant_desc_of(p)); i++)
		if (as_sim_gas_watch_hit(as_plant_sim(p, i), &t, &lel))
			ctx->ses.ex.pf.gas_seen[i] = 1;
}

/* The source whose next event comes first on the plant's clock (ties:
 * the earlier source), or -1 when every one is read. */
static int
ex_src_next(const ex_src *src, int n, double *bt)
{
	int best = -1;

	*bt = INFINITY;
	for (int k = 0; k < n; k++)
		if (src[k].fed < as_sim_event_count(src[k].s) &&
		    src[k].t0 + as_sim_event_at(src[k].s, src[k].fed)->t < *bt) {
			best = k;
			*bt = src[k].t0 + as_sim_event_at(src[k].s, src[k].fed)->t;
		}
	return best;
}

/*
 * The engines' new events in the order of the plant's clock (ties in
 * the order of the engines), each to the assessment, with an
 * observation of the plant at each change of the running count; then one
 * of the plant as it stands.  The starts a retry replaced within the
 * command are read too, each in its turn.  The receivers are read only
 * then: the plant's commands run it whole.
 */
void
exercise_feed_plant(cmd_ctx *ctx)
{
	const as_plant *p = ctx->ses.plant;
	ex_plant_feed *pf = &ctx->ses.ex.pf;
	as_assess *a = &ctx->ses.ex.as;
	int ne = as_plant_desc_engines(as_plant_desc_of(p)), running = 0;
	ex_src src[EX_SRCS];
	int n = ex_plant_sources(ctx, src), k;
	double bt;
	/* events before the last observation (a later button's engine)
	 * count from it: the held figures are not counted twice */
	double from = a->have_plant && as_plant_time(p) >= a->plant_t ?
	              a->plant_t : -INFINITY;

	for (int i = 0; i < ne; i++)
		running += pf->running[i];
	/* an engine made afresh since (a press after a trip) has not run
	 * since the command began */
	if (a->have_plant && running != (int)a->plant_v[0])
		as_assess_plant(a, fmax(a->plant_t, from), running, NAN);
	while ((k = ex_src_next(src, n, &bt)) >= 0) {
		ex_src *x = &src[k];
		int e = x->engine;
		const as_event *ev;

		/* a note at an event's time comes before it: the stroke's
		 * gas before the alarm it raises and the trip */
		for (int j = 0; j < n; j++)
			ex_engine_gas(ctx, &src[j], bt);
		if (x->fresh) {
			/* its alarms and gas are a new simulation's */
			as_assess_engine_new(a, e);
			x->fresh = 0;
			ex_engine_gas(ctx, x, bt);
		}
		ev = as_sim_event_at(x->s, x->fed++);
		as_assess_engine_event(a, e, ev);
		if (ex_runs_after(ev->kind, pf->running[e]) != pf->running[e]) {
			pf->running[e] = !pf->running[e];
			running += pf->running[e] ? 1 : -1;
			as_assess_plant(a, fmax(bt, from), running, NAN);
		}
	}
	for (int j = 0; j < n; j++) {
		if (src[j].fresh) {   /* a new simulation without an event */
			as_assess_engine_new(a, src[j].engine);
			src[j].fresh = 0;
		}
		ex_engine_gas(ctx, &src[j], INFINITY);
		/* the last of each engine is its current one */
		pf->t0[src[j].engine] = src[j].t0;
		pf->fed[src[j].engine] = src[j].fed;
		pf->gas_seen[src[j].engine] = src[j].gas_seen;
	}
	ex_engine_alarms(ctx);
	as_plant_gas_watch(ctx->ses.plant, a->abort_lel);
	for (int i = 0; i < ne; i++)
		pf->running[i] = as_sim_state(as_plant_sim(p, i)) == AS_SEQ_RUNNING;
	as_assess_plant(a, as_plant_time(p), ex_running_now(p),
	                ex_least_receiver(p));
}

void
exercise_plant_begin(cmd_ctx *ctx)
{
	const as_plant *p = ctx->ses.plant;
	ex_plant_feed *pf = &ctx->ses.ex.pf;

	memset(pf, 0, sizeof *pf);
	if (p == NULL)
		return;
	for (int i = 0; i < as_plant_desc_engines(as_plant_desc_of(p)); i++) {
		const as_sim *s = as_plant_sim(p, i);

		pf->fed[i] = as_sim_event_count(s);
		pf->running[i] = as_sim_state(s) == AS_SEQ_RUNNING;
		pf->t0[i] = ex_engine_t0(p, i);
	}
	ex_plant_watch(ctx);
	as_assess_plant(&ctx->ses.ex.as, as_plant_time(p), ex_running_now(p),
	                ex_least_receiver(p));
}
