/*
 * cmd-snapshot.c - the instructor's hold on time: `freeze' stops the
 * dashboard's clock until `run', `snapshot NAME' keeps
 * the whole session, `restore NAME' goes back to it (the continuation
 * equals the first one number for number), `snapshots' lists them,
 * `snapshot save|load' keeps one in a file, and `backtrack' rolls back to
 * one of the points taken automatically every 10 s of simulated time.
 */
#include "cli/cmd.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "cli/journal.h"
#include "cli/snapshot.h"

static int snp_snapshot(cmd_ctx *, int, char **);
static int snp_restore(cmd_ctx *, int, char **);
static int snp_list(cmd_ctx *, int, char **);
static int snp_backtrack(cmd_ctx *, int, char **);
static int snp_freeze(cmd_ctx *, int, char **);

const cmd_entry cmd_freeze_entry = {
	.flags = 0,
	"freeze", NULL, "session", 0, 0, "",
	"stop the clock (the dashboard's too) until 'run'", snp_freeze,
	NULL, NULL
};

const cmd_entry cmd_snapshot_entry = {
	.flags = 0,
	"snapshot", NULL, "session", 1, 3, "NAME | save|load ...",
	"keep the whole session as NAME; save NAME FILE; load FILE [NAME]",
	snp_snapshot,
	NULL, NULL
};
const cmd_entry cmd_restore_entry = {
	.flags = 0,
	"restore", NULL, "session", 1, 1, "NAME",
	"go back to snapshot NAME: the session exactly as it was",
	snp_restore,
	NULL, NULL
};
const cmd_entry cmd_snapshots_entry = {
	.flags = 0,
	"snapshots", NULL, "session", 0, 0, "",
	"list the snapshots and the backtrack points", snp_list,
	NULL, NULL
};
const cmd_entry cmd_backtrack_entry = {
	.flags = 0,
	"backtrack", NULL, "session", 0, 3, "[N | every T | off]",
	"the automatic points (every 10 s, the last 12): list, roll back, "
	"interval",
	snp_backtrack,
	NULL, NULL
};

/* Names are words a script can type back: letters, digits, - _ .
 * 1, or 0 with the error reported. */
static int
snp_name_ok(cmd_ctx *ctx, const char *name)
{
	size_t n = strlen(name);

	if (n == 0 || n >= SNAP_NAME_MAX) {
		ctx_error(ctx, "snapshot: a name of 1 to %d characters, not '%s'",
		          SNAP_NAME_MAX - 1, name);
		return 0;
	}
	for (size_t i = 0; i < n; i++)
		if (!isalnum((unsigned char)name[i]) && !strchr("-_.", name[i])) {
			ctx_error(ctx, "snapshot: '%s': a name is letters, digits, "
			          "'-', '_' and '.'", name);
			return 0;
		}
	if (strcmp(name, "save") == 0 || strcmp(name, "load") == 0) {
		ctx_error(ctx, "snapshot: '%s' is a subcommand; choose another "
		          "name", name);
		return 0;
	}
	return 1;
}

/* "t 2.000 s, CRANKING, 1 start recorded" */
static void
snp_describe(const session_snap *s, char *buf, size_t len)
{
	if (s->ses.sim == NULL)
		snprintf(buf, len, "before the first start, %d start%s recorded",
		         s->starts, s->starts == 1 ? "" : "s");
	else
		snprintf(buf, len, "t %.3f s, %s, %d start%s recorded", s->t,
		         as_seq_state_name(s->state), s->starts,
		         s->starts == 1 ? "" : "s");
}

static int
snp_take(cmd_ctx *ctx, const char *name)
{
	snap_store *st = snap_store_get(ctx);
	session_snap s;
	char what[128];
	int replaced;

	if (!snp_name_ok(ctx, name))
		return CMD_ERROR;
	if (st == NULL || snap_take(ctx, &s) != 0)
		return ctx_error(ctx, "snapshot: out of memory");
	snprintf(s.name, sizeof s.name, "%s", name);
	replaced = snap_find(st, name) != NULL;
	snp_describe(&s, what, sizeof what);
	if (snap_keep(st, &s) != 0)
		return ctx_error(ctx, "snapshot: out of memory");
	ctx_info(ctx, "snapshot %s%s: %s\n", name, replaced ? " (replaced)" : "",
	         what);
	return CMD_OK;
}

static int
snp_snapshot(cmd_ctx *ctx, int argc, char **argv)
{
	snap_store *st;
	session_snap *s, in;
	char err[600], what[128];

	if (strcmp(argv[1], "save") == 0) {
		if (argc != 4)
			return ctx_error(ctx, "usage: snapshot save NAME FILE");
		if ((s = snap_find(ctx->snaps, argv[2])) == NULL)
			return ctx_error(ctx, "snapshot save: no snapshot '%s'; "
			                 "'snapshots' lists them", argv[2]);
		if (snap_write(s, argv[3], err, sizeof err) != 0)
			return ctx_error(ctx, "snapshot save: %s", err);
		ctx_info(ctx, "snapshot %s saved to %s\n", s->name, argv[3]);
		return CMD_OK;
	}
	if (strcmp(argv[1], "load") == 0) {
		if (argc < 3)
			return ctx_error(ctx, "usage: snapshot load FILE [NAME]");
		if (argc == 4 && !snp_name_ok(ctx, argv[3]))
			return CMD_ERROR;
		if ((st = snap_store_get(ctx)) == NULL)
			return ctx_error(ctx, "snapshot load: out of memory");
		if (snap_read(&in, argv[2], err, sizeof err) != 0)
			return ctx_error(ctx, "snapshot load: %s", err);
		if (argc == 4)
			snprintf(in.name, sizeof in.name, "%s", argv[3]);
		if (in.name[0] == '\0')
			snprintf(in.name, sizeof in.name, "loaded");
		snp_describe(&in, what, sizeof what);
		if (snap_keep(st, &in) != 0)
			return ctx_error(ctx, "snapshot load: out of memory");
		ctx_info(ctx, "snapshot %s loaded from %s: %s; 'restore %s' "
		         "goes to it\n", in.name, argv[2], what, in.name);
		return CMD_OK;
	}
	if (argc != 2)
		return cmd_usage(ctx, &cmd_snapshot_entry);
	return snp_take(ctx, argv[1]);
}

