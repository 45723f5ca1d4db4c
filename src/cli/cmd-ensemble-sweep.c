/*
 * cmd-ensemble-sweep.c - `sweep ... --ensemble N': the whole sweep once per
 * member, and for each grid point the figures the sweep's point table
 * shows (success rate, medians of air used, of the time to fuel-on and,
 * campaign sweeps, of starts_ok) across the members as min, median and
 * max.  --csv gets every run of every member, a member column first.
 */
#include "cli/cmd-ensemble.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "airstart/files.h"
#include "airstart/stats.h"
#include "cli/answers.h"
#include "cli/cmd.h"
#include "cli/cmd-ensemble-impl.h"
#include "cli/cmd-sweep-sum.h"

#define ENS_SW_MAX_POINTS 100   /* as the sweep's own point table */

typedef struct ens_sw_csv {
	cmd_ctx *ctx;
	FILE *fp;               /* the spool (an unnamed temporary); NULL:
	                           the command output */
	int bad;
	const char *path;       /* the file asked for, for the message */
	int nbounds;            /* factors per member */
	int why;                /* errno of the failed write */
	double *pooled;         /* member i's figure k over all its runs at
	                           i * AS_ENS_SW_NFIG + k, for the answers */
	int members;
} ens_sw_csv;

static const struct {
	const char *name;
	const char *unit;
	double scale;           /* shown = value * scale */
} ens_sw_figs[AS_ENS_SW_NFIG] = {
	{ "success rate", "%", 100.0 },
	{ "air_used_kg q50", "kg", 1.0 },
	{ "t_fuel_on_s q50", "s", 1.0 },
	{ "starts_ok q50", "", 1.0 },
};

/* The text to fp, or (NULL) to the command output: beside the rows on
 * standard output it goes to standard error, so those stay one table. */
static void ens_sw_say(cmd_ctx *ctx, FILE *fp, const char *fmt, ...)
	CTX_PRINTFLIKE(3, 4);

static void
ens_sw_say(cmd_ctx *ctx, FILE *fp, const char *fmt, ...)
{
	char line[2048];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(line, sizeof line, fmt, ap);
	va_end(ap);
	if (fp == NULL)
		ctx_printf(ctx, "%s", line);
	else
		fputs(line, fp);
}

static void
ens_sw_put(ens_sw_csv *c, const char *line)
{
	if (c->fp == NULL)
		ctx_printf(c->ctx, "%s", line);
	else if (fputs(line, c->fp) == EOF) {
		c->bad = 1;
		c->why = errno;
	}
}

/* Member i's figures over all its runs, as the sweep's summary gives. */
static void
ens_sw_pool(ens_sw_csv *c, int i, const as_sweep *sw, int campaign)
{
	double *p = c->pooled + (size_t)i * AS_ENS_SW_NFIG;
	as_sweep_summary s;

	as_sweep_summarize(sw, &s);
	p[AS_ENS_SW_SUCCESS] = s.starts > 0 ? s.success_rate : NAN;
	p[AS_ENS_SW_AIR] = s.air_kg[1];
	p[AS_ENS_SW_FUEL_ON] = s.t_fuel_on_s[1];
	p[AS_ENS_SW_STARTS_OK] = campaign ? s.starts_ok[1] : NAN;
}

/* Member i's runs, as the sweep's CSV has them, after its number and its
 * factors (no CSV asked: only its figures are kept). */
static int
ens_sw_member(void *ud, int i, const double *f, const as_sweep *sw)
{
	ens_sw_csv *c = ud;
	char line[16384], fac[2048], num[2100];
	long n = as_sweep_rows(sw);
	as_sweep_about in;

	as_sweep_info(sw, &in);
	if (c->pooled != NULL && i < c->members)
		ens_sw_pool(c, i, sw, in.campaign);
	if (c->path == NULL)
		return 0;
	if (i == 0) {
		ens_csv_names_buf(fac, sizeof fac);
		as_sweep_csv_header(sw, line, sizeof line);
		snprintf(num, sizeof num, "member%s,", fac);
		ens_sw_put(c, num);
		ens_sw_put(c, line);
	}
	/* every run of member i carries the member's drawn factors, so a
	 * row read alone says which copy of the scenario it ran on */
	ens_csv_factors(fac, sizeof fac, f, c->nbounds);
	snprintf(num, sizeof num, "%d%s,", i + 1, fac);
	for (long r = 0; r < n && !c->bad; r++) {
		as_sweep_csv_row(sw, r, line, sizeof line);
		ens_sw_put(c, num);
		ens_sw_put(c, line);
	}
	if (c->bad)
		ctx_error(c->ctx, "sweep --ensemble: %s: cannot write its rows: %s "
		          "(the file is as it was)", c->path, strerror(c->why));
	return c->bad;
}

/* The spooled rows to path (FILE, or FILE.partial for an ensemble cut
 * short: cmd_sweep_csv_path), written as every file is (airstart/
 * files.h): the old file stays until the new one is whole. */
