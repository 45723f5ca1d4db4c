/*
 * dash_plant.c - the dashboard with a plant loaded (`plant FILE', then
 * `watch'): the plant view, a row per engine (name, role, state, speed,
 * starter pressure, purge or fuel, gas), the receivers' gauges, the
 * compressors and the plant's alarms; a key chooses an engine (the
 * session's `engine NAME', so the REPL and the panel name the same one)
 * and opens today's full panel on it, fed from the plant's engine.  The
 * clock is the REPL's `run TIME' on the plant, a command a frame, as the
 * single view's is `run until T'; s and b are the REPL's `start' and
 * `blackout --live', so the clock brings a start or a blackout on as it
 * goes, and the journal records every key.  While a blackout (or the
 * operator's presses) is under way, its events are listed under the
 * alarms as `blackout' prints them, read from the plant's sequence each
 * frame.  Its keys, and the `?' page of them, are dash_plant_keys.c's.
 * Every figure is read from the engine library each frame through the
 * view layer (view/plant_snap.h); the view keeps no copy of a fact.
 */
#include "tui/dash_impl.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/plant.h"
#include "airstart/plant_engine.h"
#include "airstart/pms.h"
#include "cli/cmd-blackout.h"
#include "cli/cmd.h"
#include "cli/script.h"
#include "cli/share.h"
#include "tui/draw.h"
#include "view/estimate.h"

#define PV_GAUGE_W 40            /* cells of a receiver's gauge at least */
#define PV_ALARM_ROWS 2          /* alarm rows kept at least */

/* A joined terminal has no plant of its own: its frames carry the
 * instructor's (dash_remote.c). */
int
dash_plant_on(const dash *d)
{
	return d->ncols == 1 && d->rp == NULL &&
	       (d->remote != NULL ? d->pl_remote : d->ctx->ses.plant != NULL);
}

int
plant_view_sel(const dash *d)
{
	return d->remote != NULL ? d->pl.sel : (int)d->ctx->ses.plant_sel;
}

static const as_plant_desc *
pv_desc(const dash *d)
{
	return as_plant_desc_of(d->ctx->ses.plant);
}

/* The chosen engine's marks from its own scenario (its overrides set);
 * the starts left are the plant's count (pv_estimate). */
void
plant_view_marks(dash *d)
{
	dash_col *col = &d->col[0];

	const as_sim *s = as_plant_sim(d->ctx->ses.plant, plant_view_sel(d));

	view_marks_from(as_plant_desc_scenario(pv_desc(d), plant_view_sel(d)), &col->mk);
	d->pl_est_sel = -1;          /* counted again for this engine */
	/* the engine's low-air level, when it is its least starting
	 * pressure: the bottle gauge's mark */
	if (as_sim_low_air_is_least_start(s))
		col->mk.min_start_bar = as_sim_low_air_pressure(s) * VIEW_BAR;
	as_sim_free(col->preview);
	col->preview = NULL;
}

/* The trend of the engine on the panel: its samples as the frames see
 * them (the plant's engines are the plant's, not the panel's to hook); a
 * new engine, or a new start (its clock begins at its button), clears
 * it. */
void
plant_view_trend(dash *d, int i, int started)
{
	dash_col *col = &d->col[0];

	if (i != d->pl_shown || col->snap.s.t < col->hooked_t ||
	    started != d->pl_started) {
		/* the same engine's start before this one: for the overlay
		 * (o); another engine's starts are not this one's */
		if (i == d->pl_shown)
			dash_keep_past(d, col);
		else
			d->overlay = 0;
		view_trend_clear(&col->trend);
		d->pl_shown = i;
		col->hooked_t = -INFINITY;
		d->pl_started = started;
		col->nnote = 0;
	}
	if (col->snap.s.t > col->hooked_t) {
		view_trend_push(&col->trend, &col->snap.s);
		col->hooked_t = col->snap.s.t;
	}
}

