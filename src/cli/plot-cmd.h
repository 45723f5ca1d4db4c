/*
 * plot-cmd.h - the figure `plot' would draw, built apart from drawing it
 * so that a test can check its series, points and ranges.
 */
#ifndef AS_CLI_PLOT_CMD_H
#define AS_CLI_PLOT_CMD_H

#include "cli/ctx.h"
#include "plot/plot.h"

/* What the words after `plot' asked for. */
typedef struct plot_req {
	int width, height;      /* characters */
	int revs;               /* x: revolutions, not time */
	int against_set;
	const char *svg;        /* NULL: draw to the output */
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

#endif
