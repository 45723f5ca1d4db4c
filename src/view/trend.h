/*
 * trend.h - the history behind the trend charts: speed, bottle pressure
 * and valve opening against simulated time, fed with every sample the
 * engine gives the dashboard's sink, and their raster onto a grid of
 * character cells (braille 2x4 dots per cell, or 1x1 in ASCII).
 * Pure: no curses.
 *
 * The history is kept in time bins, each with the least and the greatest
 * value of each series in it: bins of VIEW_TREND_BIN0 at first, and when the
 * buffer is full every two neighbours merge into one of twice the width.
 * So the whole start stays, from its first instant, at a resolution of at
 * least VIEW_TREND_CAP / 2 bins over its length (more than the dots across the
 * widest chart), and a peak narrower than a bin still shows.
 */
#ifndef AS_VIEW_TREND_H
#define AS_VIEW_TREND_H

#include "view/view.h"

#define VIEW_TREND_CAP 2048
#define VIEW_TREND_BIN0 0.01                 /* s: the first bins' width */
enum view_trend_var { VIEW_TREND_SPEED = 0, VIEW_TREND_BOTTLE, VIEW_TREND_VALVE, VIEW_TREND_VARS };

typedef struct view_trend {
	int n;                              /* bins in use */
	double bin;                         /* s: width of a bin */
	long samples;                       /* samples taken in */
	double t_first;                     /* s: the oldest sample kept */
	double t[VIEW_TREND_CAP];                /* s: newest sample of each bin */
	float lo[VIEW_TREND_VARS][VIEW_TREND_CAP];    /* rpm, bar, %: least in the bin */
	float hi[VIEW_TREND_VARS][VIEW_TREND_CAP];    /* greatest in the bin */
} view_trend;

void view_trend_clear(view_trend *tb);
/* Take in one sample; a sample at an earlier time than the last (a new
 * start) clears the history first. */
void view_trend_push(view_trend *tb, const as_sample *s);

/* One chart: cols x rows cells, dx x dy dots per cell.  bits[i] gets the
 * dot mask of cell i (row-major; bit b = dot column b/dy... see trend.c),
 * who[i] the series that last drew in it.  Time runs 0..t1. */
typedef struct view_trend_raster {
	int cols, rows, dx, dy;
	unsigned char *bits;
	unsigned char *who;
} view_trend_raster;

void view_trend_rasterize(view_trend_raster *r, const view_trend *const *bufs,
                     int nbuf, int var, double t1, double lo, double hi);
/* The time scale: a nice span covering every buffer, at least 5 s. */
double view_trend_span(const view_trend *const *bufs, int nbuf);

/*
 * Event marks on the time axis (trend_axis.c).  view_trend_event_tag: the
 * letter of an event kind on the axis, 0 for one not marked.
 * view_trend_axis_layout: the axis row of a chart cols cells wide (dx dots a
 * cell, as its raster) over 0..t1: '-' with the times at its left, middle
 * and right, then each event's letter in the cell its time falls in (the
 * cell the raster draws that instant in), over a label; where two share a
 * cell the graver shows (X over A over S, D, I, G, F).  row gets cols
 * characters and a NUL, is_mark[i] nonzero where a letter stands.
 */
#define VIEW_TREND_LEGEND "F fuel-on G gas I ignition D disengage S success " \
	"A alarm X fail/stop"
char view_trend_event_tag(int kind);
int view_trend_mark_cell(double t, double t1, int cols, int dx);
void view_trend_axis_layout(char *row, unsigned char *is_mark, int cols, int dx,
                       double t1, const double *mark_t,
                       const char *mark_tag, int nmark);

#endif
