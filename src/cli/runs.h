/*
 * runs.h - the starts of this session, one record each, so that an
 * instructor can compare trainees' or modes' starts one after another.
 */
#ifndef AS_CLI_RUNS_H
#define AS_CLI_RUNS_H

#include "cli/ctx.h"

typedef struct run_record {
	int number;              /* 1, 2, ... in this session */
	char scenario[64];
	char mode[24];           /* control.mode at the start button */
	double bottle_start_bar, bottle_end_bar;
	double air_used_kg;
	double t_fuel_on_s;      /* NAN: never reached */
	char outcome[16];        /* success, failure, unfinished */
	char reason[160];
} run_record;

typedef struct runs_list {
	int n, cap;
	run_record *r;
	int pending;             /* ctx->sim is a start not yet recorded */
	char mode[24];           /* its mode */
} runs_list;

void runs_free(runs_list *rl);
/* A deep copy (a snapshot's); NULL for NULL or out of memory. */
runs_list *runs_dup(const runs_list *rl);
/* The start button was pressed on ctx->sim.  An earlier start still
 * pending is recorded as unfinished first.  Out of memory is ignored: the
 * list is a convenience, never a reason for a command to fail. */
void runs_begin(cmd_ctx *ctx);
/* Record ctx->sim when its start has reached an outcome. */
void runs_check(cmd_ctx *ctx);
/* Record a pending start as unfinished (before `reset' drops it). */
void runs_abandon(cmd_ctx *ctx);

#endif
