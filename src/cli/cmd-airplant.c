/*
 * cmd-airplant.c - the air plant from the operator's side: the compressor
 * switch, and the simulation at rest that time runs on before any start
 * (the plant evolves while the engine waits).
 */
#include "cli/cmd.h"
#include "cli/share.h"

#include <math.h>
#include <string.h>

#include "airstart/campaign.h"

static int ap_compressor(cmd_ctx *, int, char **);
static int ap_air(cmd_ctx *, int, char **);
static int ap_receiver(cmd_ctx *, int, char **);

const cmd_entry cmd_receiver_entry = {
	.flags = CMD_TRAINEE,
	"receiver", NULL, "sequence", 0, 1, "[1|2|both]",
	"select the receiver the starter draws on (tank.count 2)", ap_receiver,
	NULL, NULL
};

const cmd_entry cmd_compressor_entry = {
	.flags = CMD_TRAINEE,
	"compressor", NULL, "sequence", 0, 1, "[on|off|auto]",
	"switch the compressor that recharges the receiver; no word: its state",
	ap_compressor,
	NULL, NULL
};

/* A simulation nothing has happened to yet (no start, no time run: the
 * one `reset' leaves) is made again, so the settings made since count. */
int
cmd_sim_untouched(const as_sim *sim)
{
	as_bottle b;

	as_sim_bottle(sim, 0, &b);
	return !as_sim_metrics(sim)->started && !b.own && b.purges == 0;
}

const cmd_entry cmd_air_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"air", NULL, "sequence", 0, 0, "",
	"the air plant: receiver, compressor, starts remaining of required",
	ap_air,
	NULL, NULL
};

int
cmd_sim_at_rest(cmd_ctx *ctx)
{
	char err[256];
	as_sim *sim;

	if (ctx->ses.sim != NULL && !cmd_sim_untouched(ctx->ses.sim))
		return CMD_OK;
	sim = cmd_fresh_sim(ctx, err, sizeof err);
	if (sim == NULL)
		return ctx_error(ctx, "%s", err);
	ctx_set_sim(ctx, sim);
	return CMD_OK;
}

static int
ap_show(cmd_ctx *ctx)
{
	as_compressor_info ci;
	as_sample smp;
	char err[256], rate[64];
	as_sim *tmp = NULL;

	if (ctx->ses.sim == NULL &&
	    (tmp = cmd_fresh_sim(ctx, err, sizeof err)) == NULL)
		return ctx_error(ctx, "%s", err);
	as_sim_compressor_info(tmp != NULL ? tmp : ctx->ses.sim, &ci);
	as_sim_sample(tmp != NULL ? tmp : ctx->ses.sim, &smp);
	as_sim_free(tmp);
	if (as_scenario_format(ctx->ses.sc, "compressor.rate", rate,
	                       sizeof rate) != 0)
		snprintf(rate, sizeof rate, "?");
	/* the rate as set (free air), and the mass flow it is */
	ctx_printf(ctx, "compressor %s, %s: %s of free air (%.4f kg/s); "
	           "cut-in %.2f bar, cut-out %.2f bar; receiver %.2f bar\n",
	           as_compressor_mode_name(ci.mode),
	           ci.running ? "running" : "stopped", rate, ci.mdot,
	           ci.cut_in / 1e5, ci.cut_out / 1e5, smp.p_tank / 1e5);
	return CMD_OK;
}

/* The switch acts on the plant now and, through compressor.mode, on every
 * start after (and on `save'). */
