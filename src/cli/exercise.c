/*
 * exercise.c - what feeds an exercise's assessment from the session (a
 * sample sink on the current simulation, its events and alarm records,
 * the start attempts), and its end: the score printed and a CSV line per
 * trainee appended.  The rules themselves are the library's
 * (src/sim/assess.c).
 */
#include "cli/exercise.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "airstart/pms.h"
#include "cli/ctx.h"
#include "cli/journal.h"

/* The engine's sample slot the assessment uses (0 the trace, 1 the
 * dashboard's trend), and its interval: the time outside a limit is
 * interpolated between samples, so 10 ms is finer than any limit needs. */
#define EX_SINK 2
#define EX_DT 0.01

void
exercise_init(cmd_exercise *ex)
{
	memset(ex, 0, sizeof *ex);
	ex->log.blow_cur = -1;
	snprintf(ex->results, sizeof ex->results, "%s", EX_RESULTS_DEFAULT);
	as_assess_init(&ex->as);
}

/* A fault event: every exercise fault now active in the start has acted
 * and is no longer hidden. */
static void
ex_reveal(cmd_ctx *ctx)
{
	as_fault_info fi;

	for (int i = 0; i < ctx->ses.ex.nfaults; i++) {
		ex_fault *xf = &ctx->ses.ex.fault[i];

		if (xf->id > 0 && as_sim_fault_find(ctx->ses.sim, xf->id, &fi) == 0 &&
		    fi.state == AS_FAULT_ACTIVE)
			xf->revealed = 1;
	}
}

/* The events of ctx->ses.sim up to time t, each once, in order. */
static void
ex_feed_events(cmd_ctx *ctx, double t)
{
	int n = as_sim_event_count(ctx->ses.sim);

	while (ctx->ses.ex.events_fed < n) {
		const as_event *ev = as_sim_event_at(ctx->ses.sim, ctx->ses.ex.events_fed);

		if (ev->t > t)
			break;
		as_assess_event(&ctx->ses.ex.as, ev);
		if (ev->kind == AS_EV_FAULT)
			ex_reveal(ctx);
		ctx->ses.ex.events_fed++;
	}
}

static void
ex_feed_alarms(cmd_ctx *ctx, double now)
{
	as_alarm_info al;
	int n = as_sim_alarm_count(ctx->ses.sim);

	for (int i = 0; i < n; i++)
		if (as_sim_alarm_at(ctx->ses.sim, i, &al) == 0)
			as_assess_alarm(&ctx->ses.ex.as, &al, now);
}

/* Each sample of the current simulation: the events before it first, so
 * that the end of a start (a gas trip) is known before the sample that
 * shows its gas. */
static void
ex_sink(void *ud, const as_sample *smp)
{
	cmd_ctx *ctx = ud;

	/* with a plant the engines are the plant's (ex_feed_plant) */
	if (ctx->ses.ex.state != EX_RUNNING || ctx->ses.sim == NULL ||
	    ctx->ses.plant != NULL)
		return;
	ex_feed_events(ctx, smp->t);
	ex_feed_alarms(ctx, smp->t);
	as_assess_sample(&ctx->ses.ex.as, smp);
}

void
exercise_attach(cmd_ctx *ctx, as_sim *sim)
{
	as_sim_set_sink(sim, EX_SINK, ex_sink, ctx, EX_DT);
	ctx->ses.ex.events_fed = 0;
	ctx->ses.ex.log.sim_seen = 0;   /* exercise_log_after_command looks */
	as_assess_new_sim(&ctx->ses.ex.as);
}

/* A fault `clear' or `reset --scenario' took out of the scenario is
 * disarmed: `arm' brings it back. */
static void
ex_sync_faults(cmd_ctx *ctx)
{
	for (int i = 0; i < ctx->ses.ex.nfaults; i++) {
		ex_fault *xf = &ctx->ses.ex.fault[i];
		int j, n = as_scenario_fault_count(ctx->ses.sc);

		for (j = 0; xf->id > 0 && j < n; j++)
			if (as_scenario_fault_at(ctx->ses.sc, j, NULL) == xf->id)
				break;
		if (xf->id > 0 && j == n)
			xf->id = 0;
	}
}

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
static void
ex_feed_plant(cmd_ctx *ctx)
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

