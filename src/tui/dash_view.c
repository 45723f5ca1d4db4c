/*
 * dash_view.c - one frame of the dashboard from the snapshots: title with
 * the control-room state, the gauges, the trends, the event and alarm
 * list, the message line and the footer.  Every part paints its whole
 * rectangle, so a frame never needs clear(): curses sends only the cells
 * that changed.
 */
#include "tui/dash_impl.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui/draw.h"
#include "tui/instructor.h"
#include "cli/journal.h"

#define NGAUGES tui_ngauges     /* the list is gauge.c's */

typedef struct view_line {
	double t;
	int alarm;
	char text[160];
} view_line;

static int
view_cmp(const void *a, const void *b)
{
	const view_line *x = a, *y = b;

	return (x->t > y->t) - (x->t < y->t);
}

/* An alarm awaiting acknowledgement blinks: reverse video toggled each
 * half second (drawn by the program, so it blinks on terminals without
 * A_BLINK, and needs no colour: NO_COLOR keeps it). */
static int
view_blink(const dash *d, const tui_state *st, int attr)
{
	return st->blink && d->blink_on ? attr ^ (int)A_REVERSE : attr;
}

static void
view_gauges(dash *d, int c, tui_rect r, int header, int gh)
{
	dash_col *col = &d->col[c];
	int i, y = r.y;

	draw_blank(r);
	if (header) {
		char buf[96];

		snprintf(buf, sizeof buf, "%s  %s%s%s%s", col->mk.mode,
		         col->state.label, col->state.alarms[0] ? "  [" : "",
		         col->state.alarms, col->state.alarms[0] ? "]" : "");
		draw_text(y++, r.x, r.w, view_blink(d, &col->state,
		          term_attr(&d->caps, col->state.alarm ? TR_ALARM :
		          TR_TITLE)), buf);
	}
	for (i = 0; i < NGAUGES && y + gh <= r.y + r.h; i++, y += gh) {
		gauge_layout g;
		tui_rect gr = { y, r.x, gh > 3 ? 3 : gh, r.w };

		tui_gauges[i]->layout(&col->snap, &col->mk, r.w, &g);
		gauge_draw(&g, &d->caps, gr);
	}
}

static void
view_trends(dash *d, tui_rect r)
{
	const view_trend *bufs[TUI_MAX_COLS];
	double spd = view_nice(d->col[0].mk.gov_rpm * 1.2);
	double bot = view_nice(d->col[0].mk.bottle_bar);
	int c, n = d->ncols == 1 ? 3 : 2, h = r.h / n;
	tui_rect a = { r.y, r.x, h, r.w };

	int nb = d->ncols;
	char ts[3][48];
	const view_snap *mk;

	for (c = 0; c < d->ncols; c++)
		bufs[c] = &d->col[c].trend;
	snprintf(ts[0], sizeof ts[0], "SPEED rpm");
	snprintf(ts[1], sizeof ts[1], "BOTTLE bar");
	snprintf(ts[2], sizeof ts[2], "VALVE %%");
	if (d->ncols == 1 && d->overlay > 0) {
		/* a finished start laid under the running one, its own series */
		bufs[nb++] = d->past[d->overlay - 1];
		for (c = 0; c < 3; c++)
			snprintf(ts[c] + strlen(ts[c]), sizeof ts[c] - strlen(ts[c]),
			         " +start %d", d->past_no[d->overlay - 1]);
	}
	/* the running start's events on the time axis: the single view's
	 * (compare columns each have their own times) */
	mk = d->ncols == 1 && d->col[0].snap.started ? &d->col[0].snap : NULL;
	draw_blank(r);
	trend_draw(bufs, nb, VIEW_TREND_SPEED, ts[0], 0, spd, &d->caps, a, mk);
	a.y += h;
	if (n == 2)
		a.h = r.h - h;
	trend_draw(bufs, nb, VIEW_TREND_BOTTLE, ts[1], 0, bot, &d->caps, a, mk);
	if (n == 3) {
		a.y += h;
		a.h = r.h - 2 * h;
		trend_draw(bufs, nb, VIEW_TREND_VALVE, ts[2], 0, 100, &d->caps, a, mk);
	}
}

/* Lines that text takes in w columns, continuations indented under the
 * event's text (after its time and name, or less on a narrow pane); and
 * when caps is not NULL drawn from row y.  Breaks at spaces. */
