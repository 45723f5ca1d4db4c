/*
 * cmd-exfault.c - the instructor's hand on an exercise's prepared faults,
 * by the names the header gave them: `arm NAME' prepares it again for
 * every start, `disarm NAME' takes it out (its effect ends now), `fire
 * NAME' applies it at once in the start under way.  Armed faults are
 * prepared faults of the scenario, so every start re-arms them at their
 * triggers.
 */
#include "cli/cmd.h"

#include <string.h>

static int xf_arm(cmd_ctx *, int, char **);

const cmd_entry cmd_arm_entry = {
	.flags = 0,
	"arm", NULL, "exercises", 1, 1, "NAME",
	"prepare an exercise fault again for every start, at its trigger",
	xf_arm,
	NULL, NULL
};
const cmd_entry cmd_disarm_entry = {
	.flags = 0,
	"disarm", NULL, "exercises", 1, 1, "NAME",
	"take an exercise fault out of every start (its effect ends now)",
	xf_arm,
	NULL, NULL
};
const cmd_entry cmd_fire_entry = {
	.flags = 0,
	"fire", NULL, "exercises", 1, 1, "NAME",
	"apply an exercise fault now, in the start under way", xf_arm,
	NULL, NULL
};

static ex_fault *
xf_find(cmd_ctx *ctx, const char *verb, const char *name)
{
	char list[160] = "";

	for (int i = 0; i < ctx->ses.ex.nfaults; i++)
		if (strcmp(ctx->ses.ex.fault[i].name, name) == 0)
			return &ctx->ses.ex.fault[i];
	for (int i = 0; i < ctx->ses.ex.nfaults; i++)
		if (strlen(list) + strlen(ctx->ses.ex.fault[i].name) + 3 < sizeof list) {
			if (list[0] != '\0')
				strcat(list, ", ");
			strcat(list, ctx->ses.ex.fault[i].name);
		}
	if (ctx->ses.ex.nfaults == 0)
		ctx_error(ctx, "%s: the exercise has no prepared faults "
		          "('exercise fault NAME ...' prepares one)", verb);
	else
		ctx_error(ctx, "%s: no exercise fault '%s'; there are %s", verb,
		          name, list);
	return NULL;
}

static int
xf_under_way(const as_sim *sim)
{
	return sim != NULL && as_sim_metrics(sim)->started &&
	       !as_sim_metrics(sim)->ended && as_sim_state(sim) != AS_SEQ_STOPPED;
}

static int
xf_do_arm(cmd_ctx *ctx, ex_fault *xf)
{
	char err[256], words[600];
	as_sample smp;
	int id, live = xf_under_way(ctx->ses.sim);

	if (xf->id > 0)
		return ctx_error(ctx, "arm: %s is armed already (#%d)", xf->name,
		                 xf->id);
	id = as_scenario_fault_add(ctx->ses.sc, &xf->f, err, sizeof err);
	if (id < 0)
		return ctx_error(ctx, "arm %s: %s", xf->name, err);
	if (live)
		as_sim_sample(ctx->ses.sim, &smp);
	/* this start too, unless its trigger time has passed in it */
	if ((ctx->ses.sim != NULL && !as_sim_metrics(ctx->ses.sim)->started) ||
	    (live && !(xf->f.trigger == AS_TRIG_AT && xf->f.at < smp.t)))
		as_sim_fault_add_id(ctx->ses.sim, id, &xf->f, err, sizeof err);
	xf->id = id;
	as_fault_format(&xf->f, words, sizeof words);
	ctx_info(ctx, "%s armed (#%d): %s, in every start\n", xf->name, id,
	         words);
	return CMD_OK;
}

static int
xf_do_fire(cmd_ctx *ctx, ex_fault *xf)
{
	as_fault now = xf->f;
	char err[256];
	int id;

	if (!xf_under_way(ctx->ses.sim))
		return ctx_error(ctx, "fire %s: no start under way; 'start' "
		                 "first, or 'arm %s' for its trigger", xf->name,
		                 xf->name);
	now.trigger = AS_TRIG_NOW;
	now.at = 0.0;
	id = as_sim_fault_add(ctx->ses.sim, &now, err, sizeof err);
	if (id < 0)
		return ctx_error(ctx, "fire %s: %s", xf->name, err);
	xf->revealed = 1;
	ctx_info(ctx, "%s fired (#%d, this start)\n", xf->name, id);
	cmd_print_new_events(ctx);
	return CMD_OK;
}

static int
xf_arm(cmd_ctx *ctx, int argc, char **argv)
{
	const char *verb = cmd_find(ctx, argv[0])->name;
	ex_fault *xf;

	(void)argc;
	if (ctx->trainee_view)
		return ctx_error(ctx, "%s: the trainee's view cannot touch the "
		                 "exercise's faults; 'view instructor' first", verb);
	if ((xf = xf_find(ctx, verb, argv[1])) == NULL)
		return CMD_ERROR;
	if (verb[0] == 'a')
		return xf_do_arm(ctx, xf);
	if (verb[0] == 'f')
		return xf_do_fire(ctx, xf);
	if (xf->id == 0)
		return ctx_error(ctx, "disarm: %s is not armed", xf->name);
	as_scenario_fault_clear(ctx->ses.sc, xf->id, NULL, 0);
	if (ctx->ses.sim != NULL)
		as_sim_fault_clear(ctx->ses.sim, xf->id, NULL, 0);
	ctx_info(ctx, "%s disarmed (was #%d)\n", xf->name, xf->id);
	xf->id = 0;
	if (ctx->ses.sim != NULL)
		cmd_print_new_events(ctx);
	return CMD_OK;
}
