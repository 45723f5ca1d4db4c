/*
 * test_campaign.c - the campaigns: the bottle's mass balance over every
 * start of a consecutive-start campaign, its cost (one simulation per
 * start), drawn crank angles, compare, sweep specs and sweep determinism
 * across thread counts, and the class-rule sizing bisection.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "sim/campaign_impl.h"
#include "sim/rng.h"
#include "sim/scenario_impl.h"
#include "sim/sweep_impl.h"

static void
set(as_scenario *sc, const char *name, const char *value)
{
	char err[256];

	if (as_scenario_set(sc, name, value, err, sizeof err) != 0)
		fail_msg("set %s %s: %s", name, value, err);
}

/* The thesis case of Sections 6.7.1 and 6.8.3: 1.5 m3 at 30 bar. */
static as_scenario *
thesis_case(void)
{
	as_scenario *sc = tu_nominal();

	set(sc, "tank.volume", "1.5 m3");
	set(sc, "tank.pressure", "30 bar");
	return sc;
}

static void
run_campaign(const as_scenario *sc, const as_campaign_opts *o,
             as_campaign *c)
{
	char err[256];

	if (as_campaign_run(sc, o, c, err, sizeof err) != 0)
		fail_msg("campaign: %s", err);
}

/* Bottle mass from its gauge pressure and temperature, p V = m R T. */
static double
bottle_mass(const as_params *p, double p_gauge, double temp)
{
	return (p_gauge + p->p_atm_abs) * p->tank_volume /
	       (p->gas_constant * temp);
}

/* Every start takes out of the bottle exactly the air it reports used,
 * and the next start begins at the pressure the last one ended with, at
 * the initial temperature. */
