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
#include "cli/runs.h"

static int ses_save(cmd_ctx *, int, char **);
static int ses_reset(cmd_ctx *, int, char **);
static int ses_mode(cmd_ctx *, int, char **);
static int ses_fuel_logic(cmd_ctx *, int, char **);
static int ses_onerror(cmd_ctx *, int, char **);
static int ses_runs(cmd_ctx *, int, char **);

const cmd_entry cmd_save_entry = {
	"save", NULL, "scenario", 1, 1, "FILE",
	"write the scenario as a complete INI file (atomically)", ses_save
};
const cmd_entry cmd_reset_entry = {
	"reset", NULL, "scenario", 0, 0, "",
	"back to the loaded scenario, engine at rest, no faults", ses_reset
};
const cmd_entry cmd_mode_entry = {
	"mode", NULL, "control", 0, 1, "[MODE]",
	"the controller mode (set control.mode MODE)", ses_mode
};
const cmd_entry cmd_fuel_logic_entry = {
	"fuel-logic", NULL, "control", 0, 1, "[time|crank]",
	"the fuel-on logic (set fuel.logic)", ses_fuel_logic
};
const cmd_entry cmd_onerror_entry = {
	"onerror", NULL, "session", 0, 1, "[stop|continue]",
	"what a script does after a failed command", ses_onerror
};
const cmd_entry cmd_runs_entry = {
	"runs", NULL, "report", 0, 0, "",
	"the starts of this session, one line each", ses_runs
};

/* set NAME VALUE on a copy, so a refused value changes nothing. */
static int
ses_set(cmd_ctx *ctx, const char *name, const char *value)
{
	char err[512];
	as_scenario *copy = as_scenario_dup(ctx->sc);

	if (copy == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_scenario_set(copy, name, value, err, sizeof err) != 0) {
		as_scenario_free(copy);
		return ctx_error(ctx, "%s", err);
	}
	ctx_set_scenario(ctx, copy);
	if (ctx->sim != NULL && as_sim_metrics(ctx->sim)->started &&
	    !as_sim_metrics(ctx->sim)->ended)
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
	if (as_scenario_format(ctx->sc, name, val, sizeof val) != 0)
		return ctx_error(ctx, "%s: unknown parameter", name);
	ctx_printf(ctx, "%s\n", val);
	return CMD_OK;
}

static int
ses_save(cmd_ctx *ctx, int argc, char **argv)
{
	char err[512];

	(void)argc;
	if (as_scenario_save(ctx->sc, argv[1], err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	ctx_info(ctx, "saved scenario %s to %s\n", as_scenario_name(ctx->sc),
	         argv[1]);
	cmd_faults_save_warnings(ctx);
	return CMD_OK;
}

/*
 * The start under way (if any) and every fault go; the session's record of
 * starts stays, with an unfinished start noted as such.
 */
static int
ses_reset(cmd_ctx *ctx, int argc, char **argv)
{
	as_scenario *copy;

	(void)argc;
	(void)argv;
	if (ctx->loaded == NULL || (copy = as_scenario_dup(ctx->loaded)) == NULL)
		return ctx_error(ctx, "out of memory");
	runs_abandon(ctx);
	ctx_set_scenario(ctx, copy);
	ctx_set_sim(ctx, NULL);
	ctx_info(ctx, "reset: scenario %s as loaded, engine at rest\n",
	         as_scenario_name(ctx->sc));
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
	const runs_list *rl = ctx->runs;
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
	for (i = 0; i < rl->n; i++) {
		const run_record *r = &rl->r[i];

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
	}
	return CMD_OK;
}
