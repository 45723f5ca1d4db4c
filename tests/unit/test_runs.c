/*
 * test_runs.c - the session's record of its starts: each record's events
 * and alarms are its start's, kept in the list's pools in the records'
 * order; the current start's record follows its alarms being acknowledged
 * after the outcome without the pools growing; a copy and a snapshot file
 * read back hold the same; and a snapshot whose records point outside
 * the pools is refused with what is wrong.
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
	FILE *out = ctx.out;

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
	assert_int_equal(a->nev, b->nev);
	assert_int_equal(a->nal, b->nal);
	assert_memory_equal(a->r, b->r, (size_t)a->n * sizeof a->r[0]);
	assert_memory_equal(a->ev, b->ev, (size_t)a->nev * sizeof a->ev[0]);
	if (a->nal > 0)
		assert_memory_equal(a->al, b->al,
		                    (size_t)a->nal * sizeof a->al[0]);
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
	char err[200];
	int ev = 0, al = 0;

	(void)state;
	run("start\nrun\n");
	rl = ctx.runs;
	assert_non_null(rl);
	assert_int_equal(rl->n, 1);
	assert_events_of(rl, &rl->r[0], ctx.sim);
	assert_true(rl->r[0].n_events >= 5);   /* start ... success */
	assert_int_equal(rl->r[0].n_alarms, 0);
	run("reset\ninject misfire all on fuel-on\nstart\nrun\n");
	run("reset\nclear all\nstart\nrun 2 s\nreset\n");
	assert_int_equal(rl->n, 3);
	assert_string_equal(rl->r[0].outcome, "success");
	assert_string_equal(rl->r[1].outcome, "failure");
	assert_string_equal(rl->r[2].outcome, "unfinished");
	assert_int_equal(rl->r[1].n_alarms, 2);   /* gas warning and alarm */
	assert_string_equal(runs_alarm(rl, &rl->r[1], 1)->text,
	                    "gas alarm: 42.9 %LEL in the exhaust manifold "
	                    "(alarm at 40 %LEL)");
	for (int i = 0; i < rl->n; i++) {
		assert_int_equal(rl->r[i].ev0, ev);
		assert_int_equal(rl->r[i].al0, al);
		ev += rl->r[i].n_events;
		al += rl->r[i].n_alarms;
	}
	assert_int_equal(rl->nev, ev);
	assert_int_equal(rl->nal, al);
	assert_int_equal(runs_valid(rl, err, sizeof err), 0);
}

/* An alarm acknowledged after the outcome shows in the record of the
 * start it belongs to, rewritten in place: the pools keep their size. */
static void
test_ack_after_outcome(void **state)
{
	const runs_list *rl;
	int nev, nal;

	(void)state;
	run("start\nrun\ninject misfire all on fuel-on\nreset\nstart\nrun\n");
	rl = ctx.runs;
	assert_int_equal(rl->n, 2);
	assert_true(isnan(runs_alarm(rl, &rl->r[1], 1)->t_acked));
	nev = rl->nev;
	nal = rl->nal;
	run("ack all\nrun\n");
	assert_int_equal(rl->n, 2);
	assert_false(isnan(runs_alarm(rl, &rl->r[1], 1)->t_acked));
	/* the acknowledgements and the coast to rest are its events too */
	assert_events_of(rl, &rl->r[1], ctx.sim);
	assert_true(rl->nev > nev);
	assert_int_equal(rl->nal, nal);
	assert_int_equal(rl->r[1].ev0 + rl->r[1].n_events, rl->nev);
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
	d = runs_dup(ctx.runs);
	assert_non_null(d);
	assert_same_runs(ctx.runs, d);
	assert_ptr_not_equal(d->ev, ctx.runs->ev);
	runs_free(d);

	fd = mkstemp(path);
	assert_true(fd >= 0);
	close(fd);
	assert_int_equal(snap_take(&ctx, &a), 0);
	assert_int_equal(snap_write(&a, path, err, sizeof err), 0);
	assert_int_equal(snap_read(&b, path, err, sizeof err), 0);
	assert_non_null(b.runs);
	assert_same_runs(a.runs, b.runs);
	assert_int_equal(runs_valid(b.runs, err, sizeof err), 0);
	snap_free(&a);
	snap_free(&b);
	unlink(path);
}

static void
test_damage_refused(void **state)
{
	runs_list *d;
	char err[200];

	(void)state;
	three_starts();
	d = runs_dup(ctx.runs);
	assert_non_null(d);

	d->r[1].ev0++;   /* overlaps the next: no longer in order */
	assert_int_equal(runs_valid(d, err, sizeof err), -1);
	assert_string_equal(err, "start 2: its events or alarms lie outside "
	                    "the kept ones");
	d->r[1].ev0--;
	d->r[2].n_events = d->nev;   /* past the pool's end */
	assert_int_equal(runs_valid(d, err, sizeof err), -1);
	assert_string_equal(err, "start 3: its events or alarms lie outside "
	                    "the kept ones");
	d->r[2].n_events = ctx.runs->r[2].n_events;
	d->nal++;   /* an alarm no record owns */
	assert_int_equal(runs_valid(d, err, sizeof err), -1);
	assert_non_null(strstr(err, "belong to a start"));
	d->nal--;
	assert_int_equal(runs_valid(d, err, sizeof err), 0);
	runs_free(d);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_records_hold_their_starts,
		                                setup, teardown),
		cmocka_unit_test_setup_teardown(test_ack_after_outcome, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(test_copy_and_file, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(test_damage_refused, setup,
		                                teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
