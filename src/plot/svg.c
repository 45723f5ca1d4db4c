/*
 * svg.c - the plot as a standalone SVG 1.1 document: a frame with its
 * ticks and grid, tick labels, the axes' names with their units, the
 * title, a polyline per line series (a circle, square or cross per
 * point of a mark series), the events and the legend under the plot.
 * Text is escaped for XML.
 */
#include "plot/plot.h"

#include <errno.h>
#include <string.h>

#include "plot/style.h"
#include "plot/svg_impl.h"

int
plot_svg_text(FILE *fp, const char *s)
{
	for (; *s != '\0'; s++) {
		int r;

		switch (*s) {
		case '&': r = fputs("&amp;", fp); break;
		case '<': r = fputs("&lt;", fp); break;
		case '>': r = fputs("&gt;", fp); break;
		case '"': r = fputs("&quot;", fp); break;
		default: r = fputc(*s, fp); break;
		}
		if (r == EOF)
			return -1;
	}
	return 0;
}

void
plot_svg_axis_name(FILE *fp, const plot_axis *a)
{
	plot_svg_text(fp, a->label);
	if (a->unit[0] != '\0') {
		fputs(" (", fp);
		plot_svg_text(fp, a->unit);
		fputs(")", fp);
	}
}

typedef struct svg_box {
	double x0, y0, x1, y1;  /* the plot area, pixels */
	plot_scale xs, ys[2];
} svg_box;

static double
svg_x(const svg_box *b, double v)
{
	return b->x0 + (v - b->xs.lo) / (b->xs.hi - b->xs.lo) * (b->x1 - b->x0);
}

static double
svg_y(const svg_box *b, int axis, double v)
{
	const plot_scale *s = &b->ys[axis];

	return b->y1 - (v - s->lo) / (s->hi - s->lo) * (b->y1 - b->y0);
}

void
plot_svg_head(FILE *fp, int width, int height, const char *title)
{
	fprintf(fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	        "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" "
	        "width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
	        "font-family=\"sans-serif\">\n", width, height, width, height);
	fputs("<title>", fp);
	plot_svg_text(fp, title);
	fputs("</title>\n", fp);
	fprintf(fp, "<rect width=\"%d\" height=\"%d\" fill=\"#fff\"/>\n",
	        width, height);
	fprintf(fp, "<text x=\"%d\" y=\"26\" font-size=\"16\" "
	        "text-anchor=\"middle\">", width / 2);
	plot_svg_text(fp, title);
	fputs("</text>\n", fp);
}

void
plot_svg_x_tick(FILE *fp, double x, double y_top, double y_axis,
                const char *lab)
{
	fprintf(fp, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
	        "stroke=\"#ddd\"/>\n", x, y_top, x, y_axis);
	fprintf(fp, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
	        "stroke=\"#000\"/>\n", x, y_axis, x, y_axis + 5);
	fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">"
	        "%s</text>\n", x, y_axis + 19, lab);
}

static void
svg_ticks(FILE *fp, const svg_box *b, int right)
{
	char lab[32];

	fputs("<g class=\"ticks\" font-size=\"12\" fill=\"#000\">\n", fp);
	for (int i = 0; i < b->xs.n; i++) {
		double x = svg_x(b, b->xs.tick[i]);

		plot_tick_label(b->xs.tick[i], b->xs.step, lab, sizeof lab);
		plot_svg_x_tick(fp, x, b->y0, b->y1, lab);
	}
	for (int a = 0; a <= right; a++) {
		for (int i = 0; i < b->ys[a].n; i++) {
			double y = svg_y(b, a, b->ys[a].tick[i]);
			double x = a == 0 ? b->x0 : b->x1;

			plot_tick_label(b->ys[a].tick[i], b->ys[a].step, lab,
			                sizeof lab);
			if (a == 0)
				fprintf(fp, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" "
				        "y2=\"%.1f\" stroke=\"#ddd\"/>\n", b->x0, y,
				        b->x1, y);
			fprintf(fp, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" "
			        "y2=\"%.1f\" stroke=\"#000\"/>\n", x, y,
			        a == 0 ? x - 5 : x + 5, y);
			fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\">"
			        "%s</text>\n", a == 0 ? x - 8 : x + 8, y + 4,
			        a == 0 ? "end" : "start", lab);
		}
	}
	fputs("</g>\n", fp);
}

