/*
 * cmd-session.c - the commands around a training session: save the
 * scenario, reset to the loaded one, the control shorthands (mode,
 * fuel-logic), the script's error rule (onerror) and the record of every
 * start of the session (runs).
 */
#include "cli/cmd.h"

#include <math.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/plant.h"
#include "cli/cmd-opt.h"
#include "cli/cmd-plant-fault.h"
#include "cli/runs.h"

static int ses_save(cmd_ctx *, int, char **);
static int ses_reset(cmd_ctx *, int, char **);
static int ses_refill(cmd_ctx *, int, char **);
static int ses_mode(cmd_ctx *, int, char **);
static int ses_fuel_logic(cmd_ctx *, int, char **);
static int ses_onerror(cmd_ctx *, int, char **);
static int ses_runs(cmd_ctx *, int, char **);

static const cmd_opt ses_opt_scenario = {
	.name = "--scenario", .kind = CMD_OPT_FLAG,
	.help = "back to the scenario as last loaded, its prepared faults "
	        "included, listing what that discards",
};
static const cmd_opt *const ses_reset_opts[] = { &ses_opt_scenario, NULL };

const cmd_entry cmd_save_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"save", NULL, "scenario", 1, 1, "FILE",
	"write the scenario as a complete INI file (atomically); with a plant "
	"loaded, the plant file, its faults included", ses_save,
	NULL, NULL
};
/* Two words, so that an unknown option after --scenario is named by the
 * parser rather than refused by the count. */
const cmd_entry cmd_reset_entry = {
	.flags = 0,
	"reset", NULL, "scenario", 0, 2, "[--scenario]",
	"engine at rest, bottle full; --scenario: back to the file too",
	ses_reset,
	NULL, ses_reset_opts
};
const cmd_entry cmd_refill_entry = {
	.flags = 0,
	"refill", NULL, "sequence", 0, 0, "",
	"fill the bottle to tank.pressure between starts", ses_refill,
	NULL, NULL
};
const cmd_entry cmd_mode_entry = {
	.flags = 0,
	"mode", NULL, "control", 0, 1, "[MODE]",
	"the controller mode (set control.mode MODE)", ses_mode,
	cpl_args_mode, NULL
};
const cmd_entry cmd_fuel_logic_entry = {
	.flags = 0,
	"fuel-logic", NULL, "control", 0, 1, "[time|crank]",
	"the fuel-on logic (set fuel.logic)", ses_fuel_logic,
	cpl_args_fuel_logic, NULL
};
const cmd_entry cmd_onerror_entry = {
	.flags = 0,
	"onerror", NULL, "session", 0, 1, "[stop|continue]",
	"what a script does after a failed command", ses_onerror,
	NULL, NULL
};
const cmd_entry cmd_runs_entry = {
	.flags = 0,
	"runs", NULL, "report", 0, 0, "",
	"the starts of this session, one line each (the last 1000 kept)",
	ses_runs,
	NULL, NULL
};

/* set NAME VALUE on a copy, so a refused value changes nothing. */
static int
ses_set(cmd_ctx *ctx, const char *name, const char *value)
{
	char err[512];
	as_scenario *copy = as_scenario_dup(ctx->ses.sc);

	if (copy == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_scenario_set(copy, name, value, err, sizeof err) != 0) {
		as_scenario_free(copy);
		return ctx_error(ctx, "%s", err);
	}
	ctx_set_scenario(ctx, copy);
	if (ctx->ses.sim != NULL && as_sim_metrics(ctx->ses.sim)->started &&
	    !as_sim_metrics(ctx->ses.sim)->ended)
		ctx_info(ctx, "note: %s applies from the next start\n", name);
	return CMD_OK;
}

/* Without a value, print the current one; with it, set it. */
static int
ses_show_or_set(cmd_ctx *ctx, int argc, char **argv, const char *name)
{
	char val[128];

	if (argc > 1)
		return ses_set(ctx, name, argv[1]);
	if (as_scenario_format(ctx->ses.sc, name, val, sizeof val) != 0)
		return ctx_error(ctx, "%s: unknown parameter", name);
	ctx_printf(ctx, "%s\n", val);
	return CMD_OK;
}

