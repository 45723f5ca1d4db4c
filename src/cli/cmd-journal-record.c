/*
 * cmd-journal-record.c - `record FILE': the session's journal (its
 * format: cmd-journal.h), written as the commands run.
 *
 * A command that runs commands of its own (`source FILE', `exercise
 * FILE' reading its header) is one line: its own commands are not
 * written, since the replay runs it again and it runs them.  Only the
 * commands a replay skips (record, replay, watch, quit, share, join) let
 * theirs be written, so the dashboard's clock and keys under `watch'
 * are in the journal.  The replay decides what it skips by the command
 * the line's first word resolves to in the command table, as
 * cmd_execute resolves it (a prefix, blanks and tabs included).
 *
 * Unlike every other file airstart writes (airstart/files.h), a journal
 * is appended in place, not written beside and renamed: it is the record
 * of a class as it happens, and a session that is killed or crashes must
 * leave every line written so far where a reader finds it.  It is created
 * new (never over a file), each line is flushed as written (a killed
 * process loses nothing flushed) and synced when the journal closes.  A
 * line that cannot be written (a full disk) is said at once with the
 * command's FILE:LINE, and nothing more is written: a journal with a hole
 * would replay to a false difference.  The session at `record' is
 * a snapshot file beside the journal, so `replay' starts from exactly
 * where the recording started.  The dashboard's clock comes as `run until
 * T' lines, one a frame.
 */
#include "cli/cmd-journal.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli/cmd.h"
#include "cli/runs.h"
#include "cli/snapshot.h"

static int jr_record(cmd_ctx *, int, char **);

const cmd_entry cmd_record_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"record", NULL, "session", 0, 1, "[FILE | off]",
	"journal every command and event to FILE, flushed as they happen",
	jr_record,
	NULL, NULL
};

static double
wall_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
jr_start_number(const cmd_ctx *ctx)
{
	return ctx->ses.runs != NULL ? ctx->ses.runs->n + ctx->ses.runs->pending : 0;
}

static double
jr_sim_t(const cmd_ctx *ctx)
{
	as_sample smp;

	if (ctx->ses.plant != NULL)     /* the plant's one clock */
		return as_plant_time(ctx->ses.plant);
	if (ctx->ses.sim == NULL)
		return 0.0;
	as_sim_sample(ctx->ses.sim, &smp);
	return smp.t;
}

static void
jr_write_event(cmd_ctx *ctx, void *ud, const as_event *e)
{
	journal *j = ud;
	char text[2 * sizeof e->text + 1];

	jr_escape(e->text, text, sizeof text);
	jr_line(j, "event\t%.3f\t%d\t%.17g\t%s\t%s\n",
	        wall_now() - j->wall0, jr_start_number(ctx), e->t,
	        jr_kind_name(e), text);
}

static void
jr_events(cmd_ctx *ctx)
{
	jr_each_event(ctx, ctx->journal, jr_write_event, ctx->journal);
}

void
journal_restored(cmd_ctx *ctx)
{
	journal *j = ctx->journal;

	if (j == NULL)
		return;
	/* the restored log up to where the session had shown it is history,
	 * not news */
	j->sim = ctx->ses.sim;
	j->events_written = ctx->ses.events_shown;
}

/* The folder a script's relative `source' and `exercise' paths start
 * from, when it is not the one written last: a replay resolves them as
 * the recording did (a folder too long to write is written as none). */
static void
jr_dir(journal *j, const char *dir)
{
	if (dir == NULL || strlen(dir) >= sizeof j->dir ||
	    strpbrk(dir, "\t\n\r") != NULL)
		dir = "";
	if (strcmp(dir, j->dir) == 0)
		return;
	snprintf(j->dir, sizeof j->dir, "%s", dir);
	jr_line(j, "dir\t%s\n", dir);
}

void
journal_command(cmd_ctx *ctx, int argc, char **argv)
{
	journal *j = ctx->journal;

	if (j == NULL || j->fp == NULL)
		return;
	j->level++;
	if (j->hold != 0)
		return;   /* run by a journaled command, which runs it again */
	jr_events(ctx);   /* what the dashboard's keys did in between */
	jr_dir(j, ctx->script_dir);
	jr_line(j, "cmd\t%.3f\t%d\t%.17g\t", wall_now() - j->wall0,
	        jr_start_number(ctx), jr_sim_t(ctx));
	if (ctx->origin > 0)
		jr_line(j, "trainee %d\t", ctx->origin);
	else
		jr_line(j, "instructor\t");
	for (int i = 0; i < argc; i++) {
		if (i > 0)
			jr_line(j, " ");
		jr_word(j, argv[i]);
	}
	jr_line(j, "\n");
	j->cmd_open = 1;
	if (argc < 1 || !jr_skipped_entry(cmd_lookup(argv[0])))
		j->hold = j->level;
}