/* A mark of series s at (x, y): its circle, square or cross. */
static void
svg_mark(FILE *fp, const plot_series *s, int k, double x, double y,
         const char *col)
{
	int shape = plot_style_shape(s, k);

	if (shape == PLOT_SHAPE_CIRCLE)
		fprintf(fp, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"4\" "
		        "fill=\"%s\"/>\n", x, y, col);
	else if (shape == PLOT_SHAPE_SQUARE)
		fprintf(fp, "<path d=\"M%.2f %.2fh7v7h-7z\" fill=\"%s\"/>\n",
		        x - 3.5, y - 3.5, col);
	else
		fprintf(fp, "<path d=\"M%.2f %.2fl8 8m0 -8l-8 8\" "
		        "stroke=\"%s\" stroke-width=\"2\"/>\n", x - 4, y - 4,
		        col);
}

void
plot_svg_group(FILE *fp, const plot_series *s, const char *extra)
{
	const char *out = plot_outcome_word(s->outcome);

	/* class "series" alone: readers find a plot's series by it */
	fputs("<g class=\"series\"", fp);
	if (out[0] != '\0')
		fprintf(fp, " data-outcome=\"%s\"", out);
	fputs(" data-name=\"", fp);
	plot_svg_text(fp, s->name);
	fprintf(fp, "\" data-points=\"%d\"%s>\n", s->n, extra);
}

static void
svg_series(FILE *fp, const plot_fig *f, int k, const svg_box *b)
{
	const plot_series *s = &f->s[k];
	const char *col = s->colour[0] ? s->colour :
	                  plot_style_svg_colour(s->pal);

	plot_svg_group(fp, s, "");
	if (s->style == PLOT_MARKS) {
		for (int i = 0; i < s->n; i++)
			svg_mark(fp, s, k, svg_x(b, s->x[i]),
			         svg_y(b, s->axis, s->y[i]), col);
	} else {
		const char *dash = plot_style_svg_dash(s->pal);

		if (s->fill)
			fprintf(fp, "<polyline fill=\"%s\" fill-opacity=\"0.35\" "
			        "stroke=\"%s\" stroke-width=\"1.5\"", col, col);
		else
			fprintf(fp, "<polyline fill=\"none\" stroke=\"%s\" "
			        "stroke-width=\"1.5\"", col);
		if (dash[0] != '\0')
			fprintf(fp, " stroke-dasharray=\"%s\"", dash);
		fputs(" points=\"", fp);
		for (int i = 0; i < s->n; i++)
			fprintf(fp, "%s%.2f,%.2f", i ? " " : "", svg_x(b, s->x[i]),
			        svg_y(b, s->axis, s->y[i]));
		fputs("\"/>\n", fp);
	}
	fputs("</g>\n", fp);
}

int
plot_svg_legend_rows(const plot_fig *f)
{
	int first[PLOT_MAX_EVENTS];

	return (plot_legend_entries(f) + plot_event_kinds(f, first) + 1) / 2;
}

/* The legend under the x axis's name, outside the data: two columns of
 * entries, each a sample of the series' line or mark and its name. */
