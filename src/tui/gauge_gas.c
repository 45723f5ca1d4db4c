/*
 * gauge_gas.c - unburned gas in the exhaust manifold in percent of the
 * lower explosive limit, with the warning and alarm levels of a fixed gas
 * detector (TUI_GAS_WARN, TUI_GAS_ALARM) as bands.
 */
#include "tui/tui.h"

#include <stdio.h>

static void
gas_layout(const tui_snap *sn, const tui_marks *mk, int width,
           gauge_layout *g)
{
	double lel = sn->s.gas_lel * 100.0;

	(void)mk;
	gauge_begin(g, "GAS", 0, 100, lel, width);
	gauge_bands(g, TUI_GAS_WARN, TUI_GAS_ALARM, lel);
	gauge_mark(g, TUI_GAS_WARN, 'W');
	gauge_mark(g, TUI_GAS_ALARM, 'A');
	snprintf(g->value, sizeof g->value, "%.1f %%LEL", lel);
	snprintf(g->note, sizeof g->note, "warn %.0f alarm %.0f",
	         TUI_GAS_WARN, TUI_GAS_ALARM);
}

const gauge_class gauge_gas = { "gas", gas_layout };
