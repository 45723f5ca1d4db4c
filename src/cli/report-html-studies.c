/*
 * report-html-studies.c - the report page's sections for the studies that
 * answer a design question: the last `size' (each mode's least bottle, from
 * what the size kept for `plot size'), the last `sensitivity' (its tornado
 * table) and the last ensemble (what was drawn, report-html-keep.c), each
 * with the answers the study stored under its name and its plot.
 */
#include "cli/report-html.h"

#include <math.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "cli/html.h"
#include "cli/plot-store.h"

int
rh_have_studies(const cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;

	return (ps != NULL && (ps->have_size || ps->have_sens)) ||
	       (ctx->report != NULL && ctx->report->have_ens);
}

/* A number cell: six significant digits, "-" for not reached. */
static void
rh_cell(FILE *fp, double v)
{
	if (isfinite(v))
		fprintf(fp, "<td class=\"num\">%.6g</td>", v);
	else
		fputs("<td class=\"num\">-</td>", fp);
}

int
rh_study_end(FILE *fp, cmd_ctx *ctx, const char *prefix, const char *plot)
{
	int plots;

	rh_study_answers(fp, ctx, prefix);
	fputs("<h3>Plots</h3>\n", fp);
	plots = rh_plot(fp, ctx, plot);
	fputs("</section>\n", fp);
	return plots;
}

int
rh_study_answers(FILE *fp, const cmd_ctx *ctx, const char *prefix)
{
	const ses_answers *t = &ctx->ses.answers;
	const char *hdr[] = { "answer", "value", "unit" };
	size_t n = strlen(prefix);
	int shown = 0;

	for (int64_t i = 0; i < t->n && i < ANSWERS_MAX; i++) {
		const ses_answer *a = &t->a[i];

		if (strncmp(a->name, prefix, n) != 0)
			continue;
		if (shown++ == 0) {
			fputs("<h3>Answers</h3>\n<table class=\"answers\">\n", fp);
			html_row(fp, 1, 3, hdr);
		}
		rh_answer_row(fp, a);
	}
	if (shown > 0)
		fputs("</table>\n", fp);
	return shown;
}

static void
rh_size_row(FILE *fp, const char *mode, const as_size_result *r, int n)
{
	fputs("<tr><td>", fp);
	html_text(fp, mode);
	fputs("</td>", fp);
	rh_cell(fp, r->found ? r->volume : NAN);
	rh_cell(fp, r->volume_fail > 0 ? r->volume_fail : NAN);
	fprintf(fp, "<td class=\"num\">%d</td><td class=\"num\">%ld</td><td>",
	        r->campaigns, r->sims);
	if (r->interrupted)
		html_text(fp, "interrupted");
	else if (r->found)
		html_textf(fp, "%d starts in a row", n);
	else
		html_textf(fp, "not found: the largest bottle gives %d of %d "
		           "starts", r->starts_at_max, n);
	fputs("</td></tr>\n", fp);
}

static int
rh_size(FILE *fp, cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;
	const char *hdr[] = { "mode", "volume (m3)", "fails at (m3)",
	                      "campaigns", "starts simulated", "outcome" };

	fputs("<section id=\"size\">\n<h2>Size</h2>\n<p>", fp);
	html_textf(fp, "The last size: the least tank.volume that gives %d "
	           "consecutive starts from %s, for %d mode%s.",
	           ps->size_starts, ps->size_from[0] ? ps->size_from :
	           "the scenario's bottle", ps->size_n, ps->size_n == 1 ? "" :
	           "s");
	fputs("</p>\n<table class=\"size\">\n", fp);
	html_row(fp, 1, 6, hdr);
	for (int i = 0; i < ps->size_n; i++)
		rh_size_row(fp, ps->size_mode[i], &ps->size_res[i],
		            ps->size_starts);
	fputs("</table>\n", fp);
	return rh_study_end(fp, ctx, "size.", "plot size");
}

