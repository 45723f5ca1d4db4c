/*
 * test_plot_cli.c - the figures `plot' builds from a session's data:
 * series, points and ranges of the last start's trace, compare,
 * campaign, sweep, sensitivity and size, checked against the session's
 * own numbers; and the clear error when there is nothing yet.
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

#include "cli/cmd.h"
#include "cli/ctx.h"
#include "cli/plot-cmd.h"
#include "cli/plot-store.h"
#include "cli/script.h"

static cmd_ctx ctx;

static int
setup(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *null = fopen("/dev/null", "w");

	(void)state;
	if (sc == NULL || null == NULL)
		return -1;
	ctx_init(&ctx, sc, null, null);
	return 0;
}

static int
teardown(void **state)
{
	FILE *out = ctx.io.out;

	(void)state;
	ctx_free(&ctx);
	fclose(out);
	return 0;
}

/* Build `line' (words split at blanks) into f. */
static int
build(const char *line, plot_fig *f)
{
	char buf[256], *argv[16], *save = NULL;
	int argc = 0;
	plot_req o;

	snprintf(buf, sizeof buf, "%s", line);
	for (char *w = strtok_r(buf, " ", &save); w && argc < 16;
	     w = strtok_r(NULL, " ", &save))
		argv[argc++] = w;
	return plot_build(&ctx, argc, argv, &o, f);
}

static int
count(const char *hay, const char *needle)
{
	int n = 0;

	for (const char *p = hay; (p = strstr(p, needle)) != NULL; p++)
		n++;
	return n;
}

/* The SVG of f: its polylines, circles (ok marks and the legend's) and
 * the points of every polyline together. */
static void
svg_counts(const plot_fig *f, int *lines, int *circles, int *points)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);

	assert_non_null(fp);
	assert_int_equal(plot_write_svg(fp, f, 800, 500), 0);
	fclose(fp);
	assert_non_null(strstr(buf, "</svg>\n"));
	*lines = count(buf, "<polyline");
	*circles = count(buf, "<circle");
	*points = 0;
	for (const char *p = strstr(buf, "<polyline"); p != NULL;
	     p = strstr(p + 1, "<polyline")) {
		const char *q = strstr(p, "points=\"") + 8;

		for (*points += 1; *q != '"'; q++)
			*points += *q == ' ';
	}
	free(buf);
}

static void
run(const char *cmds)
{
	assert_int_equal(script_run_string(&ctx, cmds, "test"), CMD_OK);
}

static void
test_nothing_yet(void **state)
{
	plot_fig f;

	(void)state;
	assert_int_equal(build("plot speed", &f), CMD_ERROR);
	assert_int_equal(build("plot compare", &f), CMD_ERROR);
	assert_int_equal(build("plot campaign", &f), CMD_ERROR);
	assert_int_equal(build("plot sweep air_used_kg", &f), CMD_ERROR);
	assert_int_equal(build("plot sensitivity", &f), CMD_ERROR);
	assert_int_equal(build("plot size", &f), CMD_ERROR);
	assert_int_equal(f.nseries, 0);
}

