/*
 * cmd-compare.c - `compare MODE...': the current scenario under several
 * control modes side by side, a row per crankshaft revolution (time,
 * speed, bottle pressure, air used, purge progress, valve opening and the
 * pressure-control valve's set point for each mode), then the metrics of
 * every mode.  The same across designs rather than modes: `compare
 * NAME=V1,V2...' (the scenario with one parameter at each value) or
 * `compare A.ini B.ini...' (scenario files, each as it is).  The tables
 * of --csv and --summary and the answers are cmd-compare-csv.c's.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "cli/cmd-compare-csv.h"
#include "cli/cmd-opt.h"
#include "cli/plot-store.h"
#include "cli/study-csv.h"
#include "cli/report-html.h"
#include "airstart/physics.h"

static int cmp_compare(cmd_ctx *, int, char **);

#define CMP_DEFAULT_REVS 100

static const cmd_opt cmp_opt_revs = {
	.name = "--revs", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = 1, .hi = 100000,
	.help = "at most N crankshaft revolutions (default 100)",
};
static const cmd_opt *const cmp_opts[] = {
	&study_opt_csv, &study_opt_summary, &cmp_opt_revs, &cmd_opt_no_faults,
	NULL
};

const cmd_entry cmd_compare_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"compare", NULL, "campaigns", 1, -1, "MODE... [OPTION...]",
	"control modes side by side, a row per revolution; or designs: "
	"NAME=V1,V2... or FILE.ini...",
	cmp_compare,
	cpl_args_compare, cmp_opts
};

/* The text's width and decimals of each column (cmp_col_names). */
static const struct {
	int width, decimals;
} cmp_cols[CMP_NCOLS] = {
	{ 7, 3 }, { 9, 1 }, { 10, 3 }, { 11, 4 }, { 9, 1 }, { 9, 1 },
	{ 12, 3 },
};

static void
cmp_header(cmd_ctx *ctx, const as_compare *c)
{
	int m, k, group = 0;

	for (k = 0; k < CMP_NCOLS; k++)
		group += 2 + cmp_cols[k].width;
	ctx_printf(ctx, "%5s", "");
	for (m = 0; m < c->nmodes; m++)
		ctx_printf(ctx, "  %-*s", m + 1 < c->nmodes ? group - 2 : 0,
		           c->mode[m]);
	ctx_printf(ctx, "\n%5s", "rev");
	for (m = 0; m < c->nmodes; m++)
		for (k = 0; k < CMP_NCOLS; k++)
			ctx_printf(ctx, "  %*s", cmp_cols[k].width, cmp_col_names[k]);
	ctx_printf(ctx, "\n");
}

static void
cmp_rows(cmd_ctx *ctx, const as_compare *c)
{
	double v[CMP_NCOLS];

	for (int r = 0; r <= c->nrevs; r++) {
		ctx_printf(ctx, "%5d", r);
		for (int m = 0; m < c->nmodes; m++) {
			const as_sample *s = as_compare_at(c, r, m);

			if (s != NULL)
				cmp_values(s, v);
			for (int k = 0; k < CMP_NCOLS; k++) {
				if (s != NULL && !isnan(v[k]))
					ctx_printf(ctx, "  %*.*f", cmp_cols[k].width,
					           cmp_cols[k].decimals, v[k]);
				else
					ctx_printf(ctx, "  %*s", cmp_cols[k].width, "");
			}
		}
		ctx_printf(ctx, "\n");
	}
}

/* A metric of one mode as text, "-" when not reached. */
static void
cmp_metric(const as_metrics *m, const char *name, char *buf, size_t len)
{
	const char *text = NULL;
	double v = NAN;

	if (as_metric_get(m, name, &v, &text) == 2)
		snprintf(buf, len, "%s", text != NULL && *text ? text : "-");
	else if (isnan(v))
		snprintf(buf, len, "-");
	else
		snprintf(buf, len, "%.6g", v);
}

/* Designs: the parameters they differ in, a line each, a column per
 * design as the metrics have them (modes differ in the mode alone). */
static void
cmp_differences(cmd_ctx *ctx, const as_compare *c, int w, int cw)
{
	if (strcmp(c->kind, "mode") == 0)
		return;
	if (c->ndiff_all == 0) {
		ctx_printf(ctx, "the designs differ in no parameter\n");
		return;
	}
	ctx_printf(ctx, "%-*s", w, "parameter");
	for (int m = 0; m < c->nmodes; m++)
		ctx_printf(ctx, "  %*s", cw, c->mode[m]);
	ctx_printf(ctx, "\n");
	for (int k = 0; k < c->ndiff; k++) {
		ctx_printf(ctx, "%-*s", w, as_param_at(c->diff[k])->name);
		for (int m = 0; m < c->nmodes; m++)
			ctx_printf(ctx, "  %*s", cw, c->diff_value[k][m]);
		ctx_printf(ctx, "\n");
	}
	if (c->ndiff_all > c->ndiff)
		ctx_printf(ctx, "(and %d parameters more)\n",
		           c->ndiff_all - c->ndiff);
	ctx_printf(ctx, "\n");
}

