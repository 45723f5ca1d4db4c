/*
 * test_registry.c - `help' reads the tables and nothing else: every
 * command of the table with its usage, every fault word of the library
 * after `help inject', every event after `help events', every metric
 * after `help report'; the fault words agree with the enum of kinds and
 * with the parser; every option of a command's option table is listed
 * by `help COMMAND', offered by Tab and taken by the command's parser;
 * the forms of the commands whose grammar is more than a list of
 * options still get their usage; a name resolves one way whoever asks
 * (cmd_lookup, cmd_find, the trainee's gate); the trainee's gate and the
 * fuzz sandbox read the entries' flags, and an exercise's `allow' adds
 * to the trainee's.
 * (tests/repl/registry.sh holds the man page to the same help.)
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
#include "cli/cmd-opt.h"
#include "cli/complete.h"
#include "cli/ctx.h"
#include "cli/share.h"

/* Run line (words split at spaces) in a fresh session; its output and
 * its error stream into *out and *errout (malloc'ed; NULL: dropped).
 * Returns the command's status. */
static int
run_line(const char *line, char **out, char **errout)
{
	char err[256], *obuf = NULL, *ebuf = NULL, *argv[16], copy[256];
	size_t olen = 0, elen = 0;
	int argc = 0, st;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *of = open_memstream(&obuf, &olen);
	FILE *ef = open_memstream(&ebuf, &elen);
	cmd_ctx ctx;

	assert_non_null(sc);
	assert_non_null(of);
	assert_non_null(ef);
	snprintf(copy, sizeof copy, "%s", line);
	for (char *p = strtok(copy, " "); p != NULL && argc < 16;
	     p = strtok(NULL, " "))
		argv[argc++] = p;
	ctx_init(&ctx, sc, of, ef);
	ctx.io.quiet = 1;
	st = cmd_execute(&ctx, argc, argv);
	ctx_free(&ctx);
	fclose(of);
	fclose(ef);
	if (out != NULL)
		*out = obuf;
	else
		free(obuf);
	if (errout != NULL)
		*errout = ebuf;
	else
		free(ebuf);
	return st;
}

/* What the command line prints, malloc'ed; it must succeed. */
static char *
run(const char *line)
{
	char *buf, *err;

	if (run_line(line, &buf, &err) != CMD_OK)
		fail_msg("'%s' failed: %s", line, err);
	free(err);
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

/* Run line and keep its error stream in errbuf (malloc'ed); returns the
 * command's status. */
static int
run_err(const char *line, char **errbuf)
{
	return run_line(line, NULL, errbuf);
}

/* The words before a command's options: what it needs first. */
static const char *
lead_words(const cmd_entry *ce)
{
	if (strcmp(ce->name, "size") == 0)
		return " 2";
	if (strcmp(ce->name, "compare") == 0)
		return " pid";
	if (strcmp(ce->name, "sweep") == 0)
		return " tank.pressure=20";
	if (strcmp(ce->name, "sensitivity") == 0)
		return " starts";
	return "";
}

/* A value the option takes (into buf), so that only the next word is
 * wrong: a whole number's lower bound, a choice's first word. */
static const char *
good_value(const cmd_opt *o, char *buf, size_t len)
{
	switch (o->kind) {
	case CMD_OPT_LONG:
		snprintf(buf, len, " %ld", o->lo);
		break;
	case CMD_OPT_QTY:
		snprintf(buf, len, " 1");
		break;
	case CMD_OPT_WORD:
		snprintf(buf, len, " %s", o->words[0]);
		break;
	case CMD_OPT_FILE:
		snprintf(buf, len, " x.csv");
		break;
	case CMD_OPT_TEXT:
		snprintf(buf, len, " 1/2");
		break;
	default:
		buf[0] = '\0';
	}
	return buf;
}

/* Every option of every table: `help NAME' lists it with its argument,
 * Tab offers exactly the table's names after "NAME --", and the parser
 * takes it with a good value (the error is the unknown word after it,
 * not the option). */
static void
test_options(void **state)
{
	int with = 0;

	(void)state;
	for (int i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);
		char line[256], use[96], val[32], *help, *err;
		complete_list cl;
		cmd_ctx cctx;
		as_scenario *sc;
		int n = 0, got;

		if (ce->opts == NULL)
			continue;
		with++;
		snprintf(line, sizeof line, "help %s", ce->name);
		help = run(line);
		sc = as_scenario_new_default(use, sizeof use);
		assert_non_null(sc);
		ctx_init(&cctx, sc, stdout, stderr);
		snprintf(line, sizeof line, "%s --", ce->name);
		got = complete_line(&cctx, line, strlen(line), &cl);
		for (int k = 0; ce->opts[k] != NULL; k++, n++) {
			const cmd_opt *o = ce->opts[k];
			int j;

			cmd_opt_usage(o, use, sizeof use);
			if (!has_item(help, use))
				fail_msg("help %s does not list '%s'", ce->name, use);
			assert_true(strlen(o->help) > 0);
			for (j = 0; j < got; j++)
				if (strcmp(cl.item[j], o->name) == 0)
					break;
			if (j == got)
				fail_msg("'%s' does not offer '%s'", line, o->name);
			snprintf(line, sizeof line, "%s%s %s%s --zzzz-not-one",
			         ce->name, lead_words(ce), o->name,
			         good_value(o, val, sizeof val));
			assert_int_equal(run_err(line, &err), CMD_ERROR);
			if (strstr(err, "unknown option '--zzzz-not-one'") == NULL)
				fail_msg("'%s': %s", line, err);
			free(err);
			snprintf(line, sizeof line, "%s --", ce->name);
		}
		assert_int_equal(got, n);
		complete_free(&cl);
		ctx_free(&cctx);
		free(help);
	}
	/* campaign, compare, size, sensitivity, sweep, plot, report,
	 * debrief, watch, reset */
	assert_true(with >= 10);
}

