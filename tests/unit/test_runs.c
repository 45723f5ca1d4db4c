/*
 * test_runs.c - the session's record of its starts: each record's events
 * and alarms are its start's; the current start's record follows its
 * alarms being acknowledged after the outcome; a copy shares the records
 * (a backtrack point costs the same at the thousandth start as at the
 * first) and keeps the current one as it was when the original's changes;
 * the list keeps RUNS_KEEP records and numbers on; a snapshot file read
 * back holds the same; and a snapshot whose records point outside its
 * pools is refused with what is wrong.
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

#include "cli/cmd.h"
#include "cli/ctx.h"
#include "cli/runs.h"
#include "cli/script.h"
#include "cli/snapshot.h"

static cmd_ctx ctx;

static int
setup(void **state)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *null = fopen("/dev/null", "w");

	(void)state;
	if (sc == NULL || null == NULL)
		return -1;
	ctx_init(&ctx, sc, null, null);
	return 0;
}

static int
teardown(void **state)
{
	FILE *out = ctx.io.out;

	(void)state;
	ctx_free(&ctx);
	fclose(out);
	return 0;
}

static void
run(const char *script)
{
	assert_int_equal(script_run_string(&ctx, script, "test"), 0);
}

/* Record r's events are those of sim, the first RUN_EVENTS_MAX. */
static void
assert_events_of(const runs_list *rl, const run_record *r, const as_sim *s)
{
	int n = as_sim_event_count(s);

	assert_int_equal(r->events_total, n);
	assert_int_equal(r->n_events, n < RUN_EVENTS_MAX ? n : RUN_EVENTS_MAX);
	for (int i = 0; i < r->n_events; i++)
		assert_memory_equal(runs_event(rl, r, i), as_sim_event_at(s, i),
		                    sizeof(as_event));
}

static void
assert_same_runs(const runs_list *a, const runs_list *b)
{
	assert_int_equal(a->n, b->n);
	assert_int_equal(a->first, b->first);
	for (int i = a->first; i < a->n; i++) {
		const run_record *ra = runs_at(a, i), *rb = runs_at(b, i);

		/* ev0 and al0 are a file's places, not compared */
		assert_memory_equal(ra, rb, offsetof(run_record, ev0));
		assert_int_equal(ra->n_events, rb->n_events);
		assert_int_equal(ra->n_alarms, rb->n_alarms);
		for (int k = 0; k < ra->n_events; k++)
			assert_memory_equal(runs_event(a, ra, k), runs_event(b, rb, k),
			                    sizeof(as_event));
		for (int k = 0; k < ra->n_alarms; k++)
			assert_memory_equal(runs_alarm(a, ra, k), runs_alarm(b, rb, k),
			                    sizeof(as_alarm_info));
	}
}

/* Three starts: a nominal success, a failure with two alarms, and one
 * left unfinished by `reset'; each record's runs follow the one before. */
static void
three_starts(void)
{
	run("start\nrun\n");
	run("reset\ninject misfire all on fuel-on\nstart\nrun\n");
	run("reset\nclear all\nstart\nrun 2 s\nreset\n");
}

static void
test_records_hold_their_starts(void **state)
{
	const runs_list *rl;
	runs_flat f;
	char err[200];

	(void)state;
	run("start\nrun\n");
	rl = ctx.ses.runs;
	assert_non_null(rl);
	assert_int_equal(rl->n, 1);
	assert_events_of(rl, runs_at(rl, 0), ctx.ses.sim);
	assert_true(runs_at(rl, 0)->n_events >= 5);   /* start ... success */
	assert_int_equal(runs_at(rl, 0)->n_alarms, 0);
	run("reset\ninject misfire all on fuel-on\nstart\nrun\n");
	run("reset\nclear all\nstart\nrun 2 s\nreset\n");
	assert_int_equal(rl->n, 3);
	assert_null(runs_at(rl, 3));
	assert_string_equal(runs_at(rl, 0)->outcome, "success");
	assert_string_equal(runs_at(rl, 1)->outcome, "failure");
	assert_string_equal(runs_at(rl, 2)->outcome, "unfinished");
	assert_int_equal(runs_at(rl, 1)->n_alarms, 2);   /* gas warning, alarm */
	assert_string_equal(runs_alarm(rl, runs_at(rl, 1), 1)->text,
	                    "gas alarm: 42.9 %LEL in the exhaust manifold "
	                    "(alarm at 40 %LEL)");
	/* laid flat, each record's events follow the one before's */
	assert_int_equal(runs_flatten(rl, &f), 0);
	assert_int_equal(f.nrec, 3);
	for (int i = 0, ev = 0, al = 0; i < f.nrec; i++) {
		assert_int_equal(f.r[i].ev0, ev);
		assert_int_equal(f.r[i].al0, al);
		ev += f.r[i].n_events;
		al += f.r[i].n_alarms;
		assert_true(i < f.nrec - 1 || (ev == f.nev && al == f.nal));
	}
	assert_int_equal(runs_valid(&f, err, sizeof err), 0);
	runs_flat_free(&f);
}

/* An alarm acknowledged after the outcome shows in the record of the
 * start it belongs to. */
static void
test_ack_after_outcome(void **state)
{
	const runs_list *rl;
	int nev;

	(void)state;
	run("start\nrun\ninject misfire all on fuel-on\nreset\nstart\nrun\n");
	rl = ctx.ses.runs;
	assert_int_equal(rl->n, 2);
	assert_true(isnan(runs_alarm(rl, runs_at(rl, 1), 1)->t_acked));
	nev = runs_at(rl, 1)->n_events;
	run("ack all\nrun\n");
	assert_int_equal(rl->n, 2);
	assert_false(isnan(runs_alarm(rl, runs_at(rl, 1), 1)->t_acked));
	/* the acknowledgements and the coast to rest are its events too */
	assert_events_of(rl, runs_at(rl, 1), ctx.ses.sim);
	assert_true(runs_at(rl, 1)->n_events > nev);
}

