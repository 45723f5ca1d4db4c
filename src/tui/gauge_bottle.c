/*
 * gauge_bottle.c - starting-air bottle pressure in bar (gauge), with a
 * mark (M) at the least bottle pressure that still starts the engine in
 * the current mode, how many starts the bottle holds from the pressure of
 * this start and what they leave in it (estimated in estimate.c; "?"
 * until then; a shorter note when the long one does not fit, down to
 * "M 14.9 2 st 8.2 left" on a 40-cell gauge, M for the mark; "2/6": held
 * of air.starts_required, where it fits).
 * Below the least pressure the gauge is in alarm: low air.
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void
bottle_layout(const view_snap *sn, const view_marks *mk, int width,
              gauge_layout *g)
{
	double bar = sn->s.p_tank * VIEW_BAR;
	double hi = view_nice(mk->bottle_bar > bar ? mk->bottle_bar : bar);

	gauge_begin(g, "BOTTLE", 0, hi, bar, width);
	gauge_mark(g, mk->min_start_bar, 'M');
	if (isfinite(mk->min_start_bar)) {
		g->alarm_cell = -1;
		if (bar < mk->min_start_bar)
			g->band = GAUGE_ALARM;
		else if (bar < mk->min_start_bar * 1.15)
			g->band = GAUGE_WARN;
	}
	snprintf(g->value, sizeof g->value, "%.2f bar", bar);
	if (!isfinite(mk->min_start_bar) && mk->starts_left >= 0)
		/* a plant's engine: its count from the receivers, its least
		 * pressure not searched */
		snprintf(g->note, sizeof g->note, "%d start%s left",
		         mk->starts_left, mk->starts_left == 1 ? "" : "s");
	else if (!isfinite(mk->min_start_bar))
		snprintf(g->note, sizeof g->note, "min ? bar");
	else if (mk->starts_left < 0)
		snprintf(g->note, sizeof g->note, "min %.1f bar",
		         mk->min_start_bar);
	else {
		/* the longest form that fits, as gauge_draw fits name, note and
		 * value on one line; the last one fits a 40-cell gauge.  With
		 * air.starts_required known, "3/6": held of required */
		int room = width - 3 - (int)strlen(g->name) -
		           (int)strlen(g->value);
		char n[24];

		if (mk->starts_required > 0)
			snprintf(n, sizeof n, "%d/%d", mk->starts_left,
			         mk->starts_required);
		else
			snprintf(n, sizeof n, "%d", mk->starts_left);
		if (snprintf(g->note, sizeof g->note, "min %.1f bar  %s start%s  "
		             "%.1f bar left", mk->min_start_bar, n,
		             mk->starts_left == 1 ? "" : "s", mk->left_bar) > room &&
		    snprintf(g->note, sizeof g->note, "min %.1f  %s st  %.1f left",
		             mk->min_start_bar, n, mk->left_bar) > room &&
		    snprintf(g->note, sizeof g->note, "M %.1f %s st %.1f left",
		             mk->min_start_bar, n, mk->left_bar) > room)
			/* the requirement gives way first */
			snprintf(g->note, sizeof g->note, "M %.1f %d st %.1f left",
			         mk->min_start_bar, mk->starts_left, mk->left_bar);
	}
}

const gauge_class gauge_bottle = { "bottle", bottle_layout };
