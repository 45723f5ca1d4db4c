/*
 * cmd-compare-csv.h - compare's tables and answers (cmd-compare-csv.c),
 * and the columns of a revolution that its text shares with them.
 */
#ifndef AS_CLI_CMD_COMPARE_CSV_H
#define AS_CLI_CMD_COMPARE_CSV_H

#include <stdio.h>

#include "airstart/campaign.h"
#include "cli/ctx.h"

#define CMP_NCOLS 7
extern const char *const cmp_col_names[CMP_NCOLS];
/* A sample's columns in their units; NAN: none (onoff's set point). */
void cmp_values(const as_sample *s, double v[CMP_NCOLS]);

/* a is the as_compare, b unused: a row per mode (design) and
 * revolution; a row per mode with every metric. */
int cmp_csv_rows(FILE *fp, const void *a, const void *b);
int cmp_csv_summary(FILE *fp, const void *a, const void *b);
/* compare.revs, compare.MODE.success and compare.MODE.METRIC for every
 * numeric metric (designs: compare.design1.*, in the order given). */
void cmp_answers(cmd_ctx *ctx, const as_compare *c);

#endif
