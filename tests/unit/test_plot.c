/*
 * test_plot.c - the plotting library on known data: nice ticks and
 * ranges, the dots of a known line, braille characters, the ASCII
 * picture's axes, ticks and legend, and the SVG's structure (well-formed
 * nesting, one polyline per line series with its points); a bar chart's
 * rows, bars, centre line and rects.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/plot.h"
#include "plot/style.h"

static void
test_nice_scale(void **state)
{
	plot_scale s;
	char buf[32];

	(void)state;
	plot_nice_scale(0.0, 97.3, 6, &s);
	/* 0 .. 100 in steps of 20: six ticks */
	assert_true(s.lo == 0.0 && s.hi == 100.0 && s.step == 20.0);
	assert_int_equal(s.n, 6);
	assert_true(s.tick[3] == 60.0);
	plot_nice_scale(2.3, 24.9, 6, &s);
	assert_true(s.lo == 0.0 && s.hi == 25.0 && s.step == 5.0);
	plot_nice_scale(0.12, 0.87, 6, &s);
	assert_true(fabs(s.step - 0.2) < 1e-12);
	assert_true(fabs(s.lo - 0.0) < 1e-12 && fabs(s.hi - 1.0) < 1e-12);
	plot_tick_label(s.tick[2], s.step, buf, sizeof buf);
	assert_string_equal(buf, "0.4");
	/* a negative range, and a flat one widened around its value */
	plot_nice_scale(-13.0, -2.0, 5, &s);
	assert_true(s.lo == -15.0 && s.hi == 0.0 && s.step == 5.0);
	plot_tick_label(s.tick[0], s.step, buf, sizeof buf);
	assert_string_equal(buf, "-15");
	plot_nice_scale(24.9, 24.9, 5, &s);
	assert_true(s.lo < 24.9 && s.hi > 24.9 && s.n >= 2 && s.n <= 5);
	/* never more ticks than asked, whatever the range */
	for (double hi = 0.7; hi < 5000.0; hi *= 1.37) {
		plot_nice_scale(0.0, hi, 4, &s);
		assert_true(s.n <= 4 && s.n >= 2);
		assert_true(s.lo <= 0.0 && s.hi >= hi);
	}
	plot_tick_label(0.25, 0.25, buf, sizeof buf);
	assert_string_equal(buf, "0.25");
	/* counts: starts 1 to 3 tick at 1, 2, 3, not 1.5 */
	plot_nice_scale(1.0, 3.0, 5, &s);
	assert_true(s.step == 0.5);
	plot_scale_whole(&s);
	assert_true(s.step == 1.0 && s.lo == 0.5 && s.hi == 3.5);
	assert_true(s.tick[0] == 1.0);
	assert_int_equal(s.n, 3);
	assert_true(s.tick[2] == 3.0);
}

static void
test_range_and_points(void **state)
{
	plot_fig f;
	double lo, hi;
	int a, b;

	(void)state;
	plot_init(&f, "t");
	assert_int_equal(plot_range(&f, -1, &lo, &hi), -1);
	a = plot_add_series(&f, "speed (rpm)", 0, PLOT_LINE);
	b = plot_add_series(&f, "bottle (bar)", 1, PLOT_LINE);
	for (int i = 0; i <= 200; i++) {
		assert_int_equal(plot_add_point(&f, a, i * 0.01, i * 0.5), 0);
		assert_int_equal(plot_add_point(&f, b, i * 0.01, 25.0 - i * 0.05),
		                 0);
	}
	assert_int_equal(plot_add_point(&f, a, 1.0, NAN), 0);   /* left out */
	assert_int_equal(plot_add_point(&f, 5, 1.0, 1.0), -1);
	assert_int_equal(f.nseries, 2);
	assert_int_equal(plot_points(&f), 402);
	assert_int_equal(plot_range(&f, -1, &lo, &hi), 0);
	assert_true(lo == 0.0 && fabs(hi - 2.0) < 1e-12);
	assert_int_equal(plot_range(&f, 0, &lo, &hi), 0);
	assert_true(lo == 0.0 && hi == 100.0);
	assert_int_equal(plot_range(&f, 1, &lo, &hi), 0);
	assert_true(fabs(lo - 15.0) < 1e-12 && hi == 25.0);
	assert_int_equal(plot_uses_right(&f), 1);
	for (int i = 2; i < PLOT_MAX_SERIES; i++)
		assert_true(plot_add_series(&f, "x", 0, PLOT_LINE) == i);
	assert_int_equal(plot_add_series(&f, "one too many", 0, PLOT_LINE), -1);
	plot_free(&f);
}

