/*
 * test_complete.c - Tab completion through the function libedit calls
 * (complete_line), with no terminal: command names, sub-commands,
 * parameters, units, modes, metrics, events, fault words, cylinder
 * numbers, fault ids and file names.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cmd.h"
#include "cli/complete.h"
#include "cli/ctx.h"
#include "cli/script.h"

static cmd_ctx ctx;

static int
setup(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	(void)state;
	if (sc == NULL)
		return -1;
	ctx_init(&ctx, sc, stdout, stderr);
	return 0;
}

static int
teardown(void **state)
{
	(void)state;
	ctx_free(&ctx);
	return 0;
}

/* Candidates for line with the cursor at its end, as one spaced string. */
static int
cands(const char *line, char *buf, size_t len, size_t *word_start)
{
	complete_list cl;
	int i, n = complete_line(&ctx, line, strlen(line), &cl);

	buf[0] = '\0';
	for (i = 0; i < n; i++) {
		if (i)
			strncat(buf, " ", len - strlen(buf) - 1);
		strncat(buf, cl.item[i], len - strlen(buf) - 1);
	}
	if (word_start != NULL)
		*word_start = cl.word_start;
	complete_free(&cl);
	return n;
}

static void
expect_exactly(const char *line, const char *want)
{
	char got[4096];

	cands(line, got, sizeof got, NULL);
	if (strcmp(got, want) != 0)
		fail_msg("'%s': got '%s', want '%s'", line, got, want);
}

static void
expect_has(const char *line, const char *word)
{
	char got[8192], pad[8300], w[128];

	cands(line, got, sizeof got, NULL);
	snprintf(pad, sizeof pad, " %s ", got);
	snprintf(w, sizeof w, " %s ", word);
	if (strstr(pad, w) == NULL)
		fail_msg("'%s': '%s' not among '%s'", line, word, got);
}

static void
test_commands(void **state)
{
	size_t ws = 99;

	(void)state;
	expect_exactly("inj", "inject");
	expect_exactly("fu", "fuel-logic");
	expect_exactly("sta", "start status");
	expect_has("", "step");
	expect_has("", "faults");
	expect_has("", "exit");       /* aliases too */
	expect_exactly("xyzzy", "");
	/* only the command after the last ';' counts */
	expect_exactly("echo hi; rese", "reset");
	cands("echo hi; rese", (char[64]){ 0 }, 64, &ws);
	assert_int_equal(ws, 9);
}

/* The first word offers the table's names and aliases, each once, and
 * nothing else: completion has no list of commands of its own. */
static void
test_commands_are_the_table(void **state)
{
	complete_list cl;
	int i, j, n = complete_line(&ctx, "", 0, &cl), want = 0;

	(void)state;
	for (i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);
		const char *names[2] = { ce->name, ce->alias };

		for (int k = 0; k < 2 && names[k] != NULL; k++) {
			for (j = 0; j < n; j++)
				if (strcmp(cl.item[j], names[k]) == 0)
					break;
			if (j == n)
				fail_msg("'%s' is not offered", names[k]);
			want++;
		}
	}
	assert_int_equal(n, want);
	complete_free(&cl);
}

/* What a usage template offers for the first argument, spaced. */
static void
tpl(const char *args, const char *word, char *buf, size_t len)
{
	complete_list cl;
	int n = complete_template(args, word, &cl);

	buf[0] = '\0';
	for (int i = 0; i < n; i++) {
		if (i)
			strncat(buf, " ", len - strlen(buf) - 1);
		strncat(buf, cl.item[i], len - strlen(buf) - 1);
	}
	complete_free(&cl);
}

/* A command with no completion of its own offers what its usage template
 * names for its first argument. */
