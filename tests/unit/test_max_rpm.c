/*
 * test_max_rpm.c - max_rpm has one definition: the highest shaft speed
 * from the start button until the release valve has shut after the
 * outcome, the window of the start's air figures.  It equals the highest
 * speed the samples (what the panel and the trace read) show in that
 * window, to the sampling's resolution and never below it; it takes the
 * overshoot past the success speed (180 rpm, where the outcome is
 * reached) that the panel showed; and it stays as it was while the engine
 * runs on after the window.
 */
#include "testutil.h"

#include <string.h>

typedef struct peak {
	double t_final;      /* s: the window's end, once known */
	double in, after;    /* rpm: highest sample in and after it */
} peak;

static void
on_sample(void *ud, const as_sample *smp)
{
	peak *pk = ud;
	double rpm = fabs(smp->speed) * AS_RPM;

	if (isnan(pk->t_final) || smp->t <= pk->t_final) {
		if (rpm > pk->in)
			pk->in = rpm;
	} else if (rpm > pk->after) {
		pk->after = rpm;
	}
}

/* The release valve's closing after the outcome: the window's end. */
static double
t_closed(const as_sim *s)
{
	double t_end = as_sim_metrics(s)->t_end_s, t = NAN;

	for (int i = 0; i < as_sim_event_count(s); i++) {
		const as_event *e = as_sim_event_at(s, i);

		if (e->kind == AS_EV_VALVE_CLOSED && e->t >= t_end && isnan(t))
			t = e->t;
	}
	return t;
}

static void
check(const char *const *kv)
{
	as_sim *s = tu_sim_kv(kv);
	peak pk = { NAN, 0.0, 0.0 };
	char err[256];
	double m1;

	assert_int_equal(as_sim_set_sink(s, 1, on_sample, &pk, 1e-3), 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_STOPPED);
	assert_true(as_sim_metrics(s)->success);
	pk.t_final = t_closed(s);
	assert_false(isnan(pk.t_final));
	m1 = as_sim_metrics(s)->max_rpm;
	/* never below a sample in the window; within 0.05 rpm of the
	 * highest at 1 ms (the crest is flat) */
	assert_true(m1 >= pk.in - 1e-9);
	assert_true(m1 - pk.in < 0.05);
	/* the overshoot past the success speed, not the speed at the
	 * outcome */
	assert_true(m1 > 0.9 * 200.0 + 10.0);
	/* running on: the samples go on, the metric stays */
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 10.0, 0, err, sizeof err),
	                 AS_OK);
	assert_true(pk.after > 190.0);
	assert_true(as_sim_metrics(s)->max_rpm == m1);
	assert_int_equal(as_sim_set_sink(s, 1, NULL, NULL, 0.0), 0);
	as_sim_free(s);
}

static void
test_onoff(void **state)
{
	(void)state;
	check(NULL);
}

static void
test_pid(void **state)
{
	const char *kv[] = { "control.mode", "pid", NULL };

	(void)state;
	check(kv);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_onoff),
		cmocka_unit_test(test_pid),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