static int
ap_compressor(cmd_ctx *ctx, int argc, char **argv)
{
	char err[512];
	as_scenario *copy;
	int mode;

	if (argc == 1)
		return ap_show(ctx);
	for (mode = 0; mode <= 2; mode++)
		if (strcmp(argv[1], as_compressor_mode_name(mode)) == 0)
			break;
	if (mode > 2)
		return ctx_error(ctx, "compressor: '%s'; allowed on, off, auto",
		                 argv[1]);
	copy = as_scenario_dup(ctx->ses.sc);
	if (copy == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_scenario_set(copy, "compressor.mode", argv[1], err,
	                    sizeof err) != 0) {
		as_scenario_free(copy);
		return ctx_error(ctx, "%s", err);
	}
	ctx_set_scenario(ctx, copy);
	/* before any start the plant is made with the mode as set */
	if (ctx->ses.sim != NULL &&
	    as_sim_compressor(ctx->ses.sim, mode, err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	if (ctx->ses.sim != NULL)
		cmd_print_new_events(ctx);
	return ctx->io.quiet ? CMD_OK : ap_show(ctx);
}

/* What ends the count of starts remaining, after the pressure left. */
static void
ap_ended_by(const as_starts_left *sl, char *buf, size_t len)
{
	if (isnan(sl->refuse_pa))
		snprintf(buf, len, "; low-air interlock off: counted to the "
		         "first start that fails");
	else if (sl->next == AS_START_REFUSED)
		snprintf(buf, len, ", below the low-air interlock's %.2f bar",
		         sl->refuse_pa / 1e5);
	else if (sl->next == AS_START_FAILS)
		snprintf(buf, len, ", from which the next start fails");
	else
		buf[0] = '\0';
}

/* The starts the receivers hold from their pressure now: the engine's
 * count (as_sim_starts_remaining, which the panels read too), beside the
 * class rules' requirement. */
static int
ap_air(cmd_ctx *ctx, int argc, char **argv)
{
	as_starts_left sl;
	as_sample smp;
	as_receivers rc;
	char err[256], from[80], end[128];
	as_sim *tmp = NULL;
	const as_sim *s;
	int st;

	if (ctx->ses.plant != NULL)
		return plant_cmd_air(ctx);
	(void)argc;
	(void)argv;
	if (ctx->ses.sim == NULL &&
	    (tmp = cmd_fresh_sim(ctx, err, sizeof err)) == NULL)
		return ctx_error(ctx, "%s", err);
	s = tmp != NULL ? tmp : ctx->ses.sim;
	as_sim_sample(s, &smp);
	as_sim_receivers(s, &rc);
	if (rc.count == 2 && rc.use != 3)
		snprintf(from, sizeof from, "receivers 1 and 2 at %.2f and %.2f "
		         "bar", rc.p[0] / 1e5, rc.p[1] / 1e5);
	else
		snprintf(from, sizeof from, "%.2f bar", smp.p_tank / 1e5);
	if ((st = ap_show(ctx)) != CMD_OK) {
		as_sim_free(tmp);
		return st;
	}
	if (ctx->trainee_view) {
		/* a trainee's count: the faults hidden from the trainee left
		 * out, as the joined panel counts (share_trainee_starts) */
		as_bottle b;

		as_sim_bottle(s, 0, &b);
		st = share_trainee_starts(ctx->ses.sc, NULL, &b, &sl, err, sizeof err);
	} else {
		st = as_sim_starts_remaining(ctx->ses.sc, s, &sl, err, sizeof err);
	}
	as_sim_free(tmp);
	if (st != 0)
		return ctx_error(ctx, "starts remaining: %s", err);
	if (!isfinite(sl.least_pa)) {
		ctx_printf(ctx, "starts remaining 0 of %d required: no bottle "
		           "pressure starts the engine in this mode\n",
		           sl.required);
		return CMD_OK;
	}
	ap_ended_by(&sl, end, sizeof end);
	ctx_printf(ctx, "starts remaining %d of %d required%s from %s "
	           "(least starting pressure %.2f bar; %.2f bar left after "
	           "them%s)\n", sl.starts, sl.required,
	           sl.starts >= sl.required ? "" : " (short)", from,
	           sl.least_pa / 1e5, sl.left_pa / 1e5, end);
	return CMD_OK;
}

/* The selector acts on the plant now and, through tank.selector, on the
 * starts after; no word: the receivers as they are. */
static int
ap_receiver(cmd_ctx *ctx, int argc, char **argv)
{
	static const char *const names[] = { "1", "2", "both" };
	char err[512];
	as_scenario *copy;
	as_receivers r;
	int use, st;

	if ((st = cmd_sim_at_rest(ctx)) != CMD_OK)
		return st;
	if (argc == 1) {
		as_sim_receivers(ctx->ses.sim, &r);
		if (r.count == 1)
			ctx_printf(ctx, "one receiver: %.2f bar, %.3g m3 "
			           "(tank.count 1)\n", r.p[0] / 1e5, r.volume[0]);
		else
			ctx_printf(ctx, "receiver 1 %.2f bar %.3g m3, receiver 2 "
			           "%.2f bar %.3g m3; in use: %s\n", r.p[0] / 1e5,
			           r.volume[0], r.p[1] / 1e5, r.volume[1],
			           names[r.use - 1]);
		return CMD_OK;
	}
	for (use = 1; use <= 3; use++)
		if (strcmp(argv[1], names[use - 1]) == 0)
			break;
	if (use > 3)
		return ctx_error(ctx, "receiver: '%s'; allowed 1, 2, both",
		                 argv[1]);
	if (as_sim_select_receiver(ctx->ses.sim, use, err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	copy = as_scenario_dup(ctx->ses.sc);
	if (copy == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_scenario_set(copy, "tank.selector", argv[1], err,
	                    sizeof err) != 0) {
		as_scenario_free(copy);
		return ctx_error(ctx, "%s", err);
	}
	ctx_set_scenario(ctx, copy);
	cmd_print_new_events(ctx);
	return CMD_OK;
}
