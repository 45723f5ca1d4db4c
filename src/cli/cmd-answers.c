/*
 * cmd-answers.c - `answers [STUDY]': the figures the session's studies
 * stored for `expect' (answers.h), a line each with its unit.
 */
#include "cli/cmd.h"

#include <math.h>
#include <string.h>

static int
ans_list(cmd_ctx *ctx, int argc, char **argv)
{
	const ses_answers *t = &ctx->ses.answers;
	const char *study = argc > 1 ? argv[1] : NULL;
	size_t n = study ? strlen(study) : 0;
	int shown = 0;

	if (study != NULL) {
		const answer_study *s;

		for (s = answer_studies; s->prefix; s++)
			if (strcmp(s->prefix, study) == 0)
				break;
		if (s->prefix == NULL) {
			char known[256];

			answers_studies_list(known, sizeof known);
			return ctx_error(ctx, "answers: no study '%s' stores "
			                 "answers (%s)", study, known);
		}
	}
	for (int64_t i = 0; i < t->n; i++) {
		const ses_answer *a = &t->a[i];

		if (study && (strncmp(a->name, study, n) != 0 ||
		              a->name[n] != '.'))
			continue;
		if (isnan(a->value))
			ctx_printf(ctx, "%-32s not reached\n", a->name);
		else
			ctx_printf(ctx, "%-32s %.6g%s%s\n", a->name, a->value,
			           a->unit[0] ? " " : "", a->unit);
		shown++;
	}
	if (shown == 0) {
		char known[256];

		answers_studies_list(known, sizeof known);
		ctx_printf(ctx, "no answers yet%s%s: the studies that store "
		           "them are %s\n", study ? " of " : "",
		           study ? study : "", known);
	}
	return CMD_OK;
}

const cmd_entry cmd_answers_entry = {
	.flags = 0,
	"answers", NULL, "report", 0, 1, "[STUDY]",
	"the figures the studies answered, by the names expect reads",
	ans_list,
	cpl_args_answers, NULL
};
