/*
 * map.c - a heat map: a value over two axes of grid values, a cell per
 * pair, its colour along one ramp (dark blue through green to yellow,
 * which reads in grey too), the cells whose starts failed as the
 * failure's cross instead.  The SVG draws a rect per cell and a colour
 * bar; the character picture a run of the ramp's characters per cell
 * (a blank: no value).
 */
#include "plot/plot.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/style.h"
#include "plot/svg_impl.h"
#include "plot/text_impl.h"

/* The ramp's stops, evenly spaced in t. */
static const unsigned char map_ramp[5][3] = {
	{ 68, 1, 84 }, { 59, 82, 139 }, { 33, 145, 140 }, { 94, 201, 98 },
	{ 253, 231, 37 },
};
/* lightest to darkest; a blank is a cell without a value */
static const char map_chars[] = ".:-=+*#%@";

plot_map *
plot_map_new(plot_fig *f, int nx, int ny)
{
	plot_map *m = calloc(1, sizeof *m);
	size_t cells = (size_t)nx * (size_t)ny;

	if (m == NULL || nx < 1 || ny < 1)
		goto fail;
	m->nx = nx;
	m->ny = ny;
	m->x = calloc((size_t)nx, sizeof *m->x);
	m->y = calloc((size_t)ny, sizeof *m->y);
	m->v = malloc(cells * sizeof *m->v);
	m->fail = calloc(cells, 1);
	if (m->x == NULL || m->y == NULL || m->v == NULL || m->fail == NULL)
		goto fail;
	for (size_t i = 0; i < cells; i++)
		m->v[i] = NAN;
	f->map = m;
	return m;
fail:
	if (m != NULL) {
		free(m->x);
		free(m->y);
		free(m->v);
		free(m->fail);
	}
	free(m);
	return NULL;
}

void
plot_map_colour(double t, char out[8])
{
	double u = (t < 0 ? 0 : t > 1 ? 1 : t) * 4.0;
	int i = u >= 4.0 ? 3 : (int)u;
	int c[3];

	u -= i;
	for (int k = 0; k < 3; k++)
		c[k] = (int)lround(map_ramp[i][k] + u * (map_ramp[i + 1][k] -
		                                         map_ramp[i][k]));
	snprintf(out, 8, "#%02x%02x%02x", c[0], c[1], c[2]);
}

char
plot_map_char(double t)
{
	int i = (int)floor((t < 0 ? 0 : t > 1 ? 1 : t) * 8.0 + 0.5);

	return map_chars[i];
}

/* The value range over the cells with a value; 0, or -1 when none. */
static int
map_range(const plot_map *m, double *lo, double *hi)
{
	*lo = INFINITY;
	*hi = -INFINITY;
	for (int i = 0; i < m->nx * m->ny; i++)
		if (!isnan(m->v[i])) {
			*lo = fmin(*lo, m->v[i]);
			*hi = fmax(*hi, m->v[i]);
		}
	return isfinite(*lo) ? 0 : -1;
}

static double
map_t(double v, double lo, double hi)
{
	return hi > lo ? (v - lo) / (hi - lo) : 0.5;
}

/* ---- SVG ------------------------------------------------------------ */

static void
map_svg_cells(FILE *fp, const plot_map *m, double x0, double y0, double cw,
              double ch, double lo, double hi)
{
	char col[8];

	fprintf(fp, "<g class=\"map\" data-cells=\"%d\">\n", m->nx * m->ny);
	for (int j = 0; j < m->ny; j++)
		for (int i = 0; i < m->nx; i++) {
			double v = m->v[j * m->nx + i];
			double x = x0 + i * cw, y = y0 + (m->ny - 1 - j) * ch;

			if (m->fail[j * m->nx + i]) {
				fprintf(fp, "<g class=\"cell\" data-outcome=\"failure\">"
				        "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" "
				        "height=\"%.2f\" fill=\"#fff\" stroke=\"#ccc\"/>"
				        "<path d=\"M%.2f %.2fl8 8m0 -8l-8 8\" stroke=\"%s\" "
				        "stroke-width=\"2\"/></g>\n", x, y, cw, ch,
				        x + cw / 2 - 4, y + ch / 2 - 4,
				        plot_style_svg_colour(PLOT_PAL_FAILURE));
				continue;
			}
			if (isnan(v))
				continue;
			plot_map_colour(map_t(v, lo, hi), col);
			fprintf(fp, "<rect class=\"cell\" x=\"%.2f\" y=\"%.2f\" "
			        "width=\"%.2f\" height=\"%.2f\" fill=\"%s\" "
			        "data-value=\"%.6g\"/>\n", x, y, cw, ch, col, v);
		}
	fputs("</g>\n", fp);
}

