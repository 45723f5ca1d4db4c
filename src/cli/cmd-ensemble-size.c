/*
 * cmd-ensemble-size.c - `size N ... --ensemble M': the least receiver for
 * each member of the ensemble, per mode, as nearest-rank percentiles, so
 * that p90 is a volume enough for 90 % of the members, each with its 95 %
 * interval from order statistics; as text, as tables (--csv: a row per
 * mode and member, the drawn factors as factors; --summary: a row per
 * mode) and as named answers (size.ensemble.MODE.*).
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

#define ENS_SIZE_MODES 32

/* Every mode's ensemble, for the tables after the last. */
typedef struct ens_size_out {
	int n;
	const char *mode[ENS_SIZE_MODES];
	as_ens_size s[ENS_SIZE_MODES];
} ens_size_out;

/* The quantiles the tables give, and whether each has an interval. */
static const struct {
	const char *name;
	double p;
	int ci;
} ens_qs[] = {
	{ "min", 1e-9, 0 }, { "p10", 0.1, 1 }, { "p50", 0.5, 1 },
	{ "p90", 0.9, 1 }, { "max", 1.0, 0 },
};
#define ENS_NQ ((int)(sizeof ens_qs / sizeof ens_qs[0]))

/* A volume, or ">V" for a member that even v_max did not satisfy. */
static void
ens_volume(char *buf, size_t len, double v, double v_max)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else if (isinf(v))
		snprintf(buf, len, ">%g", v_max);
	else
		snprintf(buf, len, "%.4f", v);
}

static void
ens_size_line(cmd_ctx *ctx, const char *mode, const as_size_opts *o,
              const as_ens_size *s)
{
	static const double q[] = { 0.0, 0.1, 0.5, 0.9, 1.0 };
	char v[16];

	ctx_printf(ctx, "%-8s  %7d  %5d", mode, s->n, s->found);
	for (int k = 0; k < 5; k++) {
		ens_volume(v, sizeof v, as_ens_quantile(s->volume, s->n,
		           q[k] > 0 ? q[k] : 1e-9), o->v_max);
		ctx_printf(ctx, "  %7s", v);
	}
	ctx_printf(ctx, "\n");
}

/* One mode's ensemble; CMD_OK (an interruption said, s->n members),
 * CMD_ERROR reported. */
static int
ens_size_mode(cmd_ctx *ctx, const cmd_ens *e, const as_size_opts *o,
              const char *mode, int no_faults, as_ens_size *s)
{
	as_scenario *sc = as_scenario_dup(ctx->ses.sc);
	char err[512] = "out of memory";
	ens_progress prog;
	as_ens_opts eo;
	int st = sc == NULL ? -1 : 0;

	memset(s, 0, sizeof *s);
	if (st == 0 && no_faults)
		as_scenario_fault_clear(sc, -1, NULL, 0);
	if (st == 0 && mode != NULL)
		st = as_scenario_set(sc, "control.mode", mode, err, sizeof err);
	ens_opts(ctx, e, "size", &prog, &eo);
	if (st == 0)
		st = as_ens_size_run(sc, o, &eo, s, err, sizeof err);
	as_scenario_free(sc);
	if (st != 0 && ens_failed(ctx, "size", st, err))
		return CMD_ERROR;
	return CMD_OK;
}

/* The quantiles' 95 % intervals, a line per mode below the table. */
static void
ens_size_ci_line(cmd_ctx *ctx, const char *mode, const as_size_opts *o,
                 const as_ens_size *s)
{
	char a[16], b[16];
	double lo, hi;

	as_wilson(s->found, s->n, AS_Z95, &lo, &hi);
	ctx_printf(ctx, "%-8s  found %.0f .. %.0f %%", mode, 100.0 * lo,
	           100.0 * hi);
	for (int k = 0; k < ENS_NQ; k++) {
		double q;

		if (!ens_qs[k].ci)
			continue;
		ens_quantile_ci(s->volume, s->n, ens_qs[k].p, &q, &lo, &hi);
		ens_volume(a, sizeof a, lo, o->v_max);
		ens_volume(b, sizeof b, hi, o->v_max);
		if (isnan(lo))
			ctx_printf(ctx, ", %s -", ens_qs[k].name);
		else
			ctx_printf(ctx, ", %s %s .. %s", ens_qs[k].name, a, b);
	}
	ctx_printf(ctx, " m3\n");
}

