/*
 * test_csv_put.c - the CSV fields the commands write (src/cli/csv_put.c):
 * quotes doubled inside quotes, a plain field left bare, an empty cell for
 * a figure not reached, the infinities as Python's float() reads them.
 */
#include "testutil.h"

#include <stdio.h>
#include <string.h>

#include "cli/csv_put.h"

/* what was written to fp, in buf; fp closed */
static void
captured(FILE *fp, char *buf, size_t len)
{
	size_t n;

	rewind(fp);
	n = fread(buf, 1, len - 1, fp);
	buf[n] = '\0';
	fclose(fp);
}

static void
written(char *buf, size_t len, void (*fn)(FILE *, const char *),
        const char *s)
{
	FILE *fp = tmpfile();

	assert_non_null(fp);
	fn(fp, s);
	captured(fp, buf, len);
}

static void
number(char *buf, size_t len, double v)
{
	FILE *fp = tmpfile();

	assert_non_null(fp);
	csv_put_number(fp, v);
	captured(fp, buf, len);
}

static void
test_text(void **state)
{
	char b[128];

	(void)state;
	written(b, sizeof b, csv_put_quoted, "plain");
	assert_string_equal(b, "\"plain\"");
	written(b, sizeof b, csv_put_quoted, "say \"no\", twice");
	assert_string_equal(b, "\"say \"\"no\"\", twice\"");
	written(b, sizeof b, csv_put_field, "G1 (generator set)");
	assert_string_equal(b, "G1 (generator set)");
	written(b, sizeof b, csv_put_field, "DNV Pt.4, Ch.6");
	assert_string_equal(b, "\"DNV Pt.4, Ch.6\"");
	written(b, sizeof b, csv_put_field, "two\nlines");
	assert_string_equal(b, "\"two\nlines\"");
	written(b, sizeof b, csv_put_field, "");
	assert_string_equal(b, "");
}

static void
test_numbers(void **state)
{
	char b[64];

	(void)state;
	number(b, sizeof b, 6.4248412);
	assert_string_equal(b, "6.42484");
	number(b, sizeof b, NAN);
	assert_string_equal(b, "");
	number(b, sizeof b, INFINITY);
	assert_string_equal(b, "inf");
	number(b, sizeof b, -INFINITY);
	assert_string_equal(b, "-inf");
	number(b, sizeof b, 1e-300);
	assert_string_equal(b, "1e-300");
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_text),
		cmocka_unit_test(test_numbers),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
