/*
 * test_assess.c - each penalty of an exercise's assessment against a hand
 * calculation, on hand-made samples, events, alarm records and interlock
 * tables (the rules must not depend on the model's numbers).
 */
#include "testutil.h"

#include <string.h>

#include "airstart/assess.h"

#define BAR 1e5

static as_sample
smp_at(double t, double p_tank_bar)
{
	as_sample s;

	memset(&s, 0, sizeof s);
	s.t = t;
	s.p_tank = p_tank_bar * BAR;
	return s;
}

static void
feed(as_assess *a, double t, double bar)
{
	as_sample s = smp_at(t, bar);

	as_assess_sample(a, &s);
}

static as_assess
with_bottle_limit(double bar, double weight)
{
	as_assess a;
	char err[128];

	as_assess_init(&a);
	assert_int_equal(as_assess_add_limit(&a, AS_AV_BOTTLE, 0, bar * BAR,
	                                     weight, err, sizeof err), 0);
	as_assess_begin(&a);
	return a;
}

/* Below 10 bar from 1.0 s to exactly 3.0 s (on the limit at both ends,
 * 8 bar from 1.5 to 2.5 s): 2.0 s x 2 points/s = 4 points, score 96. */
static void
test_limit_time_weighted(void **state)
{
	as_assess a = with_bottle_limit(10.0, 2.0);

	(void)state;
	feed(&a, 0.0, 12.0);
	feed(&a, 0.5, 12.0);
	feed(&a, 1.0, 10.0);   /* on the limit: not outside */
	feed(&a, 1.5, 8.0);
	feed(&a, 2.0, 8.0);
	feed(&a, 2.5, 8.0);
	feed(&a, 3.0, 10.0);
	feed(&a, 4.0, 12.0);
	assert_near(a.limit[0].t_out, 2.0, 1e-12);
	assert_near(as_assess_penalty(&a), 4.0, 1e-12);
	assert_near(as_assess_score(&a), 96.0, 1e-12);
	assert_near(a.elapsed, 4.0, 1e-12);
	assert_true(as_assess_passed(&a));
}

/* A line from 11 to 7 bar over 1 s crosses 10 bar at 0.25 s: 0.75 s out;
 * an upper limit on speed likewise. */
static void
test_limit_crossing_interpolated(void **state)
{
	as_assess a = with_bottle_limit(10.0, 1.0);
	char err[128];
	as_sample s;

	(void)state;
	feed(&a, 0.0, 11.0);
	feed(&a, 1.0, 7.0);
	assert_near(a.limit[0].t_out, 0.75, 1e-12);

	as_assess_init(&a);
	assert_int_equal(as_assess_add_limit(&a, AS_AV_SPEED, 1, 10.0, 3.0,
	                                     err, sizeof err), 0);
	as_assess_begin(&a);
	memset(&s, 0, sizeof s);
	as_assess_sample(&a, &s);            /* 0 rad/s at 0 s */
	s.t = 2.0;
	s.speed = 20.0;                      /* crosses 10 at 1 s */
	as_assess_sample(&a, &s);
	assert_near(a.limit[0].t_out, 1.0, 1e-12);
	assert_near(as_assess_penalty(&a), 3.0, 1e-12);
}

/* A new simulation begins at its own 0 s: no interval across. */
static void
test_new_sim_no_interval(void **state)
{
	as_assess a = with_bottle_limit(10.0, 1.0);

	(void)state;
	feed(&a, 0.0, 8.0);
	feed(&a, 1.0, 8.0);
	as_assess_new_sim(&a);
	feed(&a, 0.0, 8.0);
	feed(&a, 0.5, 8.0);
	assert_near(a.limit[0].t_out, 1.5, 1e-12);
	assert_near(a.elapsed, 1.5, 1e-12);
}

/* The time limit cuts the interval it falls in: 3 s limit, outside all
 * along, samples at 0, 2, 4 s: 3 s counted. */
static void
test_time_limit(void **state)
{
	as_assess a = with_bottle_limit(10.0, 1.0);

	(void)state;
	a.time_limit = 3.0;
	feed(&a, 0.0, 8.0);
	feed(&a, 2.0, 8.0);
	assert_false(a.timed_out);
	feed(&a, 4.0, 8.0);
	assert_true(a.timed_out);
	feed(&a, 6.0, 8.0);
	assert_near(a.limit[0].t_out, 3.0, 1e-12);
	assert_near(a.elapsed, 3.0, 1e-12);
}