void
exercise_after_command(cmd_ctx *ctx)
{
	as_sample smp;

	ex_sync_faults(ctx);
	exercise_log_after_command(ctx);
	if (ctx->ses.ex.state != EX_RUNNING)
		return;
	if (ctx->ses.plant != NULL) {
		ex_feed_plant(ctx);
	} else if (ctx->ses.sim != NULL) {
		as_sim_sample(ctx->ses.sim, &smp);
		ex_feed_events(ctx, INFINITY);
		ex_feed_alarms(ctx, smp.t);
	}
	if (ctx->ses.ex.as.timed_out)
		exercise_finish(ctx, "time limit");
}

void
exercise_start_attempt(cmd_ctx *ctx, const as_sim *fresh)
{
	as_interlock il[AS_IL_COUNT];

	if (ctx->ses.ex.state != EX_RUNNING)
		return;
	as_sim_interlocks(fresh, il, AS_IL_COUNT);
	as_assess_start(&ctx->ses.ex.as, il, AS_IL_COUNT,
	                as_sim_repurge_pending(fresh));
}

void
exercise_start_busy(cmd_ctx *ctx)
{
	as_interlock il[AS_IL_COUNT];
	as_seq_state st;

	if (ctx->ses.ex.state != EX_RUNNING || ctx->ses.sim == NULL)
		return;
	st = as_sim_state(ctx->ses.sim);
	if (st == AS_SEQ_CRANKING || st == AS_SEQ_PURGING ||
	    st == AS_SEQ_FUEL_ON || st == AS_SEQ_FIRING)
		return;
	as_sim_interlocks(ctx->ses.sim, il, AS_IL_COUNT);
	as_assess_start(&ctx->ses.ex.as, &il[AS_IL_TURNING], 1, 0);
}

int
exercise_fault_hidden(const cmd_ctx *ctx, int id)
{
	if (!ctx->trainee_view || ctx->ses.ex.state == EX_NONE)
		return 0;
	for (int i = 0; i < ctx->ses.ex.nfaults; i++)
		if (ctx->ses.ex.fault[i].id == id)
			return !ctx->ses.ex.fault[i].revealed;
	return 0;
}

int
exercise_value(const cmd_ctx *ctx, const char *name, double *v)
{
	if (ctx->ses.ex.state < EX_RUNNING)
		return -1;
	*v = strcmp(name, "penalty") == 0 ? as_assess_penalty(&ctx->ses.ex.as) :
	     as_assess_score(&ctx->ses.ex.as);
	return 0;
}

void
exercise_print_score(cmd_ctx *ctx)
{
	const as_assess *a = &ctx->ses.ex.as;
	char line[400], lim[48] = "";

	if (isfinite(a->time_limit))
		snprintf(lim, sizeof lim, " of %g s", a->time_limit);
	ctx_printf(ctx, "exercise: %s%s%s\n", ctx->ses.ex.title[0] ?
	           ctx->ses.ex.title : "(untitled)", ctx->ses.ex.trainee[0] ?
	           ", trainee " : "", ctx->ses.ex.trainee);
	ctx_printf(ctx, "  simulated time %.3f s%s, %d start%s\n", a->elapsed,
	           lim, a->starts, a->starts == 1 ? "" : "s");
	for (int i = 0; as_assess_line(a, i, line, sizeof line) == 0; i++)
		ctx_printf(ctx, "  %s\n", line);
	ctx_printf(ctx, "score: %.1f points of 100 (penalties %.1f points); "
	           "%s (pass mark %g points)%s\n", as_assess_score(a),
	           as_assess_penalty(a), as_assess_passed(a) ? "passed" :
	           "not passed", a->pass, ctx->ses.ex.state == EX_ENDED ? "" :
	           "; the exercise goes on");
}

/* A CSV field, quoted when it holds a comma, a quote or a line break. */
static size_t
ex_csv_field(char *buf, size_t len, const char *s)
{
	size_t o = 0;

	if (strpbrk(s, ",\"\r\n") == NULL)
		return (size_t)snprintf(buf, len, "%s", s);
	if (o + 1 < len)
		buf[o++] = '"';
	for (; *s != '\0' && o + 3 < len; s++) {
		if (*s == '"')
			buf[o++] = '"';
		buf[o++] = *s;
	}
	buf[o++] = '"';
	buf[o] = '\0';
	return o;
}

