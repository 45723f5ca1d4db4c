/*
 * report-html.c - `report --html FILE': the page's frame (its style, for
 * the screen and for A4 paper, fitting a 1280 px window) and its first
 * sections: what wrote it (version, date, scenario fingerprint), the
 * scenario with what differs from the nominal engine and the prepared
 * faults; an exercise's assessment record (report-html-assess.c) comes
 * first.  The starts' sections are in report-html-start.c, the compare,
 * campaign and sweep in report-html-results.c, size, sensitivity and the
 * ensemble in report-html-studies.c.  Every text that comes from the
 * session goes through html_text.
 */
#include "cli/report-html.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "airstart/files.h"
#include "airstart/params.h"
#include "cli/html.h"
#include "cli/plot-store.h"
#include "cli/runs.h"

/* What the writer gets: the session, whose kept data the plots are built
 * from (plot_build takes it writable), and where the plot count goes. */
typedef struct rh_job {
	cmd_ctx *ctx;
	int *nplots;
	char date[40];          /* when the page says it was written */
} rh_job;

#ifndef AS_VERSION
#define AS_VERSION "unknown"
#endif

/* A plain, printable page: a table per section, plots as wide as the
 * window allows. */
static const char rh_css[] =
	"body{font-family:sans-serif;margin:2em auto;max-width:60em;"
	"padding:0 1em;color:#222}\n"
	"h1{font-size:1.6em}h2{border-bottom:1px solid #999;margin-top:2em}\n"
	/* a table no wider than the page: names break after their '_' and
	 * '.' (html_name), a word longer than its cell inside it */
	"table{border-collapse:collapse;margin:0.5em 0;max-width:100%}\n"
	"th,td{border:1px solid #ccc;padding:0.2em 0.6em;text-align:left;"
	"vertical-align:top;overflow-wrap:break-word}\n"
	"td.num{white-space:nowrap}\n"
	"table.meta th{background:none;border:none;padding-left:0}"
	"table.meta td{border:none}\n"
	"td.num{text-align:right;font-variant-numeric:tabular-nums}\n"
	"th{background:#f0f0f0}\n"
	"figure{margin:1em 0}figure svg{max-width:100%;height:auto}\n"
	/* numbered as a report's figures are, for the text to refer to */
	"body{counter-reset:figure}figure.plot{counter-increment:figure}"
	"figcaption::before{content:\"Figure \" counter(figure) \". \"}\n"
	"p.note{color:#666;font-style:italic}\n"
	"table.record th{width:10em}p.result{font-size:1.2em}\n"
	"table.sign{width:100%}table.sign td{height:3em;width:30%}\n"
	/* printed: A4 with its margins, the record on its own sheet, no
	 * table or plot split across two */
	"@page{size:A4;margin:18mm 16mm}\n"
	"@media print{body{max-width:none;margin:0;padding:0;font-size:10pt}"
	"h2,h3{break-after:avoid}table,figure{break-inside:avoid}"
	"section#assessment{break-after:page}th{background:none}}\n";

static const char *const rh_fault_states[] = {
	"scheduled", "armed", "active"
};

static void
rh_head(FILE *fp, const cmd_ctx *ctx)
{
	const char *name = as_scenario_name(ctx->ses.sc);

	fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n"
	      "<meta charset=\"utf-8\">\n<title>airstart report: ", fp);
	html_text(fp, name);
	fprintf(fp, "</title>\n<style>\n%s</style>\n</head>\n<body>\n", rh_css);
	fputs("<h1>airstart report: scenario ", fp);
	html_text(fp, name);
	fputs("</h1>\n", fp);
}

/* What wrote the page, when, and from which scenario: the version
 * `--version' prints, the date, and the scenario's fingerprint (the one a
 * sweep's shard file carries), so a reader can tell two reports apart. */
static void
rh_meta(FILE *fp, const cmd_ctx *ctx, const char *date)
{
	char fp_hex[24];

	snprintf(fp_hex, sizeof fp_hex, "%016" PRIx64,
	         as_scenario_fingerprint(ctx->ses.sc));
	fputs("<table class=\"meta\">\n<tr><th>Written by</th><td>airstart "
	      AS_VERSION "</td></tr>\n<tr><th>Date</th><td>", fp);
	html_text(fp, date);
	fputs("</td></tr>\n<tr><th>Scenario fingerprint</th><td><code>", fp);
	html_text(fp, fp_hex);
	fputs("</code> (of every parameter and the prepared faults)</td></tr>\n"
	      "</table>\n", fp);
}

/* The date the page is written: SOURCE_DATE_EPOCH's when it is set (a
 * reproducible build or test), else the clock's; UTC to the minute.
 * 0, or -1 with why. */
