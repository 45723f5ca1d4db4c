/*
 * trend_axis.c - the trends' time axis with the start's events marked on
 * it: a letter per event in the cell of its time, so the chart says where
 * fuel-on, the gas, the first firing and the outcome fell on the curve.
 * Pure (no curses): the draw code paints the row as laid out here.
 */
#include "view/trend.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

char
view_trend_event_tag(int kind)
{
	switch (kind) {
	case AS_EV_FUEL_ON: return 'F';
	case AS_EV_GAS_ADMITTED: return 'G';
	case AS_EV_IGNITION: return 'I';
	case AS_EV_DISENGAGE: return 'D';
	case AS_EV_SUCCESS: return 'S';
	case AS_EV_ALARM: return 'A';
	case AS_EV_FAILURE:
	case AS_EV_STOP: return 'X';
	default: return 0;
	}
}

/* Higher is graver: what a shared cell shows. */
static int
tag_rank(char tag)
{
	static const char order[] = "FGIDSAX";
	const char *p = tag != 0 ? strchr(order, tag) : NULL;

	return p != NULL ? (int)(p - order) : -1;
}

/* The cell of time t: the same arithmetic as view_trend_rasterize's dot
 * column, divided into cells, so a letter stands under its instant. */
int
view_trend_mark_cell(double t, double t1, int cols, int dx)
{
	int w = cols * dx, x;

	if (cols <= 0 || dx <= 0 || !(t1 > 0) || !isfinite(t))
		return -1;
	if (t < 0 || t > t1)
		return -1;           /* off the chart: no letter at its edge */
	x = t >= t1 ? w - 1 : (int)floor(t / t1 * w);
	if (x > w - 1)
		x = w - 1;
	return x / dx;
}

static void
put_label(char *row, int cols, int at, const char *s)
{
	int n = (int)strlen(s), i;

	if (at + n > cols)
		at = cols - n;
	if (at < 0)
		return;
	for (i = 0; i < n; i++)
		row[at + i] = s[i];
}

void
view_trend_axis_layout(char *row, unsigned char *is_mark, int cols, int dx,
                  double t1, const double *mark_t, const char *mark_tag,
                  int nmark)
{
	char buf[32];
	int i;

	if (cols <= 0)
		return;
	/* the marks are a snapshot's: never more than it holds */
	nmark = nmark < 0 ? 0 : nmark > VIEW_MARKS ? VIEW_MARKS : nmark;
	memset(row, '-', (size_t)cols);
	row[cols] = '\0';
	memset(is_mark, 0, (size_t)cols);
	put_label(row, cols, 0, "0");
	snprintf(buf, sizeof buf, "%g s", t1 / 2);
	put_label(row, cols, cols / 2 - (int)strlen(buf) / 2, buf);
	snprintf(buf, sizeof buf, "%g s", t1);
	put_label(row, cols, cols - (int)strlen(buf), buf);
	for (i = 0; i < nmark; i++) {
		int c = view_trend_mark_cell(mark_t[i], t1, cols, dx);

		if (c < 0 || tag_rank(mark_tag[i]) < 0)
			continue;
		if (is_mark[c] && tag_rank(row[c]) >= tag_rank(mark_tag[i]))
			continue;
		row[c] = mark_tag[i];
		is_mark[c] = 1;
	}
}
