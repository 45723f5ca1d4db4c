/*
 * dash_keys.c - what the instructor's keys do: start, abort, pause, one
 * revolution, speed of time, the fault menu, reset, the `:' command line
 * (the REPL's own parser and dispatcher, output captured, and the REPL's
 * own history: what is typed here is recalled at the prompt afterwards
 * and the other way round) and q.
 */
#include "tui/dash_impl.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/lineinput.h"
#include "cli/script.h"

static void
dash_capture(dash *d, char *text)
{
	char *line, *save = NULL;

	d->nout = 0;
	d->out_dropped = 0;
	d->out_back = 0;
	for (line = strtok_r(text, "\n", &save); line != NULL;
	     line = strtok_r(NULL, "\n", &save)) {
		if (d->nout == DASH_OUT_LINES) {
			memmove(d->out[0], d->out[1],
			        (DASH_OUT_LINES - 1) * sizeof d->out[0]);
			d->nout--;
			d->out_dropped++;
		}
		snprintf(d->out[d->nout++], sizeof d->out[0], "%s", line);
	}
}

/* The output pane scrolls (its rows as the last frame wrapped them);
 * nonzero when ch was a scroll key.  Any other key closes it. */
static int
dash_output_key(dash *d, int ch)
{
	int most = d->out_rows - d->out_page, back = d->out_back;

	switch (ch) {
	case KEY_UP: back++; break;
	case KEY_DOWN: back--; break;
	case KEY_PPAGE: back += d->out_page > 1 ? d->out_page - 1 : 1; break;
	case KEY_NPAGE: back -= d->out_page > 1 ? d->out_page - 1 : 1; break;
	case KEY_HOME: back = most; break;
	case KEY_END: back = 0; break;
	default: return 0;
	}
	d->out_back = back > most ? most : back;
	if (d->out_back < 0)
		d->out_back = 0;
	return 1;
}

int
dash_command(dash *d, const char *line)
{
	cmd_ctx *ctx = d->ctx;
	char *buf;
	int st, pane, wide;

	if (d->trainee && dash_trainee_command(d, line))
		return d->msg_alarm ? CMD_ERROR : CMD_OK;  /* refused, or sent */
	/* on the panel, an instructor's `run' after `freeze' lets the clock
	 * go on (at the prompt it runs to the start's end) */
	if (ctx->frozen && strcmp(line, "run") == 0) {
		ctx->frozen = 0;
		dash_message(d, 0, "running");
		return CMD_OK;
	}
	/* the pane lists the start's events: a key's message is what else
	 * the command said (a start's "0.000 s start ..." would stand under
	 * the list long after, as if it came last) */
	pane = ctx->event_pane;
	ctx->event_pane = 1;
	st = script_run_captured(ctx, line, &buf);
	ctx->event_pane = pane;
	if (buf == NULL) {           /* it did not run */
		dash_message(d, 1, "cannot capture the output");
		return st;
	}
	dash_capture(d, buf);
	free(buf);
	/* one line in the message line; more in the pane, which has the last
	 * one too; so has a line too long for the message line (an error's
	 * words wrapped there, not cut at the edge) */
	wide = d->nout == 1 && tui_wrap_rows(d->out[0], COLS) > 1;
	if (d->nout > 1)
		dash_message(d, st != CMD_OK, "%s: %d lines of output above", line,
		             d->nout);
	else if (wide)
		dash_message(d, st != CMD_OK, "%.*s: %s; the whole answer is "
		             "above", (int)strcspn(line, " "), line,
		             st == CMD_OK ? "ok" : "failed");
	else if (d->nout == 1)
		dash_message(d, st != CMD_OK, "%s", d->out[0]);
	else
		dash_message(d, st != CMD_OK, "%s: %s", line,
		             st == CMD_OK ? "ok" : "failed");
	if (d->nout <= 1 && !wide)
		d->nout = 0;
	/* the command may have changed the scenario, or made a new start */
	dash_refresh_marks(d, 1);
	dash_hook(d);
	return st;
}

