/*
 * test_answers.c - the session's table of named study figures
 * (src/cli/answers.c): a name holds the last value stored, a study's
 * rerun forgets only its own names, the table refuses what does not fit,
 * and a table read back from a file is checked field by field.
 */
#include "testutil.h"

#include <string.h>

#include "cli/answers.h"

static ses_answers T;   /* 12 kB: not on the stack */

static void
test_set_find_replace(void **state)
{
	const ses_answer *a;

	(void)state;
	memset(&T, 0, sizeof T);
	assert_null(answers_find(&T, "blackout.running"));
	assert_int_equal(answers_set(&T, "blackout.running", 3, ""), 0);
	assert_int_equal(answers_set(&T, "blackout.first_run_s", 4.5, "s"), 0);
	assert_int_equal(answers_set(&T, "blackout.running", 4, ""), 0);
	assert_int_equal(T.n, 2);
	a = answers_find(&T, "blackout.running");
	assert_non_null(a);
	assert_true(a->value == 4.0);
	assert_string_equal(answers_find(&T, "blackout.first_run_s")->unit,
	                    "s");
}

/* "size.plant" is a study of its own beside a possible "size": the
 * longest prefix names the study, and forgetting one leaves the other */
static void
test_forget_is_per_study(void **state)
{
	(void)state;
	memset(&T, 0, sizeof T);
	assert_int_equal(answers_set(&T, "rules.failed", 0, ""), 0);
	assert_int_equal(answers_set(&T, "blackout.running", 4, ""), 0);
	assert_int_equal(answers_set(&T, "size.plant.volume_m3", 2.5, "m3"),
	                 0);
	assert_int_equal(answers_set(&T, "rules.passed", 9, ""), 0);
	assert_string_equal(answers_study_of("size.plant.volume_m3")->command,
	                    "size --plant");
	assert_null(answers_study_of("blackouts.running"));
	assert_null(answers_study_of("rules"));
	answers_forget(&T, "rules");
	assert_int_equal(T.n, 2);
	assert_null(answers_find(&T, "rules.failed"));
	assert_non_null(answers_find(&T, "blackout.running"));
	assert_non_null(answers_find(&T, "size.plant.volume_m3"));
	/* what was forgotten is zeroed, not left behind the count */
	assert_int_equal(T.a[2].name[0], '\0');
	assert_int_equal(T.a[3].name[0], '\0');
}

/* `size' and `size --plant' are two studies under one word: each forgets
 * its own figures only */
static void
test_forget_nested_study(void **state)
{
	(void)state;
	memset(&T, 0, sizeof T);
	assert_int_equal(answers_set(&T, "size.plant.volume_m3", 1.6, "m3"), 0);
	assert_int_equal(answers_set(&T, "size.onoff.volume_m3", 1.2, "m3"), 0);
	assert_string_equal(answers_study_of("size.onoff.volume_m3")->command,
	                    "size");
	answers_forget(&T, "size");
	assert_int_equal(T.n, 1);
	assert_non_null(answers_find(&T, "size.plant.volume_m3"));
	assert_int_equal(answers_set(&T, "size.onoff.volume_m3", 1.2, "m3"), 0);
	answers_forget(&T, "size.plant");
	assert_int_equal(T.n, 1);
	assert_non_null(answers_find(&T, "size.onoff.volume_m3"));
}

static void
test_limits(void **state)
{
	char name[ANSWER_NAME_MAX + 8];

	(void)state;
	memset(&T, 0, sizeof T);
	memset(name, 'x', sizeof name - 1);
	name[sizeof name - 1] = '\0';
	assert_int_equal(answers_set(&T, name, 1, ""), -1);
	assert_int_equal(answers_set(&T, "rules.a", 1,
	                             "a unit far too long for it"), -1);
	for (int i = 0; i < ANSWERS_MAX; i++) {
		char n[32];

		snprintf(n, sizeof n, "rules.line%d", i);
		assert_int_equal(answers_set(&T, n, i, ""), 0);
	}
	assert_int_equal(answers_set(&T, "rules.one_more", 1, ""), -1);
	/* replacing one still works on a full table */
	assert_int_equal(answers_set(&T, "rules.line7", 70, ""), 0);
	assert_true(answers_find(&T, "rules.line7")->value == 70.0);
}

/* what a damaged or crafted snapshot could hold */
static void
test_valid(void **state)
{
	char err[160];

	(void)state;
	memset(&T, 0, sizeof T);
	assert_int_equal(answers_set(&T, "rules.failed", 0, ""), 0);
	assert_int_equal(answers_set(&T, "blackout.first_run_s", NAN, "s"), 0);
	assert_int_equal(answers_valid(&T, err, sizeof err), 0);
	T.n = ANSWERS_MAX + 1;
	assert_int_equal(answers_valid(&T, err, sizeof err), -1);
	assert_non_null(strstr(err, "allowed 0 .."));
	T.n = -1;
	assert_int_equal(answers_valid(&T, err, sizeof err), -1);
	T.n = 2;
	memset(T.a[0].name, 'r', sizeof T.a[0].name);
	assert_int_equal(answers_valid(&T, err, sizeof err), -1);
	assert_non_null(strstr(err, "unterminated"));
	strcpy(T.a[0].name, "nostudy.x");
	assert_int_equal(answers_valid(&T, err, sizeof err), -1);
	assert_non_null(strstr(err, "no study"));
	strcpy(T.a[0].name, "rules.x");
	T.a[0].value = INFINITY;
	assert_int_equal(answers_valid(&T, err, sizeof err), -1);
	T.a[0].value = 1;
	strcpy(T.a[0].name, "rules.\x1b[2J");
	assert_int_equal(answers_valid(&T, err, sizeof err), -1);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_set_find_replace),
		cmocka_unit_test(test_forget_is_per_study),
		cmocka_unit_test(test_forget_nested_study),
		cmocka_unit_test(test_limits),
		cmocka_unit_test(test_valid),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
