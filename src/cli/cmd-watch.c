/*
 * cmd-watch.c - `watch': the live dashboard on a terminal, or on a compare
 * of controller modes side by side; anywhere else (a script, a pipe) a
 * status line per simulated second, running to the outcome, so that the
 * same command is useful and deterministic in a batch file.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tui/dash.h"
#include "airstart/physics.h"

#define WATCH_MAX_S 3600.0

static int watch_exec(cmd_ctx *, int, char **);

const cmd_entry cmd_watch_entry = {
	"watch", "dashboard", "sequence", 0, 6, "[--trainee|compare MODES]",
	"the live dashboard (a status line per second when not a terminal); "
	"--replay FILE [--speed X] plays a journal back on it",
	watch_exec,
	NULL, NULL
};

static int
watch_done(const as_sim *s)
{
	as_sample smp;

	as_sim_sample(s, &smp);
	return as_sim_metrics(s)->ended || smp.state == AS_SEQ_FAILED ||
	       (smp.state == AS_SEQ_STOPPED && fabs(smp.speed) < 1e-3) ||
	       smp.t >= WATCH_MAX_S;
}

static void
watch_line(cmd_ctx *ctx, const char *who, const as_sim *s)
{
	as_sample smp;

	as_sim_sample(s, &smp);
	ctx_printf(ctx, "%s%st %6.2f s  speed %6.1f rpm  bottle %5.2f bar  "
	           "purge %3.0f %%  gas %5.1f %%LEL  %s\n", who,
	           who[0] ? "  " : "", smp.t, smp.speed * AS_RPM,
	           smp.p_tank * 1e-5, smp.purge * 100.0, smp.gas_lel * 100.0,
	           as_seq_state_name(smp.state));
}

/* Advance to the next whole second (or the outcome); 0 or CMD_ERROR. */
static int
watch_second(cmd_ctx *ctx, as_sim *s)
{
	char err[256] = "";
	as_sample smp;
	double dt;

	as_sim_sample(s, &smp);
	dt = floor(smp.t + 1e-9) + 1.0 - smp.t;
	if (as_sim_run(s, AS_RUN_TIME, dt, AS_EV_START, err, sizeof err) >=
	    AS_ERR_STATE)
		return ctx_error(ctx, "watch: %s", err);
	return CMD_OK;
}

static void
watch_outcome(cmd_ctx *ctx, const char *who, const as_sim *s)
{
	const as_metrics *m = as_sim_metrics(s);

	ctx_printf(ctx, "%s%soutcome %s: %s\n", who, who[0] ? "  " : "",
	           !m->ended ? "none" : m->success ? "success" : "failure",
	           m->reason);
}

static int
watch_batch(cmd_ctx *ctx)
{
	char *av[] = { "start", NULL };
	int st;

	/* `inject' before any start leaves an engine at rest that holds the
	 * prepared faults but was never started: it is pressed here too, or
	 * the loop would watch it stand still for an hour */
	if (ctx->sim == NULL || !as_sim_metrics(ctx->sim)->started ||
	    watch_done(ctx->sim)) {
		st = cmd_execute(ctx, 1, av);
		if (st != CMD_OK)
			return st;
	}
	watch_line(ctx, "", ctx->sim);
	while (!watch_done(ctx->sim)) {
		if ((st = watch_second(ctx, ctx->sim)) != CMD_OK)
			return st;
		watch_line(ctx, "", ctx->sim);
	}
	watch_outcome(ctx, "", ctx->sim);
	ctx->events_shown = as_sim_event_count(ctx->sim);
	return CMD_OK;
}

static int
watch_compare_batch(cmd_ctx *ctx, char **modes, int n, int no_faults)
{
	as_sim *sim[4] = { NULL, NULL, NULL, NULL };
	char err[256];
	int i, st = CMD_OK, busy = 1;

	for (i = 0; i < n && st == CMD_OK; i++) {
		as_scenario *sc = as_scenario_dup(ctx->sc);

		if (sc != NULL && no_faults)
			as_scenario_fault_clear(sc, -1, NULL, 0);
		if (i == 0 && sc != NULL)
			cmd_faults_line(ctx, sc, no_faults, 0);
		if (sc == NULL ||
		    as_scenario_set(sc, "control.mode", modes[i], err,
		                    sizeof err) != 0 ||
		    (sim[i] = as_sim_new(sc, err, sizeof err)) == NULL ||
		    as_sim_start(sim[i], err, sizeof err) != 0)
			st = ctx_error(ctx, "watch: %s: %s", modes[i],
			               sc == NULL ? "out of memory" : err);
		as_scenario_free(sc);
	}
	while (st == CMD_OK && busy) {
		for (i = 0; i < n; i++)
			watch_line(ctx, modes[i], sim[i]);
		busy = 0;
		for (i = 0; i < n && st == CMD_OK; i++)
			if (!watch_done(sim[i])) {
				busy = 1;
				st = watch_second(ctx, sim[i]);
			}
	}
	for (i = 0; i < n; i++) {
		if (st == CMD_OK)
			watch_outcome(ctx, modes[i], sim[i]);
		as_sim_free(sim[i]);
	}
	return st;
}

