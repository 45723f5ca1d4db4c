/*
 * plot-raster.c - a plot as PNG or PDF: the SVG that `--svg' writes,
 * rendered by librsvg onto a cairo surface (an image for PNG, at twice
 * the SVG's pixels for print; a PDF page of the SVG's size in points),
 * so the three files are one picture drawn once.
 */
#include "cli/plot-raster.h"

#include <cairo-pdf.h>
#include <cairo.h>
#include <errno.h>
#include <librsvg/rsvg.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/files.h"

#define RASTER_SCALE 2.0    /* PNG pixels per SVG pixel */

typedef struct raster_job {
	const char *svg;
	size_t len;
	int w, h, pdf;
	char *why;              /* a failure's reason, for the caller */
	size_t whylen;
} raster_job;

static cairo_status_t
raster_put(void *closure, const unsigned char *data, unsigned int len)
{
	return fwrite(data, 1, len, closure) == len ? CAIRO_STATUS_SUCCESS :
	       CAIRO_STATUS_WRITE_ERROR;
}

/* Render the job's SVG on cr; 0, or -1 with why. */
static int
raster_render(const raster_job *j, cairo_t *cr)
{
	GError *ge = NULL;
	RsvgHandle *h = rsvg_handle_new_from_data((const guint8 *)j->svg,
	                                          j->len, &ge);
	RsvgRectangle vp = { 0, 0, j->w, j->h };
	int rc = 0;

	if (h == NULL || !rsvg_handle_render_document(h, cr, &vp, &ge)) {
		snprintf(j->why, j->whylen, "librsvg: %s",
		         ge != NULL ? ge->message : "cannot render the SVG");
		rc = -1;
	}
	if (ge != NULL)
		g_error_free(ge);
	if (h != NULL)
		g_object_unref(h);
	return rc;
}

/* as_file_write's writer: the surface streams into fp. */
static int
raster_write(FILE *fp, const void *ud)
{
	const raster_job *j = ud;
	cairo_surface_t *s;
	cairo_t *cr;
	int rc;

	errno = 0;
	if (j->pdf)
		s = cairo_pdf_surface_create_for_stream(raster_put, fp, j->w, j->h);
	else
		s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32,
		                               (int)(j->w * RASTER_SCALE),
		                               (int)(j->h * RASTER_SCALE));
	cr = cairo_create(s);
	if (!j->pdf)
		cairo_scale(cr, RASTER_SCALE, RASTER_SCALE);
	rc = raster_render(j, cr);
	cairo_destroy(cr);
	if (rc == 0 && !j->pdf &&
	    cairo_surface_write_to_png_stream(s, raster_put, fp) !=
	    CAIRO_STATUS_SUCCESS)
		rc = -1;
	cairo_surface_finish(s);   /* a PDF's last bytes */
	if (rc == 0 && cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
		snprintf(j->why, j->whylen, "cairo: %s",
		         cairo_status_to_string(cairo_surface_status(s)));
		rc = -1;
	}
	cairo_surface_destroy(s);
	if (rc != 0 && errno == 0)
		errno = EIO;
	return rc != 0 || ferror(fp) ? -1 : 0;
}

int
plot_raster_write(const char *path, int pdf, const char *svg, size_t len,
                  int w, int h, char *err, size_t errlen)
{
	char why[256] = "";
	raster_job j = { svg, len, w, h, pdf, why, sizeof why };

	if (as_file_write(path, raster_write, &j, err, errlen) != 0) {
		if (why[0] != '\0')
			snprintf(err, errlen, "%s: %s", path, why);
		return -1;
	}
	return 0;
}
