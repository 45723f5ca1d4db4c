/*
 * test_sensitivity.c - the one-at-a-time study against hand-made runs:
 * each row's two numbers are those of a start made by setting the
 * parameter to 0.9 and 1.1 times its value by hand (to 1e-9); the
 * rows come largest swing first; a catalogue scale of 1 changes nothing;
 * a parameter at zero is said, not varied; bad input is refused.
 */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/metrics.h"
#include "airstart/sensitivity.h"

static double
air_used_with(const char *name, const char *value)
{
	const char *kv[] = { name, value, NULL };
	as_sim *s = tu_sim_kv(name != NULL ? kv : NULL);
	char err[256];
	double v;
	const char *word;

	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err,
	                       sizeof err) < AS_ERR_STATE);
	assert_int_equal(as_metric_get(as_sim_metrics(s), "air_used_kg", &v,
	                               &word), 1);
	as_sim_free(s);
	return v;
}

static void
test_matches_hand_runs(void **state)
{
	const char *params[] = { "pipe.diameter", "engine.inertia",
	                         "friction.static" };
	as_scenario *sc = tu_nominal();
	as_sensitivity s;
	char err[256];

	(void)state;
	assert_int_equal(as_sensitivity_run(sc, "air_used_kg", params, 3, 0.1,
	                                    &s, err, sizeof err), 0);
	assert_int_equal(s.n, 3);
	assert_true(s.m_base == air_used_with(NULL, NULL));
	for (int i = 0; i < s.n; i++) {
		const as_sens_row *r = &s.row[i];
		double lo = 0, hi = 0;

		if (strcmp(r->param, "pipe.diameter") == 0) {
			lo = air_used_with(r->param, "32.4 mm");
			hi = air_used_with(r->param, "39.6 mm");
		} else if (strcmp(r->param, "engine.inertia") == 0) {
			lo = air_used_with(r->param, "351 kgm2");
			hi = air_used_with(r->param, "429 kgm2");
		} else {
			lo = air_used_with(r->param, "1260 Nm");
			hi = air_used_with(r->param, "1540 Nm");
		}
		/* the hand's "32.4 mm" and 0.9 x 36 mm may differ in the last
		 * bit of the SI value, no more */
		assert_rel(r->m_low, lo, 1e-9);
		assert_rel(r->m_high, hi, 1e-9);
		assert_rel(r->swing, fmax(fabs(lo - s.m_base), fabs(hi - s.m_base)),
		           1e-6);
		if (i > 0)
			assert_true(s.row[i - 1].swing >= r->swing);
	}
	/* the base, 8 points each, and the bisection of each jump */
	assert_true(s.sims >= 1 + 3 * (AS_SENS_PTS - 1));
	as_scenario_free(sc);
}

/* An interior point is a start made by hand at that value; the inertia's
 * jumps (an ignition on another stroke) are found, and a start by hand at
 * each end of a narrowed jump differs by the jump's size. */
static void
test_points_and_jumps(void **state)
{
	const char *params[] = { "engine.inertia" };
	as_scenario *sc = tu_nominal();
	as_sensitivity s;
	const as_sens_row *r;
	char err[256], v[32];

	(void)state;
	assert_int_equal(as_sensitivity_run(sc, "air_used_kg", params, 1, 0.1,
	                                    &s, err, sizeof err), 0);
	r = &s.row[0];
	assert_near(r->f[1], 0.925, 1e-12);
	assert_near(r->v[1], 360.75, 1e-9);
	assert_rel(r->m[1], air_used_with("engine.inertia", "360.75 kgm2"),
	           1e-9);
	assert_true(r->m[AS_SENS_MID] == s.m_base);
	assert_int_equal(r->smooth, 0);
	assert_int_equal(r->jump, 1);
	assert_true(r->njump >= 1);
	assert_non_null(strstr(r->shape, "air_used_kg jumps by"));
	assert_non_null(strstr(r->shape, "not smooth over the range"));
	for (int q = 0; q < r->njump; q++) {
		double a, b;

		assert_true(r->jump_v_hi[q] - r->jump_v_lo[q] < 1.0);
		snprintf(v, sizeof v, "%.17g kgm2", r->jump_v_lo[q]);
		a = air_used_with("engine.inertia", v);
		snprintf(v, sizeof v, "%.17g kgm2", r->jump_v_hi[q]);
		b = air_used_with("engine.inertia", v);
		assert_near(b - a, r->jump_size[q], 1e-9);
		/* a jump is far more than the slope gives over that width */
		assert_true(fabs(b - a) > 0.02);
	}
	as_scenario_free(sc);
}

