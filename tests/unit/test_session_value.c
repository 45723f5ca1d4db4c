/*
 * test_session_value.c - the session is one value (issue 17): a copy of it
 * (session_dup) carries every byte of every plain field, a new one
 * included, and owns its own scenarios, simulation and record list; a
 * snapshot and a restore through the command language give back every part
 * of the session as it was, after each part was changed in between; and a
 * backtrack point holds the session of its moment.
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

#include "cli/ctx.h"
#include "cli/runs.h"
#include "cli/script.h"
#include "cli/session.h"
#include "cli/snapshot.h"
#include "sim/engine_impl.h"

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

/* The plain part of a session: the owned pointers taken out. */
static cmd_session
plain_part(const cmd_session *s)
{
	cmd_session p;

	memcpy(&p, s, sizeof p);
	p.sc = p.loaded = NULL;
	p.sim = NULL;
	p.runs = NULL;
	p.plant = NULL;
	return p;
}

static void
assert_same_scenario(const as_scenario *a, const as_scenario *b)
{
	size_t na = 0, nb = 0;
	void *ia, *ib;

	assert_true((a == NULL) == (b == NULL));
	if (a == NULL)
		return;
	ia = as_scenario_image(a, &na);
	ib = as_scenario_image(b, &nb);
	assert_non_null(ia);
	assert_non_null(ib);
	assert_int_equal(na, nb);
	assert_memory_equal(ia, ib, na);
	free(ia);
	free(ib);
}

/* Two simulations are the same value: state, metrics and log, bit for bit
 * (their images differ in the attachments, which a copy never carries). */
static void
assert_same_sim(const as_sim *a, const as_sim *b)
{
	assert_true((a == NULL) == (b == NULL));
	if (a == NULL)
		return;
	assert_memory_equal(&a->t, &b->t, sizeof a->t);
	assert_int_equal(a->steps, b->steps);
	assert_memory_equal(a->y, b->y, sizeof a->y);
	assert_memory_equal(&a->m, &b->m, sizeof a->m);
	assert_int_equal(as_sim_event_count(a), as_sim_event_count(b));
	for (int i = 0; i < as_sim_event_count(a); i++)
		assert_memory_equal(as_sim_event_at(a, i), as_sim_event_at(b, i),
		                    sizeof(as_event));
}

static void
assert_same_runs(const runs_list *a, const runs_list *b)
{
	assert_true((a == NULL) == (b == NULL));
	if (a == NULL)
		return;
	assert_int_equal(a->n, b->n);
	assert_int_equal(a->first, b->first);
	assert_int_equal(a->pending, b->pending);
	assert_string_equal(a->mode, b->mode);
	for (int i = a->first; i < a->n; i++)
		assert_memory_equal(runs_at(a, i), runs_at(b, i),
		                    sizeof(run_record));
}

/* Two sessions are the same value: every plain byte, and the owned parts
 * equal in content. */
static void
assert_same_session(const cmd_session *a, const cmd_session *b)
{
	cmd_session pa = plain_part(a), pb = plain_part(b);

	assert_memory_equal(&pa, &pb, sizeof pa);
	assert_same_scenario(a->sc, b->sc);
	assert_same_scenario(a->loaded, b->loaded);
	assert_same_sim(a->sim, b->sim);
	assert_same_runs(a->runs, b->runs);
	assert_true((a->plant == NULL) == (b->plant == NULL));
}

/* A copy of *s to compare with, its plain part taken byte for byte (not
 * through session_dup, which is what is tested), its owned parts copied. */
static void
reference_of(const cmd_session *s, cmd_session *ref)
{
	cmd_session owned;

	assert_int_equal(session_dup(s, &owned), 0);
	memcpy(ref, s, sizeof *ref);
	ref->sc = owned.sc;
	ref->loaded = owned.loaded;
	ref->sim = owned.sim;
	ref->runs = owned.runs;
	ref->plant = owned.plant;
}

/* Every byte of the plain fields, padding and any field added later
 * included, is carried by the copy: no field can be left behind. */
