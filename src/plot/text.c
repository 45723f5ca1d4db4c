/*
 * text.c - the plot as lines of characters: the title, the units of the
 * y axes, the canvas between its y axes with their tick labels, the x
 * axis with its ticks and labels, its name, and the legend.
 */
#include "plot/plot.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "plot/style.h"
#include "plot/text_impl.h"

/* "speed (rpm)", or the label alone without a unit */
void
plot_axis_text(const plot_axis *a, char *buf, size_t len)
{
	if (a->unit[0] != '\0')
		snprintf(buf, len, "%.60s (%.15s)", a->label, a->unit);
	else
		snprintf(buf, len, "%.76s", a->label);
}

int
plot_label_width(const plot_scale *s)
{
	char buf[32];
	int w = 0;

	for (int i = 0; i < s->n; i++) {
		plot_tick_label(s->tick[i], s->step, buf, sizeof buf);
		if ((int)strlen(buf) > w)
			w = (int)strlen(buf);
	}
	return w;
}

/* dot coordinates of a value along a scale with `dots' dots */
int
plot_to_dot(double v, const plot_scale *s, int dots, int flip)
{
	double f = (v - s->lo) / (s->hi - s->lo);
	int d;

	if (flip)
		f = 1.0 - f;
	d = (int)floor(f * (dots - 1) + 0.5);
	return d < 0 ? 0 : d >= dots ? dots - 1 : d;
}

/* The legend's entries: a sample of each series' line or mark. */
static void
plot_legend_sample(plot_sbuf *b, const plot_fig *f, int k, const plot_layout *L)
{
	const plot_series *s = &f->s[k];
	char ch[4];

	if (L->colour) {
		char esc[16];

		snprintf(esc, sizeof esc, "\033[%dm", plot_style_ansi(s->pal));
		plot_sb_str(b, esc);
	}
	if (!L->utf8 || s->style == PLOT_MARKS) {
		char c = plot_style_char(s, k);

		/* four characters, as the braille sample's whole pattern */
		for (int i = 0; i < 4; i++)
			plot_sb_add(b, s->style == PLOT_MARKS && i != 1 ? " " : &c, 1);
	} else {
		plot_canvas c;
		int phase = 0;

		if (plot_canvas_init(&c, 4, 1, 1) != 0) {
			plot_sb_str(b, "    ");
		} else {
			plot_canvas_line(&c, 0, 1, 7, 1, s->pal, 0,
			                 plot_style_dash(s->pal), &phase);
			for (int i = 0; i < 4; i++) {
				plot_braille_char(c.bits[i], ch);
				plot_sb_str(b, ch);
			}
			plot_canvas_free(&c);
		}
	}
	if (L->colour)
		plot_sb_str(b, "\033[0m");
}

/* The events' letters and names, wrapped like the legend: its lines. */
static int
plot_event_legend(plot_sbuf *b, const plot_fig *f, const plot_layout *L)
{
	int first[PLOT_MAX_EVENTS], n = plot_event_kinds(f, first);
	int lines = n > 0, col = 0;

	for (int j = 0; j < n; j++) {
		const plot_event *e = &f->event[first[j]];
		int w = 2 + (int)strlen(e->name) + (col > 0 ? 2 : 0);

		if (col > 0 && col + w > L->width) {
			if (b != NULL)
				plot_sb_str(b, "\n");
			lines++;
			col = 0;
			w -= 2;
		}
		if (b != NULL) {
			char tag[4] = { e->tag, ' ', '\0' };

			plot_sb_str(b, col > 0 ? "  " : "");
			plot_sb_str(b, tag);
			plot_sb_str(b, e->name);
		}
		col += w;
	}
	if (b != NULL && n > 0)
		plot_sb_str(b, "\n");
	return lines;
}

/* The events' letters along the canvas's columns (evrow[cols]); a later
 * event in a cell taken keeps the earlier one's letter. */
static void
plot_event_row(char *evrow, const plot_fig *f, const plot_layout *L,
               const plot_canvas *c)
{
	memset(evrow, 0, (size_t)c->w);
	for (int i = 0; i < f->nevent; i++) {
		double x = f->event[i].x;
		int cx;

		if (x < L->xs.lo || x > L->xs.hi)
			continue;
		cx = plot_to_dot(x, &L->xs, c->dw, 0) / (c->braille ? 2 : 1);
		if (evrow[cx] == '\0')
			evrow[cx] = f->event[i].tag;
	}
}