static void
test_from_the_template(void **state)
{
	(void)state;
	expect_exactly("compressor ", "on off auto");
	expect_exactly("receiver ", "1 2 both");
	expect_exactly("turning-gear ", "engage disengage");
	expect_exactly("shutdown ", "reset");
	expect_exactly("view ", "trainee instructor");
	expect_exactly("reset ", "--scenario");
	expect_exactly("snapshot ", "save load");
	expect_exactly("backtrack ", "every off");
	expect_exactly("watch ", "--trainee compare");
	expect_exactly("record o", "off");
	expect_exactly("debrief --", "--csv");
	expect_exactly("compare pid", "pid pid-aw");
	expect_exactly("echo ", "");
	expect_exactly("score ", "");
	expect_exactly("trainee ", "");
	expect_exactly("onerror ", "stop continue");
	/* the template's grammar: an optional group lets what follows come
	 * first; a value (N, ID) offers nothing */
	{
		char buf[256];
		tpl("[--csv] FILE", "--c", buf, sizeof buf);
		assert_string_equal(buf, "--csv");
		tpl("N [MODE...] [OPTION...]", "", buf, sizeof buf);
		assert_string_equal(buf, "");
		tpl("[a|b [c]] [d] e | f", "", buf, sizeof buf);
		assert_string_equal(buf, "a b d e f");
	}
}

static void
test_parameters_and_units(void **state)
{
	(void)state;
	expect_exactly("set tank.pre", "tank.pressure");
	expect_has("set tank.pressure 20 ", "psi");
	expect_has("set tank.pressure 20 ", "bar");
	expect_exactly("set fuel.logic ", "time crank");
	expect_exactly("set engine.fu", "engine.fuel");
	expect_exactly("set engine.fuel ", "gas diesel dual-fuel");
	expect_exactly("set engine.fuel d", "diesel dual-fuel");
	expect_exactly("set engine.ch", "engine.changeover_delay");
	expect_has("show ", "changed");
	expect_has("show ", "tank");       /* sections */
	expect_has("params fri", "friction.static");
	expect_has("help ", "units");
	expect_has("help ", "inject");
}

static void
test_modes_metrics_events(void **state)
{
	(void)state;
	expect_exactly("mode pid", "pid pid-aw");
	expect_exactly("fuel-logic c", "crank");
	expect_exactly("expect outc", "outcome");
	expect_exactly("sensitivity star", "starts");
	expect_exactly("plot comp", "compare");
	expect_exactly("plot speed --ag", "--against");
	expect_exactly("plot speed --against r", "revs");
	expect_has("plot sweep air_", "air_used_kg");
	expect_exactly("plot sen", "sensitivity");
	expect_exactly("plot si", "size");
	expect_exactly("plot size --s", "--svg");
	expect_exactly("plot hi", "hist");
	expect_exactly("plot cd", "cdf");
	expect_exactly("plot ma", "map");
	expect_has("plot hist air_", "air_used_kg");
	expect_has("plot map t_fuel", "t_fuel_on_s");
	expect_exactly("plot speed --pn", "--png");
	expect_exactly("plot speed --pd", "--pdf");
	expect_has("sensitivity air_", "air_used_kg");
	expect_exactly("sensitivity starts starter.t", "starter.torque_scale");
	expect_has("sensitivity starts ", "--by");
	expect_exactly("campaign --ens", "--ensemble --ensemble-seed");
	expect_exactly("size 6 --ensemble-", "--ensemble-seed");
	expect_has("size 6 ", "pid-aw");
	expect_exactly("sweep tank.pressure=20,30 --ensemble-s",
	               "--ensemble-seed");
	expect_exactly("campaign --angle r", "random");
	expect_has("sensitivity starts pipe.d", "pipe.diameter");
	expect_has("expect air_used_kg ", ">=");
	expect_exactly("run until fuel-on", "fuel-on-speed fuel-on");
	expect_exactly("run un", "until");
	expect_has("step 2 ", "rev");
	expect_exactly("onerror c", "continue");
	expect_exactly("report -", "--csv --html");
	expect_exactly("report --h", "--html");
	expect_exactly("report --csv ", "");
	expect_exactly("reset --", "--scenario");
	expect_exactly("watch --", "--trainee --no-faults --replay --speed");
	expect_exactly("watch --replay j.air --sp", "--speed");
	expect_exactly("watch --replay j.air --speed ",
	               "0.1 0.2 0.5 1 2 5 10 max");
	expect_exactly("watch --replay j.air --speed m", "max");
	/* the options and their values are the option tables' */
	expect_exactly("compare pid --c", "--csv");
	expect_has("compare ", "pid");
	expect_exactly("campaign --max ", "");
	expect_exactly("campaign --angle ", "fixed random");
	expect_exactly("size 6 --angle f", "fixed");
	expect_has("size 6 --from 30 ", "bar");
	expect_has("size 6 --from 30 ", "--tol");
	expect_exactly("sensitivity starts --by ", "");
	expect_exactly("sweep tank.pressure=20 --sh", "--shard");
}

