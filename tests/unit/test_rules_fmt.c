/*
 * test_rules_fmt.c - the text of the class rules' table: inside 79
 * columns, a unit after every number, the verdicts and margins of the
 * hand-calculated gensets-4 table, long texts on a line of their own,
 * unknown figures and a plant with no compressor, the sources as notes.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/rules.h"
#include "cli/rules_fmt.h"

#define G AS_ROLE_GENSET
#define M3H (1.0 / 3600.0)

static const as_plant_role roles4[] = { G, G, G, G };
static const as_rules_receiver recv2[] = { { 1.0, 30e5, 0, 0 },
                                           { 1.05, 30e5, 0, 0 } };
static const as_rules_compressor comp2[] = { { 60 * M3H, 0 },
                                             { 60 * M3H, 0 } };

static char *table_text(const as_rules_plant *p, const as_rules_figures *f)
{
	static as_rules_table t;
	as_rules r;
	char err[200];

	as_rules_default(&r);
	assert_int_equal(as_rules_check(&r, p, f, &t, err, sizeof err), 0);
	char *s = rules_fmt_table(&t);
	assert_non_null(s);
	return s;
}

/* The line of text that begins with head (NULL: none). */
static const char *line_of(const char *text, const char *head)
{
	for (const char *s = text; s && *s; s = strchr(s, '\n') ? strchr(s,
	                                                        '\n') + 1 : NULL)
		if (strncmp(s, head, strlen(head)) == 0)
			return s;
	return NULL;
}

static int is_number(const char *tok)
{
	char *end;

	if (!((tok[0] >= '0' && tok[0] <= '9') || tok[0] == '+' ||
	      tok[0] == '-'))
		return 0;
	strtod(tok, &end);
	return end != tok && *end == '\0';
}

/* Every line within 79 columns; in the table's rows, every number is
 * followed by a unit. */
static void check_shape(const char *text)
{
	int in_rows = 0;
	const char *s = text;

	while (*s) {
		const char *nl = strchr(s, '\n');
		assert_non_null(nl);
		int n = (int)(nl - s);
		if (n > RULES_FMT_WIDTH)
			fail_msg("line of %d columns: %.*s", n, n, s);
		if (strncmp(s, "sources:", 8) == 0)
			in_rows = 0;
		if (in_rows) {
			char line[256], *save, *tok, *prev = NULL;
			snprintf(line, sizeof line, "%.*s", n, s);
			/* the numbers begin with the required column's >= or <=
			 * (the requirement's text may hold "engine 1") */
			char *req = strstr(line, ">= ") ? strstr(line, ">= ") :
			            strstr(line, "<= ");
			for (tok = req ? strtok_r(req, " ", &save) : NULL; tok;
			     tok = strtok_r(NULL, " ", &save)) {
				if (prev && is_number(prev) &&
				    !((tok[0] >= 'a' && tok[0] <= 'z') || tok[0] == '%'))
					fail_msg("a number without its unit in: %.*s", n, s);
				prev = tok;
			}
			if (prev && is_number(prev))
				fail_msg("a number without its unit at the end: %.*s", n, s);
		}
		if (strncmp(s, "requirement", 11) == 0)
			in_rows = 1;
		s = nl + 1;
	}
}

/* gensets-4, hand numbers as test_rules.c's: 7 starts alone (+4), the
 * plant 10 of 12 (-2, fail); receivers 1.0 and 1.05 m3, (1.05 - 1.0) /
 * 1.05 = 4.8 % of 10 %; 2.05 m3 x 30e5 / 101325 = 60.696 m3 of free air
 * at 120 m3/h: 30.3 min of 60, 29.7 min to spare. */
