/*
 * report-html-assess.c - the report page's assessment record, for a
 * trainee's certificate file: the trainee, the exercise and its
 * objectives, each criterion with what was measured, its weight and its
 * penalty (the library's as_assess_item_at, which the score is the sum
 * of), the abort, the score against the pass mark, the blow-throughs the
 * exercise scored, the instructor's remarks and a block to sign.  The
 * page's print style fits it on A4 (report-html.c).
 */
#include "cli/report-html.h"

#include <math.h>
#include <string.h>

#include "cli/html.h"

int
rh_have_assessment(const cmd_ctx *ctx)
{
	return ctx->ses.ex.state == EX_RUNNING || ctx->ses.ex.state == EX_ENDED;
}

/* A row of two cells: a heading and its text. */
static void
rh_pair(FILE *fp, const char *head, const char *text)
{
	fputs("<tr><th>", fp);
	html_text(fp, head);
	fputs("</th><td>", fp);
	html_text(fp, text);
	fputs("</td></tr>\n", fp);
}

static void
rh_who(FILE *fp, const cmd_ctx *ctx)
{
	const cmd_exercise *ex = &ctx->ses.ex;
	const as_assess *a = &ex->as;
	char buf[320];

	fputs("<table class=\"record\">\n", fp);
	rh_pair(fp, "Trainee", ex->trainee[0] ? ex->trainee :
	        "(not named)");
	rh_pair(fp, "Exercise", ex->title[0] ? ex->title : "(untitled)");
	rh_pair(fp, "Exercise file", ex->file[0] ? ex->file : "(typed)");
	if (ex->plant[0])
		rh_pair(fp, "Plant", ex->plant);
	else
		rh_pair(fp, "Scenario", as_scenario_name(ctx->ses.sc));
	rh_pair(fp, "State", ex->state == EX_ENDED ? "ended: the score is "
	        "final" : "under way: the score may still change");
	if (isfinite(a->time_limit))
		snprintf(buf, sizeof buf, "%.3f s of the %g s allowed", a->elapsed,
		         a->time_limit);
	else
		snprintf(buf, sizeof buf, "%.3f s (no time limit)", a->elapsed);
	rh_pair(fp, "Simulated time", buf);
	snprintf(buf, sizeof buf, "%d", a->starts);
	rh_pair(fp, "Starts made", buf);
	fputs("</table>\n", fp);
	fputs("<h3>Objectives</h3>\n", fp);
	if (ex->nobjectives <= 0) {
		fputs("<p class=\"note\">The exercise states no objective.</p>\n",
		      fp);
		return;
	}
	fputs("<ol class=\"objectives\">\n", fp);
	for (int i = 0; i < ex->nobjectives && i < EX_OBJECTIVES; i++) {
		fputs("<li>", fp);
		html_text(fp, ex->objective[i]);
		fputs("</li>\n", fp);
	}
	fputs("</ol>\n", fp);
}

/* Each criterion with its penalty, the abort, and the total. */
static void
rh_criteria(FILE *fp, const as_assess *a)
{
	const char *hdr[] = { "criterion", "measured", "weight",
	                      "penalty (points)", "detail" };
	as_assess_item it;
	char measured[64], weight[64], pts[32], line[400];
	const char *cells[5] = { NULL, measured, weight, pts, NULL };

	fputs("<h3>Criteria</h3>\n<table class=\"criteria\">\n", fp);
	html_row(fp, 1, 5, hdr);
	for (int i = 0; as_assess_item_at(a, i, &it) == 0; i++) {
		if (it.timed) {
			snprintf(measured, sizeof measured, "%.3f s outside",
			         it.amount);
			snprintf(weight, sizeof weight, "%g points/s", it.weight);
		} else {
			snprintf(measured, sizeof measured, "%d", (int)it.amount);
			snprintf(weight, sizeof weight, "%g points each", it.weight);
		}
		snprintf(pts, sizeof pts, "%.1f", it.points);
		cells[0] = it.what;
		cells[4] = it.note;
		html_row(fp, 0, 5, cells);
	}
	as_assess_line(a, as_assess_item_count(a), line, sizeof line);
	fputs("<tr><td>abort</td><td colspan=\"4\">", fp);
	html_text(fp, strncmp(line, "abort: ", 7) == 0 ? line + 7 : line);
	fputs("</td></tr>\n", fp);
	fprintf(fp, "<tr class=\"total\"><th>penalties</th><td></td><td></td>"
	        "<td class=\"num\">%.1f</td><td></td></tr>\n</table>\n",
	        as_assess_penalty(a));
	fprintf(fp, "<p class=\"result\">Score <strong>%.1f points</strong> of "
	        "100, pass mark %g points: <strong>%s</strong>.</p>\n",
	        as_assess_score(a), a->pass, a->aborted ? "failed (abort)" :
	        as_assess_passed(a) ? "passed" : "not passed");
}

