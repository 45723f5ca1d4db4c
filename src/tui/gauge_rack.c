/*
 * gauge_rack.c - fuel rack position in rack units, 0 .. fuel.rack_max;
 * zero until fuel-on, then the governor's output.
 */
#include "tui/tui.h"

#include <stdio.h>

static void
rack_layout(const view_snap *sn, const view_marks *mk, int width,
            gauge_layout *g)
{
	double hi = mk->rack_max > 0 ? mk->rack_max : 1.0;

	gauge_begin(g, "RACK", 0, hi, sn->s.rack, width);
	snprintf(g->value, sizeof g->value, "%.2f", sn->s.rack);
	snprintf(g->note, sizeof g->note, "max %.2f", hi);
}

const gauge_class gauge_rack = { "rack", rack_layout };