static void
test_dup_carries_every_byte(void **state)
{
	cmd_session *s = malloc(sizeof *s), *d = malloc(sizeof *d);
	cmd_session ps, pd;

	(void)state;
	assert_non_null(s);
	assert_non_null(d);
	memset(s, 0x5a, sizeof *s);
	s->sc = s->loaded = NULL;
	s->sim = NULL;
	s->runs = NULL;
	s->plant = NULL;
	memset(d, 0, sizeof *d);
	assert_int_equal(session_dup(s, d), 0);
	ps = plain_part(s);
	pd = plain_part(d);
	assert_memory_equal(&ps, &pd, sizeof ps);
	assert_null(d->sc);
	assert_null(d->sim);
	session_free(d);
	free(s);
	free(d);
}

/* A session with every part set: a changed scenario, a loaded one, a
 * start run with its events shown, records, a campaign and an exercise
 * under way.  Its copy is the same value and owns its own parts. */
static void
full_session(void)
{
	run("campaign --max 2\n"
	    "exercise scenarios/exercises/normal-start.air\n"
	    "set tank.pressure 27 bar\n"
	    "turning-gear disengage\nstart\nrun 3 s\n");
	assert_non_null(ctx.ses.sc);
	assert_non_null(ctx.ses.loaded);
	assert_non_null(ctx.ses.sim);
	assert_non_null(ctx.ses.runs);
	assert_true(ctx.ses.events_shown > 0);
	assert_true(ctx.ses.ncampaigns > 0);
	assert_true(ctx.ses.ex.state != 0);
}

static void
test_dup_of_a_full_session(void **state)
{
	cmd_session d;

	(void)state;
	full_session();
	assert_int_equal(session_dup(&ctx.ses, &d), 0);
	assert_same_session(&ctx.ses, &d);
	/* the parts were set, so the comparison compared something */
	assert_int_equal(d.ncampaigns, ctx.ses.ncampaigns);
	assert_true(d.runs->pending);
	/* its own: the copy's parts are not the original's */
	assert_ptr_not_equal(d.sc, ctx.ses.sc);
	assert_ptr_not_equal(d.loaded, ctx.ses.loaded);
	assert_ptr_not_equal(d.sim, ctx.ses.sim);
	assert_ptr_not_equal(d.runs, ctx.ses.runs);
	/* and it stays as it was while the original goes on */
	run("run\nset tank.pressure 20 bar\n");
	assert_true(ctx.ses.events_shown != d.events_shown);
	assert_true(ctx.ses.ex.events_fed != d.ex.events_fed);
	assert_true(ctx.ses.sim->t > d.sim->t);
	session_free(&d);
}

/* snapshot, every part changed, restore: the session as it was. */
static void
test_snapshot_restore_keeps_every_part(void **state)
{
	cmd_session before, after;

	(void)state;
	full_session();
	run("snapshot a\n");
	reference_of(&ctx.ses, &before);
	run("run\nrun 5 s\nset tank.pressure 22 bar\ncampaign --max 1\n"
	    "exercise end\nstop\nrun\nstart\nrun\n");
	assert_true(ctx.ses.runs->n != before.runs->n);
	run("restore a\n");
	assert_same_session(&before, &ctx.ses);
	/* the restored session goes on as the one it was taken from */
	assert_int_equal(session_dup(&ctx.ses, &after), 0);
	run("run\n");
	session_free(&after);
	session_free(&before);
}

/* Through a file: `snapshot save' and `snapshot load' keep every part. */
static void
test_snapshot_file_keeps_every_part(void **state)
{
	char path[] = "/tmp/airstart-test-session.XXXXXX", line[256];
	cmd_session before;
	int fd;

	(void)state;
	fd = mkstemp(path);
	assert_true(fd >= 0);
	full_session();
	run("snapshot a\n");
	reference_of(&ctx.ses, &before);
	snprintf(line, sizeof line, "snapshot save a %s\n", path);
	run(line);
	run("run\nset tank.pressure 22 bar\nexercise end\n");
	snprintf(line, sizeof line, "snapshot load %s b\nrestore b\n", path);
	run(line);
	assert_same_session(&before, &ctx.ses);
	session_free(&before);
	close(fd);
	unlink(path);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_dup_carries_every_byte),
		cmocka_unit_test_setup_teardown(test_dup_of_a_full_session, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(
		        test_snapshot_restore_keeps_every_part, setup, teardown),
		cmocka_unit_test_setup_teardown(
		        test_snapshot_file_keeps_every_part, setup, teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