static void
test_faults(void **state)
{
	char err[256], buf[512];
	as_fault f;

	(void)state;
	expect_exactly("inject st", "starter-wear");
	expect_exactly("inject misfire ", "all 1 2 3 4 5 6 7 8 9");
	expect_exactly("inject misfire 2,", "2,1 2,2 2,3 2,4 2,5 2,6 2,7 2,8 2,9");
	expect_exactly("inject fu", "fuel-delay");
	expect_exactly("inject fuel-delay ", "all 1 2 3 4 5 6 7 8 9");
	expect_exactly("inject fuel-delay 1,3 ", "");
	expect_exactly("inject fuel-delay 1,3 6 s ", "at after on for when");
	expect_exactly("inject friction st", "static stribeck");
	expect_exactly("inject valve ", "stuck");
	expect_exactly("inject valve stuck ", "open closed");
	expect_exactly("inject se", "sensor");
	expect_exactly("inject sensor ", "noise dropout bias");
	expect_exactly("inject sensor d", "dropout");
	expect_exactly("inject sensor dropout ", "at after on for when");
	expect_exactly("inject sensor noise ", "");
	expect_exactly("inject sensor bias 5 rpm ", "at after on for when");
	expect_exactly("inject al", "allocation");
	expect_exactly("inject allocation 0.7 ", "at after on for when");
	expect_exactly("inject leak 0.1 kg/s ", "at after on for when");
	expect_exactly("inject leak 0.1 kg/s on purge", "purge-complete");
	expect_exactly("inject leak 0.1 kg/s when ", "time revs speed bottle event");
	expect_exactly("inject leak 0.1 when sp", "speed");
	expect_exactly("inject leak 0.1 when speed ", "< > <= >=");
	expect_exactly("inject leak 0.1 when speed > 100 rpm ",
	               "and or once every for");
	expect_exactly("inject leak 0.1 when time > 3 s or event ign",
	               "ignition");
	expect_exactly("inject leak 0.1 when time > 3 s or b", "bottle");
	/* fault ids of the current engine */
	expect_exactly("clear ", "all");
	ctx.ses.sim = as_sim_new(ctx.ses.sc, err, sizeof err);
	assert_non_null(ctx.ses.sim);
	memset(&f, 0, sizeof f);
	f.kind = AS_FAULT_MISFIRE;
	f.cylinders = 4;
	assert_int_equal(as_sim_fault_add(ctx.ses.sim, &f, err, sizeof err), 1);
	expect_exactly("clear ", "all 1");
	as_sim_free(ctx.ses.sim);
	ctx.ses.sim = NULL;
	/* the unacknowledged alarms' ids: a bottle below the least starting
	 * pressure stands in low-air alarm (id 1) from the start */
	expect_exactly("ack ", "all");
	assert_int_equal(as_scenario_set(ctx.ses.sc, "tank.pressure", "1.5 bar",
	                                 err, sizeof err), 0);
	ctx.ses.sim = as_sim_new(ctx.ses.sc, err, sizeof err);
	assert_non_null(ctx.ses.sim);
	expect_exactly("ack ", "all 1");
	assert_int_equal(as_sim_alarm_ack(ctx.ses.sim, 1, err, sizeof err), 1);
	expect_exactly("ack ", "all");
	as_sim_free(ctx.ses.sim);
	assert_int_equal(as_scenario_set(ctx.ses.sc, "tank.pressure", "24.9 bar",
	                                 err, sizeof err), 0);
	ctx.ses.sim = NULL;
	cands("inject misfire 1", buf, sizeof buf, NULL);
	assert_string_equal(buf, "1");
}