static void
test_trace(void **state)
{
	plot_fig f;
	as_sample now;
	double lo, hi;

	(void)state;
	run("start\nrun\n");
	as_sim_sample(ctx.ses.sim, &now);
	assert_int_equal(build("plot speed,bottle", &f), CMD_OK);
	assert_int_equal(f.nseries, 2);
	assert_string_equal(f.s[0].name, "speed (rpm)");
	assert_int_equal(f.s[0].axis, 0);
	assert_int_equal(f.s[1].axis, 1);
	assert_string_equal(f.y[1].unit, "bar");
	/* a sample every 10 ms from the button to where the run stopped */
	assert_int_equal(f.s[0].n, f.s[1].n);
	assert_true(fabs(f.s[0].n - (now.t / 0.01 + 1)) <= 2);
	assert_int_equal(plot_range(&f, -1, &lo, &hi), 0);
	assert_true(lo == 0.0 && fabs(hi - now.t) < 0.011);
	/* the bottle from full to where the start left it */
	assert_int_equal(plot_range(&f, 1, &lo, &hi), 0);
	assert_true(fabs(hi - 24.9) < 1e-9);
	assert_true(fabs(lo - now.p_tank / 1e5) < 0.01);
	/* the speed from rest to the engine running on its own */
	assert_int_equal(plot_range(&f, 0, &lo, &hi), 0);
	assert_true(lo == 0.0 && hi > 170.0 && hi < 260.0);
	plot_free(&f);

	assert_int_equal(build("plot speed --against revs", &f), CMD_OK);
	assert_int_equal(plot_range(&f, -1, &lo, &hi), 0);
	assert_true(fabs(hi - now.purge_revs) < 0.1);
	assert_string_equal(f.x.unit, "rev");
	plot_free(&f);

	/* the title says what is drawn; the dashboard's events are marked
	 * at their times, by its letters */
	assert_int_equal(build("plot speed,bottle", &f), CMD_OK);
	assert_string_equal(f.title, "start 1: speed and bottle against time");
	{
		const char *want = "FGIDS";

		assert_int_equal(f.nevent, 5);
		for (int i = 0; i < 5; i++)
			assert_int_equal(f.event[i].tag, want[i]);
		assert_string_equal(f.event[0].name, "fuel-on");
		assert_true(fabs(f.event[0].x - as_sim_metrics(ctx.ses.sim)->t_fuel_on_s)
		            < 1e-9);
	}
	plot_free(&f);
	/* two quantities of one unit: the axis names both */
	assert_int_equal(build("plot valve,purge", &f), CMD_OK);
	assert_string_equal(f.y[0].label, "valve, purge");
	assert_string_equal(f.y[0].unit, "%");
	plot_free(&f);
	/* on/off has no set point: no empty series, no right axis for it */
	assert_int_equal(build("plot speed,setpoint", &f), CMD_OK);
	assert_int_equal(f.nseries, 1);
	assert_string_equal(f.title, "start 1: speed against time");
	assert_int_equal(plot_uses_right(&f), 0);
	assert_string_equal(f.y[1].unit, "");
	plot_free(&f);

	/* a new start begins its own trace */
	run("stop\nrun\nstart\nrun 1 s\n");
	assert_int_equal(build("plot speed", &f), CMD_OK);
	assert_int_equal(plot_range(&f, -1, &lo, &hi), 0);
	assert_true(lo == 0.0 && fabs(hi - 1.0) < 0.011);
	assert_true(strstr(f.title, "start 2") != NULL);
	plot_free(&f);
}

static void
test_compare(void **state)
{
	plot_fig f;
	const plot_store *ps;

	(void)state;
	run("compare onoff pid\n");
	ps = ctx.plots;
	assert_int_equal(build("plot compare", &f), CMD_OK);
	assert_int_equal(f.nseries, 2);
	assert_string_equal(f.s[0].name, "onoff");
	assert_string_equal(f.s[1].name, "pid");
	for (int m = 0; m < 2; m++) {
		int valid = 0;

		for (int r = 0; r <= ps->nrevs; r++)
			valid += ps->cmp_valid[r * ps->nmodes + m];
		/* a sample every 10 ms, not one a revolution: many more
		 * points than the compare's rows, from the button (x 0) on */
		assert_true(f.s[m].n > 20 * valid);
		assert_true(f.s[m].x[0] == 0.0 && f.s[m].y[0] == 0.0);
		for (int i = 1; i < f.s[m].n; i++)
			assert_true(f.s[m].x[i] >= f.s[m].x[i - 1]);
		/* it ends on the compare's last row (the same start again) */
		{
			const as_sample *r0 = &ps->cmp_rows[m];
			const as_sample *rl = &ps->cmp_rows[(valid - 1) * ps->nmodes + m];

			assert_true(fabs(f.s[m].x[f.s[m].n - 1] - rl->purge_revs) < 1e-4);
			assert_true(r0->purge_revs == 0.0);
		}
	}
	{
		int lines, circles, points;

		svg_counts(&f, &lines, &circles, &points);
		assert_int_equal(lines, 2);
		assert_int_equal(circles, 0);
		assert_int_equal(points, f.s[0].n + f.s[1].n);
	}
	plot_free(&f);
	/* against time the curve passes through every row of the compare
	 * (interpolated between its 10 ms samples) */
	assert_int_equal(build("plot compare speed --against time", &f),
	                 CMD_OK);
	for (int m = 0; m < 2; m++)
		for (int r = 1; r <= ps->nrevs; r++) {
			const as_sample *row = &ps->cmp_rows[r * ps->nmodes + m];
			const plot_series *s = &f.s[m];
			int i = 1;

			if (!ps->cmp_valid[r * ps->nmodes + m])
				continue;
			while (i < s->n - 1 && s->x[i] < row->t)
				i++;
			{
				double a = (row->t - s->x[i - 1]) / (s->x[i] - s->x[i - 1]);
				double y = s->y[i - 1] + a * (s->y[i] - s->y[i - 1]);

				assert_true(fabs(y - row->speed * 60.0 / (2 * M_PI)) < 1.5);
			}
		}
	plot_free(&f);
	assert_int_equal(build("plot compare bottle --against time", &f),
	                 CMD_OK);
	assert_string_equal(f.y[0].unit, "bar");
	assert_true(f.s[0].y[f.s[0].n - 1] < f.s[1].y[f.s[1].n - 1]);
	plot_free(&f);
	/* the title names what the columns are */
	assert_int_equal(build("plot compare", &f), CMD_OK);
	assert_string_equal(f.title, "compare: speed by mode");
	plot_free(&f);
	run("compare tank.volume=0.5,1.0\n");
	assert_int_equal(build("plot compare", &f), CMD_OK);
	assert_string_equal(f.title, "compare: speed by design");
	assert_string_equal(f.s[1].name, "tank.volume=1.0");
	plot_free(&f);
}

