/*
 * cmd-sequence.c - the start sequence from the operator's side: press
 * start, let the simulation run (by time, revolutions or to an event),
 * stop, and read the gauges and the event log.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cmd-plant-engine.h"
#include "cli/cmd-plant-fault.h"
#include "airstart/campaign.h"
#include "airstart/params.h"
#include "cli/runs.h"
#include "airstart/physics.h"

static int seq_start(cmd_ctx *, int, char **);
static int seq_step(cmd_ctx *, int, char **);
static int seq_run(cmd_ctx *, int, char **);
static int seq_stop(cmd_ctx *, int, char **);
static int seq_status(cmd_ctx *, int, char **);
static int seq_events(cmd_ctx *, int, char **);
static int seq_after_run(cmd_ctx *ctx, as_status rs, const char *err);

/* start's word: with a plant, all or an engine's name */
static void
cpl_args_start(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)w;
	if (nw == 1)
		plant_cpl_engines(c, ctx, 1);
}

const cmd_entry cmd_start_entry = {
	.flags = CMD_TRAINEE,
	"start", NULL, "sequence", 0, 1, "[all | ENGINE]",
	"press the start button (a fresh start); with a plant: all engines or "
	"one (run carries them)", seq_start,
	cpl_args_start, NULL
};
const cmd_entry cmd_run_entry = {
	.flags = 0,
	"run", NULL, "sequence", 0, 2, "[TIME | N rev | until EVENT]",
	"run to the start's end, for a time, to an event (until T: to time T "
	"s)", seq_run,
	cpl_args_run, NULL
};
const cmd_entry cmd_step_entry = {
	.flags = 0,
	"step", NULL, "sequence", 0, 2, "[N [rev] | N s | N ms]",
	"advance a little: N revolutions, one by default", seq_step,
	cpl_args_step, NULL
};
const cmd_entry cmd_stop_entry = {
	.flags = CMD_TRAINEE,
	"stop", "abort", "sequence", 0, 0, "",
	"operator stop: valve closed, gas off, the engine coasts", seq_stop,
	NULL, NULL
};
const cmd_entry cmd_status_entry = {
	.flags = CMD_TRAINEE,
	"status", NULL, "sequence", 0, 0, "",
	"one line of gauges and the sequence state", seq_status,
	NULL, NULL
};
const cmd_entry cmd_events_entry = {
	.flags = 0,
	"events", NULL, "sequence", 0, 0, "",
	"every event of the current start", seq_events,
	NULL, NULL
};

#define SEQ_MAX_RUN_S 3600.0      /* one simulated hour: seconds of CPU */
#define SEQ_MAX_RUN_REVS 20000.0  /* about an hour at idle speed */
#define SEQ_TIME_EPS 1e-9         /* s: a run by time that far from its
                                     goal has reached it */

static void
seq_print_event(cmd_ctx *ctx, const as_event *ev)
{
	if (ev->text[0] != '\0')
		ctx_printf(ctx, "%8.3f s  %-14s  %s\n", ev->t,
		           as_event_name(ev->kind), ev->text);
	else
		ctx_printf(ctx, "%8.3f s  %s\n", ev->t, as_event_name(ev->kind));
}

/* The events since the last call, so the operator sees each one once. */
void
cmd_print_new_events(cmd_ctx *ctx)
{
	int n = as_sim_event_count(ctx->ses.sim);

	for (; ctx->ses.events_shown < n; ctx->ses.events_shown++)
		if (!ctx->io.quiet && !ctx->io.event_pane)
			seq_print_event(ctx, as_sim_event_at(ctx->ses.sim,
			                                     ctx->ses.events_shown));
}

static int
seq_need_start(cmd_ctx *ctx)
{
	if (ctx->ses.sim != NULL)
		return CMD_OK;
	return ctx_error(ctx, "no start yet; use 'start' first");
}

/*
 * Every press of the button begins from rest with the scenario as it is
 * now, on the bottle the engine was left with (the session's starts draw
 * on one bottle, until `refill' or `reset'), its prepared faults armed at
 * their triggers (as_sim_new_bottle); the trace is attached before the
 * press so that it sees the very first instant.
 */
