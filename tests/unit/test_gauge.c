/*
 * test_gauge.c - the dashboard's pure layout: where a value falls on a
 * gauge (cells, eighths, marks, bands) checked against hand-computed
 * cells; the marks from the built-in scenario against its parameters; the
 * control-room state; the trend raster and its event letters on the time
 * axis; the instructor's panel; and the screen layout at 80x24 and
 * 200x60 without overlapping panels.
 */
#include "testutil.h"

#include <string.h>

#include "airstart/scenario.h"
#include "view/estimate.h"
#include "tui/instructor.h"
#include "view/trend.h"
#include "tui/tui.h"

static void
test_cells(void **state)
{
	(void)state;
	/* 0..100 on 40 cells: 2.5 units a cell */
	assert_int_equal(gauge_cell(0, 100, 0, 40), 0);
	assert_int_equal(gauge_cell(0, 100, 2.49, 40), 0);
	assert_int_equal(gauge_cell(0, 100, 2.5, 40), 1);
	assert_int_equal(gauge_cell(0, 100, 50, 40), 20);
	assert_int_equal(gauge_cell(0, 100, 100, 40), 39);   /* clamped */
	assert_int_equal(gauge_cell(0, 100, -5, 40), 0);
	assert_int_equal(gauge_cell(0, 100, 1e9, 40), 39);
	assert_int_equal(gauge_cell(0, 100, NAN, 40), 0);
	/* eighths: 50 % of 10 cells = 40 eighths; 1/16 of a cell rounds */
	assert_int_equal(gauge_fill8(0, 100, 50, 10), 40);
	assert_int_equal(gauge_fill8(0, 100, 100, 10), 80);
	assert_int_equal(gauge_fill8(0, 100, 130, 10), 80);
	assert_int_equal(gauge_fill8(0, 100, 0.6, 10), 0);
	assert_int_equal(gauge_fill8(0, 100, 0.7, 10), 1);
	assert_int_equal(gauge_fill8(0, 100, 10, 0), 0);
}

static void
test_nice(void **state)
{
	(void)state;
	assert_near(view_nice(24.9), 25, 1e-12);
	assert_near(view_nice(240), 250, 1e-12);
	assert_near(view_nice(251), 500, 1e-12);
	assert_near(view_nice(7.3), 10, 1e-12);
	assert_near(view_nice(1.5), 2, 1e-12);
	assert_near(view_nice(100), 100, 1e-9);
	assert_near(view_nice(0), 1, 1e-12);
}

static void
marks_of_default(view_marks *mk)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	assert_non_null(sc);
	view_marks_from(sc, mk);
	as_scenario_free(sc);
}

static void
test_marks(void **state)
{
	view_marks mk;

	(void)state;
	marks_of_default(&mk);
	/* Table B.5/B.6 of the thesis: 8.38 rad/s, 15.7 rad/s; governor
	 * 200 rpm at 0.9; ripple 5 rpm */
	assert_near(mk.on_rpm, 8.38 * 30 / M_PI, 1e-6);
	assert_near(mk.ref_rpm, 8.38 * 30 / M_PI + 5, 1e-6);
	assert_near(mk.disengage_rpm, 15.7 * 30 / M_PI, 1e-6);
	assert_near(mk.running_rpm, 180, 1e-9);
	assert_near(mk.bottle_bar, 24.9, 1e-9);
	/* 6 manifold volumes of 0.175 m3 at 9 x 0.01752 m3 / 2 per rev */
	assert_near(mk.purge_revs, 6 * 0.175 /
	            (9 * M_PI / 4 * 0.26 * 0.26 * 0.33 / 2), 1e-9);
	assert_true(isnan(mk.setpoint_bar));
	assert_string_equal(mk.mode, "onoff");
}

