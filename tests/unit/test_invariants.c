/*
 * test_invariants.c - the checks of invariants.c: they hold on real starts
 * (with a leak, the compressor and two receivers, the air books to far
 * under their allowance), and each one, broken on purpose by poking the
 * state through the engine's internals, stops the run with AS_ERR_NUMERIC
 * and a message that names the quantity, its value and the time.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"

/* What the checkpoint callback does to the simulation once, at its first
 * call at or past t_at: the poke under test. */
typedef struct poke {
	as_sim *s;            /* the same simulation, writable */
	double t_at;
	int done;
	void (*fn)(as_sim *s);
} poke;

static void
poke_cb(void *ud, const as_sim *s)
{
	poke *pk = ud;

	(void)s;
	if (!pk->done && pk->s->t >= pk->t_at) {
		pk->fn(pk->s);
		pk->done = 1;
	}
}

/* A nominal start run with fn applied once at 2 s; the run's status, its
 * message in err. */
static as_status
run_poked(void (*fn)(as_sim *), char *err, size_t errlen, double *t_poke)
{
	char e[256];
	as_sim *s = tu_sim_kv(NULL);
	poke pk = { s, 2.0, 0, fn };
	as_status st;

	assert_int_equal(as_sim_start(s, e, sizeof e), 0);
	as_sim_set_checkpoint(s, poke_cb, &pk, 0.5);
	err[0] = '\0';
	st = as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, errlen);
	assert_int_equal(pk.done, 1);
	*t_poke = s->t;
	as_sim_free(s);
	return st;
}

/* The message: the invariant, the time the run stopped at, the words. */
static void
assert_broken(as_status st, const char *err, double t, const char *words)
{
	char at[64];

	assert_int_equal(st, AS_ERR_NUMERIC);
	snprintf(at, sizeof at, "invariant broken at t = %.6f s: ", t);
	if (strncmp(err, at, strlen(at)) != 0 || strstr(err, words) == NULL)
		fail_msg("message '%s', expected '%s...%s'", err, at, words);
}

static void
poke_nan_cylinder(as_sim *s)
{
	/* an open cylinder's charge the model never reads: only the check
	 * can see it */
	for (int i = 0; i < s->model->em.n; i++)
		if (!s->cyl[i].closed) {
			s->y[Y_E0 + i] = NAN;
			return;
		}
	s->y[Y_E0] = NAN;
}

static void
test_nan_stops(void **state)
{
	char err[300];
	double t;
	as_status st;

	(void)state;
	st = run_poked(poke_nan_cylinder, err, sizeof err, &t);
	assert_broken(st, err, t, "charge P V^kappa is nan, not a number");
}

static void
poke_cold(as_sim *s)
{
	s->y[Y_TEMP] = -5.0;
}

static void
test_negative_temperature_stops(void **state)
{
	char err[300];
	double t;
	as_status st;

	(void)state;
	st = run_poked(poke_cold, err, sizeof err, &t);
	assert_broken(st, err, t, "bottle temperature (K) is -5; it must be "
	              "positive");
}

static void
poke_air_gone(as_sim *s)
{
	s->y[Y_MASS] -= 0.25;   /* a quarter kilogram vanished */
}

/* Air taken from the bottle that the starter did not draw and no leak
 * took: the books say by how much. */
static void
test_books_stop(void **state)
{
	char err[300];
	double t;
	as_status st;

	(void)state;
	st = run_poked(poke_air_gone, err, sizeof err, &t);
	assert_broken(st, err, t, "the air books do not balance");
	assert_non_null(strstr(err, "0.25 kg unaccounted"));
}

static void
poke_valve(as_sim *s)
{
	/* a release valve open twice over: the starter would see twice the
	 * pipe's gauge pressure */
	s->valve.xs = s->valve.target = 2.0;
	s->valve.ts = s->t;
	s->valve.npend = 0;
}

static void
test_pressure_order_stops(void **state)
{
	char err[300];
	double t;
	as_status st;

	(void)state;
	st = run_poked(poke_valve, err, sizeof err, &t);
	assert_broken(st, err, t, "pressures out of order: bottle ");
	assert_non_null(strstr(err, "each must be at least the next"));
}

static void
poke_empty(as_sim *s)
{
	s->y[Y_MASS] = 0.0;
}

/* A state the integrator would refuse before it steps (the right-hand
 * side rejects an empty bottle) still reads as the broken quantity when
 * the check sees it first. */
static void
test_direct_mass(void **state)
{
	char err[300], e[256];
	as_sim *s = tu_sim_kv(NULL);

	(void)state;
	assert_int_equal(as_sim_start(s, e, sizeof e), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 1.0, 0, e, sizeof e), AS_OK);
	assert_int_equal(sim_invariants(s, 2, err, sizeof err), 0);
	poke_empty(s);
	assert_int_equal(sim_invariants(s, 2, err, sizeof err), -1);
	assert_broken(AS_ERR_NUMERIC, err, s->t, "bottle air mass (kg) is 0; "
	              "it must be positive");
	as_sim_free(s);
}