/* --speed X: the dashboard's speeds of time, 0 for "max". */
static int
watch_speed(cmd_ctx *ctx, const char *w, double *speed)
{
	static const double ok[] = { 0.1, 0.2, 0.5, 1, 2, 5, 10 };
	char *end;
	double v;

	if (strcmp(w, "max") == 0) {
		*speed = 0;
		return CMD_OK;
	}
	v = strtod(w, &end);
	if (end != w && (*end == '\0' || strcmp(end, "x") == 0))
		for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++)
			if (v == ok[i]) {
				*speed = v;
				return CMD_OK;
			}
	return ctx_error(ctx, "watch --speed: '%s': one of 0.1 0.2 0.5 1 2 5 "
	                 "10 (times real time) or max", w);
}

/* watch --replay FILE [--speed X]: the journal played back on the
 * dashboard; anywhere else the batch `replay', which runs the very same
 * commands and checks. */
static int
watch_replay(cmd_ctx *ctx, int argc, char **argv, int tty)
{
	char err[800], w0[] = "replay";
	char *av[] = { w0, NULL, NULL };
	double speed = 1;
	int i, r;

	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--replay") == 0 && i + 1 < argc && !av[1])
			av[1] = argv[++i];
		else if (strcmp(argv[i], "--speed") == 0 && i + 1 < argc) {
			if (watch_speed(ctx, argv[++i], &speed) != CMD_OK)
				return CMD_ERROR;
		} else
			return ctx_error(ctx, "usage: watch --replay FILE [--speed "
			                 "X]");
	}
	if (av[1] == NULL)
		return ctx_error(ctx, "usage: watch --replay FILE [--speed X]");
	if (!tty)
		return cmd_execute(ctx, 2, av);
	fflush(ctx->out);
	r = tui_replay(ctx, av[1], speed, err, sizeof err);
	if (r < 0)
		return ctx_error(ctx, "watch: %s", err);
	if (r == 1)
		return CMD_ERROR;
	if (r == 2)
		return ctx_error(ctx, "%s", err);
	ctx_info(ctx, "%s\n", err);
	return CMD_OK;
}

static int
watch_exec(cmd_ctx *ctx, int argc, char **argv)
{
	char err[256];
	char *modes[5];
	int i, nmodes = 0, no_faults = 0, st, oview = ctx->trainee_view;
	int tty = isatty(fileno(ctx->out)) && isatty(STDIN_FILENO);

	for (i = 1; i < argc; i++)
		if (strcmp(argv[i], "--replay") == 0)
			return watch_replay(ctx, argc, argv, tty);
	if (argc == 2 && strcmp(argv[1], "--trainee") == 0) {
		/* the trainee's view for the while (as `view trainee' has it):
		 * the dashboard follows ctx->trainee_view */
		ctx->trainee_view = 1;
		st = watch_exec(ctx, 1, argv);
		ctx->trainee_view = oview;
		return st;
	}
	if (argc > 1) {
		if (strcmp(argv[1], "compare") != 0)
			return cmd_usage(ctx, &cmd_watch_entry);
		for (i = 2; i < argc; i++) {
			if (strcmp(argv[i], "--no-faults") == 0)
				no_faults = 1;
			else if (nmodes == 4)
				return ctx_error(ctx, "watch compare: at most 4 modes");
			else
				modes[nmodes++] = argv[i];
		}
		if (nmodes < 2)
			return cmd_usage(ctx, &cmd_watch_entry);
	}
	if (!tty)
		return nmodes > 0 ? watch_compare_batch(ctx, modes, nmodes,
		                                        no_faults) :
		       watch_batch(ctx);
	/* the dashboard's columns follow the session's scenario, faults and
	 * all (unless --no-faults), as its `:' commands change it */
	fflush(ctx->out);
	if (tui_dashboard(ctx, nmodes > 0 ? modes : NULL, nmodes, no_faults,
	                  err, sizeof err) != 0)
		return ctx_error(ctx, "watch: %s", err);
	return CMD_OK;
}
