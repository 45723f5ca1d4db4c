/*
 * cmd-plant-seq.c - the plant's clock from the operator's side: `run'
 * and `step' with a plant advance its one clock (pms.h's sequence steps
 * with it), and what the sequence under way brings is said as it
 * becomes final: each event with its engine's name (or the PMS's), and,
 * once every engine pressed (or asked by the PMS) has ended, the
 * outcome: the operator's a line per engine as a start's end reads and
 * the receivers after, the blackout's its lines and answers
 * (cmd-blackout.c).  `start' on a plant only presses (cmd-plant.c), as on
 * the single engine, so the dashboard's clock carries a plant's starts
 * and a blackout the same way a `run' does.  A run by the chosen
 * engine's revolutions (`step', `run N rev') or to an event stops where
 * the engine meets it, the library finding that time (plant_until.c).
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/plant.h"
#include "airstart/pms.h"
#include "cli/cmd-blackout.h"
#include "cli/cmd-plant-fault.h"

#define PS_EPS 1e-9              /* s */

/* The sequence's events final on p since the first n0, delivered. */
static void
deliver(cmd_ctx *ctx, const as_plant *p, int n0)
{
	const as_pms_event *ev;
	int n = as_plant_seq_events(p, &ev);

	for (int k = n0; k < n; k++)
		bk_event(ctx, as_plant_desc_of(p), &ev[k]);
}

/* The operator's outcome: each engine pressed as its start ended, and
 * the receivers after. */
static void
operator_outcome(cmd_ctx *ctx, const as_plant *p, const as_pms_outcome *o)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	int ran = 0, asked = 0;

	for (int i = 0; i < o->nengines; i++) {
		const as_metrics *m = as_sim_metrics(as_plant_sim(p, i));
		if (!o->eng[i].asked)
			continue;
		asked++;
		ran += o->eng[i].ran;
		ctx_printf(ctx, "%-4s %s at %.3f s: %s; air used %.3f kg\n",
		           as_plant_desc_engine(d, i)->name,
		           m->success ? "success" : "failure", m->t_end_s, m->reason,
		           m->air_used_kg);
	}
	ctx_printf(ctx, "%d of %d engine%s pressed running at t = %.3f s; "
	           "receivers", ran, asked, asked == 1 ? "" : "s",
	           as_plant_time(p));
	for (int r = 0; r < o->nreceivers; r++)
		ctx_printf(ctx, "%s %s %.2f bar", r ? "," : "",
		           as_plant_desc_receiver(d, r)->name, o->receiver_bar[r]);
	ctx_printf(ctx, "\n");
}

/* The events since n0, and the outcome when the sequence has ended (the
 * sequence then collected from the plant). */
void
plant_seq_news(cmd_ctx *ctx, int n0)
{
	as_plant *p = ctx->ses.plant;
	as_plant_seq_kind kind = as_plant_seq_kind_of(p);
	as_pms_outcome o;

	deliver(ctx, p, n0);
	if (kind == AS_PLANT_SEQ_NONE || !as_plant_seq_ended(p))
		return;
	as_plant_seq_end(p, &o);
	if (kind == AS_PLANT_SEQ_BLACKOUT) {
		/* the blackout's answer, as `blackout' prints it quiet or not */
		bk_store_outcome(ctx, &o);
		bk_print_outcome(ctx, as_plant_desc_of(p), &o);
	} else if (!ctx->io.quiet) {
		operator_outcome(ctx, p, &o);
	}
	as_pms_outcome_free(&o);
}

/* The sequence's final events on the session's plant now. */
int
plant_seq_count(const cmd_ctx *ctx)
{
	const as_pms_event *ev;

	return as_plant_seq_events(ctx->ses.plant, &ev);
}

typedef enum ps_kind { PS_END, PS_TIME, PS_UNTIL_T, PS_EVENT, PS_REVS } ps_kind;