/* A metric per line, a column per mode (the reason last, as it is
 * long). */
static void
cmp_summary(cmd_ctx *ctx, const as_compare *c)
{
	char buf[200];
	int i, m, w = 0, n = as_metric_count(), cw = 12;

	ctx_printf(ctx, "\n");
	for (i = 0; i < n; i++)
		if ((int)strlen(as_metric_name(i)) > w)
			w = (int)strlen(as_metric_name(i));
	for (m = 0; m < c->nmodes; m++)   /* a design's label may be longer */
		if ((int)strlen(c->mode[m]) > cw)
			cw = (int)strlen(c->mode[m]);
	for (i = 0; i < c->ndiff && strcmp(c->kind, "mode") != 0; i++)
		if ((int)strlen(as_param_at(c->diff[i])->name) > w)
			w = (int)strlen(as_param_at(c->diff[i])->name);
	cmp_differences(ctx, c, w, cw);
	ctx_printf(ctx, "%-*s", w, "metric");
	for (m = 0; m < c->nmodes; m++)
		ctx_printf(ctx, "  %*s", cw, c->mode[m]);
	ctx_printf(ctx, "\n");
	for (i = 0; i < n; i++) {
		const char *name = as_metric_name(i);

		if (strcmp(name, "reason") == 0)
			continue;
		ctx_printf(ctx, "%-*s", w, name);
		for (m = 0; m < c->nmodes; m++) {
			cmp_metric(&c->metrics[m], name, buf, sizeof buf);
			ctx_printf(ctx, "  %*s", cw, buf);
		}
		ctx_printf(ctx, "\n");
	}
	for (m = 0; m < c->nmodes; m++)
		ctx_printf(ctx, "%-*s  %s: %s\n", w, m == 0 ? "reason" : "",
		           c->mode[m], c->metrics[m].reason[0] ?
		           c->metrics[m].reason : "-");
}

/* What the words name: 0 modes, 1 one parameter at several values, 2
 * scenario files; -1 (an error said) when they mix kinds. */
static int
cmp_kind(cmd_ctx *ctx, const char *const *w, int n)
{
	int kind = -1;

	for (int i = 0; i < n; i++) {
		size_t len = strlen(w[i]);
		int k = strchr(w[i], '=') != NULL ? 1 :
		        (len > 4 && strcmp(w[i] + len - 4, ".ini") == 0) ||
		        strchr(w[i], '/') != NULL ? 2 : 0;

		if (kind >= 0 && k != kind) {
			ctx_error(ctx, "compare: '%s' and '%s': compare modes, one "
			          "parameter's values (NAME=V1,V2) or scenario files "
			          "(FILE.ini), one kind at a time", w[0], w[i]);
			return -1;
		}
		kind = k;
	}
	if (kind == 1 && n > 1) {
		ctx_error(ctx, "compare: one parameter at a time: NAME=V1,V2,...");
		return -1;
	}
	return kind;
}

/* The designs of NAME=V1,V2,... on sc, or of the files: scs[] owned,
 * labels into lab[].  Returns how many, or -1 with the error said. */
static int
cmp_designs(cmd_ctx *ctx, const as_scenario *sc, int kind,
            const char *const *w, int n, int no_faults,
            as_scenario **scs, char lab[][32])
{
	char err[512], spec[512], *save = NULL, *v, name[64];
	const char *eq;
	int k = 0;

	if (kind == 2) {
		for (k = 0; k < n; k++) {
			const char *base = strrchr(w[k], '/');
			size_t len;

			if ((scs[k] = as_scenario_load(w[k], err, sizeof err)) == NULL)
				goto fail;
			if (no_faults)
				(void)as_scenario_fault_clear(scs[k], -1, err, sizeof err);
			base = base != NULL ? base + 1 : w[k];
			len = strlen(base);
			if (len > 4 && strcmp(base + len - 4, ".ini") == 0)
				len -= 4;
			snprintf(lab[k], sizeof lab[k], "%.*s", (int)(len < 31 ?
			         len : 31), base);
		}
		return k;
	}
	eq = strchr(w[0], '=');
	snprintf(name, sizeof name, "%.*s", (int)(eq - w[0]), w[0]);
	snprintf(spec, sizeof spec, "%s", eq + 1);
	for (v = strtok_r(spec, ",", &save); v != NULL;
	     v = strtok_r(NULL, ",", &save)) {
		if (k == AS_COMPARE_MAX) {
			ctx_error(ctx, "compare: at most %d values", AS_COMPARE_MAX);
			goto done;
		}
		if ((scs[k] = as_scenario_dup(sc)) == NULL) {
			snprintf(err, sizeof err, "out of memory");
			goto fail;
		}
		if (as_scenario_set(scs[k++], name, v, err, sizeof err) != 0)
			goto fail;
		snprintf(lab[k - 1], sizeof lab[0], "%.*s=%.*s", 15, name, 15, v);
	}
	if (k < 2) {
		ctx_error(ctx, "compare: %s: give two values or more, "
		          "NAME=V1,V2,...", w[0]);
		goto done;
	}
	return k;
fail:
	ctx_error(ctx, "compare: %s: %s", w[k < n ? k : 0], err);
done:
	while (k > 0)
		as_scenario_free(scs[--k]);
	return -1;
}

