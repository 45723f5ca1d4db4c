/*
 * gauge_gas.c - unburned gas in the exhaust manifold in percent of the
 * lower explosive limit, with the warning and alarm levels of the
 * engine's gas detector (exhaust.gas_warning, exhaust.gas_alarm) as bands.
 */
#include "tui/tui.h"

#include <stdio.h>

static void
gas_layout(const view_snap *sn, const view_marks *mk, int width,
           gauge_layout *g)
{
	double lel = sn->s.gas_lel * 100.0;

	if (mk->no_gas) {     /* a diesel has no gas detector */
		gauge_begin(g, "GAS", 0, 100, 0.0, width);
		snprintf(g->value, sizeof g->value, "n/a");
		snprintf(g->note, sizeof g->note, "diesel: no gas");
		return;
	}
	gauge_begin(g, "GAS", 0, 100, lel, width);
	gauge_bands(g, mk->gas_warn_pct, mk->gas_alarm_pct, lel);
	gauge_mark(g, mk->gas_warn_pct, 'W');
	gauge_mark(g, mk->gas_alarm_pct, 'A');
	snprintf(g->value, sizeof g->value, "%.1f %%LEL", lel);
	snprintf(g->note, sizeof g->note, "warn %.0f alarm %.0f",
	         mk->gas_warn_pct, mk->gas_alarm_pct);
}

const gauge_class gauge_gas = { "gas", gas_layout };
