/*
 * cmd-journal.c - the session journal (`record') and its playback
 * (`replay').  A journal is a text file, one record a line, fields
 * separated by tabs:
 *
 *   # airstart journal 2                       (first line)
 *   session  FILE.snap                         the session at `record'
 *   cmd      WALL_S  START  SIM_T  BY  COMMAND before the command runs
 *   event    WALL_S  START  SIM_T  KIND  TEXT  each event the engine logs
 *   status   WALL_S  ok|fail|error             after the command
 *   dir      FOLDER                            relative paths of the
 *                                              commands after it start
 *                                              from FOLDER ("": the
 *                                              working directory)
 *
 * WALL_S counts seconds of the wall clock from `record'; SIM_T is the
 * simulated time, written with 17 digits so that replay compares the very
 * doubles.  BY is who gave the command: `instructor' (this terminal, its
 * scripts and dashboard) or `trainee N' (joined through `share'); a
 * replay runs a trainee's command in the trainee's view, as it ran.  A
 * TEXT's tab, newline and backslash are written \t, \n and \\, so a
 * line is one record whatever an event says.  Version 1 journals (no BY)
 * replay as the instructor's.  Each line is flushed as written.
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
 * T' lines, one a frame.  The replay runs one command at a time
 * (journal_replay_step), so the dashboard can pace a playback of the very
 * commands the batch `replay' runs.
 */
#include "cli/journal.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "airstart/files.h"
#include "cli/cmd.h"
#include "cli/runs.h"
#include "cli/script.h"
#include "cli/snapshot.h"

#define JOURNAL_MAGIC "# airstart journal 2"
#define JOURNAL_MAGIC_V1 "# airstart journal 1"

static int jr_record(cmd_ctx *, int, char **);
static int jr_replay(cmd_ctx *, int, char **);
static int jr_skipped_entry(const cmd_entry *ce);
static const char *rp_shown(const char *line, char *out, size_t len);

const cmd_entry cmd_record_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"record", NULL, "session", 0, 1, "[FILE | off]",
	"journal every command and event to FILE, flushed as they happen",
	jr_record,
	NULL, NULL
};
const cmd_entry cmd_replay_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"replay", NULL, "session", 1, 1, "FILE",
	"play a journal back from its start and check every event comes again",
	jr_replay,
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

	if (ctx->ses.sim == NULL)
		return 0.0;
	as_sim_sample(ctx->ses.sim, &smp);
	return smp.t;
}

/* A write failed: the file is cut back to the end of its last whole
 * command (a full disk took part of this line, and a command without
 * all its events would read as a difference), and nothing more is
 * written. */
static void
jr_lost(journal *j, int e)
{
	j->write_failed = 1;
	j->write_errno = e;
	j->plen = 0;
	/* fails (EINVAL) only on a FIFO or a device: nothing to cut back */
	int cut = ftruncate(fileno(j->fp), (off_t)j->commit_end);
	(void)cut;
}

/* The pending line to the file in one write (the stream is unbuffered),
 * flushed; its end is the new place to cut back to. */
static void
jr_flush_line(journal *j)
{
	if (fwrite(j->pend, 1, j->plen, j->fp) != j->plen ||
	    fflush(j->fp) != 0) {
		jr_lost(j, errno ? errno : EIO);
		return;
	}
	j->good_end += (long long)j->plen;
	j->plen = 0;
}

/* A piece of a line; the line goes to the file whole at its newline.  A
 * failure is kept for `record' to report. */