static int
cmp_compare(cmd_ctx *ctx, int argc, char **argv)
{
	const char *modes[AS_COMPARE_MAX];
	as_compare c;
	as_scenario *own;
	const as_scenario *sc;
	char err[256];
	int i, nmodes = 0, st, no_faults = 0, kind;
	long revs = CMP_DEFAULT_REVS;
	cmd_optval v;
	study_out so = { 0 };

	for (i = 1; i < argc; i++) {
		if (strncmp(argv[i], "--", 2) == 0) {
			if (cmd_opt_read(ctx, "compare", cmp_opts, argc, argv, &i,
			                 &v) != CMD_OK)
				return CMD_ERROR;
			if (study_out_take(&so, &v))
				continue;
			if (v.opt == &cmd_opt_no_faults)
				no_faults = 1;
			else if (v.opt == &cmp_opt_revs)
				revs = v.n;
		} else if (nmodes == AS_COMPARE_MAX)
			return ctx_error(ctx, "compare: at most %d modes",
			                 AS_COMPARE_MAX);
		else
			modes[nmodes++] = argv[i];
	}
	if (nmodes == 0)
		return cmd_usage(ctx, &cmd_compare_entry);
	if ((kind = cmp_kind(ctx, modes, nmodes)) < 0 ||
	    study_out_check(ctx, "compare", &so) != CMD_OK)
		return CMD_ERROR;
	if ((sc = cmd_fault_scenario(ctx, "compare", no_faults, &own)) == NULL)
		return CMD_ERROR;
	if (kind == 0) {
		st = as_compare_run(sc, nmodes, modes, (int)revs, ctx->interrupt,
		                    &c, err, sizeof err);
		plot_store_compare_runs(ctx, nmodes,
		                        (const as_scenario *const *)&sc, modes);
		study_out_begin(ctx, &so);
		cmd_faults_line(ctx, sc, no_faults, 0);
	} else {
		as_scenario *scs[AS_COMPARE_MAX];
		const char *labels[AS_COMPARE_MAX];
		char lab[AS_COMPARE_MAX][32];
		int n = cmp_designs(ctx, sc, kind, modes, nmodes, no_faults, scs,
		                    lab);

		if (n < 0) {
			as_scenario_free(own);
			return CMD_ERROR;
		}
		study_out_begin(ctx, &so);
		for (i = 0; i < n; i++)
			labels[i] = lab[i];
		st = as_compare_run_scenarios(n, (const as_scenario *const *)scs,
		                              labels, "design", (int)revs,
		                              ctx->interrupt, &c, err, sizeof err);
		plot_store_compare_runs(ctx, n, (const as_scenario *const *)scs,
		                        NULL);
		/* files carry their own faults: the line is the session's only
		 * for its own scenario's designs */
		cmd_faults_line(ctx, kind == 1 ? sc : scs[0], no_faults, 0);
		report_keep_designs(ctx, n, (const as_scenario *const *)scs,
		                    labels);   /* how they differ, for the page */
		for (i = 0; i < n; i++)
			as_scenario_free(scs[i]);
	}
	as_scenario_free(own);
	if (st != 0 && st != AS_CAMPAIGN_INTERRUPTED) {
		study_out_end(ctx, &so);
		return ctx_error(ctx, "%s", err);
	}
	/* Ctrl-C: the revolutions that completed, and the session goes on */
	if (st != 0)
		ctx_printf(ctx, "%scompare: %s; the metrics are those of where "
		           "each mode stood\n", ctx->io.interactive ? "\n" : "",
		           err);
	cmp_answers(ctx, &c);
	/* the revolutions as text unless they are on the output as CSV */
	if (!study_out_rows_here(&so)) {
		cmp_header(ctx, &c);
		cmp_rows(ctx, &c);
	}
	cmp_summary(ctx, &c);
	st = study_out_write(ctx, &so, "compare", cmp_csv_rows, cmp_csv_summary,
	                     &c, NULL);
	plot_store_compare(ctx, &c);
	as_compare_free(&c);
	return st;
}
