/*
 * test_trigger.c - condition triggers ("when speed > 100 rpm and time > 3
 * s or event ignition"): a fault applies at the instant its condition
 * turns true, found independently from a run without the fault; 'every'
 * applies it on each false -> true edge; mistakes are named; the words
 * read back to the same fault; a copy of the simulation carries the
 * trigger's state; every start made from a scenario re-arms it.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/sim.h"

#define RPM_SI (2.0 * M_PI / 60.0)   /* rad/s per rpm */
#define FINE_DT 1e-5                 /* s between samples of the trace */

static as_fault
parse(const char *text)
{
	char err[512];
	as_fault f;

	if (as_fault_parse(text, 9, 0.0, &f, err, sizeof err) != 0)
		fail_msg("parse '%s': %s", text, err);
	return f;
}

/* Where a sampled speed crosses a level upwards: the first time, by
 * linear interpolation between two samples FINE_DT apart (the samples
 * lie on the integrator's own interpolant), and how many times. */
typedef struct crossing {
	double level;        /* rad/s */
	double t_prev, w_prev;
	int have;
	double t_first;      /* NAN: never */
	int ups;
	double t_until;      /* count only up to this time */
} crossing;

static void
on_sample(void *ud, const as_sample *smp)
{
	crossing *c = ud;

	if (c->have && smp->t <= c->t_until && c->w_prev <= c->level &&
	    smp->speed > c->level) {
		double t = c->t_prev + (c->level - c->w_prev) /
		           (smp->speed - c->w_prev) * (smp->t - c->t_prev);

		if (c->ups++ == 0)
			c->t_first = t;
	}
	c->t_prev = smp->t;
	c->w_prev = smp->speed;
	c->have = 1;
}

/* A start of the built-in scenario, with the fault in these words (NULL:
 * none), run to its outcome and on for 'more' s; c (NULL: none) watches
 * the speed. */
static as_sim *
run_start(const char *fault, crossing *c, double more)
{
	char err[512];
	as_scenario *sc = tu_nominal();
	as_sim *s;

	/* the triggers are checked against event times to 1e-9 s: with the
	 * default 20 deg steps the state a root is stepped to differs from
	 * the dense output it was found on by some 1e-5 rad/s, and a second
	 * crossing of the same level follows microseconds later; 5 deg steps
	 * bring that under 1e-9 s */
	if (as_scenario_set(sc, "solver.max_step", "5 deg", err, sizeof err))
		fail_msg("%s", err);
	s = as_sim_new(sc, err, sizeof err);
	if (s == NULL)
		fail_msg("as_sim_new: %s", err);
	as_scenario_free(sc);
	if (fault != NULL) {
		as_fault f = parse(fault);

		if (as_sim_fault_add(s, &f, err, sizeof err) < 0)
			fail_msg("fault '%s': %s", fault, err);
	}
	if (c != NULL)
		as_sim_set_sink(s, AS_SINK_TRACE, on_sample, c, FINE_DT);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	if (more > 0)
		assert_true(as_sim_run(s, AS_RUN_TIME, more, 0, err, sizeof err) <
		            AS_ERR_STATE);
	as_sim_set_sink(s, AS_SINK_TRACE, NULL, NULL, 0);
	return s;
}

static double
event_time(const as_sim *s, as_event_kind k, int nth)
{
	for (int i = 0; i < as_sim_event_count(s); i++) {
		const as_event *e = as_sim_event_at(s, i);

		if (e->kind == k && nth-- == 0)
			return e->t;
	}
	return NAN;
}

static int
event_count(const as_sim *s, as_event_kind k)
{
	int n = 0;

	for (int i = 0; i < as_sim_event_count(s); i++)
		n += as_sim_event_at(s, i)->kind == k;
	return n;
}

static crossing
watch_level(double rpm, double until)
{
	crossing c;

	memset(&c, 0, sizeof c);
	c.level = rpm * RPM_SI;
	c.t_first = NAN;
	c.t_until = until;
	return c;
}

/*
 * "speed > 100 rpm and time > 3 s or event ignition".  Without the fault
 * the speed passes 100 rpm before 3 s and stays above it, and the first
 * combustion comes after 3 s: by hand the condition turns true at 3 s
 * exactly, the time atom's crossing, and the fault applies then (not at
 * the end of the step that passes 3 s).
 */