/* The dots of a known line: a diagonal hits one dot per column, a
 * shallow line steps down once per two columns. */
static void
test_canvas_line(void **state)
{
	plot_canvas c;
	char ch[4];
	int n = 0;

	(void)state;
	assert_int_equal(plot_canvas_init(&c, 4, 2, 1), 0);
	assert_int_equal(c.dw, 8);
	assert_int_equal(c.dh, 8);
	plot_canvas_line(&c, 0, 0, 7, 7, 0, '*', 0xffu, NULL);
	for (int y = 0; y < 8; y++)
		for (int x = 0; x < 8; x++) {
			n += plot_canvas_get(&c, x, y);
			if (x == y)
				assert_true(plot_canvas_get(&c, x, y));
		}
	assert_int_equal(n, 8);
	/* cell (0,0) holds dots (0,0) and (1,1): dots 1 and 5 */
	assert_int_equal(c.bits[0], 0x01 | 0x10);
	plot_braille_char(c.bits[0], ch);
	assert_string_equal(ch, "\u2811");
	plot_braille_char(0, ch);
	assert_string_equal(ch, "\u2800");
	plot_braille_char(0xff, ch);
	assert_string_equal(ch, "\u28ff");
	plot_canvas_free(&c);

	assert_int_equal(plot_canvas_init(&c, 8, 4, 0), 0);
	plot_canvas_line(&c, 0, 0, 7, 3, 1, '+', 0xffu, NULL);
	n = 0;
	for (int y = 0; y < 4; y++)
		for (int x = 0; x < 8; x++)
			n += plot_canvas_get(&c, x, y);
	assert_int_equal(n, 8);
	assert_true(plot_canvas_get(&c, 0, 0) && plot_canvas_get(&c, 7, 3));
	assert_int_equal(c.ascii[0], '+');
	assert_int_equal(c.owner[0], 1);
	/* a dashed line leaves gaps: 0x0f is four on, four off */
	plot_canvas_free(&c);
	assert_int_equal(plot_canvas_init(&c, 8, 1, 0), 0);
	plot_canvas_line(&c, 0, 0, 7, 0, 0, '*', 0x0fu, NULL);
	assert_true(plot_canvas_get(&c, 3, 0) && !plot_canvas_get(&c, 4, 0));
	assert_true(!plot_canvas_get(&c, 7, 0));
	plot_canvas_free(&c);
}

static int
count(const char *hay, const char *needle)
{
	int n = 0;

	for (const char *p = hay; (p = strstr(p, needle)) != NULL; p++)
		n++;
	return n;
}

static void
fill_two(plot_fig *f)
{
	int a, b;

	plot_init(f, "speed & bottle, start 1");
	plot_set_axis(&f->x, "time", "s");
	plot_set_axis(&f->y[0], "speed", "rpm");
	plot_set_axis(&f->y[1], "bottle", "bar");
	a = plot_add_series(f, "speed (rpm)", 0, PLOT_LINE);
	b = plot_add_series(f, "bottle (bar)", 1, PLOT_LINE);
	for (int i = 0; i <= 50; i++) {
		plot_add_point(f, a, i * 0.1, 100.0 * (1 - exp(-i * 0.1)));
		plot_add_point(f, b, i * 0.1, 24.9 - 0.2 * i);
	}
}

