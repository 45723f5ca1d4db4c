/*
 * cmd-ensemble-campaign.c - `campaign --ensemble N': the campaign's
 * spread over the members (starts per receiver as counts of members, each
 * count's share with its Wilson interval, the air per start), as text,
 * as tables (--csv: a row per member, its drawn factors as factors;
 * --summary: a row per count of starts) and as named answers.
 */
#include "cli/cmd-ensemble.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "airstart/stats.h"
#include "cli/answers.h"
#include "cli/cmd.h"
#include "cli/cmd-ensemble-impl.h"
#include "cli/csv_put.h"

/* What the tables are made of: the members and their counts' bins. */
typedef struct ens_camp_out {
	const as_ens_campaign *c;
	const as_ens_bin *bins;
	int nbins;
} ens_camp_out;

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

void
ens_quantile_ci(const double *v, int n, double p, double *q, double *lo,
                double *hi)
{
	double *s = malloc((size_t)(n > 0 ? n : 1) * sizeof *s);
	int k = 0;

	*q = as_ens_quantile(v, n, p);
	*lo = *hi = NAN;
	if (s == NULL)
		return;
	for (int i = 0; i < n; i++)   /* the NaNs left out, as the quantile */
		if (!isnan(v[i]))
			s[k++] = v[i];
	qsort(s, (size_t)k, sizeof *s, cmp_double);
	if (p < 1.0)
		(void)as_quantile_interval(s, k, p, 0.95, lo, hi);
	free(s);
}