static int
view_wrap(const char *text, int w, const term_caps *caps, int y, int x,
          int alarm)
{
	int len = (int)strlen(text), at = 0, lines = 0;
	int indent = w >= 60 ? 26 : 4;

	if (w < 1)
		return 1;
	while (at < len || lines == 0) {
		int lead = lines == 0 ? 0 : indent, room = w - lead, n;
		char buf[200];

		if (room < 8)
			room = w, lead = 0;
		n = len - at;
		if (n > room) {
			n = room;
			while (n > room / 2 && text[at + n] != ' ')
				n--;
			if (text[at + n] != ' ')
				n = room;
		}
		if (caps != NULL) {
			snprintf(buf, sizeof buf, "%*s%.*s", lead, "", n, text + at);
			draw_text(y + lines, x, w, alarm ? term_attr(caps, TR_WARN) :
			          (int)A_NORMAL, buf);
		}
		lines++;
		at += n;
		while (at < len && text[at] == ' ')
			at++;
	}
	return lines;
}

/* The pane's title, with the letters of the trends' time axis explained
 * as far as the width lets (the single view's: compare marks none). */
static void
view_events_header(dash *d, tui_rect r)
{
	const char *const head[] = {
		"EVENTS AND ALARMS   time axis: " VIEW_TREND_LEGEND,
		"EVENTS AND ALARMS  " VIEW_TREND_LEGEND,
		("EVENTS AND ALARMS  F fuel-on G gas I ignition D diseng. "
		 "S success A alarm X fail"),   /* one entry: clang asks */
		"EVENTS AND ALARMS  axis letters F G I D S A X: ? ? ?",
		"EVENTS AND ALARMS",
	};
	int i = d->ncols == 1 ? 0 : 4;

	while (i < 4 && (int)strlen(head[i]) > r.w)
		i++;
	draw_text(r.y, r.x, r.w, A_BOLD, head[i]);
}

/* The instructor's panel at the top of the event pane (an exercise in
 * the instructor's view, single view, not turned off with i): at most all
 * but three rows, so the newest events stay in sight.  Rows it took. */
static int
view_instructor(dash *d, tui_rect r)
{
	char lines[8][TUI_INSTR_LINE];
	int n, i, max = r.h - 3;

	if (d->ncols != 1 || d->instr_off || !tui_instructor_shown(d->ctx))
		return 0;
	if (max > 8)
		max = 8;
	n = tui_instructor_lines(d->ctx, lines, max);
	for (i = 0; i < n; i++)
		draw_text(r.y + i, r.x, r.w, i == 0 ?
		          term_attr(&d->caps, TR_TITLE) : (int)A_NORMAL, lines[i]);
	return n;
}

/* The last command's answer, its long lines wrapped, scrolled back
 * d->out_back rows from its end (dash_keys.c's scroll keys); the frame
 * keeps the rows it made for those keys. */
void
dash_view_output(dash *d, tui_rect r)
{
	int total = 0, page = r.h - 1, top, skip, y = r.y + 1, i, k, n;
	char head[200];

	for (i = 0; i < d->nout; i++)
		total += tui_wrap_rows(d->out[i], r.w);
	if (d->out_back > total - page)
		d->out_back = total > page ? total - page : 0;
	top = total > page ? total - page - d->out_back : 0;
	d->out_rows = total;
	d->out_page = page;
	if (total > page)
		snprintf(head, sizeof head, "OUTPUT (any key closes; Up Down PgUp "
		         "PgDn scroll) rows %d-%d of %d%s", top + 1, top + page,
		         total, d->out_dropped ? " (its first lines not kept)" :
		         "");
	else
		snprintf(head, sizeof head, "OUTPUT (any key closes)");
	draw_text(r.y, r.x, r.w, A_BOLD, head);
	skip = top;
	for (i = 0; i < d->nout && y < r.y + r.h; i++) {
		n = tui_wrap_rows(d->out[i], r.w);
		for (k = 0; k < n && y < r.y + r.h; k++) {
			char row[DASH_OUT_W];
			int nb;
			const char *p;

			if (skip > 0) {
				skip--;
				continue;
			}
			p = tui_wrap_at(d->out[i], r.w, k, &nb);
			snprintf(row, sizeof row, "%.*s", nb, p);
			draw_text(y++, r.x, r.w, A_NORMAL, row);
		}
	}
}

