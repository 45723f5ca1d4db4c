/*
 * exercise.c - what feeds an exercise's assessment from the session (a
 * sample sink on the current simulation, its events and alarm records,
 * the start attempts; a plant's engines: exercise-plant.c), and its end:
 * the score printed and a CSV line per trainee appended.  The rules themselves are the library's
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

	/* with a plant the engines are the plant's (exercise_feed_plant) */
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

void
exercise_after_command(cmd_ctx *ctx)
{
	as_sample smp;

	ex_sync_faults(ctx);
	exercise_log_after_command(ctx);
	if (ctx->ses.ex.state != EX_RUNNING)
		return;
	if (ctx->ses.plant != NULL) {
		exercise_feed_plant(ctx);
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