static as_alarm_info
alarm(int id, double raised, double acked)
{
	as_alarm_info al;

	memset(&al, 0, sizeof al);
	al.id = id;
	al.t_raised = raised;
	al.t_acked = acked;
	al.t_cleared = NAN;
	return al;
}

/* 30 s allowed, 5 points each: one acked after 10 s (none), one after 31 s
 * (5), one never acked, looked at after 29 s (none yet) then after 40 s
 * (5, once however often it is looked at): 10 points. */
static void
test_late_alarms(void **state)
{
	as_assess a;
	as_alarm_info quick = alarm(1, 1.0, 11.0), slow = alarm(2, 2.0, 33.0),
	              never = alarm(3, 5.0, NAN);

	(void)state;
	as_assess_init(&a);
	as_assess_begin(&a);
	as_assess_alarm(&a, &quick, 50.0);
	as_assess_alarm(&a, &slow, 50.0);
	as_assess_alarm(&a, &never, 34.0);
	assert_int_equal(a.late_alarms, 1);
	as_assess_alarm(&a, &never, 45.0);
	as_assess_alarm(&a, &never, 60.0);
	as_assess_alarm(&a, &slow, 60.0);
	assert_int_equal(a.late_alarms, 2);
	assert_near(as_assess_penalty(&a), 10.0, 1e-12);
	/* a new simulation's alarm 1 is another alarm */
	as_assess_new_sim(&a);
	quick = alarm(1, 0.0, NAN);
	as_assess_alarm(&a, &quick, 31.0);
	assert_int_equal(a.late_alarms, 3);
	/* one standing before the scoring began counts from alarm_from */
	as_assess_new_sim(&a);
	a.alarm_from = 20.0;
	never = alarm(1, 2.0, NAN);
	as_assess_alarm(&a, &never, 49.0);
	assert_int_equal(a.late_alarms, 3);
	as_assess_alarm(&a, &never, 50.5);
	assert_int_equal(a.late_alarms, 4);
}

static void
interlocks(as_interlock *il, int low_air, int repurge)
{
	memset(il, 0, sizeof *il * AS_IL_COUNT);
	for (int i = 0; i < AS_IL_COUNT; i++)
		il[i].id = (as_interlock_id)i;
	il[AS_IL_LOW_AIR].active = low_air;
	il[AS_IL_REPURGE].active = repurge;
}

/* A refusal by low air costs 10, one by the re-purge interlock 20 (the
 * purge penalty), a start made with a re-purge pending its interlock did
 * not hold 20, a clean start nothing: 50 points. */
static void
test_start_attempts(void **state)
{
	as_interlock il[AS_IL_COUNT];
	as_assess a;

	(void)state;
	as_assess_init(&a);
	as_assess_begin(&a);
	interlocks(il, 1, 1);
	assert_int_equal(as_assess_start(&a, il, AS_IL_COUNT, 1), 1);
	interlocks(il, 0, 1);
	assert_int_equal(as_assess_start(&a, il, AS_IL_COUNT, 1), 1);
	interlocks(il, 0, 0);
	assert_int_equal(as_assess_start(&a, il, AS_IL_COUNT, 1), 0);
	assert_int_equal(as_assess_start(&a, il, AS_IL_COUNT, 0), 0);
	assert_int_equal(a.refused[AS_IL_LOW_AIR], 1);
	assert_int_equal(a.refused[AS_IL_REPURGE], 1);
	assert_int_equal(a.no_purge, 1);
	assert_near(as_assess_penalty(&a), 10.0 + 20.0 + 20.0, 1e-12);
	assert_near(as_assess_score(&a), 50.0, 1e-12);
	assert_false(as_assess_passed(&a));
}

static void
event(as_assess *a, as_event_kind k, double t)
{
	as_event ev;

	memset(&ev, 0, sizeof ev);
	ev.kind = k;
	ev.t = t;
	as_assess_event(a, &ev);
}

static void
gas_sample(as_assess *a, double t, double lel)
{
	as_sample s = smp_at(t, 20.0);

	s.gas_lel = lel;
	as_assess_sample(a, &s);
}

/* 45 %LEL before the gas is admitted or after the start failed is no
 * abort; 40 %LEL with the gas admitted is, and scores 0. */
