/*
 * cmd-journal.h - what the journal's recording (cmd-journal-record.c),
 * its line writing (cmd-journal-write.c), its reading
 * (cmd-journal-read.c) and its replay (cmd-journal-replay.c) share:
 * the format, the replay's state and the helpers each side calls.
 *
 * A journal is a text file, one record a line, fields separated by tabs:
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
 */
#ifndef AS_CLI_CMD_JOURNAL_H
#define AS_CLI_CMD_JOURNAL_H

#include <stddef.h>

#include "cli/cmd.h"
#include "cli/journal.h"

#define JOURNAL_MAGIC "# airstart journal 2"
#define JOURNAL_MAGIC_V1 "# airstart journal 1"

/* Writing (cmd-journal-write.c). */
void jr_line(journal *j, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void jr_word(journal *j, const char *w);
void jr_escape(const char *in, char *out, size_t len);
typedef void (*jr_event_fn)(cmd_ctx *ctx, void *ud, const as_event *e);
void jr_each_event(cmd_ctx *ctx, journal *j, jr_event_fn fn, void *ud);
int jr_skipped_entry(const cmd_entry *ce);
const char *jr_kind_name(const as_event *e);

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


/* Reading (cmd-journal-read.c). */
int rp_load(journal_replay *r, FILE *fp);
void rp_free(journal_replay *r);
int rp_next(journal_replay *r);
/* Field k (0-based, tab-separated) of line into out, the last field the
 * rest of the line; NULL when there is none or it does not fit in len. */
const char *rp_field(const char *line, int k, char *out, size_t len, int last);
const char *rp_shown(const char *line, char *out, size_t len);
int rp_first_word(const char *line, char *word, size_t len);
int rp_fail(cmd_ctx *ctx, journal_replay *r, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
int rp_command(cmd_ctx *ctx, journal_replay *r, char *cmdline, size_t len,
               int *by);

#endif