#ifdef AS_MAX_FAULTS
/* One column: a prepared fault of the session, as `inject' makes it (the
 * next starts have it too), and in this start under the same id.  The
 * compare columns: in their own starts only. */
static int
dash_fault_add(dash *d, as_sim *s, const as_fault *f, char *err,
               size_t errlen)
{
	int id;

	if (d->ncols > 1)
		return as_sim_fault_add(s, f, err, errlen);
	id = as_scenario_fault_add(d->ctx->sc, f, err, errlen);
	if (id < 0)
		return -1;
	if (as_sim_fault_add_id(s, id, f, err, errlen) < 0) {
		as_scenario_fault_clear(d->ctx->sc, id, NULL, 0);
		return -1;
	}
	return id;
}
#endif

/* The single view's fault keys as the REPL's `inject' (journaled, and a
 * replay repeats them): misfire on the chosen cylinders, friction x1.5,
 * starter wear x0.7, a leak of 0.05 kg/s.  0 when done so. */
static int
dash_inject(dash *d, int kind)
{
	char line[96], cyl[32] = "";
	int k, n = 0;

	if (d->ncols != 1)
		return -1;
	if (d->ctx->sim == NULL) {
		dash_message(d, 1, "no start yet: press s first");
		return 0;
	}
	for (k = 0; k < 9; k++)
		if (d->menu_cyl & (1u << k))
			n += snprintf(cyl + n, sizeof cyl - (size_t)n, "%s%d",
			              n > 0 ? "," : "", k + 1);
	switch (kind) {
	case 0: snprintf(line, sizeof line, "inject misfire %s", cyl); break;
	case 1: snprintf(line, sizeof line, "inject friction all 1.5"); break;
	case 2: snprintf(line, sizeof line, "inject starter-wear 0.7"); break;
	default: snprintf(line, sizeof line, "inject leak 0.05"); break;
	}
	/* its message is inject's own: the fault's number, what it is and
	 * when it applies (this start, or the next ones once this has
	 * ended) */
	(void)dash_command(d, line);
	return 0;
}

/* Misfire on the chosen cylinders, and the other faults with a value
 * each: the single view's through `inject', the compare columns' through
 * the engine's fault table when the library has one. */
static void
dash_fault(dash *d, int kind)
{
	char err[256], text[96];
	int c;

	if (dash_inject(d, kind) == 0)
		return;
	for (c = 0; c < d->ncols; c++) {
		as_sim *s = dash_sim(d, c);
#ifdef AS_MAX_FAULTS
		as_fault f;

		memset(&f, 0, sizeof f);
		f.trigger = AS_TRIG_NOW;
		f.kind = (as_fault_kind)kind;
		f.cylinders = d->menu_cyl;
		f.term = AS_FT_ALL;
		f.value = kind == AS_FAULT_FRICTION ? 1.5 :
		          kind == AS_FAULT_STARTER_WEAR ? 0.7 :
		          kind == AS_FAULT_LEAK ? 0.05 : 0;
		if (s == NULL) {
			dash_message(d, 1, "no start yet: press s first");
			return;
		}
		if (dash_fault_add(d, s, &f, err, sizeof err) < 0) {
			dash_message(d, 1, "%s", err);
			return;
		}
		as_fault_describe(&f, text, sizeof text);
#else
		as_sample smp;

		(void)err;
		if (kind != 0) {
			dash_message(d, 1, "only misfire: this build has no "
			             "fault table");
			return;
		}
		if (s == NULL) {
			dash_message(d, 1, "no start yet: press s first");
			return;
		}
		as_sim_set_misfire(s, d->menu_cyl);
		as_sim_sample(s, &smp);
		snprintf(text, sizeof text, "misfire mask 0x%x", d->menu_cyl);
		dash_note_add(&d->col[c], smp.t, "fault: %s (instructor)", text);
#endif
		dash_message(d, 0, "fault injected: %s", text);
	}
}

