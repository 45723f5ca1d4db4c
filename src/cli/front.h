/*
 * front.h - the operations a front end lends the command language: the
 * live dashboard, its replay of a journal, a trainee's panel joined to a
 * shared session.  src/cli never names the dashboard (src/tui): main.c
 * hands a table of these in (ctx->front) when it builds the context, so
 * the command language, its unit tests and the fuzz targets link without
 * curses.  Each operation's contract is the one the dashboard states
 * (tui/dash.h, tui/dash_remote.h).
 */
#ifndef AS_CLI_FRONT_H
#define AS_CLI_FRONT_H

#include <stddef.h>

struct cmd_ctx;

typedef struct cmd_front {
	/* the dashboard on ctx's simulation (nmodes 0) or on a compare of
	 * nmodes controller modes; 0, or -1 with the reason in err */
	int (*dashboard)(struct cmd_ctx *ctx, char *const *modes, int nmodes,
	                 int no_faults, char *err, size_t errlen);
	/* watch --replay: the journal file played back at speed; 0 (the
	 * outcome in err), 1 not opened, 2 a difference (in err), -1 no
	 * terminal (the reason in err) */
	int (*replay)(struct cmd_ctx *ctx, const char *file, double speed,
	              char *err, size_t errlen);
	/* `join': this terminal a trainee's panel of the session at path;
	 * 0 (msg: what to say on leaving), or the nonzero exit status of how
	 * it ended (share_join_status) with the reason in msg */
	int (*join)(const char *path, char *msg, size_t msglen);
} cmd_front;

#endif
