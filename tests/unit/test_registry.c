/*
 * test_registry.c - `help' reads the tables and nothing else: every
 * command of the table with its usage, every fault word of the library
 * after `help inject', every event after `help events', every metric
 * after `help report'; the fault words agree with the enum of kinds and
 * with the parser.  (tests/repl/registry.sh holds the man page to the
 * same help.)
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/metrics.h"
#include "airstart/sim.h"
#include "cli/cmd.h"
#include "cli/ctx.h"

/* What the command line prints, malloc'ed. */
static char *
run(const char *line)
{
	char err[256], *buf = NULL, *argv[4], copy[128];
	size_t len = 0;
	int argc = 0;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *out = open_memstream(&buf, &len);
	cmd_ctx ctx;

	assert_non_null(sc);
	assert_non_null(out);
	snprintf(copy, sizeof copy, "%s", line);
	for (char *p = strtok(copy, " "); p != NULL && argc < 4;
	     p = strtok(NULL, " "))
		argv[argc++] = p;
	ctx_init(&ctx, sc, out, stderr);
	ctx.quiet = 1;
	assert_int_equal(cmd_execute(&ctx, argc, argv), CMD_OK);
	ctx_free(&ctx);
	fclose(out);
	return buf;
}

/* "\n  WORD " or "\n  WORD\n" in text: an item of a help list. */
static int
has_item(const char *text, const char *word)
{
	char pat[128];
	const char *p = text;
	size_t n;

	n = (size_t)snprintf(pat, sizeof pat, "\n  %s", word);
	while ((p = strstr(p, pat)) != NULL) {
		if (p[n] == ' ' || p[n] == '\n')
			return 1;
		p += n;
	}
	return 0;
}

static void
test_commands(void **state)
{
	char *all = run("help"), use[160];

	(void)state;
	for (int i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);

		snprintf(use, sizeof use, "%s%s%s", ce->name,
		         *ce->args ? " " : "", ce->args);
		if (!has_item(all, use))
			fail_msg("help does not list '%s'", use);
	}
	free(all);
}

static void
test_fault_words(void **state)
{
	char *text = run("help inject"), err[256];
	int kinds = 0;

	(void)state;
	for (int i = 0; i < as_fault_word_count(); i++) {
		const as_fault_word *fw = as_fault_word_at(i);
		char line[128];
		as_fault f;

		if (!has_item(text, fw->name))
			fail_msg("help inject does not list '%s'", fw->name);
		/* a word of a kind names that kind both ways */
		if (fw->kind >= 0) {
			kinds++;
			assert_string_equal(as_fault_kind_name(fw->kind), fw->name);
			assert_int_equal(as_fault_kind_parse(fw->name), fw->kind);
		}
		/* the parser knows the word: an error, if any, is about its
		 * arguments, not an unknown fault */
		snprintf(line, sizeof line, "%s", fw->name);
		if (as_fault_parse(line, 9, 0.0, &f, err, sizeof err) != 0)
			assert_null(strstr(err, "unknown fault"));
	}
	assert_int_equal(kinds, AS_FAULT_KIND_COUNT);
	free(text);
}

static void
test_events_and_metrics(void **state)
{
	char *ev = run("help events"), *met = run("help report");

	(void)state;
	for (int k = 0; k < AS_EV_COUNT; k++) {
		const char *n = as_event_name((as_event_kind)k);

		if (!has_item(ev, n))
			fail_msg("help events does not list '%s'", n);
		assert_int_equal(as_event_parse(n), k);
		assert_true(strlen(as_event_help((as_event_kind)k)) > 0);
	}
	for (int i = 0; i < as_metric_count(); i++) {
		if (!has_item(met, as_metric_name(i)))
			fail_msg("help report does not list '%s'",
			         as_metric_name(i));
		assert_true(strlen(as_metric_help(i)) > 0);
	}
	free(ev);
	free(met);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_commands),
		cmocka_unit_test(test_fault_words),
		cmocka_unit_test(test_events_and_metrics),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