static void test_gensets4(void **state)
{
	const char *const names[] = { "G1", "G2", "G3", "G4" };
	const as_rules_plant p = { 4, roles4, names, 2, recv2, 2, comp2,
	                           101325.0, 293.15 };
	const int starts[] = { 7, 7, 7, 7 };
	const as_rules_figures f = { starts, 10 };
	char *s = table_text(&p, &f);
	const char *l;

	(void)state;
	check_shape(s);
	assert_non_null(strstr(s, "class rules DNV/IACS: 8 pass, 1 fail, 0 not "
	                       "simulated\n"));
	l = line_of(s, "G1 (generator set)");
	assert_non_null(l);
	assert_true(strstr(l, ">= 3 starts") < strstr(l, "7 starts"));
	assert_true(strstr(l, "7 starts") < strstr(l, "+4 starts"));
	assert_true(strstr(l, "+4 starts") < strstr(l, " pass [1]\n"));
	l = line_of(s, "plant (worst order)");
	assert_non_null(l);
	assert_non_null(strstr(l, ">= 12 starts"));
	assert_non_null(strstr(l, "-2 starts fail [1]\n"));
	l = line_of(s, "receiver sizes 1-1.05 m3");
	assert_non_null(l);
	assert_non_null(strstr(l, "<= 10.0 %"));
	assert_non_null(strstr(l, "4.8 %"));
	assert_non_null(strstr(l, "+5.2 %"));
	l = line_of(s, "charge from atmospheric");
	assert_non_null(l);
	assert_non_null(strstr(l, "<= 60.0 min"));
	assert_non_null(strstr(l, "30.3 min"));
	assert_non_null(strstr(l, "+29.7 min pass"));
	l = line_of(s, "[1]  DNV Pt.4 Ch.6 (starting air), generator sets\n");
	assert_non_null(l);
	assert_non_null(line_of(s, "[2]  IACS UR M61; DNV Pt.4 Ch.6"));
	free(s);
}

/* Not simulated: "-" and n/a; no compressor: the charge is "never"; a
 * name too long for its column puts the text on a line of its own. */
static void test_unknown_never_long(void **state)
{
	const char *const names[] = { "a-generator-set-named-at-length", "G2",
	                              "G3", "G4" };
	const as_rules_plant p = { 4, roles4, names, 2, recv2, 0, NULL, 0, 0 };
	char *s = table_text(&p, NULL);
	const char *l;

	(void)state;
	check_shape(s);
	l = line_of(s, "a-generator-set-named-at-length (generator set)\n");
	assert_non_null(l);
	l = strchr(l, '\n') + 1;  /* its numbers on the next line */
	assert_true(l[0] == ' ');
	assert_true(strstr(l, ">= 3 starts") < strchr(l, '\n'));
	assert_true(strstr(l, "n/a [1]\n") < strchr(l, '\n') + 1);
	l = line_of(s, "charge from atmospheric");
	assert_non_null(strstr(l, " never "));
	assert_non_null(strstr(l, " - fail [2]\n"));
	assert_non_null(strstr(s, "5 not simulated"));
	free(s);
}

/* A long source wraps at a blank, inside the width. */
static void test_long_source(void **state)
{
	static as_rules_table t;
	const as_rules_plant p = { 4, roles4, NULL, 2, recv2, 2, comp2, 0, 0 };
	as_rules r;
	char err[200];

	(void)state;
	as_rules_default(&r);
	assert_int_equal(as_rules_set(&r, "charge.time.source", "Society X "
	                 "Rules for Classification of Ships, Part 5 Main and "
	                 "auxiliary machinery, Chapter 2", err, sizeof err), 0);
	assert_int_equal(as_rules_check(&r, &p, NULL, &t, err, sizeof err), 0);
	char *s = rules_fmt_table(&t);
	check_shape(s);
	/* 91 characters in 79 - 5 columns: the last blank within 74 is the
	 * one after "auxiliary" */
	assert_non_null(strstr(s, "Main and auxiliary\n     machinery, Chapter "
	                       "2\n"));
	free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_gensets4),
		cmocka_unit_test(test_unknown_never_long),
		cmocka_unit_test(test_long_source),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
