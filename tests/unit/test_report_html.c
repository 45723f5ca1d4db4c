/*
 * test_report_html.c - the pieces of report --html that a page test sees
 * only in part: every character HTML gives a meaning to is escaped, a
 * table row's cells are escaped and typed, a metric reads as `report'
 * prints it, and a session in which nothing has run writes no page.
 * (tests/repl/report-html.sh checks whole pages.)
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/ctx.h"
#include "cli/html.h"
#include "cli/report-html.h"

/* What fn wrote, malloc'd. */
static char *
written(void (*fn)(FILE *, const void *), const void *arg)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *mf = open_memstream(&buf, &len);

	assert_non_null(mf);
	fn(mf, arg);
	fclose(mf);
	return buf;
}

static void
text_fn(FILE *fp, const void *arg)
{
	html_text(fp, arg);
}

static void
row_fn(FILE *fp, const void *arg)
{
	html_row(fp, *(const int *)arg, 3,
	         (const char *const[]){ "a<b", NULL, "\"q\" & 'r'" });
}

static void
test_text_escaped(void **state)
{
	char *got;

	(void)state;
	got = written(text_fn, "<script>alert(\"x\" & 'y')</script> 3 > 2");
	assert_string_equal(got, "&lt;script&gt;alert(&quot;x&quot; &amp; "
	                    "&#39;y&#39;)&lt;/script&gt; 3 &gt; 2");
	free(got);
	got = written(text_fn, "plain 24.9 bar, 80 rpm");
	assert_string_equal(got, "plain 24.9 bar, 80 rpm");
	free(got);
	got = written(text_fn, "");
	assert_string_equal(got, "");
	free(got);
}

static void
test_row(void **state)
{
	int head = 1;
	char *got;

	(void)state;
	got = written(row_fn, &head);
	assert_string_equal(got, "<tr><th>a&lt;b</th><th></th><th>&quot;q&quot; "
	                    "&amp; &#39;r&#39;</th></tr>\n");
	free(got);
	head = 0;
	got = written(row_fn, &head);
	assert_string_equal(got, "<tr><td>a&lt;b</td><td></td><td>&quot;q&quot; "
	                    "&amp; &#39;r&#39;</td></tr>\n");
	free(got);
}

/* Metrics as `report' prints them: %.6g, the word, "-" not reached. */
static void
test_metric_value(void **state)
{
	as_metrics m;
	char buf[200];
	int air = -1, fuel = -1, outcome = -1, reason = -1;

	(void)state;
	memset(&m, 0, sizeof m);
	m.ended = 1;
	m.success = 1;
	m.air_used_kg = 4.115482;
	m.t_fuel_on_s = NAN;
	for (int i = 0; i < as_metric_count(); i++) {
		const char *n = as_metric_name(i);

		air = strcmp(n, "air_used_kg") == 0 ? i : air;
		fuel = strcmp(n, "t_fuel_on_s") == 0 ? i : fuel;
		outcome = strcmp(n, "outcome") == 0 ? i : outcome;
		reason = strcmp(n, "reason") == 0 ? i : reason;
	}
	assert_true(air >= 0 && fuel >= 0 && outcome >= 0 && reason >= 0);
	assert_int_equal(rh_metric_value(&m, air, buf, sizeof buf), 1);
	assert_string_equal(buf, "4.11548");
	assert_int_equal(rh_metric_value(&m, fuel, buf, sizeof buf), 0);
	assert_string_equal(buf, "-");
	assert_int_equal(rh_metric_value(&m, outcome, buf, sizeof buf), 0);
	assert_string_equal(buf, "success");
	assert_int_equal(rh_metric_value(&m, reason, buf, sizeof buf), 0);
	assert_string_equal(buf, "-");
}

/* Nothing has run: an error that says so, and no file. */
static void
test_nothing_run(void **state)
{
	char err[256], path[] = "/tmp/airstart-html-test-XXXXXX";
	char *msg = NULL;
	size_t len = 0;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *null = fopen("/dev/null", "w"), *ef = open_memstream(&msg, &len);
	cmd_ctx ctx;
	int fd = mkstemp(path);

	(void)state;
	assert_non_null(sc);
	assert_non_null(null);
	assert_non_null(ef);
	assert_true(fd >= 0);
	close(fd);
	unlink(path);
	ctx_init(&ctx, sc, null, ef);
	ctx.io.source = "t.air";
	ctx.io.line = 3;
	assert_int_equal(report_html(&ctx, path), CMD_ERROR);
	fflush(ef);
	assert_non_null(strstr(msg, "t.air:3: report --html: nothing has run"));
	assert_int_equal(access(path, F_OK), -1);
	ctx_free(&ctx);
	fclose(null);
	fclose(ef);
	free(msg);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_text_escaped),
		cmocka_unit_test(test_row),
		cmocka_unit_test(test_metric_value),
		cmocka_unit_test(test_nothing_run),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