static void
test_campaign(void **state)
{
	plot_fig f;
	const plot_store *ps;
	double lo, hi;

	(void)state;
	/* to the first failure, past the low-air interlock's level */
	run("set interlock.low_air off\ncampaign\n");
	ps = ctx.plots;
	assert_int_equal(build("plot campaign", &f), CMD_OK);
	assert_int_equal(f.nseries, 3);
	assert_int_equal(f.s[0].n, ps->camp_n);
	assert_int_equal(f.s[1].n + f.s[2].n, ps->camp_n);
	/* every start but the last succeeded; the last failed */
	assert_int_equal(f.s[2].n, 1);
	assert_true(f.s[2].x[0] == ps->camp_n);
	assert_int_equal(f.s[1].style, PLOT_MARKS);
	/* success and failure in their own colours, the same as a sweep's */
	assert_int_equal(f.s[1].outcome, PLOT_OUT_SUCCESS);
	assert_int_equal(f.s[1].pal, PLOT_PAL_SUCCESS);
	assert_int_equal(f.s[2].outcome, PLOT_OUT_FAILURE);
	assert_int_equal(f.s[2].pal, PLOT_PAL_FAILURE);
	assert_int_equal(plot_range(&f, 0, &lo, &hi), 0);
	assert_true(fabs(hi - 24.9) < 1e-9 && lo > 0.0 && lo < hi);
	assert_int_equal(plot_range(&f, -1, &lo, &hi), 0);
	assert_true(lo == 1.0 && hi == ps->camp_n);
	{
		int lines, circles, points;

		/* the line through every start; a circle per good start and
		 * its legend's (the failed one's a cross) */
		svg_counts(&f, &lines, &circles, &points);
		assert_int_equal(lines, 1);
		assert_int_equal(points, ps->camp_n);
		assert_int_equal(circles, f.s[1].n + 1);
	}
	plot_free(&f);
}

static void
test_sweep(void **state)
{
	plot_fig f;
	double lo, hi;

	(void)state;
	run("sweep tank.pressure=12..30/7 control.mode=onoff,pid --threads 1\n");
	assert_int_equal(build("plot sweep air_used_kg", &f), CMD_OK);
	/* a line per mode through its successful starts, and the two
	 * refused 12 bar starts as the failure's marks */
	assert_int_equal(f.nseries, 3);
	assert_string_equal(f.s[0].name, "control.mode=onoff");
	assert_string_equal(f.s[1].name, "control.mode=pid");
	assert_string_equal(f.s[2].name, "start failed (2 of 14)");
	assert_int_equal(f.s[2].outcome, PLOT_OUT_FAILURE);
	assert_int_equal(f.s[2].style, PLOT_MARKS);
	assert_int_equal(f.s[2].n, 2);
	assert_true(f.s[2].x[0] == 12.0 && f.s[2].x[1] == 12.0);
	assert_string_equal(f.x.label, "tank.pressure");
	assert_string_equal(f.x.unit, "bar");
	for (int k = 0; k < 2; k++) {
		assert_int_equal(f.s[k].n, 6);
		assert_int_equal(f.s[k].style, PLOT_LINE);
		for (int i = 0; i < 6; i++)
			assert_true(fabs(f.s[k].x[i] - (15.0 + 3.0 * i)) < 1e-9);
	}
	assert_int_equal(plot_range(&f, -1, &lo, &hi), 0);
	assert_true(fabs(lo - 12.0) < 1e-9 && fabs(hi - 30.0) < 1e-9);
	plot_free(&f);
	assert_int_equal(build("plot sweep outcome", &f), CMD_ERROR);
	assert_int_equal(build("plot sweep no_such_metric", &f), CMD_ERROR);
	run("sweep tank.pressure=uniform(12,30) --starts 5 --threads 1\n");
	assert_int_equal(build("plot sweep air_used_kg", &f), CMD_OK);
	assert_int_equal(f.nseries, 1);
	assert_int_equal(f.s[0].n, 5);
	assert_int_equal(f.s[0].style, PLOT_MARKS);
	plot_free(&f);
}