static void
test_speed_gauge(void **state)
{
	view_marks mk;
	view_snap sn;
	gauge_layout g;

	(void)state;
	marks_of_default(&mk);
	memset(&sn, 0, sizeof sn);
	sn.s.speed = 100.0 / AS_RPM;          /* 100 rpm */
	gauge_speed.layout(&sn, &mk, 50, &g);
	/* scale 0..250 rpm (nice of 1.2 x 200) on 50 cells: 5 rpm a cell */
	assert_near(g.hi, 250, 1e-9);
	assert_int_equal(g.fill8, 160);
	assert_string_equal(g.value, "100.0 rpm");
	assert_int_equal(g.nmarks, 4);
	assert_int_equal(g.mark_cell[0], 16);  /* 80.02 rpm */
	assert_int_equal(g.mark_tag[0], 'F');
	assert_int_equal(g.mark_cell[1], 17);  /* 85.02 rpm */
	assert_int_equal(g.mark_cell[2], 29);  /* 149.9 rpm */
	assert_int_equal(g.mark_cell[3], 36);  /* 180 rpm */
}

static void
test_gas_and_bottle(void **state)
{
	view_marks mk;
	view_snap sn;
	gauge_layout g;

	(void)state;
	marks_of_default(&mk);
	memset(&sn, 0, sizeof sn);
	sn.s.gas_lel = 0.30;
	gauge_gas.layout(&sn, &mk, 40, &g);
	assert_int_equal(g.warn_cell, 8);      /* 20 % of 40 cells */
	assert_int_equal(g.alarm_cell, 16);    /* 40 % */
	assert_int_equal(g.band, GAUGE_WARN);
	assert_string_equal(g.value, "30.0 %LEL");
	sn.s.gas_lel = 0.5;
	gauge_gas.layout(&sn, &mk, 40, &g);
	assert_int_equal(g.band, GAUGE_ALARM);

	mk.min_start_bar = 10.0;
	mk.starts_left = 3;
	mk.left_bar = 12.5;
	sn.s.p_tank = 20e5;
	gauge_bottle.layout(&sn, &mk, 50, &g);
	assert_near(g.hi, 25, 1e-12);
	assert_int_equal(g.fill8, 320);        /* 20/25 of 400 eighths */
	assert_int_equal(g.mark_cell[0], 20);
	assert_int_equal(g.band, GAUGE_NORMAL);
	assert_string_equal(g.value, "20.00 bar");
	/* held of required: the built-in scenario's air.starts_required */
	assert_int_equal(mk.starts_required, 6);
	assert_string_equal(g.note, "min 10.0  3/6 st  12.5 left");
	gauge_bottle.layout(&sn, &mk, 60, &g);  /* room for the long note */
	assert_string_equal(g.note, "min 10.0 bar  3/6 starts  12.5 bar left");
	mk.starts_required = 0;                 /* unknown: the count alone */
	gauge_bottle.layout(&sn, &mk, 60, &g);
	assert_string_equal(g.note, "min 10.0 bar  3 starts  12.5 bar left");
	mk.starts_required = 6;
	sn.s.p_tank = 9e5;
	gauge_bottle.layout(&sn, &mk, 50, &g);
	assert_int_equal(g.band, GAUGE_ALARM);

	sn.s.purge = 0.5;
	sn.s.purge_revs = 6.65;
	gauge_purge.layout(&sn, &mk, 30, &g);
	assert_int_equal(g.mark_cell[0], 20);  /* 100 % of 0..150 on 30 */
	assert_string_equal(g.value, "50 %");
	assert_string_equal(g.note, "6.7/13.3 rev");
}

/* A diesel's purge and gas gauges read "n/a" (it purges nothing and has
 * no gas detector); a dual-fuel engine's purge reads so, its gas gauge is
 * the gas engine's. */