static void
test_and_or_at_time(void **state)
{
	crossing c = watch_level(100.0, INFINITY), back = watch_level(100.0,
	                                                              INFINITY);
	as_sim *s0, *s;
	double t_ign;

	(void)state;
	s0 = run_start(NULL, &c, 0);
	t_ign = event_time(s0, AS_EV_IGNITION, 0);
	assert_true(c.t_first < 2.9);
	assert_true(t_ign > 3.1);
	/* it does not fall back through 100 rpm before 3 s: a level just
	 * below is crossed once only up to then */
	back = watch_level(100.0, 3.0);
	as_sim_free(s0);
	s0 = run_start(NULL, &back, 0);
	assert_int_equal(back.ups, 1);
	as_sim_free(s0);

	s = run_start("leak 0.05 kg/s when speed > 100 rpm and time > 3 s or "
	              "event ignition", NULL, 0);
	assert_int_equal(event_count(s, AS_EV_FAULT), 1);
	assert_near(event_time(s, AS_EV_FAULT, 0), 3.0, 1e-9);
	as_sim_free(s);
}

/*
 * "speed > 8.38 rad/s and event breakaway or event ignition": the
 * break-away comes first, so the condition turns true where the speed
 * crosses 8.38 rad/s (80.02 rpm), fuel.on_speed.  Without the fault the sequence logs fuel-on-speed
 * at that crossing, found by its own root on the same step (until then
 * the two runs step alike): the same instant.  At 100 rpm, where no
 * sequence root lies, the crossing on the trace of the run without the
 * fault agrees to the accuracy of the trace's interpolation.
 */
static void
test_and_at_speed_crossing(void **state)
{
	crossing c = watch_level(100.0, INFINITY);
	as_sim *s0, *s;
	double t_fos;

	(void)state;
	s0 = run_start(NULL, &c, 0);
	t_fos = event_time(s0, AS_EV_FUEL_ON_SPEED, 0);
	assert_true(event_time(s0, AS_EV_BREAKAWAY, 0) < t_fos);
	assert_true(event_time(s0, AS_EV_IGNITION, 0) > c.t_first);
	as_sim_free(s0);

	s = run_start("leak 0.05 kg/s when speed > 8.38 rad/s and event "
	              "breakaway "
	              "or event ignition", NULL, 0);
	assert_int_equal(event_count(s, AS_EV_FAULT), 1);
	assert_near(event_time(s, AS_EV_FAULT, 0), t_fos, 1e-9);
	as_sim_free(s);

	s = run_start("leak 0.05 kg/s when speed > 100 rpm and event breakaway "
	              "or event ignition", NULL, 0);
	assert_int_equal(event_count(s, AS_EV_FAULT), 1);
	assert_near(event_time(s, AS_EV_FAULT, 0), c.t_first, 1e-5);
	as_sim_free(s);
}

/* "... or event ignition" with the and-group never true: the fault
 * applies at the first combustion, as logged without the fault. */
static void
test_or_event(void **state)
{
	as_sim *s0 = run_start(NULL, NULL, 0), *s;

	(void)state;
	s = run_start("leak 0.05 kg/s when speed > 1000 rpm and time > 100 s "
	              "or event ignition", NULL, 0);
	assert_int_equal(event_count(s, AS_EV_FAULT), 1);
	assert_near(event_time(s, AS_EV_FAULT, 0),
	            event_time(s0, AS_EV_IGNITION, 0), 1e-9);
	as_sim_free(s0);
	as_sim_free(s);
}

/* 'every' with two windows of time: applied at 1 s and at 3 s, each for
 * 0.5 s; 'once' (the default) at 1 s only. */
static void
test_every_windows(void **state)
{
	const char *cond = "leak 0.01 kg/s when time > 1 s and time < 2 s or "
	                   "time > 3 s and time < 4 s";
	char text[256];
	as_sim *s;

	(void)state;
	snprintf(text, sizeof text, "%s every for 0.5 s", cond);
	s = run_start(text, NULL, 0);
	assert_int_equal(event_count(s, AS_EV_FAULT), 2);
	assert_near(event_time(s, AS_EV_FAULT, 0), 1.0, 1e-12);
	assert_near(event_time(s, AS_EV_FAULT, 1), 3.0, 1e-12);
	assert_int_equal(event_count(s, AS_EV_FAULT_CLEARED), 2);
	assert_near(event_time(s, AS_EV_FAULT_CLEARED, 1), 3.5, 1e-9);
	as_sim_free(s);

	snprintf(text, sizeof text, "%s for 0.5 s", cond);
	s = run_start(text, NULL, 0);
	assert_int_equal(event_count(s, AS_EV_FAULT), 1);
	assert_near(event_time(s, AS_EV_FAULT, 0), 1.0, 1e-12);
	as_sim_free(s);
}

