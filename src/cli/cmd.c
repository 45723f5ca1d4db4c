/*
 * cmd.c - the command table, name resolution (alias, unique prefix, "did
 * you mean"), the single arity check, so that no command counts its own
 * arguments, and the table of hooks around every command.
 */
#include "cli/cmd.h"

#include <errno.h>
#include <stdio.h>
#include <stdio_ext.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/words.h"
#include "cli/journal.h"
#include "cli/runs.h"
#include "cli/share.h"

static int cmd_prefix_of(const char *prefix, const char *word);
static const char *cmd_suggest(const char *name, int *dist);
static const cmd_entry *cmd_resolve(const char *name, int *nhit);

/* In `help' order: groups appear in the order of their first command. */
static const cmd_entry *const cmd_table[] = {
	&cmd_load_entry,
	&cmd_set_entry,
	&cmd_show_entry,
	&cmd_params_entry,
	&cmd_save_entry,
	&cmd_reset_entry,
	&cmd_start_entry,
	&cmd_run_entry,
	&cmd_step_entry,
	&cmd_stop_entry,
	&cmd_refill_entry,
	&cmd_compressor_entry,
	&cmd_air_entry,
	&cmd_receiver_entry,
	&cmd_purge_entry,
	&cmd_turning_gear_entry,
	&cmd_shutdown_entry,
	&cmd_interlocks_entry,
	&cmd_status_entry,
	&cmd_events_entry,
	&cmd_watch_entry,
	&cmd_inject_entry,
	&cmd_faults_entry,
	&cmd_clear_entry,
	&cmd_alarms_entry,
	&cmd_ack_entry,
	&cmd_exercise_entry,
	&cmd_score_entry,
	&cmd_trainee_entry,
	&cmd_remark_entry,
	&cmd_arm_entry,
	&cmd_disarm_entry,
	&cmd_fire_entry,
	&cmd_view_entry,
	&cmd_share_entry,
	&cmd_join_entry,
	&cmd_plant_entry,
	&cmd_engine_entry,
	&cmd_blackout_entry,
	&cmd_mode_entry,
	&cmd_fuel_logic_entry,
	&cmd_report_entry,
	&cmd_runs_entry,
	&cmd_debrief_entry,
	&cmd_expect_entry,
	&cmd_answers_entry,
	&cmd_trace_entry,
	&cmd_plot_entry,
	&cmd_freeze_entry,
	&cmd_snapshot_entry,
	&cmd_restore_entry,
	&cmd_snapshots_entry,
	&cmd_backtrack_entry,
	&cmd_record_entry,
	&cmd_replay_entry,
	&cmd_campaign_entry,
	&cmd_compare_entry,
	&cmd_size_entry,
	&cmd_sensitivity_entry,
	&cmd_sweep_entry,
	&cmd_echo_entry,
	&cmd_source_entry,
	&cmd_onerror_entry,
	&cmd_help_entry,
	&cmd_version_entry,
	&cmd_quit_entry,
};

#define CMD_N ((int)(sizeof cmd_table / sizeof cmd_table[0]))

/* The hooks' own words, adapted to one signature. */
static void
hk_journal_before(cmd_ctx *ctx, int argc, char **argv, int st)
{
	(void)st;
	journal_command(ctx, argc, argv);
}

static void
hk_journal_after(cmd_ctx *ctx, int argc, char **argv, int st)
{
	(void)argc;
	(void)argv;
	journal_after(ctx, st);
}

static void
hk_runs(cmd_ctx *ctx, int argc, char **argv, int st)
{
	(void)argc;
	(void)argv;
	(void)st;
	runs_check(ctx);
}

static void
hk_exercise(cmd_ctx *ctx, int argc, char **argv, int st)
{
	(void)argc;
	(void)argv;
	(void)st;
	exercise_after_command(ctx);
}

/* a shared session counts the commands under way (a trainee's waits
 * for them) and is serviced after every command, so that a script or
 * batch run keeps its trainees' panels going */
static void
hk_share_before(cmd_ctx *ctx, int argc, char **argv, int st)
{
	(void)st;
	share_command_begins(ctx, argc, argv);
}

static void
hk_share(cmd_ctx *ctx, int argc, char **argv, int st)
{
	(void)st;
	share_command_ends(ctx, argc, argv);
}

/* In the order they run: the start records before the exercise (which
 * assesses the start), both before the journal notes the command's end
 * (what they printed is part of it), the trainees last (they see it
 * all). */
static const cmd_hook cmd_hooks[] = {
	{ .name = "runs", .after = hk_runs },
	{ .name = "exercise", .after = hk_exercise },
	{ .name = "journal", .before = hk_journal_before,
	  .after = hk_journal_after },
	{ .name = "share", .before = hk_share_before, .after = hk_share },
};

#define CMD_NHOOKS ((int)(sizeof cmd_hooks / sizeof cmd_hooks[0]))

static int
cmd_prefix_of(const char *prefix, const char *word)
{
	return word != NULL && strncmp(prefix, word, strlen(prefix)) == 0;
}

/* The nearest name or alias; *dist receives its edit distance. */
static const char *
cmd_suggest(const char *name, int *dist)
{
	const char *best = NULL;
	int i, d;

	*dist = 1 << 30;
	for (i = 0; i < CMD_N; i++) {
		d = as_edit_distance(name, cmd_table[i]->name);
		if (d < *dist) {
			*dist = d;
			best = cmd_table[i]->name;
		}
		if (cmd_table[i]->alias == NULL)
			continue;
		d = as_edit_distance(name, cmd_table[i]->alias);
		if (d < *dist) {
			*dist = d;
			best = cmd_table[i]->alias;
		}
	}
	return best;
}

int
cmd_count(void)
{
	return CMD_N;
}

