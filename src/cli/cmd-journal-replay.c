/*
 * cmd-journal-replay.c - `replay FILE': the commands of a journal
 * (cmd-journal.h) played back from the session recorded at its first
 * line, each event checked against the journal's to the bit.  The
 * replay runs one command at a time (journal_replay_step), so the
 * dashboard can pace a playback of the very commands the batch `replay'
 * runs.
 */
#include "cli/cmd-journal.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/files.h"
#include "cli/cmd.h"
#include "cli/script.h"
#include "cli/snapshot.h"

static int jr_replay(cmd_ctx *, int, char **);

const cmd_entry cmd_replay_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"replay", NULL, "session", 1, 1, "FILE",
	"play a journal back from its start and check every event comes again",
	jr_replay,
	NULL, NULL
};


/* One replayed event against the journal's next event line. */
static void
rp_compare(cmd_ctx *ctx, void *ud, const as_event *e)
{
	journal_replay *r = ud;
	char want[1000], got[1000], t[64], kind[64], text[800], esc[420];
	char seen[300];

	if (r->mismatch)
		return;
	jr_escape(e->text, esc, sizeof esc);
	snprintf(got, sizeof got, "%.17g %s %s", e->t, jr_kind_name(e), esc);
	if (!rp_next(r) || strncmp(r->buf, "event\t", 6) != 0 ||
	    !rp_field(r->buf, 3, t, sizeof t, 0) ||
	    !rp_field(r->buf, 4, kind, sizeof kind, 0) ||
	    !rp_field(r->buf, 5, text, sizeof text, 1)) {
		rp_fail(ctx, r, "replay: %s:%ld: the replay logged '%.300s' where "
		        "the journal has %s", r->path, r->line, got,
		        r->buf != NULL && r->buf[0] ?
		        rp_shown(r->buf, seen, sizeof seen) : "no more events");
		return;
	}
	snprintf(want, sizeof want, "%s %s %s", t, kind, text);
	if (strcmp(want, got) != 0) {
		rp_fail(ctx, r, "replay: %s:%ld: event differs: recorded '%.300s', "
		        "replayed '%.300s'", r->path, r->line, want, got);
		return;
	}
	r->events++;
}

/* The session file named by the journal, beside the journal when the
 * recorded path is relative and not found from here. */
static int
rp_session(cmd_ctx *ctx, journal_replay *r, const char *named)
{
	session_snap s;
	char err[700], alt[1200];
	const char *slash = strrchr(r->path, '/');
	int rc = snap_read(&s, named, err, sizeof err);

	if (rc != 0 && named[0] != '/' && slash != NULL) {
		const char *base = strrchr(named, '/');

		snprintf(alt, sizeof alt, "%.*s/%s", (int)(slash - r->path),
		         r->path, base != NULL ? base + 1 : named);
		rc = snap_read(&s, alt, err, sizeof err);
	}
	if (rc != 0)
		return ctx_error(ctx, "replay: %s:%ld: the recorded session: %s",
		                 r->path, r->line, err);
	rc = snap_restore(ctx, &s);
	snap_free(&s);
	if (rc != 0)
		return ctx_error(ctx, "replay: out of memory");
	r->cursor.sim = ctx->ses.sim;
	r->cursor.events_written = ctx->ses.events_shown;
	return CMD_OK;
}

journal_replay *
journal_replay_open(cmd_ctx *ctx, const char *path)
{
	journal_replay *r;
	char sess[600], why[700];
	FILE *fp;

	if (ctx->journal != NULL && ctx->journal->cursor) {
		ctx_error(ctx, "replay: a replay is playing; one at a time");
		return NULL;
	}
	if (ctx->journal != NULL) {
		ctx_error(ctx, "replay: recording to %s; 'record off' first",
		          ctx->journal->path);
		return NULL;
	}
	if (strlen(path) >= sizeof r->path) {
		ctx_error(ctx, "replay: file name too long");
		return NULL;
	}
	if ((r = calloc(1, sizeof *r)) == NULL) {
		ctx_error(ctx, "replay: out of memory");
		return NULL;
	}
	snprintf(r->path, sizeof r->path, "%s", path);
	errno = 0;
	if ((fp = as_file_read(path, AS_READ_MAX, why, sizeof why)) == NULL) {
		ctx_error(ctx, "replay: %s", why);
		rp_free(r);
		return NULL;
	}
	if (rp_load(r, fp) != 0) {
		ctx_error(ctx, "replay: %s: %s", path, strerror(errno));
		if (fp != NULL)
			fclose(fp);
		rp_free(r);
		return NULL;
	}
	fclose(fp);
	if (rp_next(r) && strcmp(r->buf, JOURNAL_MAGIC_V1) == 0)
		r->version = 1;
	else if (r->buf != NULL && strcmp(r->buf, JOURNAL_MAGIC) == 0)
		r->version = 2;
	else {
		ctx_error(ctx, "replay: %s: not an airstart journal (no '%s' "
		          "line)", path, JOURNAL_MAGIC);
		rp_free(r);
		return NULL;
	}
	if (!rp_next(r) || !rp_field(r->buf, 1, sess, sizeof sess, 1) ||
	    strncmp(r->buf, "session\t", 8) != 0) {
		ctx_error(ctx, "replay: %s:%ld: no session line", path, r->line);
		rp_free(r);
		return NULL;
	}
	if (rp_session(ctx, r, sess) != CMD_OK) {
		rp_free(r);
		return NULL;
	}
	r->want_st = 0;
	r->got_st = CMD_OK;
	r->cursor.cursor = 1;
	r->old_source = ctx->io.source;
	r->old_line = ctx->io.line;
	/* the cursor stands in for a journal while the commands run, so a
	 * `restore' among them moves it as it moved the recording's */
	ctx->journal = &r->cursor;
	return r;
}