/* A copy (what a snapshot and a backtrack point hold) shares every
 * record instead of copying it; when the current start's record changes
 * in the original, the copy's stays as it was taken. */
static void
test_copy_shares_records(void **state)
{
	runs_list *d;
	run_record was;
	double acked;

	(void)state;
	run("start\nrun\ninject misfire all on fuel-on\nreset\nstart\nrun\n");
	d = runs_dup(ctx.ses.runs);
	assert_non_null(d);
	assert_ptr_equal(runs_at(d, 0), runs_at(ctx.ses.runs, 0));
	assert_ptr_equal(runs_at(d, 1), runs_at(ctx.ses.runs, 1));
	was = *runs_at(d, 1);
	run("ack all\nrun\n");
	acked = runs_alarm(ctx.ses.runs, runs_at(ctx.ses.runs, 1), 1)->t_acked;
	assert_false(isnan(acked));
	/* the original's current record was copied before it changed */
	assert_ptr_equal(runs_at(d, 0), runs_at(ctx.ses.runs, 0));
	assert_ptr_not_equal(runs_at(d, 1), runs_at(ctx.ses.runs, 1));
	assert_memory_equal(runs_at(d, 1), &was, sizeof was);
	assert_true(isnan(runs_alarm(d, runs_at(d, 1), 1)->t_acked));
	runs_free(d);
	/* and the original's records live on without the copy */
	assert_true(runs_alarm(ctx.ses.runs, runs_at(ctx.ses.runs, 1), 1)->t_acked ==
	            acked);
}

/* Past RUNS_KEEP starts the oldest record goes: the list keeps that many,
 * numbered on, and `runs' says which went. */
static void
test_keeps_the_newest(void **state)
{
	const runs_list *rl;
	char *script = malloc(32 * (RUNS_KEEP + 3) + 1), *at = script;
	char *buf = NULL;
	size_t len = 0;
	FILE *out = ctx.io.out;

	(void)state;
	assert_non_null(script);
	for (int i = 0; i < RUNS_KEEP + 3; i++)
		at += sprintf(at, "start\nstop\nreset\n");
	run(script);
	free(script);
	rl = ctx.ses.runs;
	assert_int_equal(rl->n, RUNS_KEEP + 3);
	assert_int_equal(rl->first, 3);
	assert_null(runs_at(rl, 2));
	assert_int_equal(runs_at(rl, 3)->number, 4);
	assert_int_equal(runs_at(rl, rl->n - 1)->number, RUNS_KEEP + 3);
	ctx.io.out = open_memstream(&buf, &len);
	assert_non_null(ctx.io.out);
	run("runs\n");
	fclose(ctx.io.out);
	ctx.io.out = out;
	assert_non_null(strstr(buf, "(starts 1-3 not kept: the session keeps "
	                       "the last 1000 records)"));
	assert_null(strstr(buf, "\n  3  "));
	assert_non_null(strstr(buf, "\n  4  "));
	free(buf);
}

static void
test_copy_and_file(void **state)
{
	char path[] = "/tmp/airstart-test-runs.XXXXXX", err[300];
	session_snap a, b;
	runs_list *d;
	int fd;

	(void)state;
	three_starts();
	d = runs_dup(ctx.ses.runs);
	assert_non_null(d);
	assert_same_runs(ctx.ses.runs, d);
	runs_free(d);

	fd = mkstemp(path);
	assert_true(fd >= 0);
	close(fd);
	assert_int_equal(snap_take(&ctx, &a), 0);
	assert_int_equal(snap_write(&a, path, err, sizeof err), 0);
	assert_int_equal(snap_read(&b, path, err, sizeof err), 0);
	assert_non_null(b.ses.runs);
	assert_same_runs(a.ses.runs, b.ses.runs);
	snap_free(&a);
	snap_free(&b);
	unlink(path);
}

static void
test_damage_refused(void **state)
{
	runs_flat f;
	char err[200];
	int n2;

	(void)state;
	three_starts();
	assert_int_equal(runs_flatten(ctx.ses.runs, &f), 0);

	f.r[1].ev0++;   /* overlaps the next: no longer in order */
	assert_int_equal(runs_valid(&f, err, sizeof err), -1);
	assert_string_equal(err, "start 2: its events or alarms lie outside "
	                    "the kept ones");
	assert_null(runs_from_flat(&f, err, sizeof err));
	f.r[1].ev0--;
	n2 = f.r[2].n_events;
	f.r[2].n_events = f.nev;   /* past the pool's end */
	assert_int_equal(runs_valid(&f, err, sizeof err), -1);
	assert_string_equal(err, "start 3: its events or alarms lie outside "
	                    "the kept ones");
	f.r[2].n_events = n2;
	f.nal++;   /* an alarm no record owns */
	assert_int_equal(runs_valid(&f, err, sizeof err), -1);
	assert_non_null(strstr(err, "belong to a start"));
	f.nal--;
	f.first = 1;   /* records that do not match the starts counted */
	assert_int_equal(runs_valid(&f, err, sizeof err), -1);
	f.first = 0;
	assert_int_equal(runs_valid(&f, err, sizeof err), 0);
	runs_flat_free(&f);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_records_hold_their_starts,
		                                setup, teardown),
		cmocka_unit_test_setup_teardown(test_ack_after_outcome, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(test_copy_shares_records, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(test_keeps_the_newest, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(test_copy_and_file, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(test_damage_refused, setup,
		                                teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
