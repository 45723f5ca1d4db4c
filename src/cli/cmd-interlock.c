/*
 * cmd-interlock.c - the start interlocks as the operator sees them (the
 * library decides them: as_sim_interlocks), the turning gear, and the
 * blow-through (`purge') that clears a pending re-purge.
 */
#include "cli/cmd.h"

#include <math.h>
#include <string.h>

#include "cli/runs.h"

static int il_list(cmd_ctx *, int, char **);
static int il_turning_gear(cmd_ctx *, int, char **);
static int il_purge(cmd_ctx *, int, char **);
static int il_shutdown(cmd_ctx *, int, char **);

const cmd_entry cmd_interlocks_entry = {
	.flags = CMD_TRAINEE,
	"interlocks", NULL, "sequence", 0, 0, "",
	"the start interlocks: name, state, value, limit", il_list,
	NULL, NULL
};
const cmd_entry cmd_turning_gear_entry = {
	.flags = CMD_TRAINEE,
	"turning-gear", NULL, "sequence", 0, 1, "[engage|disengage]",
	"engage or disengage the turning gear (no start while engaged)",
	il_turning_gear,
	NULL, NULL
};
const cmd_entry cmd_purge_entry = {
	.flags = CMD_TRAINEE,
	"purge", "blow-through", "sequence", 0, 0, "",
	"blow the manifold through on air, no gas ('run' runs it)", il_purge,
	NULL, NULL
};

const cmd_entry cmd_shutdown_entry = {
	.flags = CMD_TRAINEE,
	"shutdown", NULL, "sequence", 0, 1, "[reset]",
	"emergency stop: gas off, start ended, no start until 'shutdown "
	"reset' at rest", il_shutdown,
	NULL, NULL
};

/* ctx->ses.sim, or a fresh one at rest (before the first start) that the
 * session then keeps, so what is set on it carries to the first start. */
static as_sim *
il_sim(cmd_ctx *ctx, int keep)
{
	char err[256];
	as_sim *s;

	if (ctx->ses.sim != NULL)
		return ctx->ses.sim;
	s = cmd_fresh_sim(ctx, err, sizeof err);
	if (s == NULL) {
		ctx_error(ctx, "%s", err);
		return NULL;
	}
	if (keep)
		ctx_set_sim(ctx, s);
	return s;
}

static void
il_number(char *buf, size_t len, const as_interlock *il, double v)
{
	if (!isfinite(v))
		snprintf(buf, len, "-");
	else if (strcmp(il->unit, "bar") == 0)
		snprintf(buf, len, "%.2f bar", v);
	else if (strcmp(il->unit, "starts") == 0 && v == 1.0)
		snprintf(buf, len, "1 start");
	else
		snprintf(buf, len, "%.0f %s", v, il->unit);
}

static int
il_list(cmd_ctx *ctx, int argc, char **argv)
{
	as_interlock il[AS_IL_COUNT];
	char val[48], lim[48];
	as_sim *s = il_sim(ctx, 0);

	(void)argc;
	(void)argv;
	if (s == NULL)
		return CMD_ERROR;
	as_sim_interlocks(s, il, AS_IL_COUNT);
	ctx_printf(ctx, "%-13s %-7s %-12s %s\n", "interlock", "state", "value",
	           "limit");
	for (int i = 0; i < AS_IL_COUNT; i++) {
		const as_interlock *o = &il[i];

		if (!o->applies)
			continue;   /* the engine has nothing it guards */
		if (o->id == AS_IL_TURNING_GEAR) {
			snprintf(val, sizeof val, "%s", o->value != 0.0 ? "engaged" :
			         "out");
			snprintf(lim, sizeof lim, "out");
		} else if (o->id == AS_IL_REPURGE) {
			snprintf(val, sizeof val, "%s", o->value != 0.0 ? "pending" :
			         "none");
			snprintf(lim, sizeof lim, "none");
		} else if (o->id == AS_IL_SHUTDOWN) {
			snprintf(val, sizeof val, "%s", o->value != 0.0 ? "latched" :
			         "none");
			snprintf(lim, sizeof lim, "none");
		} else {
			il_number(val, sizeof val, o, o->value);
			il_number(lim, sizeof lim, o, o->limit);
		}
		ctx_printf(ctx, "%-13s %-7s %-12s %s%s\n", o->name,
		           !o->enabled ? "off" : o->active ? "BLOCKS" : "clear",
		           val, lim, o->id == AS_IL_LOW_AIR && !isfinite(o->limit) ?
		           " (no least starting pressure known)" : "");
	}
	for (int i = 0; i < AS_IL_COUNT; i++)
		if (il[i].active)
			ctx_printf(ctx, "%s: %s\n", il[i].name, il[i].reason);
	if (s != ctx->ses.sim)
		as_sim_free(s);
	return CMD_OK;
}