/* The chosen engine's starts left from the receivers as they stand
 * (as_plant_starts_remaining: whole starts on a copy, some tenths of a
 * second, seconds with other engines running), counted again when
 * another engine is chosen or, with no start under way, the receivers
 * have changed; kept while a start runs (the count asks for the engine
 * at rest) and while a sequence is under way, its engines resting
 * between attempts included (counted each frame there, it stood the
 * clock still for seconds at 10x). */
static void
pv_estimate(dash *d, const as_plant *p, int i)
{
	char err[300];
	double key = 0.0, pg;
	int busy = 0;

	/* a joined terminal has no plant; the first frame is drawn before
	 * the count's tenths of a second */
	if (d->remote != NULL || d->frames == 0)
		return;
	for (int r = 0; r < as_plant_desc_receivers(pv_desc(d)); r++) {
		as_plant_receiver_state(p, r, &pg, NULL, NULL);
		key += pg * VIEW_BAR;
	}
	for (int k = 0; k < as_plant_desc_engines(pv_desc(d)); k++) {
		const as_metrics *m = as_sim_metrics(as_plant_sim(p, k));
		busy |= m->started && !m->ended;
	}
	busy |= as_plant_seq_kind_of(p) != AS_PLANT_SEQ_NONE;
	if (i == d->pl_est_sel && (busy || fabs(key - d->pl_est_key) < 0.01))
		return;
	if (as_plant_starts_remaining(p, i, &d->pl_est, err, sizeof err) != 0)
		d->pl_est.starts = -1;
	d->pl_est_sel = i;
	d->pl_est_key = key;
}

void
plant_view_snapshot(dash *d)
{
	const as_plant *p = d->ctx->ses.plant;
	int i = plant_view_sel(d);
	const as_sim *s = as_plant_sim(p, i);
	const as_plant_engine *e = as_plant_desc_engine(pv_desc(d), i);
	dash_col *col = &d->col[0];
	int started = as_sim_metrics(s)->started;

	view_plant_snap_of(p, i, &d->pl);
	view_snap_of(s, started, &col->snap);
	if (d->trainee)       /* the trainee's view: no cause shown */
		share_filter_snap(d->ctx, s, &col->snap);
	col->snap.next_alarms = col->snap.alarms;
	col->snap.low_air_bar = as_sim_low_air_pressure(s) * VIEW_BAR;
	pv_estimate(d, p, i);
	if (d->remote == NULL && d->pl_est.starts >= 0) {
		col->mk.starts_left = d->pl_est.starts;
		col->mk.left_bar = d->pl_est.left_pa * VIEW_BAR;
	}
	tui_state_of(&col->snap, &col->state);
	plant_view_trend(d, i, started);
	snprintf(d->pl_title, sizeof d->pl_title, "%s %s (%s)", e->name,
	         as_plant_role_name(e->role),
	         as_scenario_name(as_plant_desc_scenario(pv_desc(d), i)));
	d->title = d->pl_title;
}

/* The plant's clock, a frame: the REPL's `run TIME' on the plant
 * (journaled, so a replay repeats it), which carries the starts and a
 * blackout under way (pms.h).  Their events are the rows' to show; what
 * else the run says (the outcome once every start has ended, a plant
 * fault taking effect) comes up in the pane, as a command's answer. */
int
plant_view_run(dash *d, double dt)
{
	cmd_ctx *ctx = d->ctx;
	char line[64], *buf = NULL;
	int st, pane = ctx->io.event_pane;

	snprintf(line, sizeof line, "run %.9g s", dt);
	ctx->io.event_pane = 1;
	st = script_run_captured(ctx, line, &buf);
	ctx->io.event_pane = pane;
	if (buf != NULL && buf[0] != '\0') {
		dash_capture(d, buf);
		if (st != CMD_OK || d->nout == 1) {
			dash_message(d, st != CMD_OK, "%s", d->out[d->nout - 1]);
			d->nout = 0;
		} else {
			dash_message(d, 0, "the plant's starts have ended: %d lines "
			             "above", d->nout);
		}
	} else if (st != CMD_OK) {
		dash_message(d, 1, "%s: failed", line);
	}
	free(buf);
	return st;
}