void
plot_svg_legend(FILE *fp, const plot_fig *f, double x0, double y0,
                double width)
{
	fputs("<g class=\"legend\" font-size=\"12\">\n", fp);
	for (int k = 0, e = 0; k < f->nseries; k++) {
		const plot_series *s = &f->s[k];
		const char *col = s->colour[0] ? s->colour :
	                  plot_style_svg_colour(s->pal);
		const char *dash = plot_style_svg_dash(s->pal);
		double x = x0 + (e % 2) * width / 2, y = y0 + (e / 2) * 18;

		if (s->name[0] == '\0')
			continue;
		e++;
		fprintf(fp, "<g class=\"entry%s%s\">\n",
		        s->outcome ? " " : "", plot_outcome_word(s->outcome));
		if (s->style == PLOT_MARKS)
			svg_mark(fp, s, k, x + 14, y - 4, col);
		else
			fprintf(fp, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" "
			        "y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s%s%s/>\n",
			        x, y - 4, x + 28, y - 4, col,
			        dash[0] ? " stroke-dasharray=\"" : "", dash,
			        dash[0] ? "\"" : "");
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\">", x + 36, y);
		plot_svg_text(fp, s->name);
		fputs("</text>\n</g>\n", fp);
	}
	plot_svg_event_legend(fp, f, x0, y0, width);
	fputs("</g>\n", fp);
}

int
plot_write_svg(FILE *fp, const plot_fig *f, int width, int height)
{
	svg_box b;
	double lo, hi;
	int right = plot_uses_right(f);

	if (f->map != NULL)
		return plot_write_svg_map(fp, f, width, height);
	if (f->ncat > 0)
		return plot_write_svg_bars(fp, f, width, height);
	memset(&b, 0, sizeof b);
	b.x0 = 80;
	b.y0 = 50;
	b.x1 = width - (right ? 80 : 30);
	/* the legend's rows below the x axis's name */
	b.y1 = height - 60 - 18 * plot_svg_legend_rows(f);
	if (plot_range(f, -1, &lo, &hi) != 0)
		lo = 0.0, hi = 1.0;
	plot_nice_scale(lo, hi, 11, &b.xs);
	if (f->x.whole)
		plot_scale_whole(&b.xs);
	for (int a = 0; a <= right; a++) {
		if (plot_range(f, a, &lo, &hi) != 0)
			lo = 0.0, hi = 1.0;
		plot_nice_scale(lo, hi, 9, &b.ys[a]);
		if (f->y[a].whole)
			plot_scale_whole(&b.ys[a]);
	}
	plot_svg_head(fp, width, height, f->title);
	svg_ticks(fp, &b, right);
	fprintf(fp, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
	        "fill=\"none\" stroke=\"#000\"/>\n", b.x0, b.y0, b.x1 - b.x0,
	        b.y1 - b.y0);
	fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" "
	        "text-anchor=\"middle\">", (b.x0 + b.x1) / 2, b.y1 + 40);
	plot_svg_axis_name(fp, &f->x);
	fputs("</text>\n", fp);
	fprintf(fp, "<text transform=\"translate(20 %.1f) rotate(-90)\" "
	        "font-size=\"13\" text-anchor=\"middle\">", (b.y0 + b.y1) / 2);
	plot_svg_axis_name(fp, &f->y[0]);
	fputs("</text>\n", fp);
	if (right) {
		fprintf(fp, "<text transform=\"translate(%d %.1f) rotate(90)\" "
		        "font-size=\"13\" text-anchor=\"middle\">", width - 20,
		        (b.y0 + b.y1) / 2);
		plot_svg_axis_name(fp, &f->y[1]);
		fputs("</text>\n", fp);
	}
	for (int k = 0; k < f->nseries; k++)
		svg_series(fp, f, k, &b);
	plot_svg_events(fp, f, b.x0, b.x1, b.y0, b.y1, b.xs.lo, b.xs.hi);
	plot_svg_legend(fp, f, b.x0, b.y1 + 64, b.x1 - b.x0);
	fputs("</svg>\n", fp);
	if (ferror(fp)) {
		if (errno == 0)
			errno = EIO;
		return -1;
	}
	return 0;
}