/* The legend's lines: entries two spaces apart, wrapped at the width.
 * Counted (b NULL) before the layout decides the canvas's height. */
static int
plot_legend(plot_sbuf *b, const plot_fig *f, const plot_layout *L)
{
	int lines = 0, col = 0;

	for (int k = 0; k < f->nseries; k++) {
		int w = 5 + (int)strlen(f->s[k].name) + (col > 0 ? 2 : 0);

		if (f->s[k].name[0] == '\0')
			continue;   /* named by another series' entry */
		if (col > 0 && col + w > L->width) {
			if (b != NULL)
				plot_sb_str(b, "\n");
			lines++;
			col = 0;
			w -= 2;
		}
		if (col == 0)
			lines += lines == 0;
		if (b != NULL) {
			if (col > 0)
				plot_sb_str(b, "  ");
			plot_legend_sample(b, f, k, L);
			plot_sb_str(b, " ");
			plot_sb_str(b, f->s[k].name);
		}
		col += w;
	}
	if (b != NULL && col > 0)
		plot_sb_str(b, "\n");
	return lines + (L->ev_legend ? plot_event_legend(b, f, L) : 0);
}

/* The points of every series drawn on the canvas: a line from point to
 * point with its dash, or its mark at each. */
static void
plot_draw(plot_canvas *c, const plot_fig *f, const plot_layout *L)
{
	for (int k = 0; k < f->nseries; k++) {
		const plot_series *s = &f->s[k];
		const plot_scale *ys = &L->ys[s->axis];
		char ch = plot_style_char(s, k);
		int phase = 0, px = 0, py = 0;

		for (int i = 0; i < s->n; i++) {
			int x = plot_to_dot(s->x[i], &L->xs, c->dw, 0);
			int y = plot_to_dot(s->y[i], ys, c->dh, 1);

			if (s->style == PLOT_MARKS) {
				plot_canvas_mark(c, x, y, s->pal, ch);
			} else if (i == 0 || s->n == 1) {
				plot_canvas_dot(c, x, y, s->pal, ch);
			} else {
				plot_canvas_line(c, px, py, x, y, s->pal, ch,
				                 c->braille ? plot_style_dash(s->pal) :
				                 0xffu,
				                 &phase);
			}
			px = x;
			py = y;
		}
	}
}

/* The row of each y tick on the canvas, -1 where none falls. */
static int
plot_tick_at_row(const plot_scale *s, int row, int rows, int dots_per,
                 double *v)
{
	for (int i = 0; i < s->n; i++) {
		int d = plot_to_dot(s->tick[i], s, rows * dots_per, 1);

		if (d / dots_per == row) {
			*v = s->tick[i];
			return 1;
		}
	}
	return 0;
}

/* Braille's faint grid: one dot a cell down each x tick's column and
 * along each y tick's row, behind the lines (a cell a line crosses shows
 * the line), as a reader's ruler for the values between the ticks. */
#define PLOT_GRID_DOT 0x02u

static void
plot_cell(plot_sbuf *b, const plot_canvas *c, int cx, int cy, int colour,
          int grid)
{
	int cell = cy * c->w + cx, own = c->owner[cell];
	char ch[4];

	if (colour && own >= 0) {
		char esc[16];

		snprintf(esc, sizeof esc, "\033[%dm", plot_style_ansi(own));
		plot_sb_str(b, esc);
	}
	if (c->braille && c->ascii[cell] != ' ') {
		plot_sb_add(b, &c->ascii[cell], 1);   /* a mark over the dots */
	} else if (c->braille) {
		if (c->bits[cell] == 0 && grid) {
			plot_braille_char(PLOT_GRID_DOT, ch);
			plot_sb_str(b, ch);
		} else if (c->bits[cell] == 0)
			plot_sb_str(b, " ");
		else {
			plot_braille_char(c->bits[cell], ch);
			plot_sb_str(b, ch);
		}
	} else {
		plot_sb_add(b, &c->ascii[cell], 1);
	}
	if (colour && own >= 0)
		plot_sb_str(b, "\033[0m");
}

