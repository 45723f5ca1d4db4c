/*
 * ctx.c - the command context: routes command output and errors, and owns
 * the current scenario and start so that every command changes them the
 * same way.
 */
#include "cli/ctx.h"

#include <errno.h>
#include <stdarg.h>
#include <string.h>

#include "cli/plot-store.h"
#include "cli/runs.h"
#include "cli/journal.h"
#include "cli/share.h"
#include "cli/snapshot.h"

static void ctx_vmessage(cmd_ctx *ctx, const char *fmt, va_list ap)
	CTX_PRINTFLIKE(2, 0);

/*
 * Errors name the script line they come from, as a compiler does, so that
 * an editor can jump there; lines typed at the prompt have no source (the
 * REPL leaves it NULL), so only `error:' is shown.  Command output is flushed first
 * so that stdout and stderr interleave in order when both go to one place.
 */
static void
ctx_vmessage(cmd_ctx *ctx, const char *fmt, va_list ap)
{
	fflush(ctx->out);
	if (ctx->source != NULL)
		fprintf(ctx->err, "%s:%ld: ", ctx->source, ctx->line);
	else
		fputs("error: ", ctx->err);
	vfprintf(ctx->err, fmt, ap);
	fputc('\n', ctx->err);
	fflush(ctx->err);
}

void
ctx_init(cmd_ctx *ctx, as_scenario *sc, FILE *out, FILE *err)
{
	memset(ctx, 0, sizeof *ctx);
	ctx->sc = sc;
	ctx->out = out;
	ctx->err = err;
	ctx->onerror = CTX_ONERROR_STOP;
	ctx->trace.dt = 0.01;
	ctx->interrupt = &ctx->own_interrupt;
	exercise_init(&ctx->ex);
	ctx_set_loaded(ctx);
}

void
ctx_free(cmd_ctx *ctx)
{
	if (ctx->trace.fp != NULL)
		trace_close(ctx);
	as_sim_free(ctx->sim);
	ctx->sim = NULL;
	as_scenario_free(ctx->sc);
	ctx->sc = NULL;
	as_scenario_free(ctx->loaded);
	ctx->loaded = NULL;
	runs_free(ctx->runs);
	ctx->runs = NULL;
	plot_store_free(ctx->plots);
	ctx->plots = NULL;
	journal_close(ctx);
	share_close(ctx, NULL);
	snap_store_free(ctx->snaps);
	ctx->snaps = NULL;
}

void
ctx_printf(cmd_ctx *ctx, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	if (vfprintf(ctx->out, fmt, ap) < 0 && ctx->out_errno == 0)
		ctx->out_errno = errno;
	va_end(ap);
}

void
ctx_info(cmd_ctx *ctx, const char *fmt, ...)
{
	va_list ap;

	if (ctx->quiet)
		return;
	va_start(ap, fmt);
	if (vfprintf(ctx->out, fmt, ap) < 0 && ctx->out_errno == 0)
		ctx->out_errno = errno;
	va_end(ap);
}

int
ctx_error(cmd_ctx *ctx, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	ctx_vmessage(ctx, fmt, ap);
	va_end(ap);
	return CMD_ERROR;
}

int
ctx_fail(cmd_ctx *ctx, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	ctx_vmessage(ctx, fmt, ap);
	va_end(ap);
	return CMD_FAIL;
}

void
ctx_set_sim(cmd_ctx *ctx, as_sim *sim)
{
	if (ctx->sim == sim)
		return;
	as_sim_free(ctx->sim);
	ctx->sim = sim;
	ctx->events_shown = 0;
	/* the last start's record follows its simulation no more (a new one
	 * may come to lie at the old one's address) */
	if (ctx->runs != NULL)
		ctx->runs->last_sim = NULL;
	if (sim != NULL) {
		trace_attach(ctx, sim);
		exercise_attach(ctx, sim);
		as_sim_set_interrupt(sim, ctx->interrupt);
		snap_attach(ctx, sim);
	}
}

void
ctx_set_scenario(cmd_ctx *ctx, as_scenario *sc)
{
	if (ctx->sc == sc)
		return;
	as_scenario_free(ctx->sc);
	ctx->sc = sc;
}

void
ctx_set_loaded(cmd_ctx *ctx)
{
	as_scenario_free(ctx->loaded);
	ctx->loaded = as_scenario_dup(ctx->sc);
}

void
ctx_prompt(const cmd_ctx *ctx, char *buf, size_t len)
{
	char mode[64];
	as_seq_state st = AS_SEQ_READY;
	double t = 0.0;

	if (as_scenario_format(ctx->sc, "control.mode", mode, sizeof mode) != 0)
		strcpy(mode, "?");
	if (ctx->sim != NULL) {
		as_sample smp;

		as_sim_sample(ctx->sim, &smp);
		st = smp.state;
		t = smp.t;
	}
	snprintf(buf, len, "%s %s %s %.1fs> ", as_scenario_name(ctx->sc),
	         mode, as_seq_state_name(st), t);
}