static void
test_files(void **state)
{
	char dir[] = "/tmp/airstart-cpl.XXXXXX", path[256], line[512],
	     want[512];
	FILE *fp;

	(void)state;
	assert_non_null(mkdtemp(dir));
	snprintf(path, sizeof path, "%s/scen.ini", dir);
	fp = fopen(path, "w");
	assert_non_null(fp);
	fclose(fp);
	snprintf(path, sizeof path, "%s/scripts", dir);
	assert_int_equal(mkdir(path, 0700), 0);
	snprintf(path, sizeof path, "%s/.hidden", dir);
	fp = fopen(path, "w");
	assert_non_null(fp);
	fclose(fp);

	snprintf(line, sizeof line, "load %s/sc", dir);
	snprintf(want, sizeof want, "%s/scen.ini %s/scripts/", dir, dir);
	{
		/* readdir order is the file system's: accept either */
		char got[1024], alt[512];

		cands(line, got, sizeof got, NULL);
		snprintf(alt, sizeof alt, "%s/scripts/ %s/scen.ini", dir, dir);
		if (strcmp(got, want) != 0 && strcmp(got, alt) != 0)
			fail_msg("got '%s'", got);
	}
	snprintf(line, sizeof line, "source %s/scr", dir);
	snprintf(want, sizeof want, "%s/scripts/", dir);
	expect_exactly(line, want);
	snprintf(line, sizeof line, "save %s/.h", dir);
	snprintf(want, sizeof want, "%s/.hidden", dir);
	expect_exactly(line, want);
	snprintf(line, sizeof line, "trace %s/scen", dir);
	snprintf(want, sizeof want, "%s/scen.ini", dir);
	expect_exactly(line, want);
	expect_exactly("trace of", "off");
	{
		/* libedit hands over its buffer as it is: after a first line
		 * "load DIR/scen.ini", typing "load DIR/scr" on the second
		 * leaves the rest of the first line and its newline past the
		 * cursor.  Only what is before the cursor is the word. */
		char buf[1024];
		complete_list cl;
		size_t cur;

		snprintf(buf, sizeof buf, "load %s/scen.ini\n", dir);
		cur = strlen(dir) + strlen("load /scr");
		memcpy(buf + cur - 3, "scr", 3);
		complete_line(&ctx, buf, cur, &cl);
		snprintf(want, sizeof want, "%s/scripts/", dir);
		assert_int_equal(cl.n, 1);
		assert_string_equal(cl.item[0], want);
		complete_free(&cl);
		/* and a cylinder list: "misfire 2" over an older "misfire 5,7" */
		snprintf(buf, sizeof buf, "inject misfire 5,7\n");
		buf[strlen("inject misfire ")] = '2';
		complete_line(&ctx, buf, strlen("inject misfire 2"), &cl);
		assert_int_equal(cl.n, 1);
		assert_string_equal(cl.item[0], "2");
		complete_free(&cl);
	}

	snprintf(path, sizeof path, "%s/scen.ini", dir);
	unlink(path);
	snprintf(path, sizeof path, "%s/.hidden", dir);
	unlink(path);
	snprintf(path, sizeof path, "%s/scripts", dir);
	rmdir(path);
	rmdir(dir);
}

static void
test_common_prefix(void **state)
{
	complete_list cl;

	(void)state;
	complete_line(&ctx, "run until fuel-", 15, &cl);
	assert_int_equal(cl.n, 2);
	assert_int_equal(complete_common(&cl), strlen("fuel-on"));
	complete_free(&cl);
	/* the cursor, not the end of the line, marks the word */
	complete_line(&ctx, "inj misfire 3", 3, &cl);
	assert_int_equal(cl.n, 1);
	assert_string_equal(cl.item[0], "inject");
	assert_int_equal(cl.word_start, 0);
	complete_free(&cl);
}

/* With a plant loaded, engine and start offer its engines' names (start
 * all of them as well); without one, nothing. */