/*
 * 'every' on the speed: while it purges the engine's speed ripples with
 * the compressions, passing a level near its mean many times.  The fault
 * (a sensor bias, which the on/off valve never reads) applies once for
 * each upward crossing that the run without it shows.
 */
static void
test_every_speed(void **state)
{
	as_sim *s0, *s;
	double level = 0.0;
	int ups = 0;

	(void)state;
	/* the level: one the running engine crosses several times */
	for (double rpm = 110.0; rpm <= 130.0 && ups < 3; rpm += 1.0) {
		crossing c = watch_level(rpm, INFINITY);

		s0 = run_start(NULL, &c, 2.0);
		ups = c.ups;
		level = rpm;
		as_sim_free(s0);
	}
	assert_true(ups >= 3);
	{
		char text[160];

		snprintf(text, sizeof text, "sensor bias 1 rpm when speed > %g rpm "
		         "every", level);
		s = run_start(text, NULL, 2.0);
		assert_int_equal(event_count(s, AS_EV_FAULT), ups);
		as_sim_free(s);
	}
}

static void
expect_error(const char *text, const char *part)
{
	char err[512];
	as_fault f;

	if (as_fault_parse(text, 9, 0.0, &f, err, sizeof err) == 0)
		fail_msg("'%s' parsed; expected an error with '%s'", text, part);
	if (strstr(err, part) == NULL)
		fail_msg("'%s': '%s' does not say '%s'", text, err, part);
}

static void
test_parse_errors(void **state)
{
	(void)state;
	expect_error("leak 0.1 when spd > 3",
	             "fault trigger: 'spd' is not a condition; use time, revs, "
	             "speed, bottle or event NAME");
	expect_error("leak 0.1 when", "when what?");
	expect_error("leak 0.1 when speed = 100", "compare with <, >, <= or >=");
	expect_error("leak 0.1 when speed >", "give a value");
	expect_error("leak 0.1 when speed > 100 furlongs", "unknown unit");
	expect_error("leak 0.1 when speed > 100 rpm xor time > 1 s",
	             "'xor' after a condition; join conditions with and or or");
	expect_error("leak 0.1 when speed > 100 rpm and", "'and' with nothing");
	expect_error("leak 0.1 when event sparks", "unknown event 'sparks'");
	expect_error("leak 0.1 when event fault", "a fault cannot wait");
	expect_error("leak 0.1 when time > 1 s every now", "'now' after every");
	expect_error("leak 0.1 when time > 1 s at 2 s", "one trigger per fault");
	expect_error("leak 0.1 at 2 s when time > 1 s", "one trigger per fault");
	expect_error("leak 0.1 when bottle < 20 kg", "bottle:");
	expect_error("leak 0.1 when time > 1 and time > 2 and time > 3 and "
	             "time > 4 and time > 5 and time > 6 and time > 7 and "
	             "time > 8 and time > 9", "at most 8 conditions");
}

static void
round_trip(const char *text, const char *want)
{
	char out[600], again[600], err[512];
	as_fault f = parse(text), g;

	as_fault_format(&f, out, sizeof out);
	if (want != NULL && strcmp(out, want) != 0)
		fail_msg("'%s' formats as '%s', expected '%s'", text, out, want);
	if (as_fault_parse(out, 9, 0.0, &g, err, sizeof err) != 0)
		fail_msg("'%s' does not parse back: %s", out, err);
	assert_memory_equal(&f, &g, sizeof f);
	as_fault_format(&g, again, sizeof again);
	assert_string_equal(out, again);
}

static void
test_round_trip(void **state)
{
	as_fault f;

	(void)state;
	round_trip("leak 0.05 when speed > 100 rpm and time > 3 s or event "
	           "ignition", "leak 0.05 kg/s when speed > 100 rpm and time > "
	           "3 s or event ignition");
	round_trip("friction static 1.5 when bottle <= 12.5 bar every for 2 s",
	           "friction static 1.5 when bottle <= 12.5 bar every for 2 s");
	round_trip("misfire 2,4 for 1 s when revs >= 2.5 rev once",
	           "misfire 2,4 when revs >= 2.5 for 1 s");
	round_trip("valve stuck open when speed < 8.3 rad/s or bottle > 1234.5 "
	           "Pa", NULL);
	round_trip("sensor bias 5 rpm when time >= 0.1 s and speed > 0.1 and "
	           "event fuel-on or revs < -1 or event gas-admitted and speed "
	           "<= 33.333 rpm and bottle >= 20 bar and time < 9 s every",
	           NULL);
	/* the condition is plain data: 8 atoms, every one kept */
	f = parse("leak 0.1 when time > 1 s or time > 2 s and event start or "
	          "event ignition and revs > 3 or speed >= 50 rpm and bottle < 5 "
	          "bar and time <= 7 s");
	assert_int_equal(f.trigger, AS_TRIG_WHEN);
	assert_int_equal(f.when.n, 8);
	assert_int_equal(f.when.every, 0);
	assert_int_equal(f.when.atom[1].or_before, 1);
	assert_int_equal(f.when.atom[2].or_before, 0);
	assert_int_equal(f.when.atom[2].var, AS_CV_EVENT);
	assert_int_equal(f.when.atom[2].ev, AS_EV_START);
	assert_near(f.when.atom[5].value, 50.0 * RPM_SI, 1e-12);
	assert_near(f.when.atom[6].value, 5e5, 1e-9);
	assert_int_equal(f.when.atom[6].op, AS_OP_LT);
}

