/*
 * gauge_bottle.c - starting-air bottle pressure in bar (gauge), with a
 * mark (M) at the least bottle pressure that still starts the engine in
 * the current mode, and how many starts the bottle holds from the
 * pressure of this start (both estimated in estimate.c; "?" until then).
 * Below the least pressure the gauge is in alarm: low air.
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>

static void
bottle_layout(const tui_snap *sn, const tui_marks *mk, int width,
              gauge_layout *g)
{
	double bar = sn->s.p_tank * TUI_BAR;
	double hi = gauge_nice(mk->bottle_bar > bar ? mk->bottle_bar : bar);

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
	if (!isfinite(mk->min_start_bar))
		snprintf(g->note, sizeof g->note, "min ? bar");
	else if (mk->starts_left < 0)
		snprintf(g->note, sizeof g->note, "min %.1f bar",
		         mk->min_start_bar);
	else
		snprintf(g->note, sizeof g->note, "min %.1f bar  %d start%s",
		         mk->min_start_bar, mk->starts_left,
		         mk->starts_left == 1 ? "" : "s");
}

const gauge_class gauge_bottle = { "bottle", bottle_layout };
