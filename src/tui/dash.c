/*
 * dash.c - the dashboard's loop: real-time pacing at the chosen
 * multiplier, one snapshot of every simulation per frame (the engine's
 * alarms with it: the panel keeps none of its own), and the actions the
 * keys call (start, stop, step, reset).  The trends are fed by the
 * engine itself, through a sample sink of the dashboard's on each start
 * shown, so they hold every sample whatever the speed of time or the
 * frame rate.  In the single view each frame's advance is the REPL's
 * `run until T', so a journal records the clock and a replay repeats it
 * step for step.  Drawing is in dash_view.c and reads only the
 * snapshots; a journal's playback is paced in dash_replay.c.
 */
#include "tui/dash_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <curses.h>

#include "airstart/campaign.h"
#include "airstart/files.h"
#include "cli/cmd.h"
#include "cli/journal.h"
#include "cli/share.h"
#include "view/estimate.h"

#define DASH_FRAME_S 0.040       /* 25 frames a second */
#define DASH_CHUNK_S 0.02        /* simulated time of the first frame at
                                    "max", and its least */
#define DASH_MAX_BUDGET_S 0.030  /* wall time per frame at "max" */
#define DASH_MAX_CHUNK_S 2.5     /* simulated time per frame at "max": a
                                    frame that cost nothing (the plant at
                                    rest) does not let the next leap
                                    minutes ahead */
