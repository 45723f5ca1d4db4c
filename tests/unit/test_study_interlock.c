/*
 * test_study_interlock.c - the studies count starts the way the start
 * button gives them (one predicate, as_sim_try_start):
 *  - `size N' answers a volume from which N live starts, each made as a
 *    session makes it (a fresh simulation on the bottle the last one
 *    left, the button's interlocks asked first), are all made and all
 *    succeed, and the starts remaining before the first say N; from the
 *    largest failing volume the button refuses start N by low air;
 *  - a campaign stops at the start the low-air interlock refuses (the
 *    issue's case: 1.7969 m3 from 30 bar, the sixth start from 14.23 bar
 *    under the 14.24 + 0.5 bar), and says which; with the interlock off
 *    it counts past it to the first failure; the starts remaining say
 *    the same counts;
 *  - the least starting pressure is the air's (break-away, purge, fuel-on
 *    speed): the gas slip does not move it, so a full receiver is not
 *    refused with slip 60 %;
 *  - between starts: the thesis's reset loses exactly the mass the cold
 *    receiver held above the warm one at the same pressure, and a rest
 *    keeps the mass;
 *  - the search for the level spared where one probe shows the interlock
 *    cannot refuse gives the button's verdict either side of the level.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "sim/campaign_impl.h"

#define BAR 1e5

static void
set(as_scenario *sc, const char *name, const char *value)
{
	char err[256];

	if (as_scenario_set(sc, name, value, err, sizeof err) != 0)
		fail_msg("set %s %s: %s", name, value, err);
}

static double
number(const as_scenario *sc, const char *name)
{
	char buf[96];

	if (as_scenario_format(sc, name, buf, sizeof buf) != 0)
		fail_msg("format %s", name);
	return strtod(buf, NULL);
}

static as_scenario *
at(double volume_m3, double bar)
{
	as_scenario *sc = tu_nominal();
	char v[64];

	snprintf(v, sizeof v, "%.4f m3", volume_m3);
	set(sc, "tank.volume", v);
	snprintf(v, sizeof v, "%.6f bar", bar);
	set(sc, "tank.pressure", v);
	/* the live starts below coast 30 s between presses; the room's heat
	 * would give the receiver back part of its pressure in that time,
	 * which the studies' default rule (the thesis's reset) leaves out:
	 * the counts are compared on a receiver that keeps its heat, so the
	 * coast changes nothing and only the predicate is under test */
	set(sc, "tank.heat_tau", "0");
	return sc;
}

/*
 * n live starts as a session makes them (cmd-sequence.c: each a fresh
 * simulation on the bottle the last one left at the thesis's rule, the
 * low-air level the scenario's least starting pressure, the button's
 * interlocks asked before it is pressed), each run to its end and the
 * engine stopped and coasted to rest.  Returns how many were made and
 * succeeded in a row; *refused_by the interlock that refused the next
 * (-1: none refused).
 */
static int
live_starts(as_scenario *sc, int n, int *refused_by)
{
	char err[256];
	as_bottle b;
	double least;
	int k;

	*refused_by = -1;
	assert_int_equal(as_scenario_least_start(sc, &least, err, sizeof err),
	                 0);
	as_bottle_full(sc, &b);
	for (k = 0; k < n; k++) {
		as_sim *s = as_sim_new_bottle(sc, &b, err, sizeof err);

		assert_non_null(s);
		if (as_sim_can_start(s, err, sizeof err) != 0) {
			*refused_by = as_sim_refusing_interlock(s);
			as_sim_free(s);
			break;
		}
		assert_int_equal(as_sim_start(s, err, sizeof err), 0);
		as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, sizeof err);
		if (!as_sim_metrics(s)->success) {
			as_sim_free(s);
			break;
		}
		assert_int_equal(as_sim_stop(s, err, sizeof err), 0);
		as_sim_run(s, AS_RUN_TIME, 30.0, AS_EV_START, err, sizeof err);
		as_sim_bottle(s, 0, &b);
		as_sim_free(s);
	}
	return k;
}

