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
/* The document's start: the XML declaration, the svg element of width x
 * height, its title, a white ground and the title written over it. */
void plot_svg_head(FILE *fp, int width, int height, const char *title);
/* One tick of an x axis at x: its grid line from y_top down to the axis
 * at y_axis, the tick mark below it and its label lab under that. */
void plot_svg_x_tick(FILE *fp, double x, double y_top, double y_axis,
                     const char *lab);
/* A series' group: <g class="series" [data-outcome="success|failure"]
 * data-name data-points EXTRA>, left open. */
void plot_svg_group(FILE *fp, const plot_series *s, const char *extra);
/* The legend's rows (two entries a row: the series, then the events'
 * letters), and the legend itself from (x0, y0) across width. */
int plot_svg_legend_rows(const plot_fig *f);
void plot_svg_legend(FILE *fp, const plot_fig *f, double x0, double y0,
                     double width);
/* The events as dashed lines across the plot area x0..x1, y0..y1 (x
 * from xlo to xhi), each letter above the frame; and their legend
 * entries, after the series' in the legend's two columns. */
void plot_svg_events(FILE *fp, const plot_fig *f, double x0, double x1,
                     double y0, double y1, double xlo, double xhi);
void plot_svg_event_legend(FILE *fp, const plot_fig *f, double x0,
                           double y0, double width);
/* The map's document, for a figure with a map (map.c). */
int plot_write_svg_map(FILE *fp, const plot_fig *f, int width, int height);
/* The bar chart's document, for a figure with categories. */
int plot_write_svg_bars(FILE *fp, const plot_fig *f, int width, int height);

#endif