static void
test_abort(void **state)
{
	as_assess a;

	(void)state;
	as_assess_init(&a);
	as_assess_begin(&a);
	event(&a, AS_EV_START, 0.0);
	gas_sample(&a, 1.0, 0.45);
	event(&a, AS_EV_GAS_ADMITTED, 2.0);
	gas_sample(&a, 2.0, 0.39);
	assert_false(a.aborted);
	event(&a, AS_EV_FAILURE, 2.5);
	gas_sample(&a, 3.0, 0.45);
	assert_false(a.aborted);
	assert_near(as_assess_score(&a), 100.0, 1e-12);
	event(&a, AS_EV_START, 0.0);
	event(&a, AS_EV_GAS_ADMITTED, 2.0);
	gas_sample(&a, 4.0, 0.40);
	assert_true(a.aborted);
	assert_int_equal(a.abort_start, 2);
	assert_near(as_assess_score(&a), 0.0, 0.0);
	assert_false(as_assess_passed(&a));
}

/* A dual-fuel engine takes its gas at the changeover, after the start's
 * success: from there the abort watch holds (a diesel's diesel-on starts
 * none). */
static void
test_abort_after_changeover(void **state)
{
	as_assess a;

	(void)state;
	as_assess_init(&a);
	as_assess_begin(&a);
	event(&a, AS_EV_START, 0.0);
	event(&a, AS_EV_DIESEL_ON, 2.0);
	gas_sample(&a, 2.5, 0.45);
	event(&a, AS_EV_SUCCESS, 3.0);
	gas_sample(&a, 4.0, 0.45);
	assert_false(a.aborted);
	event(&a, AS_EV_CHANGEOVER, 30.0);
	gas_sample(&a, 31.0, 0.45);
	assert_true(a.aborted);
}

/* begin keeps the rules and forgets what happened; the breakdown has a
 * line per limit and four more. */
static void
test_begin_and_lines(void **state)
{
	as_assess a = with_bottle_limit(10.0, 2.0);
	char buf[256];
	int n = 0;

	(void)state;
	feed(&a, 0.0, 8.0);
	feed(&a, 1.0, 8.0);
	a.late_alarms = 2;
	as_assess_begin(&a);
	assert_int_equal(a.nlimits, 1);
	assert_near(a.limit[0].t_out, 0.0, 0.0);
	assert_int_equal(a.late_alarms, 0);
	assert_near(as_assess_score(&a), 100.0, 0.0);
	while (as_assess_line(&a, n, buf, sizeof buf) == 0)
		n++;
	assert_int_equal(n, 5);
	as_assess_line(&a, 0, buf, sizeof buf);
	assert_string_equal(buf, "bottle >= 10 bar: 0.000 s outside x 2 "
	                    "points/s = 0.0 points");
	assert_int_equal(as_assess_var_parse("gas"), AS_AV_GAS);
	assert_int_equal(as_assess_var_parse("gaz"), -1);
	assert_int_equal(as_assess_add_limit(&a, AS_AV_GAS, 1, 0.2, 0.0, buf,
	                                     sizeof buf), -1);
}

/* The criteria of an assessment record, each with its penalty by hand:
 * below 10 bar from 1.0 to 3.0 s (2.0 s x 2 points/s = 4), one alarm late
 * (x 5), a start refused by low air (x 10) and one made with a re-purge
 * pending (x 20): 39 points, the penalty; a count beyond the table is
 * none of them. */