static void
test_mass_balance(void **state)
{
	as_scenario *sc = thesis_case();
	as_campaign_opts o;
	as_campaign c;

	(void)state;
	as_campaign_opts_default(&o);
	o.max_starts = 4;
	run_campaign(sc, &o, &c);
	assert_int_equal(c.n, 4);
	for (int k = 0; k < c.n; k++) {
		const as_start_result *r = &c.starts[k];
		double m0 = bottle_mass(&sc->p, r->p_start, r->temp_start);
		double m1 = bottle_mass(&sc->p, r->p_end, r->temp_end);

		assert_true(r->m.success);
		assert_rel(m0 - m1, r->m.air_used_kg, 1e-9);
		assert_rel(r->m.air_used_m3, r->m.air_used_kg / 1.2, 1e-12);
		assert_near(r->temp_start, sc->p.tank_temperature, 0.0);
		assert_rel(r->m.bottle_start_bar, r->p_start / 1e5, 1e-12);
		/* the engine recomputes the gauge pressure from the mass:
		 * equal to round-off */
		if (k > 0)
			assert_rel(r->p_start, c.starts[k - 1].p_end, 1e-13);
	}
	assert_near(c.starts[0].p_start, 30e5, 1e-6);
	/* the campaign's total is the sum of the bottle's losses per start
	 * (the temperature is reset between starts, so not start-to-end) */
	{
		double lost = 0.0;
		for (int k = 0; k < c.n; k++)
			lost += bottle_mass(&sc->p, c.starts[k].p_start,
			                    c.starts[k].temp_start) -
			        bottle_mass(&sc->p, c.starts[k].p_end,
			                    c.starts[k].temp_end);
		assert_rel(c.air_used_kg, lost, 1e-9);
		assert_rel(c.air_used_m3, c.air_used_kg / 1.2, 1e-12);
	}
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* With --keep-temperature the next start inherits the cooled bottle. */
static void
test_keep_temperature(void **state)
{
	as_scenario *sc = thesis_case();
	as_campaign_opts o;
	as_campaign c;

	(void)state;
	as_campaign_opts_default(&o);
	o.max_starts = 2;
	o.keep_temperature = 1;
	run_campaign(sc, &o, &c);
	assert_int_equal(c.n, 2);
	assert_true(c.starts[0].temp_end < c.starts[0].temp_start);
	assert_true(c.starts[1].temp_start == c.starts[0].temp_end);
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* A six-start campaign is six simulations, not more: each start, made
 * again on its own from the bottle the campaign gave it, takes the very
 * integrator steps and air the campaign reports for it, and the totals
 * are the sums of those independent runs (a rerun or a lost start would
 * show in them). */
static void
test_six_starts_cost_six(void **state)
{
	as_scenario *sc = thesis_case();
	as_campaign_opts o;
	as_campaign c;
	long steps = 0;
	double air = 0.0;
	char err[256];

	(void)state;
	/* six starts of 1.5 m3 from 30 bar reach below the low-air
	 * interlock's level: counted past it here, the cost is the point */
	set(sc, "interlock.low_air", "off");
	as_campaign_opts_default(&o);
	o.max_starts = 6;
	run_campaign(sc, &o, &c);
	assert_int_equal(c.n, 6);
	for (int k = 0; k < c.n; k++) {
		as_scenario *one = as_scenario_dup(sc);
		as_start_result r;

		/* the campaign sets the bottle to where the last start ended
		 * (p_start is that, recomputed from the mass: round-off off) */
		if (k > 0)
			assert_int_equal(campaign_set_number(one, "tank.pressure",
			                 c.starts[k - 1].p_end, err, sizeof err), 0);
		assert_int_equal(as_start_once(one, &r, err, sizeof err), 0);
		assert_int_equal(r.steps, c.starts[k].steps);
		assert_true(r.m.air_used_kg == c.starts[k].m.air_used_kg);
		steps += r.steps;
		air += r.m.air_used_kg;
		as_scenario_free(one);
	}
	assert_int_equal(c.sims, 6);
	assert_int_equal(c.steps, steps);
	assert_rel(c.air_used_kg, air, 1e-15);
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* With the low-air interlock off, until the bottle gives out: the last
 * start fails, the others succeed, and starts_ok counts them. */
static void
test_until_failure(void **state)
{
	as_scenario *sc = tu_nominal();
	as_campaign_opts o;
	as_campaign c;

	(void)state;
	set(sc, "interlock.low_air", "off");
	as_campaign_opts_default(&o);
	run_campaign(sc, &o, &c);
	assert_true(c.failed);
	assert_true(c.n >= 2 && c.n < o.max_starts);
	assert_int_equal(c.starts_ok, c.n - 1);
	assert_false(c.starts[c.n - 1].m.success);
	for (int k = 0; k < c.starts_ok; k++)
		assert_true(c.starts[k].m.success);
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* Drawn angles: on [0, 720) deg, the same for the same seed, start k's
 * angle from stream k whatever ran before. */
static void
test_random_angle(void **state)
{
	as_scenario *sc = thesis_case();
	as_campaign_opts o;
	as_campaign a, b, c;

	(void)state;
	as_campaign_opts_default(&o);
	o.max_starts = 3;
	o.angle = AS_ANGLE_RANDOM;
	o.seed = 42;
	run_campaign(sc, &o, &a);
	run_campaign(sc, &o, &b);
	o.seed = 43;
	run_campaign(sc, &o, &c);
	for (int k = 0; k < 3; k++) {
		double phi = a.starts[k].crank_angle;

		assert_true(phi >= 0.0 && phi < 4.0 * M_PI);
		assert_true(phi == b.starts[k].crank_angle);
		assert_true(phi != c.starts[k].crank_angle);
		assert_true(a.starts[k].m.air_used_kg ==
		            b.starts[k].m.air_used_kg);
	}
	assert_true(a.starts[0].crank_angle != a.starts[1].crank_angle);
	as_campaign_free(&a);
	as_campaign_free(&b);
	as_campaign_free(&c);
	as_scenario_free(sc);
}

/* The generator: reproducible, independent streams, sane moments. */
static void
test_rng(void **state)
{
	rng_state a, b, c;
	double s = 0, s2 = 0, n1 = 0, n2 = 0;
	enum { N = 20000 };

	(void)state;
	rng_seed(&a, 7, 0);
	rng_seed(&b, 7, 0);
	rng_seed(&c, 7, 1);
	assert_true(rng_next(&a) == rng_next(&b));
	assert_true(rng_next(&a) != rng_next(&c));
	for (int i = 0; i < N; i++) {
		double u = rng_uniform(&a), z = rng_normal(&b);

		assert_true(u >= 0.0 && u < 1.0);
		s += u;
		s2 += u * u;
		n1 += z;
		n2 += z * z;
	}
	assert_near(s / N, 0.5, 0.01);
	assert_near(s2 / N - 0.25, 1.0 / 12.0, 0.005);
	assert_near(n1 / N, 0.0, 0.03);
	assert_near(n2 / N, 1.0, 0.03);
}

/* Compare: row 0 is the start button, rows follow whole revolutions,
 * each mode ends with a final row and its metrics are those of a start
 * run straight to its outcome. */
static void
test_compare(void **state)
{
	static const char *const modes[] = { "onoff", "fixed" };
	as_scenario *sc = tu_nominal();
	as_start_result once;
	as_compare c;
	char err[256];

	(void)state;
	if (as_compare_run(sc, 2, modes, 200, NULL, &c, err, sizeof err) != 0)
		fail_msg("compare: %s", err);
	assert_int_equal(c.nmodes, 2);
	assert_true(c.nrevs > 5 && c.nrevs < 200);
	for (int m = 0; m < 2; m++) {
		int last = 0;

		assert_near(as_compare_at(&c, 0, m)->t, 0.0, 0.0);
		assert_true(c.metrics[m].ended);
		for (int k = 1; k <= c.nrevs; k++)
			if (as_compare_at(&c, k, m) != NULL)
				last = k;
		/* whole revolutions, to the accuracy of a located event
		 * (about 1e-6 rev with the default 20 deg steps) */
		for (int k = 1; k < last; k++)
			assert_near(as_compare_at(&c, k, m)->purge_revs, k, 1e-5);
		/* the last row: the outcome, and the release valve shut
		 * behind it (its delay plus at most a full closing) */
		assert_true(as_compare_at(&c, last, m)->t >=
		            c.metrics[m].t_end_s - 1e-9);
		assert_true(as_compare_at(&c, last, m)->t <=
		            c.metrics[m].t_end_s + sc->p.valve_delay +
		            sc->p.valve_close_time + 1e-9);
	}
	if (as_start_once(sc, &once, err, sizeof err) != 0)
		fail_msg("start: %s", err);
	assert_true(c.metrics[0].success == once.m.success);
	assert_rel(c.metrics[0].air_used_kg, once.m.air_used_kg, 1e-4);
	assert_true(c.metrics[1].air_used_kg < c.metrics[0].air_used_kg);
	as_compare_free(&c);
	as_scenario_free(sc);
}

static void
sweep_add(as_sweep *sw, const char *spec)
{
	char err[256];

	if (as_sweep_add(sw, spec, err, sizeof err) != 0)
		fail_msg("sweep_add %s: %s", spec, err);
}

static void
sweep_add_fails(as_sweep *sw, const char *spec, const char *says)
{
	char err[256] = "";

	assert_int_equal(as_sweep_add(sw, spec, err, sizeof err), -1);
	if (strstr(err, says) == NULL)
		fail_msg("sweep_add %s: '%s' does not say '%s'", spec, err, says);
}

/* Grids include both ends, lists keep their order, the last parameter
 * runs fastest, units apply, and bad specs are refused with a reason. */
static void
test_sweep_specs(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *sw = as_sweep_new(sc);
	sweep_row row;

	(void)state;
	sweep_add(sw, "control.mode=onoff,fixed");
	sweep_add(sw, "tank.pressure=15..30/6");
	sweep_add(sw, "tank.volume=500 l, 1.5m3");
	as_sweep_set_repeat(sw, 2);
	assert_int_equal(as_sweep_count(sw), 2 * 6 * 2 * 2);
	memset(&row, 0, sizeof row);
	sweep_row_values(sw, 0, &row);
	assert_int_equal(row.pick[0], 0);
	assert_near(row.value[1], 15e5, 1e-6);
	assert_near(row.value[2], 0.5, 1e-12);
	sweep_row_values(sw, 1, &row);       /* the repeat of row 0 */
	assert_near(row.value[2], 0.5, 1e-12);
	sweep_row_values(sw, 2, &row);
	assert_near(row.value[2], 1.5, 1e-12);
	sweep_row_values(sw, 4, &row);
	assert_near(row.value[1], 18e5, 1e-6);
	sweep_row_values(sw, 47, &row);
	assert_int_equal(row.pick[0], 1);
	assert_true(row.value[1] == 30e5);
	assert_near(row.value[2], 1.5, 1e-12);
	as_sweep_free(sw);

	sw = as_sweep_new(sc);
	sweep_add(sw, "tank.pressure=200..400/3 psi");
	sweep_add(sw, "engine.crank_angle=uniform(0, 80deg)");
	sweep_add(sw, "engine.cylinders=6,8,9");
	sweep_add(sw, "tank.temperature=normal(20 degC,5)");
	sweep_row_values(sw, 3, &row);      /* cylinders run fastest */
	assert_near(row.value[0], 300 * 6894.757293168361, 1e-6);
	assert_true(row.value[1] >= 0 && row.value[1] < 80 * M_PI / 180);
	assert_near(row.value[2], 6, 0);
	assert_near(row.value[3], 293.15, 30);
	sweep_add_fails(sw, "tank.pressure=1,2", "varied twice");
	sweep_add_fails(sw, "tank.presure=1,2", "did you mean 'tank.pressure'");
	sweep_add_fails(sw, "tank.volume=1..2", "A..B/N");
	sweep_add_fails(sw, "tank.volume=1..2/0", "point count");
	sweep_add_fails(sw, "tank.volume=1,500", "tank.volume");
	sweep_add_fails(sw, "tank.volume=2 bar", "volume");
	sweep_add_fails(sw, "fuel.logic=uniform(1,2)", "list");
	sweep_add_fails(sw, "fuel.logic=time,sometimes", "fuel.logic");
	sweep_add_fails(sw, "control.setpoint=uniform(30,20)", "A <= B");
	sweep_add_fails(sw, "nothing", "PARAM=SPEC");
	as_sweep_free(sw);
	as_scenario_free(sc);
}

/* The CSV text of a sweep run with the given thread count. */
static char *
sweep_csv(const as_scenario *sc, int threads, int campaign)
{
	as_sweep *sw = as_sweep_new(sc);
	as_campaign_opts o;
	char err[256], line[4096];
	size_t used = 0, cap = 1 << 16;
	char *text = malloc(cap);

	sweep_add(sw, "tank.pressure=uniform(15,30)");
	sweep_add(sw, "engine.crank_angle=uniform(0,80 deg)");
	as_sweep_set_repeat(sw, campaign ? 2 : 6);
	as_sweep_set_seed(sw, 2024);
	as_sweep_set_threads(sw, threads);
	if (campaign) {
		as_campaign_opts_default(&o);
		o.max_starts = 3;
		o.angle = AS_ANGLE_RANDOM;
		as_sweep_set_campaign(sw, &o);
	}
	if (as_sweep_run(sw, NULL, NULL, err, sizeof err) != 0)
		fail_msg("sweep: %s", err);
	assert_int_equal(as_sweep_threads_used(sw), threads);
	used = (size_t)as_sweep_csv_header(sw, text, cap);
	for (long i = 0; i < as_sweep_count(sw); i++) {
		int n = as_sweep_csv_row(sw, i, line, sizeof line);

		assert_true(n > 0 && (size_t)n < sizeof line);
		assert_true(used + (size_t)n < cap);
		memcpy(text + used, line, (size_t)n + 1);
		used += (size_t)n;
	}
	as_sweep_free(sw);
	return text;
}

/* The same seed gives the same bytes with one thread and with two. */
static void
test_sweep_threads(void **state)
{
	as_scenario *sc = tu_nominal();
	char *one = sweep_csv(sc, 1, 0), *two = sweep_csv(sc, 2, 0);

	(void)state;
	assert_string_equal(one, two);
	assert_true(strncmp(one, "tank.pressure_bar,engine.crank_angle_deg,"
	                    "outcome,", 41) == 0);
	free(one);
	free(two);
	one = sweep_csv(sc, 1, 1);
	two = sweep_csv(sc, 2, 1);
	assert_string_equal(one, two);
	assert_non_null(strstr(one, ",starts_ok,starts,air_used_kg,"));
	free(one);
	free(two);
	as_scenario_free(sc);
}

/* Three runs: the success rate counts successes, the air quantiles the
 * starts made.  With the low-air interlock on the 5 bar run is refused as
 * at the start button (no start, no air): the median is the mean of the
 * other two; with it off the start is made and fails, and the median is
 * the middle one. */
static void
test_sweep_summary(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep_summary s;
	char err[256];
	double air[3];

	(void)state;
	for (int off = 0; off < 2; off++) {
		as_sweep *sw;
		const as_metrics *m0;

		if (off)
			set(sc, "interlock.low_air", "off");
		sw = as_sweep_new(sc);
		sweep_add(sw, "tank.pressure=5,20,30");
		if (as_sweep_run(sw, NULL, NULL, err, sizeof err) != 0)
			fail_msg("sweep: %s", err);
		as_sweep_summarize(sw, &s);
		for (int i = 0; i < 3; i++)
			air[i] = as_sweep_metrics(sw, i)->air_used_kg;
		m0 = as_sweep_metrics(sw, 0);
		assert_int_equal(s.runs, 3);
		assert_int_equal(s.starts, 3);
		assert_int_equal(s.ok, 2);       /* 5 bar cannot turn it */
		assert_near(s.success_rate, 2.0 / 3.0, 1e-12);
		assert_int_equal(s.n_fuel_on, 2);
		if (!off) {
			assert_false(m0->started);
			assert_non_null(strstr(m0->reason, "low-air interlock"));
			assert_near(s.air_kg[1], 0.5 * (air[1] + air[2]), 1e-12);
			assert_near(s.air_kg[0], air[1] + 0.05 * (air[2] - air[1]),
			            1e-12);
		} else {
			assert_true(m0->started && m0->ended && !m0->success);
			assert_near(s.air_kg[1], air[1], 0);
			assert_true(s.air_kg[0] > air[0] && s.air_kg[0] < air[1]);
		}
		as_sweep_free(sw);
	}
	as_scenario_free(sc);
}

static void
test_sweep_points(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sweep *sw = as_sweep_new(sc);
	as_sweep_summary s;
	char err[256], label[256];
	static const char *const want[4] = {
		"control.mode=onoff tank.pressure=20 bar",
		"control.mode=onoff tank.pressure=28 bar",
		"control.mode=pid tank.pressure=20 bar",
		"control.mode=pid tank.pressure=28 bar",
	};

	(void)state;
	sweep_add(sw, "control.mode=onoff,pid");
	sweep_add(sw, "tank.pressure=20,28");
	sweep_add(sw, "friction.static_scale=uniform(0.9,1.1)");
	as_sweep_set_repeat(sw, 3);
	if (as_sweep_run(sw, NULL, NULL, err, sizeof err) != 0)
		fail_msg("sweep: %s", err);
	assert_int_equal(as_sweep_points(sw), 4);
	for (int g = 0; g < 4; g++) {
		double a[3], lo, hi, mid;
		int ok = 0;

		for (int r = 0; r < 3; r++) {
			const as_metrics *m = as_sweep_metrics(sw, g * 3 + r);

			a[r] = m->air_used_kg;
			ok += m->success;
		}
		lo = fmin(a[0], fmin(a[1], a[2]));
		hi = fmax(a[0], fmax(a[1], a[2]));
		/* the one that is neither (ties give the same value) */
		mid = a[0] != lo && a[0] != hi ? a[0] :
		      a[1] != lo && a[1] != hi ? a[1] :
		      a[2] != lo && a[2] != hi ? a[2] :
		      (a[0] == a[1] || a[0] == a[2]) ? a[0] : a[1];
		as_sweep_summarize_point(sw, g, &s);
		assert_int_equal(s.runs, 3);
		assert_int_equal(s.starts, 3);
		assert_int_equal(s.ok, ok);
		assert_near(s.air_kg[1], mid, 0);
		as_sweep_point_label(sw, g, label, sizeof label);
		assert_string_equal(label, want[g]);
	}
	/* past the end: nothing */
	as_sweep_summarize_point(sw, 4, &s);
	assert_int_equal(s.runs, 0);
	assert_int_equal(as_sweep_point_label(sw, 4, label, sizeof label), 0);
	assert_string_equal(label, "");
	as_sweep_free(sw);
	as_scenario_free(sc);
}

static int
starts_at(const as_scenario *sc, double volume, double p, int n)
{
	as_scenario *s = as_scenario_dup(sc);
	as_campaign_opts o;
	as_campaign c;
	char v[64];
	int ok;

	snprintf(v, sizeof v, "%.17g", volume);
	set(s, "tank.volume", v);
	snprintf(v, sizeof v, "%.17g Pa", p);
	set(s, "tank.pressure", v);
	as_campaign_opts_default(&o);
	o.max_starts = n;
	run_campaign(s, &o, &c);
	ok = c.starts_ok;
	as_campaign_free(&c);
	as_scenario_free(s);
	return ok;
}

/* Two starts from 24.9 bar: the thesis's 0.5 m3 bottle gives two, and
 * the bisection lands within its tolerance of the least volume that
 * does. */
static void
test_sizing(void **state)
{
	as_scenario *sc = tu_nominal();
	as_size_opts o;
	as_size_result r;
	char err[256];

	(void)state;
	as_size_opts_default(&o, 2);
	o.p_from = 24.9e5;
	if (as_size_run(sc, &o, &r, err, sizeof err) != 0)
		fail_msg("size: %s", err);
	assert_true(r.found);
	assert_true(r.volume - r.volume_fail <= o.tol);
	assert_true(r.volume > 0.3 && r.volume <= 0.6);
	assert_int_equal(starts_at(sc, r.volume, o.p_from, 2), 2);
	assert_true(starts_at(sc, r.volume - o.tol, o.p_from, 2) < 2);
	assert_true(r.campaigns >= 3);
	/* every campaign tried is kept for a plot: the first at the
	 * scenario's volume, each one's starts what a campaign there gives
	 * (at most N), the answer and the largest failing volume among them */
	assert_int_equal(r.nprobes, r.campaigns);
	assert_true(r.probe[0].volume == sc->p.tank_volume);
	{
		int at_found = 0, at_fail = 0;

		for (int i = 0; i < r.nprobes; i++) {
			const as_size_probe *p = &r.probe[i];

			assert_true(p->starts >= 0 && p->starts <= 2);
			assert_true((p->starts >= 2) == (p->volume >= r.volume));
			at_found += p->volume == r.volume;
			at_fail += p->volume == r.volume_fail;
		}
		assert_int_equal(at_found, 1);
		assert_int_equal(at_fail, 1);
		assert_int_equal(starts_at(sc, r.probe[1].volume, o.p_from, 2),
		                 r.probe[1].starts);
	}
	as_scenario_free(sc);
}

/* A rule no bottle meets says so instead of looping. */
static void
test_sizing_impossible(void **state)
{
	as_scenario *sc = tu_nominal();
	as_size_opts o;
	as_size_result r;
	char err[256];

	(void)state;
	as_size_opts_default(&o, 1);
	o.p_from = 5e5;                     /* cannot break the engine away */
	o.v_max = 2.0;
	if (as_size_run(sc, &o, &r, err, sizeof err) != 0)
		fail_msg("size: %s", err);
	assert_false(r.found);
	assert_int_equal(r.starts_at_max, 0);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_mass_balance),
		cmocka_unit_test(test_keep_temperature),
		cmocka_unit_test(test_six_starts_cost_six),
		cmocka_unit_test(test_until_failure),
		cmocka_unit_test(test_random_angle),
		cmocka_unit_test(test_rng),
		cmocka_unit_test(test_compare),
		cmocka_unit_test(test_sweep_specs),
		cmocka_unit_test(test_sweep_threads),
		cmocka_unit_test(test_sweep_summary),
		cmocka_unit_test(test_sweep_points),
		cmocka_unit_test(test_sizing),
		cmocka_unit_test(test_sizing_impossible),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
