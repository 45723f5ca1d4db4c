/*
 * test_plant_starts_left.c - a plant engine's starts left from the
 * receivers as they stand (as_plant_starts_remaining): from gensets-4 as
 * filled it is the class rules' figure for that engine (their own
 * sequence of starts, plant_rules.c), one start of the engine takes one
 * off it, the plant asked is left as it was, receivers isolated leave
 * none, and a bad engine is refused.  Run from the project root.
 */
#include "testutil.h"
#include "plant_testutil.h"

#include <math.h>
#include <string.h>

#include "airstart/plant_engine.h"
#include "airstart/plant_faults.h"
#include "airstart/plant_rules.h"

static void
count_ok(const as_plant *p, int i, as_starts_left *sl)
{
	char err[600];

	if (as_plant_starts_remaining(p, i, sl, err, sizeof err) != 0)
		fail_msg("%s", err);
}

static void
test_as_rules_say(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	as_plant_figures f;
	as_starts_left sl;
	char err[600];
	double pg0, pg1;

	(void)state;
	assert_int_equal(as_plant_figures_sim(d, 0, NULL, &f, err, sizeof err), 0);
	as_plant_receiver_state(p, 0, &pg0, NULL, NULL);
	count_ok(p, 1, &sl);
	/* the rules refuse a start below the least pressure, this count
	 * asks the start itself: the same to within the last start */
	assert_true(abs(sl.starts - f.starts[1]) <= 1);
	assert_true(sl.starts >= 10);
	assert_int_equal(sl.next, AS_START_FAILS);
	assert_true(sl.left_pa < pg0 && sl.left_pa > 0.0);
	/* the plant asked is untouched */
	as_plant_receiver_state(p, 0, &pg1, NULL, NULL);
	assert_true(pg1 == pg0 && as_plant_time(p) == 0.0);
	assert_false(as_sim_metrics(as_plant_sim(p, 1))->started);
	as_plant_free(p);
	as_plant_desc_free(d);
}

static void
test_one_start_takes_one(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	as_starts_left before, after;
	char err[600];

	(void)state;
	count_ok(p, 0, &before);
	assert_int_equal(as_plant_start(p, 0, err, sizeof err), 0);
	assert_int_equal(as_plant_run_outcome(p, err, sizeof err), AS_OK);
	assert_true(as_sim_metrics(as_plant_sim(p, 0))->success);
	/* running on: the count stops it and lets it come to rest first */
	count_ok(p, 0, &after);
	assert_int_equal(after.starts, before.starts - 1);
	as_plant_free(p);
	as_plant_desc_free(d);
}

static void
test_isolated_none(void **state)
{
	as_plant_desc *d = load_ok(GENSETS);
	as_plant *p = new_ok(d);
	as_plant_fault pf;
	as_starts_left sl;
	char err[600];

	(void)state;
	for (int r = 0; r < 2; r++) {
		assert_int_equal(as_plant_fault_parse(p, r ? "receiver R2 isolated" :
		                 "receiver R1 isolated", &pf, err, sizeof err), 0);
		assert_true(as_plant_fault_add(p, &pf, err, sizeof err) > 0);
	}
	count_ok(p, 2, &sl);
	assert_int_equal(sl.starts, 0);
	assert_int_not_equal(sl.next, AS_START_SUCCEEDS);
	assert_int_equal(as_plant_starts_remaining(p, 7, &sl, err, sizeof err),
	                 -1);
	assert_int_equal(sl.starts, -1);
	assert_non_null(strstr(err, "no engine 8"));
	as_plant_free(p);
	as_plant_desc_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_as_rules_say),
		cmocka_unit_test(test_one_start_takes_one),
		cmocka_unit_test(test_isolated_none),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