/* A copy taken before the condition turns true carries the trigger's
 * state and applies the fault at the same instant, bit for bit. */
static void
test_copy_carries_trigger(void **state)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_sim *s = as_sim_new(sc, err, sizeof err), *d;
	as_fault f = parse("leak 0.05 when speed > 100 rpm and event breakaway "
	                   "every for 1 s");

	(void)state;
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_TIME, 1.0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	d = as_sim_dup(s);
	assert_non_null(d);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	assert_true(as_sim_run(d, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	assert_int_equal(event_count(s, AS_EV_FAULT), 1);
	assert_true(event_time(s, AS_EV_FAULT, 0) == event_time(d, AS_EV_FAULT,
	                                                        0));
	as_sim_free(s);
	as_sim_free(d);
	as_scenario_free(sc);
}

/* A prepared fault with a condition is armed again in every start made
 * from the scenario, and a saved scenario loads it back the same. */
static void
test_rearm_and_save(void **state)
{
	char err[512], path[] = "/tmp/airstart-trig-XXXXXX";
	as_scenario *sc = tu_nominal(), *back;
	as_fault f = parse("starter-wear 0.8 when revs >= 2 and bottle < 24.5 "
	                   "bar every for 0.25 s"), g;
	double t[2];
	int fd;

	(void)state;
	assert_true(as_scenario_fault_add(sc, &f, err, sizeof err) > 0);
	for (int k = 0; k < 2; k++) {
		as_sim *s = as_sim_new(sc, err, sizeof err);

		assert_non_null(s);
		assert_int_equal(as_sim_start(s, err, sizeof err), 0);
		assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
		            AS_ERR_STATE);
		assert_int_equal(event_count(s, AS_EV_FAULT), 1);
		t[k] = event_time(s, AS_EV_FAULT, 0);
		as_sim_free(s);
	}
	assert_true(t[0] > 0.0 && t[0] == t[1]);
	fd = mkstemp(path);
	assert_true(fd >= 0);
	close(fd);
	assert_int_equal(as_scenario_save(sc, path, err, sizeof err), 0);
	back = as_scenario_load(path, err, sizeof err);
	unlink(path);
	if (back == NULL)
		fail_msg("load: %s", err);
	assert_int_equal(as_scenario_fault_count(back), 1);
	as_scenario_fault_at(back, 0, &g);
	assert_memory_equal(&f, &g, sizeof f);
	as_scenario_free(sc);
	as_scenario_free(back);
}

/* A prepared fault is saved as one line of a scenario file, which the
 * loader reads up to 198 characters: a longer one is refused when it is
 * prepared, not at the next load. */
static void
test_scenario_line_limit(void **state)
{
	char err[512];
	as_scenario *sc = tu_nominal();
	as_fault f = parse("leak 0.01 kg/s when time > 1.25 s and speed > "
	                   "100.512345 rpm or time > 2.5 s and bottle < "
	                   "23.2512345 bar or event ignition and revs >= 12.5 "
	                   "or event fuel-on and speed >= 150.2512345 rpm every "
	                   "for 0.125 s");

	(void)state;
	assert_int_equal(as_scenario_fault_add(sc, &f, err, sizeof err), -1);
	assert_non_null(strstr(err, "a line holds 198"));
	assert_int_equal(as_scenario_fault_count(sc), 0);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_and_or_at_time),
		cmocka_unit_test(test_and_at_speed_crossing),
		cmocka_unit_test(test_or_event),
		cmocka_unit_test(test_every_windows),
		cmocka_unit_test(test_every_speed),
		cmocka_unit_test(test_parse_errors),
		cmocka_unit_test(test_round_trip),
		cmocka_unit_test(test_copy_carries_trigger),
		cmocka_unit_test(test_rearm_and_save),
		cmocka_unit_test(test_scenario_line_limit),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
