/*
 * cmd-compare.c - `compare MODE...': the current scenario under several
 * control modes side by side, a row per crankshaft revolution (time,
 * speed, bottle pressure, air used, purge progress, valve opening and the
 * pressure-control valve's set point for each mode), then the metrics of
 * every mode.  The same across designs rather than modes: `compare
 * NAME=V1,V2...' (the scenario with one parameter at each value) or
 * `compare A.ini B.ini...' (scenario files, each as it is).
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "cli/cmd-opt.h"
#include "cli/plot-store.h"
#include "cli/report-html.h"
#include "airstart/physics.h"

static int cmp_compare(cmd_ctx *, int, char **);

#define CMP_DEFAULT_REVS 100

static const cmd_opt cmp_opt_csv = {
	.name = "--csv", .kind = CMD_OPT_FLAG,
	.help = "the rows as CSV (rev, then each mode's columns), then a row "
	        "per mode with every metric",
};
static const cmd_opt cmp_opt_revs = {
	.name = "--revs", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = 1, .hi = 100000,
	.help = "at most N crankshaft revolutions (default 100)",
};
static const cmd_opt *const cmp_opts[] = {
	&cmp_opt_csv, &cmp_opt_revs, &cmd_opt_no_faults, NULL
};

const cmd_entry cmd_compare_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"compare", NULL, "campaigns", 1, -1, "MODE... [OPTION...]",
	"control modes side by side, a row per revolution; or designs: "
	"NAME=V1,V2... or FILE.ini...",
	cmp_compare,
	cpl_args_compare, cmp_opts
};

/* The columns of one mode, in the units their names carry. */
static const struct {
	const char *name;
	int width, decimals;
} cmp_cols[] = {
	{ "t_s", 7, 3 }, { "speed_rpm", 9, 1 }, { "bottle_bar", 10, 3 },
	{ "air_used_kg", 11, 4 }, { "purge_pct", 9, 1 }, { "valve_pct", 9, 1 },
	{ "setpoint_bar", 12, 3 },
};
#define CMP_NCOLS ((int)(sizeof cmp_cols / sizeof cmp_cols[0]))

static void
cmp_values(const as_sample *s, double v[CMP_NCOLS])
{
	v[0] = s->t;
	v[1] = s->speed * AS_RPM;
	v[2] = s->p_tank / 1e5;
	v[3] = s->air_used;
	v[4] = 100.0 * s->purge;
	v[5] = 100.0 * s->valve;
	/* for the pressure-control modes the set point is the number that
	 * moves; onoff has none (INFINITY), a blank */
	v[6] = isfinite(s->setpoint) ? s->setpoint / 1e5 : NAN;
}

static void
cmp_header(cmd_ctx *ctx, const as_compare *c, int csv)
{
	int m, k, group = 0;

	for (k = 0; k < CMP_NCOLS; k++)
		group += 2 + cmp_cols[k].width;
	if (!csv) {
		ctx_printf(ctx, "%5s", "");
		for (m = 0; m < c->nmodes; m++)
			ctx_printf(ctx, "  %-*s", m + 1 < c->nmodes ? group - 2 : 0,
			           c->mode[m]);
		ctx_printf(ctx, "\n");
	}
	ctx_printf(ctx, "%*s", csv ? 0 : 5, "rev");
	for (m = 0; m < c->nmodes; m++) {
		for (k = 0; k < CMP_NCOLS; k++) {
			if (csv)
				ctx_printf(ctx, ",%s.%s", c->mode[m], cmp_cols[k].name);
			else
				ctx_printf(ctx, "  %*s", cmp_cols[k].width,
				           cmp_cols[k].name);
		}
	}
	ctx_printf(ctx, "\n");
}

static void
cmp_rows(cmd_ctx *ctx, const as_compare *c, int csv)
{
	double v[CMP_NCOLS];

	for (int r = 0; r <= c->nrevs; r++) {
		ctx_printf(ctx, "%*d", csv ? 0 : 5, r);
		for (int m = 0; m < c->nmodes; m++) {
			const as_sample *s = as_compare_at(c, r, m);

			if (s != NULL)
				cmp_values(s, v);
			for (int k = 0; k < CMP_NCOLS; k++) {
				if (csv && s != NULL && !isnan(v[k]))
					ctx_printf(ctx, ",%.6g", v[k]);
				else if (csv)
					ctx_printf(ctx, ",");
				else if (s != NULL && !isnan(v[k]))
					ctx_printf(ctx, "  %*.*f", cmp_cols[k].width,
					           cmp_cols[k].decimals, v[k]);
				else
					ctx_printf(ctx, "  %*s", cmp_cols[k].width, "");
			}
		}
		ctx_printf(ctx, "\n");
	}
}

