/*
 * test_plant_pms_seq.c - the blackout step by step on the plant's clock
 * (pms.h: as_plant_blackout_begin, as_plant_seq_step, ...): stepped as a
 * view's frames step it, it gives the run-to-end's outcome event for
 * event, its events come out final in time order while it runs (a
 * staggered delay, a failing engine retried and handed over), each press
 * comes when the clock passes its time and not before, a copy of the
 * plant taken half-way carries the sequence on to the same end, and the
 * operator's presses are followed to their outcome the same way.
 * Run from the project root.
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/pms.h"
#include "airstart/plant.h"
#include "airstart/sim.h"

static int
setup(void **state)
{
	(void)state;
	return plant_tmp_setup("pmsseq");
}

static int
teardown(void **state)
{
	(void)state;
	return plant_tmp_teardown();
}

/* Four C26 sets on two 2 m3 receivers at 30 bar, staggered by 3 s, G2
 * misfiring (retried once, then handed over to G5, a fifth standby set
 * the PMS needs only when one fails). */
static as_plant_desc *
staggered_plant(void)
{
	char text[6 * (PATH_MAX + 160) + 1024], path[128], mis[160], err[800];
	char mtext[PATH_MAX + 64];
	int n;
	as_plant_desc *d;

	snprintf(mis, sizeof mis, "%s/misfire.ini", tmpdir);
	snprintf(mtext, sizeof mtext, "base = %s\n[faults]\n1 = misfire all\n",
	         c26);
	write_file(mis, mtext);
	n = snprintf(text, sizeof text, "[plant]\nname = t\n\n[receiver R1]\n"
	             "volume = 2 m3\npressure = 30 bar\ntemperature = 318 K\n\n"
	             "[receiver R2]\nvolume = 2 m3\npressure = 30 bar\n"
	             "temperature = 318 K\n\n");
	for (int i = 0; i < 5; i++)
		n += snprintf(text + n, sizeof text - (size_t)n, "[engine G%d]\n"
		              "scenario = %s\nrole = genset\ndraws = R1 R2\n\n", i + 1,
		              i == 1 ? mis : c26);
	snprintf(text + n, sizeof text - (size_t)n, "[pms]\nmode = staggered\n"
	         "delay = 3 s\non_failure = retry\nattempts = 2\nneeded = 4\n");
	snprintf(path, sizeof path, "%s/plant.ini", tmpdir);
	if ((d = as_plant_desc_parse(text, path, err, sizeof err)) == NULL)
		fail_msg("%s", err);
	return d;
}

/* s: a frame's stop lands every engine on the plant's clock where the run
 * to the end lets each run on to its own step's end (plant.c): the
 * coupling moves within its own error there (4e-5 s at most here).  The
 * PMS's decisions keep their grid (plant_pms_seq.c), so no event moves by
 * more: with frames of 70 ms they moved by up to 30 ms before. */
#define FRAME_TOL_S 1e-4

static void
same_event(const as_pms_event *a, const as_pms_event *b, double tol)
{
	assert_int_equal(a->engine, b->engine);
	assert_int_equal(a->kind, b->kind);
	assert_int_equal(a->attempt, b->attempt);
	assert_string_equal(a->text, b->text);
	assert_true(fabs(a->t - b->t) <= tol);
}

static void
same_outcome(const as_pms_outcome *a, const as_pms_outcome *b, double tol,
             double tol_kg)
{
	assert_int_equal(a->running, b->running);
	assert_int_equal(a->failed, b->failed);
	assert_int_equal(a->recovered, b->recovered);
	assert_int_equal(a->nev, b->nev);
	for (int j = 0; j < a->nev; j++)
		same_event(&a->ev[j], &b->ev[j], tol);
	for (int i = 0; i < a->nengines; i++) {
		assert_int_equal(a->eng[i].attempts, b->eng[i].attempts);
		assert_int_equal(a->eng[i].blow_throughs, b->eng[i].blow_throughs);
		assert_int_equal(a->eng[i].ran, b->eng[i].ran);
		assert_true(fabs(a->eng[i].air_used_kg - b->eng[i].air_used_kg) <=
		            tol_kg);
	}
}

