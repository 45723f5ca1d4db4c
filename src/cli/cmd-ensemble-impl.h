/*
 * cmd-ensemble-impl.h - what the ensemble printers (cmd-ensemble.c,
 * cmd-ensemble-size.c, cmd-ensemble-sweep.c) share: the options as the
 * library takes them, the progress line, the header of bounds, the CSV
 * factor fields.
 */
#ifndef AS_CLI_CMD_ENSEMBLE_IMPL_H
#define AS_CLI_CMD_ENSEMBLE_IMPL_H

#include <stddef.h>
#include <stdio.h>

#include "airstart/ensemble.h"
#include "cli/answers.h"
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
/* A member's factors as CSV cells ",f1,f2,...", and the header's
 * columns the same way, each NAME_factor (starter.flow_scale_factor: a
 * multiplier of the scenario's value, not a value in the parameter's
 * unit): into buf, or to fp. */
void ens_csv_factors(char *buf, size_t len, const double *f, int n);
void ens_csv_names_buf(char *buf, size_t len);
void ens_csv_factor_header(FILE *fp);
void ens_csv_factor_cells(FILE *fp, const double *f, int n);
/* The p-quantile of v[0..n) (nearest rank, as_ens_quantile) and its 95 %
 * interval from order statistics; NAN ends when n is too few. */
void ens_quantile_ci(const double *v, int n, double p, double *q,
                     double *lo, double *hi);
/* STEM.min, STEM.p10, STEM.p10_lo, STEM.p10_hi, ... p50, p90, STEM.max:
 * the quantiles of v[0..n) and their 95 % intervals as named answers in
 * unit (cmd-ensemble-campaign.c); beyond the search (infinite): NaN. */
void ens_answer_quantiles(ses_answers *t, const char *stem, const double *v,
                          int n, const char *unit);
/* A run that did not finish: interrupted (said; 0, go on with what
 * completed) or failed (reported; 1). */
int ens_failed(cmd_ctx *ctx, const char *cmd, int st, const char *err);

#endif