static void
view_events(dash *d, tui_rect r)
{
	view_line *v;
	int n = 0, c, i, first, rows, y;

	draw_blank(r);
	if (r.h < 2)
		return;
	if (d->nout == 0) {
		n = view_instructor(d, r);
		r.y += n;
		r.h -= n;
		n = 0;
	}
	if (d->nout > 0) {
		dash_view_output(d, r);
		return;
	}
	view_events_header(d, r);
	v = calloc(TUI_MAX_COLS * (VIEW_EVENTS + DASH_LOG), sizeof *v);
	if (v == NULL)
		return;
	for (c = 0; c < d->ncols; c++) {
		dash_col *col = &d->col[c];
		char who[40] = "";

		if (d->ncols > 1)
			snprintf(who, sizeof who, "%s: ", col->mk.mode);
		for (i = 0; col->snap.started && i < col->snap.nev &&
		     i < VIEW_EVENTS; i++, n++) {
			const as_event *ev = &col->snap.ev[i];

			v[n].t = ev->t;
			v[n].alarm = ev->kind == AS_EV_FAILURE ||
			             ev->kind == AS_EV_ALARM;
			snprintf(v[n].text, sizeof v[n].text, "%8.3f s  %s%-13s %s",
			         ev->t, who, as_event_name(ev->kind), ev->text);
		}
		for (i = 0; i < col->nnote; i++, n++) {
			v[n].t = col->note[i].t;
			v[n].alarm = 1;
			snprintf(v[n].text, sizeof v[n].text, "%8.3f s  %s%s",
			         col->note[i].t, who, col->note[i].text);
		}
	}
	qsort(v, (size_t)n, sizeof *v, view_cmp);
	/* the newest at the bottom, each wrapped to the pane: as many as fit */
	rows = r.h - 1;
	for (first = n; first > 0; first--) {
		int need = view_wrap(v[first - 1].text, r.w, NULL, 0, 0, 0);

		if (need > rows)
			break;
		rows -= need;
	}
	y = r.y + 1;
	for (i = first; i < n; i++)
		y += view_wrap(v[i].text, r.w, &d->caps, y, r.x, v[i].alarm);
	free(v);
}

static void
view_title(dash *d, tui_rect r)
{
	const tui_state *st = &d->col[0].state;
	char buf[480];
	int c, a = term_attr(&d->caps, TR_TITLE);

	if (d->ncols == 1) {
		unsigned lamps = d->col[0].snap.lamps;
		char lit[80];

		/* the lamps of the interlocks that block: the button would be
		 * refused, so the state does not read READY; after the reason,
		 * which the tests and the eye look for beside the state (the
		 * low-air alarm, when it stands, says low air already) */
		if (strstr(st->alarms, "LOW AIR") != NULL)
			lamps &= ~(1u << AS_IL_LOW_AIR);
		view_lamps_text(lamps, lit, sizeof lit);
		snprintf(buf, sizeof buf, " AIRSTART %s  %s   %s%s%s%s%s%s%s%s%s",
		         d->title != NULL ? d->title : as_scenario_name(d->ctx->ses.sc),
		         d->col[0].mk.mode, lit[0] != '\0' &&
		         strcmp(st->label, "READY") == 0 ? "START BLOCKED" :
		         st->label, st->alarms[0] ? "  [" : "", st->alarms,
		         st->alarms[0] ? "]" : "", st->why[0] ? ": " : "",
		         st->why, lit[0] ? "  {" : "", lit, lit[0] ? "}" : "");
		if (st->alarm || view_lamps_alarm(lamps))
			a = term_attr(&d->caps, TR_ALARM);
		a = view_blink(d, st, a);
	} else {
		int n = snprintf(buf, sizeof buf, " AIRSTART %s  COMPARE",
		                 as_scenario_name(d->ctx->ses.sc));

		for (c = 0; c < d->ncols && n < (int)sizeof buf; c++)
			n += snprintf(buf + n, sizeof buf - (size_t)n, " %s",
			              d->col[c].mk.mode);
	}
	mvhline(r.y, r.x, ' ', r.w);
	attrset(a);
	mvhline(r.y, r.x, ' ', r.w);
	mvaddnstr(r.y, r.x, buf, r.w);
	attrset(A_NORMAL);
}

