/*
 * plot.h - a small plotting library: data series in, a character picture
 * (Unicode braille or ASCII) or an SVG document out.
 *
 * It knows nothing of the engine, of curses or of where its output goes:
 * a front end fills a plot_fig with series in the units it wants shown,
 * and writes the text or the SVG wherever it likes.  Nothing here prints,
 * exits or keeps state between calls.
 */
#ifndef AS_PLOT_PLOT_H
#define AS_PLOT_PLOT_H

#include <stddef.h>
#include <stdio.h>

/* Series a figure holds; PLOT_NCOLOURS of them are told apart by colour
 * and dash (a mark of the same colour may name no entry of its own). */
#define PLOT_MAX_SERIES 16
#define PLOT_NCOLOURS 8
#define PLOT_MAX_TICKS 16

#define PLOT_MAX_CATS 32
#define PLOT_MAX_BARS 2     /* bar series a category row holds */

/* Palette entries: 0 .. PLOT_NCOLOURS - 1 the ordinary series', then
 * the two of a start's outcome, the same in every plot (plot/style.c). */
#define PLOT_PAL_SUCCESS PLOT_NCOLOURS
#define PLOT_PAL_FAILURE (PLOT_NCOLOURS + 1)
#define PLOT_NPAL (PLOT_NCOLOURS + 2)

/* What a series' points are, when they are starts: successes, or
 * failures (never a value on a line: marks in the failure style). */
enum plot_outcome {
	PLOT_OUT_NONE = 0,
	PLOT_OUT_SUCCESS,
	PLOT_OUT_FAILURE
};

/* How a series is drawn: a line through its points, a mark at each, or
 * (in a bar chart) a bar from the centre to each point's x. */
enum plot_style {
	PLOT_LINE = 0,
	PLOT_MARKS,
	PLOT_BARS
};

typedef struct plot_series {
	char name[48];          /* legend text, its unit included; empty:
	                           no legend entry (a mark that another
	                           series' entry names) */
	int axis;               /* 0: the left y axis, 1: the right one */
	int style;              /* enum plot_style */
	char mark;              /* ASCII character for it (0: by index) */
	int pal;                /* palette entry: its index, or an outcome's */
	char colour[8];         /* "#rrggbb" in the SVG instead of pal's (a
	                           bin of a value's ramp); empty: pal's */
	int outcome;            /* enum plot_outcome */
	int fill;               /* SVG: the area under a line filled (a
	                           histogram's bars) */
	int n, cap;
	double *x, *y;          /* n points; owned */
} plot_series;

#define PLOT_MAX_EVENTS 16

/* An instant marked on the x axis: its letter and what it is. */
typedef struct plot_event {
	double x;
	char tag;               /* 'F' */
	char name[24];          /* "fuel-on" */
} plot_event;

/* One axis: what it shows and in which unit. */
typedef struct plot_axis {
	char label[48];         /* "speed" */
	char unit[16];          /* "rpm"; empty: a bare number */
	int whole;              /* counts (start 1, 2, ...; starts held): no
	                           tick between whole numbers */
} plot_axis;

/* A map (heat map) of a value over two axes of grid values: cell (i, j)
 * at x[i], y[j] holds v[j * nx + i] (NAN: no value); fail[] marks the
 * cells whose starts all failed, which are drawn as the failure's mark,
 * never as a colour of the value. */
typedef struct plot_map {
	int nx, ny;
	double *x, *y;          /* ascending; owned */
	double *v;              /* nx * ny; owned */
	unsigned char *fail;    /* nx * ny; owned */
	plot_axis value;        /* what the colour is */
} plot_map;

typedef struct plot_fig {
	char title[128];
	plot_axis x, y[2];      /* y[1] used when a series has axis 1 */
	int nseries;
	plot_series s[PLOT_MAX_SERIES];
	/* events of a start marked on the x axis (fuel-on, ...): a letter
	 * each, as the dashboard's trend axis marks them */
	int nevent;
	plot_event event[PLOT_MAX_EVENTS];
	/* a map instead of series when not NULL (plot_map_new; owned) */
	plot_map *map;
	/* A horizontal bar chart (a tornado) when ncat > 0: category i is
	 * the row i from the top, named cat[i]; point (x, i) of the k-th
	 * PLOT_BARS series is a bar on that row from x = centre to x, in the
	 * k-th of its PLOT_MAX_BARS slices (the upper half, the lower). */
	int ncat;
	char cat[PLOT_MAX_CATS][48];
	double centre;
	char centre_name[64];   /* the centre line's legend ("as set 4.1 kg") */
} plot_fig;

/* A nice axis: [lo, hi] covers the data and ends on ticks, n ticks from
 * lo to hi at step (1, 2 or 5 times a power of ten). */
typedef struct plot_scale {
	double lo, hi, step;
	int n;
	double tick[PLOT_MAX_TICKS];
} plot_scale;

void plot_init(plot_fig *f, const char *title);
void plot_set_axis(plot_axis *a, const char *label, const char *unit);
/* A new empty series; its index, or -1 when there are PLOT_MAX_SERIES. */
int plot_add_series(plot_fig *f, const char *name, int axis, int style);
/* A point of series k; NaN or infinite values are left out (0).  -1: out
 * of memory or no such series. */
int plot_add_point(plot_fig *f, int k, double x, double y);
void plot_free(plot_fig *f);

/* Series k shows starts of one outcome: the outcome's colour and mark
 * (a failure series is drawn as marks), its SVG group classed so. */
