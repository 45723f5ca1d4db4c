/*
 * svg_bars.c - a horizontal bar chart (a tornado) as a standalone SVG 1.1
 * document: the title, a legend row under it, the categories' names left
 * of their rows, a <rect> per bar from the centre line out to its value
 * (the first bar series in the upper half of a row, the second in the
 * lower, as the terminal draws them), the centre line, the x axis with
 * its ticks, grid and name.
 */
#include "plot/plot.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#include "plot/style.h"
#include "plot/svg_impl.h"

typedef struct bars_box {
	double x0, y0, x1, y1;  /* the plot area, pixels */
	plot_scale xs;
} bars_box;

static double
bars_x(const bars_box *b, double v)
{
	return b->x0 + (v - b->xs.lo) / (b->xs.hi - b->xs.lo) * (b->x1 - b->x0);
}

static void
bars_ticks(FILE *fp, const bars_box *b)
{
	char lab[32];

	fputs("<g class=\"ticks\" font-size=\"12\" fill=\"#000\">\n", fp);
	for (int i = 0; i < b->xs.n; i++) {
		double x = bars_x(b, b->xs.tick[i]);

		plot_tick_label(b->xs.tick[i], b->xs.step, lab, sizeof lab);
		plot_svg_x_tick(fp, x, b->y0, b->y1, lab);
	}
	fputs("</g>\n", fp);
}

/* The names of the categories, right-aligned left of their rows. */
static void
bars_labels(FILE *fp, const plot_fig *f, const bars_box *b)
{
	double rh = (b->y1 - b->y0) / f->ncat;

	fputs("<g class=\"categories\" font-size=\"12\" text-anchor=\"end\">\n",
	      fp);
	for (int i = 0; i < f->ncat; i++) {
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\">", b->x0 - 8,
		        b->y0 + (i + 0.5) * rh + 4);
		plot_svg_text(fp, f->cat[i]);
		fputs("</text>\n", fp);
	}
	fputs("</g>\n", fp);
}

/* Series k, the slice-th of nb bar series: a rect per point. */
static void
bars_series(FILE *fp, const plot_fig *f, int k, int slice, int nb,
            const bars_box *b)
{
	const plot_series *s = &f->s[k];
	double rh = (b->y1 - b->y0) / f->ncat, bh = 0.7 * rh / nb;
	double xc = bars_x(b, f->centre);

	fputs("<g class=\"series\" data-name=\"", fp);
	plot_svg_text(fp, s->name);
	fprintf(fp, "\" data-points=\"%d\" fill=\"%s\">\n", s->n,
	        plot_style_svg_colour(s->pal));
	for (int i = 0; i < s->n; i++) {
		double x = bars_x(b, s->x[i]);
		double y = b->y0 + s->y[i] * rh + 0.15 * rh + slice * bh;

		fprintf(fp, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" "
		        "height=\"%.2f\"/>\n", fmin(x, xc), y, fabs(x - xc), bh);
	}
	fputs("</g>\n", fp);
}

/* The legend in a row under the title: a swatch per bar series, then
 * the centre line's sample. */
static void
bars_legend(FILE *fp, const plot_fig *f, const int *idx, int nb,
            const bars_box *b)
{
	double x = b->x0, y = 46;

	fputs("<g class=\"legend\" font-size=\"12\">\n", fp);
	for (int e = 0; e < nb; e++) {
		fprintf(fp, "<rect x=\"%.1f\" y=\"%.1f\" width=\"24\" height=\"10\" "
		        "fill=\"%s\"/>\n", x, y - 9, plot_style_svg_colour(f->s[idx[e]].pal));
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\">", x + 30, y);
		plot_svg_text(fp, f->s[idx[e]].name);
		fputs("</text>\n", fp);
		x += 40 + 7.0 * (double)strlen(f->s[idx[e]].name);
	}
	if (f->centre_name[0] != '\0') {
		fprintf(fp, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
		        "stroke=\"#000\" stroke-width=\"1.5\"/>\n", x + 4, y - 11,
		        x + 4, y + 2);
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\">", x + 12, y);
		plot_svg_text(fp, f->centre_name);
		fputs("</text>\n", fp);
	}
	fputs("</g>\n", fp);
}

int
plot_write_svg_bars(FILE *fp, const plot_fig *f, int width, int height)
{
	bars_box b;
	double lo, hi;
	size_t lw = 0;
	int idx[PLOT_MAX_BARS], nb = 0;

	for (int k = 0; k < f->nseries; k++)
		if (f->s[k].style == PLOT_BARS && nb < PLOT_MAX_BARS)
			idx[nb++] = k;
	for (int i = 0; i < f->ncat; i++)
		if (strlen(f->cat[i]) > lw)
			lw = strlen(f->cat[i]);
	memset(&b, 0, sizeof b);
	/* about 7 pixels a character of the 12-pixel names */
	b.x0 = fmin(fmax(80.0, 20.0 + 7.0 * (double)lw), width / 2.0);
	b.y0 = 64;
	b.x1 = width - 30;
	b.y1 = height - 60;
	plot_bar_range(f, &lo, &hi);
	plot_nice_scale(lo, hi, 11, &b.xs);
	if (f->x.whole)
		plot_scale_whole(&b.xs);
	plot_svg_head(fp, width, height, f->title);
	bars_legend(fp, f, idx, nb, &b);
	bars_ticks(fp, &b);
	bars_labels(fp, f, &b);
	for (int e = 0; e < nb; e++)
		bars_series(fp, f, idx[e], e, nb, &b);
	fprintf(fp, "<line class=\"centre\" x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" "
	        "y2=\"%.1f\" stroke=\"#000\" stroke-width=\"1.5\"/>\n",
	        bars_x(&b, f->centre), b.y0, bars_x(&b, f->centre), b.y1);
	fprintf(fp, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
	        "fill=\"none\" stroke=\"#000\"/>\n", b.x0, b.y0, b.x1 - b.x0,
	        b.y1 - b.y0);
	fprintf(fp, "<text x=\"%.1f\" y=\"%d\" font-size=\"13\" "
	        "text-anchor=\"middle\">", (b.x0 + b.x1) / 2, height - 18);
	plot_svg_axis_name(fp, &f->x);
	fputs("</text>\n", fp);
	fputs("</svg>\n", fp);
	if (ferror(fp)) {
		if (errno == 0)
			errno = EIO;
		return -1;
	}
	return 0;
}
