/*
 * journal.h - `record FILE': the session's journal, every command with its
 * wall and simulated time and every event the engine logged, appended and
 * flushed as it happens (a crash loses nothing written), and `replay FILE'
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
	int write_failed;
	int cmd_open;             /* a cmd line awaits its status line */
} journal;

/* Before and after each command (cmd_execute): the command line, then the
 * events it caused and its status.  No-ops when not recording. */
void journal_command(cmd_ctx *ctx, int argc, char **argv);
void journal_after(cmd_ctx *ctx, int status);
/* After a restore: the restored simulation's log so far is not new. */
void journal_restored(cmd_ctx *ctx);
/* Close the journal (ctx_free). */
void journal_close(cmd_ctx *ctx);

#endif