void
dash_view_bottom(dash *d, tui_rect m, tui_rect f)
{
	char buf[320], spd[16];
	double t = 0;
	int c, n;

	mvhline(m.y, m.x, ' ', m.w);
	if (d->in_cmd) {
		snprintf(buf, sizeof buf, ":%.*s_", d->cmdlen, d->cmd);
		draw_text(m.y, m.x, m.w, A_BOLD, buf);
	} else if (d->menu) {
		dash_menu_line(d, buf, sizeof buf, m.w);
		draw_text(m.y, m.x, m.w, term_attr(&d->caps, TR_WARN), buf);
	} else {
		draw_text(m.y, m.x, m.w, d->msg_alarm ?
		          term_attr(&d->caps, TR_ALARM) : (int)A_NORMAL, d->msg);
	}
	for (c = 0; c < d->ncols; c++)
		if (d->col[c].snap.s.t > t)
			t = d->col[c].snap.s.t;
	if (dash_speeds[d->speed] > 0)
		snprintf(spd, sizeof spd, "%gx", dash_speeds[d->speed]);
	else
		snprintf(spd, sizeof spd, "max");
	if (d->rp != NULL) {
		long line, nlines, events;

		journal_replay_where(d->rp, &line, &nlines, &events);
		snprintf(buf, sizeof buf, " t %.2f s | %s%s | REPLAY line %ld/%ld "
		         "| space pause j next event +- speed q", t, spd,
		         journal_replay_done(d->rp) ? " ENDED" :
		         d->rp_paused ? " PAUSED" : "", line, nlines);
		attrset(term_attr(&d->caps, TR_TITLE));
		mvhline(f.y, f.x, ' ', f.w);
		mvaddnstr(f.y, f.x, buf, f.w);
		attrset(A_NORMAL);
		return;
	}
	n = snprintf(buf, sizeof buf, " t %.2f s | %s%s | %s | q REPL  s start "
	             "a abort p pause n 1 rev +- speed f faults k ack r reset "
	             ": command",
	             t, spd, d->ctx->frozen ? " PAUSED" : "", d->ncols == 1 ?
	             d->col[0].mk.mode : "compare");
	if (d->trainee)          /* no pause, speed, faults, reset */
		dash_trainee_footer(d, t, buf, sizeof buf);
	else if (dash_plant_on(d))  /* the plant's keys */
		plant_view_footer(d, t, buf, sizeof buf);
	else if (n > f.w)        /* 80 columns: the keys that matter, ? the rest */
		snprintf(buf, sizeof buf, " t %.2f s | %s%s | s start a abort "
		         "p pause f faults ? keys q REPL", t, spd,
		         d->ctx->frozen ? " PAUSED" : "");
	attrset(term_attr(&d->caps, TR_TITLE));
	mvhline(f.y, f.x, ' ', f.w);
	mvaddnstr(f.y, f.x, buf, f.w);
	attrset(A_NORMAL);
}

void
dash_draw(dash *d)
{
	tui_panels p;
	int c, w = COLS, h = LINES;

	if (w != d->last_w || h != d->last_h ||
	    d->pl_drawn != plant_view_drawn(d)) {
		/* once per resize, or from the plant view to a panel: the
		 * gaps between panels */
		d->pl_drawn = plant_view_drawn(d);
		erase();
		d->last_w = w;
		d->last_h = h;
	}
	tui_panels_layout(w, h, d->ncols, NGAUGES, &p);
	if (p.ok && plant_view_drawn(d)) {
		plant_view_draw(d);
		return;
	}
	if (!p.ok) {
		char buf[160];

		erase();
		snprintf(buf, sizeof buf, "The dashboard needs at least %dx%d; "
		         "this terminal is %dx%d.", TUI_MIN_W, TUI_MIN_H, w, h);
		mvaddnstr(h / 2, 0, buf, w);
		mvaddnstr(h / 2 + 1, 0, "Enlarge it, or press q.", w);
		d->last_w = -1;
		refresh();
		return;
	}
	view_title(d, p.title);
	for (c = 0; c < d->ncols; c++)
		view_gauges(d, c, p.gauges[c], d->ncols > 1, p.gauge_h);
	view_trends(d, p.trend);
	view_events(d, p.events);
	dash_view_bottom(d, p.msg, p.footer);
	refresh();
}