/* The tornado: a row per parameter in the study's order (largest swing
 * first), the two runs as bars about the measure as set. */
static void
test_sensitivity(void **state)
{
	plot_fig f;
	const as_sensitivity *s;
	double lo, hi, mlo = INFINITY, mhi = -INFINITY;
	int lines, circles, points;

	(void)state;
	run("sensitivity air_used_kg starter.flow_scale pipe.diameter "
	    "tank.temperature\n");
	s = &ctx.plots->sens;
	assert_int_equal(build("plot sensitivity", &f), CMD_OK);
	assert_int_equal(f.ncat, 3);
	assert_int_equal(f.nseries, 2);
	assert_string_equal(f.s[0].name, "at -10 %");
	assert_string_equal(f.s[1].name, "at +10 %");
	assert_int_equal(f.s[0].style, PLOT_BARS);
	assert_string_equal(f.x.label, "air_used_kg");
	assert_string_equal(f.x.unit, "kg");
	assert_true(f.centre == s->m_base);
	assert_non_null(strstr(f.centre_name, "kg"));
	for (int i = 0; i < 3; i++) {
		double dl = fabs(f.s[0].x[i] - f.centre);
		double dh = fabs(f.s[1].x[i] - f.centre);

		assert_string_equal(f.cat[i], s->row[i].param);
		/* row i's bars on row i, at the measures the runs gave */
		assert_true(f.s[0].y[i] == i && f.s[1].y[i] == i);
		assert_true(f.s[0].x[i] == s->row[i].m_low);
		assert_true(f.s[1].x[i] == s->row[i].m_high);
		assert_true(fmax(dl, dh) == s->row[i].swing);
		/* the largest swing on top */
		if (i > 0)
			assert_true(s->row[i].swing <= s->row[i - 1].swing);
		mlo = fmin(mlo, fmin(f.s[0].x[i], f.s[1].x[i]));
		mhi = fmax(mhi, fmax(f.s[0].x[i], f.s[1].x[i]));
	}
	assert_string_equal(f.cat[0], "starter.flow_scale");
	/* the bars' range: the runs, the measure as set inside it */
	assert_int_equal(plot_bar_range(&f, &lo, &hi), 0);
	assert_true(lo == mlo && hi == mhi);
	assert_true(lo < f.centre && f.centre < hi);
	/* the SVG: the background, the frame, a rect per bar and a legend
	 * swatch per series; no line series */
	svg_counts(&f, &lines, &circles, &points);
	assert_int_equal(lines, 0);
	{
		char *buf = NULL;
		size_t len = 0;
		FILE *fp = open_memstream(&buf, &len);

		assert_int_equal(plot_write_svg(fp, &f, 800, 500), 0);
		fclose(fp);
		assert_int_equal(count(buf, "<rect"), 2 + 6 + 2);
		assert_non_null(strstr(buf, ">starter.flow_scale</text>"));
		free(buf);
	}
	plot_free(&f);
	assert_int_equal(build("plot sensitivity air_used_kg", &f), CMD_ERROR);
	assert_int_equal(build("plot sensitivity --against revs", &f),
	                 CMD_ERROR);

	/* starts: counts, on a whole axis; a row whose runs both give the
	 * measure as set has bars of no length */
	run("sensitivity starts engine.inertia --by 20%\n");
	assert_int_equal(build("plot sensitivity", &f), CMD_OK);
	assert_int_equal(f.ncat, 1);
	assert_true(f.x.whole);
	assert_string_equal(f.x.unit, "");
	assert_string_equal(f.s[0].name, "at -20 %");
	assert_true(f.s[0].x[0] == ctx.plots->sens.row[0].m_low);
	plot_free(&f);
}