static void
test_diesel_gauges(void **state)
{
	static const char *const fuels[] = { "gas", "diesel", "dual-fuel" };

	(void)state;
	for (int f = 0; f < 3; f++) {
		char err[256];
		as_scenario *sc = as_scenario_new_default(err, sizeof err);
		view_marks mk;
		view_snap sn;
		gauge_layout g;

		assert_non_null(sc);
		assert_int_equal(as_scenario_set(sc, "engine.fuel", fuels[f], err,
		                                 sizeof err), 0);
		view_marks_from(sc, &mk);
		as_scenario_free(sc);
		memset(&sn, 0, sizeof sn);
		sn.s.purge = 0.5;
		sn.s.purge_revs = 6.65;
		sn.s.gas_lel = 0.30;
		gauge_purge.layout(&sn, &mk, 30, &g);
		assert_string_equal(g.value, f == 0 ? "50 %" : "n/a");
		if (f > 0) {
			assert_string_equal(g.note, "diesel start: no purge");
			assert_int_equal(g.fill8, 0);
		}
		gauge_gas.layout(&sn, &mk, 40, &g);
		assert_string_equal(g.value, f == 1 ? "n/a" : "30.0 %LEL");
		assert_int_equal(g.warn_cell, f == 1 ? -1 : 8);
		if (f == 1)
			assert_string_equal(g.note, "diesel: no gas");
	}
}

/* The compare view's bottle estimate is each column's own: the session's
 * scenario with the column's mode (as dash.c derives it), counted from
 * the bottle pressure given. */
static as_scenario *
column_of(const char *volume, const char *bar, const char *mode)
{
	char err[256];
	as_scenario *session = as_scenario_new_default(err, sizeof err), *col;

	assert_non_null(session);
	if (volume != NULL) {
		assert_int_equal(as_scenario_set(session, "tank.volume", volume,
		                                 err, sizeof err), 0);
		assert_int_equal(as_scenario_set(session, "tank.pressure", bar,
		                                 err, sizeof err), 0);
	}
	col = as_scenario_dup(session);
	assert_non_null(col);
	assert_int_equal(as_scenario_set(col, "control.mode", mode, err,
	                                 sizeof err), 0);
	as_scenario_free(session);
	return col;
}

static void
estimate_of(const char *volume, const char *bar, const char *mode,
            view_marks *mk)
{
	as_scenario *col = column_of(volume, bar, mode);

	view_marks_from(col, mk);
	view_estimate(col, mk->bottle_bar, mk);
	assert_string_equal(mk->mode, mode);
	as_scenario_free(col);
}

/* Checked against what starts do and against limits, not against numbers
 * the program printed:
 *  - the M mark is the engine's low-air level of a start made from the
 *    same scenario, and a start from it succeeds, 0.1 bar below fails;
 *  - from just below the mark: no start, and the bottle keeps its air;
 *  - after the counted starts what is left does not give another start;
 *  - twice the bottle at the same pressure holds twice the starts, give or
 *    take one (each start draws about the same air over the same range). */
static void
test_compare_estimates(void **state)
{
	static const char *const modes[] = { "onoff", "pid" };
	view_marks mk, big, twice;
	char err[256];
	int i;

	(void)state;
	for (i = 0; i < 2; i++) {
		as_scenario *col = column_of(NULL, NULL, modes[i]);
		as_sim *s;

		view_marks_from(col, &mk);
		view_estimate(col, mk.bottle_bar, &mk);
		s = as_sim_new(col, err, sizeof err);
		assert_non_null(s);
		assert_near(mk.min_start_bar, as_sim_low_air_pressure(s) * 1e-5, 0);
		as_sim_free(s);
		assert_true(tu_succeeds_from(col, mk.min_start_bar));
		assert_false(tu_succeeds_from(col, mk.min_start_bar - 0.1));
		assert_true(mk.starts_left >= 1);
		assert_false(tu_succeeds_from(col, mk.left_bar));
		assert_true(mk.left_bar < mk.min_start_bar);

		view_estimate(col, mk.min_start_bar - 0.1, &mk);
		assert_int_equal(mk.starts_left, 0);
		assert_near(mk.left_bar, mk.min_start_bar - 0.1, 1e-12);
		as_scenario_free(col);

		estimate_of("1.5 m3", "30 bar", modes[i], &big);
		estimate_of("3 m3", "30 bar", modes[i], &twice);
		assert_true(big.starts_left >= 3);
		assert_true(twice.starts_left >= 2 * big.starts_left - 1 &&
		            twice.starts_left <= 2 * big.starts_left + 1);
	}
}

