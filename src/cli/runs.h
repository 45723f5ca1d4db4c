/*
 * runs.h - the starts of this session, one record each, so that an
 * instructor can compare trainees' or modes' starts one after another.
 */
#ifndef AS_CLI_RUNS_H
#define AS_CLI_RUNS_H

#include "cli/ctx.h"

#define RUN_EVENTS_MAX 96       /* events a record keeps (the first) */

/* The records a session keeps, the newest: a start beyond them drops the
 * oldest record (its number is not reused; `runs' says how many went).
 * At about 4.5 KB a record with its events, that is 4.5 MB at most, and
 * the cost of a start, a snapshot or a backtrack point does not grow with
 * the lesson's length. */
#define RUNS_KEEP 1000

/* One start, for `runs' and the debrief.  Plain data with no pointers;
 * its events and alarms follow it in its block (runs_event, runs_alarm). */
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
	int ev0, n_events;       /* at most RUN_EVENTS_MAX; ev0: the first's
	                            place in a snapshot file's pool */
	int events_total;        /* the start's events, kept or not */
	int al0, n_alarms;       /* the same for its alarms */
	char engine[16];         /* a plant's engine's name; "": the
	                            session's single engine */
	int attempt;             /* a plant's: its press in the sequence
	                            that made it (1, 2, ...); 0 none said */
} run_record;

/* The records, each in a block of its own, RUN_CHUNK blocks to a chunk;
 * chunks and blocks are shared by every copy of the list (a snapshot, a
 * backtrack point) and counted.  A record is written only while it is the
 * current start's, and a shared chunk or record is copied first; so
 * copying the list counts RUNS_CHUNKS chunks at most, never the records.
 * The CLI is one thread: the counts are plain ints. */
#define RUN_CHUNK 50
#define RUNS_CHUNKS (RUNS_KEEP / RUN_CHUNK + 2)

struct run_chunk;

typedef struct runs_list {
	int n;                   /* starts recorded in this session */
	int first;               /* records first .. n - 1 are kept */
	int nc;                  /* chunks: all full but the last */
	int skip;                /* records of c[0] no longer kept */
	struct run_chunk *c[RUNS_CHUNKS];
	int pending;             /* ctx->ses.sim is a start not yet recorded */
	char mode[24];           /* its mode */
	const void *last_sim;    /* the simulation of record n - 1, compared
	                            only, while it is the current one; NULL:
	                            gone */
	/* a plant: per engine, the plant's time at the button of its start
	 * last recorded (NAN: none), so each start is recorded once */
	int plant_seen;
	double plant_t0[16];
} runs_list;

/* Record i (0 .. n - 1), or NULL for one no longer kept. */
const run_record *runs_at(const runs_list *rl, int i);
/* Event i (0 .. r->n_events - 1) and alarm i of record r (from runs_at;
 * rl is not needed, kept for the callers' sake). */
const as_event *runs_event(const runs_list *rl, const run_record *r, int i);
const as_alarm_info *runs_alarm(const runs_list *rl, const run_record *r,
                                int i);
void runs_free(runs_list *rl);
/* A copy sharing the records (a snapshot's); NULL for NULL or out of
 * memory. */
runs_list *runs_dup(const runs_list *rl);

/* The list laid flat, as a snapshot file holds it: the kept records in
 * order, their events and alarms in two pools, each record's a run at
 * its ev0, al0. */
typedef struct runs_flat {
	int n, first, pending;
	char mode[24];
	int nrec, nev, nal;
	run_record *r;
	as_event *ev;
	as_alarm_info *al;
} runs_flat;
/* Lay rl flat (malloc'd pools in *f; runs_flat_free); 0, or -1 out of
 * memory. */
int runs_flatten(const runs_list *rl, runs_flat *f);
void runs_flat_free(runs_flat *f);
/* 0 when every record's events and alarms lie in f's pools, in order and
 * within the most a record keeps, and the counts agree (a snapshot read
 * back is checked so); else -1 with what is wrong. */
int runs_valid(const runs_flat *f, char *err, size_t errlen);
/* The list of a valid flat one; NULL with the reason. */
runs_list *runs_from_flat(const runs_flat *f, char *err, size_t errlen);

/* The start button was pressed on ctx->ses.sim.  An earlier start still
 * pending is recorded as unfinished first.  Out of memory is ignored: the
 * list is a convenience, never a reason for a command to fail. */
void runs_begin(cmd_ctx *ctx);
/* Record ctx->ses.sim when its start has reached an outcome. */
void runs_check(cmd_ctx *ctx);
/* Record a pending start before its simulation goes (`reset', the next
 * start or blow-through): unfinished, or with its outcome when it had one
 * and its release valve was still closing. */
void runs_abandon(cmd_ctx *ctx);

#endif
