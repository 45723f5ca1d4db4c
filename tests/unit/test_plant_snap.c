/*
 * test_plant_snap.c - the plant view's snapshot (src/view/plant_snap.c):
 * every figure is the engine library's, in the unit the row names (rpm
 * from rad/s, bar from Pa), the engines in file order with their roles
 * and states, the receivers and compressors as the plant holds them now,
 * a failed start in the alarm list with its engine's name; the rows'
 * words fit 80 columns with every number's unit; the engine rows scroll
 * no further than they must.  Run from the project root.
 */
#include "testutil.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/plant.h"
#include "view/plant_snap.h"

#define GENSETS "scenarios/plants/gensets-4.ini"

static as_plant *
load(const char *path, as_plant_desc **dp)
{
	char err[900];
	as_plant_desc *d = as_plant_desc_load(path, err, sizeof err);
	as_plant *p;

	if (d == NULL)
		fail_msg("%s", err);
	p = as_plant_new(d, err, sizeof err);
	if (p == NULL)
		fail_msg("%s", err);
	*dp = d;
	return p;
}

/* At rest: four generator sets, both receivers as filled, the
 * compressors stopped above their cut-in, no alarm. */
static void
at_rest(void **state)
{
	as_plant_desc *d;
	as_plant *p = load(GENSETS, &d);
	view_plant_snap sn;

	(void)state;
	view_plant_snap_of(p, 2, &sn);
	assert_int_equal(sn.ne, 4);
	assert_int_equal(sn.nr, 2);
	assert_int_equal(sn.nc, 2);
	assert_int_equal(sn.sel, 2);
	assert_string_equal(sn.name, "gensets-4");
	for (int i = 0; i < 4; i++) {
		char want[8];

		snprintf(want, sizeof want, "G%d", i + 1);
		assert_string_equal(sn.eng[i].name, want);
		assert_string_equal(sn.eng[i].role, "genset");
		assert_int_equal(sn.eng[i].state, AS_SEQ_READY);
		assert_near(sn.eng[i].rpm, 0.0, 1e-12);
		assert_int_equal(sn.eng[i].gas_on, 0);
		assert_true(isfinite(sn.eng[i].purge_pct)); /* a gas engine */
	}
	for (int r = 0; r < 2; r++) {
		double pg, t, m;

		as_plant_receiver_state(p, r, &pg, &t, &m);
		assert_near(sn.rcv[r].bar, 30.0, 1e-9);      /* the file's */
		assert_near(sn.rcv[r].bar, pg / 1e5, 1e-12);
		assert_near(sn.rcv[r].kelvin, 318.0, 1e-9);
		assert_near(sn.rcv[r].kg, m, 1e-12);
		assert_near(sn.rcv[r].volume_m3, 2.0, 1e-12);
		assert_near(sn.rcv[r].scale_bar, 30.0, 1e-12);
	}
	/* 60 m3/h of free air, cut-in 25 and 24 bar */
	assert_near(sn.cmp[0].rate_m3h, 60.0, 1e-9);
	assert_near(sn.cmp[1].cut_in_bar, 24.0, 1e-9);
	assert_int_equal(sn.cmp[0].running, 0);
	assert_int_equal(sn.nalarm, 0);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* G2 pressed and run a second on the plant's clock: its row is its
 * sample's, in rpm and bar; the others stand; the receivers fell. */
static void
follows_the_plant(void **state)
{
	as_plant_desc *d;
	as_plant *p = load(GENSETS, &d);
	view_plant_snap sn;
	as_sample smp;
	char err[400];

	(void)state;
	assert_int_equal(as_plant_start(p, 1, err, sizeof err), 0);
	assert_int_equal(as_plant_run(p, 1.0, err, sizeof err), AS_OK);
	view_plant_snap_of(p, 1, &sn);
	as_sim_sample(as_plant_sim(p, 1), &smp);
	assert_true(sn.eng[1].started);
	assert_int_equal(sn.eng[1].state, smp.state);
	assert_true(smp.state == AS_SEQ_CRANKING || smp.state == AS_SEQ_PURGING);
	assert_true(sn.eng[1].rpm > 10.0);
	assert_near(sn.eng[1].rpm, smp.speed * 60.0 / (2.0 * M_PI), 1e-9);
	assert_near(sn.eng[1].starter_bar, smp.p_starter / 1e5, 1e-12);
	assert_near(sn.eng[1].purge_pct, smp.purge * 100.0, 1e-9);
	assert_near(sn.t, as_plant_time(p), 1e-12);
	assert_near(sn.t, 1.0, 1e-9);
	for (int i = 0; i < 4; i++)
		if (i != 1)
			assert_int_equal(sn.eng[i].state, AS_SEQ_READY);
	assert_true(sn.rcv[0].bar < 30.0);
	/* run to the outcome: running, the fuel (gas) on */
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	view_plant_snap_of(p, 1, &sn);
	assert_int_equal(sn.eng[1].state, AS_SEQ_RUNNING);
	assert_int_equal(sn.eng[1].fuel_on, 1);
	assert_int_equal(sn.eng[1].gas_on, 1);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* Receivers filled to 7 bar: G1's start fails, and the alarm list says
 * so under its name (and the others' rows stay READY). */
static void
failure_in_alarms(void **state)
{
	char c26[PATH_MAX], dir[] = "/tmp/as-psnap-XXXXXX", path[PATH_MAX + 32];
	char text[2 * PATH_MAX + 512], err[900];
	as_plant_desc *d;
	as_plant *p;
	view_plant_snap sn;
	FILE *fp;

	(void)state;
	assert_non_null(realpath("scenarios/c26-33l9.ini", c26));
	assert_non_null(mkdtemp(dir));
	snprintf(text, sizeof text, "[plant]\nname = low\n"
	         "[receiver R1]\nvolume = 2 m3\npressure = 7 bar\n"
	         "temperature = 318 K\n"
	         "[engine G1]\nscenario = %s\nrole = genset\ndraws = R1\n"
	         "[engine G2]\nscenario = %s\nrole = genset\ndraws = R1\n",
	         c26, c26);
	snprintf(path, sizeof path, "%s/low.ini", dir);
	fp = fopen(path, "w");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
	p = load(path, &d);
	assert_int_equal(as_plant_start(p, 0, err, sizeof err), 0);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	view_plant_snap_of(p, 0, &sn);
	assert_int_equal(sn.eng[0].state, AS_SEQ_FAILED);
	assert_int_equal(sn.eng[1].state, AS_SEQ_READY);
	assert_int_equal(sn.nc, 0);
	assert_true(sn.nalarm >= 1);
	assert_non_null(strstr(sn.alarm[0], "G1 FAILED: "));
	assert_non_null(strstr(sn.alarm[0],
	                       as_sim_metrics(as_plant_sim(p, 0))->reason));
	assert_int_equal(sn.alarm_hot[0], 1);
	as_plant_free(p);
	as_plant_desc_free(d);
	unlink(path);
	rmdir(dir);
}

/* The words: name, role, state, and every number with its unit, within
 * 76 columns (80 less the chooser's two and a margin); the exhaust's
 * %LEL only on a wide screen; a diesel shows its fuel, no gas. */
static void
row_words(void **state)
{
	view_plant_engine e = { .name = "G3", .role = "prop-reversible",
	                        .state = AS_SEQ_PURGING, .started = 1,
	                        .rpm = 123.45, .starter_bar = 21.5,
	                        .purge_pct = 42.0, .gas_pct = 3.2 };
	char buf[VIEW_PLANT_ROW_W], head[VIEW_PLANT_ROW_W];

	(void)state;
	view_plant_row(&e, 0, buf, sizeof buf);
	assert_true(strlen(buf) <= 76);
	assert_non_null(strstr(buf, "G3"));
	assert_non_null(strstr(buf, "prop-reversible"));
	assert_non_null(strstr(buf, "PURGING"));
	assert_non_null(strstr(buf, "123.5 rpm"));
	assert_non_null(strstr(buf, "21.50 bar"));
	assert_non_null(strstr(buf, "purge  42 %"));
	assert_non_null(strstr(buf, "gas off"));
	assert_null(strstr(buf, "LEL"));
	view_plant_head(0, head, sizeof head);
	assert_int_equal(strlen(head), strlen(buf));
	view_plant_row(&e, 1, buf, sizeof buf);
	assert_non_null(strstr(buf, "3.2 %LEL"));
	/* fuel on: the purge no longer counts */
	e.state = AS_SEQ_FIRING;
	e.fuel_on = e.gas_on = 1;
	view_plant_row(&e, 0, buf, sizeof buf);
	assert_non_null(strstr(buf, "fuel on"));
	assert_non_null(strstr(buf, "gas on"));
	/* a diesel: no purge, no gas */
	e.purge_pct = e.gas_pct = NAN;
	e.state = AS_SEQ_CRANKING;
	e.fuel_on = e.gas_on = 0;
	view_plant_row(&e, 1, buf, sizeof buf);
	assert_non_null(strstr(buf, "fuel off"));
	assert_non_null(strstr(buf, "no gas"));
	assert_null(strstr(buf, "LEL"));
}

static void
compressor_words(void **state)
{
	view_plant_compressor c = { "C1", 1, 60.0, 25.0, 30.0 };
	char buf[VIEW_PLANT_ROW_W];

	(void)state;
	view_plant_compressor_text(&c, buf, sizeof buf);
	assert_string_equal(buf, "C1   running  60.0 m3/h free air  cut-in "
	                    "25.00 bar  cut-out 30.00 bar");
	c.running = 0;
	view_plant_compressor_text(&c, buf, sizeof buf);
	assert_non_null(strstr(buf, "C1   stopped"));
	assert_true(strlen(buf) <= 80);
}

/* Twelve engines in five rows: the chosen one stays in sight, the rows
 * move only as far as they must, never past the last engine. */
static void
scrolls(void **state)
{
	(void)state;
	assert_int_equal(view_plant_first(4, 10, 3, 0), 0);   /* all fit */
	assert_int_equal(view_plant_first(12, 5, 0, 0), 0);
	assert_int_equal(view_plant_first(12, 5, 4, 0), 0);
	assert_int_equal(view_plant_first(12, 5, 5, 0), 1);   /* one down */
	assert_int_equal(view_plant_first(12, 5, 11, 1), 7);  /* the last */
	assert_int_equal(view_plant_first(12, 5, 8, 7), 7);   /* in sight */
	assert_int_equal(view_plant_first(12, 5, 6, 7), 6);   /* one up */
	assert_int_equal(view_plant_first(12, 5, 3, 9), 3);
	assert_int_equal(view_plant_first(12, 5, 2, 20), 2);  /* clamped */
	assert_int_equal(view_plant_first(3, 0, 2, 0), 2);    /* one row */
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(at_rest),
		cmocka_unit_test(follows_the_plant),
		cmocka_unit_test(failure_in_alarms),
		cmocka_unit_test(row_words),
		cmocka_unit_test(compressor_words),
		cmocka_unit_test(scrolls),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
