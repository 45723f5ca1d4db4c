/*
 * share_news.c - what reaches a trainee's terminal unasked: the
 * exercise's briefing (its title, objectives, time limit, pass mark and
 * the commands it allows: nothing of its prepared faults) when the
 * trainee joins an exercise
 * and when one begins, and the final score when it ends, as the
 * instructor's `score' prints it.  Sent as SHARE_NEWS, which a batch
 * trainee prints without taking it for the answer to its command.
 */
#include "cli/share_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The briefing of ctx's exercise, a string to free (NULL: none). */
static char *
sh_briefing(const cmd_ctx *ctx)
{
	const cmd_exercise *ex = &ctx->ses.ex;
	char *text = NULL;
	size_t len = 0;
	FILE *m;

	if (ex->state == EX_NONE || (m = open_memstream(&text, &len)) == NULL)
		return NULL;
	fprintf(m, "BRIEFING: %s\n", ex->title[0] ? ex->title : "(untitled)");
	for (int i = 0; i < ex->nobjectives; i++)
		fprintf(m, "  objective: %s\n", ex->objective[i]);
	if (isfinite(ex->as.time_limit))
		fprintf(m, "  time limit: %g s\n", ex->as.time_limit);
	fprintf(m, "  pass mark: %g points of 100\n", ex->as.pass);
	for (int i = 0; i < ex->nallow; i++)
		fprintf(m, "%s%s%s", i == 0 ? "  you may also run: " : ", ",
		        ex->allow[i], i == ex->nallow - 1 ? "\n" : "");
	fprintf(m, "%s", ex->state == EX_RUNNING ? "  the exercise is running" :
	        "  the exercise begins when the instructor says");
	fclose(m);
	return text;
}

/* The final score, as `score' prints it, a string to free. */
static char *
sh_score(cmd_ctx *ctx)
{
	FILE *out = ctx->io.out, *m;
	char *text = NULL;
	size_t len = 0;

	if ((m = open_memstream(&text, &len)) == NULL)
		return NULL;
	ctx->io.out = m;
	exercise_print_score(ctx);
	ctx->io.out = out;
	fclose(m);
	while (len > 0 && text[len - 1] == '\n')
		text[--len] = '\0';
	return text;
}

static void
sh_send(share_peer *p, const char *text)
{
	size_t n = strlen(text);

	if (p->fd >= 0)
		(void)share_queue(p, SHARE_NEWS, text, n < SHARE_TEXT_MAX ? n :
		                  SHARE_TEXT_MAX);
}

void
share_news(cmd_ctx *ctx, share_server *sv)
{
	const cmd_exercise *ex = &ctx->ses.ex;
	int begun = ex->state != sv->ex_state && ex->state == EX_RUNNING;
	int ended = ex->state != sv->ex_state && ex->state == EX_ENDED;
	char *brief = NULL, *score = NULL;

	/* a new exercise loaded over an old one's header counts as new */
	if (strcmp(ex->title, sv->ex_title) != 0 && ex->state != EX_NONE)
		begun = 1;
	sv->ex_state = ex->state;
	snprintf(sv->ex_title, sizeof sv->ex_title, "%s", ex->title);
	for (int i = 0; i < SHARE_MAX_TRAINEES; i++) {
		share_peer *p = &sv->peer[i];

		if (p->fd < 0 || !(begun || ended || p->need_brief))
			continue;
		if ((begun || p->need_brief) && ex->state != EX_NONE &&
		    (brief != NULL || (brief = sh_briefing(ctx)) != NULL))
			sh_send(p, brief);
		if (ended && (score != NULL || (score = sh_score(ctx)) != NULL))
			sh_send(p, score);
		p->need_brief = 0;
	}
	free(brief);
	free(score);
}