static void
test_ascii_picture(void **state)
{
	plot_text_opts o = { 80, 24, 0, 0 };
	plot_fig f;
	char err[128], *t, *line;
	int lines = 0;

	(void)state;
	fill_two(&f);
	t = plot_render_text(&f, &o, err, sizeof err);
	assert_non_null(t);
	/* 24 lines of at most 80 characters, all ASCII */
	for (line = t; *line; line = strchr(line, '\n') + 1) {
		int len = (int)(strchr(line, '\n') - line);
		assert_true(len <= 80);
		lines++;
	}
	assert_int_equal(lines, 24);
	for (const char *p = t; *p; p++)
		assert_true((unsigned char)*p < 128);
	assert_non_null(strstr(t, "speed & bottle, start 1"));
	assert_non_null(strstr(t, "speed (rpm)"));
	assert_non_null(strstr(t, "bottle (bar)"));
	assert_non_null(strstr(t, "time (s)"));
	/* the left axis 0..100 rpm, the right 14..26 bar, x 0..5 s */
	assert_non_null(strstr(t, "100+"));
	assert_non_null(strstr(t, "\n  0+"));
	assert_non_null(strstr(t, "+26\n"));
	assert_non_null(strstr(t, "**** speed (rpm)  ++++ bottle (bar)"));
	assert_true(count(t, "*") > 40 && count(t, "+") > 40);
	free(t);
	/* too small is a clear error */
	o.width = 10;
	assert_null(plot_render_text(&f, &o, err, sizeof err));
	assert_non_null(strstr(err, "at least"));
	plot_free(&f);
}

static void
test_braille_picture(void **state)
{
	plot_text_opts o = { 60, 16, 1, 1 };
	plot_fig f;
	char err[128], *t;

	(void)state;
	fill_two(&f);
	t = plot_render_text(&f, &o, err, sizeof err);
	assert_non_null(t);
	assert_non_null(strstr(t, "\u2502"));            /* box axis */
	assert_true(count(t, "\xe2\xa0") + count(t, "\xe2\xa1") +
	            count(t, "\xe2\xa2") + count(t, "\xe2\xa3") > 40);
	/* coloured: blue for the first series, orange (yellow) for the
	 * second; red and green are the outcomes' alone */
	assert_non_null(strstr(t, "\033[34m"));
	assert_non_null(strstr(t, "\033[33m"));
	assert_null(strstr(t, "\033[31m"));
	assert_null(strstr(t, "\033[32m"));
	free(t);
	o.colour = 0;
	t = plot_render_text(&f, &o, err, sizeof err);
	assert_null(strstr(t, "\033["));
	/* the faint grid: the one-dot cell (U+2802) down the x ticks and
	 * along the y ticks, in braille only */
	assert_true(count(t, "\u2802") > 20);
	free(t);
	o.utf8 = 0;
	t = plot_render_text(&f, &o, err, sizeof err);
	assert_non_null(t);
	assert_null(strstr(t, "\u2802"));
	free(t);
	plot_free(&f);
}

/* The SVG: elements nest and close (a small checker of tags), one
 * polyline per line series holding its points, marks as circles. */
static int
svg_balanced(const char *s)
{
	char stack[64][32];
	int depth = 0;

	while ((s = strchr(s, '<')) != NULL) {
		const char *end = strchr(s, '>');
		char name[32];
		int close = s[1] == '/', n = 0;

		if (end == NULL)
			return 0;
		if (s[1] == '?' || s[1] == '!') {
			s = end + 1;
			continue;
		}
		for (const char *p = s + 1 + close; *p && !strchr(" />\n", *p) &&
		     n < 31; p++)
			name[n++] = *p;
		name[n] = '\0';
		if (close) {
			if (depth == 0 || strcmp(stack[depth - 1], name) != 0)
				return 0;
			depth--;
		} else if (end[-1] != '/') {
			if (depth == 64)
				return 0;
			strcpy(stack[depth++], name);
		}
		/* no raw & or < in text or attributes */
		for (const char *p = s + 1; p < end; p++)
			if (*p == '<')
				return 0;
		s = end + 1;
	}
	return depth == 0;
}