static void
rh_sens_row(FILE *fp, const as_sens_row *r, int notes)
{
	const char *cells[4] = { r->param, r->base, r->low, r->high };

	fputs("<tr>", fp);
	for (int c = 0; c < 4; c++)
		html_elem(fp, "td", cells[c]);
	rh_cell(fp, r->m_low);
	rh_cell(fp, r->m_high);
	rh_cell(fp, r->swing);
	if (notes)
		html_elem(fp, "td", r->note);
	fputs("</tr>\n", fp);
}

static int
rh_sensitivity(FILE *fp, cmd_ctx *ctx)
{
	const as_sensitivity *s = &ctx->plots->sens;
	char h[6][80];
	const char *hdr[8] = { "parameter", "value", "low", "high", h[0], h[1],
	                       h[2], "note" };
	int notes = 0;

	snprintf(h[0], sizeof h[0], "%s at low (%s)", s->metric, s->unit);
	snprintf(h[1], sizeof h[1], "%s at high (%s)", s->metric, s->unit);
	snprintf(h[2], sizeof h[2], "swing (%s)", s->unit);
	fputs("<section id=\"sensitivity\">\n<h2>Sensitivity</h2>\n<p>", fp);
	html_textf(fp, "The last sensitivity: %s, each parameter by %g %% "
	           "down and up, one at a time, largest swing first; %.6g %s "
	           "at the scenario as it is; %d starts simulated.", s->metric,
	           100.0 * s->by, s->m_base, s->unit, s->sims);
	fputs("</p>\n<table class=\"sensitivity\">\n", fp);
	for (int i = 0; i < s->n && i < AS_SENS_MAX; i++)
		notes |= s->row[i].note[0] != '\0';
	/* the note column only when a side was not tried */
	html_row(fp, 1, notes ? 8 : 7, hdr);
	for (int i = 0; i < s->n && i < AS_SENS_MAX; i++)
		rh_sens_row(fp, &s->row[i], notes);
	fputs("</table>\n", fp);
	return rh_study_end(fp, ctx, "sensitivity.", "plot sensitivity");
}

/* The factors the members were drawn with: the library's own table. */
static void
rh_ensemble(FILE *fp, const cmd_ctx *ctx)
{
	const report_keep *rk = ctx->report;
	const char *hdr[] = { "factor", "from", "to", "source" };
	char prefix[24], lo[32], hi[32];
	const as_ens_bound *b;
	as_ens_opts o;
	int n;

	as_ens_opts_default(&o, (int)rk->ens_members);
	b = as_ens_table(&o, &n);
	fputs("<section id=\"ensemble\">\n<h2>Ensemble</h2>\n<p>", fp);
	html_textf(fp, "The last ensemble: '%s --ensemble %ld', ensemble seed "
	           "%ld; each member a copy of the scenario with these factors "
	           "drawn uniformly.", rk->ens_cmd, rk->ens_members, rk->ens_seed);
	fputs("</p>\n<table class=\"ensemble\">\n", fp);
	html_row(fp, 1, 4, hdr);
	for (int k = 0; k < n; k++) {
		const char *cells[4] = { b[k].name, lo, hi, b[k].why };

		snprintf(lo, sizeof lo, "x%.2f", 1.0 - b[k].half);
		snprintf(hi, sizeof hi, "x%.2f", 1.0 + b[k].half);
		html_row(fp, 0, 4, cells);
	}
	fputs("</table>\n", fp);
	snprintf(prefix, sizeof prefix, "%s.", rk->ens_cmd);
	if (rh_study_answers(fp, ctx, prefix) == 0)
		fputs("<p class=\"note\">Its spread is in the output of the "
		      "command; it stored no answers for the page.</p>\n", fp);
	fputs("</section>\n", fp);
}

int
rh_studies(FILE *fp, cmd_ctx *ctx)
{
	const plot_store *ps = ctx->plots;
	int plots = 0;

	if (ps != NULL && ps->have_size)
		plots += rh_size(fp, ctx);
	if (ps != NULL && ps->have_sens)
		plots += rh_sensitivity(fp, ctx);
	if (ctx->report != NULL && ctx->report->have_ens)
		rh_ensemble(fp, ctx);
	return plots;
}
