/*
 * test_sinks.c - the engine's sample sinks and the purge it reports.
 *  - Two sinks (a trace file's and a live display's) each get every sample
 *    of their own interval, from the first instant, in time order; where
 *    their times coincide they get the same sample; neither changes the
 *    numbers of the start.
 *  - The purge stops at fuel-on: at 100 % under the crank logic (fuel-on is
 *    when the required volume has been pumped), and under the time logic at
 *    the manifold volumes the fuel-on event reports over fuel.purge_factor;
 *    it stays there for an hour of running and never exceeds 100 %.
 *  - FIRING, as the dashboard shows it, begins with the first combustion.
 */
#include "testutil.h"

#include <string.h>

#include "airstart/scenario.h"
#include "airstart/sim.h"

#define NREC 4000

typedef struct rec {
	int n;
	double t[NREC], speed[NREC], purge_max;
} rec;

static void
rec_fn(void *ud, const as_sample *smp)
{
	rec *r = ud;

	if (smp->purge > r->purge_max)
		r->purge_max = smp->purge;
	if (r->n < NREC) {
		r->t[r->n] = smp->t;
		r->speed[r->n] = smp->speed;
	}
	r->n++;
}

static as_sim *
sim_of(as_scenario *sc)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (s == NULL)
		fail_msg("%s", err);
	return s;
}

static void
test_two_sinks(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *a = sim_of(sc), *b = sim_of(sc);
	static rec r10, r3;
	char err[256];
	int i;

	(void)state;
	memset(&r10, 0, sizeof r10);
	memset(&r3, 0, sizeof r3);
	assert_int_equal(as_sim_set_sink(b, AS_SIM_SINKS, rec_fn, &r3, 0.003),
	                 -1);
	assert_int_equal(as_sim_set_sink(b, -1, rec_fn, &r3, 0.003), -1);
	as_sim_set_trace(b, rec_fn, &r10, 0.010);
	assert_int_equal(as_sim_set_sink(b, 1, rec_fn, &r3, 0.003), 0);
	assert_int_equal(as_sim_start(a, err, sizeof err), 0);
	assert_int_equal(as_sim_start(b, err, sizeof err), 0);
	as_sim_run(a, AS_RUN_TIME, 3.0, 0, err, sizeof err);
	as_sim_run(b, AS_RUN_TIME, 3.0, 0, err, sizeof err);
	/* 0, 10 ms, ... 3 s: 301 samples; 0, 3 ms, ... 3 s: 1001 */
	assert_int_equal(r10.n, 301);
	assert_int_equal(r3.n, 1001);
	for (i = 0; i < r10.n; i++)
		assert_near(r10.t[i], 0.010 * i, 1e-9);
	for (i = 0; i < r3.n; i++)
		assert_near(r3.t[i], 0.003 * i, 1e-9);
	/* 30 ms apart both sample the same instant: the same state */
	for (i = 0; 3 * i < r10.n; i++)
		assert_near(r10.speed[3 * i], r3.speed[10 * i], 1e-9);
	/* the sinks do not change the start */
	as_sim_run(a, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	as_sim_run(b, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	assert_memory_equal(as_sim_metrics(a), as_sim_metrics(b),
	                    sizeof(as_metrics));
	/* turning one slot off leaves the other running */
	i = r10.n;
	as_sim_set_sink(b, 1, NULL, NULL, 0);
	as_sim_run(b, AS_RUN_TIME, 1.0, 0, err, sizeof err);
	assert_int_equal(r10.n, i + 100);
	as_sim_free(a);
	as_sim_free(b);
	as_scenario_free(sc);
}

/* The sample's purge of a start under logic, at fuel-on, at the end of
 * the start and after an hour of running; *vol the fuel-on event's
 * manifold volumes. */
static void
purge_of(const char *logic, double *at_on, double *at_end, double *hour,
         double *vol, double *seen_max)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	static rec r;
	as_sim *s;
	as_sample smp;

	memset(&r, 0, sizeof r);
	assert_int_equal(as_scenario_set(sc, "fuel.logic", logic, err,
	                                 sizeof err), 0);
	s = sim_of(sc);
	as_sim_set_trace(s, rec_fn, &r, 0.05);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_FUEL_ON, err,
	                            sizeof err), AS_STOPPED);
	as_sim_sample(s, &smp);
	*at_on = smp.purge;
	*vol = as_sim_metrics(s)->purge_volumes;
	as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	as_sim_sample(s, &smp);
	*at_end = smp.purge;
	as_sim_run(s, AS_RUN_TIME, 3600.0, 0, err, sizeof err);
	as_sim_sample(s, &smp);
	*hour = smp.purge;
	*seen_max = r.purge_max;
	as_sim_free(s);
	as_scenario_free(sc);
}

static void
test_purge_stops_at_fuel_on(void **state)
{
	double on, end, hour, vol, mx;

	(void)state;
	purge_of("crank", &on, &end, &hour, &vol, &mx);
	assert_near(on, 1.0, 1e-6);
	assert_near(vol, 6.0, 1e-3);        /* fuel.purge_factor 6 */
	assert_near(end, 1.0, 1e-6);
	assert_near(hour, 1.0, 1e-6);
	assert_true(mx <= 1.0);
	purge_of("time", &on, &end, &hour, &vol, &mx);
	assert_true(vol < 6.0);             /* the purge time comes first */
	assert_near(on, vol / 6.0, 1e-6);
	assert_near(end, on, 1e-12);
	assert_near(hour, on, 1e-12);
	assert_true(mx <= on + 1e-12);
}

typedef struct firing {
	double t_first;      /* s: first sample in FIRING; INFINITY: none */
} firing;

static void
firing_fn(void *ud, const as_sample *smp)
{
	firing *f = ud;

	if (smp->state == AS_SEQ_FIRING && !(f->t_first <= smp->t))
		f->t_first = smp->t;
}

/* The state the dashboard shows as FIRING, sampled every millisecond: on
 * a nominal start first in the sample after the first combustion (the
 * ignition event), never before; with every cylinder misfiring there is
 * no combustion and no FIRING. */
static void
firing_of(unsigned misfire, double *t_state, double *t_event)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_sim *s = sim_of(sc);
	firing f = { INFINITY };
	int i;

	as_sim_set_sink(s, 1, firing_fn, &f, 0.001);
	as_sim_set_misfire(s, misfire);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_TIME, 12.0, 0, err, sizeof err);
	*t_event = INFINITY;
	for (i = 0; i < as_sim_event_count(s); i++)
		if (as_sim_event_at(s, i)->kind == AS_EV_IGNITION) {
			*t_event = as_sim_event_at(s, i)->t;
			break;
		}
	*t_state = f.t_first;
	as_sim_free(s);
	as_scenario_free(sc);
}

static void
test_firing_after_first_combustion(void **state)
{
	double ts, te;

	(void)state;
	firing_of(0, &ts, &te);
	assert_true(isfinite(te));
	assert_true(ts >= te - 1e-9);
	assert_true(ts <= te + 0.001 + 1e-9);
	firing_of(0x1ffu, &ts, &te);
	assert_true(isinf(te));
	assert_true(isinf(ts));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_two_sinks),
		cmocka_unit_test(test_purge_stops_at_fuel_on),
		cmocka_unit_test(test_firing_after_first_combustion),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
