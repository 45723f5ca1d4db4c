/*
 * trend.h - the history behind the trend charts: samples of speed, bottle
 * pressure and valve opening against simulated time, and their raster onto
 * a grid of character cells (braille 2x4 dots per cell, or 1x1 in ASCII).
 * Pure: no curses.
 */
#ifndef AS_TUI_TREND_H
#define AS_TUI_TREND_H

#include "tui/tui.h"

#define TREND_CAP 2048
enum trend_var { TREND_SPEED = 0, TREND_BOTTLE, TREND_VALVE, TREND_VARS };

typedef struct trend_buf {
	int n;
	double t[TREND_CAP];                /* s */
	float v[TREND_VARS][TREND_CAP];     /* rpm, bar, % */
} trend_buf;

void trend_clear(trend_buf *tb);
/* Append the sample of a snapshot; a sample at an earlier time than the
 * last (a new start) clears the buffer first.  A full buffer keeps every
 * other point, so a long run stays whole at half the resolution. */
void trend_push(trend_buf *tb, const as_sample *s);

/* One chart: cols x rows cells, dx x dy dots per cell.  bits[i] gets the
 * dot mask of cell i (row-major; bit b = dot column b/dy... see trend.c),
 * who[i] the series that last drew in it.  Time runs 0..t1. */
typedef struct trend_raster {
	int cols, rows, dx, dy;
	unsigned char *bits;
	unsigned char *who;
} trend_raster;

void trend_rasterize(trend_raster *r, const trend_buf *const *bufs,
                     int nbuf, int var, double t1, double lo, double hi);
/* The time scale: a nice span covering every buffer, at least 5 s. */
double trend_span(const trend_buf *const *bufs, int nbuf);

#endif
