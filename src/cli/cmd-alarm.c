/*
 * cmd-alarm.c - the alarm panel in words: `alarms' lists the engine's
 * alarm records with their state and times, `ack' acknowledges one or all.
 * The engine keeps the records and decides their states (src/sim/alarms.c);
 * this file only reads the words and prints.
 */
#include "cli/cmd.h"
#include "cli/cmd-plant-engine.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int alm_alarms(cmd_ctx *, int, char **);
static int alm_ack(cmd_ctx *, int, char **);

const cmd_entry cmd_alarms_entry = {
	.flags = CMD_TRAINEE,
	"alarms", NULL, "alarms", 0, 0, "",
	"the alarms of the start: kind, state, raised/acked/cleared times",
	alm_alarms,
	NULL, NULL
};
const cmd_entry cmd_ack_entry = {
	.flags = CMD_TRAINEE,
	"ack", NULL, "alarms", 1, 1, "ID|all",
	"acknowledge alarm ID, or every unacknowledged one", alm_ack,
	cpl_args_ack, NULL
};

/* " 1.234 s" or " -" for a time not reached. */
static void
alm_time(char *buf, size_t len, double t)
{
	if (isnan(t))
		snprintf(buf, len, "-");
	else
		snprintf(buf, len, "%.3f s", t);
}

static int
alm_alarms(cmd_ctx *ctx, int argc, char **argv)
{
	as_alarm_info a;
	/* with a plant, the engine chosen (engine NAME) */
	const as_sim *s = cmd_addressed_sim(ctx);
	int n = s != NULL ? as_sim_alarm_count(s) : 0;

	(void)argc;
	(void)argv;
	if (n == 0) {
		ctx_printf(ctx, "no alarms\n");
		return CMD_OK;
	}
	ctx_printf(ctx, "%3s  %-11s  %-23s  %10s  %10s  %10s  %s\n", "id",
	           "kind", "state", "raised", "acked", "cleared", "text");
	for (int i = 0; i < n; i++) {
		char tr[24], ta[24], tc[24];

		as_sim_alarm_at(s, i, &a);
		alm_time(tr, sizeof tr, a.t_raised);
		alm_time(ta, sizeof ta, a.t_acked);
		alm_time(tc, sizeof tc, a.t_cleared);
		ctx_printf(ctx, "%3d  %-11s  %-23s  %10s  %10s  %10s  %s\n", a.id,
		           as_alarm_kind_name(a.kind),
		           as_alarm_state_name(a.state), tr, ta, tc, a.text);
	}
	return CMD_OK;
}

static int
alm_ack(cmd_ctx *ctx, int argc, char **argv)
{
	const char *a = argv[1];
	char err[256], *end;
	long id = -1;
	int n;

	(void)argc;
	if (strcmp(a, "all") != 0) {
		id = strtol(a, &end, 10);
		if (end == a || *end != '\0' || id < 1 || id > 1000000)
			return ctx_error(ctx, "ack: '%s' is not an alarm id; use a "
			                 "number from 'alarms' or 'all'", a);
	}
	if (ctx->ses.plant != NULL)      /* the engine chosen */
		return plant_engine_ack(ctx, id);
	if (ctx->ses.sim == NULL) {
		if (id == -1) {
			ctx_printf(ctx, "no alarm to acknowledge\n");
			return CMD_OK;
		}
		return ctx_error(ctx, "ack: no alarm %ld: there are no alarms",
		                 id);
	}
	n = as_sim_alarm_ack(ctx->ses.sim, (int)id, err, sizeof err);
	if (n < 0)
		return ctx_error(ctx, "ack: %s", err);
	/* events not yet shown first (an acknowledgement from the dashboard's
	 * k among them), then what this one did */
	cmd_print_new_events(ctx);
	if (n == 0)
		ctx_printf(ctx, "no alarm to acknowledge\n");
	return CMD_OK;
}
