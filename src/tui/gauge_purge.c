/*
 * gauge_purge.c - purge of the exhaust manifold: percent of the required
 * purge volume (fuel.purge_factor manifold volumes, Eq. 6.2) with a mark
 * at 100 %, and revolutions done against the revolutions that volume
 * takes.  The scale runs to 150 % so that over-purging stays visible.
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>

static void
purge_layout(const view_snap *sn, const view_marks *mk, int width,
             gauge_layout *g)
{
	double pct = sn->s.purge * 100.0;

	if (mk->no_purge) {   /* a start on diesel: nothing to purge */
		gauge_begin(g, "PURGE", 0, 150, 0.0, width);
		snprintf(g->value, sizeof g->value, "n/a");
		snprintf(g->note, sizeof g->note, "diesel start: no purge");
		return;
	}
	gauge_begin(g, "PURGE", 0, 150, pct, width);
	gauge_mark(g, 100.0, '|');
	snprintf(g->value, sizeof g->value, "%.0f %%", pct);
	if (isfinite(mk->purge_revs))
		snprintf(g->note, sizeof g->note, "%.1f/%.1f rev",
		         sn->s.purge_revs, mk->purge_revs);
	else
		snprintf(g->note, sizeof g->note, "%.1f rev", sn->s.purge_revs);
}

const gauge_class gauge_purge = { "purge", purge_layout };