void plot_series_outcome(plot_fig *f, int k, int outcome);
/* An event at x (PLOT_MAX_EVENTS at most: later ones are left out). */
void plot_add_event(plot_fig *f, double x, char tag, const char *name);
/* The different letters among the events, in the order first met: how
 * many, and the index of the first event of each in first[]. */
int plot_event_kinds(const plot_fig *f, int first[PLOT_MAX_EVENTS]);
/* Leave out the series without a point (an on/off start's set point),
 * and with them an axis no series is left on (the right one moves to
 * the left when the left is empty).  Nothing when every series is empty:
 * the caller says there is nothing to plot. */
void plot_drop_empty(plot_fig *f);
/* The series with a legend entry (a name). */
int plot_legend_entries(const plot_fig *f);
/* f's map of nx x ny empty cells (every value NAN, none failed), the
 * axes' values left for the caller to fill; NULL when out of memory. */
plot_map *plot_map_new(plot_fig *f, int nx, int ny);
/* The colour of a value's place t in [0, 1] along the map's ramp (dark
 * blue to yellow), as "#rrggbb"; and the ramp's character of t in a
 * character picture (9 steps, '.' lightest to '@' darkest). */
void plot_map_colour(double t, char out[8]);
char plot_map_char(double t);
/* Points in all series; whether any series uses the right axis. */
int plot_points(const plot_fig *f);
int plot_uses_right(const plot_fig *f);

/* The data's range along x (axis -1) or y axis 0/1, over every series
 * on it: 0, or -1 when there is no point. */
int plot_range(const plot_fig *f, int axis, double *lo, double *hi);

/* A bar chart's category (its index, or -1 when there are
 * PLOT_MAX_CATS); the range along x its bars span, the centre included
 * (0, or -1 without categories). */
int plot_add_cat(plot_fig *f, const char *name);
int plot_bar_range(const plot_fig *f, double *lo, double *hi);

/* Nice ticks for [lo, hi] with at most max_ticks of them (2 ..
 * PLOT_MAX_TICKS); a range of no width is widened around its value. */
void plot_nice_scale(double lo, double hi, int max_ticks, plot_scale *out);
/* For an axis of counts: a step under 1 becomes 1, a tick on each
 * whole number, the ends half a count beyond the first and last. */
void plot_scale_whole(plot_scale *s);
/* A tick's text with as many decimals as the step needs ("0.25", "20"). */
void plot_tick_label(double v, double step, char *buf, size_t len);

/* ---- the character canvas ---------------------------------------- */

/* Cells of w x h characters; in braille each holds 2 x 4 dots, in ASCII
 * one.  owner[] is the series drawn last in a cell (-1: empty), which
 * picks its colour or its ASCII character. */
typedef struct plot_canvas {
	int w, h;               /* cells */
	int braille;            /* 1: 2x4 dots per cell */
	int dw, dh;             /* dots: w*2 x h*4, or w x h */
	unsigned char *bits;    /* braille dot bits per cell (w*h) */
	signed char *owner;     /* w*h */
	char *ascii;            /* w*h: the character of each ASCII cell,
	                           or a braille cell's mark (' ': none) */
} plot_canvas;

int plot_canvas_init(plot_canvas *c, int w, int h, int braille);
void plot_canvas_free(plot_canvas *c);
/* One dot at (x, y) in dots, y down from the top; out of bounds ignored. */
void plot_canvas_dot(plot_canvas *c, int x, int y, int series, char mark);
/* A mark: the character ch in the cell holding dot (x, y), over any
 * braille there (a letter reads where dots of two series would merge). */
void plot_canvas_mark(plot_canvas *c, int x, int y, int series, char ch);
/* Whether the dot at (x, y) is set. */
int plot_canvas_get(const plot_canvas *c, int x, int y);
/* A straight line of dots between two dots, both ends included.  dash: a
 * bit pattern of 8 (0xff solid) applied along the line from *phase, which
 * is advanced so that a polyline's dashes run on. */
void plot_canvas_line(plot_canvas *c, int x0, int y0, int x1, int y1,
                      int series, char mark, unsigned dash, int *phase);
/* The UTF-8 bytes of the braille character of cell (cx, cy): 3 bytes
 * and a NUL (U+2800 when empty). */
void plot_braille_char(unsigned bits, char out[4]);

/* ---- pictures ----------------------------------------------------- */

typedef struct plot_text_opts {
	int width, height;      /* characters of the whole picture */
	int utf8;               /* braille and box lines; 0: ASCII */
	int colour;             /* ANSI colours per series (a terminal) */
} plot_text_opts;

/* The picture as text, malloc'd, lines ending in '\n': the title, the
 * axes' units, the plot with its ticks, the x axis and the legend.  A bar
 * chart: the title, a row per category (a blank row between them when
 * the height has room), the x axis and the legend; block halves in UTF-8
 * (upper the first bar series, lower the second, full both), in ASCII
 * each series' character ('*' both).  NULL with a reason in err (too
 * small, out of memory, no point). */
char *plot_render_text(const plot_fig *f, const plot_text_opts *o,
                       char *err, size_t errlen);

/* The smallest picture plot_render_text draws. */
#define PLOT_MIN_WIDTH 30
#define PLOT_MIN_HEIGHT 10

/* A standalone SVG document of the same plot, width x height pixels (a
 * bar chart: a <rect> per bar, in a group per series; a map: a <rect>
 * per cell in a group of class "map", its colour bar beside).
 * 0, or -1 with errno set (a write failed). */
int plot_write_svg(FILE *fp, const plot_fig *f, int width, int height);

#endif