/* The chosen engine's start button: the REPL's `start' (journaled), which
 * presses it; the clock then carries the start, as the REPL's `run'. */
int
plant_view_start(dash *d)
{
	if (dash_command(d, "start") != CMD_OK)
		return -1;
	/* the REPL's line (said unless -q) names the engine: so does the
	 * message line, either way */
	if (d->remote == NULL && d->nout == 0)
		dash_message(d, 0, "%s: start button pressed",
		             as_plant_desc_engine(pv_desc(d), plant_view_sel(d))->name);
	return 0;
}

static void
pv_speed(const dash *d, char *buf, size_t len)
{
	if (dash_speeds[d->speed] > 0)
		snprintf(buf, len, "%gx", dash_speeds[d->speed]);
	else
		snprintf(buf, len, "max");
}

void
plant_view_footer(const dash *d, double t, char *buf, size_t len)
{
	char spd[16];

	(void)t;                     /* the plant's clock, not one engine's */
	pv_speed(d, spd, sizeof spd);
	if (d->pl_panel)
		snprintf(buf, len, " t %.2f s | %s%s | %s | v plant  s start  b "
		         "blackout  ? keys  q REPL", d->pl.t, spd,
		         d->ctx->frozen ? " PAUSED" : "", d->pl.eng[d->pl.sel].name);
	else
		snprintf(buf, len, " t %.2f s | %s%s | 1-9 panel  s start  b "
		         "blackout  p pause  ? keys  q REPL", d->pl.t, spd,
		         d->ctx->frozen ? " PAUSED" : "");
}

static void
pv_title(dash *d, int y, int w)
{
	char buf[200];
	int hot = 0, a;

	for (int k = 0; k < d->pl.nalarm; k++)
		hot += d->pl.alarm_hot[k];
	snprintf(buf, sizeof buf, " AIRSTART PLANT %s  %d engines  %d "
	         "receivers  %d compressors%s", d->pl.name, d->pl.ne, d->pl.nr,
	         d->pl.nc, hot ? "  [ALARM]" : "");
	a = term_attr(&d->caps, hot ? TR_ALARM : TR_TITLE);
	attrset(a);
	mvhline(y, 0, ' ', w);
	mvaddnstr(y, 0, buf, w);
	attrset(A_NORMAL);
}

/* The engine rows from y, room of them; the rows used. */
static int
pv_engines(dash *d, int y, int w, int room)
{
	const view_plant_snap *ps = &d->pl;
	int wide = w >= 90, shown, k;
	char buf[VIEW_PLANT_ROW_W + 16], row[VIEW_PLANT_ROW_W];

	view_plant_head(wide, row, sizeof row);
	snprintf(buf, sizeof buf, "    %s", row);
	draw_text(y, 0, w, A_BOLD, buf);
	d->pl_first = view_plant_first(ps->ne, room, ps->sel, d->pl_first);
	shown = ps->ne - d->pl_first < room ? ps->ne - d->pl_first : room;
	for (k = 0; k < shown; k++) {
		const view_plant_engine *e = &ps->eng[d->pl_first + k];
		int a = A_NORMAL, me = d->pl_first + k == ps->sel;

		view_plant_row(e, wide, row, sizeof row);
		snprintf(buf, sizeof buf, "%s%2d %s", me ? ">" : " ",
		         d->pl_first + k + 1, row);
		if (e->state == AS_SEQ_FAILED || e->alarms != 0)
			a = term_attr(&d->caps, TR_ALARM);
		else if (e->state == AS_SEQ_RUNNING)
			a = term_attr(&d->caps, TR_FILL);
		if (e->unacked > 0 && d->blink_on)
			a ^= (int)A_REVERSE;
		draw_text(y + 1 + k, 0, w, me ? a | (int)A_BOLD : a, buf);
	}
	if (shown < ps->ne) {
		snprintf(buf, sizeof buf, "  engines %d-%d of %d shown, %d hidden: "
		         "Up Down scroll", d->pl_first + 1, d->pl_first + shown,
		         ps->ne, ps->ne - shown);
		draw_text(y + 1 + shown, 0, w, term_attr(&d->caps, TR_WARN), buf);
		return shown + 2;
	}
	return shown + 1;
}

