/*
 * bars.c - a horizontal bar chart as characters (a tornado): a row per
 * category with its name on the left, its bars from the centre line out
 * to each value, and under them the x axis with the centre line's foot.
 * Two bar series share a row, the first in the upper half of each cell,
 * the second in the lower (U+2580, U+2584; U+2588 where both), so that a
 * parameter's two runs read on one line even when both go the same way.
 * In ASCII a cell holds the series' character, '*' where both.
 */
#include "plot/plot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/style.h"
#include "plot/text_impl.h"

#define BARS_MIN_COLS 20     /* the least room the bars get */

static const char *const bar_block[4] = {
	" ", "\u2580", "\u2584", "\u2588"
};

/* The cells [*a, *b] a bar to v covers on its row (none: *a > *b): from
 * beside the centre line to v's cell, one cell at least for a value that
 * differs from the centre, so a small change still shows. */
static void
bars_span(double v, double centre, const plot_layout *L, int *a, int *b)
{
	int c = plot_to_dot(v, &L->xs, L->cols, 0), c0 = L->centre_col;

	*a = 1;
	*b = 0;
	if (v > centre) {
		*a = c0 + 1;
		*b = c > c0 + 1 ? c : c0 + 1;
	} else if (v < centre) {
		*a = c < c0 - 1 ? c : c0 - 1;
		*b = c0 - 1;
	}
	if (*a < 0)
		*a = 0;
	if (*b > L->cols - 1)
		*b = L->cols - 1;
}

/* The bar series in order (at most PLOT_MAX_BARS): their count, or -1
 * when the figure holds another kind or too many. */
static int
bars_series(const plot_fig *f, int idx[PLOT_MAX_BARS])
{
	int n = 0;

	for (int k = 0; k < f->nseries; k++) {
		if (f->s[k].style != PLOT_BARS || n == PLOT_MAX_BARS)
			return -1;
		idx[n++] = k;
	}
	return n;
}

/* The legend: a sample of each bar series and the centre line, entries
 * two spaces apart, wrapped at the width.  Its lines (b NULL: counted). */
static int
bars_legend(plot_sbuf *b, const plot_fig *f, const int *idx, int nb,
            const plot_layout *L)
{
	int lines = 1, col = 0;

	for (int e = 0; e <= nb; e++) {
		const char *name = e < nb ? f->s[idx[e]].name : f->centre_name;
		int w = (e < nb ? 5 : 2) + (int)strlen(name);

		if (e == nb && name[0] == '\0')
			break;
		if (col > 0 && col + 2 + w > L->width) {
			if (b != NULL)
				plot_sb_str(b, "\n");
			lines++;
			col = 0;
		} else if (col > 0) {
			if (b != NULL)
				plot_sb_str(b, "  ");
			col += 2;
		}
		col += w;
		if (b == NULL)
			continue;
		if (L->colour && e < nb) {
			char esc[16];

			snprintf(esc, sizeof esc, "\033[%dm",
			         plot_style_ansi(f->s[idx[e]].pal));
			plot_sb_str(b, esc);
		}
		for (int i = 0; i < (e < nb ? 4 : 1); i++) {
			if (e == nb) {
				plot_sb_str(b, L->utf8 ? "\u2502" : "|");
			} else if (L->utf8) {
				plot_sb_str(b, bar_block[1 << e]);
			} else {
				char ch = plot_style_char(&f->s[idx[e]], idx[e]);

				plot_sb_add(b, &ch, 1);
			}
		}
		if (L->colour && e < nb)
			plot_sb_str(b, "\033[0m");
		plot_sb_str(b, " ");
		plot_sb_str(b, name);
	}
	if (b != NULL)
		plot_sb_str(b, "\n");
	return lines;
}

/* One cell of a bar row: which bars cover it (bit k: the k-th). */
static void
bars_cell(plot_sbuf *b, unsigned bits, const plot_fig *f, const int *idx,
          const plot_layout *L)
{
	char esc[24];

	if (bits == 0) {
		plot_sb_str(b, " ");
		return;
	}
	if (L->colour) {
		/* both: the upper half in the first's colour over the second's
		 * as background (an ANSI background is the foreground + 10) */
		if (bits == 3)
			snprintf(esc, sizeof esc, "\033[%dm\033[%dm",
			         plot_style_ansi(f->s[idx[0]].pal),
			         plot_style_ansi(f->s[idx[1]].pal) + 10);
		else
			snprintf(esc, sizeof esc, "\033[%dm",
			         plot_style_ansi(f->s[idx[bits == 1 ? 0 : 1]].pal));
		plot_sb_str(b, esc);
	}
	if (L->utf8 && L->colour && bits == 3)
		plot_sb_str(b, bar_block[1]);
	else if (L->utf8)
		plot_sb_str(b, bar_block[bits]);
	else if (bits == 3)
		plot_sb_str(b, "*");
	else {
		char ch = plot_style_char(&f->s[idx[bits == 1 ? 0 : 1]],
		                          idx[bits == 1 ? 0 : 1]);

		plot_sb_add(b, &ch, 1);
	}
	if (L->colour)
		plot_sb_str(b, "\033[0m");
}