#define EX_CSV_HEADER "trainee,exercise,title,finished_utc,simulated_s," \
	"starts,penalty_points,score_points,result,abort\n"

/*
 * One line per trainee and exercise, appended in a single write on a
 * descriptor opened O_APPEND, so that two sessions writing the same
 * class's file never interleave inside a line; the header goes first when
 * the file is new (empty).  This file alone is appended in place rather
 * than written beside and renamed (airstart/files.h): a rename would lose
 * the line another session appended in between.  The line is synced
 * before the result is said to be recorded.
 */
static int
ex_append_csv(cmd_ctx *ctx)
{
	const as_assess *a = &ctx->ses.ex.as;
	char line[1400], when[32];
	size_t o = 0;
	struct stat st;
	time_t now = time(NULL);
	struct tm tmv;
	int fd, ok;

	/* the fuzz sandbox writes no file: its exercises end unrecorded */
	if (ctx->ses.ex.results[0] == '\0' || ctx->sandbox.on)
		return CMD_OK;
	if (ctx->journal != NULL && ctx->journal->cursor) {
		/* a replay checks a lesson, it is no new attempt: the class's
		 * file keeps the one line the recording appended */
		ctx_info(ctx, "result not appended to %s (a replay)\n",
		         ctx->ses.ex.results);
		return CMD_OK;
	}
	gmtime_r(&now, &tmv);
	strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tmv);
	o += ex_csv_field(line + o, sizeof line - o, ctx->ses.ex.trainee[0] ?
	                  ctx->ses.ex.trainee : "-");
	line[o++] = ',';
	o += ex_csv_field(line + o, sizeof line - o, ctx->ses.ex.file);
	line[o++] = ',';
	o += ex_csv_field(line + o, sizeof line - o, ctx->ses.ex.title);
	o += (size_t)snprintf(line + o, sizeof line - o, ",%s,%.3f,%d,%.1f,"
	                      "%.1f,%s,", when, a->elapsed, a->starts,
	                      as_assess_penalty(a), as_assess_score(a),
	                      a->aborted ? "failed" : as_assess_passed(a) ?
	                      "passed" : "not passed");
	o += ex_csv_field(line + o, sizeof line - o, a->abort_reason);
	snprintf(line + o, sizeof line - o, "\n");
	/* O_NONBLOCK: a FIFO that no process reads is an error now, not a
	 * session hung at `exercise end' */
	fd = open(ctx->ses.ex.results, O_WRONLY | O_APPEND | O_CREAT | O_NONBLOCK,
	          0644);
	if (fd < 0)
		return ctx_error(ctx, "exercise results: cannot open '%s': %s; "
		                 "the score above is not recorded",
		                 ctx->ses.ex.results, errno == ENXIO ?
		                 "a FIFO that no process reads" : strerror(errno));
	fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
	ok = fstat(fd, &st) == 0;
	if (ok && st.st_size == 0)
		ok = write(fd, EX_CSV_HEADER, strlen(EX_CSV_HEADER)) ==
		     (ssize_t)strlen(EX_CSV_HEADER);
	ok = ok && write(fd, line, strlen(line)) == (ssize_t)strlen(line);
	/* EINVAL: a FIFO or a device, nothing to sync */
	ok = ok && (fsync(fd) == 0 || errno == EINVAL);
	if (!ok) {
		int e = errno;

		close(fd);
		return ctx_error(ctx, "exercise results: cannot write '%s': %s; "
		                 "the score above is not recorded",
		                 ctx->ses.ex.results, strerror(e));
	}
	if (close(fd) != 0)
		return ctx_error(ctx, "exercise results: cannot write '%s': %s",
		                 ctx->ses.ex.results, strerror(errno));
	ctx_info(ctx, "result appended to %s\n", ctx->ses.ex.results);
	return CMD_OK;
}

int
exercise_finish(cmd_ctx *ctx, const char *why)
{
	if (ctx->ses.sim != NULL)
		ex_feed_events(ctx, INFINITY);
	ctx->ses.ex.state = EX_ENDED;
	ctx_printf(ctx, "exercise ended (%s)\n", why);
	exercise_print_score(ctx);
	return ex_append_csv(ctx);
}