static void
jr_line(journal *j, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void
jr_line(journal *j, const char *fmt, ...)
{
	va_list ap;
	int n;

	if (j->write_failed)
		return;
	va_start(ap, fmt);
	n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (n < 0 || j->plen + (size_t)n + 1 > j->pcap) {
		size_t cap = j->pcap ? j->pcap : 256;
		char *nb;

		while (n >= 0 && j->plen + (size_t)n + 1 > cap)
			cap *= 2;
		if (n < 0 || (nb = realloc(j->pend, cap)) == NULL) {
			jr_lost(j, n < 0 ? EINVAL : ENOMEM);
			return;
		}
		j->pend = nb;
		j->pcap = cap;
	}
	va_start(ap, fmt);
	vsnprintf(j->pend + j->plen, j->pcap - j->plen, fmt, ap);
	va_end(ap);
	j->plen += (size_t)n;
	if (j->plen > 0 && j->pend[j->plen - 1] == '\n')
		jr_flush_line(j);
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

	if (ctx->ses.sim == NULL)
		return;
	if (ctx->ses.sim != j->sim) {
		j->sim = ctx->ses.sim;
		j->events_written = 0;
	}
	n = as_sim_event_count(ctx->ses.sim);
	for (; j->events_written < n; j->events_written++)
		fn(ctx, ud, as_sim_event_at(ctx->ses.sim, j->events_written));
}

/* An event's text as one field: tab, newline, CR and backslash
 * escaped (\t \n \r \\); out holds at least 2 * strlen + 1. */
static void
jr_escape(const char *in, char *out, size_t len)
{
	size_t o = 0;

	for (; *in != '\0' && o + 3 < len; in++) {
		char c = *in == '\t' ? 't' : *in == '\n' ? 'n' :
		         *in == '\r' ? 'r' : *in == '\\' ? '\\' : 0;

		if (c != 0) {
			out[o++] = '\\';
			out[o++] = c;
		} else {
			out[o++] = *in;
		}
	}
	out[o] = '\0';
}

static void
jr_write_event(cmd_ctx *ctx, void *ud, const as_event *e)
{
	journal *j = ud;
	char text[2 * sizeof e->text + 1];

	jr_escape(e->text, text, sizeof text);
	jr_line(j, "event\t%.3f\t%d\t%.17g\t%s\t%s\n",
	        wall_now() - j->wall0, jr_start_number(ctx), e->t,
	        as_event_name(e->kind), text);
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

/* Replay: the journal's lines (all read at the start, so the pacing of
 * a replay in the dashboard can look ahead to the next command's time),
 * and where the check stands. */
struct journal_replay {
	char path[512];
	char **lines;             /* without their newlines */
	long nlines;
	long pos;                 /* the next line to read, 0-based */
	long line;                /* 1-based number of r->buf */
	const char *buf;          /* the current line; NULL past the end */
	journal cursor;           /* which replayed events were compared */
	int want_st;              /* -1: the next status line is the last
	                             command's */
	int got_st;               /* that command's status */
	int mismatch;             /* a difference was found */
	int done;                 /* the end, or a difference */
	long events, commands;
	char last[256];           /* the last command run */
	char result[700];         /* the outcome, once done */
	int version;              /* 1: no BY field; 2 */
	char dir[1024];           /* the last dir line's folder; "" none */
	const char *old_source;
	long old_line;
};

/* The next line into r->buf; 0 at the end. */
static int
rp_next(journal_replay *r)
{
	if (r->pos >= r->nlines) {
		r->buf = NULL;
		return 0;
	}
	r->buf = r->lines[r->pos++];
	r->line = r->pos;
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

/* The first difference: kept as the replay's result and reported. */
static int
rp_fail(cmd_ctx *ctx, journal_replay *r, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static int
rp_fail(cmd_ctx *ctx, journal_replay *r, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(r->result, sizeof r->result, fmt, ap);
	va_end(ap);
	r->mismatch = 1;
	r->done = 1;
	return ctx_error(ctx, "%s", r->result);
}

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
	snprintf(got, sizeof got, "%.17g %s %s", e->t, as_event_name(e->kind),
	         esc);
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

/* Commands a replay does not run again: the journal's own, the
 * interactive dashboard (whose clock and keys are journaled as commands
 * of their own), leaving, and the trainees' socket (whose commands are
 * journaled as theirs). */
static int
jr_skipped_entry(const cmd_entry *ce)
{
	return ce == &cmd_record_entry || ce == &cmd_replay_entry ||
	       ce == &cmd_watch_entry || ce == &cmd_quit_entry ||
	       ce == &cmd_share_entry || ce == &cmd_join_entry;
}

/* A journal line for a message: its tabs as spaces, at most len - 1
 * bytes. */
static const char *
rp_shown(const char *line, char *out, size_t len)
{
	size_t i;

	for (i = 0; line[i] != '\0' && i + 1 < len; i++)
		out[i] = line[i] == '\t' ? ' ' : line[i];
	out[i] = '\0';
	return out;
}

/*
 * The first word of a command line as script_run_line reads it (blanks
 * are spaces and tabs; a quoted run with \" and \\ its only escapes)
 * into word; 0, or -1 when the line holds more than one command (a `;'
 * or `#' outside quotes), which a journal never writes: such a line could
 * hide a `record' after a `;'.
 */
static int
rp_first_word(const char *line, char *word, size_t len)
{
	size_t o = 0;
	int quoted = 0, words = 0, inword = 0;

	for (const char *p = line; *p != '\0'; p++) {
		if (!quoted && (*p == ';' || *p == '#'))
			return -1;
		if (!quoted && (*p == ' ' || *p == '\t')) {
			words += inword;
			inword = 0;
			continue;
		}
		inword = 1;
		if (*p == '"') {
			quoted = !quoted;
			continue;
		}
		if (quoted && *p == '\\' && (p[1] == '"' || p[1] == '\\'))
			p++;
		if (words == 0 && o + 1 < len)
			word[o++] = *p;
	}
	word[o] = '\0';
	return 0;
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

static void
rp_free(journal_replay *r)
{
	for (long i = 0; i < r->nlines; i++)
		free(r->lines[i]);
	free(r->lines);
	free(r);
}

/* Every line of the file; -1 (errno set) when it cannot be read. */
static int
rp_load(journal_replay *r, FILE *fp)
{
	char *buf = NULL;
	size_t cap = 0, room = 0;
	ssize_t n;

	while ((n = getline(&buf, &cap, fp)) >= 0) {
		if (n > 0 && buf[n - 1] == '\n')
			buf[--n] = '\0';
		if ((size_t)r->nlines == room) {
			char **more;

			room = room ? 2 * room : 256;
			if ((more = realloc(r->lines, room * sizeof *more)) == NULL)
				break;
			r->lines = more;
		}
		if ((r->lines[r->nlines] = strdup(buf)) == NULL)
			break;
		r->nlines++;
	}
	free(buf);
	if (ferror(fp) || !feof(fp)) {
		if (errno == 0)
			errno = ENOMEM;
		return -1;
	}
	return 0;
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

/* The simulated time of the cmd line at or after line index i, and that
 * index; -1 when there is none. */
static long
rp_cmd_at(const journal_replay *r, long i, double *t)
{
	char f[64];

	for (; i < r->nlines; i++)
		if (strncmp(r->lines[i], "cmd\t", 4) == 0) {
			*t = rp_field(r->lines[i], 3, f, sizeof f, 0) != NULL ?
			     strtod(f, NULL) : 0.0;
			return i;
		}
	return -1;
}

double
journal_replay_next_cost(const journal_replay *r)
{
	double t0, t1;
	long i;

	if (r->done || (i = rp_cmd_at(r, r->pos, &t0)) < 0)
		return 0.0;
	/* the time to the command after it: what this one ran, as recorded
	 * (none for a new start or a restore, whose clock went back) */
	if (rp_cmd_at(r, i + 1, &t1) < 0 || !(t1 > t0))
		return 0.0;
	return t1 - t0;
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
	rp_field(r->buf, 2, status, sizeof status, 1);
	if (strcmp(status, gs) != 0)
		rp_fail(ctx, r, "replay: %s:%ld: the command ended '%s', recorded "
		        "'%s'", r->path, r->line, gs, status);
}

/* A cmd line's command into cmdline and who gave it into *by (0 the
 * instructor, N trainee N); -1 (reported) when it is no cmd line. */
static int
rp_command(cmd_ctx *ctx, journal_replay *r, char *cmdline, size_t len,
           int *by)
{
	char who[32], seen[64];
	int k = r->version >= 2 ? 5 : 4;
	char *end;
	long n;

	*by = 0;
	if (strncmp(r->buf, "cmd\t", 4) != 0 ||
	    !rp_field(r->buf, k, cmdline, len, 1) ||
	    (k == 5 && !rp_field(r->buf, 4, who, sizeof who, 0))) {
		rp_fail(ctx, r, "replay: %s:%ld: not a journal line: '%s'",
		        r->path, r->line, rp_shown(r->buf, seen, sizeof seen));
		return -1;
	}
	if (k == 4 || strcmp(who, "instructor") == 0)
		return 0;
	n = strncmp(who, "trainee ", 8) == 0 ? strtol(who + 8, &end, 10) : 0;
	if (n <= 0 || n > 1000000 || *end != '\0') {
		rp_fail(ctx, r, "replay: %s:%ld: '%s' gave the command: expected "
		        "'instructor' or 'trainee N'", r->path, r->line,
		        rp_shown(who, seen, sizeof seen));
		return -1;
	}
	*by = (int)n;
	return 0;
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

int
journal_replay_step(cmd_ctx *ctx, journal_replay *r)
{
	char cmdline[4096], word[64];
	int by;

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
		if (rp_command(ctx, r, cmdline, sizeof cmdline, &by) != 0)
			break;
		r->want_st = -1;
		r->got_st = CMD_OK;
		if (rp_first_word(cmdline, word, sizeof word) != 0) {
			rp_fail(ctx, r, "replay: %s:%ld: more than one command in a "
			        "journal line: '%.60s'", r->path, r->line, cmdline);
			break;
		}
		if (jr_skipped_entry(cmd_lookup(word)))
			continue;
		r->commands++;
		snprintf(r->last, sizeof r->last, "%.255s", cmdline);
		rp_run(ctx, r, cmdline, by);
		/* the events it caused, each against the journal's */
		jr_each_event(ctx, &r->cursor, rp_compare, r);
		return 1;
	}
	return 0;
}

int
journal_replay_done(const journal_replay *r)
{
	return r->done;
}

int
journal_replay_failed(const journal_replay *r)
{
	return r->mismatch;
}

const char *
journal_replay_result(const journal_replay *r)
{
	return r->result;
}

const char *
journal_replay_last(const journal_replay *r)
{
	return r->last;
}

void
journal_replay_where(const journal_replay *r, long *line, long *nlines,
                     long *events)
{
	*line = r->line;
	*nlines = r->nlines;
	*events = r->events;
}

void
journal_replay_close(cmd_ctx *ctx, journal_replay *r)
{
	if (r == NULL)
		return;
	if (ctx->journal == &r->cursor)
		ctx->journal = NULL;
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