static int
ens_size_rows(FILE *fp, const void *a, const void *b)
{
	const ens_size_out *t = a;

	(void)b;
	fprintf(fp, "mode,member");
	ens_csv_factor_header(fp);
	fprintf(fp, ",found,volume_m3\n");
	for (int m = 0; m < t->n; m++) {
		const as_ens_size *s = &t->s[m];

		for (int i = 0; i < s->n; i++) {
			double v = s->volume[i];

			csv_put_field(fp, t->mode[m]);
			fprintf(fp, ",%d", i + 1);
			ens_csv_factor_cells(fp, s->factor + (size_t)i *
			                     (size_t)s->nbounds, s->nbounds);
			fprintf(fp, ",%d,", isfinite(v));
			csv_put_number(fp, isfinite(v) ? v : NAN);
			fputc('\n', fp);
		}
	}
	return ferror(fp) ? -1 : 0;
}

static int
ens_size_summary(FILE *fp, const void *a, const void *b)
{
	const ens_size_out *t = a;

	(void)b;
	fprintf(fp, "mode,members,found,found_rate,found_rate_lo,"
	        "found_rate_hi");
	for (int k = 0; k < ENS_NQ; k++)
		fprintf(fp, ens_qs[k].ci ? ",%s_m3,%s_lo_m3,%s_hi_m3" : ",%s_m3",
		        ens_qs[k].name, ens_qs[k].name, ens_qs[k].name);
	fputc('\n', fp);
	for (int m = 0; m < t->n; m++) {
		const as_ens_size *s = &t->s[m];
		double lo, hi, q;

		as_wilson(s->found, s->n, AS_Z95, &lo, &hi);
		csv_put_field(fp, t->mode[m]);
		fprintf(fp, ",%d,%d,%.6g,%.6g,%.6g", s->n, s->found,
		        s->n > 0 ? (double)s->found / s->n : NAN, lo, hi);
		for (int k = 0; k < ENS_NQ; k++) {
			ens_quantile_ci(s->volume, s->n, ens_qs[k].p, &q, &lo, &hi);
			fputc(',', fp);
			csv_put_number(fp, q);
			if (!ens_qs[k].ci)
				continue;
			fputc(',', fp);
			csv_put_number(fp, lo);
			fputc(',', fp);
			csv_put_number(fp, hi);
		}
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}

/* size.ensemble.members, then per mode size.ensemble.MODE.found,
 * .found_rate (_lo, _hi: Wilson 95 %) and .volume_m3.QUANTILE. */
static void
ens_size_answers(cmd_ctx *ctx, const ens_size_out *t)
{
	ses_answers *a = &ctx->ses.answers;
	char stem[ANSWER_NAME_MAX], name[ANSWER_NAME_MAX + 16];

	answers_forget(a, "size");
	answers_set(a, "size.ensemble.members", t->n > 0 ? t->s[0].n : 0, "");
	for (int m = 0; m < t->n; m++) {
		const as_ens_size *s = &t->s[m];
		double lo, hi;

		as_wilson(s->found, s->n, AS_Z95, &lo, &hi);
		snprintf(stem, sizeof stem, "size.ensemble.%s", t->mode[m]);
		snprintf(name, sizeof name, "%s.found", stem);
		answers_set(a, name, s->found, "");
		snprintf(name, sizeof name, "%s.found_rate", stem);
		answers_set(a, name, s->n > 0 ? (double)s->found / s->n : NAN, "");
		snprintf(name, sizeof name, "%s.found_rate_lo", stem);
		answers_set(a, name, lo, "");
		snprintf(name, sizeof name, "%s.found_rate_hi", stem);
		answers_set(a, name, hi, "");
		snprintf(name, sizeof name, "%s.volume_m3", stem);
		ens_answer_quantiles(a, name, s->volume, s->n, "m3");
	}
}

/* The text, then the tables; the answers kept. */
static int
ens_size_print(cmd_ctx *ctx, const cmd_ens *e, const as_size_opts *o,
               const ens_size_out *t, const char *p, const char *logic,
               int no_faults, study_out *so)
{
	as_scenario *own;
	const as_scenario *sc;

	ens_size_answers(ctx, t);
	if ((sc = cmd_fault_scenario(ctx, "size", no_faults, &own)) == NULL)
		return CMD_ERROR;
	study_out_begin(ctx, so);
	ctx_printf(ctx, "size: least tank.volume for %d consecutive starts "
	           "from %s, fuel.logic %s; bisection to %g l\n", o->starts, p,
	           logic, o->tol * 1e3);
	cmd_faults_line(ctx, sc, no_faults, 0);
	as_scenario_free(own);
	ens_header(ctx, e, t->n > 0 ? t->s[0].n : 0, 0);
	ctx_printf(ctx, "mode      members  found   min_m3   p10_m3   p50_m3   "
	           "p90_m3   max_m3\n");
	for (int m = 0; m < t->n; m++)
		ens_size_line(ctx, t->mode[m], o, &t->s[m]);
	ctx_printf(ctx, "pN: the least volume enough for N %% of the members "
	           "(nearest rank, a member's own answer); >%g: not within "
	           "%g m3\n", o->v_max, o->v_max);
	ctx_printf(ctx, "95 %% intervals (found: Wilson; pN: order "
	           "statistics, -: too few members):\n");
	for (int m = 0; m < t->n; m++)
		ens_size_ci_line(ctx, t->mode[m], o, &t->s[m]);
	return study_out_write(ctx, so, "size", ens_size_rows,
	                       ens_size_summary, t, NULL);
}

int
cmd_ens_size(cmd_ctx *ctx, const cmd_ens *e, const as_size_opts *o,
             const char *const *modes, int nmodes, int no_faults,
             study_out *so)
{
	char logic[64], mode0[64], p[64];
	int n = nmodes > 0 ? nmodes : 1, st = CMD_OK, cut = 0;
	ens_size_out *t = calloc(1, sizeof *t);

	if (t == NULL)
		return ctx_error(ctx, "size --ensemble: out of memory");
	if (isnan(o->p_from))
		as_scenario_format(ctx->ses.sc, "tank.pressure", p, sizeof p);
	else
		snprintf(p, sizeof p, "%g bar", o->p_from / 1e5);
	as_scenario_format(ctx->ses.sc, "fuel.logic", logic, sizeof logic);
	as_scenario_format(ctx->ses.sc, "control.mode", mode0, sizeof mode0);
	/* every mode first, so that the text, the tables and the answers
	 * are all of the same members */
	for (int i = 0; i < n && i < ENS_SIZE_MODES; i++) {
		as_ens_size *s = &t->s[t->n];

		t->mode[t->n] = nmodes > 0 ? modes[i] : mode0;
		st = ens_size_mode(ctx, e, o, nmodes > 0 ? modes[i] : NULL,
		                   no_faults, s);
		cut = s->interrupted;
		if (st == CMD_OK && s->n > 0)
			t->n++;
		else
			as_ens_size_free(s);
		if (st != CMD_OK || cut)
			break;   /* Ctrl-C: the modes after it are not begun */
	}
	if (st == CMD_OK)
		st = ens_size_print(ctx, e, o, t, p, logic, no_faults, so);
	for (int m = 0; m < t->n; m++)
		as_ens_size_free(&t->s[m]);
	free(t);
	return st;
}