/* A command line and a part of the error it must be refused with. */
typedef struct refusal {
	const char *line, *want;
} refusal;

static void
assert_refusals(const refusal *cases, size_t n)
{
	for (size_t k = 0; k < n; k++) {
		char *err;

		assert_int_equal(run_err(cases[k].line, &err), CMD_ERROR);
		if (strstr(err, cases[k].want) == NULL)
			fail_msg("'%s': got '%s', want '%s'", cases[k].line, err,
			         cases[k].want);
		free(err);
	}
}

/* The refusals: a near name is suggested, a far one gets the list; a
 * missing or bad value says what is allowed. */
static void
test_option_errors(void **state)
{
	static const refusal cases[] = {
		{ "campaign --ensemble-sed 3",
		  "campaign: unknown option '--ensemble-sed'; did you mean "
		  "'--ensemble-seed'?" },
		{ "sweep tank.pressure=20 --thread 2",
		  "sweep: unknown option '--thread'; did you mean '--threads'?" },
		{ "compare pid --bogus",
		  "compare: unknown option '--bogus'; use --csv FILE, --summary "
		  "FILE, --revs N, --no-faults" },
		{ "campaign --csv --max 3", "campaign: --csv needs a file name" },
		{ "campaign --angle", "campaign: --angle needs fixed or random" },
		{ "size 2 --from", "size: --from needs a value (units: " },
		{ "sweep tank.pressure=20 --csv",
		  "sweep: --csv needs a file name" },
		{ "sweep tank.pressure=20 --shard", "sweep: --shard needs K/N" },
		{ "sensitivity starts --by", "sensitivity: --by needs a value" },
		{ "campaign --max x",
		  "campaign: --max 'x': give a whole number from 1 to 10000" },
		{ "report --htm x.html",
		  "report: unknown option '--htm'; did you mean '--html'?" },
		{ "report -x", "report: unknown option '-x'; use --csv, "
		  "--html FILE" },
		{ "debrief --cvs d.txt",
		  "debrief: unknown option '--cvs'; did you mean '--csv'?" },
		{ "watch --replay j.air --sped 2",
		  "watch: unknown option '--sped'; did you mean '--speed'?" },
		{ "watch compare pid onoff --no-fault",
		  "watch: unknown option '--no-fault'; did you mean "
		  "'--no-faults'?" },
		{ "watch --bogus", "watch: unknown option '--bogus'; use "
		  "--trainee, --no-faults, --replay FILE, --speed X" },
		{ "reset --scenari",
		  "reset: unknown option '--scenari'; did you mean "
		  "'--scenario'?" },
	};

	(void)state;
	assert_refusals(cases, sizeof cases / sizeof cases[0]);
}

/* The words each option takes, in a form the command does not: the usage
 * of the form, as before the commands had tables (a missing value
 * included, for report's and watch's usage say more than "needs a file
 * name"), and watch's own refusal of a speed. */