/* A metric of one mode as text: "-" (table) or "" (CSV) when not
 * reached, words quoted for CSV when they need it. */
static void
cmp_metric(const as_metrics *m, const char *name, int csv, char *buf,
           size_t len)
{
	const char *text = NULL;
	double v = NAN;

	if (as_metric_get(m, name, &v, &text) == 2) {
		if (csv && text != NULL && strpbrk(text, ",\"") != NULL)
			snprintf(buf, len, "\"%s\"", text);   /* no '"' in reasons */
		else
			snprintf(buf, len, "%s", text != NULL && *text ? text :
			         csv ? "" : "-");
	} else if (isnan(v)) {
		snprintf(buf, len, "%s", csv ? "" : "-");
	} else {
		snprintf(buf, len, "%.6g", v);
	}
}

/* Table: a metric per line, a column per mode (the reason last, as it
 * is long).  CSV: a row per mode, `mode' first, as report --csv. */
static void
cmp_summary(cmd_ctx *ctx, const as_compare *c, int csv)
{
	char buf[200];
	int i, m, w = 0, n = as_metric_count(), cw = 12;

	ctx_printf(ctx, "\n");
	if (csv) {
		ctx_printf(ctx, "mode");
		for (i = 0; i < n; i++)
			ctx_printf(ctx, ",%s", as_metric_name(i));
		ctx_printf(ctx, "\n");
		for (m = 0; m < c->nmodes; m++) {
			ctx_printf(ctx, "%s", c->mode[m]);
			for (i = 0; i < n; i++) {
				cmp_metric(&c->metrics[m], as_metric_name(i), 1, buf,
				           sizeof buf);
				ctx_printf(ctx, ",%s", buf);
			}
			ctx_printf(ctx, "\n");
		}
		return;
	}
	for (i = 0; i < n; i++)
		if ((int)strlen(as_metric_name(i)) > w)
			w = (int)strlen(as_metric_name(i));
	for (m = 0; m < c->nmodes; m++)   /* a design's label may be longer */
		if ((int)strlen(c->mode[m]) > cw)
			cw = (int)strlen(c->mode[m]);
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
			cmp_metric(&c->metrics[m], name, 0, buf, sizeof buf);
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
	int i, nmodes = 0, csv = 0, st, no_faults = 0, kind;
	long revs = CMP_DEFAULT_REVS;
	cmd_optval v;

	for (i = 1; i < argc; i++) {
		if (strncmp(argv[i], "--", 2) == 0) {
			if (cmd_opt_read(ctx, "compare", cmp_opts, argc, argv, &i,
			                 &v) != CMD_OK)
				return CMD_ERROR;
			if (v.opt == &cmp_opt_csv)
				csv = 1;
			else if (v.opt == &cmd_opt_no_faults)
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
	if ((kind = cmp_kind(ctx, modes, nmodes)) < 0)
		return CMD_ERROR;
	if ((sc = cmd_fault_scenario(ctx, "compare", no_faults, &own)) == NULL)
		return CMD_ERROR;
	if (kind == 0) {
		st = as_compare_run(sc, nmodes, modes, (int)revs, ctx->interrupt,
		                    &c, err, sizeof err);
		cmd_faults_line(ctx, sc, no_faults, csv);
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
		for (i = 0; i < n; i++)
			labels[i] = lab[i];
		st = as_compare_run_scenarios(n, (const as_scenario *const *)scs,
		                              labels, "design", (int)revs,
		                              ctx->interrupt, &c, err, sizeof err);
		/* files carry their own faults: the line is the session's only
		 * for its own scenario's designs */
		cmd_faults_line(ctx, kind == 1 ? sc : scs[0], no_faults, csv);
		report_keep_designs(ctx, n, (const as_scenario *const *)scs,
		                    labels);   /* how they differ, for the page */
		for (i = 0; i < n; i++)
			as_scenario_free(scs[i]);
	}
	as_scenario_free(own);
	if (st != 0 && st != AS_CAMPAIGN_INTERRUPTED)
		return ctx_error(ctx, "%s", err);
	/* Ctrl-C: the revolutions that completed, and the session goes on */
	if (st != 0)
		ctx_printf(ctx, "%scompare: %s; the metrics are those of where "
		           "each mode stood\n", ctx->io.interactive ? "\n" : "",
		           err);
	cmp_header(ctx, &c, csv);
	cmp_rows(ctx, &c, csv);
	cmp_summary(ctx, &c, csv);
	plot_store_compare(ctx, &c);
	as_compare_free(&c);
	return CMD_OK;
}
