/*
 * events.c - a start's events on a plot's x axis: a letter each (the
 * dashboard's letters, which the front end passes in), a dashed line in
 * the SVG, the letter in the x axis's row of a character picture, and a
 * legend entry per letter.
 */
#include "plot/plot.h"

#include <string.h>

#include "plot/style.h"
#include "plot/svg_impl.h"

void
plot_add_event(plot_fig *f, double x, char tag, const char *name)
{
	plot_event *e;

	if (f->nevent >= PLOT_MAX_EVENTS || tag == '\0')
		return;
	e = &f->event[f->nevent++];
	e->x = x;
	e->tag = tag;
	snprintf(e->name, sizeof e->name, "%s", name != NULL ? name : "");
}

int
plot_event_kinds(const plot_fig *f, int first[PLOT_MAX_EVENTS])
{
	int n = 0;

	for (int i = 0; i < f->nevent; i++) {
		int seen = 0;

		for (int j = 0; j < n; j++)
			seen |= f->event[first[j]].tag == f->event[i].tag;
		if (!seen)
			first[n++] = i;
	}
	return n;
}

void
plot_svg_events(FILE *fp, const plot_fig *f, double x0, double x1,
                double y0, double y1, double xlo, double xhi)
{
	if (f->nevent == 0 || !(xhi > xlo))
		return;
	fputs("<g class=\"events\" font-size=\"11\" fill=\"#444\" "
	      "text-anchor=\"middle\">\n", fp);
	for (int i = 0; i < f->nevent; i++) {
		const plot_event *e = &f->event[i];
		double x = x0 + (e->x - xlo) / (xhi - xlo) * (x1 - x0);

		if (x < x0 - 0.5 || x > x1 + 0.5)
			continue;
		fprintf(fp, "<g class=\"event\" data-event=\"%s\">"
		        "<line x1=\"%.2f\" y1=\"%.1f\" x2=\"%.2f\" y2=\"%.1f\" "
		        "stroke=\"#888\" stroke-dasharray=\"2 3\"/>"
		        "<text x=\"%.2f\" y=\"%.1f\">%c</text></g>\n", e->name, x,
		        y0, x, y1, x, y0 - 4, e->tag);
	}
	fputs("</g>\n", fp);
}

void
plot_svg_event_legend(FILE *fp, const plot_fig *f, double x0, double y0,
                      double width)
{
	int first[PLOT_MAX_EVENTS], n = plot_event_kinds(f, first);

	for (int j = 0; j < n; j++) {
		const plot_event *e = &f->event[first[j]];
		int at = plot_legend_entries(f) + j;
		double x = x0 + (at % 2) * width / 2, y = y0 + (at / 2) * 18;

		fprintf(fp, "<g class=\"entry event\"><text x=\"%.1f\" y=\"%.1f\" "
		        "fill=\"#444\">%c</text>", x + 10, y, e->tag);
		fprintf(fp, "<text x=\"%.1f\" y=\"%.1f\">", x + 36, y);
		plot_svg_text(fp, e->name);
		fputs("</text></g>\n", fp);
	}
}