/* The shape of made-up measures: a line and a parabola are smooth, a step
 * is a jump where it is, a point not reached is not smooth; two values
 * the same to six digits are no change. */
static void
test_shape(void **state)
{
	double line[AS_SENS_PTS], para[AS_SENS_PTS], step[AS_SENS_PTS];
	double hole[AS_SENS_PTS], cube[AS_SENS_PTS];
	as_sens_row r;
	int at[AS_SENS_JUMPS];

	(void)state;
	for (int j = 0; j < AS_SENS_PTS; j++) {
		double t = (j - AS_SENS_MID) / (double)AS_SENS_MID;

		line[j] = 4.0 + 0.3 * t;
		para[j] = 4.0 + 0.3 * t * t;
		cube[j] = 4.0 + 0.3 * t * t * t;
		step[j] = 4.0 + 0.01 * t + (j >= 6 ? 0.05 : 0.0);
		hole[j] = j == 2 ? NAN : line[j];
	}
	assert_int_equal(as_sens_shape(line, AS_SENS_PTS, &r, at), 0);
	assert_true(r.smooth && r.monotone && !r.jump);
	assert_int_equal(as_sens_shape(para, AS_SENS_PTS, &r, at), 0);
	assert_true(r.smooth && !r.monotone);
	assert_int_equal(as_sens_shape(cube, AS_SENS_PTS, &r, at), 0);
	assert_true(r.smooth && r.monotone);
	assert_int_equal(as_sens_shape(step, AS_SENS_PTS, &r, at), 1);
	assert_true(!r.smooth && r.jump && r.monotone);
	assert_int_equal(at[0], 5);
	assert_int_equal(as_sens_shape(hole, AS_SENS_PTS, &r, at), 0);
	assert_true(!r.smooth);
	assert_non_null(strstr(r.shape, "1 of the 9 points"));
	assert_true(as_sens_same_printed(1.86082, 1.860824));
	assert_false(as_sens_same_printed(1.86082, 1.86083));
	assert_true(as_sens_same_printed(NAN, NAN));
	assert_false(as_sens_same_printed(NAN, 1.0));
}

/* The defaults include the catalogue scales; more torque turns the engine
 * to fuel-on sooner, less later (the starter is what turns it). */
static void
test_catalogue_scales(void **state)
{
	const char *params[] = { AS_SENS_TORQUE };
	as_scenario *sc = tu_nominal();
	as_sensitivity s;
	char err[256];

	(void)state;
	assert_int_equal(as_sensitivity_run(sc, "t_fuel_on_s", params, 1, 0.1,
	                                    &s, err, sizeof err), 0);
	assert_true(s.row[0].m_low > s.m_base);
	assert_true(s.row[0].m_high < s.m_base);
	assert_int_equal(as_sensitivity_run(sc, "t_fuel_on_s", NULL, 0, 0.1, &s,
	                                    err, sizeof err), 0);
	assert_true(s.n >= 10);
	as_scenario_free(sc);
}

static void
test_refusals(void **state)
{
	const char *bad[] = { "friction.statc" };
	const char *choice[] = { "control.mode" };
	const char *zero[] = { "load.torque" };
	as_scenario *sc = tu_nominal();
	as_sensitivity s;
	char err[256];

	(void)state;
	assert_int_equal(as_sensitivity_run(sc, "outcome", NULL, 0, 0.1, &s, err,
	                                    sizeof err), -1);
	assert_non_null(strstr(err, "not a measure"));
	assert_int_equal(as_sensitivity_run(sc, "air_used_kg", bad, 1, 0.1, &s,
	                                    err, sizeof err), -1);
	assert_non_null(strstr(err, "did you mean friction.static"));
	assert_int_equal(as_sensitivity_run(sc, "air_used_kg", choice, 1, 0.1,
	                                    &s, err, sizeof err), -1);
	assert_int_equal(as_sensitivity_run(sc, "air_used_kg", zero, 1, 1.5, &s,
	                                    err, sizeof err), -1);
	assert_int_equal(as_sensitivity_run(sc, "air_used_kg", zero, 1, 0.1, &s,
	                                    err, sizeof err), 0);
	assert_true(isnan(s.row[0].swing));
	assert_non_null(strstr(s.row[0].note, "zero"));
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_matches_hand_runs),
		cmocka_unit_test(test_catalogue_scales),
		cmocka_unit_test(test_points_and_jumps),
		cmocka_unit_test(test_shape),
		cmocka_unit_test(test_refusals),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