/* The receivers' gauges, per across, two rows each; the rows used. */
static int
pv_receivers(dash *d, int y, int w, int per)
{
	const view_plant_snap *ps = &d->pl;
	int gw = (w - (per - 1) * 2) / per, rows = 0;

	for (int r = 0; r < ps->nr; r++) {
		const view_plant_receiver *vr = &ps->rcv[r];
		tui_rect gr = { y + (r / per) * 2, (r % per) * (gw + 2), 2, gw };
		gauge_layout g;

		gauge_begin(&g, vr->name, 0, view_nice(vr->scale_bar), vr->bar, gw);
		snprintf(g.value, sizeof g.value, "%.2f bar", vr->bar);
		snprintf(g.note, sizeof g.note, "%.2f m3 %.1f K %.2f kg",
		         vr->volume_m3, vr->kelvin, vr->kg);
		gauge_draw(&g, &d->caps, gr);
		rows = (r / per + 1) * 2;
	}
	return rows;
}

/* The sequence under way's final events (a blackout's, the operator's
 * presses'), as the plant keeps them (pms.h): their count, *ev set.  A
 * joined terminal's frames carry none. */
static int
pv_seq_events(const dash *d, const as_pms_event **ev)
{
	*ev = NULL;
	if (d->remote != NULL)
		return 0;
	return as_plant_seq_events(d->ctx->ses.plant, ev);
}

/* Event k shown: the trainee's view shows no cause (share.h). */
static int
pv_event_shown(const dash *d, const as_pms_event *e)
{
	return !d->trainee || e->kind < 0 ||
	       !as_event_is_cause((as_event_kind)e->kind);
}

/* The sequence's events in r, the REPL's `blackout' lines with their
 * engines' names, read from the plant each frame: the newest at the
 * bottom, each wrapped to the pane, as many as fit under the head. */
static void
pv_events(dash *d, tui_rect r, const as_pms_event *ev, int n)
{
	char line[400], head[120];
	int first, rows = r.h - 1, y = r.y + 1, shown = 0;
	int blackout = as_plant_seq_kind_of(d->ctx->ses.plant) ==
	               AS_PLANT_SEQ_BLACKOUT;

	for (first = n; first > 0; first--) {
		if (!pv_event_shown(d, &ev[first - 1]))
			continue;
		bk_event_text(pv_desc(d), &ev[first - 1], line, sizeof line);
		if (tui_wrap_rows(line, r.w) > rows)
			break;
		rows -= tui_wrap_rows(line, r.w);
		shown++;
	}
	snprintf(head, sizeof head, "EVENTS of %s under way  (the newest "
	         "last; %d of %d)", blackout ? "the blackout" : "the starts",
	         shown, n);
	draw_text(r.y, r.x, r.w, A_BOLD, head);
	for (int k = first; k < n; k++) {
		int a = ev[k].kind == AS_EV_FAILURE || ev[k].kind == AS_EV_ALARM ?
		        term_attr(&d->caps, TR_ALARM) : (int)A_NORMAL;
		if (!pv_event_shown(d, &ev[k]))
			continue;
		bk_event_text(pv_desc(d), &ev[k], line, sizeof line);
		for (int j = 0; j < tui_wrap_rows(line, r.w); j++) {
			int nb;
			const char *at = tui_wrap_at(line, r.w, j, &nb);
			char row[400];
			snprintf(row, sizeof row, "%.*s", nb, at);
			draw_text(y++, r.x, r.w, a, row);
		}
	}
}

/* The alarms in r, then, with a sequence under way, its events below
 * them (the alarms keep their head and PV_ALARM_ROWS at most). */