static void
test_option_forms(void **state)
{
	static const refusal cases[] = {
		{ "report --html", "usage: report [--csv | --html FILE]" },
		{ "report --csv --csv", "usage: report [--csv | --html FILE]" },
		{ "report --csv --html x.html",
		  "usage: report [--csv | --html FILE]" },
		{ "report now", "usage: report [--csv | --html FILE]" },
		{ "debrief --csv", "usage: debrief [--csv] FILE" },
		{ "debrief d.txt --csv", "usage: debrief [--csv] FILE" },
		{ "watch --replay", "usage: watch --replay FILE [--speed X]" },
		{ "watch --replay j.air --speed",
		  "usage: watch --replay FILE [--speed X]" },
		{ "watch --replay j.air --replay k.air",
		  "usage: watch --replay FILE [--speed X]" },
		{ "watch --replay j.air --no-faults",
		  "usage: watch --replay FILE [--speed X]" },
		{ "watch --replay j.air --speed 3",
		  "watch --speed: '3': one of 0.1 0.2 0.5 1 2 5 10 (times real "
		  "time) or max" },
		{ "watch --trainee compare", "usage: watch [--trainee|compare" },
		{ "watch --speed 2", "watch: --speed goes with --replay: usage: "
		  "watch --replay FILE [--speed X]" },
		{ "watch --no-faults", "usage: watch [--trainee|compare" },
		{ "watch --no-faults compare pid onoff",
		  "usage: watch [--trainee|compare" },
		{ "watch compare pid", "usage: watch [--trainee|compare" },
		{ "watch compare pid onoff pid-aw pid onoff",
		  "watch compare: at most 4 modes" },
		{ "reset --scenario --scenario", "usage: reset [--scenario]" },
		{ "reset --scenario now", "usage: reset [--scenario]" },
	};

	(void)state;
	assert_refusals(cases, sizeof cases / sizeof cases[0]);
}

/* What a typed word means, worked out here from the table alone: an
 * exact name or alias, else the one entry a prefix picks; NULL for none
 * or several. */
static const cmd_entry *
expect_entry(const char *w)
{
	const cmd_entry *hit = NULL;
	int n = 0;
	size_t len = strlen(w);

	for (int i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);

		if (strcmp(ce->name, w) == 0 ||
		    (ce->alias != NULL && strcmp(ce->alias, w) == 0))
			return ce;
		if (strncmp(ce->name, w, len) == 0 ||
		    (ce->alias != NULL && strncmp(ce->alias, w, len) == 0)) {
			hit = ce;
			n++;
		}
	}
	return n == 1 ? hit : NULL;
}

/* Every prefix of every name and alias (and a word that is none)
 * resolves the same through cmd_lookup and cmd_find, and as the table
 * says; cmd_find reports what it does not resolve. */
static void
test_resolution(void **state)
{
	char err[256], w[64], *ebuf = NULL;
	size_t elen = 0;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *ef = open_memstream(&ebuf, &elen);
	FILE *of = fopen("/dev/null", "w");
	cmd_ctx ctx;

	(void)state;
	assert_non_null(sc);
	ctx_init(&ctx, sc, of, ef);
	for (int i = 0; i < cmd_count(); i++)
		for (int a = 0; a < 2; a++) {
			const char *nm = a ? cmd_at(i)->alias : cmd_at(i)->name;

			for (size_t k = 1; nm != NULL && k <= strlen(nm); k++) {
				const cmd_entry *want, *found;
				long before = ftell(ef);

				snprintf(w, sizeof w, "%.*s", (int)k, nm);
				want = expect_entry(w);
				assert_ptr_equal(cmd_lookup(w), want);
				found = cmd_find(&ctx, w);
				assert_ptr_equal(found, want);
				fflush(ef);
				if ((found == NULL) != (ftell(ef) > before))
					fail_msg("cmd_find '%s': %s", w, found == NULL ?
					         "not reported" : "reported a hit");
			}
		}
	assert_null(cmd_lookup("zzz"));
	assert_null(cmd_find(&ctx, "zzz"));
	ctx_free(&ctx);
	fclose(ef);
	fclose(of);
	assert_non_null(strstr(ebuf, "unknown command 'zzz'"));
	assert_non_null(strstr(ebuf, "ambiguous command 's': "));
	free(ebuf);
}

/* The trainee's gate asks the entries (CMD_TRAINEE): each command is let
 * through, by any prefix the table resolves to it, exactly when its
 * entry says so, and the refusal lists those commands; an exercise's
 * `allow' adds one, refuses what stays the instructor's. */
