/*
 * plot-cmd.h - the figure `plot' would draw, built apart from drawing it
 * so that a test can check its series, points and ranges.
 */
#ifndef AS_CLI_PLOT_CMD_H
#define AS_CLI_PLOT_CMD_H

#include "cli/ctx.h"
#include "plot/plot.h"

typedef struct plot_store plot_store;

/* What the words after `plot' asked for. */
typedef struct plot_req {
	int width, height;      /* characters */
	int revs;               /* x: revolutions, not time */
	int against_set;
	const char *svg;        /* NULL: draw to the output */
	const char *png, *pdf;  /* the same picture as PNG, PDF (NULL: not) */
	const char *what;       /* the quantities or metric named */
	const char *cmd;        /* "plot compare": for messages */
} plot_req;

/* Parse argv (argv[0] "plot") and build the figure from the session's
 * kept data into f (plot_free it).  CMD_OK, or CMD_ERROR reported with
 * f empty. */
int plot_build(cmd_ctx *ctx, int argc, char **argv, plot_req *o,
               plot_fig *f);

/* The i-th quantity a trace plot shows ("speed", "bottle", ...), NULL past
 * the last: what completion offers after `plot' (cmd-plot.c). */
const char *plot_quantity_name(int i);

/* The figures of the studies (plot-studies.c): the last sensitivity's
 * tornado, the last size's search.  CMD_OK, or CMD_ERROR reported. */
int plot_sensitivity(cmd_ctx *ctx, const plot_req *o, plot_fig *f);
int plot_size(cmd_ctx *ctx, const plot_req *o, plot_fig *f);

/* The sweeps' figures (plot-sweep.c, plot-hist.c).  The metric's
 * column of the last sweep named by o->what, or -1 (reported); the first
 * parameter with a number in every row but skip, or -1; a parameter's
 * axis from its column ("tank.pressure_bar": tank.pressure in bar). */
int plot_sweep_metric(cmd_ctx *ctx, const plot_req *o);
int plot_sweep_number_param(const plot_store *ps, int skip);
void plot_param_axis(plot_axis *a, const char *col);
/* The failed rows of the last sweep; a failure series named with their
 * count added to f (its index, -1 when none failed). */
long plot_sweep_failed(const plot_store *ps);
int plot_sweep_failures(plot_fig *f, const plot_store *ps);
/* plot sweep METRIC; its scatter coloured by a parameter when there are
 * too many groups for a series each. */
int plot_sweep(cmd_ctx *ctx, const plot_req *o, plot_fig *f);
int plot_sweep_coloured(cmd_ctx *ctx, const plot_req *o, plot_fig *f,
                        int col, int xc);
/* plot hist METRIC, plot cdf METRIC, plot map METRIC. */
int plot_hist(cmd_ctx *ctx, const plot_req *o, plot_fig *f);
int plot_cdf(cmd_ctx *ctx, const plot_req *o, plot_fig *f);
int plot_sweep_map(cmd_ctx *ctx, const plot_req *o, plot_fig *f);

#endif