#define DASH_IDLE_MS 500
#define DASH_SINK 1              /* the engine's sample slot the trend uses
                                    (AS_SINK_TRACE is the trace file's) */
#define DASH_TREND_DT VIEW_TREND_BIN0 /* s between the trend's samples */
#define DASH_MSG_S 5.0           /* a message stands this long */
#define DASH_EST_BAR 0.1         /* re-count the starts left when the
                                    bottle moved this much, bar */
#define DASH_EST_WALL_S 1.0      /* ... but not more often than this while
                                    a start runs */

const double dash_speeds[] = { 0.1, 0.2, 0.5, 1, 2, 5, 10, 0 };
const int dash_nspeeds = (int)(sizeof dash_speeds / sizeof dash_speeds[0]);

static double
wall(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

as_sim *
dash_sim(dash *d, int c)
{
	return d->ncols == 1 ? d->ctx->ses.sim : d->col[c].own;
}

void
dash_note_add(dash_col *col, double t, const char *fmt, ...)
{
	va_list ap;
	dash_note *n;

	if (col->nnote == DASH_LOG) {
		memmove(col->note, col->note + 1, (DASH_LOG - 1) * sizeof *n);
		col->nnote--;
	}
	n = &col->note[col->nnote++];
	n->t = t;
	va_start(ap, fmt);
	vsnprintf(n->text, sizeof n->text, fmt, ap);
	va_end(ap);
}

void
dash_message(dash *d, int alarm, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(d->msg, sizeof d->msg, fmt, ap);
	va_end(ap);
	d->msg_alarm = alarm;
	d->msg_wall = wall();
}

/* The engine's samples of a start into its column's trend. */
static void
dash_sink(void *ud, const as_sample *smp)
{
	view_trend_push(&((dash_col *)ud)->trend, smp);
}

/* A trend about to be cleared for a new start: kept for the overlay
 * (single column; the oldest goes when DASH_PAST are kept; out of memory
 * keeps nothing). */
void
dash_keep_past(dash *d, const dash_col *col)
{
	view_trend *t;

	/* a plant's engine is not hooked: its trend is the frames' */
	if (d->ncols != 1 || (col->hooked == NULL && !dash_plant_on(d)) ||
	    col->trend.samples < 2)
		return;
	d->starts_seen++;
	if ((t = malloc(sizeof *t)) == NULL)
		return;
	*t = col->trend;
	if (d->npast == DASH_PAST) {
		free(d->past[0]);
		memmove(&d->past[0], &d->past[1], (DASH_PAST - 1) * sizeof d->past[0]);
		memmove(&d->past_no[0], &d->past_no[1],
		        (DASH_PAST - 1) * sizeof d->past_no[0]);
		d->npast--;
		if (d->overlay > 0)
			d->overlay--;
	}
	d->past[d->npast] = t;
	d->past_no[d->npast++] = d->starts_seen;
}

void
dash_overlay_next(dash *d)
{
	if (d->npast == 0) {
		dash_message(d, 0, "no finished start to lay over this one yet");
		return;
	}
	/* newest first, then older, then none */
	d->overlay = d->overlay == 0 ? d->npast : d->overlay - 1;
	if (d->overlay == 0)
		dash_message(d, 0, "overlay off");
	else
		dash_message(d, 0, "overlay: start %d (o: older, then off)",
		             d->past_no[d->overlay - 1]);
}

/* Attach the trend's sink to the start each column shows, before it runs
 * (so its first instant is in the trend); a new start gets a new trend.
 * The start it is on already keeps its sink: setting it again would take
 * the next sample at the time the start stands at, off the 10 ms grid (a
 * command, a step, between two samples).  A new simulation at the old
 * one's address is told by its steps or time going back. */
void
dash_hook(dash *d)
{
	int c;

	if (dash_plant_on(d))   /* the plant's engines: plant_view_snapshot */
		return;
	for (c = 0; c < d->ncols; c++) {
		dash_col *col = &d->col[c];
		as_sim *s = dash_sim(d, c);
		as_sample smp;
		long steps = 0;

		smp.t = 0;
		if (s != NULL) {
			steps = as_sim_steps(s);
			as_sim_sample(s, &smp);
			if (s == col->hooked && steps >= col->hooked_steps &&
			    smp.t >= col->hooked_t) {
				col->hooked_steps = steps;
				col->hooked_t = smp.t;
				continue;
			}
		}
		if (s != NULL || col->hooked != NULL) {
			dash_keep_past(d, col);
			view_trend_clear(&col->trend);
		}
		col->hooked = s;
		col->hooked_steps = steps;
		col->hooked_t = smp.t;
		if (s != NULL)
			as_sim_set_sink(s, DASH_SINK, dash_sink, col, DASH_TREND_DT);
	}
}

static void
dash_unhook(dash *d)
{
	int c;

	for (c = 0; c < d->ncols; c++)
		if (dash_sim(d, c) != NULL)
			as_sim_set_sink(dash_sim(d, c), DASH_SINK, NULL, NULL, 0);
}

static as_scenario *
dash_scenario(dash *d, int c)
{
	return d->ncols == 1 ? d->ctx->ses.sc : d->col[c].sc;
}

/* A compare column's scenario is the session's with the column's mode:
 * re-derived whenever the session's may have changed (a `:set' in the
 * compare view reaches every column, not only the REPL's scenario).  Kept
 * as it was when the mode no longer applies. */
static void
dash_column_scenario(dash *d, int c)
{
	dash_col *col = &d->col[c];
	as_scenario *sc = as_scenario_dup(d->ctx->ses.sc);
	char err[256];

	if (sc == NULL || as_scenario_set(sc, "control.mode", col->mode, err,
	                                  sizeof err) != 0) {
		as_scenario_free(sc);
		return;
	}
	if (d->no_faults)
		as_scenario_fault_clear(sc, -1, NULL, 0);
	as_scenario_free(col->sc);
	col->sc = sc;
}

/* The starts the bottle holds from its pressure now: the plant's bottle
 * (a start's, or at rest), or the scenario's before there is one. */
static void
dash_estimate(dash *d, int c)
{
	dash_col *col = &d->col[c];
	as_sim *s = dash_sim(d, c);
	double bar = col->mk.bottle_bar;
	as_sample smp;
	as_bottle b;

	if (d->trainee) {   /* watch --trainee: the trainee's one count */
		if (s != NULL) {
			as_sim_sample(s, &smp);
			as_sim_bottle(s, 0, &b);
			bar = smp.p_tank * VIEW_BAR;
		}
		share_trainee_marks(dash_scenario(d, c), NULL, s != NULL ? &b :
		                    NULL, &col->mk);
	} else if (s != NULL) { /* a plant at rest too: the compressor's */
		as_sim_sample(s, &smp);
		as_sim_bottle(s, 0, &b);
		bar = smp.p_tank * VIEW_BAR;
		view_estimate_plant(dash_scenario(d, c), &b, &col->mk);
	} else {
		view_estimate(dash_scenario(d, c), bar, &col->mk);
	}
	col->est_bar = bar;
	col->est_wall = wall();
}

/* "Starts left" follows the bottle as it falls: counted again when it has
 * moved by DASH_EST_BAR, at most once a DASH_EST_WALL_S while the engine
 * runs (each count is a few whole starts), at once when it has stopped. */
static void
dash_follow_bottle(dash *d, int running)
{
	int c;

	for (c = 0; c < d->ncols; c++) {
		dash_col *col = &d->col[c];
		double bar = col->snap.s.p_tank * VIEW_BAR;

		if (!isfinite(col->mk.min_start_bar) ||
		    (isfinite(col->est_bar) &&
		     fabs(bar - col->est_bar) <= DASH_EST_BAR) ||
		    (running && wall() - col->est_wall < DASH_EST_WALL_S))
			continue;
		dash_estimate(d, c);
	}
}

/* Marks follow the scenario, which `:' commands may change; the estimates
 * cost some tens of milliseconds per column, so only when asked. */
void
dash_refresh_marks(dash *d, int estimate)
{
	char err[256];
	int c;

	if (dash_plant_on(d)) {
		plant_view_marks(d);
		return;
	}
	for (c = 0; c < d->ncols; c++) {
		dash_col *col = &d->col[c];
		view_marks old = col->mk;

		if (d->ncols > 1)
			dash_column_scenario(d, c);
		view_marks_from(dash_scenario(d, c), &col->mk);
		if (estimate) {
			dash_estimate(d, c);
		} else {
			col->mk.min_start_bar = old.min_start_bar;
			col->mk.starts_left = old.starts_left;
			col->mk.left_bar = old.left_bar;
		}
		/* the single view's: what the session's next start begins from
		 * (the bottle carried, the interlocks' state), as `status' reads */
		as_sim_free(col->preview);
		col->preview = d->ncols == 1 ? cmd_next_sim(d->ctx, err, sizeof err) :
		               as_sim_new(dash_scenario(d, c), err, sizeof err);
	}
}

void
dash_snapshot(dash *d)
{
	int c;

	if (dash_plant_on(d)) {
		plant_view_snapshot(d);
		return;
	}
	for (c = 0; c < d->ncols; c++) {
		dash_col *col = &d->col[c];
		as_sim *s = dash_sim(d, c);
		const as_sim *src;
		as_sample smp;

		/* the plant `reset' leaves, nothing done to it, is made again
		 * from the settings by the next start: the preview is that one */
		if (s != NULL && d->ncols == 1 && cmd_sim_untouched(s) &&
		    col->preview != NULL)
			s = NULL;
		src = s != NULL ? s : col->preview;
		if (src == NULL)
			continue;
		as_sim_sample(src, &smp);
		if (src != col->seen || smp.t < col->snap.s.t ||
		    (s != NULL) != col->snap.started) {
			/* a new start (or a reset): its own notes */
			col->seen = src;
			col->nnote = 0;
		}
		view_snap_of(src, s != NULL, &col->snap);
		if (d->trainee)       /* watch --trainee: no hidden fault */
			share_filter_snap(d->ctx, src, &col->snap);
		if (col->preview != NULL) {
			/* what a fresh start from the scenario begins with */
			col->snap.next_alarms = as_sim_alarms(col->preview);
			col->snap.low_air_bar = as_sim_low_air_pressure(col->preview) *
			                        VIEW_BAR;
		}
		tui_state_of(&col->snap, &col->state);
	}
}

/* Whether the clock runs column c's plant.  It runs in every phase, as
 * the REPL's `run TIME' does: the start, the engine running on its own or
 * coasting after the outcome, a blow-through, the plant at rest (the
 * compressor charging, the receiver warming), until the session is frozen
 * (the caller's test).  It stands only where there is no plant yet (a
 * compare column before its start) and on the single view's untouched
 * plant (the one `reset' leaves, nothing done to it) while its compressor
 * delivers nothing: run on, it would stop following the settings, and
 * `set tank.pressure' would no longer reach the next start
 * (cmd_sim_untouched). */
static int
dash_active(dash *d, int c)
{
	as_sim *s = dash_sim(d, c);
	as_compressor_info ci;

	if (s == NULL)
		return 0;
	if (d->ncols == 1 && cmd_sim_untouched(s)) {
		as_sim_compressor_info(s, &ci);
		return ci.running;
	}
	return 1;
}

static int
dash_any_active(dash *d)
{
	int c;

	if (dash_plant_on(d))   /* the plant's clock runs as `run TIME' does */
		return 1;
	for (c = 0; c < d->ncols; c++)
		if (dash_active(d, c))
			return 1;
	return 0;
}

/* The single view's clock: one `run until T' through the REPL's own
 * dispatcher, so that a journal records it (and a replay repeats it step
 * for step), and the session's after-command work (the runs, the
 * exercise's assessment and time limit) follows the clock as at the
 * prompt.  The output (the run's events) is the event pane's already;
 * only a failure is shown. */
static int
dash_clock_run(dash *d, double t_goal)
{
	char t[40], w0[] = "run", w1[] = "until";
	char *av[] = { w0, w1, t, NULL };

	snprintf(t, sizeof t, "%.17g", t_goal);
	return dash_clock_cmd(d, 3, av);
}

int
dash_clock_cmd(dash *d, int argc, char **av)
{
	cmd_ctx *ctx = d->ctx;
	FILE *oo = ctx->io.out, *oe = ctx->io.err, *mf;
	const char *osrc = ctx->io.source;
	char *buf = NULL;
	size_t len = 0;
	int st, oi = ctx->io.interactive;

	if ((mf = open_memstream(&buf, &len)) == NULL) {
		dash_message(d, 1, "cannot capture the output");
		return CMD_ERROR;
	}
	ctx->io.out = ctx->io.err = mf;
	ctx->io.interactive = 0;
	ctx->io.source = NULL;
	st = cmd_execute(ctx, argc, av);
	fclose(mf);
	ctx->io.out = oo;
	ctx->io.err = oe;
	ctx->io.interactive = oi;
	ctx->io.source = osrc;
	if (st != CMD_OK) {
		char *nl = buf != NULL ? strrchr(buf, '\n') : NULL;

		if (nl != NULL && nl[1] == '\0')
			*nl = '\0';
		nl = buf != NULL ? strrchr(buf, '\n') : NULL;
		dash_message(d, 1, "%s", nl != NULL ? nl + 1 :
		             buf != NULL ? buf : "run failed");
	}
	free(buf);
	return st;
}

/* Advance every active column by dt simulated seconds, one request per
 * column and frame (a request's end is a step's end: fewer, the same
 * steps as one `run until T' of the same length); dt 0 means as far as
 * the wall budget allows, the length learnt from the frames before. */
static void
dash_advance(dash *d, double dt)
{
	double t0 = wall(), spent;
	char err[256];
	int c;

	if (!(dt > 0))
		dt = d->max_chunk > 0 ? d->max_chunk : DASH_CHUNK_S;
	if (dash_plant_on(d) && plant_view_run(d, dt) != CMD_OK) {
		d->ctx->frozen = 1;
		return;
	}
	for (c = 0; c < d->ncols && !dash_plant_on(d); c++) {
		as_sim *s = dash_sim(d, c);
		as_sample smp;

		if (!dash_active(d, c))
			continue;
		if (d->ncols == 1) {
			as_sim_sample(s, &smp);
			if (dash_clock_run(d, smp.t + dt) != CMD_OK) {
				d->ctx->frozen = 1;
				return;
			}
			continue;
		}
		if (as_sim_run(s, AS_RUN_TIME, dt, AS_EV_START, err,
		               sizeof err) >= AS_ERR_STATE) {
			dash_message(d, 1, "%s", err);
			d->ctx->frozen = 1;
			return;
		}
	}
	/* "max": the next frame's length from this one's cost, within a
	 * factor of two a frame so that one slow start does not stall it */
	spent = wall() - t0;
	if (dash_speeds[d->speed] == 0) {
		double f = spent > 1e-4 ? DASH_MAX_BUDGET_S / spent : 2.0;

		d->max_chunk = dt * (f > 2.0 ? 2.0 : f < 0.5 ? 0.5 : f);
		if (d->max_chunk < DASH_CHUNK_S)
			d->max_chunk = DASH_CHUNK_S;
		if (d->max_chunk > DASH_MAX_CHUNK_S)
			d->max_chunk = DASH_MAX_CHUNK_S;
	}
}

void
dash_step_rev(dash *d)
{
	char err[256];
	int c;

	if (dash_plant_on(d)) {
		dash_message(d, 0, "one revolution: not for a plant's engine "
		                   "(p pauses the plant)");
		return;
	}
	d->ctx->frozen = 1;
	if (d->ncols == 1) {
		/* the REPL's `step': journaled, and a replay repeats it */
		if (d->ctx->ses.sim != NULL && as_sim_metrics(d->ctx->ses.sim)->started &&
		    dash_command(d, "step") == CMD_OK)
			dash_message(d, 0, "one revolution; paused");
		return;
	}
	for (c = 0; c < d->ncols; c++) {
		as_sim *s = dash_sim(d, c);

		if (s == NULL || !as_sim_metrics(s)->started)
			continue;
		if (as_sim_run(s, AS_RUN_REVS, 1.0, AS_EV_START, err,
		               sizeof err) >= AS_ERR_STATE)
			dash_message(d, 1, "%s", err);
	}
	dash_message(d, 0, "one revolution; paused");
}

void
dash_reset(dash *d)
{
	int c;

	if (d->ncols == 1) {
		/* the session's own reset: bottle full, settings and faults kept */
		dash_command(d, "reset");
		dash_refresh_marks(d, 0);
		return;
	} else {
		for (c = 0; c < d->ncols; c++) {
			as_sim_free(d->col[c].own);
			d->col[c].own = NULL;
		}
	}
	dash_refresh_marks(d, 0);
	dash_hook(d);
	dash_message(d, 0, "reset: ready for a fresh start");
}

/* The start key: whatever the engine accepts starts (the REPL's `start'
 * in the single view); a refusal shows the engine's reason. */
int
dash_start(dash *d)
{
	char err[256];
	double least;
	int c;

	if (dash_plant_on(d))
		return plant_view_start(d);
	if (d->ncols == 1) {
		dash_command(d, "start");
		return 0;
	}
	for (c = 0; c < d->ncols; c++) {
		as_sim *s;

		/* the low-air level, as the REPL's start has it */
		(void)as_scenario_least_start(d->col[c].sc, &least, err,
		                              sizeof err);
		s = as_sim_new(d->col[c].sc, err, sizeof err);

		if (s == NULL || as_sim_start(s, err, sizeof err) != 0) {
			as_sim_free(s);
			return dash_message(d, 1, "%s", err), -1;
		}
		as_sim_free(d->col[c].own);
		d->col[c].own = s;
	}
	dash_hook(d);
	dash_message(d, 0, "started %d modes on one clock", d->ncols);
	return 0;
}

void
dash_stop(dash *d)
{
	char err[256];
	int c;

	if (dash_plant_on(d)) {
		dash_message(d, 1, "abort: the plant's engines have no stop in "
		             "the engine library yet");
		return;
	}
	if (d->ncols == 1) {
		dash_command(d, "stop");
		return;
	}
	for (c = 0; c < d->ncols; c++)
		if (d->col[c].own != NULL &&
		    as_sim_stop(d->col[c].own, err, sizeof err) != 0)
			dash_message(d, 1, "%s", err);
}

static int
dash_setup(dash *d, cmd_ctx *ctx, char *const *modes, int nmodes, char *err,
           size_t errlen)
{
	int c;

	d->ctx = ctx;
	d->ncols = nmodes > 0 ? nmodes : 1;
	d->pl_shown = -1;
	d->pl_est_sel = -1;
	d->speed = 3;                /* 1x */
	for (c = 0; c < TUI_MAX_COLS; c++)
		d->col[c].est_bar = NAN;
	for (c = 0; c < nmodes; c++) {
		d->col[c].sc = as_scenario_dup(ctx->ses.sc);
		if (d->col[c].sc == NULL) {
			snprintf(err, errlen, "out of memory");
			return -1;
		}
		if (as_scenario_set(d->col[c].sc, "control.mode", modes[c], err,
		                    errlen) != 0)
			return -1;
		if (d->no_faults)
			as_scenario_fault_clear(d->col[c].sc, -1, NULL, 0);
		snprintf(d->col[c].mode, sizeof d->col[c].mode, "%s", modes[c]);
	}
	dash_refresh_marks(d, 0);
	return 0;
}

static void
dash_teardown(dash *d)
{
	int c;

	dash_unhook(d);              /* the REPL's start outlives the panel */
	for (c = 0; c < TUI_MAX_COLS; c++) {
		as_sim_free(d->col[c].own);
		as_sim_free(d->col[c].preview);
		as_scenario_free(d->col[c].sc);
	}
	if (d->ctx->ses.sim != NULL)  /* the panel showed them */
		d->ctx->ses.events_shown = as_sim_event_count(d->ctx->ses.sim);
}

typedef struct dash_stats_out {
	const dash *d;
	double t_open;
} dash_stats_out;

static void
dash_stats_rect(FILE *fp, const char *name, tui_rect r)
{
	fprintf(fp, "rect %s %d %d %d %d\n", name, r.y, r.x, r.h, r.w);
}

/* The layout of the last frame, as the view drew it (dash_draw: the
 * panels of tui_panels_layout, each gauge gauge_h rows under the one
 * before, below a header row in compare), so tests/tui/dashboard.sh can
 * check the screen against the layout at the size it names. */
static void
dash_stats_layout(FILE *fp, const dash *d)
{
	tui_panels p;
	int c, i;

	tui_panels_layout(d->last_w, d->last_h, d->ncols, tui_ngauges, &p);
	fprintf(fp, "layout %d %d ok %d gauge_h %d gauges %d\n", d->last_w,
	        d->last_h, p.ok, p.gauge_h, tui_ngauges);
	if (!p.ok)
		return;
	dash_stats_rect(fp, "title", p.title);
	for (c = 0; c < d->ncols; c++)
		dash_stats_rect(fp, "gauges", p.gauges[c]);
	dash_stats_rect(fp, "trend", p.trend);
	dash_stats_rect(fp, "events", p.events);
	dash_stats_rect(fp, "msg", p.msg);
	dash_stats_rect(fp, "footer", p.footer);
	for (c = 0; c < d->ncols; c++)
		for (i = 0; i < tui_ngauges; i++) {
			gauge_layout g;

			tui_gauges[i]->layout(&d->col[c].snap, &d->col[c].mk,
			                      p.gauges[c].w, &g);
			fprintf(fp, "gauge %s %d %d\n", g.name, p.gauges[c].y +
			        (d->ncols > 1) + i * p.gauge_h, p.gauges[c].x);
		}
}

static int
dash_stats_fn(FILE *fp, const void *ud)
{
	const dash_stats_out *o = ud;
	const view_trend *tb = &o->d->col[0].trend;

	fprintf(fp, "frames %ld wall %.3f busy %.3f\n", o->d->frames,
	        wall() - o->t_open, o->d->busy);
	/* what the first column's trend holds, for the tests */
	fprintf(fp, "trend samples %ld first %.3f last %.3f bins %d bin %.3f\n",
	        tb->samples, tb->n > 0 ? tb->t_first : NAN,
	        tb->n > 0 ? tb->t[tb->n - 1] : NAN, tb->n, tb->bin);
	dash_stats_layout(fp, o->d);
	return ferror(fp) ? -1 : 0;
}

/* For the tests (AIRSTART_DASH_STATS): written whole or not at all, as
 * every file airstart writes (airstart/files.h); a test's diagnostics
 * need no message. */
static void
dash_stats(const dash *d, double t_open)
{
	const char *path = getenv("AIRSTART_DASH_STATS");
	dash_stats_out o = { d, t_open };
	char err[600];

	if (path != NULL && *path != '\0')
		as_file_write(path, dash_stats_fn, &o, err, sizeof err);
}

static void
dash_loop(dash *d)
{
	double t_open = wall();
	int stats_w = 0, stats_h = 0;

	d->wall_last = t_open;
	while (!d->leave && !d->ctx->quit && term_signal() == 0) {
		double now = wall(), dt = now - d->wall_last, t_busy;
		int ch, active, sh;
		char note[200];

		/* a shared session's trainees (share.c), once a frame */
		sh = share_poll(d->ctx, d->rp != NULL &&
		                !journal_replay_done(d->rp) ? SHARE_AT_REPLAY :
		                SHARE_AT_FRAME, note, sizeof note);
		if (sh & SHARE_RAN) {
			dash_refresh_marks(d, 0);
			dash_hook(d);
		}
		if (sh & SHARE_NOTE)
			dash_message(d, 0, "%s", note);

		d->wall_last = now;
		if (dt > 0.25)
			dt = 0.25;           /* after a stall: never leap */
		if (d->rp != NULL) {
			/* the journal's commands move the clock, not the panel */
			dash_replay_frame(d, dt);
			active = !d->rp_paused;
			if (d->msg[0] == '\0' && d->rp_result[0] != '\0')
				dash_message(d, journal_replay_failed(d->rp), "%s",
				             d->rp_result);
		} else {
			active = !d->ctx->frozen && dash_any_active(d);
			if (active)
				dash_advance(d, dash_speeds[d->speed] * dt);
		}
		dash_snapshot(d);
		d->blink_on = fmod(now, 1.0) < 0.5;
		dash_follow_bottle(d, active);
		if (d->msg[0] != '\0' && now - d->msg_wall > DASH_MSG_S)
			d->msg[0] = '\0';
		dash_draw(d);
		if (d->last_w != stats_w || d->last_h != stats_h) {
			/* a new size: its layout, for the tests, at once */
			stats_w = d->last_w;
			stats_h = d->last_h;
			dash_stats(d, t_open);
		}
		d->frames++;
		t_busy = wall() - now;
		d->busy += t_busy;
		if (active || d->in_cmd)
			term_timeout((int)fmax(1.0, (DASH_FRAME_S - t_busy) * 1000.0));
		else
			term_timeout(sh ? (int)(DASH_FRAME_S * 1000) : DASH_IDLE_MS);
		ch = getch();
		while (ch != ERR) {
			dash_key(d, ch);
			if (d->leave)
				break;
			term_timeout(0);
			ch = getch();
		}
	}
	dash_stats(d, t_open);
}

/* The live dashboard, or (rp not NULL) the playback of a journal at
 * speed index speed. */
static int
dash_run(cmd_ctx *ctx, char *const *modes, int nmodes, int no_faults,
         journal_replay *rp, const char *file, int speed, char *err,
         size_t errlen)
{
	dash *d = calloc(1, sizeof *d);
	int r = -1;

	if (d == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	d->no_faults = no_faults;
	d->rp = rp;
	if (file != NULL)
		snprintf(d->rp_file, sizeof d->rp_file, "%s", file);
	d->trainee = ctx->trainee_view && nmodes == 0;  /* dash_trainee.c */
	if (nmodes < 0 || nmodes > TUI_MAX_COLS) {
		snprintf(err, errlen, "compare shows 2 to %d modes", TUI_MAX_COLS);
	} else if (dash_setup(d, ctx, modes, nmodes, err, errlen) == 0 &&
	           term_open(&d->caps, err, errlen) == 0) {
		/* the first frame before the estimates, which take a moment */
		dash_message(d, 0, "estimating the bottle's starts...");
		dash_snapshot(d);
		dash_draw(d);
		dash_refresh_marks(d, 1);
		if (rp != NULL) {
			d->speed = speed;
			dash_hook(d);
			dash_message(d, 0, "replaying %s: space pauses, j next "
			             "event, +- speed, q leaves", file);
		} else {
			dash_message(d, 0, "s start  ? keys");
		}
		dash_loop(d);
		term_close();
		r = 0;
	}
	dash_teardown(d);
	for (int i = 0; i < d->npast; i++)
		free(d->past[i]);
	free(d);
	return r;
}

int
tui_dashboard(cmd_ctx *ctx, char *const *modes, int nmodes, int no_faults,
              char *err, size_t errlen)
{
	return dash_run(ctx, modes, nmodes, no_faults, NULL, NULL, 0, err,
	                errlen);
}

int
tui_replay(cmd_ctx *ctx, const char *file, double speed, char *err,
           size_t errlen)
{
	journal_replay *rp;
	int i, k = 3, r;

	/* the nearest of the dashboard's speeds (0: as fast as it goes) */
	for (i = 0; i < dash_nspeeds; i++)
		if (dash_speeds[i] == speed)
			k = i;
	/* the session restored before the screen is taken: an error reads
	 * as at the prompt */
	if ((rp = journal_replay_open(ctx, file)) == NULL) {
		snprintf(err, errlen, "the journal could not be replayed");
		return 1;
	}
	r = dash_run(ctx, NULL, 0, 0, rp, file, k, err, errlen);
	if (r == 0) {
		long line, nlines, events;

		journal_replay_where(rp, &line, &nlines, &events);
		if (journal_replay_done(rp))
			snprintf(err, errlen, "%s", journal_replay_result(rp));
		else
			snprintf(err, errlen, "replay %s: left at line %ld of %ld, "
			         "%ld events as recorded so far", file, line, nlines,
			         events);
		r = journal_replay_failed(rp) ? 2 : 0;
	}
	journal_replay_close(ctx, rp);
	return r;
}
