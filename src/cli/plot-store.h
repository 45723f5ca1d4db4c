/*
 * plot-store.h - what `plot' draws from: the samples of the current start
 * (fed by the trace slot's callback, cmd-trace.c), and the results of the
 * last compare, campaign, sweep, sensitivity and size, kept by those
 * commands.
 */
#ifndef AS_CLI_PLOT_STORE_H
#define AS_CLI_PLOT_STORE_H

#include "airstart/campaign.h"
#include "airstart/sensitivity.h"
#include "cli/ctx.h"

/* Samples kept of one start: past this many every other one is dropped
 * and the spacing doubles, so a long run costs bounded memory. */
#define PLOT_REC_MAX 20000
#define PLOT_REC_DT 0.01    /* s between samples without a trace file */

typedef struct plot_store {
	/* the current simulation's samples, in time order */
	int n, cap, stride, skip;
	as_sample *rec;
	/* the last compare: its modes, rows and which rows hold a sample,
	 * and each mode's metrics (for report --html) */
	int have_compare, nmodes, nrevs;
	char mode[AS_COMPARE_MAX][32];
	char cmp_kind[16];        /* "mode" or "design" */
	as_sample *cmp_rows;
	unsigned char *cmp_valid;
	as_metrics cmp_metrics[AS_COMPARE_MAX];
	/* each column's scenario, to run again for a sample every
	 * PLOT_REC_DT (plot-compare.c); pending until the compare's rows
	 * come */
	as_scenario *cmp_sc[AS_COMPARE_MAX];
	int cmp_sc_n, cmp_sc_pending;
	/* the last campaign: bottle before each start and whether it
	 * succeeded, in the mode it ran, and each start's metrics */
	int have_campaign, camp_n;
	double *camp_bar;
	unsigned char *camp_ok;
	as_metrics *camp_m;
	char camp_mode[24];
	/* the last sweep, from its CSV: the column names, then a row of
	 * numbers per run (NAN for a word) and the parameters' text */
	int have_sweep, sw_cols, sw_params;
	int sw_once;              /* each row its own grid point: no
	                            repeats, no draws */
	long sw_rows;
	char (*sw_name)[48];     /* sw_cols names */
	double *sw_val;          /* sw_rows x sw_cols */
	char (*sw_text)[32];     /* sw_rows x sw_params */
	unsigned char *sw_ok;    /* sw_rows: 1 a start that succeeded (or a
	                            campaign), 0 one that failed or was
	                            refused */
	char (*sw_outcome)[16];  /* sw_rows: a single start's outcome word
	                            (report --html); NULL: no such column */
	/* the last sensitivity study, rows largest swing first */
	int have_sens;
	as_sensitivity sens;
	/* the last size: the starts asked, the pressure the campaigns began
	 * from, and each mode's search (the volumes it tried) */
	int have_size, size_n, size_starts;
	char size_from[32];
	char (*size_mode)[32];
	as_size_result *size_res;
} plot_store;

/* The most rows of a sweep kept for `plot sweep'. */
#define PLOT_SWEEP_MAX_ROWS 200000

/* A sample of ctx->ses.sim.  One at or before the last kept drops the later
 * ones: a new start, or a snapshot restored, begins its own trace. */
void plot_store_sample(cmd_ctx *ctx, const as_sample *s);
void plot_store_compare(cmd_ctx *ctx, const as_compare *c);
/* The compare's columns as scenarios, before its rows are stored: n
 * scenarios scs[], or (modes not NULL) scs[0] under each of n modes.
 * Copied; the next plot_store_compare keeps them when it has n columns. */
void plot_store_compare_runs(cmd_ctx *ctx, int n,
                             const as_scenario *const scs[],
                             const char *const modes[]);
void plot_store_compare_drop(plot_store *ps);
/* Column m run again from the button to t_end s with a sample every
 * PLOT_REC_DT, the last at t_end (or the start's end): the samples'
 * count with them malloc'd in *out, or -1 when the column was not kept
 * or cannot run. */
int plot_store_compare_trace(const plot_store *ps, int m, double t_end,
                             as_sample **out);
/* The session's store, made on first use; NULL when out of memory. */
plot_store *plot_store_get(cmd_ctx *ctx);
void plot_store_campaign(cmd_ctx *ctx, const as_campaign *c);
/* Kept only from a sweep of single starts or of campaigns whose CSV has
 * its known columns. */
void plot_store_sweep(cmd_ctx *ctx, const as_sweep *sw);
void plot_store_sensitivity(cmd_ctx *ctx, const as_sensitivity *s);
/* n modes' results (modes NULL: the one is the scenario's own mode). */
void plot_store_size(cmd_ctx *ctx, const as_size_opts *o,
                     const char *const *modes, int n,
                     const as_size_result *res);
void plot_store_free(plot_store *ps);

#endif