/* The size search: a line per mode through the volumes it tried in the
 * order of volume, the starts asked as a level, the chosen volumes on it. */
static void
test_size(void **state)
{
	plot_fig f;
	const plot_store *ps;
	double lo, hi, vlo = INFINITY, vhi = -INFINITY;
	int lines, circles, points;

	(void)state;
	run("size 2 onoff pid --tol 10 l\n");
	ps = ctx.plots;
	assert_int_equal(ps->size_n, 2);
	assert_string_equal(ps->size_mode[0], "onoff");
	assert_int_equal(build("plot size", &f), CMD_OK);
	/* two modes, the level, each mode's chosen volume */
	assert_int_equal(f.nseries, 5);
	assert_string_equal(f.x.label, "tank.volume");
	assert_string_equal(f.x.unit, "m3");
	assert_true(f.y[0].whole);
	for (int m = 0; m < 2; m++) {
		const as_size_result *r = &ps->size_res[m];
		char name[48];

		assert_true(r->found);
		snprintf(name, sizeof name, "%s: %.4f m3", ps->size_mode[m],
		         r->volume);
		assert_string_equal(f.s[m].name, name);
		/* every campaign of the search, ascending in volume, each the
		 * starts it gave, the answer's N and the one below fewer */
		assert_int_equal(f.s[m].n, r->campaigns);
		assert_int_equal(f.s[m].n, r->nprobes);
		for (int i = 0; i < f.s[m].n; i++) {
			if (i > 0)
				assert_true(f.s[m].x[i] > f.s[m].x[i - 1]);
			assert_true(f.s[m].y[i] >= 0 && f.s[m].y[i] <= 2);
			assert_true((f.s[m].y[i] >= 2) == (f.s[m].x[i] >= r->volume));
			vlo = fmin(vlo, f.s[m].x[i]);
			vhi = fmax(vhi, f.s[m].x[i]);
		}
		/* the chosen volume, marked on the level in the mode's colour;
		 * one legend entry says what the mark is */
		assert_true(f.s[3 + m].x[0] == r->volume && f.s[3 + m].y[0] == 2);
		assert_int_equal(f.s[3 + m].pal, f.s[m].pal);
		assert_string_equal(f.s[3 + m].name, m == 0 ? "volume chosen" : "");
	}
	assert_string_equal(f.s[2].name, "2 starts asked");
	assert_int_equal(f.s[2].n, 2);
	assert_true(f.s[2].y[0] == 2 && f.s[2].y[1] == 2);
	assert_int_equal(f.s[3].style, PLOT_MARKS);
	assert_int_equal(f.s[3].n, 1);
	/* the level in a colour of its own */
	assert_true(f.s[2].pal != f.s[0].pal && f.s[2].pal != f.s[1].pal);
	/* x over every volume tried; the level spans it */
	assert_int_equal(plot_range(&f, -1, &lo, &hi), 0);
	assert_true(lo == vlo && hi == vhi);
	assert_true(f.s[2].x[0] == vlo && f.s[2].x[1] == vhi);
	assert_int_equal(plot_range(&f, 0, &lo, &hi), 0);
	assert_true(hi == 2 && lo >= 0);
	/* the SVG: three polylines, a mark per chosen volume (onoff's a
	 * circle, pid's a square) and the one legend entry's circle */
	svg_counts(&f, &lines, &circles, &points);
	assert_int_equal(lines, 3);
	assert_int_equal(points, f.s[0].n + f.s[1].n + 2);
	assert_int_equal(circles, 2);
	plot_free(&f);
	assert_int_equal(build("plot size starts", &f), CMD_ERROR);
	/* seven modes and the level and the marks are more than a plot's
	 * eight series: refused, saying so */
	run("size 1 onoff fixed dual pid pid-aw smc onoff --tol 50 l\n");
	assert_int_equal(ctx.plots->size_n, 7);
	assert_int_equal(build("plot size", &f), CMD_ERROR);
	assert_int_equal(f.nseries, 0);
}

