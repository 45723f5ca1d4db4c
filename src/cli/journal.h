/*
 * journal.h - `record FILE': the session's journal, every command with its
 * wall and simulated time and every event the engine logged, appended and
 * flushed as it happens (a crash loses nothing written), with who gave it
 * (the instructor or a trainee joined through `share'), and `replay FILE'
 * that plays the commands back from the session recorded at its first line
 * and checks that every event comes again, to the bit.
 */
#ifndef AS_CLI_JOURNAL_H
#define AS_CLI_JOURNAL_H

#include <stdio.h>
#include "cli/ctx.h"

typedef struct journal {
	FILE *fp;
	char path[512];
	double wall0;             /* s, monotonic clock at `record' */
	const as_sim *sim;        /* the simulation whose events were written */
	int events_written;       /* of that simulation */
	int write_failed;         /* a line was lost: nothing more is written */
	int write_errno;          /* why */
	int reported;             /* the loss has been said */
	char *pend;               /* the line being built, written whole at
	                             its newline */
	size_t plen, pcap;
	long long good_end;       /* bytes: the end of the last whole line */
	long long commit_end;     /* bytes: the end of the last command's
	                             status line (or of the head), where a
	                             failed write cuts the file back to: a
	                             replay reads whole commands only */
	int cmd_open;             /* a cmd line awaits its status line */
	int level;                /* commands under way (cmd_execute's
	                             nesting) since `record' */
	int hold;                 /* the level of the journaled command
	                             whose own commands (a `source', an
	                             exercise's header) are not written:
	                             it runs them again on replay; 0: none */
	int cursor;               /* a replay's stand-in: never written,
	                             never freed */
	char dir[1024];           /* the script folder written last ("":
	                             none, relative paths from the working
	                             directory) */
	/* a plant's events delivered since the last look (its engines'
	 * and its PMS's, each named: journal_plant_event), owned */
	as_event *pq;
	int npq, capq;
} journal;

/* Before and after each command (cmd_execute): the command line, then the
 * events it caused and its status.  No-ops when not recording. */
void journal_command(cmd_ctx *ctx, int argc, char **argv);
void journal_after(cmd_ctx *ctx, int status);
/* A plant's event, delivered once by the command that made it final
 * (cmd-plant-seq.c, cmd-blackout.c): written at the journal's next look
 * (in a replay, compared) as an event line, its text led by who (the
 * engine's name or PMS), its time on the plant's (or the blackout's)
 * clock.  A plant's engines are made afresh at each press and copied with
 * every command, so the journal cannot follow their logs as it follows
 * the single engine's.  No-op when not recording. */
void journal_plant_event(cmd_ctx *ctx, const char *who, double t, int kind,
                         const char *text);
/* After a restore: the restored simulation's log so far is not new. */
void journal_restored(cmd_ctx *ctx);
/* Close the journal (ctx_free). */
void journal_close(cmd_ctx *ctx);

/*
 * A replay one command at a time, for `replay' and the dashboard's
 * playback (watch --replay), which run the very same commands: pacing
 * only decides when each runs.  open restores the journal's session (NULL
 * with the error reported); step runs the next command and checks its
 * events and the status before it, 1 when it ran one, 0 at the end or at
 * the first difference (done; the result says which, and was reported as
 * `replay' reports it).  next_cost: the simulated time the next command
 * ran in the recording (0 for one that ran none, or made a new start).
 * close gives the session back with the journal cursor taken off.
 */
typedef struct journal_replay journal_replay;

journal_replay *journal_replay_open(cmd_ctx *ctx, const char *path);
int journal_replay_step(cmd_ctx *ctx, journal_replay *r);
double journal_replay_next_cost(const journal_replay *r);
int journal_replay_done(const journal_replay *r);
int journal_replay_failed(const journal_replay *r);
/* "replay FILE: N commands, M events, every one as recorded", or the
 * first difference with its journal line; "" until done. */
const char *journal_replay_result(const journal_replay *r);
/* The command line run last ("" before the first). */
const char *journal_replay_last(const journal_replay *r);
/* The journal line reached, the lines in all, the events matched. */
void journal_replay_where(const journal_replay *r, long *line,
                          long *nlines, long *events);
void journal_replay_close(cmd_ctx *ctx, journal_replay *r);

#endif