static void
seq_next_bottle(const cmd_ctx *ctx, as_bottle *out)
{
	as_bottle b = { 0 }, full;

	/* the receiver as the last start and the time since have left it,
	 * its temperature too: the room warms it back (tank.heat_tau), and
	 * a reset to the room's temperature at the same pressure would take
	 * air out of it (campaigns keep that thesis's reset, Section 6.7.1) */
	if (ctx->ses.sim != NULL)
		as_sim_bottle(ctx->ses.sim, 1, &b);
	/* a bottle nothing has drawn on is full at tank.pressure as set now;
	 * the plant's interlock state (turning gear, a pending re-purge) and
	 * the gas in the manifold stay as they were; one that time has run
	 * on (the compressor may have charged it) is carried as it is */
	if (ctx->ses.sim == NULL || (b.starts == 0 && b.purges == 0 && !b.own)) {
		as_bottle_full(ctx->ses.sc, &full);
		full.repurge = b.repurge;
		full.turning_gear = b.turning_gear;
		full.shutdown = b.shutdown;
		full.gas_set = b.gas_set;
		full.gas_lel = b.gas_lel;
		b = full;
	}
	*out = b;
}

as_sim *
cmd_next_sim(cmd_ctx *ctx, char *err, size_t errlen)
{
	as_bottle b;
	double least;

	seq_next_bottle(ctx, &b);
	/* the low-air alarm's level, the least starting pressure: searched
	 * once per change of the scenario (a failed search leaves the
	 * break-away level, and as_sim_new says what is wrong) */
	(void)as_scenario_least_start(ctx->ses.sc, &least, err, errlen);
	return as_sim_new_like(ctx->ses.sc, &b, ctx->ses.sim, err, errlen);
}

as_sim *
cmd_fresh_sim(cmd_ctx *ctx, char *err, size_t errlen)
{
	if (ctx->sandbox.on && ctx->sandbox.sims_left-- <= 0) {
		snprintf(err, errlen, "the fuzz sandbox's simulations are spent");
		return NULL;
	}
	return cmd_next_sim(ctx, err, errlen);
}

static int
seq_start(cmd_ctx *ctx, int argc, char **argv)
{
	char err[256];
	as_sim *sim;
	int st;

	if (ctx->ses.plant != NULL)
		return plant_cmd_start(ctx, argc > 1 ? argv[1] : NULL);
	if (argc > 1)
		return ctx_error(ctx, "start %s: no plant loaded; start takes a "
		                 "word only with a plant (plant FILE)", argv[1]);
	/* the engine as it stands (a start under way, the shaft turning),
	 * then the interlocks the fresh start carries, under the settings as
	 * they are now */
	if ((st = cmd_engine_busy(ctx, "start")) != CMD_OK) {
		exercise_start_busy(ctx);
		return st;
	}
	sim = cmd_fresh_sim(ctx, err, sizeof err);
	if (sim == NULL)
		return ctx_error(ctx, "%s", err);
	trace_attach(ctx, sim);
	exercise_start_attempt(ctx, sim);
	if (as_sim_can_start(sim, err, sizeof err) != 0 ||
	    as_sim_start(sim, err, sizeof err) != 0) {
		as_sim_free(sim);
		return ctx_error(ctx, "%s", err);
	}
	/* the start before, stopped with its valve still closing, keeps its
	 * record (runs_check waits for the valve) */
	runs_abandon(ctx);
	ctx_set_sim(ctx, sim);
	runs_begin(ctx);
	cmd_print_new_events(ctx);
	return CMD_OK;
}

/* "2.5 s", "300ms", "3 rev", "1.5" (seconds for run, revolutions for
 * step, as the dashboard's step key counts) into a run request. */
