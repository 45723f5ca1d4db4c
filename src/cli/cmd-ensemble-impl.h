/*
 * cmd-ensemble-impl.h - what the ensemble printers (cmd-ensemble.c,
 * cmd-ensemble-size.c, cmd-ensemble-sweep.c) share: the options as the
 * library takes them, the progress line, the header of bounds, the CSV
 * factor fields.
 */
#ifndef AS_CLI_CMD_ENSEMBLE_IMPL_H
#define AS_CLI_CMD_ENSEMBLE_IMPL_H

#include <stddef.h>

#include "airstart/ensemble.h"
#include "cli/cmd-ensemble.h"

typedef struct ens_progress {
	cmd_ctx *ctx;
	const char *cmd;
	int last_pct;
} ens_progress;

/* The library's options from the command's, the progress line on a
 * terminal only (p holds its state). */
void ens_opts(cmd_ctx *ctx, const cmd_ens *e, const char *cmd,
              ens_progress *p, as_ens_opts *o);
void ens_show_progress(void *ud, int done, int total);
/* What was varied and by how much, for done of the members asked for, on
 * the output (or, beside CSV, on the error stream). */
void ens_header(cmd_ctx *ctx, const cmd_ens *e, int done, int to_err);
/* ",f1,f2,..." of a member's factors; the bounds' columns the same way,
 * each NAME_factor (starter.flow_scale_factor: a multiplier, not a value
 * in the parameter's unit), to the output or into buf. */
void ens_csv_factors(char *buf, size_t len, const double *f, int n);
void ens_csv_names(cmd_ctx *ctx);
void ens_csv_names_buf(char *buf, size_t len);
/* A run that did not finish: interrupted (said; 0, go on with what
 * completed) or failed (reported; 1). */
int ens_failed(cmd_ctx *ctx, const char *cmd, int st, const char *err);

#endif