/* The rows: a category's name and tick, then its cells; between
 * categories, when spaced, a row with the axis and the centre line. */
static void
bars_rows(plot_sbuf *b, const plot_fig *f, const plot_canvas *c,
          const int *idx, int spaced, const plot_layout *L)
{
	const char *vert = L->utf8 ? "\u2502" : "|";

	for (int i = 0; i < f->ncat; i++) {
		if (spaced && i > 0) {
			plot_sb_spaces(b, L->lw);
			plot_sb_str(b, vert);
			plot_sb_spaces(b, L->centre_col);
			plot_sb_str(b, vert);
			plot_sb_str(b, "\n");
		}
		plot_sb_add(b, f->cat[i], strlen(f->cat[i]) < (size_t)L->lw ?
		            strlen(f->cat[i]) : (size_t)L->lw - 1);
		plot_sb_spaces(b, L->lw - (int)strlen(f->cat[i]));
		/* a tick in UTF-8; ASCII's '+' would read as a raised bar */
		plot_sb_str(b, L->utf8 ? "\u2524" : vert);
		for (int x = 0; x < L->cols; x++) {
			if (x == L->centre_col)
				plot_sb_str(b, vert);
			else
				bars_cell(b, c->bits[i * c->w + x], f, idx, L);
		}
		plot_sb_str(b, "\n");
	}
}

char *
plot_render_bars(const plot_fig *f, const plot_text_opts *o, char *err,
                 size_t errlen)
{
	plot_layout L;
	plot_canvas c;
	plot_sbuf b = { 0 };
	int idx[PLOT_MAX_BARS], nb, legend, need, spaced;
	double lo, hi;
	char name[80], *text;

	/* the size was checked by plot_render, the one caller */
	memset(&L, 0, sizeof L);
	L.utf8 = o->utf8;
	L.colour = o->colour;
	L.width = o->width;
	if ((nb = bars_series(f, idx)) < 0) {
		snprintf(err, errlen, "a bar chart holds at most %d bar series "
		         "and nothing else", PLOT_MAX_BARS);
		return NULL;
	}
	if (nb == 0 || plot_points(f) == 0) {
		snprintf(err, errlen, "nothing to plot: no point in any series");
		return NULL;
	}
	legend = bars_legend(NULL, f, idx, nb, &L);
	/* the title, the rows, the x axis, its labels, its name, the legend */
	need = f->ncat + 4 + legend;
	spaced = need + f->ncat - 1 <= o->height;
	if (need > o->height) {
		snprintf(err, errlen, "a bar chart of %d rows needs %d lines; "
		         "--height %d", f->ncat, need, need);
		return NULL;
	}
	/* the names, a blank after the longest */
	for (int i = 0; i < f->ncat; i++)
		if ((int)strlen(f->cat[i]) + 1 > L.lw)
			L.lw = (int)strlen(f->cat[i]) + 1;
	if (L.lw > o->width - 1 - BARS_MIN_COLS)
		L.lw = o->width - 1 - BARS_MIN_COLS;
	L.cols = o->width - L.lw - 1;
	plot_bar_range(f, &lo, &hi);
	plot_x_scale(lo, hi, L.cols, f->x.whole, &L.xs);
	L.centre = 1;
	L.centre_col = plot_to_dot(f->centre, &L.xs, L.cols, 0);
	/* one dot a cell: the x axis reads it as an ASCII canvas; bits hold
	 * which bars cover each cell */
	if (plot_canvas_init(&c, L.cols, f->ncat, 0) != 0) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	for (int k = 0; k < nb; k++) {
		const plot_series *s = &f->s[idx[k]];

		for (int i = 0; i < s->n; i++) {
			int row = (int)lround(s->y[i]), a, z;

			if (row < 0 || row >= f->ncat)
				continue;
			bars_span(s->x[i], f->centre, &L, &a, &z);
			for (int x = a; x <= z; x++)
				c.bits[row * c.w + x] |= (unsigned char)(1u << k);
		}
	}
	plot_centred(&b, f->title, o->width);
	bars_rows(&b, f, &c, idx, spaced, &L);
	plot_x_axis(&b, &c, &L);
	plot_axis_text(&f->x, name, sizeof name);
	plot_centred(&b, name, o->width);
	bars_legend(&b, f, idx, nb, &L);
	plot_canvas_free(&c);
	if ((text = plot_sb_finish(&b)) == NULL)
		snprintf(err, errlen, "out of memory");
	return text;
}
