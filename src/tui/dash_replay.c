/*
 * dash_replay.c - a journal played back on the dashboard (watch
 * --replay): the journal's own commands, run whole by the replay that
 * `replay' uses and checked event by event, so the numbers are the batch
 * replay's; the pacing only decides when each runs.  Each command is
 * given the simulated time it took in the recording, out of a credit the
 * wall clock fills at the chosen speed of time, so the dashboard's own
 * frame-sized advances play back smoothly and a long `run' typed at the
 * prompt plays as one jump after its time.  j runs ahead to the journal's
 * next event and pauses; the end shows the check's outcome.
 */
#include "tui/dash_impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli/journal.h"

#define RP_BUDGET_S 0.030        /* wall time a frame spends on commands */
#define RP_LAG_S 0.25            /* simulated seconds (at 1x) the replay may
                                    fall behind before it lets go */

static double
rp_wall(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A command that only ran the clock: the marks (from the scenario) need
 * no refresh after it. */
static int
rp_clock_only(const char *line)
{
	return strncmp(line, "run", 3) == 0 || strncmp(line, "step", 4) == 0;
}

/* The outcome, on the message line (the journal's file name without its
 * directory) and whole in the event pane. */
static void
rp_finish(dash *d)
{
	const char *res = journal_replay_result(d->rp);
	const char *base = strrchr(d->rp_file, '/');
	int failed = journal_replay_failed(d->rp);
	long line, nlines, events;
	int at;

	base = base != NULL ? base + 1 : d->rp_file;
	journal_replay_where(d->rp, &line, &nlines, &events);
	if (failed)
		snprintf(d->rp_result, sizeof d->rp_result, "REPLAY DIFFERS at "
		         "%.200s:%ld (event pane; q leaves)", base, line);
	else
		snprintf(d->rp_result, sizeof d->rp_result, "replay %.200s: "
		         "identical, %ld events every one as recorded", base,
		         events);
	dash_message(d, failed, "%s", d->rp_result);
	/* the whole text, cut into the pane's lines */
	d->nout = 0;
	for (at = 0; res[at] != '\0' && d->nout < DASH_OUT_LINES; ) {
		int n = (int)strlen(res + at);

		if (n > 78)
			n = 78;
		snprintf(d->out[d->nout++], sizeof d->out[0], "%.*s", n, res + at);
		at += n;
	}
	d->rp_paused = 1;
}

/* One command of the journal, its output (the events, which the pane
 * shows anyway, and a difference, which rp_finish shows) kept off the
 * screen. */
static void
rp_step(dash *d)
{
	cmd_ctx *ctx = d->ctx;
	FILE *oo = ctx->io.out, *oe = ctx->io.err, *mf;
	char *buf = NULL;
	size_t len = 0;
	int oi = ctx->io.interactive;

	if ((mf = open_memstream(&buf, &len)) == NULL)
		return;
	ctx->io.out = ctx->io.err = mf;
	ctx->io.interactive = 0;
	(void)journal_replay_step(ctx, d->rp);
	fclose(mf);
	free(buf);
	ctx->io.out = oo;
	ctx->io.err = oe;
	ctx->io.interactive = oi;
	if (!rp_clock_only(journal_replay_last(d->rp)))
		dash_refresh_marks(d, 0);
	dash_hook(d);            /* a new start's trend, before it runs */
	if (journal_replay_done(d->rp))
		rp_finish(d);
}

void
dash_replay_frame(dash *d, double dt)
{
	double speed = dash_speeds[d->speed], t0 = rp_wall();

	if (d->rp == NULL || d->rp_paused || journal_replay_done(d->rp))
		return;
	if (speed > 0)
		d->rp_credit += speed * dt;
	while (!journal_replay_done(d->rp)) {
		double cost = journal_replay_next_cost(d->rp);

		if (speed > 0 && cost > d->rp_credit)
			break;
		if (speed > 0)
			d->rp_credit -= cost;
		rp_step(d);
		if (rp_wall() - t0 > RP_BUDGET_S) {
			/* behind the clock: a little catching up, not a leap */
			if (speed > 0 && d->rp_credit > speed * RP_LAG_S)
				d->rp_credit = speed * RP_LAG_S;
			break;
		}
	}
}

void
dash_replay_jump(dash *d)
{
	long line, nlines, e0, e1;

	if (journal_replay_done(d->rp)) {
		dash_message(d, 0, "the replay has ended");
		return;
	}
	journal_replay_where(d->rp, &line, &nlines, &e0);
	e1 = e0;
	while (!journal_replay_done(d->rp) && e1 == e0) {
		rp_step(d);
		journal_replay_where(d->rp, &line, &nlines, &e1);
	}
	d->rp_credit = 0;
	if (journal_replay_done(d->rp))
		return;              /* rp_finish said how it ended */
	d->rp_paused = 1;
	dash_snapshot(d);
	if (d->col[0].snap.nev > 0) {
		const as_event *ev = &d->col[0].snap.ev[d->col[0].snap.nev - 1];

		dash_message(d, 0, "at %.3f s %s (journal line %ld); paused: "
		             "space plays, j next", ev->t, as_event_name(ev->kind),
		             line);
	} else {
		dash_message(d, 0, "journal line %ld; paused", line);
	}
}

int
dash_replay_key(dash *d, int ch)
{
	switch (ch) {
	case ' ':
	case 'p':
		if (journal_replay_done(d->rp)) {
			dash_message(d, 0, "the replay has ended: q leaves");
			break;
		}
		d->rp_paused = !d->rp_paused;
		dash_message(d, 0, d->rp_paused ? "replay paused" :
		             "replaying");
		break;
	case 'j': case 'n': case 'N':
		dash_replay_jump(d);
		break;
	case 's': case 'a': case '.': case 'f': case 'r': case 'k': case ':':
		dash_message(d, 1, "replaying a journal: keys that change the "
		             "session are off (q leaves)");
		break;
	default:
		return 0;            /* the view's keys: speed, o, i, ?, q */
	}
	return 1;
}