static void
test_svg(void **state)
{
	plot_fig f;
	char *buf = NULL, *p;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);
	int k, pts = 0;

	(void)state;
	fill_two(&f);
	k = plot_add_series(&f, "failed <start>", 0, PLOT_MARKS);
	plot_add_point(&f, k, 2.0, 50.0);
	plot_add_point(&f, k, 3.0, 60.0);
	assert_non_null(fp);
	assert_int_equal(plot_write_svg(fp, &f, 800, 500), 0);
	fclose(fp);
	assert_true(svg_balanced(buf));
	assert_int_equal(count(buf, "<polyline"), 2);
	assert_int_equal(count(buf, "<g class=\"series\""), 3);
	assert_non_null(strstr(buf, "failed &lt;start&gt;"));
	assert_non_null(strstr(buf, "<title>speed &amp; bottle, start 1"));
	assert_non_null(strstr(buf, "time (s)"));
	/* each polyline holds 51 points */
	for (p = strstr(buf, "<polyline"); p; p = strstr(p + 1, "<polyline")) {
		const char *q = strstr(p, "points=\"") + 8;
		int n = 1;

		for (; *q != '"'; q++)
			n += *q == ' ';
		assert_int_equal(n, 51);
		pts += n;
	}
	assert_int_equal(pts, 102);
	/* one marker in the legend, two in the series */
	assert_int_equal(count(buf, "<circle"), 3);
	free(buf);
	plot_free(&f);
}

/* A tornado of three parameters about a centre of 10: the first row's
 * runs on either side, the second's reversed, the third's both above. */
static void
fill_bars(plot_fig *f)
{
	int lo, hi;

	plot_init(f, "sensitivity: air");
	plot_set_axis(&f->x, "air_used_kg", "kg");
	f->centre = 10.0;
	snprintf(f->centre_name, sizeof f->centre_name, "as set 10 kg");
	plot_add_cat(f, "engine.inertia");
	plot_add_cat(f, "tank.temperature");
	plot_add_cat(f, "pipe.length");
	lo = plot_add_series(f, "-10 %", 0, PLOT_BARS);
	hi = plot_add_series(f, "+10 %", 0, PLOT_BARS);
	f->s[lo].mark = '-';
	f->s[hi].mark = '+';
	plot_add_point(f, lo, 6.0, 0);
	plot_add_point(f, hi, 14.0, 0);
	plot_add_point(f, lo, 12.0, 1);
	plot_add_point(f, hi, 8.0, 1);
	plot_add_point(f, lo, 13.0, 2);
	plot_add_point(f, hi, 11.0, 2);
	plot_add_point(f, hi, NAN, 2);    /* a run that did not reach it */
}

/* The line of t that begins with prefix, as far as its newline. */
static const char *
line_of(const char *t, const char *prefix, char *buf, size_t len)
{
	for (const char *l = t; *l; l = strchr(l, '\n') + 1)
		if (strncmp(l, prefix, strlen(prefix)) == 0) {
			snprintf(buf, len, "%.*s", (int)(strchr(l, '\n') - l), l);
			return buf;
		}
	return NULL;
}

