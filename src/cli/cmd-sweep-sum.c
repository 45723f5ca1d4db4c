/*
 * cmd-sweep-sum.c - a sweep's summary, its answers and its summary CSV
 * (cmd-sweep-sum.h).  The figures come from the library (as_sweep_*):
 * this file only words them.
 */
#include "cli/cmd-sweep-sum.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/files.h"
#include "airstart/stats.h"
#include "cli/answers.h"
#include "cli/cmd.h"
#include "cli/csv_put.h"

#define SUM_MAX_POINTS 100     /* lines of the point table */
#define SUM_ANSWER_POINTS 16   /* points with answers of their own */

static const double sum_at[3] = { 0.05, 0.50, 0.95 };
static const char *const sum_tag[3] = { "p05", "p50", "p95" };

static void sum_say(cmd_ctx *ctx, FILE *fp, const char *fmt, ...)
	CTX_PRINTFLIKE(3, 4);

static void
sum_say(cmd_ctx *ctx, FILE *fp, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	if (fp == NULL) {
		char line[2048];

		vsnprintf(line, sizeof line, fmt, ap);
		ctx_printf(ctx, "%s", line);
	} else {
		vfprintf(fp, fmt, ap);
	}
	va_end(ap);
}

/* The figure of the summary called name (-1: the sweep has none). */
static int
sum_stat(const as_sweep *sw, const char *name)
{
	char col[64];

	for (int c = 0; c < as_sweep_stat_count(sw); c++) {
		as_sweep_stat_name(sw, c, col, sizeof col);
		if (strcmp(col, name) == 0)
			return c;
	}
	return -1;
}

/* "a .. b" or "-" (too few runs) */
static void
sum_range(char *buf, size_t len, double lo, double hi)
{
	if (isnan(lo) || isnan(hi))
		snprintf(buf, len, "-");
	else
		snprintf(buf, len, "%.6g .. %.6g", lo, hi);
}

/* A figure's three quantiles, then their intervals below them. */
static void
sum_quantiles(cmd_ctx *ctx, FILE *fp, const as_sweep *sw, const char *name)
{
	int c = sum_stat(sw, name), few = 0;
	const char *unit = c >= 0 ? as_sweep_stat_unit(sw, c) : "";
	double q[3], lo[3], hi[3];
	char r[3][64];

	for (int k = 0; k < 3; k++) {
		q[k] = lo[k] = hi[k] = NAN;
		if (c >= 0)
			as_sweep_stat_quantile(sw, -1, c, sum_at[k], &q[k], &lo[k],
			                       &hi[k]);
		sum_range(r[k], sizeof r[k], lo[k], hi[k]);
		few |= isnan(lo[k]);
	}
	if (isnan(q[1])) {
		sum_say(ctx, fp, "%-12s  -\n", name);
		return;
	}
	sum_say(ctx, fp, "%-12s  q5 %.6g  q50 %.6g  q95 %.6g%s%s\n", name, q[0],
	        q[1], q[2], *unit ? " " : "", unit);
	sum_say(ctx, fp, "%-12s  95 %% interval: q5 %s, q50 %s, q95 %s%s%s%s\n",
	        "", r[0], r[1], r[2], *unit && !few ? " " : "",
	        !few ? unit : "", few ? " (-: too few runs for a 95 % "
	        "interval)" : "");
}

static void
sum_pooled(cmd_ctx *ctx, FILE *fp, const as_sweep *sw, int campaign,
           long seed)
{
	as_sweep_summary s;
	double lo, hi;

	as_sweep_summarize(sw, &s);
	as_wilson(s.ok, s.starts, AS_Z95, &lo, &hi);
	sum_say(ctx, fp, "sweep: %d runs, %d starts%s, seed %ld\n", s.runs,
	        s.starts, campaign ? " (campaigns)" : "", seed);
	if (isnan(lo))
		sum_say(ctx, fp, "success rate  - (no start)\n");
	else
		sum_say(ctx, fp, "success rate  %.1f %% (%d of %d starts), 95 %% "
		        "interval %.1f .. %.1f %% (Wilson)\n",
		        100.0 * s.success_rate, s.ok, s.starts, 100.0 * lo,
		        100.0 * hi);
	if (campaign)
		sum_quantiles(ctx, fp, sw, "starts_ok");
	sum_quantiles(ctx, fp, sw, "air_used_kg");
	sum_quantiles(ctx, fp, sw, "t_fuel_on_s");
	sum_say(ctx, fp, "%-12s  %d of %d starts\n", "fuel-on", s.n_fuel_on,
	        s.starts);
}

void
swp_num_text(char *buf, size_t len, double v, const char *unit)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else
		snprintf(buf, len, "%.4g%s%s", v, *unit ? " " : "", unit);
}

/* What a sweep is for is comparing its points: a line per mode and grid
 * point with its success rate (and its interval) and medians. */
