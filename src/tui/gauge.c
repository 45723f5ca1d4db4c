/*
 * gauge.c - the arithmetic every bar gauge shares: where a value falls on
 * a scale of cells, how much of the bar it fills, marks and bands.  Pure:
 * no curses, so tests/unit/test_gauge.c checks it cell by cell.
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const gauge_class *const tui_gauges[] = {
	&gauge_speed, &gauge_bottle, &gauge_purge, &gauge_gas,
	&gauge_starter, &gauge_valve, &gauge_rack,
};
const int tui_ngauges = (int)(sizeof tui_gauges / sizeof tui_gauges[0]);

int
gauge_cell(double lo, double hi, double v, int width)
{
	double f;
	int c;

	if (width <= 0)
		return 0;
	if (!(hi > lo) || !isfinite(v))
		return 0;
	f = (v - lo) / (hi - lo);
	if (f <= 0)
		return 0;
	if (f >= 1)                  /* off the scale: not through an int */
		return width - 1;
	c = (int)floor(f * width);
	return c >= width ? width - 1 : c;
}

int
gauge_fill8(double lo, double hi, double v, int width)
{
	double f;

	if (width <= 0 || !(hi > lo) || !isfinite(v))
		return 0;
	f = (v - lo) / (hi - lo);
	if (f <= 0)
		return 0;
	if (f >= 1)
		return 8 * width;
	return (int)floor(f * 8 * width + 0.5);
}

void
gauge_begin(gauge_layout *g, const char *name, double lo, double hi,
            double v, int width)
{
	memset(g, 0, sizeof *g);
	g->width = width > 0 ? width : 0;
	g->lo = lo;
	g->hi = hi;
	g->fill8 = gauge_fill8(lo, hi, v, g->width);
	g->warn_cell = -1;
	g->alarm_cell = -1;
	snprintf(g->name, sizeof g->name, "%s", name);
}

void
gauge_mark(gauge_layout *g, double v, char tag)
{
	if (!isfinite(v) || g->nmarks >= GAUGE_MARKS || g->width <= 0)
		return;
	g->mark_cell[g->nmarks] = gauge_cell(g->lo, g->hi, v, g->width);
	g->mark_tag[g->nmarks] = tag;
	g->nmarks++;
}

void
gauge_bands(gauge_layout *g, double warn, double alarm, double v)
{
	if (isfinite(warn))
		g->warn_cell = gauge_cell(g->lo, g->hi, warn, g->width);
	if (isfinite(alarm))
		g->alarm_cell = gauge_cell(g->lo, g->hi, alarm, g->width);
	g->band = GAUGE_NORMAL;
	if (isfinite(alarm) && v >= alarm)
		g->band = GAUGE_ALARM;
	else if (isfinite(warn) && v >= warn)
		g->band = GAUGE_WARN;
}
