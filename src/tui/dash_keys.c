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
#include "tui/instructor.h"

void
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
	pane = ctx->io.event_pane;
	ctx->io.event_pane = 1;
	st = script_run_captured(ctx, line, &buf);
	ctx->io.event_pane = pane;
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

/* The fault menu's keys, each a fault word of the library's table
 * (fault_words.c), which gives its typical arguments too (its example,
 * CYL standing for the cylinders chosen with 1-9): the menu keeps no
 * kinds or values of its own. */
static const struct {
	int key;
	const char *word;
} menu_faults[] = {
	{ 'm', "misfire" },
	{ 'd', "fuel-delay" },
	{ 'f', "friction" },
	{ 'w', "starter-wear" },
	{ 'l', "leak" },
};

#define N_MENU_FAULTS ((int)(sizeof menu_faults / sizeof menu_faults[0]))

/* Menu entry i's word in the library's table; NULL if it has none. */
static const as_fault_word *
menu_word(int i)
{
	for (int j = 0; j < as_fault_word_count(); j++)
		if (strcmp(as_fault_word_at(j)->name, menu_faults[i].word) == 0)
			return as_fault_word_at(j);
	return NULL;
}

/* The fault's words with the chosen cylinders for CYL: "fuel-delay 1,3
 * 6 s".  0, or -1 when it needs cylinders and none is chosen. */
static int
menu_fault_text(const dash *d, const as_fault_word *fw, char *buf,
                size_t len)
{
	const char *ex = fw->example != NULL ? fw->example : "";
	const char *at = strstr(ex, "CYL");
	char cyl[64] = "";
	int k, n = 0;

	for (k = 0; k < 9; k++)
		if (d->menu_cyl & (1u << k))
			n += snprintf(cyl + n, sizeof cyl - (size_t)n, "%s%d",
			              n > 0 ? "," : "", k + 1);
	if (at == NULL) {
		snprintf(buf, len, "%s %s", fw->name, ex);
		return 0;
	}
	if (n == 0)
		return -1;
	snprintf(buf, len, "%s %.*s%s%s", fw->name, (int)(at - ex), ex, cyl,
	         at + 3);
	return 0;
}

int
dash_menu_line(const dash *d, char *buf, size_t len, int width)
{
	char cyl[16] = "";
	int c, k = 0;

	for (c = 0; c < 9; c++)
		if (d->menu_cyl & (1u << c))
			cyl[k++] = (char)('1' + c);
	cyl[k] = '\0';
	/* the widest form that fits: the faults with their values, then
	 * with their words alone */
	for (int form = 0; form < 2; form++) {
		size_t used = (size_t)snprintf(buf, len, form == 0 ?
		              "FAULTS cyl [%s] 1-9 choose" : "cyl[%s]", cyl);

		for (int i = 0; i < N_MENU_FAULTS; i++) {
			const as_fault_word *fw = menu_word(i);
			const char *ex = fw != NULL && fw->example != NULL ?
			                 fw->example : "";

			if (fw == NULL)
				continue;
			if (strncmp(ex, "CYL", 3) == 0)
				ex += ex[3] == ' ' ? 4 : 3;
			used += (size_t)snprintf(buf + (used < len ? used : len),
			                         used < len ? len - used : 0,
			                         form == 0 ? "  %c %s%s%s" : " %c %s",
			                         menu_faults[i].key, fw->name,
			                         *ex != '\0' ? " " : "", ex);
		}
		/* on a plant, c is the chosen engine's, C the plant's */
		used += (size_t)snprintf(buf + (used < len ? used : len),
		                         used < len ? len - used : 0, "%s",
		                         !dash_plant_on(d) ? (form == 0 ?
		                         "  c clear" : " c clear") : form == 0 ?
		                         "  c clear its  C the plant's" :
		                         " c its C all");
		if ((int)used <= width)
			break;
	}
	return 0;
}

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
	id = as_scenario_fault_add(d->ctx->ses.sc, f, err, errlen);
	if (id < 0)
		return -1;
	if (as_sim_fault_add_id(s, id, f, err, errlen) < 0) {
		as_scenario_fault_clear(d->ctx->ses.sc, id, NULL, 0);
		return -1;
	}
	return id;
}

