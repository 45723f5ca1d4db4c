/*
 * report-html-start.c - the report page's sections on starts: the current
 * start's metrics (as `report' prints them), events and plots, and the
 * earlier starts of the session as the runs list keeps them (runs.c).
 */
#include "cli/report-html.h"

#include <math.h>
#include <string.h>

#include "cli/html.h"
#include "cli/runs.h"

int
rh_metric_value(const as_metrics *m, int i, char *buf, size_t len)
{
	const char *text = NULL;
	double v = NAN;
	int kind = as_metric_get(m, as_metric_name(i), &v, &text);

	if (kind == 2) {
		snprintf(buf, len, "%s", text != NULL && *text ? text : "-");
		return 0;
	}
	if (isnan(v)) {
		snprintf(buf, len, "-");
		return 0;
	}
	snprintf(buf, len, "%.6g", v);
	return 1;
}

/* Every metric of a start, as `report' lists them. */
static void
rh_metrics(FILE *fp, const as_metrics *m)
{
	const char *hdr[] = { "metric", "value", "unit" };
	char val[200];

	fputs("<table class=\"metrics\">\n", fp);
	html_row(fp, 1, 3, hdr);
	for (int i = 0; i < as_metric_count(); i++) {
		int num = rh_metric_value(m, i, val, sizeof val);

		fputs("<tr><td>", fp);
		html_text(fp, as_metric_name(i));
		fprintf(fp, "</td><td%s>", num ? " class=\"num\"" : "");
		html_text(fp, val);
		fputs("</td><td>", fp);
		html_text(fp, num ? as_metric_unit(i) : "");
		fputs("</td></tr>\n", fp);
	}
	fputs("</table>\n", fp);
}

static void
rh_event_row(FILE *fp, const as_event *e)
{
	fprintf(fp, "<tr><td class=\"num\">%.3f</td><td>", e->t);
	html_text(fp, as_event_name(e->kind));
	fputs("</td><td>", fp);
	html_text(fp, e->text);
	fputs("</td></tr>\n", fp);
}

static void
rh_events_open(FILE *fp)
{
	const char *hdr[] = { "time (s)", "event", "detail" };

	fputs("<table class=\"events\">\n", fp);
	html_row(fp, 1, 3, hdr);
}

/* The number the current start has in the session and its mode, as the
 * runs list knows them. */
static int
rh_current_number(const cmd_ctx *ctx, char *mode, size_t len)
{
	const runs_list *rl = ctx->ses.runs;
	int n = rl != NULL ? rl->n + (rl->pending != 0) : 0;

	if (rl != NULL && rl->pending)
		snprintf(mode, len, "%s", rl->mode);
	else if (rl != NULL && rl->n > 0 && rl->last_sim == (const void *)ctx->ses.sim)
		snprintf(mode, len, "%s", runs_at(rl, rl->n - 1)->mode);
	else if (as_scenario_show(ctx->ses.sc, "control.mode", mode, len) != 0)
		snprintf(mode, len, "?");
	return n > 0 ? n : 1;
}

int
rh_current(FILE *fp, cmd_ctx *ctx)
{
	const as_metrics *m = as_sim_metrics(ctx->ses.sim);
	char mode[32], outcome[200];
	int n = as_sim_event_count(ctx->ses.sim), plots = 0;
	int number = rh_current_number(ctx, mode, sizeof mode);

	fputs("<section id=\"start\">\n<h2>", fp);
	html_textf(fp, "Current start: start %d, %s", number, mode);
	fputs("</h2>\n<p>", fp);
	rh_metric_value(m, 0, outcome, sizeof outcome);
	html_textf(fp, "%s%s%s", m->ended ? outcome : "under way",
	           m->reason[0] ? ": " : "", m->reason);
	fputs("</p>\n<h3>Metrics</h3>\n", fp);
	rh_metrics(fp, m);
	fputs("<h3>Events</h3>\n", fp);
	rh_events_open(fp);
	for (int i = 0; i < n; i++)
		rh_event_row(fp, as_sim_event_at(ctx->ses.sim, i));
	fputs("</table>\n<h3>Plots</h3>\n", fp);
	plots += rh_plot(fp, ctx, "plot speed");
	plots += rh_plot(fp, ctx, "plot bottle,pipe,starter");
	plots += rh_plot(fp, ctx, "plot valve,purge");
	fputs("</section>\n", fp);
	return plots;
}

/* The records of the runs list before the current start. */
int
rh_earlier_count(const cmd_ctx *ctx)
{
	const runs_list *rl = ctx->ses.runs;

	if (rl == NULL)
		return 0;
	if (!rl->pending && rl->n > 0 && ctx->ses.sim != NULL &&
	    rl->last_sim == (const void *)ctx->ses.sim)
		return rl->n - 1;
	return rl->n;
}

static void
rh_earlier_one(FILE *fp, const runs_list *rl, const run_record *r)
{
	fputs("<details>\n<summary>", fp);
	html_textf(fp, "start %d, %s: %s%s%s", r->number, r->mode, r->outcome,
	           r->reason[0] ? ": " : "", r->reason);
	fputs("</summary>\n", fp);
	if (r->settings[0]) {
		fputs("<p>", fp);
		html_textf(fp, "Settings: %s.", r->settings);
		fputs("</p>\n", fp);
	}
	fputs("<p>", fp);
	html_textf(fp, "Faults: %s.", r->faults[0] ? r->faults : "none");
	fputs("</p>\n", fp);
	rh_metrics(fp, &r->m);
	rh_events_open(fp);
	for (int i = 0; i < r->n_events; i++)
		rh_event_row(fp, runs_event(rl, r, i));
	fputs("</table>\n", fp);
	if (r->events_total > r->n_events)
		fprintf(fp, "<p class=\"note\">%d more events not kept.</p>\n",
		        r->events_total - r->n_events);
	fputs("</details>\n", fp);
}

void
rh_earlier(FILE *fp, const cmd_ctx *ctx, int n)
{
	fputs("<section id=\"starts\">\n<h2>Earlier starts</h2>\n", fp);
	fputs("<p class=\"note\">Their metrics and events; the plots are the "
	      "current start's only.</p>\n", fp);
	for (int i = ctx->ses.runs->first; i < n; i++)
		rh_earlier_one(fp, ctx->ses.runs, runs_at(ctx->ses.runs, i));
	fputs("</section>\n", fp);
}

int
rh_started(const cmd_ctx *ctx)
{
	return ctx->ses.sim != NULL && as_sim_metrics(ctx->ses.sim)->started;
}