static void
test_trainee_flags(void **state)
{
	char err[256], why[512], line[96], *ebuf = NULL;
	size_t elen = 0;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *ef = open_memstream(&ebuf, &elen);
	FILE *of = fopen("/dev/null", "w");
	char *argv[4] = { "exercise", "allow", "events", NULL };
	int ntrainee = 0;
	cmd_ctx ctx;

	(void)state;
	assert_non_null(sc);
	ctx_init(&ctx, sc, of, ef);
	for (int i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);
		int want = (ce->flags & CMD_TRAINEE) != 0;

		ntrainee += want;
		snprintf(line, sizeof line, "%s %s", ce->name, "x");
		why[0] = '\0';
		if (share_trainee_allowed(&ctx, line, why, sizeof why) != want)
			fail_msg("'%s' %s the trainee (%s)", ce->name, want ?
			         "refused to" : "allowed to", why);
		if (!want)
			assert_non_null(strstr(why, "not allowed"));
	}
	/* the shutdown, its reset and the interlocks are a control room's */
	assert_true(ntrainee >= 3);
	assert_true(cmd_lookup("shutdown")->flags & CMD_TRAINEE);
	assert_true(cmd_lookup("interlocks")->flags & CMD_TRAINEE);
	assert_false(cmd_lookup("inject")->flags & CMD_TRAINEE);
	assert_int_equal(share_trainee_allowed(&ctx, "inject misfire 3", why,
	                                       sizeof why), 0);
	for (int i = 0; i < cmd_count(); i++)
		if (cmd_at(i)->flags & CMD_TRAINEE)
			assert_non_null(strstr(why, cmd_at(i)->name));
	assert_int_equal(share_trainee_allowed(&ctx, "events", why,
	                                       sizeof why), 0);
	/* `exercise allow events': the exercise's trainee has it too */
	assert_int_equal(cmd_execute(&ctx, 3, argv), CMD_OK);
	assert_int_equal(share_trainee_allowed(&ctx, "ev", why, sizeof why), 1);
	argv[2] = "quit";
	assert_int_equal(cmd_execute(&ctx, 3, argv), CMD_ERROR);
	argv[2] = "share";
	assert_int_equal(cmd_execute(&ctx, 3, argv), CMD_ERROR);
	assert_int_equal(share_trainee_allowed(&ctx, "share", why,
	                                       sizeof why), 0);
	ctx_free(&ctx);
	fclose(ef);
	fclose(of);
	assert_non_null(strstr(ebuf, "'quit' stays the instructor's"));
	free(ebuf);
}

/* The fuzz sandbox refuses, whatever the words, exactly the entries
 * flagged CMD_SANDBOX_REFUSED. */
static void
test_sandbox_flags(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *ef = fopen("/dev/null", "w");
	char name[64], *argv[3] = { name, "off", NULL };
	cmd_ctx ctx;
	int n = 0;

	(void)state;
	assert_non_null(sc);
	ctx_init(&ctx, sc, ef, ef);
	ctx.sandbox.on = 1;
	for (int i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);
		int refused;

		snprintf(name, sizeof name, "%s", ce->name);
		refused = cmd_sandbox_check(&ctx, ce, 2, argv) != CMD_OK;
		if ((ce->flags & CMD_SANDBOX_REFUSED) && !refused)
			fail_msg("'%s' flagged, run in the sandbox", ce->name);
		n += refused;
	}
	assert_true(n > 0);
	assert_true(cmd_lookup("load")->flags & CMD_SANDBOX_REFUSED);
	assert_false(cmd_lookup("start")->flags & CMD_SANDBOX_REFUSED);
	ctx_free(&ctx);
	fclose(ef);
}

/* The work after a command registers as hooks, run in this order: the
 * start records, the exercise that assesses the start, the journal that
 * notes the command (before it, to record it; after, its end), the
 * trainees' panels (before, to count the commands under way a trainee's
 * waits for; after, the socket served); no other hook and none twice. */
static void
test_hooks(void **state)
{
	static const char *const want[] = { "runs", "exercise", "journal",
	                                    "share" };
	int n = (int)(sizeof want / sizeof want[0]);

	(void)state;
	assert_int_equal(cmd_hook_count(), n);
	for (int i = 0; i < n; i++) {
		const cmd_hook *h = cmd_hook_at(i);

		assert_non_null(h);
		assert_string_equal(h->name, want[i]);
		assert_non_null(h->after);
		assert_true((h->before != NULL) ==
		            (strcmp(want[i], "journal") == 0 ||
		             strcmp(want[i], "share") == 0));
	}
	assert_null(cmd_hook_at(n));
	assert_null(cmd_hook_at(-1));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_commands),
		cmocka_unit_test(test_fault_words),
		cmocka_unit_test(test_events_and_metrics),
		cmocka_unit_test(test_options),
		cmocka_unit_test(test_option_errors),
		cmocka_unit_test(test_option_forms),
		cmocka_unit_test(test_resolution),
		cmocka_unit_test(test_trainee_flags),
		cmocka_unit_test(test_sandbox_flags),
		cmocka_unit_test(test_hooks),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
