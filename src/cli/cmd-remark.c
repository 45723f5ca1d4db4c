/*
 * cmd-remark.c - `remark TEXT': the instructor's remark on the exercise,
 * kept with the time it was made (the start and its simulated time, and
 * the exercise's scored time), and journaled as every command is, so a
 * replay makes it again.  The debrief and the assessment record of
 * `report --html' list the remarks; `remark' alone lists them here.
 */
#include "cli/cmd.h"

#include <stdio.h>

static int rm_remark(cmd_ctx *, int, char **);

const cmd_entry cmd_remark_entry = {
	.name = "remark",
	.group = "exercises",
	.min_args = 0,
	.max_args = -1,
	.args = "[TEXT]",
	.help = "the instructor's remark, timed, for the debrief and the "
	        "assessment record",
	.exec = rm_remark,
};

static void
rm_list(cmd_ctx *ctx)
{
	const ex_log *lg = &ctx->ses.ex.log;
	char when[96];

	if (lg->nremarks == 0) {
		ctx_printf(ctx, "no remarks; 'remark TEXT' makes one\n");
		return;
	}
	for (int i = 0; i < lg->nremarks; i++) {
		exercise_remark_when(&lg->remark[i], when, sizeof when);
		ctx_printf(ctx, "remark %d %s: %s\n", i + 1, when,
		           lg->remark[i].text);
	}
}

static int
rm_remark(cmd_ctx *ctx, int argc, char **argv)
{
	char text[EX_REMARK_LEN + 2], err[128], when[96];
	const ex_log *lg = &ctx->ses.ex.log;

	if (argc == 1) {
		rm_list(ctx);
		return CMD_OK;
	}
	if (ctx->trainee_view)
		return ctx_error(ctx, "remark: the instructor's; not from the "
		                 "trainee's view ('view instructor' first)");
	if (cmd_join(argc, argv, 1, text, sizeof text) != 0)
		return ctx_error(ctx, "remark: a remark of at most %d characters",
		                 EX_REMARK_LEN);
	if (exercise_remark(ctx, text, err, sizeof err) != 0)
		return ctx_error(ctx, "remark: %s", err);
	exercise_remark_when(&lg->remark[lg->nremarks - 1], when, sizeof when);
	ctx_info(ctx, "remark %d %s\n", lg->nremarks, when);
	return CMD_OK;
}