static void
sum_points(cmd_ctx *ctx, FILE *fp, const as_sweep *sw, int campaign)
{
	int n = as_sweep_points(sw), g, w = 10;
	char label[1024], air[32], tfo[32], sok[32], ci[40];
	as_sweep_summary s;

	if (n < 2)
		return;
	for (g = 0; g < n && g < SUM_MAX_POINTS; g++) {
		int l = as_sweep_point_label(sw, g, label, sizeof label);

		w = l > w ? (l < 60 ? l : 60) : w;
	}
	sum_say(ctx, fp, "\n%-*s  %6s  %7s  %15s  %15s  %15s%s\n", w,
	        "grid point", "starts", "success", "95 % (Wilson)",
	        "air_used_kg q50", "t_fuel_on_s q50",
	        campaign ? "  starts_ok q50" : "");
	for (g = 0; g < n && g < SUM_MAX_POINTS; g++) {
		double lo, hi;

		as_sweep_point_label(sw, g, label, sizeof label);
		as_sweep_summarize_point(sw, g, &s);
		as_wilson(s.ok, s.starts, AS_Z95, &lo, &hi);
		snprintf(ci, sizeof ci, "%.1f .. %.1f %%", 100.0 * lo, 100.0 * hi);
		swp_num_text(air, sizeof air, s.air_kg[1], "kg");
		swp_num_text(tfo, sizeof tfo, s.t_fuel_on_s[1], "s");
		swp_num_text(sok, sizeof sok, s.starts_ok[1], "");
		sum_say(ctx, fp, "%-*s  %6d  %5.1f %%  %15s  %15s  %15s", w, label,
		        s.starts, 100.0 * s.success_rate, ci, air, tfo);
		if (campaign)
			sum_say(ctx, fp, "  %14s", sok);
		sum_say(ctx, fp, "\n");
	}
	if (n > SUM_MAX_POINTS)
		sum_say(ctx, fp, "... and %d more grid points: every run is in "
		        "--csv, every point in --summary\n", n - SUM_MAX_POINTS);
}

void
swp_sum_text(cmd_ctx *ctx, FILE *fp, const as_sweep *sw, int campaign,
             long seed)
{
	sum_pooled(ctx, fp, sw, campaign, seed);
	sum_points(ctx, fp, sw, campaign);
	if (fp != NULL)
		fflush(fp);
}

/* ---- answers ---------------------------------------------------------- */

static void
sum_set(cmd_ctx *ctx, const char *name, double v, const char *unit)
{
	answers_set(&ctx->ses.answers, name, v, unit);
}

/* PREFIX.success_rate with its Wilson bounds, in % */
static void
sum_rate(cmd_ctx *ctx, const char *prefix, long ok, long starts)
{
	char name[ANSWER_NAME_MAX];
	double lo, hi;

	as_wilson(ok, starts, AS_Z95, &lo, &hi);
	snprintf(name, sizeof name, "%s.success_rate", prefix);
	sum_set(ctx, name, starts > 0 ? 100.0 * (double)ok / (double)starts :
	        NAN, "%");
	snprintf(name, sizeof name, "%s.success_rate_lo", prefix);
	sum_set(ctx, name, 100.0 * lo, "%");
	snprintf(name, sizeof name, "%s.success_rate_hi", prefix);
	sum_set(ctx, name, 100.0 * hi, "%");
}

/* PREFIX.COLUMN.pNN with _lo and _hi, for the quantiles in want[3] */
static void
sum_quant_answers(cmd_ctx *ctx, const char *prefix, const as_sweep *sw,
                  int g, int c, const int want[3])
{
	char col[64], name[ANSWER_NAME_MAX + 80];
	const char *unit = as_sweep_stat_unit(sw, c);
	long n;
	double *v = as_sweep_stat_sorted(sw, g, c, &n);

	if (v == NULL)
		return;
	as_sweep_stat_name(sw, c, col, sizeof col);
	for (int k = 0; k < 3; k++) {
		double lo = NAN, hi = NAN;

		if (!want[k])
			continue;
		if (n > 0)
			as_quantile_interval(v, n, sum_at[k], 0.95, &lo, &hi);
		snprintf(name, sizeof name, "%s.%s.%s", prefix, col, sum_tag[k]);
		sum_set(ctx, name, as_sweep_quantile(v, n, sum_at[k]), unit);
		snprintf(name, sizeof name, "%s.%s.%s_lo", prefix, col,
		         sum_tag[k]);
		sum_set(ctx, name, lo, unit);
		snprintf(name, sizeof name, "%s.%s.%s_hi", prefix, col,
		         sum_tag[k]);
		sum_set(ctx, name, hi, unit);
	}
	free(v);
}

