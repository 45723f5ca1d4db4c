/*
 * draw.h - the drawing half of the widgets: each function only paints
 * what a layout computed, into stdscr, and never touches the engine.
 */
#ifndef AS_TUI_DRAW_H
#define AS_TUI_DRAW_H

#include "tui/term.h"
#include "view/trend.h"
#include "tui/tui.h"

/* A gauge laid out for r.w cells, in r.h rows (2: name/value and bar;
 * 3 or more: the mark letters under the bar as well). */
void gauge_draw(const gauge_layout *g, const term_caps *caps, tui_rect r);

/* A chart of one variable of nbuf series in r (the first row is the
 * title, the last the time axis, with the events of marks on it: NULL,
 * none). */
void trend_draw(const view_trend *const *bufs, int nbuf, int var,
                const char *title, double lo, double hi,
                const term_caps *caps, tui_rect r, const view_snap *marks);

/* Spaces over r. */
void draw_blank(tui_rect r);
/* Text at (y, x) cut to w columns (ASCII only), in attribute a. */
void draw_text(int y, int x, int w, int a, const char *s);

#endif
