/*
 * test_snapshot.c - the simulation as a value: a copy and an image carry
 * everything that makes the continuation (two continuations agree to the
 * bit), none of the front end's attachments (a copy that runs never feeds
 * the original's sinks), and an image that is damaged, cut short or of
 * another kind is refused with a reason.  The checkpoint comes at the
 * first step past each mark and changes no number.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"

/* A start with a fault that fires after the copy, and sensor noise so the
 * random generator's state matters too. */
static as_sim *
noisy_start(void)
{
	const char *kv[] = { "control.mode", "pid",
	                     "control.sensor_noise", "2 rpm", NULL };
	as_sim *s = tu_sim_kv(kv);
	char err[256];
	as_fault f;

	memset(&f, 0, sizeof f);
	f.kind = AS_FAULT_MISFIRE;
	f.cylinders = 1u << 2;
	f.trigger = AS_TRIG_AT;
	f.at = 5.0;
	assert_true(as_sim_fault_add(s, &f, err, sizeof err) > 0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_TIME, 2.0, AS_EV_COUNT, err,
	                            sizeof err), AS_OK);
	return s;
}

static void
run_to_end(as_sim *s)
{
	char err[256];
	as_status st = as_sim_run(s, AS_RUN_END, 0, AS_EV_COUNT, err,
	                          sizeof err);

	if (st != AS_OK && st != AS_STOPPED)
		fail_msg("run: %s", err);
}

/* Two simulations went the same way: state, metrics and log, bit for bit
 * (memcmp: even -0.0 against 0.0 or two NaN payloads would differ). */
static void
assert_same_run(const as_sim *a, const as_sim *b)
{
	assert_true(a->t == b->t);
	assert_int_equal(a->steps, b->steps);
	assert_memory_equal(a->y, b->y, sizeof a->y);
	assert_memory_equal(&a->m, &b->m, sizeof a->m);
	assert_int_equal(as_sim_event_count(a), as_sim_event_count(b));
	for (int i = 0; i < as_sim_event_count(a); i++)
		assert_memory_equal(as_sim_event_at(a, i), as_sim_event_at(b, i),
		                    sizeof(as_event));
}

static void
count_sample(void *ud, const as_sample *smp)
{
	(void)smp;
	(*(int *)ud)++;
}

static void
test_dup_is_the_value(void **state)
{
	as_sim *s = noisy_start(), *d;
	int fed = 0;

	(void)state;
	as_sim_set_sink(s, AS_SINK_TRACE, count_sample, &fed, 0.01);
	d = as_sim_dup(s);
	assert_non_null(d);
	/* the copy runs on its own: the original's sink hears nothing */
	run_to_end(d);
	assert_int_equal(fed, 0);
	as_sim_set_sink(s, AS_SINK_TRACE, NULL, NULL, 0);
	run_to_end(s);
	assert_same_run(s, d);
	assert_true(as_sim_metrics(s)->ended);
	as_sim_free(s);
	as_sim_free(d);
}

static void
test_image_round_trip(void **state)
{
	as_sim *s = noisy_start(), *r;
	size_t len;
	void *img;
	char err[256];

	(void)state;
	img = as_sim_image(s, &len);
	assert_non_null(img);
	r = as_sim_from_image(img, len, err, sizeof err);
	if (r == NULL)
		fail_msg("%s", err);
	free(img);
	run_to_end(s);
	run_to_end(r);
	assert_same_run(s, r);
	as_sim_free(s);
	as_sim_free(r);
}

static void
test_image_refused(void **state)
{
	as_sim *s = noisy_start();
	as_scenario *sc = tu_nominal();
	size_t len, slen;
	unsigned char *img = as_sim_image(s, &len);
	void *simg = as_scenario_image(sc, &slen);
	char err[256];

	(void)state;
	assert_non_null(img);
	assert_non_null(simg);
	assert_null(as_sim_from_image(img, len - 1, err, sizeof err));
	assert_non_null(strstr(err, "truncated"));
	assert_null(as_sim_from_image(img, 10, err, sizeof err));
	assert_non_null(strstr(err, "too short"));
	img[len / 2] ^= 0x40;
	assert_null(as_sim_from_image(img, len, err, sizeof err));
	assert_non_null(strstr(err, "damaged"));
	img[len / 2] ^= 0x40;
	assert_null(as_sim_from_image(simg, slen, err, sizeof err));
	assert_non_null(strstr(err, "no simulation"));
	assert_null(as_scenario_from_image(img, len, err, sizeof err));
	assert_non_null(strstr(err, "no scenario"));
	img[0] = 'X';
	assert_null(as_sim_from_image(img, len, err, sizeof err));
	assert_non_null(strstr(err, "not a snapshot image"));
	free(img);
	free(simg);
	as_scenario_free(sc);
	as_sim_free(s);
}

typedef struct marks {
	int n;
	double t[64];
} marks;

static void
note_mark(void *ud, const as_sim *s)
{
	marks *m = ud;

	if (m->n < 64)
		m->t[m->n++] = s->t;
}

/* Marks every 0.5 s: one call per mark, each at a step end within one step
 * past it; the run is the same as without the checkpoint. */
static void
test_checkpoint(void **state)
{
	as_sim *s = noisy_start(), *plain = as_sim_dup(s);
	marks m = { 0, { 0 } };

	(void)state;
	as_sim_set_checkpoint(s, note_mark, &m, 0.5);
	run_to_end(s);
	run_to_end(plain);
	assert_same_run(s, plain);
	/* from 2.0 s (the mark at 2.0 was passed before) to the end */
	if (m.n != (int)(s->t / 0.5) - 4)
		fail_msg("%d marks to t = %.6f s, first %.6f", m.n, s->t, m.t[0]);
	for (int i = 0; i < m.n; i++) {
		double mark = 2.5 + 0.5 * i;

		assert_true(m.t[i] >= mark);
		assert_true(m.t[i] < mark + 0.05);   /* max step well below */
	}
	as_sim_free(s);
	as_sim_free(plain);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_dup_is_the_value),
		cmocka_unit_test(test_image_round_trip),
		cmocka_unit_test(test_image_refused),
		cmocka_unit_test(test_checkpoint),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
