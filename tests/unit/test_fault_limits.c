/*
 * test_fault_limits.c - a fault typed at the limit its message states is
 * accepted, and one just past it refused with a message that does not
 * read as the limit.  The property test (seed 11, scenario 45571) drew
 * "sensor noise 100 rpm": turned into rad/s and back it came to
 * 100.00000000000001 rpm and was refused as out of 0 .. 100.
 */
#include "testutil.h"

#include <string.h>

#include "airstart/sim.h"

static int
parse(const char *text, char *err, size_t errlen)
{
	as_fault f;

	err[0] = '\0';
	return as_fault_parse(text, 9, 0.0, &f, err, errlen);
}

static void
test_sensor_limits(void **state)
{
	static const char *const ok[] = {
		"sensor noise 100 rpm", "sensor noise 0 rpm",
		"sensor bias 100 rpm", "sensor bias -100 rpm",
		"sensor noise 10.471975511965978 rad/s",
		"sensor bias -10.471975511965978 rad/s", NULL
	};
	char err[256];

	(void)state;
	for (int i = 0; ok[i] != NULL; i++)
		if (parse(ok[i], err, sizeof err) != 0)
			fail_msg("%s refused: %s", ok[i], err);
	assert_int_not_equal(parse("sensor noise 100.0000001 rpm", err,
	                           sizeof err), 0);
	assert_non_null(strstr(err, "100.0000001 is out of range; allowed "
	                       "0 .. 100"));
	assert_int_not_equal(parse("sensor bias -100.001 rpm", err,
	                           sizeof err), 0);
	assert_non_null(strstr(err, "-100.001 is out of range"));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sensor_limits),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
