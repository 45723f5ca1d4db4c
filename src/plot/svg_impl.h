/*
 * svg_impl.h - what the SVG pictures share inside src/plot (the line
 * chart of svg.c, the bar chart of svg_bars.c).  Not for front ends,
 * which call plot_write_svg.
 */
#ifndef AS_PLOT_SVG_IMPL_H
#define AS_PLOT_SVG_IMPL_H

#include "plot/plot.h"

/* Text with &, <, > and quotes escaped: 0, or -1 when a write failed. */
int plot_svg_text(FILE *fp, const char *s);
/* "speed (rpm)", escaped. */
void plot_svg_axis_name(FILE *fp, const plot_axis *a);
/* The bar chart's document, for a figure with categories. */
int plot_write_svg_bars(FILE *fp, const plot_fig *f, int width, int height);

#endif