static void
test_items(void **state)
{
	as_assess a = with_bottle_limit(10.0, 2.0);
	as_interlock il[AS_IL_COUNT];
	as_assess_item it;
	double sum = 0.0;
	const double want[] = { 4.0, 5.0, 10.0, 20.0 };

	(void)state;
	feed(&a, 0.0, 12.0);
	feed(&a, 1.0, 10.0);
	feed(&a, 1.5, 8.0);
	feed(&a, 2.5, 8.0);
	feed(&a, 3.0, 10.0);
	a.late_alarms = 1;
	interlocks(il, 1, 0);
	as_assess_start(&a, il, AS_IL_COUNT, 0);
	interlocks(il, 0, 0);
	as_assess_start(&a, il, AS_IL_COUNT, 1);
	assert_int_equal(as_assess_item_count(&a), 4);
	for (int i = 0; i < 4; i++) {
		assert_int_equal(as_assess_item_at(&a, i, &it), 0);
		assert_near(it.points, want[i], 1e-9);
		assert_near(it.points, it.amount * it.weight, 1e-12);
		sum += it.points;
	}
	assert_near(sum, 39.0, 1e-9);
	assert_near(as_assess_penalty(&a), sum, 1e-12);
	as_assess_item_at(&a, 0, &it);
	assert_string_equal(it.what, "bottle >= 10 bar");
	assert_true(it.timed);
	assert_near(it.amount, 2.0, 1e-9);
	as_assess_item_at(&a, 1, &it);
	assert_string_equal(it.what, "alarms not acknowledged within 30 s");
	assert_false(it.timed);
	as_assess_item_at(&a, 2, &it);
	assert_string_equal(it.note, "low-air 1");
	as_assess_item_at(&a, 3, &it);
	assert_string_equal(it.note, "0 refused, 1 made");
	assert_int_equal(as_assess_item_at(&a, 4, &it), -1);
	assert_int_equal(as_assess_item_at(&a, -1, &it), -1);
	/* a crafted count (a damaged snapshot) reads no limit past the table */
	a.nlimits = AS_ASSESS_LIMITS + 5;
	assert_int_equal(as_assess_item_count(&a), 3);
}

/* A read-back assessment is checked field by field: a count of limits
 * past the table, a variable outside the list, a negative count and an
 * unterminated abort reason are each refused; the defaults pass. */
static void
test_valid(void **state)
{
	as_assess a = with_bottle_limit(10.0, 2.0), b;
	char err[160];

	(void)state;
	assert_int_equal(as_assess_valid(&a, err, sizeof err), 0);
	b = a;
	b.nlimits = AS_ASSESS_LIMITS + 1;
	assert_int_equal(as_assess_valid(&b, err, sizeof err), -1);
	b = a;
	b.nlimits = -1;
	assert_int_equal(as_assess_valid(&b, err, sizeof err), -1);
	b = a;
	b.limit[0].var = (as_assess_var)AS_AV_COUNT;
	assert_int_equal(as_assess_valid(&b, err, sizeof err), -1);
	assert_non_null(strstr(err, "limit 1"));
	b = a;
	b.refused[AS_IL_LOW_AIR] = -3;
	assert_int_equal(as_assess_valid(&b, err, sizeof err), -1);
	b = a;
	memset(b.abort_reason, 'x', sizeof b.abort_reason);
	assert_int_equal(as_assess_valid(&b, err, sizeof err), -1);
}

/*
 * A plant's figures, held between observations: fewer than 3 engines
 * running from 0 to 7 s (2 running from 5 to 7 s, 3 from 7 s) at 0.5
 * points/s = 3.5 points; the least receiver below 20 bar from 7 to 10 s
 * (a NAN observation at 5 s keeps 25 bar) at 1 point/s = 3 points; the
 * engines' sample in between counts neither; a requirement of 4
 * running at the end is missed (10 points), one of the receivers >= 15
 * bar met; then a clock gone back (a new plant) adds no time.  Total
 * 16.5 points: 83.5.
 */