/* The axes' values under and beside the cells, at the cells' middles. */
static void
map_svg_ticks(FILE *fp, const plot_map *m, double x0, double y0, double cw,
              double ch)
{
	int xstep = m->nx > 12 ? (m->nx + 11) / 12 : 1;
	int ystep = m->ny > 12 ? (m->ny + 11) / 12 : 1;
	double y1 = y0 + m->ny * ch;

	fputs("<g class=\"ticks\" font-size=\"12\" fill=\"#000\">\n", fp);
	for (int i = 0; i < m->nx; i += xstep) {
		char lab[32];

		snprintf(lab, sizeof lab, "%.4g", m->x[i]);
		plot_svg_x_tick(fp, x0 + (i + 0.5) * cw, y1, y1, lab);
	}
	for (int j = 0; j < m->ny; j += ystep)
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">"
		        "%.4g</text>\n", x0 - 8, y0 + (m->ny - 1 - j + 0.5) * ch + 4,
		        m->y[j]);
	fputs("</g>\n", fp);
}

/* The colour bar at x from y0 down to y1, lo at the foot, hi at the top. */
static void
map_svg_bar(FILE *fp, const plot_fig *f, double x, double y0, double y1,
            double lo, double hi)
{
	plot_scale s;
	char col[8], lab[32];
	int steps = 40;

	fputs("<g class=\"colourbar\" font-size=\"12\">\n", fp);
	for (int k = 0; k < steps; k++) {
		plot_map_colour((k + 0.5) / steps, col);
		fprintf(fp, "<rect x=\"%.1f\" y=\"%.2f\" width=\"16\" "
		        "height=\"%.2f\" fill=\"%s\"/>\n", x,
		        y1 - (k + 1) * (y1 - y0) / steps, (y1 - y0) / steps + 0.3,
		        col);
	}
	plot_nice_scale(lo, hi, 6, &s);
	for (int i = 0; i < s.n; i++) {
		double y;

		if (s.tick[i] < lo - 1e-12 || s.tick[i] > hi + 1e-12)
			continue;
		y = y1 - map_t(s.tick[i], lo, hi) * (y1 - y0);
		plot_tick_label(s.tick[i], s.step, lab, sizeof lab);
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\">%s</text>\n", x + 22, y + 4,
		        lab);
	}
	fprintf(fp, "<text transform=\"translate(%.1f %.1f) rotate(90)\" "
	        "font-size=\"13\" text-anchor=\"middle\">", x + 80,
	        (y0 + y1) / 2);
	plot_svg_axis_name(fp, &f->map->value);
	fputs("</text>\n</g>\n", fp);
}

int
plot_write_svg_map(FILE *fp, const plot_fig *f, int width, int height)
{
	const plot_map *m = f->map;
	double x0 = 80, y0 = 50, x1 = width - 130, y1 = height - 80;
	double lo, hi, cw = (x1 - x0) / m->nx, ch = (y1 - y0) / m->ny;
	int nfail = 0;

	if (map_range(m, &lo, &hi) != 0)
		lo = 0.0, hi = 1.0;
	for (int i = 0; i < m->nx * m->ny; i++)
		nfail += m->fail[i];
	plot_svg_head(fp, width, height, f->title);
	map_svg_cells(fp, m, x0, y0, cw, ch, lo, hi);
	fprintf(fp, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
	        "fill=\"none\" stroke=\"#000\"/>\n", x0, y0, x1 - x0, y1 - y0);
	map_svg_ticks(fp, m, x0, y0, cw, ch);
	map_svg_bar(fp, f, x1 + 20, y0, y1, lo, hi);
	fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" "
	        "text-anchor=\"middle\">", (x0 + x1) / 2, y1 + 40);
	plot_svg_axis_name(fp, &f->x);
	fputs("</text>\n", fp);
	fprintf(fp, "<text transform=\"translate(20 %.1f) rotate(-90)\" "
	        "font-size=\"13\" text-anchor=\"middle\">", (y0 + y1) / 2);
	plot_svg_axis_name(fp, &f->y[0]);
	fputs("</text>\n", fp);
	if (nfail > 0)
		fprintf(fp, "<g class=\"legend\" font-size=\"12\"><g class=\"entry "
		        "failure\"><path d=\"M%.1f %.1fl8 8m0 -8l-8 8\" stroke=\"%s\" "
		        "stroke-width=\"2\"/><text x=\"%.1f\" y=\"%.1f\">every start "
		        "failed (%d cell%s)</text></g></g>\n", x0 + 10, y1 + 56,
		        plot_style_svg_colour(PLOT_PAL_FAILURE), x0 + 36, y1 + 64,
		        nfail, nfail == 1 ? "" : "s");
	fputs("</svg>\n", fp);
	if (ferror(fp)) {
		if (errno == 0)
			errno = EIO;
		return -1;
	}
	return 0;
}