/* The label is the engine's state, the alarms the engine's; nothing the
 * panel judges on its own blocks a start. */
static void
test_state(void **state)
{
	view_snap sn;
	tui_state st;

	(void)state;
	memset(&sn, 0, sizeof sn);
	tui_state_of(&sn, &st);
	assert_string_equal(st.label, "READY");
	/* the engine's low-air alarm on a fresh start shows, and that is all */
	sn.next_alarms = AS_ALARM_LOW_AIR;
	tui_state_of(&sn, &st);
	assert_string_equal(st.label, "READY");
	assert_string_equal(st.alarms, "LOW AIR");
	assert_true(st.alarm);
	/* the engine's gas alarm of the start that was stopped */
	sn.next_alarms = 0;
	sn.started = 1;
	sn.s.state = AS_SEQ_STOPPED;
	sn.s.gas_lel = 0.52;
	sn.alarms = AS_ALARM_GAS | AS_ALARM_GAS_WARNING;
	tui_state_of(&sn, &st);
	assert_string_equal(st.label, "STOPPED");
	assert_string_equal(st.why, "operator stop");
	assert_string_equal(st.alarms, "GAS ALARM");
	/* a failed start after gas: FAILED with the engine's reason */
	sn.alarms = 0;
	sn.s.state = AS_SEQ_FAILED;
	sn.m.ended = 1;
	sn.m.t_fuel_on_s = 4.8;
	strcpy(sn.m.reason, "stall");
	tui_state_of(&sn, &st);
	assert_string_equal(st.label, "FAILED");
	assert_string_equal(st.why, "stall");
	/* FIRING exactly when the engine's state says so */
	sn.m.ended = 0;
	sn.s.state = AS_SEQ_FUEL_ON;
	tui_state_of(&sn, &st);
	assert_string_equal(st.label, "FUEL ON");
	sn.s.state = AS_SEQ_FIRING;
	tui_state_of(&sn, &st);
	assert_string_equal(st.label, "FIRING");
}

static void
test_trend(void **state)
{
	static view_trend tb;
	const view_trend *bufs[1] = { &tb };
	unsigned char bits[10 * 4], who[10 * 4];
	view_trend_raster r = { 10, 4, 2, 4, bits, who };
	as_sample s;
	int i, lit = 0;

	(void)state;
	memset(&s, 0, sizeof s);
	view_trend_clear(&tb);
	for (i = 0; i <= 10; i++) {
		s.t = i * 0.5;
		s.speed = (i * 10.0) / AS_RPM;  /* 0..100 rpm */
		view_trend_push(&tb, &s);
	}
	assert_int_equal(tb.n, 11);
	assert_near(view_trend_span(bufs, 1), 5, 1e-12);
	view_trend_rasterize(&r, bufs, 1, VIEW_TREND_SPEED, 5, 0, 100);
	/* t 0, 0 rpm: bottom-left dot (row 15 of 16 = cell row 3, sub 3) */
	assert_true(bits[3 * 10 + 0] & (1u << 3));
	/* t 5, 100 rpm: top-right dot, column 19 = cell 9 right half */
	assert_true(bits[0 * 10 + 9] & (1u << 4));
	for (i = 0; i < 40; i++)
		lit += bits[i] != 0;
	assert_true(lit >= 10);                 /* a joined line, not dots */
	/* an earlier time is a new start */
	s.t = 0.1;
	view_trend_push(&tb, &s);
	assert_int_equal(tb.n, 1);
}

/* Event letters on the time axis: the cell of a time is the raster's
 * dot column over dx (hand-computed), off the chart none; the labels
 * stand where no letter is; the graver of two in one cell shows. */