static int
ses_save(cmd_ctx *ctx, int argc, char **argv)
{
	char err[512];

	(void)argc;
	if (ctx->ses.plant != NULL)
		return plant_fault_save(ctx, argv[1]);
	if (as_scenario_save(ctx->ses.sc, argv[1], err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	ctx_info(ctx, "saved scenario %s to %s\n", as_scenario_name(ctx->ses.sc),
	         argv[1]);
	cmd_faults_save_warnings(ctx);
	return CMD_OK;
}

/* The engine at rest on a full bottle, made afresh from the scenario with
 * its prepared faults armed (as_sim_new), waiting for the button.  0, or
 * CMD_ERROR reported. */
static int
ses_rest(cmd_ctx *ctx)
{
	char err[256];
	/* the model of the simulation it replaces, when the scenario would
	 * build the same one, is shared rather than built again */
	as_sim *fresh = as_sim_new_like(ctx->ses.sc, NULL, ctx->ses.sim, err,
	                                sizeof err);

	if (fresh == NULL)
		return ctx_error(ctx, "%s", err);
	runs_abandon(ctx);
	ctx_set_sim(ctx, fresh);
	/* the armed faults' events are no news */
	ctx->ses.events_shown = as_sim_event_count(fresh);
	return CMD_OK;
}

/* The session's plant, when one is loaded, made again from its
 * description: engines at rest, receivers as filled (a blackout or a
 * start leaves it as they left it until then).  Its engines are copies
 * of those `plant' made (as_plant_at_rest): no file read, nothing built
 * again. */
static int
ses_plant_rest(cmd_ctx *ctx)
{
	char err[600];
	as_plant *p;

	if (ctx->ses.plant == NULL)
		return CMD_OK;
	if ((p = as_plant_at_rest(ctx->ses.plant, err, sizeof err)) == NULL)
		return ctx_error(ctx, "reset: %s", err);
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
	return CMD_OK;
}

/* What `reset --scenario' throws away: every parameter that differs from
 * the file, with both values, and the faults.  Returns how many. */
static int
ses_discards(cmd_ctx *ctx)
{
	char now[640], file[640], what[96], was[96];
	as_fault f, g;
	int i, j, id, n = 0;

	for (i = 0; i < as_param_count(); i++) {
		const char *name = as_param_at(i)->name;

		if (as_scenario_same_at(ctx->ses.sc, ctx->ses.loaded, i) ||
		    as_scenario_format(ctx->ses.sc, name, now, sizeof now) != 0 ||
		    as_scenario_format(ctx->ses.loaded, name, file, sizeof file) != 0 ||
		    strcmp(now, file) == 0)
			continue;
		ctx_printf(ctx, "reset: discarded %s %s (back to %s)\n", name,
		           now, file);
		n++;
	}
	/* the prepared faults the file does not have, as they are */
	for (i = 0; i < as_scenario_fault_count(ctx->ses.sc); i++) {
		id = as_scenario_fault_at(ctx->ses.sc, i, &f);
		as_fault_describe(&f, what, sizeof what);
		for (j = 0; j < as_scenario_fault_count(ctx->ses.loaded); j++) {
			if (as_scenario_fault_at(ctx->ses.loaded, j, &g) != id)
				continue;
			as_fault_describe(&g, was, sizeof was);
			if (strcmp(was, what) == 0)
				break;
		}
		if (j < as_scenario_fault_count(ctx->ses.loaded))
			continue;
		ctx_printf(ctx, "reset: discarded fault #%d %s\n", id, what);
		n++;
	}
	return n;
}

/*
 * `reset' is the lesson's restart: the start under way (if any) goes, the
 * engine stands at rest and the bottle is full again, and every `set', the
 * mode and the prepared faults stay.  `reset --scenario' goes back to the
 * file as last loaded and says what that discarded.  The session's record
 * of starts stays either way, with an unfinished start noted as such.
 */
static int
ses_reset(cmd_ctx *ctx, int argc, char **argv)
{
	as_scenario *copy;
	cmd_optval v;
	char bar[64];
	int st;

	/* --scenario is its one option; another word, or it twice: the
	 * usage */
	for (int i = 1; i < argc; i++) {
		if (argv[i][0] != '-')
			return cmd_usage(ctx, &cmd_reset_entry);
		if (cmd_opt_read(ctx, "reset", ses_reset_opts, argc, argv, &i,
		                 &v) != CMD_OK)
			return CMD_ERROR;
	}
	if (argc > 2)
		return cmd_usage(ctx, &cmd_reset_entry);
	if (argc == 1) {
		if ((st = ses_rest(ctx)) != CMD_OK || (st = ses_plant_rest(ctx)) !=
		    CMD_OK)
			return st;
		as_scenario_format(ctx->ses.sc, "tank.pressure", bar, sizeof bar);
		ctx_info(ctx, "reset: engine at rest, bottle full at %s; "
		         "settings and %d fault%s kept ('reset --scenario' goes "
		         "back to the file)\n", bar,
		         as_scenario_fault_count(ctx->ses.sc),
		         as_scenario_fault_count(ctx->ses.sc) == 1 ? "" : "s");
		return CMD_OK;
	}
	if (ctx->ses.loaded == NULL || (copy = as_scenario_dup(ctx->ses.loaded)) == NULL)
		return ctx_error(ctx, "out of memory");
	if (ses_discards(ctx) == 0)
		ctx_printf(ctx, "reset: nothing discarded: the scenario is as "
		           "loaded and no fault is prepared\n");
	ctx_set_scenario(ctx, copy);
	if ((st = ses_rest(ctx)) != CMD_OK)
		return st;
	ctx_info(ctx, "reset: scenario %s as loaded, engine at rest, bottle "
	         "full\n", as_scenario_name(ctx->ses.sc));
	return CMD_OK;
}

/* Between starts: the bottle back to tank.pressure, the engine as it is. */
static int
ses_refill(cmd_ctx *ctx, int argc, char **argv)
{
	char err[256], bar[64];

	(void)argc;
	(void)argv;
	if (ctx->ses.sim != NULL && as_sim_refill(ctx->ses.sim, err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	as_scenario_format(ctx->ses.sc, "tank.pressure", bar, sizeof bar);
	ctx_info(ctx, "refill: bottle full at %s\n", bar);
	return CMD_OK;
}

static int
ses_mode(cmd_ctx *ctx, int argc, char **argv)
{
	return ses_show_or_set(ctx, argc, argv, "control.mode");
}

static int
ses_fuel_logic(cmd_ctx *ctx, int argc, char **argv)
{
	return ses_show_or_set(ctx, argc, argv, "fuel.logic");
}

static int
ses_onerror(cmd_ctx *ctx, int argc, char **argv)
{
	if (argc == 1) {
		ctx_printf(ctx, "%s\n", ctx->onerror == CTX_ONERROR_CONTINUE ?
		           "continue" : "stop");
		return CMD_OK;
	}
	if (strcmp(argv[1], "stop") == 0)
		ctx->onerror = CTX_ONERROR_STOP;
	else if (strcmp(argv[1], "continue") == 0)
		ctx->onerror = CTX_ONERROR_CONTINUE;
	else
		return cmd_usage(ctx, &cmd_onerror_entry);
	return CMD_OK;
}

static int
ses_runs(cmd_ctx *ctx, int argc, char **argv)
{
	const runs_list *rl = ctx->ses.runs;
	char fo[32];
	int i;

	(void)argc;
	(void)argv;
	if (rl == NULL || rl->n == 0) {
		ctx_printf(ctx, "no starts have ended yet in this session\n");
		return CMD_OK;
	}
	ctx_printf(ctx, "  #  scenario    mode    bottle_start  bottle_end  "
	           "air_used   fuel-on   outcome\n");
	if (rl->first > 0)
		ctx_printf(ctx, "  (starts 1-%d not kept: the session keeps the "
		           "last %d records)\n", rl->first, RUNS_KEEP);
	for (i = rl->first; i < rl->n; i++) {
		const run_record *r = runs_at(rl, i);

		if (isnan(r->t_fuel_on_s))
			snprintf(fo, sizeof fo, "-");
		else
			snprintf(fo, sizeof fo, "%.2f s", r->t_fuel_on_s);
		ctx_printf(ctx, "%3d  %-10s  %-6s  %8.2f bar  %6.2f bar  "
		           "%6.3f kg  %8s   %s%s%s%s\n", r->number, r->scenario,
		           r->mode, r->bottle_start_bar, r->bottle_end_bar,
		           r->air_used_kg, fo, r->outcome,
		           r->reason[0] ? " (" : "", r->reason,
		           r->reason[0] ? ")" : "");
		/* two receivers apart: which one gave the air */
		if (as_metrics_per_receiver(&r->m))
			ctx_printf(ctx, "     receiver 1  %8.2f bar  %6.2f bar   "
			           "receiver 2  %.2f bar  %.2f bar\n",
			           r->m.recv_start_bar[0], r->m.recv_end_bar[0],
			           r->m.recv_start_bar[1], r->m.recv_end_bar[1]);
	}
	return CMD_OK;
}