/* The run-to-end, on a plant of its own. */
static void
to_end(const as_plant_desc *d, as_pms_outcome *o)
{
	char err[600];
	as_plant *p = new_ok(d);

	if (as_plant_blackout(p, as_plant_desc_pms(d), o, err, sizeof err) != 0)
		fail_msg("%s", err);
	assert_int_equal(as_plant_seq_kind_of(p), AS_PLANT_SEQ_NONE);
	as_plant_free(p);
}

/* The plant time of engine i's k-th start press in the outcome. */
static double
press_time(const as_pms_outcome *o, int i, int k)
{
	for (int j = 0; j < o->nev; j++)
		if (o->ev[j].engine == i && o->ev[j].kind == AS_EV_START &&
		    k-- == 0)
			return o->ev[j].t;
	return NAN;
}

static void
stepped_as_frames_is_the_run_to_end(void **state)
{
	as_plant_desc *d = staggered_plant();
	as_plant *p = new_ok(d);
	as_pms_outcome ref, o;
	const as_pms_event *ev;
	char err[600];
	int steps = 0, shown = 0;
	(void)state;

	to_end(d, &ref);
	/* the reference is what the sequence should be: G2 retried, G5
	 * asked in its place, presses 3 s apart */
	assert_int_equal(ref.running, 4);
	assert_int_equal(ref.eng[1].attempts, 2);
	assert_true(ref.eng[4].asked);
	assert_near(press_time(&ref, 0, 0), 0.0, 1e-9);
	assert_near(press_time(&ref, 2, 0), press_time(&ref, 1, 0) + 3.0, 1e-9);

	assert_int_equal(as_plant_blackout_begin(p, as_plant_desc_pms(d), err,
	                                         sizeof err), 0);
	assert_int_equal(as_plant_seq_kind_of(p), AS_PLANT_SEQ_BLACKOUT);
	/* a second blackout while this one is under way is refused */
	assert_int_equal(as_plant_blackout_begin(p, as_plant_desc_pms(d), err,
	                                         sizeof err), -1);
	assert_non_null(strstr(err, "under way"));
	while (!as_plant_seq_ended(p)) {
		/* a frame of 70 ms, as the dashboard's clock, which keeps no
		 * step with the plant's synchronisation */
		double goal = as_plant_time(p) + 0.07, was = as_plant_time(p);
		int n;
		assert_int_equal(as_plant_seq_run(p, goal, 1, err, sizeof err),
		                 AS_OK);
		assert_true(as_plant_time(p) > was);
		n = as_plant_seq_events(p, &ev);
		/* what is final is the reference's beginning, in its order,
		 * and none of it lies ahead of the clock */
		assert_true(n >= shown && n <= ref.nev);
		for (int j = 0; j < n; j++)
			same_event(&ev[j], &ref.ev[j], FRAME_TOL_S);
		if (n > 0)
			assert_true(ev[n - 1].t <= as_plant_time(p) + 1e-9);
		/* G3's press has not come before the clock reached it */
		if (as_plant_time(p) < press_time(&ref, 2, 0) - 1e-6)
			assert_int_equal(as_sim_state(as_plant_sim(p, 2)),
			                 AS_SEQ_READY);
		shown = n;
		steps++;
	}
	assert_true(steps > 100);    /* it unfolded: no jump to the end */
	assert_int_equal(as_plant_seq_events(p, &ev), ref.nev);
	assert_int_equal(as_plant_seq_end(p, &o), 0);
	assert_int_equal(as_plant_seq_kind_of(p), AS_PLANT_SEQ_NONE);
	same_outcome(&o, &ref, FRAME_TOL_S, 1e-3);
	as_pms_outcome_free(&o);
	as_pms_outcome_free(&ref);
	as_plant_free(p);
	as_plant_desc_free(d);
}