/* The histogram and the CDF of a Monte Carlo's metric, over its
 * successful starts, checked against the sweep's own rows. */
static void
test_hist(void **state)
{
	plot_fig f;
	const plot_store *ps;
	int col = -1;
	long ok = 0;
	double sum = 0.0, lo = INFINITY, hi = -INFINITY;

	(void)state;
	run("sweep engine.crank_angle=uniform(0,720) tank.pressure=normal(15.5,1) "
	    "--starts 60 --seed 3 --threads 1\n");
	ps = ctx.plots;
	for (int c = 0; c < ps->sw_cols; c++)
		if (strcmp(ps->sw_name[c], "air_used_kg") == 0)
			col = c;
	assert_true(col >= 0);
	for (long r = 0; r < ps->sw_rows; r++)
		if (ps->sw_ok[r]) {
			double v = ps->sw_val[r * ps->sw_cols + col];

			ok++;
			lo = fmin(lo, v);
			hi = fmax(hi, v);
		}
	/* some of these low-pressure starts fail: the test needs both */
	assert_true(ok > 0 && ok < ps->sw_rows);
	assert_int_equal(build("plot hist air_used_kg", &f), CMD_OK);
	assert_int_equal(f.s[0].fill, 1);
	assert_true(f.y[0].whole);
	/* the outline: up, across and down each bin; the counts add up to
	 * the successful starts, every value inside the bins */
	for (int i = 1; i + 1 < f.s[0].n; i += 2) {
		assert_true(f.s[0].x[i] == f.s[0].x[i - 1]);
		assert_true(f.s[0].y[i] == f.s[0].y[i + 1]);
		sum += f.s[0].y[i];
	}
	assert_true(sum == (double)ok);
	assert_true(f.s[0].x[0] <= lo && f.s[0].x[f.s[0].n - 1] >= hi);
	assert_true(f.s[0].y[0] == 0.0 && f.s[0].y[f.s[0].n - 1] == 0.0);
	/* the failures counted in the legend, with no value */
	assert_int_equal(f.nseries, 2);
	assert_int_equal(f.s[1].outcome, PLOT_OUT_FAILURE);
	assert_true(strstr(f.s[1].name, "start failed") != NULL);
	plot_free(&f);

	assert_int_equal(build("plot cdf air_used_kg", &f), CMD_OK);
	/* a step per value (two points), the ties one step */
	assert_true(f.s[0].n <= 2 * (int)ok && f.s[0].n > (int)ok);
	assert_true(f.s[0].n % 2 == 0);
	for (int i = 1; i < f.s[0].n; i += 2) {
		long at_or_below = 0;

		for (long r = 0; r < ps->sw_rows; r++)
			at_or_below += ps->sw_ok[r] &&
			               ps->sw_val[r * ps->sw_cols + col] <= f.s[0].x[i];
		assert_true(fabs(f.s[0].y[i] - (double)at_or_below / ok) < 1e-12);
	}
	assert_true(f.s[0].x[0] == lo && f.s[0].y[0] == 0.0);
	assert_true(f.s[0].x[f.s[0].n - 1] == hi && f.s[0].y[f.s[0].n - 1] == 1.0);
	for (int i = 1; i < f.s[0].n; i++)
		assert_true(f.s[0].x[i] >= f.s[0].x[i - 1] &&
		            f.s[0].y[i] >= f.s[0].y[i - 1]);
	plot_free(&f);
	assert_int_equal(build("plot hist outcome", &f), CMD_ERROR);
	assert_int_equal(build("plot cdf", &f), CMD_ERROR);
}

/* A sweep over modes alone: a bar per mode at its start's value. */
static void
test_sweep_bars(void **state)
{
	plot_fig f;
	const plot_store *ps;

	(void)state;
	run("sweep control.mode=onoff,pid,fixed --threads 1\n");
	ps = ctx.plots;
	assert_int_equal(build("plot sweep air_used_kg", &f), CMD_OK);
	assert_int_equal(f.ncat, 3);
	assert_string_equal(f.cat[1], "control.mode=pid");
	assert_int_equal(f.s[0].style, PLOT_BARS);
	assert_true(f.centre == 0.0);
	for (int i = 0; i < 3; i++) {
		int col = -1;

		for (int c = 0; c < ps->sw_cols; c++)
			if (strcmp(ps->sw_name[c], "air_used_kg") == 0)
				col = c;
		assert_true(f.s[0].y[i] == i);
		assert_true(fabs(f.s[0].x[i] - ps->sw_val[i * ps->sw_cols + col]) <
		            1e-12);
	}
	plot_free(&f);
}