static int
rh_date(char *buf, size_t len, char *why, size_t wlen)
{
	const char *env = getenv("SOURCE_DATE_EPOCH");
	time_t t = time(NULL);
	struct tm tm;

	if (env != NULL && *env != '\0') {
		char *end;
		long long v;

		errno = 0;
		v = strtoll(env, &end, 10);
		if (*end != '\0' || errno != 0 || v < 0 || env[0] == '-') {
			snprintf(why, wlen, "SOURCE_DATE_EPOCH=%.40s is not a count "
			         "of seconds since 1970", env);
			return -1;
		}
		t = (time_t)v;
	}
	if (gmtime_r(&t, &tm) == NULL ||
	    strftime(buf, len, "%Y-%m-%d %H:%M UTC", &tm) == 0) {
		snprintf(why, wlen, "the date is out of range");
		return -1;
	}
	return 0;
}

/* The nominal value of pi as `show' gives its default: display unit. */
static void
rh_nominal(const as_param_info *pi, char *buf, size_t len)
{
	size_t n;

	if (pi->qty == AS_QTY_CHOICE || pi->qty == AS_QTY_FILE) {
		snprintf(buf, len, "%s", pi->def_text != NULL ? pi->def_text : "-");
		return;
	}
	as_param_show_si(pi, pi->def, buf, len);
	n = strlen(buf);
	if (pi->unit != NULL && *pi->unit && n + 1 < len)
		snprintf(buf + n, len - n, " %s", pi->unit);
}

/* Whether parameter name of sc differs from the scenario as loaded (a
 * `set' of this session); *was gets the loaded value. */
static int
rh_set_here(const cmd_ctx *ctx, const char *name, char *was, size_t len)
{
	char a[640];

	if (ctx->ses.loaded == NULL ||
	    as_scenario_format(ctx->ses.sc, name, a, sizeof a) != 0 ||
	    as_scenario_format(ctx->ses.loaded, name, was, len) != 0)
		return 0;
	if (strcmp(a, was) == 0)
		return 0;
	as_scenario_show(ctx->ses.loaded, name, was, len);
	return 1;
}

/* Every parameter that is not the nominal engine's, or that this session
 * set, with its unit: the value, the nominal one, and where it came
 * from. */
static void
rh_scenario(FILE *fp, const cmd_ctx *ctx)
{
	char now[640], nom[640], was[640], note[700], mode[64], logic[64];
	const char *hdr[] = { "parameter", "value", "nominal", "from" };
	int shown = 0;

	if (as_scenario_show(ctx->ses.sc, "control.mode", mode, sizeof mode) != 0)
		snprintf(mode, sizeof mode, "?");
	if (as_scenario_show(ctx->ses.sc, "fuel.logic", logic, sizeof logic) != 0)
		snprintf(logic, sizeof logic, "?");
	fputs("<section id=\"scenario\">\n<h2>Scenario</h2>\n<p>", fp);
	html_textf(fp, "Scenario %s, control mode %s, fuel logic %s.",
	           as_scenario_name(ctx->ses.sc), mode, logic);
	fputs("</p>\n", fp);
	for (int i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		int here = rh_set_here(ctx, pi->name, was, sizeof was);
		const char *cells[4];

		if (!here && !as_scenario_changed(ctx->ses.sc, pi->name))
			continue;
		if (shown++ == 0) {
			fputs("<table class=\"changes\">\n", fp);
			html_row(fp, 1, 4, hdr);
		}
		if (as_scenario_show(ctx->ses.sc, pi->name, now, sizeof now) != 0)
			snprintf(now, sizeof now, "?");
		rh_nominal(pi, nom, sizeof nom);
		if (here)
			snprintf(note, sizeof note, "set in this session (%s as "
			         "loaded)", was);
		else
			snprintf(note, sizeof note, "the scenario");
		cells[0] = pi->name;
		cells[1] = now;
		cells[2] = nom;
		cells[3] = note;
		html_row(fp, 0, 4, cells);
	}
	if (shown > 0)
		fputs("</table>\n", fp);
	else
		fputs("<p>Every parameter is the nominal C26:33L9's.</p>\n", fp);
	if (ctx->plots != NULL && ctx->plots->have_compare &&
	    strcmp(ctx->plots->cmp_kind, "design") == 0)
		fputs("<p class=\"note\">That is the session's own scenario; "
		      "the designs of the last compare and how they differ are "
		      "under Compare.</p>\n", fp);
	fputs("</section>\n", fp);
}

/* A prepared fault's state in the current start, in words: one the
 * start no longer holds has run its duration, or was prepared after its
 * time and waits for the next start. */
static void
rh_fault_state(const cmd_ctx *ctx, int id, const as_fault *f, char *buf,
               size_t len)
{
	as_fault_info fi;

	if (ctx->ses.sim == NULL || !as_sim_metrics(ctx->ses.sim)->started)
		snprintf(buf, len, "prepared");
	else if (as_sim_fault_find(ctx->ses.sim, id, &fi) != 0)
		snprintf(buf, len, "%s", f->duration > 0 ? "expired" :
		         "waits for the next start");
	else if (fi.state == AS_FAULT_ACTIVE)
		snprintf(buf, len, "active since %.3f s", fi.t_applied);
	else if (fi.state == AS_FAULT_ARMED && !isnan(fi.t_due))
		snprintf(buf, len, "armed, due at %.3f s", fi.t_due);
	else
		snprintf(buf, len, "%s", rh_fault_states[fi.state]);
}