static int
seq_parse_amount(cmd_ctx *ctx, int argc, char **argv, as_run_kind *kind,
                 double *amount)
{
	int step = cmd_find(ctx, argv[0]) == &cmd_step_entry;
	const char *nm = step ? "step" : "run";
	char text[256], err[256];
	const char *unit;
	char *end;
	double v = strtod(argv[1], &end);

	unit = *end != '\0' ? end : argc > 2 ? argv[2] : "";
	if (end != argv[1] && (strcmp(unit, "rev") == 0 ||
	    strcmp(unit, "revs") == 0 || strcmp(unit, "revolutions") == 0 ||
	    (step && *unit == '\0'))) {
		*kind = AS_RUN_REVS;
	} else {
		cmd_join(argc, argv, 1, text, sizeof text);
		if (as_unit_parse(AS_QTY_TIME, "s", text, &v, err,
		                  sizeof err) != 0)
			return ctx_error(ctx, "%s: '%s': expected a time "
			                 "(2.5 s, 300 ms) or revolutions (3 rev)",
			                 nm, text);
		*kind = AS_RUN_TIME;
	}
	if (!(v > 0) || !isfinite(v))
		return ctx_error(ctx, "%s: the amount must be positive", nm);
	/* A typo must not keep the engine busy for hours (Ctrl-C aside). */
	if (*kind == AS_RUN_TIME && v > SEQ_MAX_RUN_S)
		return ctx_error(ctx, "%s: at most %g s at a time", nm,
		                 SEQ_MAX_RUN_S);
	if (*kind == AS_RUN_REVS && v > SEQ_MAX_RUN_REVS)
		return ctx_error(ctx, "%s: at most %g rev at a time", nm,
		                 SEQ_MAX_RUN_REVS);
	*amount = v;
	return CMD_OK;
}

/*
 * A run for a time runs that time.  The engine's run by time stops at a
 * start's outcome once the release valve has shut (its air figures final,
 * as_sim_air_final); the rest of the time is run on after it, the engine
 * running on its own or coasting, so an exercise's time limit or the
 * compressor's recharge comes as at the dashboard.  The amount left is
 * computed from the time the simulation stands at, as `run until T' does,
 * so a replay repeats the same steps.
 */
static as_status
seq_run_for(cmd_ctx *ctx, double amount, char *err, size_t errlen)
{
	as_sample smp;
	as_status rs;
	double goal;

	as_sim_sample(ctx->ses.sim, &smp);
	goal = smp.t + amount;
	for (;;) {
		rs = as_sim_run(ctx->ses.sim, AS_RUN_TIME, amount, AS_EV_START, err,
		                errlen);
		if (rs != AS_STOPPED)
			return rs;
		as_sim_sample(ctx->ses.sim, &smp);
		amount = goal - smp.t;
		if (!(amount > SEQ_TIME_EPS))
			return AS_OK;
	}
}

/* `run until T': T a number of seconds (a trailing "s" allowed), not an
 * event's name.  Nonzero when it is one, with the value in *t. */
static int
seq_until_time(const char *w, double *t)
{
	char *end;

	*t = strtod(w, &end);
	return end != w && (*end == '\0' || strcmp(end, "s") == 0);
}

/*
 * To the absolute simulated time t_goal: the dashboard's clock journals
 * each of its advances so (printed to 17 digits, read back to the same
 * double), and the amount is computed here from the time the simulation
 * stands at, both when the dashboard runs it and when a replay does, so
 * the replay repeats the very integrator steps.  It runs through a
 * start's outcome, as `run TIME' does (seq_run_for).
 */
static int
seq_run_until_time(cmd_ctx *ctx, double t_goal)
{
	char err[256] = "";
	as_sample smp;
	int st;

	if (!isfinite(t_goal))
		return ctx_error(ctx, "run until: the time must be a finite "
		                 "number of seconds");
	if ((st = cmd_sim_at_rest(ctx)) != CMD_OK)
		return st;
	as_sim_sample(ctx->ses.sim, &smp);
	if (!(t_goal > smp.t))
		return ctx_error(ctx, "run until %.17g s: the simulation is "
		                 "already at %.17g s; give a later time", t_goal,
		                 smp.t);
	if (t_goal - smp.t > SEQ_MAX_RUN_S)
		return ctx_error(ctx, "run until: at most %g s at a time (the "
		                 "simulation is at %.3f s)", SEQ_MAX_RUN_S, smp.t);
	ctx->frozen = 0;
	return seq_after_run(ctx, seq_run_for(ctx, t_goal - smp.t, err,
	                                      sizeof err), err);
}

