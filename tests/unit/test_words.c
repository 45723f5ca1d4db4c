/*
 * test_words.c - the one edit distance behind every "did you mean":
 * hand-counted cases, the swap of two neighbours costing 1, and the
 * optimal-string-alignment limit (no edit of a swapped pair).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "airstart/words.h"

static void
test_counted(void **state)
{
	(void)state;
	assert_int_equal(as_edit_distance("", ""), 0);
	assert_int_equal(as_edit_distance("", "abc"), 3);
	assert_int_equal(as_edit_distance("abc", ""), 3);
	assert_int_equal(as_edit_distance("tank", "tank"), 0);
	assert_int_equal(as_edit_distance("kitten", "sitting"), 3);
	assert_int_equal(as_edit_distance("inject", "injetc"), 1);
	assert_int_equal(as_edit_distance("tnak", "tank"), 1);
	assert_int_equal(as_edit_distance("misfre", "misfire"), 1);
	/* symmetric */
	assert_int_equal(as_edit_distance("valve", "leak"),
	                 as_edit_distance("leak", "valve"));
	/* optimal string alignment: "ca" -> "ac" -> "abc" is not allowed
	 * (the swapped pair is not edited again), so 3, not 2 */
	assert_int_equal(as_edit_distance("ca", "abc"), 3);
}

static void
test_long_words(void **state)
{
	char a[AS_WORD_MAX + 2], b[AS_WORD_MAX + 1];

	(void)state;
	memset(a, 'x', sizeof a - 1);
	a[sizeof a - 1] = '\0';
	memset(b, 'x', sizeof b - 1);
	b[sizeof b - 1] = '\0';
	/* at the limit compared, past it the longer length */
	assert_int_equal(as_edit_distance(b, b), 0);
	assert_int_equal(as_edit_distance(a, b), AS_WORD_MAX + 1);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_counted),
		cmocka_unit_test(test_long_words),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
