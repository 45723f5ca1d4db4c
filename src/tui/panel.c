/*
 * panel.c - where each part of the dashboard goes on a w x h screen.
 * Pure, so the unit tests can check that nothing overlaps at 80x24 and
 * 200x60.  Single view: gauges on the left, trend on the right, events
 * under the gauges, or under both on a small screen.  Compare: one column of gauges per mode across
 * the top, the shared trend and the events below.
 */
#include "tui/tui.h"

#include <string.h>

static tui_rect
rect(int y, int x, int h, int w)
{
	tui_rect r;

	r.y = y;
	r.x = x;
	r.h = h > 0 ? h : 0;
	r.w = w > 0 ? w : 0;
	return r;
}

int
tui_rect_overlap(const tui_rect *a, const tui_rect *b)
{
	if (a->h <= 0 || a->w <= 0 || b->h <= 0 || b->w <= 0)
		return 0;
	return a->y < b->y + b->h && b->y < a->y + a->h &&
	       a->x < b->x + b->w && b->x < a->x + a->w;
}

static void
layout_single(int w, int bh, int ngauges, tui_panels *p)
{
	int gw = w * 2 / 5, gh, rest;

	if (gw < 40)
		gw = 40;
	if (gw > 90)
		gw = 90;
	/* a third row per gauge (its mark letters) only when the events keep
	 * some rows besides: at 80x24 the events matter more */
	p->gauge_h = bh >= ngauges * 4 + 10 ? 4 : bh >= ngauges * 3 + 6 ? 3 : 2;
	gh = ngauges * p->gauge_h;
	p->gauges[0] = rect(1, 0, gh, gw);
	rest = bh - gh;
	if (rest >= 8) {
		/* room under the gauges: the trend takes the whole right side */
		p->trend = rect(1, gw + 1, bh, w - gw - 1);
		p->events = rect(1 + gh, 0, rest, gw);
	} else {
		/* a small screen: the trend beside the gauges, the events the
		 * whole width under both, so that their text fits */
		p->trend = rect(1, gw + 1, gh, w - gw - 1);
		p->events = rect(1 + gh, 0, rest, w);
	}
}

static void
layout_compare(int w, int bh, int ncols, int ngauges, tui_panels *p)
{
	int cw = w / ncols, gh, rest, i;

	p->gauge_h = bh >= ngauges * 3 + 1 + 16 ? 3 : 2;
	gh = ngauges * p->gauge_h + 1;
	for (i = 0; i < ncols; i++)
		p->gauges[i] = rect(1, i * cw, gh, i == ncols - 1 ? w - i * cw :
		                    cw - 1);
	rest = bh - gh;
	if (rest >= 16) {
		p->trend = rect(1 + gh, 0, rest * 2 / 3, w);
		p->events = rect(1 + gh + rest * 2 / 3, 0, rest - rest * 2 / 3, w);
	} else {
		p->trend = rect(1 + gh, 0, rest, w);
		p->events = rect(1 + bh, 0, 0, 0);
	}
}

void
tui_panels_layout(int w, int h, int ncols, int ngauges, tui_panels *p)
{
	memset(p, 0, sizeof *p);
	if (ncols < 1)
		ncols = 1;
	if (ncols > TUI_MAX_COLS)
		ncols = TUI_MAX_COLS;
	if (w < TUI_MIN_W || h < TUI_MIN_H)
		return;
	p->ok = 1;
	p->title = rect(0, 0, 1, w);
	p->msg = rect(h - 2, 0, 1, w);
	p->footer = rect(h - 1, 0, 1, w);
	if (ncols == 1)
		layout_single(w, h - 3, ngauges, p);
	else
		layout_compare(w, h - 3, ncols, ngauges, p);
}