static void
test_size_then_live(void **state)
{
	as_scenario *sc = tu_nominal(), *live;
	as_size_opts o;
	as_size_result r;
	as_starts_left sl;
	char err[256];
	int by;

	(void)state;
	as_size_opts_default(&o, 6);
	o.p_from = 30 * BAR;
	assert_int_equal(as_size_run(sc, &o, &r, err, sizeof err), 0);
	assert_true(r.found);
	/* the volume as `size' prints it (rounded up to 0.1 l) */
	live = at(ceil(r.volume * 1e4) / 1e4, 30.0);
	assert_int_equal(as_sim_starts_remaining(live, NULL, &sl, err,
	                                         sizeof err), 0);
	assert_int_equal(sl.starts, 6);
	assert_int_equal(live_starts(live, 6, &by), 6);
	assert_int_equal(by, -1);
	as_scenario_free(live);
	/* the largest volume that fails the rule: the button refuses the
	 * sixth by low air, where the study stopped */
	live = at(floor(r.volume_fail * 1e4) / 1e4, 30.0);
	assert_int_equal(live_starts(live, 6, &by), 5);
	assert_int_equal(by, AS_IL_LOW_AIR);
	as_scenario_free(live);
	as_scenario_free(sc);
}

static void
test_campaign_stops_at_refusal(void **state)
{
	as_scenario *sc = at(1.7969, 30.0);
	as_campaign_opts o;
	as_campaign c;
	as_starts_left sl;
	char err[256];
	double least, level;
	int by;

	(void)state;
	as_campaign_opts_default(&o);
	assert_int_equal(as_campaign_run(sc, &o, &c, err, sizeof err), 0);
	assert_int_equal(as_scenario_least_start(sc, &least, err, sizeof err),
	                 0);
	level = least + number(sc, "interlock.low_air_margin") * BAR;
	assert_false(c.failed);
	assert_int_equal(c.refused, c.n + 1);
	assert_int_equal(c.refused_by, AS_IL_LOW_AIR);
	assert_int_equal(c.starts_ok, c.n);
	assert_non_null(strstr(c.refused_why, "low-air"));
	/* the refused one would start below the level, the last made one
	 * from above it */
	assert_true(c.starts[c.n - 1].left.pressure < level);
	assert_true(c.starts[c.n - 1].p_start >= level);
	/* the button, on the same plant, makes as many */
	assert_int_equal(live_starts(sc, 10, &by), c.n);
	assert_int_equal(by, AS_IL_LOW_AIR);
	assert_int_equal(as_sim_starts_remaining(sc, NULL, &sl, err,
	                                         sizeof err), 0);
	assert_int_equal(sl.starts, c.n);
	assert_int_equal(sl.next, AS_START_REFUSED);
	assert_near(sl.refuse_pa, level, 0);
	as_campaign_free(&c);

	/* the interlock off: past the level, to the first failure */
	set(sc, "interlock.low_air", "off");
	assert_int_equal(as_campaign_run(sc, &o, &c, err, sizeof err), 0);
	assert_true(c.failed);
	assert_int_equal(c.refused, 0);
	assert_true(c.starts_ok >= 6);
	assert_int_equal(live_starts(sc, 20, &by), c.starts_ok);
	assert_int_equal(as_sim_starts_remaining(sc, NULL, &sl, err,
	                                         sizeof err), 0);
	assert_int_equal(sl.starts, c.starts_ok);
	assert_int_equal(sl.next, AS_START_FAILS);
	assert_true(isnan(sl.refuse_pa));
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* A start from pa, run to fuel-on or an earlier end: fuel-on reached. */
static int
reaches_fuel_on(const as_scenario *base, double pa)
{
	as_scenario *sc = as_scenario_dup(base);
	char err[256], v[64];
	as_sim *s;
	int r;

	snprintf(v, sizeof v, "%.3f Pa", pa);
	set(sc, "tank.pressure", v);
	set(sc, "interlock.low_air", "off");
	s = as_sim_new(sc, err, sizeof err);
	assert_non_null(s);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, sizeof err);
	r = !isnan(as_sim_metrics(s)->t_fuel_on_s);
	as_sim_free(s);
	as_scenario_free(sc);
	return r;
}

static void
test_slip_leaves_the_level(void **state)
{
	as_scenario *sc = tu_nominal(), *slip = tu_nominal();
	char err[256];
	double pa, ps;
	as_sim *s;

	(void)state;
	set(slip, "combustion.slip", "60 %");
	assert_int_equal(as_scenario_least_start(sc, &pa, err, sizeof err), 0);
	assert_int_equal(as_scenario_least_start(slip, &ps, err, sizeof err),
	                 0);
	/* the air's part: from the level the starter reaches fuel-on, from
	 * two tolerances below it not */
	assert_true(reaches_fuel_on(slip, ps));
	assert_false(reaches_fuel_on(slip, ps - 2 * AS_LEAST_START_TOL));
	/* nothing of it is the gas's */
	assert_near(ps, pa, AS_LEAST_START_TOL);
	assert_true(ps < number(slip, "tank.pressure") * BAR);
	/* so the button takes the full receiver */
	s = as_sim_new(slip, err, sizeof err);
	assert_non_null(s);
	assert_int_equal(as_sim_can_start(s, err, sizeof err), 0);
	as_sim_free(s);
	as_scenario_free(sc);
	as_scenario_free(slip);
}

