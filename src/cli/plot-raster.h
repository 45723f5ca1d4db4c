/*
 * plot-raster.h - a plot's SVG document as a PNG or PDF file, through
 * librsvg and cairo.
 */
#ifndef AS_CLI_PLOT_RASTER_H
#define AS_CLI_PLOT_RASTER_H

#include <stddef.h>

/* Write the SVG document svg (len bytes, w x h pixels) to path as a PDF
 * page of w x h points (pdf 1) or a PNG of twice its pixels (0).  0, or
 * -1 with why in err (the file's or the renderer's). */
int plot_raster_write(const char *path, int pdf, const char *svg, size_t len,
                      int w, int h, char *err, size_t errlen);

#endif