static void
test_trend_marks(void **state)
{
	/* 40 cells over 0..10 s: 0.25 s a cell */
	double t[] = { 4.45, 6.05, 6.37, 6.52, 6.68, 6.60, 12.0, -1.0 };
	char tag[] = { 'F', 'G', 'I', 'D', 'S', 'X', 'A', 'A' };
	char row[41];
	unsigned char mk[40];
	int i, n = 0;

	(void)state;
	assert_int_equal(view_trend_event_tag(AS_EV_FUEL_ON), 'F');
	assert_int_equal(view_trend_event_tag(AS_EV_GAS_ADMITTED), 'G');
	assert_int_equal(view_trend_event_tag(AS_EV_IGNITION), 'I');
	assert_int_equal(view_trend_event_tag(AS_EV_DISENGAGE), 'D');
	assert_int_equal(view_trend_event_tag(AS_EV_SUCCESS), 'S');
	assert_int_equal(view_trend_event_tag(AS_EV_ALARM), 'A');
	assert_int_equal(view_trend_event_tag(AS_EV_FAILURE), 'X');
	assert_int_equal(view_trend_event_tag(AS_EV_STOP), 'X');
	assert_int_equal(view_trend_event_tag(AS_EV_VALVE_OPEN), 0);
	assert_int_equal(view_trend_mark_cell(4.45, 10, 40, 1), 17);
	assert_int_equal(view_trend_mark_cell(4.45, 10, 40, 2), 17);  /* braille */
	assert_int_equal(view_trend_mark_cell(0.0, 10, 40, 1), 0);
	assert_int_equal(view_trend_mark_cell(10.0, 10, 40, 2), 39);
	assert_int_equal(view_trend_mark_cell(10.01, 10, 40, 1), -1);
	assert_int_equal(view_trend_mark_cell(-0.01, 10, 40, 1), -1);
	assert_int_equal(view_trend_mark_cell(NAN, 10, 40, 1), -1);
	view_trend_axis_layout(row, mk, 40, 1, 10, t, tag, 8);
	assert_int_equal((int)strlen(row), 40);
	/* F at 17; G 24, I 25, D 26 (6.52 / 0.25 = 26.08), S and X in 26
	 * too: X shows; 12 s and -1 s are off the chart */
	assert_int_equal(row[17], 'F');
	assert_int_equal(row[24], 'G');
	assert_int_equal(row[25], 'I');
	assert_int_equal(row[26], 'X');
	for (i = 0; i < 40; i++)
		n += mk[i] != 0;
	assert_int_equal(n, 4);
	/* the labels where no letter is: "0", "5 s" centred, "10 s" right */
	assert_int_equal(row[0], '0');
	assert_memory_equal(row + 19, "5 s", 3);
	assert_memory_equal(row + 36, "10 s", 4);
	assert_int_equal(row[1], '-');
	/* a letter over a label wins it */
	t[0] = 4.9;   /* cell 19, the '5' of "5 s" */
	view_trend_axis_layout(row, mk, 40, 1, 10, t, tag, 1);
	assert_int_equal(row[19], 'F');
	assert_int_equal(row[20], ' ');
}

/* The instructor's panel from an exercise with no start yet: the score
 * line, each fault's state and trigger in inject's words, the faults that
 * do not fit counted; nothing at all in the trainee's view or with no
 * exercise. */