static int
seq_run(cmd_ctx *ctx, int argc, char **argv)
{
	as_run_kind kind = AS_RUN_END;
	double amount = 0.0;
	int until = AS_EV_SUCCESS, st;
	char err[256] = "";
	as_status rs;

	if (ctx->ses.plant != NULL)
		return plant_cmd_run(ctx, argc, argv);
	if (argc > 1 && strcmp(argv[1], "until") == 0) {
		if (argc != 3)
			return cmd_usage(ctx, &cmd_run_entry);
		if (seq_until_time(argv[2], &amount))
			return seq_run_until_time(ctx, amount);
		until = as_event_parse(argv[2]);
		if (until < 0)
			return ctx_error(ctx, "unknown event '%s'; see 'help "
			                 "run' or man airstart, EVENTS", argv[2]);
		kind = AS_RUN_EVENT;
	} else if (argc > 1) {
		st = seq_parse_amount(ctx, argc, argv, &kind, &amount);
		if (st != CMD_OK)
			return st;
	}
	/* by time the engine at rest runs too: the air plant evolves */
	if ((st = kind == AS_RUN_TIME ? cmd_sim_at_rest(ctx) :
	     seq_need_start(ctx)) != CMD_OK)
		return st;
	ctx->frozen = 0;   /* an instructor's run ends a freeze */
	if (kind == AS_RUN_EVENT)
		amount = SEQ_MAX_RUN_S;   /* an event that never comes */
	rs = kind == AS_RUN_TIME ? seq_run_for(ctx, amount, err, sizeof err) :
	     as_sim_run(ctx->ses.sim, kind, amount, (as_event_kind)until, err,
	                sizeof err);
	return seq_after_run(ctx, rs, err);
}

/* Ctrl-C is the operator's wish, not a failure: the simulation stands at
 * its last completed step and the session goes on. */
static int
seq_after_run(cmd_ctx *ctx, as_status rs, const char *err)
{
	cmd_print_new_events(ctx);
	/* a trace row that failed interrupted the run: that, not Ctrl-C */
	if (ctx->trace.fp != NULL && ctx->trace.write_failed)
		return trace_failed(ctx);
	if ((rs == AS_STOPPED || rs == AS_OK) && err[0] != '\0')
		/* `run until EVENT' that the start's end or the time overtook */
		return ctx_error(ctx, "run: %s", err);
	if (rs == AS_OK || rs == AS_STOPPED)
		return CMD_OK;
	if (rs == AS_INTERRUPTED) {
		/* the terminal echoed ^C: start a fresh line */
		ctx_printf(ctx, "%s%s (%s); the simulation stands there\n",
		           ctx->io.interactive ? "\n" : "", err,
		           as_seq_state_name(as_sim_state(ctx->ses.sim)));
		return CMD_OK;
	}
	return ctx_error(ctx, "%s", err[0] != '\0' ? err : "run failed");
}

static int
seq_step(cmd_ctx *ctx, int argc, char **argv)
{
	as_run_kind kind = AS_RUN_REVS;
	double amount = 1.0;
	char err[256] = "";
	int st;

	if (ctx->ses.plant != NULL)
		return plant_cmd_step(ctx, argc, argv);
	if (argc > 1 && (st = seq_parse_amount(ctx, argc, argv, &kind,
	                                       &amount)) != CMD_OK)
		return st;
	if (ctx->ses.plant != NULL && kind != AS_RUN_REVS)
		return ctx_error(ctx, "step: with a plant, step takes "
		                 "revolutions of the engine chosen (run TIME "
		                 "runs the plant by time)");
	if (ctx->ses.plant != NULL)
		return plant_engine_step(ctx, amount);
	if ((st = cmd_sim_at_rest(ctx)) != CMD_OK)
		return st;
	return seq_after_run(ctx, as_sim_run(ctx->ses.sim, kind, amount,
	                                     AS_EV_COUNT, err, sizeof err), err);
}