static int
ens_sw_write(const ens_sw_csv *c, const char *path)
{
	char buf[65536], err[700];
	as_file_out *f;
	size_t n;
	int e = 0;

	if ((f = as_file_begin(path, err, sizeof err)) == NULL)
		return ctx_error(c->ctx, "sweep: %s", err);
	rewind(c->fp);
	while (e == 0 && (n = fread(buf, 1, sizeof buf, c->fp)) > 0)
		if (fwrite(buf, 1, n, as_file_stream(f)) != n)
			e = errno != 0 ? errno : EIO;
	if (e == 0 && ferror(c->fp))
		e = errno != 0 ? errno : EIO;
	if (e != 0) {
		as_file_discard(f);
		return ctx_error(c->ctx, "sweep: %s: cannot write: %s (the file "
		                 "is as it was)", path, strerror(e));
	}
	if (as_file_commit(f, err, sizeof err) != 0)
		return ctx_error(c->ctx, "sweep: %s", err);
	return CMD_OK;
}

static void
ens_sw_value(char *buf, size_t len, double v, int k)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else if (k == AS_ENS_SW_SUCCESS)
		snprintf(buf, len, "%.1f %%", v * 100.0);
	else
		snprintf(buf, len, "%.4g%s%s", v * ens_sw_figs[k].scale,
		         *ens_sw_figs[k].unit ? " " : "", ens_sw_figs[k].unit);
}

static void
ens_sw_table(cmd_ctx *ctx, FILE *fp, const as_ens_sweep *s,
             const as_sweep *sw, int campaign)
{
	double *v = malloc((size_t)s->n * sizeof *v);
	char label[1024];

	if (v == NULL)
		return;
	ens_sw_say(ctx, fp, "%-24s  %-15s  %10s  %10s  %10s\n", "grid point",
	           "figure", "min", "median", "max");
	for (int g = 0; g < s->points && g < ENS_SW_MAX_POINTS; g++) {
		if (s->points < 2 || as_sweep_point_label(sw, g, label,
		                                          sizeof label) <= 0)
			snprintf(label, sizeof label, "all runs");
		for (int k = 0; k < AS_ENS_SW_NFIG; k++) {
			char lo[24], mid[24], hi[24];

			if (k == AS_ENS_SW_STARTS_OK && !campaign)
				continue;
			for (int i = 0; i < s->n; i++)
				v[i] = as_ens_sweep_fig(s, i, g, k);
			ens_sw_value(lo, sizeof lo, as_ens_quantile(v, s->n, 1e-9), k);
			ens_sw_value(mid, sizeof mid, as_ens_quantile(v, s->n, 0.5), k);
			ens_sw_value(hi, sizeof hi, as_ens_quantile(v, s->n, 1.0), k);
			ens_sw_say(ctx, fp, "%-24s  %-15s  %10s  %10s  %10s\n",
			           k == 0 ? label : "", ens_sw_figs[k].name, lo, mid,
			           hi);
		}
	}
	if (s->points > ENS_SW_MAX_POINTS)
		ens_sw_say(ctx, fp, "... and %d more grid points: every run is in "
		           "--csv\n", s->points - ENS_SW_MAX_POINTS);
	free(v);
}

/* sweep.members and sweep.ensemble.FIGURE.pNN (_lo, _hi): each member's
 * figure over all its runs, its quantiles across the members (nearest
 * rank, as the table) and their order-statistic 95 % intervals; the same
 * said on fp (NULL: the command output) under the table. */
