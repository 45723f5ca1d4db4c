/*
 * ctx.c - the command context: hands command output and errors to its
 * channel (outchan.c), and owns the session (session.c) so that every
 * command changes the current scenario and start the same way.
 */
#include "cli/ctx.h"

#include <stdarg.h>
#include <string.h>

#include "cli/plot-store.h"
#include "cli/report-html.h"
#include "cli/runs.h"
#include "cli/journal.h"
#include "cli/share.h"
#include "cli/snapshot.h"

void
ctx_init(cmd_ctx *ctx, as_scenario *sc, FILE *out, FILE *err)
{
	memset(ctx, 0, sizeof *ctx);
	ctx->ses.sc = sc;
	ctx->io.out = out;
	ctx->io.err = err;
	ctx->onerror = CTX_ONERROR_STOP;
	ctx->trace.dt = 0.01;
	ctx->interrupt = &ctx->own_interrupt;
	exercise_init(&ctx->ses.ex);
	ctx_set_loaded(ctx);
}

void
ctx_free(cmd_ctx *ctx)
{
	if (ctx->trace.fp != NULL)
		trace_close(ctx);
	session_free(&ctx->ses);
	plot_store_free(ctx->plots);
	ctx->plots = NULL;
	report_keep_free(ctx->report);
	ctx->report = NULL;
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
	chan_vprintf(&ctx->io, fmt, ap);
	va_end(ap);
}

void
ctx_info(cmd_ctx *ctx, const char *fmt, ...)
{
	va_list ap;

	if (ctx->io.quiet)
		return;
	va_start(ap, fmt);
	chan_vprintf(&ctx->io, fmt, ap);
	va_end(ap);
}

int
ctx_error(cmd_ctx *ctx, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	chan_vmessage(&ctx->io, fmt, ap);
	va_end(ap);
	return CMD_ERROR;
}

int
ctx_fail(cmd_ctx *ctx, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	chan_vmessage(&ctx->io, fmt, ap);
	va_end(ap);
	return CMD_FAIL;
}

void
ctx_set_sim(cmd_ctx *ctx, as_sim *sim)
{
	if (ctx->ses.sim == sim)
		return;
	as_sim_free(ctx->ses.sim);
	ctx->ses.sim = sim;
	ctx->ses.events_shown = 0;
	/* the last start's record follows its simulation no more (a new one
	 * may come to lie at the old one's address) */
	if (ctx->ses.runs != NULL)
		ctx->ses.runs->last_sim = NULL;
	ctx_hang_sim(ctx);
}

void
ctx_hang_sim(cmd_ctx *ctx)
{
	as_sim *sim = ctx->ses.sim;

	if (sim == NULL)
		return;
	trace_attach(ctx, sim);
	exercise_attach(ctx, sim);
	as_sim_set_interrupt(sim, ctx->interrupt);
	snap_attach(ctx, sim);
}

void
ctx_set_scenario(cmd_ctx *ctx, as_scenario *sc)
{
	if (ctx->ses.sc == sc)
		return;
	as_scenario_free(ctx->ses.sc);
	ctx->ses.sc = sc;
}

void
ctx_set_loaded(cmd_ctx *ctx)
{
	as_scenario_free(ctx->ses.loaded);
	ctx->ses.loaded = as_scenario_dup(ctx->ses.sc);
}

void
ctx_prompt(const cmd_ctx *ctx, char *buf, size_t len)
{
	char mode[64];
	as_seq_state st = AS_SEQ_READY;
	double t = 0.0;

	if (as_scenario_format(ctx->ses.sc, "control.mode", mode, sizeof mode) != 0)
		strcpy(mode, "?");
	if (ctx->ses.sim != NULL) {
		as_sample smp;

		as_sim_sample(ctx->ses.sim, &smp);
		st = smp.state;
		t = smp.t;
	}
	snprintf(buf, len, "%s %s %s %.1fs> ", as_scenario_name(ctx->ses.sc),
	         mode, as_seq_state_name(st), t);
}
