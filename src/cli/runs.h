/*
 * runs.h - the starts of this session, one record each, so that an
 * instructor can compare trainees' or modes' starts one after another.
 */
#ifndef AS_CLI_RUNS_H
#define AS_CLI_RUNS_H

#include "cli/ctx.h"

#define RUN_EVENTS_MAX 96       /* events a record keeps (the first) */

/* One start, for `runs' and the debrief.  Plain data with no pointers, so
 * a snapshot copies and saves it as it is: its events and alarms are
 * runs in the list's two pools, found by index (a start's dozen events
 * take 3 KB there, where an inline array for the most a record keeps took
 * 26 KB a start, each of its pages faulted in as the record was cleared:
 * 60 us of a 1 ms start). */
typedef struct run_record {
	int number;              /* 1, 2, ... in this session */
	char scenario[64];
	char mode[24];           /* control.mode at the start button */
	double bottle_start_bar, bottle_end_bar;
	double air_used_kg;
	double t_fuel_on_s;      /* NAN: never reached */
	char outcome[16];        /* success, failure, unfinished */
	char reason[160];
	/* the debrief's: every metric, the settings that differed from the
	 * scenario as loaded, the faults prepared, the events and alarms
	 * (kept up to date while the start is the current one, so
	 * acknowledgements after the outcome are in) */
	as_metrics m;
	double score;            /* the exercise's score once this start
	                            ended; NAN: no exercise scored */
	char settings[1024];
	char faults[256];
	int ev0, n_events;       /* runs_list.ev[ev0 ...], at most
	                            RUN_EVENTS_MAX */
	int events_total;        /* the start's events, kept or not */
	int al0, n_alarms;       /* runs_list.al[al0 ...] */
} run_record;

typedef struct runs_list {
	int n, cap;
	run_record *r;
	int nev, cap_ev;         /* the records' events, each record's in a */
	as_event *ev;            /* run, in the records' order */
	int nal, cap_al;         /* their alarms, the same way */
	as_alarm_info *al;
	int pending;             /* ctx->sim is a start not yet recorded */
	char mode[24];           /* its mode */
	const void *last_sim;    /* the simulation of r[n - 1], compared only,
	                            while it is the current one; NULL: gone */
} runs_list;

/* Event i (0 .. r->n_events - 1) and alarm i of record r of rl. */
const as_event *runs_event(const runs_list *rl, const run_record *r, int i);
const as_alarm_info *runs_alarm(const runs_list *rl, const run_record *r,
                                int i);
/* 0 when every record's events and alarms lie in rl's pools, in order and
 * within the most a record keeps (a snapshot read back is checked so);
 * else -1 with what is wrong. */
int runs_valid(const runs_list *rl, char *err, size_t errlen);
void runs_free(runs_list *rl);
/* A deep copy (a snapshot's); NULL for NULL or out of memory. */
runs_list *runs_dup(const runs_list *rl);
/* The start button was pressed on ctx->sim.  An earlier start still
 * pending is recorded as unfinished first.  Out of memory is ignored: the
 * list is a convenience, never a reason for a command to fail. */
void runs_begin(cmd_ctx *ctx);
/* Record ctx->sim when its start has reached an outcome. */
void runs_check(cmd_ctx *ctx);
/* Record a pending start before its simulation goes (`reset', the next
 * start or blow-through): unfinished, or with its outcome when it had one
 * and its release valve was still closing. */
void runs_abandon(cmd_ctx *ctx);

#endif