static void
test_bars(void **state)
{
	plot_text_opts o = { 80, 23, 0, 0 };
	plot_fig f;
	char err[128], row[256], *t;
	const char *bar;
	double lo, hi;
	int lines = 0;

	(void)state;
	fill_bars(&f);
	assert_int_equal(f.ncat, 3);
	assert_int_equal(plot_points(&f), 6);
	/* the bars span 6 .. 14, the centre inside */
	assert_int_equal(plot_bar_range(&f, &lo, &hi), 0);
	assert_true(lo == 6.0 && hi == 14.0);
	f.centre = 20.0;
	assert_int_equal(plot_bar_range(&f, &lo, &hi), 0);
	assert_true(lo == 6.0 && hi == 20.0);
	f.centre = 10.0;

	t = plot_render_text(&f, &o, err, sizeof err);
	assert_non_null(t);
	for (const char *l = t; *l; l = strchr(l, '\n') + 1) {
		assert_true(strchr(l, '\n') - l <= 80);
		lines++;
	}
	/* title, three rows and two blank ones between, axis, ticks, name,
	 * legend: no taller than it needs */
	assert_int_equal(lines, 10);
	assert_non_null(strstr(t, "air_used_kg (kg)"));
	assert_non_null(strstr(t, "---- -10 %  ++++ +10 %  | as set 10 kg"));
	/* row 1: lowered to the left of the centre, raised to the right,
	 * as long as each other */
	assert_non_null(line_of(t, "engine.inertia", row, sizeof row));
	bar = strchr(strchr(row, '|') + 1, '|');   /* past the axis */
	assert_non_null(bar);
	assert_true(abs(count(row, "-") - count(row, "+")) <= 1);
	assert_true(count(row, "-") > 20);
	assert_true(strrchr(row, '-') < bar && strchr(bar, '+') > bar);
	/* row 2 the other way about, as long as each other */
	assert_non_null(line_of(t, "tank.temperature", row, sizeof row));
	bar = strchr(strchr(row, '|') + 1, '|');   /* past the axis */
	assert_true(strchr(row, '+') < bar);
	assert_true(abs(count(row, "+") - count(row, "-")) <= 1);
	assert_true(strchr(bar, '-') > bar);
	/* row 3: both above, the shorter run shared ('*'), the longer
	 * beyond it; its missing point draws nothing */
	assert_non_null(line_of(t, "pipe.length", row, sizeof row));
	bar = strchr(strchr(row, '|') + 1, '|');   /* past the axis */
	assert_non_null(strstr(bar, "|***"));
	assert_null(strchr(bar, '+'));
	assert_true(count(bar, "-") > 0 && strrchr(bar, '*') < strchr(bar, '-'));
	/* the x axis: the centre line's foot among the ticks */
	assert_non_null(strstr(t, "+----"));
	free(t);

	/* UTF-8: upper half blocks for the first series, lower for the
	 * second, full where both; colour per series */
	o.utf8 = 1;
	o.colour = 1;
	t = plot_render_text(&f, &o, err, sizeof err);
	assert_non_null(t);
	assert_true(count(t, "\u2580") > 4 && count(t, "\u2584") > 4);
	/* the centre line's foot on the axis, a tick there or not */
	assert_true(strstr(t, "\u2534") != NULL || strstr(t, "\u253c") != NULL);
	assert_non_null(strstr(t, "\033[34m"));
	free(t);
	o.colour = 0;
	t = plot_render_text(&f, &o, err, sizeof err);
	assert_true(count(t, "\u2588") > 0);
	assert_null(strstr(t, "\033["));
	free(t);

	/* the least height: no blank rows between the categories */
	o.height = 10;
	t = plot_render_text(&f, &o, err, sizeof err);
	assert_non_null(t);
	assert_int_equal(count(t, "\n"), 10);
	free(t);
	o.height = 9;
	assert_null(plot_render_text(&f, &o, err, sizeof err));
	assert_non_null(strstr(err, "at least"));
	/* too short for its rows: a clear error naming the height */
	for (int i = 0; i < 5; i++)
		plot_add_cat(&f, "friction.static");
	o.height = 12;
	assert_null(plot_render_text(&f, &o, err, sizeof err));
	assert_non_null(strstr(err, "8 rows needs 13 lines; --height 13"));
	plot_free(&f);
}