static void
test_instructor(void **state)
{
	static cmd_ctx ctx;
	char lines[4][TUI_INSTR_LINE], err[256];
	const char *words[] = { "misfire 1,4,7 on ignition", "leak 0.05 at 3",
	                        "friction all 2.5", "starter-wear 0.7" };
	int i;

	(void)state;
	memset(&ctx, 0, sizeof ctx);
	assert_int_equal(tui_instructor_lines(&ctx, lines, 4), 0);
	ctx.ses.ex.state = EX_RUNNING;
	snprintf(ctx.ses.ex.title, sizeof ctx.ses.ex.title, "Misfire");
	ctx.ses.ex.nfaults = 4;
	for (i = 0; i < 4; i++) {
		assert_int_equal(as_fault_parse(words[i], 9, 0.0,
		                                &ctx.ses.ex.fault[i].f, err,
		                                sizeof err), 0);
		snprintf(ctx.ses.ex.fault[i].name, sizeof ctx.ses.ex.fault[i].name,
		         "F%d", i + 1);
		ctx.ses.ex.fault[i].id = i + 1;
	}
	ctx.ses.ex.fault[1].id = 0;          /* disarmed */
	ctx.ses.ex.fault[2].revealed = 1;    /* has acted */
	assert_int_equal(tui_instructor_lines(&ctx, lines, 4), 4);
	assert_string_equal(lines[0], "INSTRUCTOR  score 100.0/100 (running, "
	                    "penalty 0.0)  Misfire");
	assert_string_equal(lines[1], "  F1     armed       misfire 1,4,7 on "
	                    "ignition");
	assert_non_null(strstr(lines[2], "F2     disarmed    leak "));
	assert_string_equal(lines[3], "  +2 more prepared faults (:faults "
	                    "lists them)");
	tui_instructor_state(&ctx, 2, err, sizeof err);
	assert_string_equal(err, "fired");
	ctx.trainee_view = 1;
	assert_int_equal(tui_instructor_lines(&ctx, lines, 4), 0);
}

/* An hour of samples every 10 ms (the dashboard's sink): the history
 * still begins at the first sample, covers the last, holds every sample
 * in some bin (counts and extremes), and stays within its size at more
 * than half of it; a one-sample spike survives every merge. */
static void
test_trend_bins(void **state)
{
	static view_trend tb;
	as_sample s;
	long i, n = 360000;
	double top = 0, spike_t = 1234.56;
	int k, seen = 0;

	(void)state;
	memset(&s, 0, sizeof s);
	view_trend_clear(&tb);
	for (i = 0; i < n; i++) {
		s.t = i * 0.01;
		s.speed = (fabs(s.t - spike_t) < 0.005 ? 500.0 :
		           100.0 + 10.0 * sin(s.t)) / AS_RPM;
		s.p_tank = (30.0 - s.t / 360.0) * 1e5;
		view_trend_push(&tb, &s);
	}
	assert_int_equal(tb.samples, n);
	assert_near(tb.t_first, 0, 0);
	assert_near(tb.t[tb.n - 1], (n - 1) * 0.01, 1e-9);
	assert_true(tb.n > VIEW_TREND_CAP / 2 && tb.n <= VIEW_TREND_CAP);
	/* 3600 s in at most 2048 bins: 2048 bins of 1.28 s hold only 2621 s,
	 * of 2.56 s = 10 ms x 2^8 they hold 5243 s: the first width that fits */
	assert_near(tb.bin, 0.01 * 256, 1e-12);
	for (k = 0; k < tb.n; k++) {
		if (tb.hi[VIEW_TREND_SPEED][k] > top)
			top = tb.hi[VIEW_TREND_SPEED][k];
		seen += tb.hi[VIEW_TREND_SPEED][k] > 400;
	}
	assert_near(top, 500, 1e-3);
	assert_int_equal(seen, 1);
	/* the bottle fell from 30 to 20 bar: first bin's high, last's low */
	assert_near(tb.hi[VIEW_TREND_BOTTLE][0], 30, 1e-5);
	assert_near(tb.lo[VIEW_TREND_BOTTLE][tb.n - 1], 30 - (n - 1) * 0.01 / 360,
	            1e-4);
}