static void
test_plant_figures(void **state)
{
	as_assess a;
	char err[128], line[200];
	as_sample s = smp_at(100.0, 1.0);

	(void)state;
	as_assess_init(&a);
	assert_int_equal(as_assess_add_limit(&a, AS_AV_RUNNING, 0, 3.0, 0.5,
	                                     err, sizeof err), 0);
	assert_int_equal(as_assess_add_limit(&a, AS_AV_RECEIVERS, 0, 20 * BAR,
	                                     1.0, err, sizeof err), 0);
	assert_int_equal(as_assess_add_require(&a, AS_AV_RUNNING, 0, 4.0, 10.0,
	                                       err, sizeof err), 0);
	assert_int_equal(as_assess_add_require(&a, AS_AV_RECEIVERS, 0, 15 * BAR,
	                                       20.0, err, sizeof err), 0);
	assert_true(as_assess_var_plant(AS_AV_RECEIVERS));
	assert_false(as_assess_var_plant(AS_AV_BOTTLE));
	as_assess_begin(&a);
	assert_true(a.limit[2].at_end);   /* begin keeps the kind */
	as_assess_plant(&a, 0.0, 0, 30 * BAR);
	as_assess_plant(&a, 5.0, 2, NAN);
	as_assess_sample(&a, &s);
	as_assess_plant(&a, 7.0, 3, 18 * BAR);
	as_assess_plant(&a, 10.0, 3, 18 * BAR);
	assert_near(a.limit[0].t_out, 7.0, 1e-12);
	assert_near(a.limit[1].t_out, 3.0, 1e-12);
	assert_near(a.elapsed, 10.0, 1e-12);
	assert_near(as_assess_penalty(&a), 3.5 + 3.0 + 10.0, 1e-12);
	assert_int_equal(as_assess_line(&a, 2, line, sizeof line), 0);
	assert_string_equal(line, "running >= 4 engines at the end: 1 x 10 "
	                    "points = 10.0 points (last seen 3 engines)");
	assert_int_equal(as_assess_line(&a, 3, line, sizeof line), 0);
	assert_string_equal(line, "receivers >= 15 bar at the end: 0 x 20 "
	                    "points = 0.0 points (last seen 18 bar)");
	as_assess_plant(&a, 2.0, 4, 18 * BAR);
	assert_near(a.elapsed, 10.0, 1e-12);
	assert_near(as_assess_score(&a), 100.0 - 16.5 + 10.0, 1e-12);
}

/* A plant's time limit cuts the held interval: 4 s allowed, observed at
 * 3 and 6 s with 1 running of 2 required: 4 s out. */
static void
test_plant_time_limit(void **state)
{
	as_assess a;
	char err[128];

	(void)state;
	as_assess_init(&a);
	assert_int_equal(as_assess_add_limit(&a, AS_AV_RUNNING, 0, 2.0, 1.0,
	                                     err, sizeof err), 0);
	a.time_limit = 4.0;
	as_assess_begin(&a);
	as_assess_plant(&a, 0.0, 1, 30 * BAR);
	as_assess_plant(&a, 3.0, 1, 30 * BAR);
	assert_false(a.timed_out);
	as_assess_plant(&a, 6.0, 2, 30 * BAR);
	assert_true(a.timed_out);
	assert_near(a.elapsed, 4.0, 1e-12);
	assert_near(a.limit[0].t_out, 4.0, 1e-12);
	as_assess_plant(&a, 9.0, 0, 30 * BAR);
	assert_near(a.limit[0].t_out, 4.0, 1e-12);
}

/* Failed starts: not listed at weight 0 (the breakdown as before); at
 * 15 points, two failures of three starts cost 30. */
static void
test_failed_starts(void **state)
{
	as_assess a;
	as_event ev;
	as_assess_item it;
	int n0;

	(void)state;
	as_assess_init(&a);
	as_assess_begin(&a);
	n0 = as_assess_item_count(&a);
	memset(&ev, 0, sizeof ev);
	for (int k = 0; k < 3; k++) {
		ev.kind = AS_EV_START;
		as_assess_event(&a, &ev);
		ev.kind = k < 2 ? AS_EV_FAILURE : AS_EV_SUCCESS;
		as_assess_event(&a, &ev);
	}
	assert_int_equal(a.failed, 2);
	assert_near(as_assess_penalty(&a), 0.0, 0.0);
	a.failed_weight = 15.0;
	assert_int_equal(as_assess_item_count(&a), n0 + 1);
	assert_int_equal(as_assess_item_at(&a, n0, &it), 0);
	assert_string_equal(it.what, "starts that failed");
	assert_near(it.points, 30.0, 1e-12);
	assert_near(as_assess_score(&a), 70.0, 1e-12);
	as_assess_begin(&a);
	assert_near(a.failed_weight, 15.0, 0.0);
	assert_int_equal(a.failed, 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_limit_time_weighted),
		cmocka_unit_test(test_limit_crossing_interpolated),
		cmocka_unit_test(test_new_sim_no_interval),
		cmocka_unit_test(test_time_limit),
		cmocka_unit_test(test_late_alarms),
		cmocka_unit_test(test_start_attempts),
		cmocka_unit_test(test_abort),
		cmocka_unit_test(test_abort_after_changeover),
		cmocka_unit_test(test_begin_and_lines),
		cmocka_unit_test(test_items),
		cmocka_unit_test(test_valid),
		cmocka_unit_test(test_plant_figures),
		cmocka_unit_test(test_plant_time_limit),
		cmocka_unit_test(test_failed_starts),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