const cmd_entry *
cmd_at(int i)
{
	return i >= 0 && i < CMD_N ? cmd_table[i] : NULL;
}

int
cmd_hook_count(void)
{
	return CMD_NHOOKS;
}

const cmd_hook *
cmd_hook_at(int i)
{
	return i >= 0 && i < CMD_NHOOKS ? &cmd_hooks[i] : NULL;
}

/*
 * An exact name or alias always wins, so that adding a command never
 * breaks a script that spells a name out; otherwise a prefix must pick a
 * single command.  *nhit is how many the prefix matched (1 for an exact
 * name), the first of them returned; NULL when none.
 */
static const cmd_entry *
cmd_resolve(const char *name, int *nhit)
{
	const cmd_entry *hit = NULL;
	int i;

	*nhit = 0;
	for (i = 0; i < CMD_N; i++)
		if (strcmp(name, cmd_table[i]->name) == 0 ||
		    (cmd_table[i]->alias != NULL &&
		     strcmp(name, cmd_table[i]->alias) == 0)) {
			*nhit = 1;
			return cmd_table[i];
		}
	for (i = 0; *name != '\0' && i < CMD_N; i++)
		if (cmd_prefix_of(name, cmd_table[i]->name) ||
		    cmd_prefix_of(name, cmd_table[i]->alias)) {
			if (hit == NULL)
				hit = cmd_table[i];
			(*nhit)++;
		}
	return hit;
}

const cmd_entry *
cmd_lookup(const char *name)
{
	int n;
	const cmd_entry *ce = cmd_resolve(name, &n);

	return n == 1 ? ce : NULL;
}

int
cmd_join(int argc, char **argv, int from, char *buf, size_t len)
{
	size_t used = 0, n;
	int i;

	if (len == 0)
		return -1;
	buf[0] = '\0';
	for (i = from; i < argc; i++) {
		n = strlen(argv[i]) + (i > from);
		if (used + n >= len)
			return -1;
		if (i > from)
			buf[used++] = ' ';
		strcpy(buf + used, argv[i]);
		used += strlen(argv[i]);
	}
	return 0;
}

/* A suggestion is offered only when it is close enough to be a likely
 * typo rather than a different word. */
const cmd_entry *
cmd_find(cmd_ctx *ctx, const char *name)
{
	char list[256] = "";
	int i, nhit, dist;
	const cmd_entry *hit = cmd_resolve(name, &nhit);
	const char *sug;

	if (nhit == 1)
		return hit;
	if (nhit > 1) {
		for (i = 0; i < CMD_N; i++) {
			const cmd_entry *ce = cmd_table[i];

			if ((cmd_prefix_of(name, ce->name) ||
			     cmd_prefix_of(name, ce->alias)) &&
			    strlen(list) + strlen(ce->name) + 3 < sizeof list) {
				if (list[0] != '\0')
					strcat(list, ", ");
				strcat(list, ce->name);
			}
		}
		ctx_error(ctx, "ambiguous command '%s': %s", name, list);
		return NULL;
	}
	sug = cmd_suggest(name, &dist);
	if (sug != NULL && dist <= (strlen(name) <= 4 ? 1 : 2))
		ctx_error(ctx, "unknown command '%s'; did you mean '%s'?",
		          name, sug);
	else
		ctx_error(ctx, "unknown command '%s'; type 'help' for a list",
		          name);
	return NULL;
}

int
cmd_usage(cmd_ctx *ctx, const cmd_entry *ce)
{
	return ctx_error(ctx, "usage: %s%s%s", ce->name,
	                 ce->args[0] != '\0' ? " " : "", ce->args);
}

/*
 * What a command printed has to reach its output: a full disk or device
 * under standard output (`campaign --csv >/dev/full') is that command's
 * error, at its script line, like a file it could not write, rather than
 * one line at exit that names no command.  The output that could not be
 * written is dropped, so the next command is judged on its own.
 */
static int
cmd_output_check(cmd_ctx *ctx, const cmd_entry *ce, int st)
{
	int why;

	errno = 0;
	if (fflush(ctx->io.out) == 0 && !ferror(ctx->io.out))
		return st;
	why = errno != 0 ? errno : ctx->io.out_errno;
	__fpurge(ctx->io.out);
	clearerr(ctx->io.out);
	ctx->io.out_errno = 0;
	if (why != 0)
		return ctx_error(ctx, "%s: standard output: cannot write: %s",
		                 ce->name, strerror(why));
	return ctx_error(ctx, "%s: standard output: cannot write", ce->name);
}

int
cmd_execute(cmd_ctx *ctx, int argc, char **argv)
{
	const cmd_entry *ce;
	int nargs = argc - 1, st, i;

	if (argc < 1)
		return CMD_OK;
	ce = cmd_find(ctx, argv[0]);
	if (ce == NULL)
		return CMD_ERROR;
	if (nargs < ce->min_args || (ce->max_args >= 0 && nargs > ce->max_args))
		return cmd_usage(ctx, ce);
	if (ctx->sandbox.on && cmd_sandbox_check(ctx, ce, argc, argv) != CMD_OK)
		return CMD_ERROR;
	/* a Ctrl-C at the prompt must not cut short the next command */
	if (ctx->interrupt != NULL)
		*ctx->interrupt = 0;
	for (i = 0; i < CMD_NHOOKS; i++)
		if (cmd_hooks[i].before != NULL)
			cmd_hooks[i].before(ctx, argc, argv, CMD_OK);
	st = ce->exec(ctx, argc, argv);
	st = cmd_output_check(ctx, ce, st);
	for (i = 0; i < CMD_NHOOKS; i++)
		if (cmd_hooks[i].after != NULL)
			cmd_hooks[i].after(ctx, argc, argv, st);
	return st;
}
