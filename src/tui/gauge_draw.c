/*
 * gauge_draw.c - paints a bar gauge: name and value over the bar, the bar
 * filled to the value in eighths of a cell (Unicode) or whole cells
 * (ASCII), the warning and alarm bands on the empty track, and the marks
 * on the bar with their letters under it.
 */
#include "tui/draw.h"

#include <curses.h>
#include <string.h>

static const char *const eighths[8] = {
	" ", "\xe2\x96\x8f", "\xe2\x96\x8e", "\xe2\x96\x8d", "\xe2\x96\x8c",
	"\xe2\x96\x8b", "\xe2\x96\x8a", "\xe2\x96\x89"
};
#define FULL "\xe2\x96\x88"
#define TRACK "\xe2\x94\x80"
#define MARK "\xe2\x94\x82"

void
draw_blank(tui_rect r)
{
	int y;

	for (y = r.y; y < r.y + r.h; y++)
		mvhline(y, r.x, ' ', r.w);
}

void
draw_text(int y, int x, int w, int a, const char *s)
{
	if (w <= 0)
		return;
	attrset(a);
	mvaddnstr(y, x, s, w);
	attrset(A_NORMAL);
}

static int
gauge_is_mark(const gauge_layout *g, int c)
{
	int i;

	for (i = 0; i < g->nmarks; i++)
		if (g->mark_cell[i] == c)
			return 1;
	return 0;
}

static int
gauge_track_attr(const gauge_layout *g, const term_caps *caps, int c)
{
	if (g->alarm_cell >= 0 && c >= g->alarm_cell)
		return term_attr(caps, TR_ALARM);
	if (g->warn_cell >= 0 && c >= g->warn_cell)
		return term_attr(caps, TR_WARN);
	return term_attr(caps, TR_DIM);
}

void
gauge_draw(const gauge_layout *g, const term_caps *caps, tui_rect r)
{
	static const int band_role[3] = { TR_FILL, TR_WARN, TR_ALARM };
	int c, full = g->fill8 / 8, part = g->fill8 % 8, vlen, i;
	int fill = term_attr(caps, band_role[g->band]);

	draw_blank(r);
	vlen = (int)strlen(g->value);
	draw_text(r.y, r.x, r.w, A_BOLD, g->name);
	if ((int)(strlen(g->name) + strlen(g->note)) + 3 + vlen <= r.w)
		draw_text(r.y, r.x + (int)strlen(g->name) + 2, r.w, A_DIM,
		          g->note);
	draw_text(r.y, r.x + r.w - vlen, vlen, fill | A_BOLD, g->value);
	if (r.h < 2)
		return;
	move(r.y + 1, r.x);
	for (c = 0; c < g->width && c < r.w; c++) {
		if (c < full || (c == full && part > 0 && !caps->utf8 &&
		                 part >= 4)) {
			attrset(fill);
			addstr(caps->utf8 ? FULL : "#");
		} else if (c == full && part > 0 && caps->utf8) {
			attrset(fill);
			addstr(eighths[part]);
		} else if (gauge_is_mark(g, c)) {
			attrset(term_attr(caps, TR_MARK));
			addstr(caps->utf8 ? MARK : "|");
		} else {
			attrset(gauge_track_attr(g, caps, c));
			addstr(caps->utf8 ? TRACK : "-");
		}
	}
	attrset(A_NORMAL);
	if (r.h < 3)
		return;
	for (i = 0; i < g->nmarks; i++) {
		char tag[2] = { g->mark_tag[i], '\0' };

		if (g->mark_cell[i] < r.w)
			draw_text(r.y + 2, r.x + g->mark_cell[i], 1,
			          term_attr(caps, TR_MARK), tag);
	}
}
