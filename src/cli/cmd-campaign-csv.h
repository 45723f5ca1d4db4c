/*
 * cmd-campaign-csv.h - what `campaign' and `size' leave besides their
 * text (cmd-campaign-csv.c): the tables of --csv FILE and --summary FILE
 * and the named answers `expect' reads.
 */
#ifndef AS_CLI_CMD_CAMPAIGN_CSV_H
#define AS_CLI_CMD_CAMPAIGN_CSV_H

#include <stdio.h>

#include "airstart/campaign.h"
#include "cli/ctx.h"

/* campaign: a row per start (start, then every metric); the summary one
 * row (the counts, the air, what ended it).  a is the as_campaign, b
 * unused. */
int camp_csv_rows(FILE *fp, const void *a, const void *b);
int camp_csv_summary(FILE *fp, const void *a, const void *b);
/* campaign.starts_ok, .starts, .air_used_kg, .air_used_m3, .refused,
 * .reset_loss_kg */
void camp_answers(cmd_ctx *ctx, const as_campaign *c);

/* size: what its table shows, a mode a row. */
typedef struct camp_size_table {
	const as_size_opts *o;
	double from_bar;           /* the first start's bottle, bar */
	int n;
	const char *const *mode;   /* n names */
	const as_size_result *res; /* n results */
} camp_size_table;

/* The volumes as the table prints them: the one found rounded up, the
 * failing one down, to 0.1 l, so the printed volume gives the starts. */
double camp_size_volume(const as_size_result *r);
double camp_size_fails_at(const as_size_result *r);
/* a is the camp_size_table, b unused */
int camp_size_csv(FILE *fp, const void *a, const void *b);
/* size.starts, size.from_bar, size.MODE.found, .volume_m3, .fails_at_m3,
 * .starts_at_vmax, .campaigns, .sims */
void camp_size_answers(cmd_ctx *ctx, const camp_size_table *t);

#endif
