/*
 * cmd-journal.c - the session journal (`record') and its playback
 * (`replay').  A journal is a text file, one record a line, fields
 * separated by tabs:
 *
 *   # airstart journal 1                       (first line)
 *   session  FILE.snap                         the session at `record'
 *   cmd      WALL_S  START  SIM_T  COMMAND...  before the command runs
 *   event    WALL_S  START  SIM_T  KIND  TEXT  each event the engine logs
 *   status   WALL_S  ok|fail|error             after the command
 *
 * WALL_S counts seconds of the wall clock from `record'; SIM_T is the
 * simulated time, written with 17 digits so that replay compares the very
 * doubles.  Each line is flushed as written.  The session at `record' is
 * a snapshot file beside the journal, so `replay' starts from exactly
 * where the recording started.
 */
#include "cli/journal.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli/cmd.h"
#include "cli/runs.h"
#include "cli/script.h"
#include "cli/snapshot.h"

#define JOURNAL_MAGIC "# airstart journal 1"

static int jr_record(cmd_ctx *, int, char **);
static int jr_replay(cmd_ctx *, int, char **);

const cmd_entry cmd_record_entry = {
	"record", NULL, "session", 0, 1, "[FILE | off]",
	"journal every command and event to FILE, flushed as they happen",
	jr_record
};
const cmd_entry cmd_replay_entry = {
	"replay", NULL, "session", 1, 1, "FILE",
	"play a journal back from its start and check every event comes again",
	jr_replay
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
	return ctx->runs != NULL ? ctx->runs->n + ctx->runs->pending : 0;
}

static double
jr_sim_t(const cmd_ctx *ctx)
{
	as_sample smp;

	if (ctx->sim == NULL)
		return 0.0;
	as_sim_sample(ctx->sim, &smp);
	return smp.t;
}

