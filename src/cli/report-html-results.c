/*
 * report-html-results.c - the report page's sections for what the session
 * keeps of its last compare, campaign and sweep (plot-store.c), and its
 * plots: each one the figure `plot' builds (plot-cmd.h), written by the
 * plot library's SVG writer into memory and put inline in the page.
 */
#include "cli/report-html.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli/html.h"
#include "cli/plot-cmd.h"
#include "cli/plot-store.h"
#include "plot/plot.h"

/* The size `plot --svg' writes; the page's CSS scales it down. */
#define RH_SVG_W 800
#define RH_SVG_H 500
/* Rows of a sweep shown in its table; the plots have them all. */
#define RH_SWEEP_ROWS 50
#define RH_MAX_WORDS 8

/* The metrics a campaign's table shows for each start, as its own table
 * on the terminal does. */
static const char *const rh_camp_cols[] = {
	"bottle_start_bar", "bottle_drop_bar", "air_used_kg", "t_fuel_on_s",
	"purge_volumes", "max_purge_rpm"
};
#define RH_CAMP_NCOLS ((int)(sizeof rh_camp_cols / sizeof rh_camp_cols[0]))

/* The figures of a sweep, the first of these its CSV has. */
static const char *const rh_sweep_metrics[] = {
	"starts_ok", "air_used_kg", "t_fuel_on_s"
};
#define RH_SWEEP_NMETRICS \
	((int)(sizeof rh_sweep_metrics / sizeof rh_sweep_metrics[0]))

/*
 * plot_build reports its refusals (no point, too many groups) through the
 * session's error channel; here they are the page's note instead, so the
 * channel is pointed at memory for the call and put back.  The message
 * without its "error: " lead goes to why.  CMD_OK or CMD_ERROR.
 */
static int
rh_build(cmd_ctx *ctx, int argc, char **argv, plot_fig *f, char *why,
         size_t len)
{
	FILE *was_err = ctx->io.err, *mf;
	const char *was_source = ctx->io.source;
	char *msg = NULL;
	size_t n = 0;
	plot_req o;
	int st;

	if ((mf = open_memstream(&msg, &n)) == NULL) {
		snprintf(why, len, "out of memory");
		return CMD_ERROR;
	}
	ctx->io.err = mf;
	ctx->io.source = NULL;
	st = plot_build(ctx, argc, argv, &o, f);
	ctx->io.err = was_err;
	ctx->io.source = was_source;
	fclose(mf);
	if (st != CMD_OK && msg != NULL) {
		const char *m = strncmp(msg, "error: ", 7) == 0 ? msg + 7 : msg;

		snprintf(why, len, "%.*s", (int)strcspn(m, "\n"), m);
	} else if (st != CMD_OK) {
		snprintf(why, len, "out of memory");
	}
	free(msg);
	return st;
}

/* f as an SVG element: the writer's document without its XML
 * declaration, which has no place inside HTML.  0, or -1. */
static int
rh_svg(FILE *fp, const plot_fig *f)
{
	char *doc = NULL;
	size_t n = 0;
	FILE *mf = open_memstream(&doc, &n);
	const char *at;
	int bad;

	if (mf == NULL)
		return -1;
	bad = plot_write_svg(mf, f, RH_SVG_W, RH_SVG_H) != 0;
	bad |= fclose(mf) != 0;
	if (!bad && doc != NULL && (at = strstr(doc, "<svg")) != NULL)
		fputs(at, fp);
	else
		bad = 1;
	free(doc);
	return bad ? -1 : 0;
}

int
rh_plot(FILE *fp, cmd_ctx *ctx, const char *words)
{
	char buf[256], *argv[RH_MAX_WORDS], *save = NULL, why[600];
	int argc = 0, ok;
	plot_fig f;

	snprintf(buf, sizeof buf, "%s", words);
	for (char *w = strtok_r(buf, " ", &save); w != NULL &&
	     argc < RH_MAX_WORDS; w = strtok_r(NULL, " ", &save))
		argv[argc++] = w;
	if (rh_build(ctx, argc, argv, &f, why, sizeof why) != CMD_OK) {
		fputs("<p class=\"note\">", fp);
		/* the message names the plot ("plot sweep: ...") */
		html_textf(fp, "No plot: %s.", why);
		fputs("</p>\n", fp);
		return 0;
	}
	fputs("<figure class=\"plot\">\n", fp);
	ok = rh_svg(fp, &f) == 0;
	if (!ok)
		fputs("<p class=\"note\">The plot could not be drawn (out of "
		      "memory).</p>\n", fp);
	fputs("<figcaption>", fp);
	html_text(fp, f.title);
	fputs("</figcaption>\n</figure>\n", fp);
	plot_free(&f);
	return ok;
}

int
rh_have_results(const cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;

	return ps != NULL && (ps->have_compare || ps->have_campaign ||
	                      ps->have_sweep);
}

