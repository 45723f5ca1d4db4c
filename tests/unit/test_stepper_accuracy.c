/*
 * test_stepper_accuracy.c - the stepper's events where a much finer run
 * puts them: steps in crank angle that end on the valve events, roots
 * located inside steps, and a threshold the speed passes only on the
 * crest of its ripple.
 *
 * The reference is the same model integrated with the tolerance 1000x
 * tighter and at most 1 deg a step: independent of how the default steps
 * fall, so a located event the default misses or puts elsewhere shows as
 * a time apart from the reference's.
 */
#include "testutil.h"

#include "airstart/metrics.h"
#include "airstart/physics.h"
#include "sim/integrator.h"

/* The nominal engine under kv (NULL-terminated name, value pairs), with
 * the solver fine or as set, its start button pressed. */
static as_sim *
pressed(const char *const *kv, int fine)
{
	const char *all[64];
	char err[256];
	int n = 0;
	as_sim *s;

	for (; kv != NULL && kv[0] != NULL && n < 56; kv += 2) {
		all[n++] = kv[0];
		all[n++] = kv[1];
	}
	if (fine) {
		all[n++] = "solver.rtol";
		all[n++] = "1e-9";
		all[n++] = "solver.max_step";
		all[n++] = "1 deg";
	}
	all[n] = NULL;
	s = tu_sim_kv(all);
	if (as_sim_start(s, err, sizeof err) != 0)
		fail_msg("start: %s", err);
	return s;
}

static void
run_to_outcome(as_sim *s)
{
	char err[256];

	if (as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, sizeof err) >=
	    AS_ERR_STATE)
		fail_msg("run: %s", err);
}

/* One start to its end under kv, the solver fine or as set; the metrics
 * copied out. */
static as_metrics
start_metrics(const char *const *kv, int fine)
{
	as_sim *s = pressed(kv, fine);
	as_metrics m;

	run_to_outcome(s);
	m = *as_sim_metrics(s);
	as_sim_free(s);
	return m;
}

/* An event time as the default solver has it against the fine one's:
 * within 1 ms, both reached or both not. */
static void
same_time(double got, double want, const char *what)
{
	if (isnan(want) && isnan(got))
		return;
	if (!(fabs(got - want) <= 1e-3))
		fail_msg("%s: %.6f s, the fine run %.6f s", what, got, want);
}

static void
check_against_fine(const char *const *kv)
{
	as_metrics a = start_metrics(kv, 0), b = start_metrics(kv, 1);

	assert_int_equal(a.success, b.success);
	same_time(a.t_fuel_on_speed_s, b.t_fuel_on_speed_s, "fuel-on speed");
	same_time(a.t_fuel_on_s, b.t_fuel_on_s, "fuel-on");
	same_time(a.t_ignition_s, b.t_ignition_s, "ignition");
	same_time(a.t_disengage_s, b.t_disengage_s, "disengage");
	same_time(a.t_end_s, b.t_end_s, "outcome");
	assert_rel(a.air_used_kg, b.air_used_kg, 1e-4);
	assert_near(a.max_rpm, b.max_rpm, 0.01);
}

/* Every control mode under both fuel logics: each start's events within
 * 1 ms of the fine run's, its air within 0.01 %, its peak within 0.01
 * rpm (the angle steps land on the valve events; the crank-purge logic
 * ends the purge on an angle step too). */
static void
test_modes_match_fine_run(void **state)
{
	static const char *const modes[] = {
		"onoff", "fixed", "dual", "pid", "pid-aw", "smc"
	};
	static const char *const logics[] = { "time", "crank" };

	(void)state;
	for (int m = 0; m < 6; m++)
		for (int l = 0; l < 2; l++) {
			const char *kv[] = { "control.mode", modes[m],
			                     "fuel.logic", logics[l], NULL };

			check_against_fine(kv);
		}
}

/* With friction 1.8 times and 20 bar the speed first reaches the
 * fuel-on speed on a crest of its ripple and falls back below it within
 * one step: both ends of that step are short of the threshold, and only
 * the crest inside it shows the crossing (a stepper that looked at step
 * ends only met it 0.13 s later, on another crest). */
static void
test_threshold_met_on_a_ripple_crest(void **state)
{
	const char *kv[] = { "tank.pressure", "20 bar", "friction.scale",
	                     "1.8", NULL };

	(void)state;
	check_against_fine(kv);
}

