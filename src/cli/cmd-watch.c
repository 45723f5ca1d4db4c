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

#include "cli/cmd-opt.h"
#include "cli/front.h"
#include "airstart/physics.h"

#define WATCH_MAX_S 3600.0

static int watch_exec(cmd_ctx *, int, char **);

/* The dashboard's speeds of time, as Tab offers them (watch_speed reads
 * them, "2x" too). */
static const char *const watch_speeds[] = {
	"0.1", "0.2", "0.5", "1", "2", "5", "10", "max", NULL
};
static const cmd_opt watch_opt_trainee = {
	.name = "--trainee", .kind = CMD_OPT_FLAG,
	.help = "alone: the dashboard in the trainee's view, as after view "
	        "trainee",
};
/* its own, not cmd_opt_no_faults: here it goes with compare alone */
static const cmd_opt watch_opt_no_faults = {
	.name = "--no-faults", .kind = CMD_OPT_FLAG,
	.help = "with compare: each mode without the prepared faults",
};
static const cmd_opt watch_opt_replay = {
	.name = "--replay", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "play the journal FILE (see record) back on the dashboard; "
	        "not on a terminal, replay FILE",
};
static const cmd_opt watch_opt_speed = {
	.name = "--speed", .arg = "X", .kind = CMD_OPT_TEXT,
	.words = watch_speeds,
	.help = "with --replay: X times real time, one of 0.1 0.2 0.5 1 2 5 "
	        "10 or max (default 1)",
};
static const cmd_opt *const watch_opts[] = {
	&watch_opt_trainee, &watch_opt_no_faults, &watch_opt_replay,
	&watch_opt_speed, NULL
};

const cmd_entry cmd_watch_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"watch", "dashboard", "sequence", 0, 6, "[--trainee|compare MODES]",
	"the live dashboard (a status line per second when not a terminal); "
	"--replay FILE [--speed X] plays a journal back on it; with a plant "
	"loaded, the plant view: 1-9 an engine's panel, v back, b blackout",
	watch_exec,
	NULL, watch_opts
};

/* What the words of `watch' say (watch_read): its options in any order,
 * and `compare' as the first word with the modes after it. */
typedef struct watch_args {
	char *replay;                 /* --replay FILE: the word of argv */
	const char *speed;            /* --speed X */
	int replaying;                /* --replay given, with a file or not */
	int trainee, no_faults;
	int compare, nmodes;          /* nmodes may be one more than 4 */
	char *modes[5];
	int odd;                      /* a word that no form of watch takes */
} watch_args;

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
	if (ctx->ses.sim == NULL || !as_sim_metrics(ctx->ses.sim)->started ||
	    watch_done(ctx->ses.sim)) {
		st = cmd_execute(ctx, 1, av);
		if (st != CMD_OK)
			return st;
	}
	watch_line(ctx, "", ctx->ses.sim);
	while (!watch_done(ctx->ses.sim)) {
		if ((st = watch_second(ctx, ctx->ses.sim)) != CMD_OK)
			return st;
		watch_line(ctx, "", ctx->ses.sim);
	}
	watch_outcome(ctx, "", ctx->ses.sim);
	ctx->ses.events_shown = as_sim_event_count(ctx->ses.sim);
	return CMD_OK;
}