/* The decision intervals themselves: to the bit. */
static void
stepped_unbounded_is_bit_for_bit(void **state)
{
	as_plant_desc *d = staggered_plant();
	as_plant *p = new_ok(d), *q = NULL;
	as_pms_outcome ref, o, oq;
	char err[600];
	int k = 0;
	(void)state;

	to_end(d, &ref);
	assert_int_equal(as_plant_blackout_begin(p, as_plant_desc_pms(d), err,
	                                         sizeof err), 0);
	while (as_plant_seq_step(p, INFINITY, err, sizeof err) == 0)
		if (++k == 150)          /* half-way: a copy goes on alone */
			q = as_plant_dup(p);
	assert_non_null(q);
	while (as_plant_seq_step(q, INFINITY, err, sizeof err) == 0)
		;
	as_plant_seq_end(p, &o);
	as_plant_seq_end(q, &oq);
	same_outcome(&o, &ref, 0, 0);
	same_outcome(&oq, &ref, 0, 0);
	assert_true(o.t_first == ref.t_first && o.t_last == ref.t_last);
	as_pms_outcome_free(&o);
	as_pms_outcome_free(&oq);
	as_pms_outcome_free(&ref);
	as_plant_free(p);
	as_plant_free(q);
	as_plant_desc_free(d);
}

/* The operator's presses: followed on the plant's clock to their end. */
static void
operator_presses_followed(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	as_pms_outcome o;
	const as_pms_event *ev;
	char err[600];
	int n, starts = 0, successes = 0;
	(void)state;

	assert_int_equal(as_plant_seq_press(p, 0, err, sizeof err), 0);
	assert_int_equal(as_plant_seq_press(p, 2, err, sizeof err), 0);
	assert_int_equal(as_plant_seq_kind_of(p), AS_PLANT_SEQ_OPERATOR);
	/* pressing returns at once: the clock has not moved */
	assert_near(as_plant_time(p), 0.0, 0);
	assert_int_equal(as_plant_seq_run(p, 1.0, 1, err, sizeof err), AS_OK);
	assert_false(as_plant_seq_ended(p));
	assert_int_equal(as_sim_state(as_plant_sim(p, 1)), AS_SEQ_READY);
	assert_int_equal(as_plant_seq_run(p, INFINITY, 1, err, sizeof err),
	                 AS_OK);
	assert_true(as_plant_seq_ended(p));
	n = as_plant_seq_events(p, &ev);
	for (int j = 0; j < n; j++) {
		assert_true(ev[j].engine == 0 || ev[j].engine == 2);
		if (j > 0)
			assert_true(ev[j].t >= ev[j - 1].t);
		starts += ev[j].kind == AS_EV_START;
		successes += ev[j].kind == AS_EV_SUCCESS;
	}
	assert_int_equal(starts, 2);
	assert_int_equal(successes, 2);
	assert_int_equal(as_plant_seq_end(p, &o), 0);
	assert_int_equal(o.running, 2);
	assert_true(o.eng[0].ran && o.eng[2].ran && !o.eng[1].asked);
	/* the operator's clock is the plant's */
	assert_near(o.eng[0].t_run, as_sim_metrics(as_plant_sim(p, 0))->t_end_s,
	            1e-9);
	as_pms_outcome_free(&o);
	/* nothing under way: a run to the end has nothing to run to */
	assert_int_equal(as_plant_seq_run(p, INFINITY, 1, err, sizeof err),
	                 AS_ERR_STATE);
	as_plant_free(p);
	as_plant_desc_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(stepped_as_frames_is_the_run_to_end),
		cmocka_unit_test(stepped_unbounded_is_bit_for_bit),
		cmocka_unit_test(operator_presses_followed),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