/* A metric per row, a column per mode or design, its unit beside it. */
static void
rh_compare_metrics(FILE *fp, const plot_store *ps)
{
	char val[200];

	fputs("<table class=\"metrics\">\n<tr><th>metric</th><th>unit</th>",
	      fp);
	for (int m = 0; m < ps->nmodes; m++)
		html_th(fp, ps->mode[m]);
	fputs("</tr>\n", fp);
	for (int i = 0; i < as_metric_count(); i++) {
		fputs("<tr><td>", fp);
		html_text(fp, as_metric_name(i));
		fputs("</td><td>", fp);
		html_text(fp, as_metric_unit(i));
		fputs("</td>", fp);
		for (int m = 0; m < ps->nmodes; m++) {
			int num = rh_metric_value(&ps->cmp_metrics[m], i, val,
			                          sizeof val);

			fprintf(fp, "<td%s>", num ? " class=\"num\"" : "");
			html_text(fp, val);
			fputs("</td>", fp);
		}
		fputs("</tr>\n", fp);
	}
	fputs("</table>\n", fp);
}

/* Whether the kept designs are the last compare's: the same labels. */
static int
rh_designs_kept(const cmd_ctx *ctx)
{
	const report_keep *rk = ctx->report;
	const plot_store *ps = ctx->plots;

	if (rk == NULL || rk->ndesigns != ps->nmodes)
		return 0;
	for (int m = 0; m < ps->nmodes; m++)
		if (strcmp(rk->label[m], ps->mode[m]) != 0)
			return 0;
	return 1;
}

void
rh_designs(FILE *fp, const cmd_ctx *ctx)
{
	const report_keep *rk = ctx->report;

	fputs("<h3>How the designs differ</h3>\n", fp);
	if (!rh_designs_kept(ctx)) {
		fputs("<p class=\"note\">The designs' parameters were not kept."
		      "</p>\n", fp);
		return;
	}
	if (rk->ndiffs_all == 0) {
		fputs("<p>The designs are the same in every parameter and "
		      "fault.</p>\n", fp);
		return;
	}
	fputs("<table class=\"designs\">\n<tr><th>parameter</th>", fp);
	for (int m = 0; m < rk->ndesigns; m++)
		html_th(fp, rk->label[m]);
	fputs("</tr>\n", fp);
	for (int r = 0; r < rk->ndiffs; r++) {
		fputs("<tr>", fp);
		html_elem(fp, "td", rk->param[r]);
		for (int m = 0; m < rk->ndesigns; m++)
			html_elem(fp, "td", rk->value[r][m]);
		fputs("</tr>\n", fp);
	}
	fputs("</table>\n", fp);
	if (rk->ndiffs_all > rk->ndiffs)
		fprintf(fp, "<p class=\"note\">The first %d of %d parameters "
		        "that differ.</p>\n", rk->ndiffs, rk->ndiffs_all);
}

static int
rh_compare(FILE *fp, cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;
	int plots = 0;

	fputs("<section id=\"compare\">\n<h2>Compare</h2>\n<p>", fp);
	html_textf(fp, "The last compare: %d %ss side by side, %d "
	           "revolution%s.", ps->nmodes, ps->cmp_kind[0] ?
	           ps->cmp_kind : "mode", ps->nrevs, ps->nrevs == 1 ? "" : "s");
	fputs("</p>\n", fp);
	if (strcmp(ps->cmp_kind, "design") == 0)
		rh_designs(fp, ctx);
	fputs("<h3>Metrics</h3>\n", fp);
	rh_compare_metrics(fp, ps);
	rh_study_answers(fp, ctx, "compare.");
	fputs("<h3>Plots</h3>\n", fp);
	plots += rh_plot(fp, ctx, "plot compare speed");
	plots += rh_plot(fp, ctx, "plot compare bottle");
	plots += rh_plot(fp, ctx, "plot compare air");
	fputs("</section>\n", fp);
	return plots;
}

static void
rh_campaign_row(FILE *fp, int k, const as_metrics *m)
{
	char val[200];

	fprintf(fp, "<tr><td class=\"num\">%d</td>", k + 1);
	for (int c = 0; c < RH_CAMP_NCOLS; c++)
		for (int i = 0; i < as_metric_count(); i++) {
			if (strcmp(as_metric_name(i), rh_camp_cols[c]) != 0)
				continue;
			rh_metric_value(m, i, val, sizeof val);
			fputs("<td class=\"num\">", fp);
			html_text(fp, val);
			fputs("</td>", fp);
		}
	fprintf(fp, "<td>%s</td><td>", m->success ? "success" : "failure");
	html_text(fp, m->reason);
	fputs("</td></tr>\n", fp);
}