void
journal_after(cmd_ctx *ctx, int status)
{
	journal *j = ctx->journal;

	if (j == NULL || j->fp == NULL || j->level == 0)
		return;   /* level 0: the `record' that opened it */
	if (j->level-- != j->hold && j->hold != 0)
		return;   /* one of a held command's own */
	j->hold = 0;
	if (!j->cmd_open)
		return;
	j->cmd_open = 0;
	jr_events(ctx);
	jr_line(j, "status\t%.3f\t%s\n", wall_now() - j->wall0,
	        status == CMD_OK ? "ok" : status == CMD_FAIL ? "fail" : "error");
	j->commit_end = j->good_end;
	if (j->write_failed && !j->reported) {
		j->reported = 1;
		ctx_error(ctx, "record %s: a journal line could not be written "
		          "(%s); the journal ends before this command",
		          j->path, strerror(j->write_errno));
		/* the record is what the session was for: it fails, and a
		 * script stops here unless told to keep going (-k) */
		ctx->status = CMD_ERROR;
		if (ctx->io.source != NULL && ctx->onerror == CTX_ONERROR_STOP)
			ctx->quit = 1;
	}
}

/* The file synced and closed, a failure kept in j.  EINVAL: a FIFO or a
 * device, which has no disk to sync to. */
static void
jr_finish(journal *j)
{
	FILE *fp = j->fp;

	if (fp == NULL)
		return;
	j->fp = NULL;
	if (!j->write_failed && fsync(fileno(fp)) != 0 && errno != EINVAL) {
		j->write_failed = 1;
		j->write_errno = errno;
	}
	if (fclose(fp) != 0 && !j->write_failed) {
		j->write_failed = 1;
		j->write_errno = errno;
	}
}

void
journal_close(cmd_ctx *ctx)
{
	journal *j = ctx->journal;

	if (j == NULL || j->cursor)
		return;   /* a replay's cursor is the replay's to drop */
	jr_finish(j);
	free(j->pend);
	free(j->pq);
	free(j);
	ctx->journal = NULL;
}

static int
jr_record(cmd_ctx *ctx, int argc, char **argv)
{
	journal *j = ctx->journal;
	char snap_path[600], err[700];
	session_snap s;

	if (j != NULL && j->cursor) {
		/* a journal's own `record' met in a replayed `source': the
		 * replay neither records nor stops, as the recording went on */
		ctx_info(ctx, "record: not during a replay (skipped)\n");
		return CMD_OK;
	}
	if (argc == 1) {
		if (j == NULL)
			ctx_printf(ctx, "not recording ('record FILE' starts)\n");
		else
			ctx_printf(ctx, "recording to %s%s\n", j->path,
			           j->write_failed ? " (a line could not be "
			           "written: the journal ends there)" : "");
		return CMD_OK;
	}
	if (strcmp(argv[1], "off") == 0) {
		char path[512];
		int e;

		if (j == NULL)
			return ctx_error(ctx, "record off: not recording");
		snprintf(path, sizeof path, "%s", j->path);
		jr_finish(j);   /* the sync may be where a loss shows */
		e = !j->write_failed ? 0 : j->write_errno ? j->write_errno : EIO;
		journal_close(ctx);
		if (e != 0)
			return ctx_error(ctx, "record off: %s: lines were lost "
			                 "(%s)", path, strerror(e));
		ctx_info(ctx, "journal %s closed\n", path);
		return CMD_OK;
	}
	if (j != NULL)
		return ctx_error(ctx, "record: already recording to %s; 'record "
		                 "off' first", j->path);
	if (strlen(argv[1]) >= sizeof j->path - 8)
		return ctx_error(ctx, "record: file name too long");
	/* a journal is a class's record: never written over */
	if (access(argv[1], F_OK) == 0)
		return ctx_error(ctx, "record: %s exists; a journal is never "
		                 "written over: choose another name", argv[1]);
	/* the session as it stands: where a replay begins */
	snprintf(snap_path, sizeof snap_path, "%s.snap", argv[1]);
	if (snap_take(ctx, &s) != 0)
		return ctx_error(ctx, "record: out of memory");
	snprintf(s.name, sizeof s.name, "journal-start");
	if (snap_write(&s, snap_path, err, sizeof err) != 0) {
		snap_free(&s);
		return ctx_error(ctx, "record: %s", err);
	}
	snap_free(&s);
	if ((j = calloc(1, sizeof *j)) == NULL)
		return ctx_error(ctx, "record: out of memory");
	j->fp = fopen(argv[1], "wx");
	if (j->fp == NULL) {
		int e = errno;

		free(j);
		return ctx_error(ctx, "record: %s: %s", argv[1], strerror(e));
	}
	/* unbuffered: a line goes out in one write or is cut back, never
	 * left half in a buffer for fclose to write later */
	setvbuf(j->fp, NULL, _IONBF, 0);
	snprintf(j->path, sizeof j->path, "%s", argv[1]);
	j->wall0 = wall_now();
	j->sim = ctx->ses.sim;
	j->events_written = ctx->ses.sim != NULL ? as_sim_event_count(ctx->ses.sim) : 0;
	ctx->journal = j;
	jr_line(j, "%s\n", JOURNAL_MAGIC);
	jr_line(j, "session\t%s\n", snap_path);
	j->commit_end = j->good_end;
	if (j->write_failed) {
		journal_close(ctx);
		return ctx_error(ctx, "record: %s: cannot write", argv[1]);
	}
	ctx_info(ctx, "recording to %s (the session at this point in %s)\n",
	         argv[1], snap_path);
	return CMD_OK;
}