static void
test_plant_engines(void **state)
{
	(void)state;
	expect_exactly("engine ", "");
	assert_int_equal(script_run_string(&ctx, "plant "
	                 "scenarios/plants/gensets-4.ini\n", "test"), 0);
	expect_exactly("engine ", "G1 G2 G3 G4");
	expect_exactly("engine G", "G1 G2 G3 G4");
	expect_exactly("start ", "all G1 G2 G3 G4");
	expect_exactly("start a", "all");
	expect_exactly("blackout --", "--table --max --csv --live");
	expect_exactly("blackout --t", "--table");
}

/* After a sensitivity, expect offers its answers' names by Tab; the new
 * options are offered too. */
static void
test_sensitivity_answers(void **state)
{
	(void)state;
	expect_exactly("expect sensitivity.starter.flow_scale.sw", "");
	assert_int_equal(script_run_string(&ctx, "sensitivity air_used_kg "
	                 "starter.flow_scale pipe.diameter\n", "test"), 0);
	expect_exactly("expect sensitivity.starter.flow_scale.sw",
	               "sensitivity.starter.flow_scale.swing_kg");
	expect_has("expect sensitivity.pipe.diameter.",
	           "sensitivity.pipe.diameter.smooth");
	expect_exactly("sensitivity starts --so", "--sobol");
	expect_exactly("sensitivity starts --su", "--summary");
}

/* With a plant loaded, inject offers its receivers and compressors, their
 * faults, and after a fault the engine it is for and the engines' names. */
static void
test_plant_faults(void **state)
{
	(void)state;
	assert_int_equal(script_run_string(&ctx, "plant "
	                 "scenarios/plants/gensets-4.ini\n", "test"), 0);
	expect_exactly("inject r", "receiver");
	expect_exactly("inject receiver ", "R1 R2");
	expect_exactly("inject receiver R1 ", "isolated leak");
	expect_exactly("inject compressor ", "C1 C2");
	expect_exactly("inject compressor C2 ", "failed");
	expect_exactly("inject misfire 3 e", "engine");
	expect_exactly("inject misfire 3 engine ", "G1 G2 G3 G4");
	expect_exactly("inject misfire 3 at 2 s engine G", "G1 G2 G3 G4");
}

/* With a plant loaded, size offers --plant where its count goes, and
 * rules its --csv. */
static void
test_plant_rules_words(void **state)
{
	(void)state;
	assert_int_equal(script_run_string(&ctx, "plant "
	                 "scenarios/plants/gensets-4.ini\n", "test"), 0);
	expect_exactly("size ", "--plant");
	expect_exactly("size --plant --c", "--csv");
	expect_exactly("rules -", "--csv");
}

/* The studies' tables are options of each, and expect offers the
 * answers a study stored, by their names. */
static void
test_study_tables_and_answers(void **state)
{
	(void)state;
	expect_exactly("compare pid --s", "--summary");
	expect_exactly("campaign --su", "--summary");
	expect_exactly("size 6 --cs", "--csv");
	expect_exactly("expect size.", "");
	answers_set(&ctx.ses.answers, "size.onoff.found", 1, "");
	answers_set(&ctx.ses.answers, "size.onoff.volume_m3", 2.5606, "m3");
	answers_set(&ctx.ses.answers, "compare.pid.air_used_kg", 1.9, "kg");
	expect_exactly("expect size.onoff.v", "size.onoff.volume_m3");
	expect_exactly("expect size.", "size.onoff.found size.onoff.volume_m3");
	expect_exactly("expect compare.p", "compare.pid.air_used_kg");
	answers_forget(&ctx.ses.answers, "size");
	answers_forget(&ctx.ses.answers, "compare");
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_commands),
		cmocka_unit_test(test_commands_are_the_table),
		cmocka_unit_test(test_from_the_template),
		cmocka_unit_test(test_parameters_and_units),
		cmocka_unit_test(test_modes_metrics_events),
		cmocka_unit_test(test_faults),
		cmocka_unit_test(test_files),
		cmocka_unit_test(test_common_prefix),
		cmocka_unit_test(test_plant_engines),
		cmocka_unit_test(test_sensitivity_answers),
		cmocka_unit_test(test_plant_faults),
		cmocka_unit_test(test_plant_rules_words),
		cmocka_unit_test(test_study_tables_and_answers),
	};

	return cmocka_run_group_tests(tests, setup, teardown);
}