void
swp_sum_answers(cmd_ctx *ctx, const as_sweep *sw)
{
	static const int all[3] = { 1, 1, 1 }, median[3] = { 0, 1, 0 };
	int air = sum_stat(sw, "air_used_kg");
	as_sweep_summary s;
	char prefix[32];

	answers_forget(&ctx->ses.answers, "sweep");
	as_sweep_summarize(sw, &s);
	sum_set(ctx, "sweep.runs", s.runs, "");
	sum_set(ctx, "sweep.starts", s.starts, "");
	sum_set(ctx, "sweep.successes", s.ok, "");
	sum_rate(ctx, "sweep", s.ok, s.starts);
	for (int c = 0; c < as_sweep_stat_count(sw); c++)
		sum_quant_answers(ctx, "sweep", sw, -1, c, all);
	/* a grid's points by their place in the point table: a label such
	 * as "tank.pressure=15 bar" is no name */
	for (int g = 0; as_sweep_points(sw) > 1 && g < as_sweep_points(sw) &&
	     g < SUM_ANSWER_POINTS; g++) {
		as_sweep_summarize_point(sw, g, &s);
		snprintf(prefix, sizeof prefix, "sweep.point%d", g + 1);
		sum_rate(ctx, prefix, s.ok, s.starts);
		if (air >= 0)
			sum_quant_answers(ctx, prefix, sw, g, air, median);
	}
	/* the table holds ANSWERS_MAX: a full one kept the other studies'
	 * figures and not all of these */
	if (ctx->ses.answers.n >= ANSWERS_MAX)
		fprintf(ctx->io.err, "sweep: the session's answers are full (%d "
		        "figures): some of this sweep's are not stored for "
		        "expect\n", ANSWERS_MAX);
}

/* ---- summary CSV ------------------------------------------------------ */

/* The point's values as the CSV's parameter columns: the header's names
 * and row 0 of the point give them (a drawn parameter has no value of
 * the point: its cell is empty). */
static void
sum_csv_head(FILE *fp, const as_sweep *sw)
{
	char col[64];

	fputs("point", fp);
	fputs(",label,runs,starts,successes,success_rate_pct,"
	      "success_rate_lo_pct,success_rate_hi_pct", fp);
	for (int c = 0; c < as_sweep_stat_count(sw); c++) {
		as_sweep_stat_name(sw, c, col, sizeof col);
		for (int k = 0; k < 3; k++)
			fprintf(fp, ",%s_%s,%s_%s_lo,%s_%s_hi", col, sum_tag[k], col,
			        sum_tag[k], col, sum_tag[k]);
	}
	fputc('\n', fp);
}

static void
sum_csv_row(FILE *fp, const as_sweep *sw, int g)
{
	as_sweep_summary s;
	char label[1024];
	double lo, hi;

	as_sweep_summarize_point(sw, g, &s);
	as_sweep_point_label(sw, g, label, sizeof label);
	as_wilson(s.ok, s.starts, AS_Z95, &lo, &hi);
	fprintf(fp, "%d,", g + 1);
	csv_put_field(fp, label);
	fprintf(fp, ",%d,%d,%d,", s.runs, s.starts, s.ok);
	csv_put_number(fp, s.starts > 0 ? 100.0 * s.success_rate : NAN);
	fputc(',', fp);
	csv_put_number(fp, 100.0 * lo);
	fputc(',', fp);
	csv_put_number(fp, 100.0 * hi);
	for (int c = 0; c < as_sweep_stat_count(sw); c++) {
		long n;
		double *v = as_sweep_stat_sorted(sw, g, c, &n);

		for (int k = 0; k < 3; k++) {
			double q = NAN, qlo = NAN, qhi = NAN;

			if (v != NULL && n > 0) {
				q = as_sweep_quantile(v, n, sum_at[k]);
				as_quantile_interval(v, n, sum_at[k], 0.95, &qlo, &qhi);
			}
			fputc(',', fp);
			csv_put_number(fp, q);
			fputc(',', fp);
			csv_put_number(fp, qlo);
			fputc(',', fp);
			csv_put_number(fp, qhi);
		}
		free(v);
	}
	fputc('\n', fp);
}

static void
sum_csv_write(FILE *fp, const as_sweep *sw)
{
	sum_csv_head(fp, sw);
	for (int g = 0; g < as_sweep_points(sw); g++)
		sum_csv_row(fp, sw, g);
}

int
swp_sum_csv(cmd_ctx *ctx, const as_sweep *sw, const char *path)
{
	as_file_out *f;
	char err[700];

	if (strcmp(path, "-") == 0) {
		sum_csv_write(ctx->io.out, sw);
		return CMD_OK;
	}
	if ((f = as_file_begin(path, err, sizeof err)) == NULL)
		return ctx_error(ctx, "sweep: --summary %s", err);
	errno = 0;
	sum_csv_write(as_file_stream(f), sw);
	if (ferror(as_file_stream(f))) {
		int e = errno;

		as_file_discard(f);
		return ctx_error(ctx, "sweep: --summary %s: cannot write: %s",
		                 path, strerror(e));
	}
	if (as_file_commit(f, err, sizeof err) != 0)
		return ctx_error(ctx, "sweep: --summary %s", err);
	return CMD_OK;
}