/* Column c's engine's cylinders, which "all" stands for. */
static int
col_cylinders(const dash *d, int c)
{
	const as_scenario *sc = d->col[c].sc != NULL ? d->col[c].sc :
	                        d->ctx->ses.sc;
	char buf[32];

	if (as_scenario_format(sc, "engine.cylinders", buf, sizeof buf) != 0)
		return 0;
	return (int)strtol(buf, NULL, 10);
}

/* Menu entry i on the chosen cylinders with its typical values: the
 * single view's through the REPL's `inject' (journaled, and a replay
 * repeats it; its message is inject's own: the fault's number, what it
 * is and when it applies), the compare columns' through the engine's
 * fault table, from the same words. */
static void
dash_fault(dash *d, int i)
{
	const as_fault_word *fw = menu_word(i);
	char err[256], text[128], line[160];
	as_fault f;
	int c;

	if (fw == NULL || menu_fault_text(d, fw, text, sizeof text) != 0) {
		dash_message(d, 1, "choose cylinders with 1-9 first");
		return;
	}
	/* the single view's before any start too: inject prepares it for
	 * the next start, and the instructor's panel lists it armed */
	if (d->ncols == 1) {
		if ((c = tui_fault_given(d->ctx, text)) > 0) {
			dash_message(d, 1, "%s: given already (#%d); f c clears "
			             "the faults", text, c);
			return;
		}
		snprintf(line, sizeof line, "inject %s", text);
		(void)dash_command(d, line);
		return;
	}
	for (c = 0; c < d->ncols; c++) {
		as_sim *s = dash_sim(d, c);

		if (s == NULL) {
			dash_message(d, 1, "no start yet: press s first");
			return;
		}
		if (as_fault_parse(text, col_cylinders(d, c), 0, &f, err,
		                   sizeof err) != 0 ||
		    dash_fault_add(d, s, &f, err, sizeof err) < 0) {
			dash_message(d, 1, "%s", err);
			return;
		}
		as_fault_describe(&f, text, sizeof text);
		dash_message(d, 0, "fault injected: %s", text);
	}
}

static void
dash_clear_faults(dash *d)
{
	int c;

	if (dash_plant_on(d)) {      /* the chosen engine's (dash_plant.c) */
		plant_view_clear_faults(d, 0);
		return;
	}
	if (d->ncols == 1) {
		/* the REPL's own, journaled */
		if (dash_command(d, "clear all") == CMD_OK)
			dash_message(d, 0, "faults cleared");
		return;
	}
	for (c = 0; c < d->ncols; c++) {
		as_sim *s = dash_sim(d, c);
		char err[256];

		if (s != NULL && as_sim_fault_count(s) > 0)
			as_sim_fault_clear(s, -1, err, sizeof err);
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
	if (ch >= '1' && ch <= '9') {
		d->menu_cyl ^= 1u << (ch - '1');
		return;
	}
	d->menu = 0;
	for (int i = 0; i < N_MENU_FAULTS; i++) {
		const as_fault_word *fw;

		if (ch != menu_faults[i].key)
			continue;
		fw = menu_word(i);
		dash_fault(d, i);
		/* a fault on cylinders with none chosen keeps the menu open */
		d->menu = d->menu_cyl == 0 && fw != NULL &&
		          fw->example != NULL && strstr(fw->example, "CYL");
		return;
	}
	switch (ch) {
	case 'c': dash_clear_faults(d); break;
	case 'C':
		if (dash_plant_on(d)) {  /* the whole plant's */
			plant_view_clear_faults(d, 1);
			break;
		}
		dash_message(d, 0, "fault menu closed");
		break;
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
	else if (!tui_instructor_shown(d->ctx))
		dash_message(d, 0, "nothing to show: the instructor panel shows "
		             "an exercise's faults and score, and the faults "
		             "given");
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
	"axis: " VIEW_TREND_LEGEND,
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
	/* the plant's key page: any key closes it, ? again does only that */
	if (d->pl_help) {
		d->pl_help = 0;
		if (ch == '?' || ch == 'h')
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
	if (dash_plant_on(d) && plant_view_key(d, ch))
		return 1;          /* the plant's keys (dash_plant.c) */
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
		if (dash_plant_on(d)) {  /* a page of every key, its table's */
			d->pl_help = 1;
			dash_message(d, 0, "the plant view's keys: ? or any key "
			             "closes the page");
			break;
		}
		/* 80 columns at most: the width of the smallest screen */
		dash_message(d, 0, "%s", help_pages[help]);
		d->help_page = help + 1;
		break;
	default:
		return 0;
	}
	return 1;
}