/* A slow engine with few cylinders, and a fast many-cylinder one: the
 * angle steps and the roots as the cylinder count and the speed change
 * how many events a revolution holds. */
static void
test_other_engines_match_fine_run(void **state)
{
	const char *few[] = { "engine.cylinders", "6", "tank.pressure",
	                      "30 bar", NULL };
	const char *many[] = { "engine.cylinders", "16", "engine.inertia",
	                       "600 kgm2", NULL };

	(void)state;
	check_against_fine(few);
	check_against_fine(many);
}

/* The trace's samples, read off the steps' dense output (in crank-angle
 * steps by finding the instant on the time polynomial): each at its
 * time, and its speed and crank angle where the fine run has them. */
enum { TRACE_MAX = 8000 };

typedef struct trace_rec {
	int n;
	double t[TRACE_MAX], speed[TRACE_MAX], angle[TRACE_MAX];
} trace_rec;

static void
record(void *ud, const as_sample *smp)
{
	trace_rec *tr = ud;

	if (tr->n < TRACE_MAX) {
		tr->t[tr->n] = smp->t;
		tr->speed[tr->n] = smp->speed;
		tr->angle[tr->n] = smp->crank_angle;
		tr->n++;
	}
}

static void
traced_start(int fine, trace_rec *tr)
{
	as_sim *s = pressed(NULL, fine);

	tr->n = 0;
	as_sim_set_trace(s, record, tr, 0.001);
	run_to_outcome(s);
	as_sim_free(s);
}

static void
test_trace_samples_match_fine_run(void **state)
{
	static trace_rec a, b;
	int n;

	(void)state;
	traced_start(0, &a);
	traced_start(1, &b);
	n = a.n < b.n ? a.n : b.n;
	assert_true(n > 6000);   /* 6.7 s at 1 ms */
	for (int i = 0; i < n; i++) {
		assert_near(a.t[i], b.t[i], 1e-12);
		assert_near(a.speed[i] * AS_RPM, b.speed[i] * AS_RPM, 0.01);
		assert_near(a.angle[i], b.angle[i], 1e-4);
	}
}

/* y' = cos t, y(0) = 0: the step's dense output and its slope in theta
 * (h y') against the closed forms sin t and h cos t, inside one step of
 * 0.1 (the slope is what finds the speed's crest in a step). */
static int
cosine(void *ctx, double t, const double *y, double *f)
{
	(void)ctx;
	(void)y;
	f[0] = cos(t);
	return 0;
}

static void
test_dense_slope_closed_form(void **state)
{
	double y0 = 0.0, f0 = 1.0, y1, f1, atol = 1e-12, h = 0.1;
	rk_tol tol = { 1e-12, &atol };
	rk_stages k;
	rk_poly p;

	(void)state;
	rk_step(cosine, NULL, 1, 0.0, &y0, &f0, h, &tol, &y1, &f1, &k);
	rk_poly_init(&p, 1, h, &y0, &f0, &y1, &f1, &k);
	for (int i = 0; i <= 10; i++) {
		double th = i / 10.0;

		double d = 1e-6, fd = (rk_poly_at(&p, 0, th + d) -
		                       rk_poly_at(&p, 0, th - d)) / (2.0 * d);

		/* the polynomial's own derivative, and near the true one (the
		 * dense output is of fourth order, its slope a little less) */
		assert_near(rk_poly_slope(&p, 0, th), fd, 1e-8);
		assert_near(rk_poly_at(&p, 0, th), sin(th * h), 1e-9);
		assert_near(rk_poly_slope(&p, 0, th), h * cos(th * h), 1e-8);
	}
	/* the ends exactly: h f0 and h f1 */
	assert_near(rk_poly_slope(&p, 0, 0.0), h * f0, 1e-15);
	assert_near(rk_poly_slope(&p, 0, 1.0), h * f1, 1e-15);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_dense_slope_closed_form),
		cmocka_unit_test(test_modes_match_fine_run),
		cmocka_unit_test(test_threshold_met_on_a_ripple_crest),
		cmocka_unit_test(test_trace_samples_match_fine_run),
		cmocka_unit_test(test_other_engines_match_fine_run),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