/* The README's three-parameter Monte Carlo: too many groups for a line
 * each, so its points are coloured by the next numeric parameter, in
 * bins of its range, the failures apart. */
static void
test_sweep_coloured(void **state)
{
	plot_fig f;
	const plot_store *ps;
	long n = 0;

	(void)state;
	run("sweep engine.crank_angle=uniform(0,720) tank.pressure=normal(25,1) "
	    "friction.static_scale=normal(1,0.1) --starts 40 --seed 42 "
	    "--threads 1\n");
	ps = ctx.plots;
	assert_int_equal(build("plot sweep air_used_kg", &f), CMD_OK);
	assert_string_equal(f.x.label, "engine.crank_angle");
	assert_true(strstr(f.title, "coloured by tank.pressure") != NULL);
	for (int k = 0; k < f.nseries; k++) {
		assert_int_equal(f.s[k].style, PLOT_MARKS);
		if (f.s[k].outcome != PLOT_OUT_FAILURE) {
			char want[8];

			assert_int_equal(f.s[k].mark, '0' + k);
			assert_true(strncmp(f.s[k].name, "tank.pressure ", 14) == 0);
			/* the bins in order along one ramp, low to high */
			plot_map_colour((double)k / 5, want);
			assert_string_equal(f.s[k].colour, want);
		}
		n += f.s[k].n;
	}
	assert_true(f.nseries >= 2 && f.nseries <= 7);
	assert_int_equal(n, ps->sw_rows);
	plot_free(&f);
}

/* A map over two grid parameters: a cell per pair, the start's value
 * in it, the refused 12 bar starts as failed cells with no value. */
static void
test_map(void **state)
{
	plot_fig f;
	const plot_store *ps;
	const plot_map *m;
	int col = -1;

	(void)state;
	run("sweep tank.pressure=12..30/4 tank.volume=0.5..2/3 --threads 1\n");
	ps = ctx.plots;
	for (int c = 0; c < ps->sw_cols; c++)
		if (strcmp(ps->sw_name[c], "air_used_kg") == 0)
			col = c;
	assert_int_equal(build("plot map air_used_kg", &f), CMD_OK);
	assert_non_null(m = f.map);
	assert_int_equal(m->nx, 4);
	assert_int_equal(m->ny, 3);
	assert_true(m->x[0] == 12.0 && m->x[3] == 30.0);
	assert_true(m->y[0] == 0.5 && m->y[2] == 2.0);
	assert_string_equal(f.x.label, "tank.pressure");
	assert_string_equal(f.y[0].unit, "m3");
	for (long r = 0; r < ps->sw_rows; r++) {
		const double *row = &ps->sw_val[r * ps->sw_cols];
		int i = 0, j = 0;

		while (m->x[i] != row[0])
			i++;
		while (m->y[j] != row[1])
			j++;
		if (!ps->sw_ok[r]) {
			assert_true(m->fail[j * m->nx + i]);
			assert_true(isnan(m->v[j * m->nx + i]));
		} else {
			assert_false(m->fail[j * m->nx + i]);
			assert_true(m->v[j * m->nx + i] == row[col]);
		}
	}
	assert_true(m->fail[0] && m->fail[m->nx] && !m->fail[1]);
	plot_free(&f);
	/* a sweep of one parameter has no map */
	run("sweep tank.pressure=15..30/4 --threads 1\n");
	assert_int_equal(build("plot map air_used_kg", &f), CMD_ERROR);
	assert_null(f.map);
}

int
main(void)
{
	/* in order: each test goes on from the session the one before left */
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nothing_yet),
		cmocka_unit_test(test_trace),
		cmocka_unit_test(test_compare),
		cmocka_unit_test(test_campaign),
		cmocka_unit_test(test_sweep),
		cmocka_unit_test(test_sensitivity),
		cmocka_unit_test(test_size),
		cmocka_unit_test(test_hist),
		cmocka_unit_test(test_sweep_bars),
		cmocka_unit_test(test_sweep_coloured),
		cmocka_unit_test(test_map),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
