/*
 * text_impl.h - what the character pictures share inside src/plot (the
 * line chart of text.c and the bar chart of bars.c): a growing string,
 * the layout, the x axis with its ticks and labels, centred lines.  Not
 * for front ends, which call plot_render_text.
 */
#ifndef AS_PLOT_TEXT_IMPL_H
#define AS_PLOT_TEXT_IMPL_H

#include "plot/plot.h"

/* A growing string; oom set once an append failed (then it stays). */
typedef struct plot_sbuf {
	char *p;
	size_t n, cap;
	int oom;
} plot_sbuf;

void plot_sb_add(plot_sbuf *b, const char *s, size_t len);
void plot_sb_str(plot_sbuf *b, const char *s);
void plot_sb_spaces(plot_sbuf *b, int n);
/* The text with no blank at the end of any line, the caller's to free;
 * NULL (and the buffer freed) when an append ran out of memory. */
char *plot_sb_finish(plot_sbuf *b);

/* The layout all the parts share. */
typedef struct plot_layout {
	int utf8, colour;
	int width, rows, cols;  /* the canvas: rows x cols cells */
	int lw, rw;             /* tick label widths left and right */
	int right;              /* a right axis */
	int centre, centre_col; /* 1: the x axis marks column centre_col
	                           (a bar chart's centre line) */
	plot_scale xs, ys[2];
	int ev_legend;          /* the events' letters named under the
	                           legend (left out where rows are short) */
	const char *evrow;      /* cols letters of events on the x axis
	                           ('\0': none), or NULL */
} plot_layout;

/* "speed (rpm)", or the label alone without a unit. */
void plot_axis_text(const plot_axis *a, char *buf, size_t len);
/* The widest tick label of s, in characters. */
int plot_label_width(const plot_scale *s);
/* The dot of v along s with `dots' dots (flip: 0 at the top). */
int plot_to_dot(double v, const plot_scale *s, int dots, int flip);
/* The x scale for cols columns: a tick about every ten, each label with
 * room; whole: an axis of counts (plot_scale_whole). */
void plot_x_scale(double lo, double hi, int cols, int whole, plot_scale *xs);
/* The x axis under canvas c, its ticks marked, and their labels. */
void plot_x_axis(plot_sbuf *b, const plot_canvas *c, const plot_layout *L);
void plot_centred(plot_sbuf *b, const char *text, int width);

/* The map's picture (map.c), for a figure with a map. */
char *plot_render_map(const plot_fig *f, const plot_text_opts *o,
                      char *err, size_t errlen);
/* The bar chart's picture (bars.c), for a figure with categories. */
char *plot_render_bars(const plot_fig *f, const plot_text_opts *o,
                       char *err, size_t errlen);

#endif