/* One line, flushed; a failure is kept for `record' to report. */
static void
jr_line(journal *j, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void
jr_line(journal *j, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	if (vfprintf(j->fp, fmt, ap) < 0 || fflush(j->fp) != 0)
		j->write_failed = 1;
	va_end(ap);
}

/* An argument as the tokenizer reads it back: quoted when it holds a
 * blank, ';', '#' or '"', with \" and \\ escaped. */
static void
jr_word(journal *j, const char *w)
{
	if (w[0] != '\0' && strpbrk(w, " \t;#\"\\") == NULL) {
		jr_line(j, "%s", w);
		return;
	}
	jr_line(j, "\"");
	for (; *w; w++)
		jr_line(j, "%s%c", (*w == '"' || *w == '\\') ? "\\" : "", *w);
	jr_line(j, "\"");
}

/* The events the current simulation logged since the last call, each
 * to fn: a fresh simulation from its first event (a restored one is
 * marked by journal_restored). */
typedef void (*jr_event_fn)(cmd_ctx *ctx, void *ud, const as_event *e);

static void
jr_each_event(cmd_ctx *ctx, journal *j, jr_event_fn fn, void *ud)
{
	int n;

	if (ctx->sim == NULL)
		return;
	if (ctx->sim != j->sim) {
		j->sim = ctx->sim;
		j->events_written = 0;
	}
	n = as_sim_event_count(ctx->sim);
	for (; j->events_written < n; j->events_written++)
		fn(ctx, ud, as_sim_event_at(ctx->sim, j->events_written));
}

static void
jr_write_event(cmd_ctx *ctx, void *ud, const as_event *e)
{
	journal *j = ud;

	jr_line(j, "event\t%.3f\t%d\t%.17g\t%s\t%s\n",
	        wall_now() - j->wall0, jr_start_number(ctx), e->t,
	        as_event_name(e->kind), e->text);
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
	j->sim = ctx->sim;
	j->events_written = ctx->events_shown;
}

void
journal_command(cmd_ctx *ctx, int argc, char **argv)
{
	journal *j = ctx->journal;

	if (j == NULL || j->fp == NULL)
		return;
	jr_events(ctx);   /* what the dashboard's keys did in between */
	jr_line(j, "cmd\t%.3f\t%d\t%.17g\t", wall_now() - j->wall0,
	        jr_start_number(ctx), jr_sim_t(ctx));
	for (int i = 0; i < argc; i++) {
		if (i > 0)
			jr_line(j, " ");
		jr_word(j, argv[i]);
	}
	jr_line(j, "\n");
	j->cmd_open = 1;
}

void
journal_after(cmd_ctx *ctx, int status)
{
	journal *j = ctx->journal;

	if (j == NULL || j->fp == NULL || !j->cmd_open)
		return;
	j->cmd_open = 0;
	jr_events(ctx);
	jr_line(j, "status\t%.3f\t%s\n", wall_now() - j->wall0,
	        status == CMD_OK ? "ok" : status == CMD_FAIL ? "fail" : "error");
}

void
journal_close(cmd_ctx *ctx)
{
	journal *j = ctx->journal;

	if (j == NULL)
		return;
	if (j->fp != NULL)
		fclose(j->fp);
	free(j);
	ctx->journal = NULL;
}

static int
jr_record(cmd_ctx *ctx, int argc, char **argv)
{
	journal *j = ctx->journal;
	char snap_path[600], err[700];
	session_snap s;

	if (argc == 1) {
		if (j == NULL)
			ctx_printf(ctx, "not recording ('record FILE' starts)\n");
		else
			ctx_printf(ctx, "recording to %s%s\n", j->path,
			           j->write_failed ? " (a line could not be "
			           "written)" : "");
		return CMD_OK;
	}
	if (strcmp(argv[1], "off") == 0) {
		int failed = j != NULL && j->write_failed;
		char path[512];

		if (j == NULL)
			return ctx_error(ctx, "record off: not recording");
		snprintf(path, sizeof path, "%s", j->path);
		journal_close(ctx);
		if (failed)
			return ctx_error(ctx, "record off: %s: lines were lost "
			                 "(disk full?)", path);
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
	snprintf(j->path, sizeof j->path, "%s", argv[1]);
	j->wall0 = wall_now();
	j->sim = ctx->sim;
	j->events_written = ctx->sim != NULL ? as_sim_event_count(ctx->sim) : 0;
	ctx->journal = j;
	jr_line(j, "%s\n", JOURNAL_MAGIC);
	jr_line(j, "session\t%s\n", snap_path);
	if (j->write_failed) {
		journal_close(ctx);
		return ctx_error(ctx, "record: %s: cannot write", argv[1]);
	}
	ctx_info(ctx, "recording to %s (the session at this point in %s)\n",
	         argv[1], snap_path);
	return CMD_OK;
}

/* Replay: the journal's lines, and where the check stands. */
typedef struct replay {
	FILE *fp;
	const char *path;
	long line;
	char *buf;                /* the current line, without its newline */
	size_t cap;
	journal cursor;           /* which replayed events were compared */
	int mismatch;             /* a difference was reported */
	long events, commands;
} replay;

/* The next line into r->buf; 0 at the end. */
static int
rp_next(replay *r)
{
	ssize_t n = getline(&r->buf, &r->cap, r->fp);

	if (n < 0)
		return 0;
	r->line++;
	if (n > 0 && r->buf[n - 1] == '\n')
		r->buf[--n] = '\0';
	return 1;
}

/* Field k (0-based, tab-separated) of line, or NULL; the last field
 * takes the rest of the line. */
static const char *
rp_field(const char *line, int k, char *out, size_t len, int last)
{
	const char *p = line, *e;

	for (int i = 0; i < k; i++) {
		if ((p = strchr(p, '\t')) == NULL)
			return NULL;
		p++;
	}
	e = last ? p + strlen(p) : strchr(p, '\t');
	if (e == NULL)
		e = p + strlen(p);
	snprintf(out, len, "%.*s", (int)(e - p), p);
	return out;
}

/* One replayed event against the journal's next event line. */
static void
rp_compare(cmd_ctx *ctx, void *ud, const as_event *e)
{
	replay *r = ud;
	char want[400], got[400], t[64], kind[64], text[200];

	if (r->mismatch)
		return;
	snprintf(got, sizeof got, "%.17g %s %s", e->t, as_event_name(e->kind),
	         e->text);
	if (!rp_next(r) || strncmp(r->buf, "event\t", 6) != 0 ||
	    !rp_field(r->buf, 3, t, sizeof t, 0) ||
	    !rp_field(r->buf, 4, kind, sizeof kind, 0) ||
	    !rp_field(r->buf, 5, text, sizeof text, 1)) {
		ctx_error(ctx, "replay: %s:%ld: the replay logged '%s' where the "
		          "journal has %s", r->path, r->line, got,
		          r->buf != NULL && r->buf[0] ? r->buf : "no more events");
		r->mismatch = 1;
		return;
	}
	snprintf(want, sizeof want, "%s %s %s", t, kind, text);
	if (strcmp(want, got) != 0) {
		ctx_error(ctx, "replay: %s:%ld: event differs: recorded '%s', "
		          "replayed '%s'", r->path, r->line, want, got);
		r->mismatch = 1;
		return;
	}
	r->events++;
}

/* Commands a replay does not run again: the journal's own, and the
 * interactive dashboard. */
static int
rp_skipped(const char *cmdline)
{
	static const char *const skip[] = { "record", "replay", "watch",
	                                    "quit", "exit", NULL };

	for (int i = 0; skip[i] != NULL; i++) {
		size_t n = strlen(skip[i]);

		if (strncmp(cmdline, skip[i], n) == 0 &&
		    (cmdline[n] == '\0' || cmdline[n] == ' '))
			return 1;
	}
	return 0;
}

/* The session file named by the journal, beside the journal when the
 * recorded path is relative and not found from here. */
static int
rp_session(cmd_ctx *ctx, replay *r, const char *named)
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
	r->cursor.sim = ctx->sim;
	r->cursor.events_written = ctx->events_shown;
	return CMD_OK;
}

static int
jr_replay(cmd_ctx *ctx, int argc, char **argv)
{
	replay r;
	char sess[600], cmdline[4096], status[16];
	const char *old_source = ctx->source;
	long old_line = ctx->line;
	int st = CMD_OK, want_st = -1, got_st = CMD_OK;

	(void)argc;
	if (ctx->journal != NULL)
		return ctx_error(ctx, "replay: recording to %s; 'record off' "
		                 "first", ctx->journal->path);
	memset(&r, 0, sizeof r);
	r.path = argv[1];
	if ((r.fp = fopen(r.path, "r")) == NULL)
		return ctx_error(ctx, "replay: %s: %s", r.path, strerror(errno));
	if (!rp_next(&r) || strcmp(r.buf, JOURNAL_MAGIC) != 0) {
		st = ctx_error(ctx, "replay: %s: not an airstart journal (no '%s' "
		               "line)", r.path, JOURNAL_MAGIC);
		goto out;
	}
	if (!rp_next(&r) || !rp_field(r.buf, 1, sess, sizeof sess, 1) ||
	    strncmp(r.buf, "session\t", 8) != 0) {
		st = ctx_error(ctx, "replay: %s:%ld: no session line", r.path,
		               r.line);
		goto out;
	}
	if ((st = rp_session(ctx, &r, sess)) != CMD_OK)
		goto out;
	/* the cursor stands in for a journal while the commands run, so a
	 * `restore' among them moves it as it moved the recording's */
	ctx->journal = &r.cursor;
	while (!r.mismatch && rp_next(&r)) {
		if (strncmp(r.buf, "status\t", 7) == 0 && want_st < 0) {
			rp_field(r.buf, 2, status, sizeof status, 1);
			const char *gs = got_st == CMD_OK ? "ok" :
			                 got_st == CMD_FAIL ? "fail" : "error";
			if (strcmp(status, gs) != 0) {
				st = ctx_error(ctx, "replay: %s:%ld: the command "
				               "ended '%s', recorded '%s'", r.path,
				               r.line, gs, status);
				r.mismatch = 1;
			}
			want_st = 0;
			continue;
		}
		if (strncmp(r.buf, "event\t", 6) == 0) {
			/* an event the replay did not log (yet) */
			st = ctx_error(ctx, "replay: %s:%ld: the journal has '%s' "
			               "but the replay logged nothing there",
			               r.path, r.line, r.buf + 6);
			r.mismatch = 1;
			break;
		}
		if (strncmp(r.buf, "cmd\t", 4) != 0 ||
		    !rp_field(r.buf, 4, cmdline, sizeof cmdline, 1)) {
			st = ctx_error(ctx, "replay: %s:%ld: not a journal line: "
			               "'%.60s'", r.path, r.line, r.buf);
			break;
		}
		want_st = -1;
		got_st = CMD_OK;
		if (rp_skipped(cmdline))
			continue;
		r.commands++;
		ctx->source = r.path;
		ctx->line = r.line;
		got_st = script_run_line(ctx, cmdline, strlen(cmdline));
		ctx->source = old_source;
		ctx->line = old_line;
		/* the events it caused, each against the journal's */
		jr_each_event(ctx, &r.cursor, rp_compare, &r);
		if (r.mismatch)
			st = CMD_ERROR;
	}
	if (!r.mismatch && st == CMD_OK)
		ctx_info(ctx, "replay %s: %ld commands, %ld events, every one "
		         "as recorded\n", r.path, r.commands, r.events);
out:
	ctx->journal = NULL;
	ctx->source = old_source;
	ctx->line = old_line;
	free(r.buf);
	fclose(r.fp);
	return st;
}