/* The canvas rows between the y axes, tick labels beside them. */
static void
plot_rows(plot_sbuf *b, const plot_canvas *c, const plot_layout *L)
{
	const char *vert = L->utf8 ? "\u2502" : "|";
	const char *ltick = L->utf8 ? "\u2524" : "+";
	const char *rtick = L->utf8 ? "\u251c" : "+";
	int per = c->braille ? 4 : 1;
	char lab[32], *gx = calloc((size_t)c->w, 1);
	double v;

	if (gx == NULL) {
		b->oom = 1;
		return;
	}
	/* the grid in braille only: an ASCII chart's dots would read as data */
	for (int i = 0; c->braille && i < L->xs.n; i++) {
		int cx = plot_to_dot(L->xs.tick[i], &L->xs, c->dw, 0) / 2;

		if (cx > 0 && cx < c->w)
			gx[cx] = 1;
	}
	for (int r = 0; r < L->rows; r++) {
		int grow = c->braille &&
		           plot_tick_at_row(&L->ys[0], r, L->rows, per, &v) &&
		           r > 0 && r + 1 < L->rows;

		if (plot_tick_at_row(&L->ys[0], r, L->rows, per, &v)) {
			plot_tick_label(v, L->ys[0].step, lab, sizeof lab);
			plot_sb_spaces(b, L->lw - (int)strlen(lab));
			plot_sb_str(b, lab);
			plot_sb_str(b, ltick);
		} else {
			plot_sb_spaces(b, L->lw);
			plot_sb_str(b, vert);
		}
		for (int x = 0; x < c->w; x++)
			plot_cell(b, c, x, r, L->colour, gx[x] || (grow && x % 2));
		if (L->right) {
			if (plot_tick_at_row(&L->ys[1], r, L->rows, per, &v)) {
				plot_tick_label(v, L->ys[1].step, lab, sizeof lab);
				plot_sb_str(b, rtick);
				plot_sb_str(b, lab);
			} else {
				plot_sb_str(b, vert);
			}
		}
		plot_sb_str(b, "\n");
	}
	free(gx);
}

/* The x axis, its ticks marked, and a line of their labels under them
 * (a label that would run into the one before is left out). */
void
plot_x_axis(plot_sbuf *b, const plot_canvas *c, const plot_layout *L)
{
	char *mark = calloc((size_t)c->w, 1), lab[32];
	char *line = malloc((size_t)L->width + 1);
	int last = -1;

	if (mark == NULL || line == NULL) {
		free(mark);
		free(line);
		b->oom = 1;
		return;
	}
	memset(line, ' ', (size_t)L->width);
	line[L->width] = '\0';
	for (int i = 0; i < L->xs.n; i++) {
		int cx = plot_to_dot(L->xs.tick[i], &L->xs, c->dw, 0) /
		         (c->braille ? 2 : 1);
		int len, at;

		plot_tick_label(L->xs.tick[i], L->xs.step, lab, sizeof lab);
		len = (int)strlen(lab);
		at = L->lw + 1 + cx - len / 2;
		if (at < 0)
			at = 0;
		if (at + len > L->width)
			at = L->width - len;
		if (at <= last + 1 && last >= 0)
			continue;
		mark[cx] = 1;
		memcpy(line + at, lab, (size_t)len);
		last = at + len - 1;
	}
	plot_sb_spaces(b, L->lw);
	plot_sb_str(b, L->utf8 ? "\u2514" : "+");
	for (int x = 0; x < c->w; x++) {
		if (L->evrow != NULL && L->evrow[x] != '\0')
			plot_sb_add(b, &L->evrow[x], 1);   /* an event's letter */
		else if (L->centre && x == L->centre_col)   /* the centre line's foot */
			plot_sb_str(b, !L->utf8 ? "+" : mark[x] ? "\u253c" :
			            "\u2534");
		else
			plot_sb_str(b, mark[x] ? (L->utf8 ? "\u252c" : "+") :
			            (L->utf8 ? "\u2500" : "-"));
	}
	if (L->right)
		plot_sb_str(b, L->utf8 ? "\u2518" : "+");
	plot_sb_str(b, "\n");
	/* no blanks at the end of a line */
	for (int n = L->width; n > 0 && line[n - 1] == ' '; n--)
		line[n - 1] = '\0';
	plot_sb_str(b, line);
	plot_sb_str(b, "\n");
	free(mark);
	free(line);
}

