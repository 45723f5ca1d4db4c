/*
 * gauge_valve.c - opening of the starting-air release (or control) valve,
 * 0 .. 100 %.
 */
#include "tui/tui.h"

#include <stdio.h>

static void
valve_layout(const view_snap *sn, const view_marks *mk, int width,
             gauge_layout *g)
{
	double pct = sn->s.valve * 100.0;

	gauge_begin(g, "VALVE", 0, 100, pct, width);
	snprintf(g->value, sizeof g->value, "%.0f %%", pct);
	snprintf(g->note, sizeof g->note, "%s", mk->mode);
}

const gauge_class gauge_valve = { "valve", valve_layout };
