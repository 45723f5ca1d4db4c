/*
 * test_rules_ini.c - a yard's own numbers in [rules]: overrides read over
 * the default, the plant file's other sections left to the plant, the
 * FILE:LINE messages and "did you mean", a failed load changing nothing,
 * and the set written back as a section that reads back to it.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/rules.h"

static const char plant_text[] =
	"# a plant file: its own sections and a [rules] of another society\n"
	"[plant]\n"
	"name = ferry\n"
	"[engine G1]\n"
	"role = genset\n"
	"[rules]\n"
	"name = Society X 2025\n"
	"  starts.genset = 4 starts   # indented, with a comment\n"
	"starts.genset.source = Society X Pt.5 Ch.2\n"
	"receivers.tolerance = 15 %\n"
	"charge.time = 45 min\n"
	"[receiver 1]\n"
	"volume = 1.0\n";

static void test_override_in_plant(void **state)
{
	as_rules r, d;
	char err[300] = "";

	(void)state;
	as_rules_default(&r);
	as_rules_default(&d);
	assert_int_equal(as_rules_load_text(&r, "ferry.ini", plant_text, 0, err,
	                                    sizeof err), 0);
	assert_string_equal(r.name, "Society X 2025");
	assert_true(r.value[AS_RULE_GENSET] == 4);
	assert_string_equal(r.source[AS_RULE_GENSET], "Society X Pt.5 Ch.2");
	assert_true(r.value[AS_RULE_RECEIVERS_TOL] == 0.15);
	assert_true(r.value[AS_RULE_CHARGE_TIME] == 2700);
	/* what the file does not give stays */
	assert_true(r.value[AS_RULE_REVERSIBLE] == d.value[AS_RULE_REVERSIBLE]);
	assert_string_equal(r.source[AS_RULE_CHARGE_TIME],
	                    d.source[AS_RULE_CHARGE_TIME]);
}

static void test_defaults(void **state)
{
	as_rules r;

	(void)state;
	as_rules_default(&r);
	assert_string_equal(r.name, "DNV/IACS");
	assert_true(r.value[AS_RULE_GENSET] == 3);
	assert_true(r.value[AS_RULE_REVERSIBLE] == 12);
	assert_true(r.value[AS_RULE_CLUTCHED] == 6);
	assert_true(r.value[AS_RULE_MULTI_PER_ENGINE] == 3);
	assert_true(r.value[AS_RULE_MULTI_MIN] == 12);
	assert_true(r.value[AS_RULE_MULTI_MAX] == 18);
	assert_true(r.value[AS_RULE_EMERGENCY] == 3);
	assert_true(r.value[AS_RULE_CHARGE_TIME] == 3600);
	for (int i = 0; i < AS_RULE_COUNT_; i++) {
		assert_non_null(as_rules_key(i));
		assert_true(strlen(r.source[i]) > 0);
	}
	assert_null(as_rules_key(AS_RULE_COUNT_));
}

/* load text; expect failure with a message holding want */
static void load_bad(const char *text, unsigned flags, const char *want)
{
	as_rules r, before;
	char err[400] = "";

	as_rules_default(&r);
	before = r;
	if (as_rules_load_text(&r, "yard.ini", text, flags, err, sizeof err) == 0)
		fail_msg("accepted: %s", text);
	if (!strstr(err, want))
		fail_msg("message '%s' lacks '%s'", err, want);
	if (memcmp(&r, &before, sizeof r) != 0)
		fail_msg("a failed load changed the rules: %s", text);
}