/* The words after run/step into what to run to. */
static int
ps_parse(cmd_ctx *ctx, int argc, char **argv, int step, ps_kind *kind,
         double *v)
{
	const char *nm = step ? "step" : "run";
	char text[128] = "", err[300], *end;

	*kind = step ? PS_REVS : PS_END;
	*v = 1.0;
	if (argc < 2)
		return CMD_OK;
	if (!step && strcmp(argv[1], "until") == 0) {
		if (argc != 3)
			return ctx_error(ctx, "run until: give an event or a time "
			                 "(run until success, run until 30 s)");
		*v = strtod(argv[2], &end);
		if (end != argv[2] && (*end == '\0' || strcmp(end, "s") == 0)) {
			*kind = PS_UNTIL_T;
			return CMD_OK;
		}
		if ((*v = as_event_parse(argv[2])) < 0)
			return ctx_error(ctx, "unknown event '%s'; see 'help run' or "
			                 "man airstart, EVENTS", argv[2]);
		*kind = PS_EVENT;
		return CMD_OK;
	}
	cmd_join(argc, argv, 1, text, sizeof text);
	*v = strtod(text, &end);
	while (*end == ' ')
		end++;
	if (end != text && (strcmp(end, "rev") == 0 || strcmp(end, "revs") == 0 ||
	                    (step && *end == '\0'))) {
		*kind = PS_REVS;
	} else if (as_unit_parse(AS_QTY_TIME, "s", text, v, err,
	                         sizeof err) != 0) {
		return ctx_error(ctx, "%s %s: with a plant, %s takes a time (%s 10 "
		                 "s), revolutions of the chosen engine (N rev)%s: %s",
		                 nm, text, nm, nm, step ? "" : ", until EVENT, until "
		                 "T or nothing (to the end of every start under way)",
		                 err);
	} else {
		*kind = PS_TIME;
	}
	if (!(*v > 0.0) || !isfinite(*v) ||
	    (*kind == PS_TIME && *v > AS_RUN_MAX_S))
		return ctx_error(ctx, "%s %s: the amount must be above 0 (a time "
		                 "at most %g s)", nm, text, AS_RUN_MAX_S);
	return CMD_OK;
}

/* `run' and `step' with a plant, on a copy that becomes the session's. */
static int
ps_exec(cmd_ctx *ctx, int argc, char **argv, int step)
{
	char err[600] = "";
	double v, t0;
	ps_kind kind;
	as_plant *p;
	int n0, st, got = 1, sel = (int)ctx->ses.plant_sel;
	double turned = 0.0;

	if ((st = ps_parse(ctx, argc, argv, step, &kind, &v)) != CMD_OK)
		return st;
	t0 = as_plant_time(ctx->ses.plant);
	if (kind == PS_UNTIL_T && !(v > t0 + PS_EPS && v - t0 <= AS_RUN_MAX_S))
		return ctx_error(ctx, "run until %.17g s: the plant is at %.17g s; "
		                 "give a later time (at most %g s on)", v, t0,
		                 AS_RUN_MAX_S);
	if ((kind == PS_END || kind == PS_EVENT) &&
	    as_plant_seq_kind_of(ctx->ses.plant) == AS_PLANT_SEQ_NONE)
		return ctx_error(ctx, "%s: no start under way; use start first",
		                 kind == PS_END ? "run" : "run until");
	if ((p = as_plant_dup(ctx->ses.plant)) == NULL)
		return ctx_error(ctx, "out of memory");
	n0 = plant_seq_count(ctx);
	ctx->frozen = 0;   /* an instructor's run ends a freeze */
	switch (kind) {
	case PS_END:
		st = as_plant_seq_run(p, INFINITY, 1, err, sizeof err) == AS_OK ?
		     0 : -1;
		break;
	case PS_TIME:
	case PS_UNTIL_T:
		st = as_plant_seq_run(p, kind == PS_TIME ? t0 + v : v, 0, err,
		                      sizeof err) == AS_OK ? 0 : -1;
		break;
	case PS_EVENT:
		st = got = as_plant_seq_run_event(p, (int)v, err, sizeof err);
		break;
	default:
		st = as_plant_seq_run_revs(p, sel, v, &turned, err, sizeof err);
		break;
	}
	if (st < 0) {
		as_plant_free(p);
		return ctx_error(ctx, "%s", err);
	}
	if (kind == PS_REVS && st == 2) {
		as_plant_free(p);
		return ctx_error(ctx, "step: %s; step N s advances the plant's "
		                 "clock", err);
	}
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
	plant_seq_news(ctx, n0);
	plant_fault_news(ctx, t0);
	if (kind == PS_REVS)
		ctx_info(ctx, "%s: %.3f rev in %.3f s%s (plant t = %.3f s)\n",
		         as_plant_desc_engine(as_plant_desc_of(p), sel)->name,
		         turned, as_plant_time(p) - t0, st == 1 ? ", then at rest "
		         "for a minute" : "", as_plant_time(p));
	if (!got)
		return ctx_error(ctx, "run until %s: every start under way ended "
		                 "without it", argv[2]);
	return CMD_OK;
}

int
plant_cmd_run(cmd_ctx *ctx, int argc, char **argv)
{
	return ps_exec(ctx, argc, argv, 0);
}

int
plant_cmd_step(cmd_ctx *ctx, int argc, char **argv)
{
	return ps_exec(ctx, argc, argv, 1);
}