static void
dash_clear_faults(dash *d)
{
	int c;

	if (d->ncols == 1) {
		/* the REPL's own, journaled */
		if (dash_command(d, "clear all") == CMD_OK)
			dash_message(d, 0, "faults cleared");
		return;
	}
	for (c = 0; c < d->ncols; c++) {
		as_sim *s = dash_sim(d, c);
#ifdef AS_MAX_FAULTS
		char err[256];

		if (s != NULL && as_sim_fault_count(s) > 0)
			as_sim_fault_clear(s, -1, err, sizeof err);
		if (d->ncols == 1)
			as_scenario_fault_clear(d->ctx->sc, -1, NULL, 0);
#else
		if (s != NULL)
			as_sim_set_misfire(s, 0);
#endif
	}
	dash_message(d, 0, "faults cleared");
}

/* k: acknowledge every alarm of every start shown (the engine logs each
 * acknowledgement). */
static void
dash_ack(dash *d)
{
	char err[256];
	int c, n = 0;

	if (d->ncols == 1) {
		/* `ack all', journaled; the count from the snapshot before */
		n = d->col[0].snap.unacked;
		if (dash_command(d, "ack all") != CMD_OK)
			return;
		dash_snapshot(d);
		n -= d->col[0].snap.unacked;
		if (n <= 0)
			dash_message(d, 0, "no alarm to acknowledge");
		else
			dash_message(d, 0, "%d alarm%s acknowledged", n,
			             n == 1 ? "" : "s");
		return;
	}
	for (c = 0; c < d->ncols; c++) {
		as_sim *s = dash_sim(d, c);
		int k = s != NULL ? as_sim_alarm_ack(s, -1, err, sizeof err) : 0;

		if (k > 0)
			n += k;
	}
	if (n == 0)
		dash_message(d, 0, "no alarm to acknowledge");
	else
		dash_message(d, 0, "%d alarm%s acknowledged", n, n == 1 ? "" : "s");
}

static void
dash_menu_key(dash *d, int ch)
{
	enum { MISFIRE = 0, FRICTION = 1, WEAR = 2, LEAK = 4 };

	if (ch >= '1' && ch <= '9') {
		d->menu_cyl ^= 1u << (ch - '1');
		return;
	}
	d->menu = 0;
	switch (ch) {
	case 'm':
		if (d->menu_cyl == 0)
			dash_message(d, 1, "choose cylinders with 1-9 first");
		else
			dash_fault(d, MISFIRE);
		d->menu = d->menu_cyl == 0;
		break;
	case 'f': dash_fault(d, FRICTION); break;
	case 'w': dash_fault(d, WEAR); break;
	case 'l': dash_fault(d, LEAK); break;
	case 'c': dash_clear_faults(d); break;
	default: dash_message(d, 0, "fault menu closed"); break;
	}
}

/* The history: the prompt's when there is one (ctx->input), else the
 * dashboard's own, for `-c watch' and a dashboard with no REPL. */
static void
dash_hist_add(dash *d, const char *line)
{
	if (lineinput_history_add(d->ctx->input, line) == 0)
		return;
	if (d->nhist < DASH_HIST)
		d->nhist++;
	memmove(d->hist[1], d->hist[0], (DASH_HIST - 1) * sizeof d->hist[0]);
	snprintf(d->hist[0], sizeof d->hist[0], "%s", line);
}

/* The n-th newest entry into d->cmd; -1 when there is none. */
static int
dash_hist_get(dash *d, int n)
{
	if (d->ctx->input != NULL)
		return lineinput_history_get(d->ctx->input, n, d->cmd,
		                             sizeof d->cmd);
	if (n >= d->nhist)
		return -1;
	snprintf(d->cmd, sizeof d->cmd, "%s", d->hist[n]);
	return 0;
}