static void
test_bars_svg(void **state)
{
	plot_fig f;
	char *buf = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);

	(void)state;
	fill_bars(&f);
	assert_non_null(fp);
	assert_int_equal(plot_write_svg(fp, &f, 800, 500), 0);
	fclose(fp);
	assert_true(svg_balanced(buf));
	/* the background, the frame, a rect per bar, a swatch per series */
	assert_int_equal(count(buf, "<rect"), 2 + 6 + 2);
	assert_int_equal(count(buf, "<polyline"), 0);
	assert_int_equal(count(buf, "<g class=\"series\""), 2);
	assert_int_equal(count(buf, "data-points=\"3\""), 2);
	assert_non_null(strstr(buf, ">engine.inertia</text>"));
	assert_non_null(strstr(buf, ">as set 10 kg</text>"));
	assert_non_null(strstr(buf, ">air_used_kg (kg)</text>"));
	assert_non_null(strstr(buf, "<line class=\"centre\""));
	free(buf);
	plot_free(&f);
}

/* The outcomes look alike in every figure: a failure series is red
 * crosses (and its legend entry), a success green; no ordinary series
 * is red, green or crossed, so none reads as an outcome. */
static void
test_outcome_style(void **state)
{
	plot_fig f;
	char *buf = NULL;
	size_t len = 0;
	FILE *fp;
	int a, b, ok, bad;

	(void)state;
	plot_init(&f, "outcomes");
	a = plot_add_series(&f, "group a", 0, PLOT_MARKS);
	b = plot_add_series(&f, "group b", 0, PLOT_MARKS);
	ok = plot_add_series(&f, "start succeeded", 0, PLOT_MARKS);
	bad = plot_add_series(&f, "start failed", 0, PLOT_LINE);
	plot_series_outcome(&f, ok, PLOT_OUT_SUCCESS);
	plot_series_outcome(&f, bad, PLOT_OUT_FAILURE);
	/* a failure is marks whatever it was made as, its mark X */
	assert_int_equal(f.s[bad].style, PLOT_MARKS);
	assert_int_equal(f.s[bad].mark, 'X');
	assert_int_equal(f.s[ok].pal, PLOT_PAL_SUCCESS);
	for (int k = 0; k < 4; k++)
		assert_int_equal(plot_add_point(&f, k, k, k), 0);
	fp = open_memstream(&buf, &len);
	assert_int_equal(plot_write_svg(fp, &f, 800, 500), 0);
	fclose(fp);
	/* one series group marked failure, one success */
	assert_int_equal(count(buf, "data-outcome=\"failure\""), 1);
	assert_int_equal(count(buf, "data-outcome=\"success\""), 1);
	assert_non_null(strstr(buf, "class=\"entry failure\""));
	/* crosses: the failure's mark and its legend's, in red */
	assert_int_equal(count(buf, "l8 8m0 -8l-8 8\" stroke=\"#d62728\""), 2);
	assert_int_equal(count(buf, "l8 8m0 -8l-8 8"), 2);
	assert_int_equal(count(buf, "fill=\"#2ca02c\""), 2);
	for (int k = 0; k < PLOT_NCOLOURS; k++) {
		assert_string_not_equal(plot_style_svg_colour(k), "#d62728");
		assert_string_not_equal(plot_style_svg_colour(k), "#2ca02c");
		assert_true(plot_style_ansi(k) != 31 && plot_style_ansi(k) != 32);
	}
	free(buf);
	plot_free(&f);
	(void)a;
	(void)b;
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nice_scale),
		cmocka_unit_test(test_range_and_points),
		cmocka_unit_test(test_canvas_line),
		cmocka_unit_test(test_ascii_picture),
		cmocka_unit_test(test_braille_picture),
		cmocka_unit_test(test_svg),
		cmocka_unit_test(test_bars),
		cmocka_unit_test(test_bars_svg),
		cmocka_unit_test(test_outcome_style),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