/* The status line of the last command against what the replay got. */
static void
rp_status(cmd_ctx *ctx, journal_replay *r)
{
	char status[16];
	const char *gs = r->got_st == CMD_OK ? "ok" :
	                 r->got_st == CMD_FAIL ? "fail" : "error";

	if (r->want_st >= 0)
		return;
	r->want_st = 0;
	if (rp_field(r->buf, 2, status, sizeof status, 1) == NULL) {
		char seen[64];

		rp_fail(ctx, r, "replay: %s:%ld: not a journal line: '%s'",
		        r->path, r->line, rp_shown(r->buf, seen, sizeof seen));
		return;
	}
	if (strcmp(status, gs) != 0)
		rp_fail(ctx, r, "replay: %s:%ld: the command ended '%s', recorded "
		        "'%s'", r->path, r->line, gs, status);
}

/* Run one command as it ran: at its journal line, and a trainee's in
 * the trainee's view (which hides the exercise's prepared faults). */
static void
rp_run(cmd_ctx *ctx, journal_replay *r, const char *cmdline, int by)
{
	int oview = ctx->trainee_view, oorigin = ctx->origin;
	const char *odir = ctx->script_dir;

	ctx->io.source = r->path;
	ctx->io.line = r->line;
	ctx->script_dir = r->dir[0] != '\0' ? r->dir : NULL;
	if (by > 0) {
		ctx->trainee_view = 1;
		ctx->origin = by;
	}
	r->got_st = script_run_line(ctx, cmdline, strlen(cmdline));
	ctx->trainee_view = oview;
	ctx->origin = oorigin;
	ctx->script_dir = odir;
	ctx->io.source = r->old_source;
	ctx->io.line = r->old_line;
}

/* The cmd line at r->buf run as it ran, and its events checked: 1; 0
 * when the replay skips it; -1 at a difference (reported).  The command
 * has the line's length: a line typed may be LINEINPUT_MAX bytes, more
 * once its quotes are escaped, and a command cut short is another. */
static int
rp_play(cmd_ctx *ctx, journal_replay *r)
{
	size_t len = strlen(r->buf) + 1;
	char *cmdline = malloc(len), word[64];
	int by, played = -1;

	if (cmdline == NULL) {
		rp_fail(ctx, r, "replay: %s:%ld: out of memory", r->path, r->line);
		return -1;
	}
	if (rp_command(ctx, r, cmdline, len, &by) != 0)
		goto out;
	r->want_st = -1;
	r->got_st = CMD_OK;
	if (rp_first_word(cmdline, word, sizeof word) != 0) {
		rp_fail(ctx, r, "replay: %s:%ld: more than one command in a "
		        "journal line: '%.60s'", r->path, r->line, cmdline);
		goto out;
	}
	played = 0;
	if (jr_skipped_entry(cmd_lookup(word)))
		goto out;
	r->commands++;
	snprintf(r->last, sizeof r->last, "%.255s", cmdline);
	rp_run(ctx, r, cmdline, by);
	/* the events it caused, each against the journal's */
	jr_each_event(ctx, &r->cursor, rp_compare, r);
	played = 1;
out:
	free(cmdline);
	return played;
}

int
journal_replay_step(cmd_ctx *ctx, journal_replay *r)
{
	int played;

	while (!r->done) {
		if (!rp_next(r)) {
			r->done = 1;
			snprintf(r->result, sizeof r->result, "replay %s: %ld "
			         "commands, %ld events, every one as recorded",
			         r->path, r->commands, r->events);
			ctx_info(ctx, "%s\n", r->result);
			break;
		}
		if (strncmp(r->buf, "status\t", 7) == 0) {
			rp_status(ctx, r);
			continue;
		}
		if (strncmp(r->buf, "dir\t", 4) == 0) {
			/* the writer writes no folder this long (jr_dir): cut
			 * short, it would be another folder */
			if (strlen(r->buf + 4) >= sizeof r->dir) {
				rp_fail(ctx, r, "replay: %s:%ld: a dir line's folder "
				        "longer than %zu bytes", r->path, r->line,
				        sizeof r->dir - 1);
				break;
			}
			snprintf(r->dir, sizeof r->dir, "%s", r->buf + 4);
			continue;
		}
		if (strncmp(r->buf, "event\t", 6) == 0) {
			char seen[300];

			/* an event the replay did not log (yet) */
			rp_fail(ctx, r, "replay: %s:%ld: the journal has '%s' but "
			        "the replay logged nothing there", r->path, r->line,
			        rp_shown(r->buf + 6, seen, sizeof seen));
			break;
		}
		if ((played = rp_play(ctx, r)) < 0)
			break;
		if (played > 0)
			return 1;
	}
	return 0;
}

void
journal_replay_close(cmd_ctx *ctx, journal_replay *r)
{
	if (r == NULL)
		return;
	if (ctx->journal == &r->cursor)
		ctx->journal = NULL;
	free(r->cursor.pq);
	r->cursor.pq = NULL;
	ctx->io.source = r->old_source;
	ctx->io.line = r->old_line;
	rp_free(r);
}

static int
jr_replay(cmd_ctx *ctx, int argc, char **argv)
{
	journal_replay *r = journal_replay_open(ctx, argv[1]);
	int failed;

	(void)argc;
	if (r == NULL)
		return CMD_ERROR;
	while (journal_replay_step(ctx, r))
		;
	failed = r->mismatch;
	journal_replay_close(ctx, r);
	return failed ? CMD_ERROR : CMD_OK;
}
