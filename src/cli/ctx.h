/*
 * ctx.h - the command context: everything one command needs to run, and the
 * one place that decides where its output and errors go.
 *
 * It is three parts: the session (session.h), the one value a snapshot
 * copies; the output channel (outchan.h); and the front end's attachments
 * (trace, interrupt, journal, snapshot store, plots, share, input, sandbox)
 * that a copy of the session never carries.
 *
 * A script, the REPL, the dashboard or a socket each fill a cmd_ctx their
 * way; commands only ever see the context, so the command
 * language runs on any channel.  Nothing here is global: two contexts can
 * live side by side.
 */
#ifndef AS_CLI_CTX_H
#define AS_CLI_CTX_H

#include <signal.h>
#include <stdio.h>
#include "airstart/scenario.h"
#include "airstart/sim.h"
#include "cli/exercise.h"
#include "cli/outchan.h"
#include "cli/session.h"

/* Result of a command, and exit status of a script: the worst one wins. */
enum cmd_status {
	CMD_OK = 0,     /* done, every expectation held */
	CMD_FAIL = 1,   /* an `expect' did not hold */
	CMD_ERROR = 2   /* usage or input error, or the command failed */
};

/* What a script does after a command that did not return CMD_OK. */
enum ctx_onerror {
	CTX_ONERROR_STOP = 0,  /* stop at the first failure (default) */
	CTX_ONERROR_CONTINUE   /* keep going (-k) */
};

/* An open trace file (cmd-trace.c); applies to the current and next starts.
 * Its rows go to a temporary beside the file (files.h), renamed over it
 * when the trace closes, so the old file stays until then. */
struct as_file_out;
typedef struct ctx_trace {
	FILE *fp;               /* NULL: tracing off; else file's stream */
	struct as_file_out *file; /* the writer */
	char path[512];
	char origin[512];       /* the script of the `trace' line ("": typed) */
	long origin_line;       /* and its line, for an error at the end */
	double dt;              /* s between rows */
	int write_failed;       /* a row could not be written */
	int write_errno;        /* why, for the message */
} ctx_trace;

/* The fence the fuzz targets (fuzz/) run the command language in, so that
 * random input can neither touch the file system, wait on a terminal, a
 * socket or stdin, nor keep the engine busy: with `on', cmd_execute refuses
 * the commands that would (cmd-sandbox.c); every start stops, as at a
 * Ctrl-C, once the session has had `samples_left' samples of simulated time
 * (one per PLOT_REC_DT, counted by the trace slot in cmd-trace.c); and
 * after `sims_left' fresh simulations (each may search the least starting
 * pressure: a dozen whole starts) cmd_fresh_sim makes no more. */
typedef struct ctx_sandbox {
	int on;
	long samples_left;
	int sims_left;
} ctx_sandbox;

typedef struct cmd_ctx {
	cmd_session ses;        /* the session: one value, which snapshots,
	                           backtrack points and restores copy whole
	                           (session.h) */
	out_chan io;            /* where output and errors go (outchan.h) */

	int onerror;            /* enum ctx_onerror */
	int depth;              /* nesting of `source' */
	int unwind;             /* a `source' too deep: every script of the
	                           chain stops, -k or not */
	const char *script_dir; /* folder of the script being run, which
	                           its relative `source' paths start from;
	                           NULL: the working directory */
	int quit;               /* `quit' was run: stop reading everything */
	int status;             /* worst enum cmd_status so far */

	ctx_trace trace;

	as_interrupt_flag *interrupt; /* set by SIGINT, or own_interrupt */
	as_interrupt_flag own_interrupt; /* without a SIGINT handler (a
	                            script file): set only by a failed trace
	                            row, which must stop the run too */
	int frozen;             /* `freeze': the dashboard's clock stands
	                           until `run' (or its p key) */
	struct journal *journal; /* `record' (cmd-journal-record.c); NULL: off */
	struct snap_store *snaps; /* snapshots and backtrack points
	                            (snapshot.c); NULL until the first */
	struct lineinput *input; /* the prompt's reader, whose history the
	                            dashboard's `:' line shares; not owned;
	                            NULL: no prompt */
	int origin;             /* who gave the command running: 0 the
	                           instructor (this terminal, its script or
	                           dashboard), N trainee N joined through
	                           `share' (share_run_line); the journal
	                           writes it on each command line */
	int trainee_view;       /* `view trainee': the exercise's prepared
	                           faults hidden until they act */
	struct share_server *share; /* `share': the socket trainees join
	                            (share.c); NULL: not shared */
	struct plot_store *plots; /* what `plot' draws (plot-store.c);
	                            NULL until a sample or result is kept */
	struct report_keep *report; /* what report --html alone needs of the
	                            studies: the last compare's designs, the
	                            last ensemble (report-html-keep.c) */
	ctx_sandbox sandbox;    /* the fuzz targets' fence; off (zero) in
	                           every front end */
	const struct cmd_front *front; /* the dashboard's operations
	                            (cli/front.h), handed in by main.c;
	                            NULL: none (tests, fuzz targets) */
} cmd_ctx;

/* Take ownership of sc (not NULL). */
void ctx_init(cmd_ctx *ctx, as_scenario *sc, FILE *out, FILE *err);
/* Free the session and close the trace file and the attachments. */
void ctx_free(cmd_ctx *ctx);

/* Command output. */
void ctx_printf(cmd_ctx *ctx, const char *fmt, ...) CTX_PRINTFLIKE(2, 3);
/* Progress output, suppressed by -q. */
void ctx_info(cmd_ctx *ctx, const char *fmt, ...) CTX_PRINTFLIKE(2, 3);
/* An error: `FILE:LINE: msg' in a script, `error: msg' at a terminal.
 * Returns CMD_ERROR so a command can `return ctx_error(...)'. */
int ctx_error(cmd_ctx *ctx, const char *fmt, ...) CTX_PRINTFLIKE(2, 3);
/* The same path for a failed expectation; returns CMD_FAIL. */
int ctx_fail(cmd_ctx *ctx, const char *fmt, ...) CTX_PRINTFLIKE(2, 3);

/* Make sim the current start (NULL allowed), freeing the previous one and
 * attaching the trace file if one is open. */
void ctx_set_sim(cmd_ctx *ctx, as_sim *sim);
/* Hang the front end's attachments (trace, the exercise's sink, interrupt,
 * backtrack checkpoint) on the session's simulation, if any; the exercise's
 * feed begins afresh.  ctx_set_sim and a restore call it. */
void ctx_hang_sim(cmd_ctx *ctx);
/* Replace the scenario (sc not NULL); the running start keeps its copy. */
void ctx_set_scenario(cmd_ctx *ctx, as_scenario *sc);
/* Remember the current scenario as the loaded one `reset' returns to. */
void ctx_set_loaded(cmd_ctx *ctx);

/* "c26-33l9 onoff READY 0.0s> " */
void ctx_prompt(const cmd_ctx *ctx, char *buf, size_t len);

/* Trace file hooks, implemented in cmd-trace.c. */
void trace_attach(cmd_ctx *ctx, as_sim *sim);
/* Close the trace file; CMD_ERROR (reported) when rows were lost. */
int trace_close(cmd_ctx *ctx);
/* After a run in which a trace row failed: the error with the trace
 * path and where the run stopped; the trace is off. */
int trace_failed(cmd_ctx *ctx);

#endif