static void
check_panels(int w, int h, int ncols)
{
	tui_panels p;
	tui_rect all[5 + TUI_MAX_COLS];
	int n = 0, i, j;

	tui_panels_layout(w, h, ncols, tui_ngauges, &p);
	assert_true(p.ok);
	all[n++] = p.title;
	for (i = 0; i < ncols; i++)
		all[n++] = p.gauges[i];
	all[n++] = p.trend;
	all[n++] = p.events;
	all[n++] = p.msg;
	all[n++] = p.footer;
	for (i = 0; i < n; i++) {
		assert_true(all[i].y >= 0 && all[i].x >= 0);
		assert_true(all[i].y + all[i].h <= h);
		assert_true(all[i].x + all[i].w <= w);
		for (j = i + 1; j < n; j++)
			if (tui_rect_overlap(&all[i], &all[j]))
				fail_msg("%dx%d/%d: panels %d and %d overlap", w, h,
				         ncols, i, j);
	}
	/* every gauge fits in its column */
	for (i = 0; i < ncols; i++)
		assert_true(p.gauges[i].h >= tui_ngauges * p.gauge_h + (ncols > 1));
	assert_true(p.trend.h >= 6);
}

static void
test_panels(void **state)
{
	tui_panels p;
	int c;

	(void)state;
	for (c = 1; c <= 4; c++) {
		check_panels(80, 24, c);
		check_panels(200, 60, c);
		check_panels(120, 40, c);
	}
	tui_panels_layout(79, 24, 1, tui_ngauges, &p);
	assert_false(p.ok);
	tui_panels_layout(80, 23, 1, tui_ngauges, &p);
	assert_false(p.ok);
	/* more room, more rows per gauge */
	tui_panels_layout(200, 60, 1, tui_ngauges, &p);
	assert_int_equal(p.gauge_h, 4);
	assert_true(p.events.h >= 20);
}

/* The output pane's rows: by characters (a UTF-8 character of two bytes
 * is one), every character in exactly one row, none cut. */
static void
test_wrap(void **state)
{
	const char *s = "ab\xc2\xb0" "cdefg";   /* "ab°cdefg": 8 characters */
	char joined[64] = "";
	int k, nb, rows;

	(void)state;
	assert_int_equal(tui_wrap_rows("", 10), 1);
	assert_int_equal(tui_wrap_rows("abc", 3), 1);
	assert_int_equal(tui_wrap_rows("abcd", 3), 2);
	rows = tui_wrap_rows(s, 3);
	assert_int_equal(rows, 3);
	for (k = 0; k < rows; k++) {
		const char *p = tui_wrap_at(s, 3, k, &nb);

		assert_true(nb > 0);
		strncat(joined, p, (size_t)nb);
	}
	assert_string_equal(joined, s);
	/* row 0 holds the degree sign whole: a, b and its two bytes */
	(void)tui_wrap_at(s, 3, 0, &nb);
	assert_int_equal(nb, 4);
	(void)tui_wrap_at(s, 3, rows, &nb);
	assert_int_equal(nb, 0);
}

/* The gauge list is one: unique names, each laid out with its name. */
static void
test_gauge_list(void **state)
{
	view_snap sn;
	view_marks mk;
	int i, j;

	(void)state;
	memset(&sn, 0, sizeof sn);
	memset(&mk, 0, sizeof mk);
	assert_true(tui_ngauges >= 1);
	for (i = 0; i < tui_ngauges; i++) {
		gauge_layout a;

		tui_gauges[i]->layout(&sn, &mk, 40, &a);
		assert_true(a.name[0] != '\0');
		for (j = 0; j < i; j++)
			assert_string_not_equal(tui_gauges[i]->name,
			                        tui_gauges[j]->name);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_cells),
		cmocka_unit_test(test_nice),
		cmocka_unit_test(test_marks),
		cmocka_unit_test(test_speed_gauge),
		cmocka_unit_test(test_gas_and_bottle),
		cmocka_unit_test(test_diesel_gauges),
		cmocka_unit_test(test_compare_estimates),
		cmocka_unit_test(test_state),
		cmocka_unit_test(test_trend),
		cmocka_unit_test(test_trend_bins),
		cmocka_unit_test(test_trend_marks),
		cmocka_unit_test(test_instructor),
		cmocka_unit_test(test_panels),
		cmocka_unit_test(test_wrap),
		cmocka_unit_test(test_gauge_list),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