static int
watch_compare_batch(cmd_ctx *ctx, char **modes, int n, int no_faults)
{
	as_sim *sim[4] = { NULL, NULL, NULL, NULL };
	char err[256];
	int i, st = CMD_OK, busy = 1;

	for (i = 0; i < n && st == CMD_OK; i++) {
		as_scenario *sc = as_scenario_dup(ctx->ses.sc);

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

/* The words into *a.  An unknown option is refused here with the nearest
 * one; a value missing (the option the last word), --replay twice or a
 * word out of place is only marked, for the usage of the form meant
 * (watch_exec).  CMD_OK or reported. */
static int
watch_read(cmd_ctx *ctx, int argc, char **argv, watch_args *a)
{
	const cmd_opt *o;
	cmd_optval v;

	memset(a, 0, sizeof *a);
	for (int i = 1; i < argc; i++) {
		if (argv[i][0] != '-') {
			if (i == 1 && strcmp(argv[i], "compare") == 0)
				a->compare = 1;
			else if (!a->compare)
				a->odd = 1;
			else if (a->nmodes < 5)
				a->modes[a->nmodes++] = argv[i];
			continue;
		}
		o = cmd_opt_find(watch_opts, argv[i]);
		a->replaying |= o == &watch_opt_replay;
		if (o != NULL && o->arg != NULL && i + 1 == argc) {
			a->odd = 1;
			break;
		}
		if (cmd_opt_read(ctx, "watch", watch_opts, argc, argv, &i, &v) !=
		    CMD_OK)
			return CMD_ERROR;
		if (v.opt == &watch_opt_replay) {
			a->odd |= a->replay != NULL;
			a->replay = argv[i];   /* cmd_opt_read stepped onto FILE */
		} else if (v.opt == &watch_opt_speed) {
			a->speed = v.text;
		} else if (v.opt == &watch_opt_trainee) {
			a->trainee = 1;
		} else {
			a->no_faults = 1;
		}
	}
	return CMD_OK;
}

/* watch --replay FILE [--speed X]: the journal played back on the
 * dashboard; anywhere else the batch `replay', which runs the very same
 * commands and checks. */
static int
watch_replay(cmd_ctx *ctx, const watch_args *a, int tty)
{
	char err[800], w0[] = "replay";
	char *av[] = { w0, NULL, NULL };
	double speed = 1;
	int r;

	if (a->replay == NULL || a->odd || a->trainee || a->no_faults ||
	    a->compare)
		return ctx_error(ctx, "usage: watch --replay FILE [--speed X]");
	if (a->speed != NULL && watch_speed(ctx, a->speed, &speed) != CMD_OK)
		return CMD_ERROR;
	av[1] = a->replay;
	if (!tty)
		return cmd_execute(ctx, 2, av);
	if (ctx->front == NULL || ctx->front->replay == NULL)
		return ctx_error(ctx, "watch: no dashboard in this program");
	fflush(ctx->io.out);
	r = ctx->front->replay(ctx, av[1], speed, err, sizeof err);
	if (r < 0)
		return ctx_error(ctx, "watch: %s", err);
	if (r == 1)
		return CMD_ERROR;
	if (r == 2)
		return ctx_error(ctx, "%s", err);
	ctx_info(ctx, "%s\n", err);
	return CMD_OK;
}

/* The dashboard on the current start or on modes side by side; not on a
 * terminal, their status lines. */
static int
watch_live(cmd_ctx *ctx, char **modes, int n, int no_faults, int tty)
{
	char err[256];

	if (!tty)
		return n > 0 ? watch_compare_batch(ctx, modes, n, no_faults) :
		       watch_batch(ctx);
	/* the dashboard's columns follow the session's scenario, faults and
	 * all (unless --no-faults), as its `:' commands change it */
	if (ctx->front == NULL || ctx->front->dashboard == NULL)
		return ctx_error(ctx, "watch: no dashboard in this program");
	fflush(ctx->io.out);
	if (ctx->front->dashboard(ctx, n > 0 ? modes : NULL, n, no_faults, err,
	                          sizeof err) != 0)
		return ctx_error(ctx, "watch: %s", err);
	return CMD_OK;
}

static int
watch_exec(cmd_ctx *ctx, int argc, char **argv)
{
	watch_args a;
	int st, oview = ctx->trainee_view;
	int tty = isatty(fileno(ctx->io.out)) && isatty(STDIN_FILENO);

	if (watch_read(ctx, argc, argv, &a) != CMD_OK)
		return CMD_ERROR;
	if (a.replaying)
		return watch_replay(ctx, &a, tty);
	if (a.trainee && argc == 2) {
		/* the trainee's view for the while (as `view trainee' has it):
		 * the dashboard follows ctx->trainee_view */
		ctx->trainee_view = 1;
		st = watch_live(ctx, NULL, 0, 0, tty);
		ctx->trainee_view = oview;
		return st;
	}
	if (a.speed != NULL)
		return ctx_error(ctx, "watch: --speed goes with --replay: usage: "
		                 "watch --replay FILE [--speed X]");
	if (a.odd || a.trainee || (a.no_faults && !a.compare))
		return cmd_usage(ctx, &cmd_watch_entry);
	if (a.nmodes > 4)
		return ctx_error(ctx, "watch compare: at most 4 modes");
	if (a.compare && a.nmodes < 2)
		return cmd_usage(ctx, &cmd_watch_entry);
	return watch_live(ctx, a.modes, a.nmodes, a.no_faults, tty);
}