/* p V = m R T of receiver 1 (one receiver). */
static double
mass(const as_scenario *sc, double p_gauge, double temp)
{
	double v = number(sc, "tank.volume");
	double patm = number(sc, "air.p_atm") * BAR;

	return (p_gauge + patm) * v / (number(sc, "air.gas_constant") * temp);
}

static void
test_between_starts(void **state)
{
	as_scenario *sc = at(1.5, 30.0);
	as_campaign_opts o;
	as_campaign c;
	char err[256];
	double lost = 0.0, room = number(sc, "tank.temperature");

	(void)state;
	as_campaign_opts_default(&o);
	o.max_starts = 3;
	assert_int_equal(as_campaign_run(sc, &o, &c, err, sizeof err), 0);
	assert_int_equal(c.n, 3);
	for (int k = 0; k < c.n; k++) {
		const as_start_result *r = &c.starts[k];
		double l = mass(sc, r->p_end, r->temp_end) -
		           mass(sc, r->left.pressure, room);

		/* cooled by the expansion: the reset to the room loses air */
		assert_true(r->temp_end < room - 1.0);
		assert_rel(r->reset_loss_kg, l, 1e-3);
		lost += l;
	}
	assert_rel(c.reset_loss_kg, lost, 1e-3);
	as_campaign_free(&c);

	/* a rest of 10 min at constant mass (the compressor off): the next
	 * start holds the mass the last left, at a temperature no lower
	 * (equal until the receiver exchanges heat with the room at rest;
	 * then above it) */
	o.rest_s = 600.0;
	assert_int_equal(as_campaign_run(sc, &o, &c, err, sizeof err), 0);
	assert_int_equal(c.n, 3);
	assert_near(c.reset_loss_kg, 0.0, 0);
	for (int k = 1; k < c.n; k++) {
		const as_start_result *a = &c.starts[k - 1], *b = &c.starts[k];

		assert_rel(mass(sc, b->p_start, b->temp_start),
		           mass(sc, a->p_end, a->temp_end), 1e-6);
		assert_true(b->temp_start >= a->temp_end);
		assert_true(b->temp_start < room - 1.0 ||
		            b->p_start > a->p_end);
	}
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* Whether the button takes a start from bar on sc as study_prepare_at
 * (quick) or as_study_prepare (the full search) left it. */
static int
allowed_from(const as_scenario *base, double bar, int quick)
{
	as_scenario *sc = as_scenario_dup(base);
	char err[256], v[64];
	as_sim *s;
	int ok;

	snprintf(v, sizeof v, "%.6f bar", bar);
	set(sc, "tank.pressure", v);
	if (quick)
		assert_int_equal(study_prepare_at(sc, bar * BAR, err, sizeof err),
		                 0);
	else
		assert_int_equal(as_study_prepare(sc, err, sizeof err), 0);
	s = as_sim_new(sc, err, sizeof err);
	assert_non_null(s);
	ok = as_sim_can_start(s, err, sizeof err) == 0;
	as_sim_free(s);
	as_scenario_free(sc);
	return ok;
}

/* The search spared where one probe shows the interlock cannot refuse:
 * the same verdict as with the level searched, either side of it. */
static void
test_quick_prepare_agrees(void **state)
{
	static const double off[] = { -0.3, -0.06, -0.02, 0.02, 0.06, 0.3 };
	as_scenario *sc = tu_nominal();
	char err[256];
	double least, level;

	(void)state;
	assert_int_equal(as_least_start_pressure(sc, &least, err, sizeof err),
	                 0);
	level = (least + number(sc, "interlock.low_air_margin") * BAR) / BAR;
	for (size_t i = 0; i < sizeof off / sizeof off[0]; i++) {
		int full = allowed_from(sc, level + off[i], 0);

		assert_int_equal(full, off[i] > 0);
		assert_int_equal(allowed_from(sc, level + off[i], 1), full);
	}
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_size_then_live),
		cmocka_unit_test(test_campaign_stops_at_refusal),
		cmocka_unit_test(test_slip_leaves_the_level),
		cmocka_unit_test(test_between_starts),
		cmocka_unit_test(test_quick_prepare_agrees),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
