/*
 * gauge_starter.c - supply pressure at the air starter (P3, gauge bar),
 * on the bottle's scale so the two read against each other, with the
 * controller's pressure set point (S) in the modes that have one.
 */
#include "tui/tui.h"

#include <stdio.h>

static void
starter_layout(const view_snap *sn, const view_marks *mk, int width,
               gauge_layout *g)
{
	double bar = sn->s.p_starter * VIEW_BAR;
	double top = mk->bottle_bar > bar ? mk->bottle_bar : bar;

	gauge_begin(g, "STARTER", 0, view_nice(top), bar, width);
	gauge_mark(g, mk->setpoint_bar, 'S');
	snprintf(g->value, sizeof g->value, "%.2f bar", bar);
	snprintf(g->note, sizeof g->note, "%.0f Nm", sn->s.tq_starter);
}

const gauge_class gauge_starter = { "starter", starter_layout };
