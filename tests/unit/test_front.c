/*
 * test_front.c - the command language reaches the dashboard only through
 * the operations its front end hands in (ctx->front, cli/front.h): this
 * test links src/cli without src/tui or curses, gives `join' a table of
 * its own and checks that the command calls it with its argument and says
 * what it answers; without a table, `join' says there is no panel in the
 * program, and `watch' off a terminal still prints its status lines
 * without asking for the dashboard.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cmd.h"
#include "cli/ctx.h"
#include "cli/front.h"

static int calls;
static char last_path[128];

static int
fake_dashboard(cmd_ctx *ctx, char *const *modes, int nmodes, int no_faults,
               char *err, size_t errlen)
{
	(void)ctx; (void)modes; (void)nmodes; (void)no_faults;
	calls++;
	snprintf(err, errlen, "fake");
	return 0;
}

static int
fake_replay(cmd_ctx *ctx, const char *file, double speed, char *err,
            size_t errlen)
{
	(void)ctx; (void)file; (void)speed;
	calls++;
	snprintf(err, errlen, "fake");
	return 0;
}

static int
fake_join(const char *path, char *msg, size_t msglen)
{
	calls++;
	snprintf(last_path, sizeof last_path, "%s", path);
	snprintf(msg, msglen, "the instructor closed the session");
	return 0;
}

static const cmd_front fake_front = {
	.dashboard = fake_dashboard,
	.replay = fake_replay,
	.join = fake_join,
};

/* Run line (split at spaces) with front as the context's table; stdout
 * and stderr text into *out, *errout (malloc'ed).  Returns the status. */
static int
run_with(const cmd_front *front, const char *line, char **out, char **errout)
{
	char err[256], copy[256], *argv[16];
	size_t olen = 0, elen = 0;
	int argc = 0, st;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *of = open_memstream(out, &olen);
	FILE *ef = open_memstream(errout, &elen);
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
	ctx.front = front;
	st = cmd_execute(&ctx, argc, argv);
	ctx_free(&ctx);
	fclose(of);
	fclose(ef);
	return st;
}

static void
test_join_calls_the_table(void **state)
{
	char *out, *err;

	(void)state;
	calls = 0;
	last_path[0] = '\0';
	assert_int_equal(run_with(&fake_front, "join /tmp/lesson.sock", &out,
	                          &err), CMD_OK);
	assert_int_equal(calls, 1);
	assert_string_equal(last_path, "/tmp/lesson.sock");
	assert_non_null(strstr(out, "join: the instructor closed the session"));
	free(out);
	free(err);
}

static void
test_join_without_a_table(void **state)
{
	char *out, *err;

	(void)state;
	assert_int_equal(run_with(NULL, "join /tmp/lesson.sock", &out, &err),
	                 CMD_ERROR);
	assert_non_null(strstr(err, "no terminal panel"));
	free(out);
	free(err);
}

/* Off a terminal `watch' runs the start to its outcome in status lines,
 * with or without a table, and never opens the dashboard. */
static void
test_watch_batch_needs_no_dashboard(void **state)
{
	char *out, *err;

	(void)state;
	calls = 0;
	assert_int_equal(run_with(&fake_front, "watch", &out, &err), CMD_OK);
	assert_int_equal(calls, 0);
	assert_non_null(strstr(out, "rpm"));
	free(out);
	free(err);
	assert_int_equal(run_with(NULL, "watch", &out, &err), CMD_OK);
	assert_non_null(strstr(out, "rpm"));
	free(out);
	free(err);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_join_calls_the_table),
		cmocka_unit_test(test_join_without_a_table),
		cmocka_unit_test(test_watch_batch_needs_no_dashboard),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