/* The books' error at the end of a run, as a share of its allowance. */
static double
books_used(const as_sim *s)
{
	const sim_books *b = &s->books;
	double recv = s->y[Y_MASS] + (s->yb ? s->y[s->yb] : 0.0);
	double off = (b->recv0 - recv) - (s->y[Y_AIR] - b->air0) + b->flows;
	double m = fmax(b->recv0, recv);

	return fabs(off) / (s->atol[Y_MASS] + s->p.rtol * m + b->slack);
}

/* An hour with a leak and the compressor cycling on two receivers: every
 * step checked, none broken, and the account closes to a small share of
 * what it allows (the quadrature of the flows agrees with the
 * integrator's). */
static void
test_books_hold_for_an_hour(void **state)
{
	const char *kv[] = { "compressor.mode", "auto", "tank.count", "2",
	                     "tank.pressure", "20 bar", NULL };
	char err[256];
	as_sim *s = tu_sim_kv(kv);
	as_fault f;
	double used;

	(void)state;
	assert_int_equal(as_fault_parse("leak 0.03 kg/s", 9, 0.0, &f, err,
	                                sizeof err), 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) >= 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	if (as_sim_run(s, AS_RUN_TIME, 3600.0, 0, err, sizeof err) != AS_OK)
		fail_msg("an hour on: %s", err);
	used = books_used(s);
	assert_true(used < 1e-3);
	as_sim_free(s);
}

/* The nominal start closes its books to rounding: nothing but the
 * starter moves air. */
static void
test_books_nominal(void **state)
{
	char err[256];
	as_sim *s = tu_sim_kv(NULL);

	(void)state;
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	assert_true(s->books.flows == 0.0);
	assert_true(books_used(s) < 1e-3);
	as_sim_free(s);
}

/* A start of the nominal scenario with kv set and the leak, run to its
 * end and then to t_end: every step checked, none broken. */
static void
run_clean(const char *const *kv, const char *leak, double t_end)
{
	char err[256];
	as_sim *s = tu_sim_kv(kv);
	as_fault f;
	as_status st;

	assert_int_equal(as_fault_parse(leak, s->p.cylinders, 0.0, &f, err,
	                                sizeof err), 0);
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) >= 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	while (s->t < t_end) {
		err[0] = '\0';
		st = as_sim_run(s, AS_RUN_TIME, 1.0, 0, err, sizeof err);
		if (st != AS_OK && st != AS_STOPPED)
			fail_msg("t = %g s: %s", s->t, err);
	}
	as_sim_free(s);
}

/* The property test's finds (seed 11): a leak far larger than a small
 * bottle holds fades at atmosphere, stiff, against the compressor, and
 * the trapezoid of the rate bends away from the integrator's quadrature
 * by 1 % of the flows; the same leak with the shaft held and steps of
 * 0.1 s at rest, its time constant 0.04 s, the trapezoid 50 % high.  The
 * books' allowance covers both. */
static void
test_books_stiff_leak(void **state)
{
	const char *small[] = {
		"engine.cylinders", "18", "engine.inertia", "195004",
		"friction.static", "164434", "friction.coulomb", "13720",
		"friction.viscous", "0.313762",
		"friction.stribeck", "30.0282", "friction.scale", "4.48895",
		"load.torque", "62819.3", "tank.volume", "0.00111399",
		"tank.pressure", "121.416", "tank.temperature", "155.156",
		"valve.delay", "0.181205", "valve.open_time", "0.00804141",
		"valve.close_time", "51.0939", "control.mode", "pid-aw",
		"control.setpoint", "8.31738", "fuel.on_speed", "359.045",
		"compressor.mode", "auto", "compressor.rate", "3.31323",
		"compressor.cut_out", "337.559", "compressor.cut_in", "160.119",
		NULL
	};
	const char *held[] = {
		"engine.cylinders", "14", "engine.inertia", "1147.49",
		"engine.crank_angle", "78.7755", "friction.coulomb", "188.964",
		"friction.static", "910.857", "friction.viscous", "87.1518",
		"friction.stribeck", "0.630073", "friction.scale", "0.538951",
		"tank.volume", "0.342344", "tank.pressure", "26.9617",
		"tank.temperature", "309.914", "pipe.diameter", "25.3151",
		"pipe.length", "72.0022", "valve.delay", "0.391033",
		"valve.open_time", "1.41707", "valve.close_time", "0.297131",
		"control.mode", "fixed", "control.setpoint", "15.2822",
		"fuel.logic", "crank", "fuel.on_speed", "108.253",
		"fuel.purge_time", "1.91661", NULL
	};

	(void)state;
	run_clean(small, "leak 1.784 kg/s", 12.0);
	run_clean(held, "leak 2.716 kg/s", 12.0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nan_stops),
		cmocka_unit_test(test_negative_temperature_stops),
		cmocka_unit_test(test_books_stop),
		cmocka_unit_test(test_pressure_order_stops),
		cmocka_unit_test(test_direct_mass),
		cmocka_unit_test(test_books_hold_for_an_hour),
		cmocka_unit_test(test_books_nominal),
		cmocka_unit_test(test_books_stiff_leak),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