static int
il_turning_gear(cmd_ctx *ctx, int argc, char **argv)
{
	char err[256];
	int engage;
	as_sim *s;

	if (argc == 1) {
		s = il_sim(ctx, 0);
		if (s == NULL)
			return CMD_ERROR;
		ctx_printf(ctx, "turning gear %s\n", as_sim_turning_gear_engaged(s) ?
		           "engaged" : "disengaged");
		if (s != ctx->ses.sim)
			as_sim_free(s);
		return CMD_OK;
	}
	if (strcmp(argv[1], "engage") == 0)
		engage = 1;
	else if (strcmp(argv[1], "disengage") == 0)
		engage = 0;
	else
		return ctx_error(ctx, "turning-gear: '%s': expected engage or "
		                 "disengage", argv[1]);
	if ((s = il_sim(ctx, 1)) == NULL)
		return CMD_ERROR;
	if (as_sim_turning_gear(s, engage, err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	ctx_info(ctx, "turning gear %s\n", engage ? "engaged: no start until "
	         "it is disengaged" : "disengaged");
	return CMD_OK;
}

int
cmd_engine_busy(cmd_ctx *ctx, const char *what)
{
	as_interlock il[AS_IL_COUNT];
	as_seq_state st;
	char err[256];

	if (ctx->ses.sim == NULL)
		return CMD_OK;
	st = as_sim_state(ctx->ses.sim);
	if ((st == AS_SEQ_CRANKING || st == AS_SEQ_PURGING ||
	     st == AS_SEQ_FUEL_ON || st == AS_SEQ_FIRING) &&
	    as_sim_can_start(ctx->ses.sim, err, sizeof err) != 0)
		/* the library's words: a start (or blow-through) under way */
		return strcmp(what, "start") == 0 ? ctx_error(ctx, "%s", err) :
		       ctx_error(ctx, "%s: %s", what, err);
	as_sim_interlocks(ctx->ses.sim, il, AS_IL_COUNT);
	if (il[AS_IL_TURNING].active)
		return ctx_error(ctx, "%s refused by the turning interlock: %s",
		                 what, il[AS_IL_TURNING].reason);
	return CMD_OK;
}

static int
il_purge(cmd_ctx *ctx, int argc, char **argv)
{
	char err[256];
	as_sim *sim;
	int st;

	(void)argc;
	(void)argv;
	if ((st = cmd_engine_busy(ctx, "purge")) != CMD_OK)
		return st;
	sim = cmd_fresh_sim(ctx, err, sizeof err);
	if (sim == NULL)
		return ctx_error(ctx, "%s", err);
	trace_attach(ctx, sim);
	if (as_sim_blow_through(sim, err, sizeof err) != 0) {
		as_sim_free(sim);
		return ctx_error(ctx, "%s", err);
	}
	runs_abandon(ctx);   /* a start before it keeps its record */
	ctx_set_sim(ctx, sim);
	cmd_print_new_events(ctx);
	return CMD_OK;
}

/* The library latches and resets it; here only the words and the new
 * events (the emergency stop's, and the sequence's stop). */
static int
il_shutdown(cmd_ctx *ctx, int argc, char **argv)
{
	char err[256];
	const char *cause;
	as_sim *s;

	if (argc == 2 && strcmp(argv[1], "reset") != 0)
		return ctx_error(ctx, "shutdown: '%s': expected nothing (the "
		                 "emergency stop) or reset", argv[1]);
	if ((s = il_sim(ctx, 1)) == NULL)
		return CMD_ERROR;
	cause = as_sim_shutdown_cause(s);
	if (argc == 2) {
		if (as_sim_shutdown_reset(s, err, sizeof err) != 0)
			return ctx_error(ctx, "%s", err);
		ctx_info(ctx, "shutdown by %s reset: starts allowed again\n",
		         cause);
	} else if (as_sim_shutdown(s, err, sizeof err) != 0) {
		return ctx_error(ctx, "%s", err);
	}
	cmd_print_new_events(ctx);
	return CMD_OK;
}