static void test_errors(void **state)
{
	(void)state;
	load_bad("[rules]\nname = X\nstarts.gensets = 4\n", 0,
	         "yard.ini:3: unknown key 'starts.gensets' in [rules]; did you "
	         "mean 'starts.genset'?");
	load_bad("[rules]\nstarts.genset = 4\n\nstarts.genset = 5\n", 0,
	         "yard.ini:4: starts.genset given twice in this file (first on "
	         "line 2)");
	load_bad("[rules]\nstarts.clutched = three\n", 0,
	         "yard.ini:2: starts.clutched: 'three' is not a whole number");
	load_bad("[rules]\nstarts.clutched = 6.5\n", 0, "yard.ini:2:");
	load_bad("[rules]\nstarts.clutched = 6 bar!\n", 0,
	         "yard.ini:2: starts.clutched: junk after the number");
	load_bad("[rules]\nreceivers.tolerance = 150 %\n", 0,
	         "yard.ini:2: receivers.tolerance: '150 %' is out of range; "
	         "give 0 % to 100 %");
	load_bad("[rules]\ncharge.time = 30 bar\n", 0,
	         "yard.ini:2: 30 bar is a pressure; charge.time is a time");
	load_bad("[rules]\nstarts.multi_max = 10\n", 0,
	         "yard.ini:2: starts.multi_min (12) is above starts.multi_max "
	         "(10)");
	load_bad("[rules]\nname =\n", 0, "yard.ini:2: name: give a text");
	load_bad("[rules]\nthis is no INI line\n", 0, "yard.ini:2: not an INI "
	         "line");
	load_bad("[rulez]\nstarts.genset = 4\n", AS_RULES_ONLY,
	         "yard.ini:2: unknown section [rulez]; a rules file has [rules] "
	         "only (did you mean [rules]?)");
	load_bad("starts.genset = 4\n", AS_RULES_ONLY,
	         "yard.ini:1: key 'starts.genset' outside any section");
}

/* A rules file alone (AS_RULES_ONLY) from disk; and one not there. */
static void test_file(void **state)
{
	char path[] = "/tmp/test_rules_XXXXXX", err[400] = "";
	as_rules r;
	int fd = mkstemp(path);
	const char text[] = "[rules]\nstarts.reversible = 10\n";

	(void)state;
	assert_true(fd >= 0);
	assert_int_equal(write(fd, text, sizeof text - 1), (int)sizeof text - 1);
	close(fd);
	as_rules_default(&r);
	assert_int_equal(as_rules_load_file(&r, path, AS_RULES_ONLY, err,
	                                    sizeof err), 0);
	assert_true(r.value[AS_RULE_REVERSIBLE] == 10);
	unlink(path);
	assert_int_equal(as_rules_load_file(&r, path, 0, err, sizeof err), -1);
	assert_non_null(strstr(err, "cannot open"));
}

/* Written back, a changed set reads back to itself; the default writes
 * its name only. */
static void test_round_trip(void **state)
{
	as_rules r, back;
	char buf[4096], err[300];

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_write(&r, buf, sizeof buf),
	                 strlen("[rules]\nname = DNV/IACS\n"));
	assert_string_equal(buf, "[rules]\nname = DNV/IACS\n");
	assert_int_equal(as_rules_load_text(&r, "ferry.ini", plant_text, 0, err,
	                                    sizeof err), 0);
	r.value[AS_RULE_RECEIVERS_TOL] = 0.1 + 0.2;  /* no short decimal */
	size_t n = as_rules_write(&r, buf, sizeof buf);
	assert_true(n < sizeof buf);
	as_rules_default(&back);
	assert_int_equal(as_rules_load_text(&back, "saved.ini", buf,
	                                    AS_RULES_ONLY, err, sizeof err), 0);
	assert_memory_equal(&back, &r, sizeof r);
	/* a short buffer: the length it needed, the text cut */
	assert_int_equal(as_rules_write(&r, buf, 10), n);
	assert_int_equal(strlen(buf), 9);
	assert_int_equal(as_rules_write(&r, NULL, 0), n);
}

/* as_rules_set alone, as a plant loader calls it per key. */
static void test_set(void **state)
{
	as_rules r;
	char err[300];

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_set(&r, "charge.time", "1.5", err, sizeof err),
	                 0);
	assert_true(r.value[AS_RULE_CHARGE_TIME] == 5400);
	assert_int_equal(as_rules_set(&r, "starts.emergency.source",
	                              "SOLAS as amended # not a comment here",
	                              err, sizeof err), -1);
	assert_int_equal(as_rules_set(&r, "name", "X ; 2025", err, sizeof err),
	                 -1);
	assert_non_null(strstr(err, "which begin a comment"));
	assert_int_equal(as_rules_set(&r, "name", "X;2025", err, sizeof err), 0);
	assert_int_equal(as_rules_set(&r, "charge.tme", "1", err, sizeof err),
	                 -1);
	assert_non_null(strstr(err, "did you mean 'charge.time'?"));
	assert_int_equal(as_rules_set(&r, "starts.genset.sorce", "x", err,
	                              sizeof err), -1);
	assert_non_null(strstr(err, "did you mean 'starts.genset.source'?"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_defaults),
		cmocka_unit_test(test_override_in_plant),
		cmocka_unit_test(test_errors),
		cmocka_unit_test(test_file),
		cmocka_unit_test(test_round_trip),
		cmocka_unit_test(test_set),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