static int
rh_campaign(FILE *fp, cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;
	double air = 0.0;
	int ok = 0;

	for (int k = 0; k < ps->camp_n; k++) {
		air += ps->camp_m[k].air_used_kg;
		ok += ps->camp_ok[k] != 0;
	}
	fputs("<section id=\"campaign\">\n<h2>Campaign</h2>\n<p>", fp);
	html_textf(fp, "The last campaign%s%s: starts_ok %d of %d; air used "
	           "%.3f kg in all.", ps->camp_mode[0] ? ", in " : "",
	           ps->camp_mode, ok, ps->camp_n, air);
	fputs("</p>\n<table class=\"campaign\">\n<tr><th>start</th>", fp);
	for (int c = 0; c < RH_CAMP_NCOLS; c++)
		html_th(fp, rh_camp_cols[c]);
	fputs("<th>outcome</th><th>reason</th></tr>\n", fp);
	for (int k = 0; k < ps->camp_n; k++)
		rh_campaign_row(fp, k, &ps->camp_m[k]);
	fputs("</table>\n", fp);
	return rh_study_end(fp, ctx, "campaign.", "plot campaign");
}

/* The column of name in the kept sweep, or -1. */
static int
rh_sweep_col(const plot_store *ps, const char *name)
{
	for (int c = 0; c < ps->sw_cols; c++)
		if (strcmp(ps->sw_name[c], name) == 0)
			return c;
	return -1;
}

/* Row r's outcome: a start's word as its CSV has it, or a campaign's
 * starts that succeeded of those it made. */
static void
rh_sweep_outcome(FILE *fp, const plot_store *ps, long r)
{
	int ok = rh_sweep_col(ps, "starts_ok"), n = rh_sweep_col(ps, "starts");

	if (ps->sw_outcome != NULL) {
		html_elem(fp, "td", ps->sw_outcome[r][0] ? ps->sw_outcome[r] : "-");
	} else if (ok >= 0 && n >= 0) {
		double a = ps->sw_val[r * ps->sw_cols + ok];
		double b = ps->sw_val[r * ps->sw_cols + n];

		fputs("<td>", fp);
		if (isfinite(a) && isfinite(b))
			html_textf(fp, "%.0f of %.0f starts", a, b);
		else
			html_text(fp, "-");
		fputs("</td>", fp);
	} else {
		fputs("<td>-</td>", fp);
	}
}

/* The swept parameters as they were written, its outcome, then the
 * plotted metrics. */
static void
rh_sweep_table(FILE *fp, const plot_store *ps, const int *mc, int nm)
{
	long rows = ps->sw_rows < RH_SWEEP_ROWS ? ps->sw_rows : RH_SWEEP_ROWS;

	fputs("<table class=\"sweep\">\n<tr>", fp);
	for (int c = 0; c < ps->sw_params; c++)
		html_th(fp, ps->sw_name[c]);
	html_th(fp, "outcome");
	for (int k = 0; k < nm; k++)
		html_th(fp, ps->sw_name[mc[k]]);
	fputs("</tr>\n", fp);
	for (long r = 0; r < rows; r++) {
		fputs("<tr>", fp);
		for (int c = 0; c < ps->sw_params; c++)
			html_elem(fp, "td", ps->sw_text[r * ps->sw_params + c]);
		rh_sweep_outcome(fp, ps, r);
		for (int k = 0; k < nm; k++) {
			double v = ps->sw_val[r * ps->sw_cols + mc[k]];

			if (isnan(v))
				fputs("<td class=\"num\">-</td>", fp);
			else
				fprintf(fp, "<td class=\"num\">%.6g</td>", v);
		}
		fputs("</tr>\n", fp);
	}
	fputs("</table>\n", fp);
	if (ps->sw_rows > rows)
		fprintf(fp, "<p class=\"note\">The first %ld rows of %ld; "
		        "'sweep ... --csv FILE' writes them all.</p>\n", rows,
		        ps->sw_rows);
}

static int
rh_sweep(FILE *fp, cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;
	int mc[RH_SWEEP_NMETRICS], nm = 0, plots = 0;
	char words[128];

	for (int k = 0; k < RH_SWEEP_NMETRICS; k++)
		if ((mc[nm] = rh_sweep_col(ps, rh_sweep_metrics[k])) >= 0)
			nm++;
	fputs("<section id=\"sweep\">\n<h2>Sweep</h2>\n<p>", fp);
	html_textf(fp, "The last sweep: %ld row%s, %d parameter%s.",
	           ps->sw_rows, ps->sw_rows == 1 ? "" : "s", ps->sw_params,
	           ps->sw_params == 1 ? "" : "s");
	fputs("</p>\n", fp);
	rh_sweep_table(fp, ps, mc, nm);
	rh_study_answers(fp, ctx, "sweep.");
	fputs("<h3>Plots</h3>\n", fp);
	for (int k = 0; k < nm; k++) {
		snprintf(words, sizeof words, "plot sweep %s", ps->sw_name[mc[k]]);
		plots += rh_plot(fp, ctx, words);
	}
	fputs("</section>\n", fp);
	return plots;
}

int
rh_results(FILE *fp, cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;
	int plots = 0;

	if (ps == NULL)
		return 0;
	if (ps->have_compare)
		plots += rh_compare(fp, ctx);
	if (ps->have_campaign)
		plots += rh_campaign(fp, ctx);
	if (ps->have_sweep)
		plots += rh_sweep(fp, ctx);
	return plots;
}
