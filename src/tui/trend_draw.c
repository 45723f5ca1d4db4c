/*
 * trend_draw.c - paints a trend chart: its title with the scale, the
 * rasterized lines (braille in UTF-8, '*' per cell in ASCII; one colour
 * or letter per series) and the time axis.
 */
#include "tui/draw.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TREND_MAX_CELLS (400 * 120)

/* Bit col*4+row of the raster to the Unicode braille dot numbering. */
static void
braille(unsigned bits, char out[4])
{
	static const unsigned map[8] = { 0x01, 0x02, 0x04, 0x40,
	                                 0x08, 0x10, 0x20, 0x80 };
	unsigned u = 0, i;

	for (i = 0; i < 8; i++)
		if (bits & (1u << i))
			u |= map[i];
	out[0] = (char)0xe2;
	out[1] = (char)(0xa0 | (u >> 6));
	out[2] = (char)(0x80 | (u & 0x3f));
	out[3] = '\0';
}

/* The time axis as view_trend_axis_layout has it, the letters in the marks'
 * colour (bold without colour). */
static void
trend_axis_draw(tui_rect r, double t1, int dx, const term_caps *caps,
                const view_snap *marks)
{
	char *row = malloc((size_t)r.w + 1);
	unsigned char *is_mark = malloc((size_t)r.w);
	int x;

	if (row == NULL || is_mark == NULL) {
		free(row);
		free(is_mark);
		return;
	}
	view_trend_axis_layout(row, is_mark, r.w, dx, t1,
	                  marks != NULL ? marks->mark_t : NULL,
	                  marks != NULL ? marks->mark_tag : NULL,
	                  marks != NULL ? marks->nmark : 0);
	move(r.y + r.h - 1, r.x);
	for (x = 0; x < r.w; x++) {
		attrset(is_mark[x] ? term_attr(caps, TR_MARK) | (int)A_BOLD :
		        (int)A_NORMAL);
		addch((chtype)(unsigned char)row[x]);
	}
	attrset(A_NORMAL);
	free(row);
	free(is_mark);
}

void
trend_draw(const view_trend *const *bufs, int nbuf, int var,
           const char *title, double lo, double hi, const term_caps *caps,
           tui_rect r, const view_snap *marks)
{
	static const char letters[] = "*o+x";
	unsigned char *bits, *who;
	view_trend_raster ra;
	double t1 = view_trend_span(bufs, nbuf);
	char buf[96];
	int y, x;

	draw_blank(r);
	if (r.h < 3 || r.w < 10)
		return;
	snprintf(buf, sizeof buf, "%s  %g..%g", title, lo, hi);
	draw_text(r.y, r.x, r.w, A_BOLD, buf);
	ra.cols = r.w;
	ra.rows = r.h - 2;
	ra.dx = caps->utf8 ? 2 : 1;
	ra.dy = caps->utf8 ? 4 : 1;
	if (ra.cols * ra.rows > TREND_MAX_CELLS)
		return;
	bits = calloc((size_t)(ra.cols * ra.rows), 1);
	who = calloc((size_t)(ra.cols * ra.rows), 1);
	if (bits == NULL || who == NULL) {
		free(bits);
		free(who);
		return;
	}
	ra.bits = bits;
	ra.who = who;
	view_trend_rasterize(&ra, bufs, nbuf, var, t1, lo, hi);
	for (y = 0; y < ra.rows; y++) {
		move(r.y + 1 + y, r.x);
		for (x = 0; x < ra.cols; x++) {
			int i = y * ra.cols + x;
			char cell[4];

			if (bits[i] == 0) {
				attrset(A_NORMAL);
				addch(x == 0 ? '|' : ' ');
				continue;
			}
			attrset(term_attr(caps, TR_SERIES0 + who[i] % 4));
			if (caps->utf8) {
				braille(bits[i], cell);
				addstr(cell);
			} else {
				addch((chtype)(nbuf > 1 ? letters[who[i] % 4] : '*'));
			}
		}
	}
	attrset(A_NORMAL);
	free(bits);
	free(who);
	trend_axis_draw(r, t1, ra.dx, caps, marks);
}
