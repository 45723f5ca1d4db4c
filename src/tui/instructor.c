/*
 * instructor.c - the instructor's panel: what the lesson holds in store
 * for the trainee (each prepared fault, armed or not, waiting for its
 * trigger or fired) and the score as it stands, read from the exercise
 * and the start; nothing here changes either.
 */
#include "tui/instructor.h"

#include <math.h>
#include <stdio.h>

#include "airstart/assess.h"

int
tui_instructor_shown(const cmd_ctx *ctx)
{
	return ctx->ex.state != EX_NONE && !ctx->trainee_view;
}

void
tui_instructor_state(const cmd_ctx *ctx, int i, char *buf, size_t len)
{
	const ex_fault *xf = &ctx->ex.fault[i];
	as_fault_info fi;

	if (xf->id <= 0) {
		snprintf(buf, len, xf->revealed ? "disarmed (fired)" : "disarmed");
		return;
	}
	if (ctx->sim != NULL && as_sim_metrics(ctx->sim)->started &&
	    as_sim_fault_find(ctx->sim, xf->id, &fi) == 0) {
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
	const cmd_exercise *ex = &ctx->ex;
	int i, n = 0;

	if (max < 1 || !tui_instructor_shown(ctx))
		return 0;
	snprintf(lines[n++], TUI_INSTR_LINE, "INSTRUCTOR  score %.1f/100 "
	         "(%s, penalty %.1f)  %s", as_assess_score(&ex->as),
	         phase[ex->state >= 0 && ex->state <= EX_ENDED ? ex->state : 0],
	         as_assess_penalty(&ex->as), ex->title);
	for (i = 0; i < ex->nfaults && n < max; i++) {
		char st[48], words[112];

		if (n == max - 1 && i < ex->nfaults - 1) {
			snprintf(lines[n++], TUI_INSTR_LINE, "  +%d more prepared "
			         "faults (:faults lists them)", ex->nfaults - i);
			break;
		}
		tui_instructor_state(ctx, i, st, sizeof st);
		as_fault_format(&ex->fault[i].f, words, sizeof words);
		snprintf(lines[n++], TUI_INSTR_LINE, "  %-6s %-11s %s",
		         ex->fault[i].name, st, words);
	}
	if (ex->nfaults == 0 && n < max)
		snprintf(lines[n++], TUI_INSTR_LINE, "  no prepared faults");
	return n;
}