static void
ens_sw_answers(cmd_ctx *ctx, FILE *fp, const ens_sw_csv *c, int n,
               int campaign)
{
	static const char *const fig[AS_ENS_SW_NFIG] = {
		"success_rate", "air_used_kg_q50", "t_fuel_on_s_q50",
		"starts_ok_q50"
	};
	static const char *const unit[AS_ENS_SW_NFIG] = { "%", "kg", "s", "" };
	static const double at[3] = { 0.05, 0.50, 0.95 };
	static const char *const tag[3] = { "p05", "p50", "p95" };
	double *v = malloc(((size_t)n + 1) * sizeof *v);
	char name[ANSWER_NAME_MAX + 64], num[3][32], ci[80];
	int few = 0;

	answers_forget(&ctx->ses.answers, "sweep");
	answers_set(&ctx->ses.answers, "sweep.members", n, "");
	if (v != NULL && c->pooled != NULL && n > 0)
		ens_sw_say(ctx, fp, "\nover all runs, each member's figure across "
		           "the members (nearest rank; 95 %% interval of the "
		           "median from order statistics):\n");
	for (int k = 0; v != NULL && c->pooled != NULL && n > 0 &&
	     k < AS_ENS_SW_NFIG; k++) {
		double scale = k == AS_ENS_SW_SUCCESS ? 100.0 : 1.0, mlo = NAN,
		       mhi = NAN;
		long m = 0;

		if (k == AS_ENS_SW_STARTS_OK && !campaign)
			continue;
		for (int i = 0; i < n; i++) {
			double x = c->pooled[(size_t)i * AS_ENS_SW_NFIG + (size_t)k];

			if (!isnan(x))
				v[m++] = x * scale;
		}
		for (long a = 1; a < m; a++)   /* few members: insertion sort */
			for (long b = a; b > 0 && v[b - 1] > v[b]; b--) {
				double t = v[b];

				v[b] = v[b - 1];
				v[b - 1] = t;
			}
		for (int q = 0; q < 3; q++) {
			double lo = NAN, hi = NAN, x = as_ens_quantile(v, (int)m, at[q]);

			if (m > 0)
				as_quantile_interval(v, m, at[q], 0.95, &lo, &hi);
			if (q == 1) {
				mlo = lo;
				mhi = hi;
			}
			swp_num_text(num[q], sizeof num[q], x, unit[k]);
			snprintf(name, sizeof name, "sweep.ensemble.%s.%s", fig[k],
			         tag[q]);
			answers_set(&ctx->ses.answers, name, x, unit[k]);
			snprintf(name, sizeof name, "sweep.ensemble.%s.%s_lo",
			         fig[k], tag[q]);
			answers_set(&ctx->ses.answers, name, lo, unit[k]);
			snprintf(name, sizeof name, "sweep.ensemble.%s.%s_hi",
			         fig[k], tag[q]);
			answers_set(&ctx->ses.answers, name, hi, unit[k]);
		}
		if (isnan(mlo)) {
			snprintf(ci, sizeof ci, "-");
			few = 1;
		} else {
			snprintf(ci, sizeof ci, "%.4g .. %.4g%s%s", mlo, mhi,
			         *unit[k] ? " " : "", unit[k]);
		}
		ens_sw_say(ctx, fp, "%-16s  p05 %-10s  p50 %-10s  p95 %-10s  "
		           "p50 in %s\n", fig[k], num[0], num[1], num[2], ci);
	}
	if (few)
		ens_sw_say(ctx, fp, "(-: too few members for a 95 %% interval)\n");
	free(v);
}

int
cmd_ens_sweep(cmd_ctx *ctx, const cmd_ens *e, as_sweep *sw, const char *csv,
              int campaign, long seed, int no_faults)
{
	ens_sw_csv c = { ctx, NULL, 0, csv, 0, 0, NULL, 0 };
	int to_out = csv != NULL && strcmp(csv, "-") == 0, st, cut;
	as_scenario *own;
	const as_scenario *sc;
	ens_progress prog;
	as_ens_sweep s;
	as_ens_opts eo;
	char err[512], partial[4096];
	const char *path;

	/* the members' rows are spooled, and go to FILE when every member is
	 * in, or to FILE.partial when Ctrl-C cut the ensemble short, as the
	 * plain sweep's rows do (cmd_sweep_csv_path) */
	if (csv != NULL && !to_out && (c.fp = tmpfile()) == NULL)
		return ctx_error(ctx, "sweep: cannot make a temporary file for the "
		                 "rows of %s: %s", csv, strerror(errno));
	ens_opts(ctx, e, "sweep", &prog, &eo);
	as_ens_table(&eo, &c.nbounds);
	c.members = (int)e->members;
	c.pooled = calloc((size_t)c.members * AS_ENS_SW_NFIG + 1,
	                  sizeof *c.pooled);
	st = as_ens_sweep_run(sw, &eo, ens_sw_member, &c, &s, err, sizeof err);
	cut = st == AS_CAMPAIGN_INTERRUPTED;
	if (c.bad || (st != 0 && ens_failed(ctx, "sweep", st, err))) {
		if (c.fp != NULL)
			fclose(c.fp);
		free(c.pooled);
		as_ens_sweep_free(&s);
		return CMD_ERROR;
	}
	path = cmd_sweep_csv_path(csv, cut, partial, sizeof partial);
	st = c.fp != NULL ? ens_sw_write(&c, path) : CMD_OK;
	if (c.fp != NULL)
		fclose(c.fp);
	st = cmd_sweep_csv_cut(ctx, csv, path, cut, st);
	if (st == CMD_ERROR ||
	    (sc = cmd_fault_scenario(ctx, "sweep", no_faults, &own)) == NULL) {
		free(c.pooled);
		as_ens_sweep_free(&s);
		return CMD_ERROR;
	}
	cmd_faults_line(ctx, sc, no_faults, to_out);
	as_scenario_free(own);
	ens_header(ctx, e, s.n, to_out);
	FILE *fp = to_out ? ctx->io.err : NULL;

	ens_sw_say(ctx, fp, "sweep: %d member%s of %ld run%s each%s, seed %ld "
	           "(the same runs in every member); each grid point's figure "
	           "across the members:\n", s.n, s.n == 1 ? "" : "s",
	           as_sweep_count(sw), as_sweep_count(sw) == 1 ? "" : "s",
	           campaign ? " (campaigns)" : "", seed);
	if (s.n > 0)
		ens_sw_table(ctx, fp, &s, sw, campaign);
	ens_sw_answers(ctx, fp, &c, s.n, campaign);
	if (fp != NULL)
		fflush(fp);
	free(c.pooled);
	as_ens_sweep_free(&s);
	return st;
}
