/*
 * report-html.h - `report --html FILE': the session as one self-contained
 * HTML page (inline CSS and SVG, nothing fetched): the airstart version,
 * the date and the scenario's fingerprint; with an exercise, its
 * assessment record first; the scenario and what was changed in it, the
 * prepared faults, a plant's section and the studies' answers, the
 * current start's metrics, events and plots, the earlier starts, then a
 * section per study the session keeps: the last compare (with how its
 * designs differ), campaign, sweep, size, sensitivity and ensemble.  The
 * date is SOURCE_DATE_EPOCH's when that is set, so a test's session
 * writes the same bytes every time.
 */
#ifndef AS_CLI_REPORT_HTML_H
#define AS_CLI_REPORT_HTML_H

#include <stdio.h>

#include "airstart/campaign.h"
#include "airstart/metrics.h"
#include "cli/ctx.h"

/* Write the page to path through a temporary file beside it.  CMD_OK, or
 * CMD_ERROR reported: nothing has run yet (the page would be empty), or
 * "report: PATH: reason" when it cannot be written. */
int report_html(cmd_ctx *ctx, const char *path);

/* ---- shared by the report-html*.c files ---------------------------- */

/* Whether the current start has been pressed. */
int rh_started(const cmd_ctx *ctx);
/* The current start's section; returns the number of plots written. */
int rh_current(FILE *fp, cmd_ctx *ctx);
/* How many starts the runs list holds before the current one, and their
 * section (n of them). */
int rh_earlier_count(const cmd_ctx *ctx);
void rh_earlier(FILE *fp, const cmd_ctx *ctx, int n);

/* Metric i of m as `report' prints it, without the unit: the number with
 * six significant digits, the word, or "-" when not reached.  Returns 1
 * when it is a number (the unit goes beside it), else 0. */
int rh_metric_value(const as_metrics *m, int i, char *buf, size_t len);
/* The plot `plot WORDS' draws, inline as SVG in a <figure>, or a note
 * saying why there is none; the plot's own errors are not reported to
 * the session, they are the note.  1 when a plot was written, else 0. */
int rh_plot(FILE *fp, cmd_ctx *ctx, const char *words);
/* Whether an exercise is scored or ended, and its assessment record
 * (report-html-assess.c). */
int rh_have_assessment(const cmd_ctx *ctx);
void rh_assessment(FILE *fp, const cmd_ctx *ctx);
/* Whether the session keeps a compare, a campaign or a sweep. */
int rh_have_results(const cmd_ctx *ctx);
/* Their sections: metrics by mode, the campaign's starts, the sweep's
 * rows, each with its plots.  Returns the number of plots written. */
int rh_results(FILE *fp, cmd_ctx *ctx);
/* Whether a plant is loaded with an engine started, and its section: the
 * plant, its engines, receivers, compressors, air books and each
 * engine's outcome (report-html-plant.c). */
int rh_have_plant(const cmd_ctx *ctx);
void rh_plant(FILE *fp, const cmd_ctx *ctx);
/* Whether the studies stored answers (answers.h), and their table. */
int rh_have_answers(const cmd_ctx *ctx);
void rh_answers(FILE *fp, const cmd_ctx *ctx);
/* Whether the session keeps a size or a sensitivity study or an
 * ensemble, and their sections (report-html-studies.c); the number of
 * plots written. */
int rh_have_studies(const cmd_ctx *ctx);
int rh_studies(FILE *fp, cmd_ctx *ctx);
/* The answers under prefix ("size."), as a table in the study's own
 * section; nothing when there are none.  Returns how many. */
int rh_study_answers(FILE *fp, const cmd_ctx *ctx, const char *prefix);
/* One answer as a table row: name, value ("not reached" for NaN), unit. */
void rh_answer_row(FILE *fp, const ses_answer *a);
/* A study section's end: its answers, its plot (words as `plot' takes
 * them), the section closed; the number of plots written. */
int rh_study_end(FILE *fp, cmd_ctx *ctx, const char *prefix,
                 const char *plot);
/* How the last compare's designs differ (report-html-results.c). */
void rh_designs(FILE *fp, const cmd_ctx *ctx);

/* ---- kept for the page by the studies (report-html-keep.c) ---------- */

#define RK_DIFFS 48          /* parameters that differ, shown */
typedef struct report_keep {
	/* the last compare of designs: their labels, then each parameter
	 * that is not the same in all of them, its value in each (as `show'
	 * prints it, with its unit) */
	int ndesigns, ndiffs, ndiffs_all;
	char label[AS_COMPARE_MAX][32];
	char param[RK_DIFFS][48];
	char value[RK_DIFFS][AS_COMPARE_MAX][64];
	/* the last ensemble: the command it ran under, members, seed */
	int have_ens;
	char ens_cmd[16];
	long ens_members, ens_seed;
} report_keep;

/* A compare of n designs (scs, labelled labels) has run. */
void report_keep_designs(cmd_ctx *ctx, int n, const as_scenario *const scs[],
                         const char *const labels[]);
/* An ensemble of members drawn from seed runs under cmd ("campaign"). */
void report_keep_ensemble(cmd_ctx *ctx, const char *cmd, long members,
                          long seed);
void report_keep_free(report_keep *rk);

#endif
