/*
 * test_plant_soft.c - engines of a plant that run past a synchronisation
 * instead of having a step cut there (plant.c, sim_run_past, sim_probe):
 * the state read inside the step that crossed a time is the state a run
 * landing there reaches; a run past a time ends on the first step's end
 * after it; at every stop each engine's clock is the plant's; the books of
 * four engines apart close; the run to the end takes fewer steps than one
 * stopped every 70 ms, and gives the same figures to the coupling's error.
 * Run from the project root.
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/plant.h"
#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/plant_impl.h"

static int
setup(void **state)
{
	(void)state;
	return plant_tmp_setup("soft");
}

static int
teardown(void **state)
{
	(void)state;
	return plant_tmp_teardown();
}

/* A C26 start 1.5 s in, on its own. */
static as_sim *
started_c26(void)
{
	char err[600];
	as_scenario *sc = as_scenario_load("scenarios/c26-33l9.ini", err,
	                                   sizeof err);
	as_sim *s;

	if (sc == NULL)
		fail_msg("%s", err);
	if ((s = as_sim_new(sc, err, sizeof err)) == NULL)
		fail_msg("%s", err);
	as_scenario_free(sc);
	if (as_sim_start(s, err, sizeof err) != 0 ||
	    as_sim_run(s, AS_RUN_TIME, 1.5, AS_EV_START, err, sizeof err) !=
	    AS_OK)
		fail_msg("%s", err);
	return s;
}

/* Read inside the step that crossed it, a time's state is the one a run
 * that lands there reaches, to the dense output's order (the landing cuts
 * a step the other does not take: they differ by the integrator's error,
 * 4e-9 kg here, not more). */
static void
probe_is_the_landed_state(void **state)
{
	char err[600];
	as_sim *a = started_c26(), *b = as_sim_dup(a);
	double t = a->t + 0.1234, m, air;
	(void)state;

	assert_non_null(b);
	assert_int_equal(sim_run_past(a, t, t + 1.0, err, sizeof err), AS_OK);
	/* past t by less than the step that crossed it */
	assert_true(a->t > t && a->kept.valid && a->kept.t0 <= t &&
	            a->t - t <= a->kept.h + 1e-12);
	assert_int_equal(as_sim_run(b, AS_RUN_TIME, t - b->t, AS_EV_START, err,
	                            sizeof err), AS_OK);
	assert_near(b->t, t, 1e-12);
	assert_int_equal(sim_probe(a, t, &m, &air), 0);
	assert_near(m, b->y[Y_MASS], 1e-7 * b->y[Y_MASS]);
	assert_near(air, b->y[Y_AIR], 1e-7 * b->y[Y_AIR]);
	/* at its own clock: the state itself */
	assert_int_equal(sim_probe(a, a->t, &m, &air), 0);
	assert_true(m == a->y[Y_MASS] && air == a->y[Y_AIR]);
	/* before its last step, or after its clock: not known */
	assert_int_equal(sim_probe(a, a->kept.t0 - 1e-3, &m, &air), -1);
	assert_int_equal(sim_probe(a, a->t + 1e-3, &m, &air), -1);
	/* a run past a time is bounded by its landing time */
	assert_int_equal(sim_run_past(a, a->t + 0.5, a->t + 0.2, err,
	                              sizeof err), AS_ERR_ARG);
	as_sim_free(a);
	as_sim_free(b);
}

/* Four C26 sets on two receivers, each at its own crank angle. */
static as_plant_desc *
apart_plant(void)
{
	char text[4 * (PATH_MAX + 120) + 1024], path[128], err[800];
	int n;
	as_plant_desc *d;

	n = snprintf(text, sizeof text, "[plant]\nname = apart\n\n"
	             "[receiver R1]\nvolume = 2 m3\npressure = 30 bar\n"
	             "temperature = 318 K\n\n[receiver R2]\nvolume = 2 m3\n"
	             "pressure = 30 bar\ntemperature = 318 K\n\n");
	for (int i = 0; i < 4; i++)
		n += snprintf(text + n, sizeof text - (size_t)n, "[engine G%d]\n"
		              "scenario = %s\nrole = genset\ndraws = R1 R2\n"
		              "set = engine.crank_angle %d deg\n\n", i + 1, c26,
		              90 * i);
	snprintf(path, sizeof path, "%s/apart.ini", tmpdir);
	if ((d = as_plant_desc_parse(text, path, err, sizeof err)) == NULL)
		fail_msg("%s", err);
	return d;
}