static void
rh_fault_row(FILE *fp, int id, const as_fault *f, const char *state)
{
	char num[16], words[600];
	const char *cells[3] = { num, words, state };

	snprintf(num, sizeof num, "#%d", id);
	as_fault_format(f, words, sizeof words);
	html_row(fp, 0, 3, cells);
}

/* The lesson's prepared faults (those the trainee's view hides only
 * counted), then faults of the current start alone. */
static void
rh_faults(FILE *fp, const cmd_ctx *ctx)
{
	const char *hdr[] = { "id", "fault", "in the current start" };
	int n = as_scenario_fault_count(ctx->ses.sc), shown = 0, hidden = 0;
	int nsim = ctx->ses.sim != NULL ? as_sim_fault_count(ctx->ses.sim) : 0;
	char state[256];
	as_fault f;
	as_fault_info fi;

	fputs("<section id=\"faults\">\n<h2>Faults</h2>\n", fp);
	if (n == 0 && nsim == 0) {
		/* no table of a header alone */
		fputs("<p>No fault is prepared.</p>\n</section>\n", fp);
		return;
	}
	fputs("<table class=\"faults\">\n", fp);
	html_row(fp, 1, 3, hdr);
	for (int i = 0; i < n; i++) {
		int id = as_scenario_fault_at(ctx->ses.sc, i, &f);

		if (exercise_fault_hidden(ctx, id)) {
			hidden++;
			continue;
		}
		rh_fault_state(ctx, id, &f, state, sizeof state);
		rh_fault_row(fp, id, &f, state);
		shown++;
	}
	for (int i = 0; i < nsim; i++) {
		int prepared = 0;

		as_sim_fault_at(ctx->ses.sim, i, &fi);
		for (int k = 0; k < n; k++)
			prepared |= as_scenario_fault_at(ctx->ses.sc, k, NULL) == fi.id;
		if (prepared)
			continue;
		snprintf(state, sizeof state, "%s (this start only)",
		         rh_fault_states[fi.state]);
		rh_fault_row(fp, fi.id, &fi.f, state);
		shown++;
	}
	fputs("</table>\n", fp);
	if (shown == 0)
		fputs("<p>No fault is prepared.</p>\n", fp);
	if (hidden > 0)
		fprintf(fp, "<p class=\"note\">%d prepared fault%s hidden (the "
		        "trainee's view).</p>\n", hidden, hidden == 1 ? "" : "s");
	fputs("</section>\n", fp);
}

static int
rh_write(FILE *fp, const void *ud)
{
	const rh_job *j = ud;
	cmd_ctx *ctx = j->ctx;
	int earlier = rh_earlier_count(ctx);

	*j->nplots = 0;
	rh_head(fp, ctx);
	rh_meta(fp, ctx, j->date);
	if (rh_have_assessment(ctx))
		rh_assessment(fp, ctx);
	rh_scenario(fp, ctx);
	rh_faults(fp, ctx);
	if (ctx->ses.plant != NULL)
		rh_plant(fp, ctx);
	if (rh_started(ctx))
		*j->nplots += rh_current(fp, ctx);
	if (earlier > 0)
		rh_earlier(fp, ctx, earlier);
	*j->nplots += rh_results(fp, ctx);
	*j->nplots += rh_studies(fp, ctx);
	/* last: every study's section above shows its own answers; this is
	 * the whole table by the names expect reads, for a script's author */
	if (rh_have_answers(ctx))
		rh_answers(fp, ctx);
	fputs("</body>\n</html>\n", fp);
	return ferror(fp) ? -1 : 0;
}

int
report_html(cmd_ctx *ctx, const char *path)
{
	char err[600];
	int nplots = 0;
	rh_job j = { ctx, &nplots, "" };

	runs_check(ctx);
	if (!rh_started(ctx) && rh_earlier_count(ctx) == 0 &&
	    !rh_have_results(ctx) && !rh_have_assessment(ctx) &&
	    !rh_have_plant(ctx) && !rh_have_answers(ctx) &&
	    !rh_have_studies(ctx))
		return ctx_error(ctx, "report --html: nothing has run in this "
		                 "session yet; 'start' and 'run', 'compare "
		                 "MODES', 'campaign', 'sweep', 'size' or "
		                 "'sensitivity' first (with a plant: 'start all' "
		                 "or a study)");
	if (rh_date(j.date, sizeof j.date, err, sizeof err) != 0)
		return ctx_error(ctx, "report --html: %s", err);
	if (as_file_write(path, rh_write, &j, err, sizeof err) != 0)
		return ctx_error(ctx, "report: %s", err);
	ctx_info(ctx, "report: wrote %s (%d plot%s)\n", path, nplots,
	         nplots == 1 ? "" : "s");
	return CMD_OK;
}