/* The blow-throughs given while the exercise was scored. */
static void
rh_blows(FILE *fp, const ex_log *lg)
{
	const char *hdr[] = { "blow-through", "after start", "what it did" };
	char num[16], after[16], words[400];
	const char *cells[3] = { num, after, words };
	int shown = 0;

	fputs("<h3>Blow-throughs</h3>\n", fp);
	for (int i = 0; i < lg->nblows && i < EX_BLOWS; i++) {
		const ex_blow *b = &lg->blow[i];

		if (!b->scored)
			continue;
		if (shown++ == 0) {
			fputs("<table class=\"blows\">\n", fp);
			html_row(fp, 1, 3, hdr);
		}
		snprintf(num, sizeof num, "%d", i + 1);
		snprintf(after, sizeof after, "%d", b->after_start);
		exercise_blow_words(b, words, sizeof words);
		html_row(fp, 0, 3, cells);
	}
	if (shown > 0)
		fputs("</table>\n", fp);
	else
		fputs("<p>No blow-through was given during the exercise.</p>\n",
		      fp);
}

static void
rh_remarks(FILE *fp, const ex_log *lg)
{
	const char *hdr[] = { "remark", "when", "text" };
	char num[16], when[96];
	const char *cells[3] = { num, when, NULL };

	fputs("<h3>Instructor's remarks</h3>\n", fp);
	if (lg->nremarks <= 0) {
		fputs("<p>No remarks.</p>\n", fp);
		return;
	}
	fputs("<table class=\"remarks\">\n", fp);
	html_row(fp, 1, 3, hdr);
	for (int i = 0; i < lg->nremarks && i < EX_REMARKS; i++) {
		snprintf(num, sizeof num, "%d", i + 1);
		exercise_remark_when(&lg->remark[i], when, sizeof when);
		cells[2] = lg->remark[i].text;
		html_row(fp, 0, 3, cells);
	}
	fputs("</table>\n", fp);
}

/* Lines to sign on paper, each with its date written by hand: the date
 * the page was printed is not the date it was signed. */
static void
rh_signatures(FILE *fp, const cmd_exercise *ex)
{
	const char *hdr[] = { "", "name", "signature", "date" };
	const char *ins[] = { "Instructor", NULL, NULL, NULL };
	const char *tr[] = { "Trainee", ex->trainee, NULL, NULL };

	fputs("<h3>Signatures</h3>\n<table class=\"sign\">\n", fp);
	html_row(fp, 1, 4, hdr);
	html_row(fp, 0, 4, ins);
	html_row(fp, 0, 4, tr);
	fputs("</table>\n", fp);
}

void
rh_assessment(FILE *fp, const cmd_ctx *ctx)
{
	fputs("<section id=\"assessment\">\n<h2>Assessment record</h2>\n", fp);
	rh_who(fp, ctx);
	rh_criteria(fp, &ctx->ses.ex.as);
	rh_blows(fp, &ctx->ses.ex.log);
	rh_remarks(fp, &ctx->ses.ex.log);
	rh_signatures(fp, &ctx->ses.ex);
	fputs("</section>\n", fp);
}