static long
steps_of(const as_plant *p)
{
	long n = 0;

	for (int i = 0; i < 4; i++)
		n += as_sim_steps(as_plant_sim(p, i));
	return n;
}

/* At a stop every engine's clock is the plant's; between two the books
 * close all the same. */
static void
stops_land_every_engine(void **state)
{
	as_plant_desc *d = apart_plant();
	as_plant *p = new_ok(d);
	char err[600];
	double m0 = 0.0, m1 = 0.0, m, used = 0.0;
	as_plant_books b;
	(void)state;

	for (int r = 0; r < 2; r++) {
		as_plant_receiver_state(p, r, NULL, NULL, &m);
		m0 += m;
	}
	for (int i = 0; i < 4; i++)
		assert_int_equal(as_plant_start(p, i, err, sizeof err), 0);
	/* 1.234 s is no synchronisation: the last interval is cut to it */
	assert_int_equal(as_plant_run(p, 1.234, err, sizeof err), AS_OK);
	assert_near(as_plant_time(p), 1.234, 1e-12);
	for (int i = 0; i < 4; i++)
		assert_near(p->t0[i] + as_plant_sim(p, i)->t, as_plant_time(p),
		            1e-9);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	for (int i = 0; i < 4; i++) {
		const as_metrics *mt = as_sim_metrics(as_plant_sim(p, i));
		assert_true(mt->success);
		used += mt->air_used_kg;
		assert_near(p->t0[i] + as_plant_sim(p, i)->t, as_plant_time(p),
		            1e-9);
	}
	for (int r = 0; r < 2; r++) {
		as_plant_receiver_state(p, r, NULL, NULL, &m);
		m1 += m;
	}
	as_plant_books_get(p, &b);
	/* what left the receivers is what the starters drew: every
	 * kilogram read inside a step is one the next interval does not read
	 * again */
	assert_rel(m0 - m1 + b.compressed, used, 1e-9);
	assert_rel(b.receivers_lost, b.starters + b.leaks, 1e-12);
	assert_near(b.leaks, 0.0, 1e-9);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* The run to the end lets the engines run past the synchronisations; a
 * run stopped every 70 ms lands them at each stop: the same starts to the
 * coupling's error, and the stops cost steps. */
static void
running_past_saves_steps(void **state)
{
	as_plant_desc *d = apart_plant();
	as_plant *p = new_ok(d), *q = new_ok(d);
	char err[600];
	long whole, stopped;
	(void)state;

	for (int i = 0; i < 4; i++) {
		assert_int_equal(as_plant_start(p, i, err, sizeof err), 0);
		assert_int_equal(as_plant_start(q, i, err, sizeof err), 0);
	}
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	while (as_plant_time(q) < as_plant_time(p) - 1e-9)
		assert_int_equal(as_plant_run(q, fmin(0.07, as_plant_time(p) -
		                                      as_plant_time(q)), err,
		                              sizeof err), AS_OK);
	whole = steps_of(p);
	stopped = steps_of(q);
	/* 92 stops of four engines, most cutting a step of each: 1877 steps
	 * against 2118 */
	assert_true(whole + 150 < stopped);
	for (int i = 0; i < 4; i++) {
		const as_metrics *a = as_sim_metrics(as_plant_sim(p, i));
		const as_metrics *c = as_sim_metrics(as_plant_sim(q, i));
		assert_true(a->success && c->success);
		assert_near(a->t_fuel_on_s, c->t_fuel_on_s, 1e-4);
		assert_near(a->t_end_s, c->t_end_s, 1e-4);
		assert_near(a->air_used_kg, c->air_used_kg, 1e-3);
	}
	as_plant_free(p);
	as_plant_free(q);
	as_plant_desc_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(probe_is_the_landed_state),
		cmocka_unit_test(stops_land_every_engine),
		cmocka_unit_test(running_past_saves_steps),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
