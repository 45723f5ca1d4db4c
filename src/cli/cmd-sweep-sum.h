/*
 * cmd-sweep-sum.h - what `sweep' says about its runs once they are in:
 * the summary text (pooled figures, then a line per grid point), every
 * rate with its Wilson 95 % interval and every quantile with its
 * order-statistic one; the same figures as named answers for `expect';
 * and, for --summary FILE, as one tidy CSV table (a row per grid point).
 */
#ifndef AS_CLI_CMD_SWEEP_SUM_H
#define AS_CLI_CMD_SWEEP_SUM_H

#include <stdio.h>

#include "airstart/campaign.h"
#include "cli/ctx.h"

/* The summary to fp, or (fp NULL) to the command output. */
void swp_sum_text(cmd_ctx *ctx, FILE *fp, const as_sweep *sw, int campaign,
                  long seed);
/* Replace the session's sweep.* answers with this sweep's figures. */
void swp_sum_answers(cmd_ctx *ctx, const as_sweep *sw);
/* The summary table to path ("-": the command output).  CMD_OK or
 * CMD_ERROR (said). */
int swp_sum_csv(cmd_ctx *ctx, const as_sweep *sw, const char *path);
/* "v unit" to 4 digits, or "-" when v was not measured (NaN). */
void swp_num_text(char *buf, size_t len, double v, const char *unit);

#endif
