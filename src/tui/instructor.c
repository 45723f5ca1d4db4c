/*
 * instructor.c - the instructor's panel: what the lesson holds in store
 * for the trainee (each prepared fault, the exercise's and any other
 * given at the prompt or from the f menu, armed or not, waiting for its
 * trigger or fired) and the score as it stands, read from the exercise,
 * the scenario and the start; nothing here changes any of them.
 */
#include "tui/instructor.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/assess.h"

/* Whether fault id is one of the exercise's (its lines name it). */
static int
instr_is_exercise(const cmd_ctx *ctx, int id)
{
	for (int i = 0; i < ctx->ses.ex.nfaults; i++)
		if (ctx->ses.ex.fault[i].id == id)
			return 1;
	return 0;
}

/* A fault of the session besides the exercise's, as a line: given with
 * `inject' or the dashboard's f menu.  The start's faults when there is
 * one (their state in it), then the prepared ones it does not hold (they
 * wait for the next start); before a start, the prepared ones. */
static int
instr_others(const cmd_ctx *ctx, char (*out)[TUI_INSTR_LINE], int max)
{
	const as_sim *s = ctx->ses.sim != NULL &&
	                  as_sim_metrics(ctx->ses.sim)->started ? ctx->ses.sim : NULL;
	as_fault_info fi;
	as_fault f;
	char st[48], words[112];
	int n = 0, i, id;

	for (i = 0; s != NULL && n < max && as_sim_fault_at(s, i, &fi) == 0;
	     i++) {
		if (instr_is_exercise(ctx, fi.id))
			continue;
		if (fi.state == AS_FAULT_ACTIVE)
			snprintf(st, sizeof st, "fired");
		else if (isfinite(fi.t_due))
			snprintf(st, sizeof st, "due %.2f s", fi.t_due);
		else
			snprintf(st, sizeof st, "armed");
		as_fault_format(&fi.f, words, sizeof words);
		snprintf(out[n++], TUI_INSTR_LINE, "  #%-5d %-11s %s", fi.id, st,
		         words);
	}
	for (i = 0; ctx->ses.sc != NULL && n < max &&
	     (id = as_scenario_fault_at(ctx->ses.sc, i, &f)) > 0; i++) {
		if (instr_is_exercise(ctx, id) ||
		    (s != NULL && as_sim_fault_find(s, id, &fi) == 0))
			continue;
		as_fault_format(&f, words, sizeof words);
		snprintf(out[n++], TUI_INSTR_LINE, "  #%-5d %-11s %s", id,
		         s != NULL ? "next start" : "armed", words);
	}
	return n;
}

int
tui_instructor_shown(const cmd_ctx *ctx)
{
	char none[1][TUI_INSTR_LINE];

	return !ctx->trainee_view && (ctx->ses.ex.state != EX_NONE ||
	                              instr_others(ctx, none, 1) > 0);
}

void
tui_instructor_state(const cmd_ctx *ctx, int i, char *buf, size_t len)
{
	const ex_fault *xf = &ctx->ses.ex.fault[i];
	as_fault_info fi;

	if (xf->id <= 0) {
		snprintf(buf, len, xf->revealed ? "disarmed (fired)" : "disarmed");
		return;
	}
	if (ctx->ses.sim != NULL && as_sim_metrics(ctx->ses.sim)->started &&
	    as_sim_fault_find(ctx->ses.sim, xf->id, &fi) == 0) {
		if (fi.state == AS_FAULT_ACTIVE)
			snprintf(buf, len, "fired");
		else if (fi.state == AS_FAULT_ARMED && isfinite(fi.t_due))
			snprintf(buf, len, "due %.2f s", fi.t_due);
		else
			snprintf(buf, len, "armed");
		return;
	}
	/* not in this start (not yet pressed, or it expired there) */
	snprintf(buf, len, xf->revealed ? "fired" : "armed");
}

int
tui_instructor_lines(const cmd_ctx *ctx, char (*lines)[TUI_INSTR_LINE],
                     int max)
{
	static const char *const phase[] = { "", "not begun", "running",
	                                     "final" };
	const cmd_exercise *ex = &ctx->ses.ex;
	char item[EX_FAULTS + TUI_INSTR_OTHERS][TUI_INSTR_LINE];
	int i, n = 0, nitem = 0;

	if (max < 1 || !tui_instructor_shown(ctx))
		return 0;
	if (ex->state != EX_NONE)
		snprintf(lines[n++], TUI_INSTR_LINE, "INSTRUCTOR  score %.1f/100 "
		         "(%s, penalty %.1f)  %s", as_assess_score(&ex->as),
		         phase[ex->state >= 0 && ex->state <= EX_ENDED ?
		               ex->state : 0],
		         as_assess_penalty(&ex->as), ex->title);
	else
		snprintf(lines[n++], TUI_INSTR_LINE, "INSTRUCTOR  the faults "
		         "given (:faults lists them, f c clears them)");
	for (i = 0; i < ex->nfaults && i < EX_FAULTS; i++) {
		char st[48], words[112];

		tui_instructor_state(ctx, i, st, sizeof st);
		as_fault_format(&ex->fault[i].f, words, sizeof words);
		snprintf(item[nitem++], TUI_INSTR_LINE, "  %-6s %-11s %s",
		         ex->fault[i].name, st, words);
	}
	nitem += instr_others(ctx, item + nitem, TUI_INSTR_OTHERS);
	for (i = 0; i < nitem && n < max; i++) {
		if (n == max - 1 && i < nitem - 1) {
			snprintf(lines[n++], TUI_INSTR_LINE, "  +%d more prepared "
			         "faults (:faults lists them)", nitem - i);
			break;
		}
		memcpy(lines[n++], item[i], TUI_INSTR_LINE);
	}
	if (nitem == 0 && n < max)
		snprintf(lines[n++], TUI_INSTR_LINE, "  no prepared faults");
	return n;
}

int
tui_fault_given(const cmd_ctx *ctx, const char *words)
{
	char err[256], want[160], have[160], cyl[16];
	as_fault f;
	as_fault_info fi;
	as_sample smp;
	int i, id;

	smp.t = 0;
	if (ctx->ses.sim != NULL)
		as_sim_sample(ctx->ses.sim, &smp);
	if (as_scenario_format(ctx->ses.sc, "engine.cylinders", cyl,
	                       sizeof cyl) != 0 ||
	    as_fault_parse(words, atoi(cyl), smp.t, &f, err, sizeof err) != 0)
		return 0;                /* inject says what is wrong */
	as_fault_format(&f, want, sizeof want);
	for (i = 0; (id = as_scenario_fault_at(ctx->ses.sc, i, &f)) > 0; i++) {
		as_fault_format(&f, have, sizeof have);
		if (strcmp(want, have) == 0)
			return id;
	}
	for (i = 0; ctx->ses.sim != NULL && as_sim_fault_at(ctx->ses.sim, i, &fi) == 0;
	     i++) {
		as_fault_format(&fi.f, have, sizeof have);
		if (strcmp(want, have) == 0)
			return fi.id;
	}
	return 0;
}