void
plot_x_scale(double lo, double hi, int cols, int whole, plot_scale *xs)
{
	/* x ticks about every ten columns, each label with room */
	int xmax = cols / 10 + 1;

	plot_nice_scale(lo, hi, xmax, xs);
	while (xmax > 2 && (plot_label_width(xs) + 2) * xs->n > cols)
		plot_nice_scale(lo, hi, --xmax, xs);
	if (whole)
		plot_scale_whole(xs);
}

void
plot_centred(plot_sbuf *b, const char *text, int width)
{
	int len = (int)strlen(text);

	plot_sb_spaces(b, len < width ? (width - len) / 2 : 0);
	plot_sb_str(b, text);
	plot_sb_str(b, "\n");
}

char *
plot_render_text(const plot_fig *f, const plot_text_opts *o, char *err,
                 size_t errlen)
{
	plot_layout L;
	plot_canvas c;
	plot_sbuf b = { 0 };
	double lo, hi;
	char left[80], right[80], *text, *evrow = NULL;
	int legend;

	if (o->width < PLOT_MIN_WIDTH || o->height < PLOT_MIN_HEIGHT) {
		snprintf(err, errlen, "a plot needs at least %d x %d characters",
		         PLOT_MIN_WIDTH, PLOT_MIN_HEIGHT);
		return NULL;
	}
	if (f->map != NULL)
		return plot_render_map(f, o, err, errlen);
	if (f->ncat > 0)
		return plot_render_bars(f, o, err, errlen);
	memset(&L, 0, sizeof L);
	L.utf8 = o->utf8;
	L.colour = o->colour;
	L.width = o->width;
	if (plot_points(f) == 0 || plot_range(f, -1, &lo, &hi) != 0) {
		snprintf(err, errlen, "nothing to plot: no point in any series");
		return NULL;
	}
	L.ev_legend = 1;
	legend = plot_legend(NULL, f, &L);
	/* title, units, x axis, tick labels, x name, the legend; a small
	 * picture keeps the events' letters on the axis, unnamed */
	if (o->height - 5 - legend < 4 && f->nevent > 0) {
		L.ev_legend = 0;
		legend = plot_legend(NULL, f, &L);
	}
	L.rows = o->height - 5 - legend;
	if (L.rows < 4) {
		snprintf(err, errlen, "a plot of %d series needs more than %d "
		         "lines", f->nseries, o->height);
		return NULL;
	}
	L.right = plot_uses_right(f);
	for (int a = 0; a <= L.right; a++) {
		if (plot_range(f, a, &lo, &hi) != 0)
			lo = 0.0, hi = 1.0;
		plot_nice_scale(lo, hi, L.rows / 2 + 1 < 9 ? L.rows / 2 + 1 : 9,
		                &L.ys[a]);
		if (f->y[a].whole)
			plot_scale_whole(&L.ys[a]);
	}
	L.lw = plot_label_width(&L.ys[0]);
	L.rw = L.right ? plot_label_width(&L.ys[1]) : 0;
	L.cols = o->width - L.lw - 1 - (L.right ? L.rw + 1 : 0);
	plot_range(f, -1, &lo, &hi);
	plot_x_scale(lo, hi, L.cols, f->x.whole, &L.xs);
	if (plot_canvas_init(&c, L.cols, L.rows, L.utf8) != 0) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	plot_draw(&c, f, &L);
	if (f->nevent > 0 && (evrow = malloc((size_t)c.w)) != NULL) {
		plot_event_row(evrow, f, &L, &c);
		L.evrow = evrow;
	}
	plot_centred(&b, f->title, o->width);
	plot_axis_text(&f->y[0], left, sizeof left);
	right[0] = '\0';
	if (L.right)
		plot_axis_text(&f->y[1], right, sizeof right);
	plot_sb_str(&b, left);
	if (L.right) {
		int gap = o->width - (int)strlen(left) - (int)strlen(right);
		plot_sb_spaces(&b, gap > 1 ? gap : 1);
		plot_sb_str(&b, right);
	}
	plot_sb_str(&b, "\n");
	plot_rows(&b, &c, &L);
	plot_x_axis(&b, &c, &L);
	plot_axis_text(&f->x, left, sizeof left);
	plot_centred(&b, left, o->width);
	plot_legend(&b, f, &L);
	plot_canvas_free(&c);
	free(evrow);
	if ((text = plot_sb_finish(&b)) == NULL)
		snprintf(err, errlen, "out of memory");
	return text;
}