static int
seq_stop(cmd_ctx *ctx, int argc, char **argv)
{
	char err[256];
	int st;

	(void)argc;
	(void)argv;
	if (ctx->ses.plant != NULL)
		return plant_engine_stop(ctx);
	if ((st = seq_need_start(ctx)) != CMD_OK)
		return st;
	if (as_sim_stop(ctx->ses.sim, err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	cmd_print_new_events(ctx);
	return CMD_OK;
}

/* Before the first start, and on the plant `reset' leaves, the gauges
 * read what the next start begins from. */
static int
seq_status(cmd_ctx *ctx, int argc, char **argv)
{
	as_sim *tmp = NULL;
	as_sample s;
	as_receivers r;
	char err[256], recv[96] = "", purge[24] = "n/a", gas[24] = "n/a";
	int gear;

	(void)argc;
	(void)argv;
	if (ctx->ses.plant != NULL)
		return plant_cmd_status(ctx);
	/* the plant nothing has happened to yet is made again by the next
	 * start (or time run) from the settings as they are now: the gauges
	 * read that one, the bottle the next start will use */
	if (ctx->ses.sim == NULL || cmd_sim_untouched(ctx->ses.sim)) {
		tmp = cmd_next_sim(ctx, err, sizeof err);
		if (tmp == NULL)
			return ctx_error(ctx, "%s", err);
	}
	as_sim_sample(tmp != NULL ? tmp : ctx->ses.sim, &s);
	gear = as_sim_turning_gear_engaged(tmp != NULL ? tmp : ctx->ses.sim);
	as_sim_receivers(tmp != NULL ? tmp : ctx->ses.sim, &r);
	as_sim_free(tmp);
	if (r.count == 2)   /* tank is the one in use */
		snprintf(recv, sizeof recv, "  receiver 1 %.2f bar  receiver 2 "
		         "%.2f bar  in use %s", r.p[0] / 1e5, r.p[1] / 1e5,
		         r.use == 3 ? "both" : r.use == 1 ? "1" : "2");
	/* a start on diesel purges nothing; a diesel has no gas detector */
	if (as_scenario_purges(ctx->ses.sc))
		snprintf(purge, sizeof purge, "%.0f %%", s.purge * 100.0);
	if (as_scenario_has_gas(ctx->ses.sc))
		snprintf(gas, sizeof gas, "%.1f %%LEL", s.gas_lel * 100.0);
	ctx_printf(ctx, "t %.3f s  speed %.1f rpm  tank %.2f bar  "
	           "pipe %.2f bar  starter %.2f bar  valve %.0f %%  "
	           "purge %s  gas %s  %s%s%s\n",
	           s.t, s.speed * AS_RPM, s.p_tank / 1e5, s.p_pipe / 1e5,
	           s.p_starter / 1e5, s.valve * 100.0, purge, gas,
	           as_seq_state_name(s.state),
	           gear ? "  turning gear engaged" : "", recv);
	return CMD_OK;
}

static int
seq_events(cmd_ctx *ctx, int argc, char **argv)
{
	int i, n, st;

	(void)argc;
	(void)argv;
	if (ctx->ses.plant != NULL)
		return plant_fault_events(ctx);
	if ((st = seq_need_start(ctx)) != CMD_OK)
		return st;
	n = as_sim_event_count(ctx->ses.sim);
	for (i = 0; i < n; i++)      /* the trainee's: symptoms, no causes */
		if (!ctx->trainee_view ||
		    !as_event_is_cause(as_sim_event_at(ctx->ses.sim, i)->kind))
			seq_print_event(ctx, as_sim_event_at(ctx->ses.sim, i));
	return CMD_OK;
}