/* ---- characters ----------------------------------------------------- */

char *
plot_render_map(const plot_fig *f, const plot_text_opts *o, char *err,
                size_t errlen)
{
	const plot_map *m = f->map;
	plot_sbuf b = { 0 };
	char lab[32], line[96], *text;
	double lo, hi;
	int lw = 0, cw, rows = m->ny, nfail = 0;

	for (int j = 0; j < m->ny; j++) {
		snprintf(lab, sizeof lab, "%.4g", m->y[j]);
		lw = (int)strlen(lab) > lw ? (int)strlen(lab) : lw;
	}
	cw = (o->width - lw - 1) / m->nx;
	if (cw > 8)
		cw = 8;
	if (cw < 1 || rows > o->height - 5) {
		snprintf(err, errlen, "a map of %d x %d cells needs more than %d x "
		         "%d characters", m->nx, m->ny, o->width, o->height);
		return NULL;
	}
	if (map_range(m, &lo, &hi) != 0)
		lo = 0.0, hi = 1.0;
	plot_centred(&b, f->title, o->width);
	plot_axis_text(&f->y[0], line, sizeof line);
	plot_sb_str(&b, line);
	plot_sb_str(&b, "\n");
	for (int j = m->ny - 1; j >= 0; j--) {
		snprintf(lab, sizeof lab, "%*.4g", lw, m->y[j]);
		plot_sb_str(&b, lab);
		plot_sb_str(&b, o->utf8 ? "\u2502" : "|");
		for (int i = 0; i < m->nx; i++) {
			double v = m->v[j * m->nx + i];
			char c = m->fail[j * m->nx + i] ? 'X' : isnan(v) ? ' ' :
			         plot_map_char(map_t(v, lo, hi));

			nfail += m->fail[j * m->nx + i];
			for (int k = 0; k < cw; k++)
				plot_sb_add(&b, &c, 1);
		}
		plot_sb_str(&b, "\n");
	}
	/* the x values under their cells, where they fit */
	plot_sb_spaces(&b, lw + 1);
	for (int i = 0, col = 0; i < m->nx; i++) {
		int at = i * cw;

		snprintf(lab, sizeof lab, "%.4g", m->x[i]);
		if (at < col)
			continue;
		plot_sb_spaces(&b, at - col);
		plot_sb_str(&b, lab);
		col = at + (int)strlen(lab) + 1;
		plot_sb_str(&b, " ");
	}
	plot_sb_str(&b, "\n");
	plot_axis_text(&f->x, line, sizeof line);
	plot_centred(&b, line, o->width);
	plot_axis_text(&m->value, line, sizeof line);
	snprintf(lab, sizeof lab, "%.4g", lo);
	plot_sb_str(&b, lab);
	plot_sb_str(&b, " ");
	for (int k = 0; k < 9; k++) {
		char c = map_chars[k];

		plot_sb_add(&b, &c, 1);
	}
	snprintf(lab, sizeof lab, " %.4g  ", hi);
	plot_sb_str(&b, lab);
	plot_sb_str(&b, line);
	if (nfail > 0)
		plot_sb_str(&b, "   X every start failed");
	plot_sb_str(&b, "\n");
	if ((text = plot_sb_finish(&b)) == NULL)
		snprintf(err, errlen, "out of memory");
	return text;
}