static void
pv_alarms(dash *d, tui_rect r)
{
	const view_plant_snap *ps = &d->pl;
	const as_pms_event *ev;
	int k, first, nev = pv_seq_events(d, &ev), h = r.h;

	draw_blank(r);
	if (d->nout > 0) {           /* a command's answer (blackout's) */
		dash_view_output(d, r);
		return;
	}
	if (nev > 0) {
		h = 1 + (ps->nalarm < PV_ALARM_ROWS ? ps->nalarm : PV_ALARM_ROWS);
		if (h > r.h - 2)
			h = r.h > 2 ? r.h - 2 : 0;
	}
	if (h > 0)
		draw_text(r.y, r.x, r.w, A_BOLD, ps->nalarm == 0 ?
		          "ALARMS  none standing" : "ALARMS");
	/* the newest last, as many as fit */
	first = ps->nalarm > h - 1 ? ps->nalarm - (h - 1) : 0;
	for (k = first; k < ps->nalarm && h > 1; k++)
		draw_text(r.y + 1 + k - first, r.x, r.w, ps->alarm_hot[k] ?
		          term_attr(&d->caps, TR_ALARM) : (int)A_NORMAL,
		          ps->alarm[k]);
	if (nev > 0 && r.h - h >= 2) {
		tui_rect er = { r.y + h, r.x, r.h - h, r.w };
		pv_events(d, er, ev, nev);
	}
}

/* The air's head, with the chosen engine's starts left (the library's
 * count; a joined terminal's frames do not carry it). */
static void
pv_air_head(dash *d, int y, int w)
{
	char buf[160];
	int n = snprintf(buf, sizeof buf, "AIR  receivers (gauge pressure) and "
	                 "compressors");

	if (d->remote == NULL && d->pl_est_sel >= 0 && d->pl_est_sel < d->pl.ne)
		snprintf(buf + n, sizeof buf - (size_t)n, d->pl_est.starts < 0 ?
		         "  %s: starts left ?" : "  %s: %d starts left",
		         d->pl.eng[d->pl_est_sel].name, d->pl_est.starts);
	draw_text(y, 0, w, A_BOLD, buf);
}

void
plant_view_draw(dash *d)
{
	const view_plant_snap *ps = &d->pl;
	int w = COLS, h = LINES, y = 0, per, rrows, room, used;
	tui_rect all = { 0, 0, h - 2, w }, m = { h - 2, 0, 1, w },
	         f = { h - 1, 0, 1, w }, al;
	char buf[VIEW_PLANT_ROW_W];

	if (d->pl_help) {
		draw_blank(all);
		plant_view_help_draw(d, w, h);
		dash_view_bottom(d, m, f);
		refresh();
		return;
	}
	per = w / PV_GAUGE_W > 0 ? w / PV_GAUGE_W : 1;
	if (per > ps->nr && ps->nr > 0)
		per = ps->nr;
	rrows = ps->nr > 0 ? (ps->nr + per - 1) / per * 2 : 0;
	/* title, the engines' heads, the air's head, the receivers, the
	 * compressors, the alarms' head and rows, message, footer */
	room = h - (1 + 1 + 1 + rrows + ps->nc + 1 + PV_ALARM_ROWS + 2);
	if (room < ps->ne)
		room--;                  /* the line that says what is hidden */
	if (room < 1)
		room = 1;
	draw_blank(all);
	pv_title(d, y++, w);
	y += pv_engines(d, y, w, room);
	pv_air_head(d, y++, w);
	y += pv_receivers(d, y, w, per);
	for (int c = 0; c < ps->nc; c++) {
		view_plant_compressor_text(&ps->cmp[c], buf, sizeof buf);
		draw_text(y++, 0, w, ps->cmp[c].running ?
		          term_attr(&d->caps, TR_FILL) : (int)A_NORMAL, buf);
	}
	used = y;
	al.y = used;
	al.x = 0;
	al.w = w;
	al.h = h - 2 - used;
	if (al.h > 0)
		pv_alarms(d, al);
	dash_view_bottom(d, m, f);
	refresh();
}