static void
dash_cmd_key(dash *d, int ch)
{
	if (ch == '\n' || ch == '\r' || ch == KEY_ENTER) {
		d->in_cmd = 0;
		d->cmd[d->cmdlen] = '\0';
		if (d->cmdlen == 0)
			return;
		dash_hist_add(d, d->cmd);
		d->hpos = -1;
		dash_command(d, d->cmd);
	} else if (ch == 27) {
		d->in_cmd = 0;
	} else if (ch == KEY_BACKSPACE || ch == 127 || ch == 8) {
		if (d->cmdlen > 0)
			d->cmdlen--;
		else
			d->in_cmd = 0;
	} else if (ch == KEY_UP || ch == KEY_DOWN) {
		int at = d->hpos + (ch == KEY_UP ? 1 : -1);

		if (at < 0) {
			d->hpos = -1;
			d->cmdlen = 0;
			return;
		}
		if (dash_hist_get(d, at) != 0)
			return;          /* past the oldest: the line stays */
		d->hpos = at;
		d->cmdlen = (int)strlen(d->cmd);
	} else if (ch >= 0x20 && ch < 0x7f &&
	           d->cmdlen < (int)sizeof d->cmd - 1) {
		d->cmd[d->cmdlen++] = (char)ch;
	}
}

/* i: the instructor's panel on and off; none in the trainee's view */
static void
dash_instructor_key(dash *d)
{
	if (d->ctx->trainee_view)
		dash_message(d, 0, "the trainee's view has no instructor panel");
	else if (d->ctx->ex.state == EX_NONE)
		dash_message(d, 0, "no exercise: the instructor panel shows an "
		             "exercise's faults and score");
	else if (d->ncols != 1)
		dash_message(d, 0, "the instructor panel is the single view's");
	else {
		d->instr_off = !d->instr_off;
		dash_message(d, 0, "instructor panel %s",
		             d->instr_off ? "off (i: on)" : "on");
	}
}

static const char *const help_pages[DASH_HELP_PAGES] = {
	"s start a abort p pause k ack n 1 rev +- speed f faults r reset "
	": command q REPL",
	"o lay a finished start over  i instructor panel  j replay: next "
	"event  ? more",
	"axis: " TREND_LEGEND,
	"output: Up Down PgUp PgDn Home End scroll it, any other key closes",
};

int
dash_key(dash *d, int ch)
{
	int help;

	if (ch == KEY_RESIZE)
		return 1;            /* the next frame lays out anew */
	if (d->in_cmd) {
		dash_cmd_key(d, ch);
		return 1;
	}
	if (d->menu) {
		dash_menu_key(d, ch);
		return 1;
	}
	/* `?' again: the next page of help */
	help = ch == '?' || ch == 'h' ? d->help_page % DASH_HELP_PAGES : 0;
	d->help_page = 0;
	if (d->nout > 0 && dash_output_key(d, ch))
		return 1;
	if (d->trainee && dash_trainee_key(d, ch))
		return 1;
	d->nout = 0;
	d->out_back = 0;
	d->msg[0] = '\0';           /* the next key clears the message line */
	if (d->rp != NULL && dash_replay_key(d, ch))
		return 1;
	switch (ch) {
	case 'q': d->leave = 1; break;
	case 's': dash_start(d); break;
	case 'a': dash_stop(d); break;
	case ' ':
	case 'p':
		d->ctx->frozen = !d->ctx->frozen;
		dash_message(d, 0, d->ctx->frozen ? "paused" : "running");
		break;
	case 'n': case '.': dash_step_rev(d); break;
	case '+': case '=': case '>':
		if (d->speed < dash_nspeeds - 1)
			d->speed++;
		break;
	case '-': case '<':
		if (d->speed > 0)
			d->speed--;
		break;
	case 'f':
		d->menu = 1;
		d->menu_cyl = 0;
		break;
	case 'r': dash_reset(d); break;
	case 'k': dash_ack(d); break;
	case 'o': dash_overlay_next(d); break;
	case 'i': dash_instructor_key(d); break;
	case 'j':
		dash_message(d, 0, "j goes to a journal's next event as it plays "
		             "back: watch --replay FILE");
		break;
	case ':':
		d->in_cmd = 1;
		d->cmdlen = 0;
		d->hpos = -1;
		break;
	case '?': case 'h':
		/* 80 columns at most: the width of the smallest screen */
		dash_message(d, 0, "%s", help_pages[help]);
		d->help_page = help + 1;
		break;
	default:
		return 0;
	}
	return 1;
}
