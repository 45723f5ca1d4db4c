/*
 * test_report_html.c - the pieces of report --html that a page test sees
 * only in part: every character HTML gives a meaning to is escaped, a
 * table row's cells are escaped and typed, a name breaks only where a
 * reader would break it, a metric reads as `report' prints it, a session
 * in which nothing has run writes no page, and a plant session writes its plant section and the studies' answers table.
 * (tests/repl/report-html.sh and report-plant.sh check whole pages.)
 * Run from the project root (the shipped plant is read from scenarios/).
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

#include "airstart/plant.h"
#include "cli/answers.h"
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

static void
name_fn(FILE *fp, const void *arg)
{
	html_name(fp, arg);
}

/* A name breaks after '_' and '.' before a letter, never inside a number
 * or after its last character, and is escaped as any text. */
static void
test_name_breaks(void **state)
{
	static const char *const cases[][2] = {
		{ "bottle_start_bar", "bottle_<wbr>start_<wbr>bar" },
		{ "size.onoff.volume_m3", "size.<wbr>onoff.<wbr>volume_<wbr>m3" },
		{ "tank.volume=0.5", "tank.<wbr>volume=0.5" },
		{ "x_", "x_" },
		{ "a<b_c", "a&lt;b_<wbr>c" },
		{ "", "" },
	};
	char *got;

	(void)state;
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		got = written(name_fn, cases[i][0]);
		assert_string_equal(got, cases[i][1]);
		free(got);
	}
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

/* The page a session writes, malloc'd (NULL: refused, the message
 * flushed to the context's error stream). */
static char *
page_of(cmd_ctx *ctx)
{
	char path[] = "/tmp/airstart-html-test-XXXXXX";
	int fd = mkstemp(path);
	char *buf = NULL;
	long n;
	FILE *fp;

	assert_true(fd >= 0);
	close(fd);
	unlink(path);
	if (report_html(ctx, path) != CMD_OK) {
		fflush(ctx->io.err);
		return NULL;
	}
	fp = fopen(path, "r");
	assert_non_null(fp);
	fseek(fp, 0, SEEK_END);
	n = ftell(fp);
	rewind(fp);
	buf = calloc(1, (size_t)n + 1);
	assert_non_null(buf);
	assert_int_equal(fread(buf, 1, (size_t)n, fp), (size_t)n);
	fclose(fp);
	unlink(path);
	return buf;
}

/* Text between the first `from' and the `to' after it, malloc'd. */
static char *
between(const char *s, const char *from, const char *to)
{
	const char *a = strstr(s, from), *b;
	char *out;

	assert_non_null(a);
	b = strstr(a, to);
	assert_non_null(b);
	out = strndup(a, (size_t)(b - a));
	assert_non_null(out);
	return out;
}

/*
 * A plant loaded, nothing pressed: refused as before.  Its engine G2
 * started and run to the outcome: a page with the plant section (every
 * engine, the receivers as filled and now, each compressor, the books)
 * and G2's outcome row with the figures its own metrics hold; answers
 * set here (a study's names, a NaN among them) are listed with their
 * units, each once, in the table's order.
 */
static void
test_plant_section(void **state)
{
	char err[900], *msg = NULL, *pg, *sec, row[400];
	size_t len = 0;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *null = fopen("/dev/null", "w"), *ef = open_memstream(&msg, &len);
	as_plant_desc *d = as_plant_desc_load("scenarios/plants/gensets-4.ini",
	                                      err, sizeof err);
	const as_metrics *m;
	cmd_ctx ctx;

	(void)state;
	assert_non_null(sc);
	assert_non_null(d);
	ctx_init(&ctx, sc, null, ef);
	ctx.ses.plant = as_plant_new(d, err, sizeof err);
	assert_non_null(ctx.ses.plant);
	as_plant_desc_free(d);
	assert_null(page_of(&ctx));
	assert_non_null(strstr(msg, "report --html: nothing has run"));
	assert_int_equal(as_plant_start(ctx.ses.plant, 1, err, sizeof err), 0);
	assert_int_equal(as_plant_run_outcome(ctx.ses.plant, err, sizeof err),
	                 AS_OK);
	assert_int_equal(answers_set(&ctx.ses.answers, "blackout.running", 3,
	                             ""), 0);
	assert_int_equal(answers_set(&ctx.ses.answers, "rules.margin_kg",
	                             -1.25, "kg"), 0);
	assert_int_equal(answers_set(&ctx.ses.answers, "blackout.first_s", NAN,
	                             "s"), 0);
	pg = page_of(&ctx);
	assert_non_null(pg);
	sec = between(pg, "<section id=\"plant\">", "</section>");
	assert_non_null(strstr(sec, "<h2>Plant gensets-4</h2>"));
	for (int i = 1; i <= 4; i++) {
		snprintf(row, sizeof row, "<tr><td>G%d</td><td>genset</td><td>"
		         "../c26-33l9.ini</td><td>gas</td><td>onoff</td><td>time"
		         "</td><td>R1 R2</td></tr>", i);
		assert_non_null(strstr(sec, row));
	}
	assert_non_null(strstr(sec, "<tr><td>R1</td><td class=\"num\">2.000"
	                       "</td><td class=\"num\">30.00</td><td class="
	                       "\"num\">318.0</td>"));
	assert_non_null(strstr(sec, "<tr><td>C2</td><td class=\"num\">60.0</td>"
	                       "<td class=\"num\">24.00</td><td class=\"num\">"
	                       "30.00</td><td>R1 R2</td>"));
	m = as_sim_metrics(as_plant_sim(ctx.ses.plant, 1));
	assert_true(m->success);
	snprintf(row, sizeof row, "<tr><td>G2</td><td>RUNNING</td><td>yes</td>"
	         "<td class=\"num\">%.3f</td><td class=\"num\">%.3f</td><td>%s"
	         "</td></tr>", m->t_end_s, m->air_used_kg, m->reason);
	assert_non_null(strstr(sec, row));
	assert_non_null(strstr(sec, "<tr><td>G3</td><td>READY</td><td>not "
	                       "started</td><td class=\"num\">-</td>"));
	assert_non_null(strstr(sec, "<td>out of the receivers - to the "
	                       "starters - leaked</td>"));
	free(sec);
	sec = between(pg, "<section id=\"answers\">", "</section>");
	assert_non_null(strstr(sec, "<tr><td>blackout.running</td><td class="
	                       "\"num\">3</td><td></td></tr>\n<tr><td>rules."
	                       "margin_kg</td><td class=\"num\">-1.25</td><td>"
	                       "kg</td></tr>\n<tr><td>blackout.first_s</td><td "
	                       "class=\"num\">not reached</td><td>s</td></tr>"));
	free(sec);
	free(pg);
	/* the answers alone are something to report */
	as_plant_free(ctx.ses.plant);
	ctx.ses.plant = NULL;
	pg = page_of(&ctx);
	assert_non_null(pg);
	assert_null(strstr(pg, "id=\"plant\""));
	assert_non_null(strstr(pg, "<td>blackout.running</td>"));
	free(pg);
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
		cmocka_unit_test(test_name_breaks),
		cmocka_unit_test(test_metric_value),
		cmocka_unit_test(test_nothing_run),
		cmocka_unit_test(test_plant_section),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