/* Restore *s and say where the session now stands. */
static int
snp_go(cmd_ctx *ctx, const session_snap *s, const char *label)
{
	char what[128];

	if (snap_restore(ctx, s) != 0)
		return ctx_error(ctx, "restore: out of memory; the session is as "
		                 "it was");
	journal_restored(ctx);
	snp_describe(s, what, sizeof what);
	ctx_info(ctx, "restored %s: %s\n", label, what);
	return CMD_OK;
}

static int
snp_restore(cmd_ctx *ctx, int argc, char **argv)
{
	session_snap *s = snap_find(ctx->snaps, argv[1]);
	char label[64];

	(void)argc;
	if (s == NULL) {
		if (ctx->snaps == NULL || ctx->snaps->n == 0)
			return ctx_error(ctx, "restore: no snapshot '%s': none "
			                 "taken yet ('snapshot NAME')", argv[1]);
		return ctx_error(ctx, "restore: no snapshot '%s'; "
		                 "'snapshots' lists them", argv[1]);
	}
	snprintf(label, sizeof label, "snapshot %s", s->name);
	return snp_go(ctx, s, label);
}

static int
snp_list(cmd_ctx *ctx, int argc, char **argv)
{
	snap_store *st = ctx->snaps;
	char what[128];

	(void)argc;
	(void)argv;
	if (st == NULL || st->n == 0)
		ctx_printf(ctx, "no snapshots\n");
	for (int i = 0; st != NULL && i < st->n; i++) {
		snp_describe(&st->named[i], what, sizeof what);
		ctx_printf(ctx, "%-12s  %s\n", st->named[i].name, what);
	}
	ctx_printf(ctx, "%d backtrack point%s ('backtrack' lists them)\n",
	           st != NULL ? st->nback : 0,
	           st != NULL && st->nback == 1 ? "" : "s");
	return CMD_OK;
}

static int
snp_backtrack(cmd_ctx *ctx, int argc, char **argv)
{
	snap_store *st = snap_store_get(ctx);
	char what[128], label[64], text[64], err[256], *end;
	double dt;
	long k;

	if (st == NULL)
		return ctx_error(ctx, "backtrack: out of memory");
	if (argc == 1) {
		if (st->back_dt <= 0.0)
			ctx_printf(ctx, "automatic backtrack points are off "
			           "('backtrack every 10 s' turns them on)\n");
		else
			ctx_printf(ctx, "a point every %g s of simulated time, the "
			           "last %d kept\n", st->back_dt, SNAP_BACKTRACK);
		if (st->nback == 0)
			ctx_printf(ctx, "no backtrack points yet\n");
		for (int i = 0; i < st->nback; i++) {
			snp_describe(&st->back[i], what, sizeof what);
			ctx_printf(ctx, "%3d  %s\n", i + 1, what);
		}
		return CMD_OK;
	}
	if (strcmp(argv[1], "off") == 0 && argc == 2) {
		st->back_dt = 0.0;
	} else if (strcmp(argv[1], "every") == 0 && argc >= 3) {
		cmd_join(argc, argv, 2, text, sizeof text);
		if (as_unit_parse(AS_QTY_TIME, "s", text, &dt, err,
		                  sizeof err) != 0 || !(dt >= 0.1) || dt > 3600.0)
			return ctx_error(ctx, "backtrack every: '%s': a time from "
			                 "0.1 s to 3600 s", text);
		st->back_dt = dt;
	} else if (argc == 2 && strcmp(argv[1], "every") != 0) {
		k = strtol(argv[1], &end, 10);
		if (end == argv[1] || *end != '\0')
			return cmd_usage(ctx, &cmd_backtrack_entry);
		if (k < 1 || k > st->nback)
			return ctx_error(ctx, "backtrack: no point %ld; %s", k,
			                 st->nback == 0 ? "none taken yet" :
			                 "'backtrack' lists them");
		snprintf(label, sizeof label, "backtrack point %ld", k);
		/* a copy: the restore replaces the ring's owner, not the ring */
		return snp_go(ctx, &st->back[k - 1], label);
	} else {
		return cmd_usage(ctx, &cmd_backtrack_entry);
	}
	if (ctx->ses.sim != NULL)
		snap_attach(ctx, ctx->ses.sim);
	cmd_join(argc, argv, 1, text, sizeof text);
	ctx_info(ctx, "backtrack %s\n", text);
	return CMD_OK;
}

static int
snp_freeze(cmd_ctx *ctx, int argc, char **argv)
{
	as_sample smp;

	(void)argc;
	(void)argv;
	ctx->frozen = 1;
	if (ctx->ses.sim == NULL) {
		ctx_info(ctx, "frozen before the first start; 'run' goes on\n");
		return CMD_OK;
	}
	as_sim_sample(ctx->ses.sim, &smp);
	ctx_info(ctx, "frozen at t %.3f s (%s); 'run' goes on\n", smp.t,
	         as_seq_state_name(smp.state));
	return CMD_OK;
}