static int
ens_camp_rows(FILE *fp, const void *a, const void *b)
{
	const as_ens_campaign *c = ((const ens_camp_out *)a)->c;

	(void)b;
	fprintf(fp, "member");
	ens_csv_factor_header(fp);
	fprintf(fp, ",starts_ok,starts,air_used_kg,air_per_start_kg\n");
	for (int i = 0; i < c->n; i++) {
		fprintf(fp, "%d", i + 1);
		ens_csv_factor_cells(fp, c->factor + (size_t)i *
		                     (size_t)c->nbounds, c->nbounds);
		fprintf(fp, ",%d,%d,", c->starts_ok[i], c->starts[i]);
		csv_put_number(fp, c->air_kg[i]);
		fputc(',', fp);
		csv_put_number(fp, c->air_per_start_kg[i]);
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}

static int
ens_camp_summary(FILE *fp, const void *a, const void *b)
{
	const ens_camp_out *t = a;

	(void)b;
	fprintf(fp, "starts_ok,members,fraction,fraction_lo,fraction_hi\n");
	for (int k = 0; k < t->nbins; k++) {
		double lo, hi;

		as_wilson(t->bins[k].count, t->c->n, AS_Z95, &lo, &hi);
		fprintf(fp, "%d,%d,%.6g,%.6g,%.6g\n", t->bins[k].value,
		        t->bins[k].count, (double)t->bins[k].count / t->c->n, lo,
		        hi);
	}
	return ferror(fp) ? -1 : 0;
}

/* STUDY.FIGURE.min, .p10 (_lo, _hi), .p50 (...), .p90 (...), .max: the
 * ensemble's quantiles of v with their 95 % intervals, in unit; an
 * infinite one (beyond the search) is not reached, NaN. */
void
ens_answer_quantiles(ses_answers *t, const char *stem, const double *v,
                     int n, const char *unit)
{
	static const struct { const char *name; double p; } qs[] = {
		{ "min", 1e-9 }, { "p10", 0.1 }, { "p50", 0.5 }, { "p90", 0.9 },
		{ "max", 1.0 },
	};
	char name[ANSWER_NAME_MAX + 8];

	for (size_t k = 0; k < sizeof qs / sizeof qs[0]; k++) {
		double q, lo, hi;

		ens_quantile_ci(v, n, qs[k].p, &q, &lo, &hi);
		snprintf(name, sizeof name, "%s.%s", stem, qs[k].name);
		answers_set(t, name, isinf(q) ? NAN : q, unit);
		if (qs[k].p <= 1e-9 || qs[k].p >= 1.0)
			continue;
		snprintf(name, sizeof name, "%s.%s_lo", stem, qs[k].name);
		answers_set(t, name, isinf(lo) ? NAN : lo, unit);
		snprintf(name, sizeof name, "%s.%s_hi", stem, qs[k].name);
		answers_set(t, name, isinf(hi) ? NAN : hi, unit);
	}
}

static void
ens_camp_answers(cmd_ctx *ctx, const as_ens_campaign *c)
{
	ses_answers *t = &ctx->ses.answers;
	double *ok = malloc((size_t)(c->n > 0 ? c->n : 1) * sizeof *ok);

	answers_forget(t, "campaign");
	answers_set(t, "campaign.ensemble.members", c->n, "");
	if (ok == NULL)
		return;
	for (int i = 0; i < c->n; i++)
		ok[i] = c->starts_ok[i];
	ens_answer_quantiles(t, "campaign.ensemble.starts_ok", ok, c->n, "");
	ens_answer_quantiles(t, "campaign.ensemble.air_per_start_kg",
	                     c->air_per_start_kg, c->n, "kg");
	free(ok);
}

static void
ens_campaign_table(cmd_ctx *ctx, const as_ens_campaign *c,
                   const as_ens_bin *bins, int nbins, int max)
{
	const double *a = c->air_per_start_kg;
	int at_max = 0;

	ctx_printf(ctx, "starts per receiver:");
	for (int b = 0; b < nbins; b++)
		ctx_printf(ctx, "%s %d in %.0f %% (%d/%d)", b ? "," : "",
		           bins[b].value, 100.0 * bins[b].count / c->n,
		           bins[b].count, c->n);
	ctx_printf(ctx, "\n95 %% Wilson intervals:");
	for (int b = 0; b < nbins; b++) {
		double lo, hi;

		as_wilson(bins[b].count, c->n, AS_Z95, &lo, &hi);
		ctx_printf(ctx, "%s %d in %.0f .. %.0f %%", b ? "," : "",
		           bins[b].value, 100.0 * lo, 100.0 * hi);
	}
	if (isnan(as_ens_quantile(a, c->n, 0.5)))
		ctx_printf(ctx, "\nair per start: - (no member started)\n");
	else
		ctx_printf(ctx, "\nair per start: min %.3f kg, median %.3f kg, "
		           "max %.3f kg (each member's successful starts' mean)\n",
		           as_ens_quantile(a, c->n, 1e-9),
		           as_ens_quantile(a, c->n, 0.5),
		           as_ens_quantile(a, c->n, 1.0));
	/* a member that ran --max starts was cut there: its count is a floor
	 * (one that ended without a failure was refused by the low-air
	 * interlock, as the start button would) */
	for (int i = 0; i < c->n; i++)
		at_max += c->starts[i] >= max;
	if (at_max > 0)
		ctx_printf(ctx, "%d of %d members reached --max %d starts without "
		           "a failure: the receiver holds at least that\n", at_max,
		           c->n, max);
}

int
cmd_ens_campaign(cmd_ctx *ctx, const cmd_ens *e, const as_campaign_opts *o,
                 int no_faults, study_out *so)
{
	as_scenario *own;
	const as_scenario *sc = cmd_fault_scenario(ctx, "campaign", no_faults,
	                                           &own);
	as_ens_bin *bins = NULL;
	as_ens_campaign c;
	ens_progress prog;
	as_ens_opts eo;
	char err[512];
	int st, nbins;

	if (sc == NULL)
		return CMD_ERROR;
	ens_opts(ctx, e, "campaign", &prog, &eo);
	st = as_ens_campaign_run(sc, o, &eo, &c, err, sizeof err);
	if (st != 0 && ens_failed(ctx, "campaign", st, err)) {
		as_scenario_free(own);
		as_ens_campaign_free(&c);
		return CMD_ERROR;
	}
	study_out_begin(ctx, so);
	cmd_faults_line(ctx, sc, no_faults, 0);
	as_scenario_free(own);
	ens_header(ctx, e, c.n, 0);
	/* a bin per member at most: every count is kept */
	bins = calloc((size_t)c.n + 1, sizeof *bins);
	if (bins == NULL) {
		study_out_end(ctx, so);
		as_ens_campaign_free(&c);
		return ctx_error(ctx, "campaign --ensemble: out of memory");
	}
	nbins = as_ens_histogram(c.starts_ok, c.n, bins, c.n);
	ens_camp_answers(ctx, &c);
	if (c.n == 0) {
		ctx_printf(ctx, "campaign --ensemble: no member completed\n");
		study_out_end(ctx, so);
		st = CMD_OK;
	} else {
		ens_camp_out t = { &c, bins, nbins };

		ens_campaign_table(ctx, &c, bins, nbins, o->max_starts);
		st = study_out_write(ctx, so, "campaign", ens_camp_rows,
		                     ens_camp_summary, &t, NULL);
	}
	free(bins);
	as_ens_campaign_free(&c);
	return st;
}
