/*
 * cmd-plant-engine.c - the single engine's `ack', `stop' and `step' on
 * the plant's engine `engine NAME' chose: each on a copy of the plant,
 * which replaces the session's only when it succeeded (a refusal changes
 * nothing), as `start' and `run' on a plant do.  The engine library
 * decides (plant_engine.h, as_plant_run); this file words it.
 */
#include "cli/cmd-plant-engine.h"

#include <math.h>
#include <stdio.h>

#include "airstart/plant.h"
#include "airstart/plant_engine.h"
#include "cli/cmd-plant-fault.h"

/* The most plant time one `step' runs: an engine barely turning would
 * otherwise run the plant for ever. */
#define PE_STEP_MAX_S 10.0

static int
pe_sel(const cmd_ctx *ctx)
{
	return (int)ctx->ses.plant_sel;
}

static const char *
pe_name(const cmd_ctx *ctx)
{
	return as_plant_desc_engine(as_plant_desc_of(ctx->ses.plant),
	                            pe_sel(ctx))->name;
}

static void
pe_take(cmd_ctx *ctx, as_plant *p)
{
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
}

int
plant_engine_ack(cmd_ctx *ctx, long id)
{
	char err[256];
	as_plant *p = as_plant_dup(ctx->ses.plant);
	int n;

	if (p == NULL)
		return ctx_error(ctx, "out of memory");
	if ((n = as_plant_alarm_ack(p, pe_sel(ctx), (int)id, err,
	                            sizeof err)) < 0) {
		as_plant_free(p);
		return ctx_error(ctx, "ack: %s: %s", pe_name(ctx), err);
	}
	pe_take(ctx, p);
	if (n == 0)
		ctx_printf(ctx, "%s: no alarm to acknowledge\n", pe_name(ctx));
	else
		ctx_info(ctx, "%s: %d alarm%s acknowledged\n", pe_name(ctx), n,
		         n == 1 ? "" : "s");
	return CMD_OK;
}

int
plant_engine_stop(cmd_ctx *ctx)
{
	char err[256];
	as_plant *p = as_plant_dup(ctx->ses.plant);

	if (p == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_plant_stop(p, pe_sel(ctx), err, sizeof err) != 0) {
		as_plant_free(p);
		return ctx_error(ctx, "stop: %s: %s", pe_name(ctx), err);
	}
	pe_take(ctx, p);
	ctx_info(ctx, "%s: stopped (valve closed, gas off; it coasts)\n",
	         pe_name(ctx));
	return CMD_OK;
}

/* Revolutions engine i has turned (its crank angle, unwrapped). */
static double
pe_revs(const as_plant *p, int i)
{
	as_sample s;

	as_sim_sample(as_plant_sim(p, i), &s);
	return s.crank_angle / (2.0 * M_PI);
}

/* Engine i's revolutions a second now. */
static double
pe_rps(const as_plant *p, int i)
{
	as_sample s;

	as_sim_sample(as_plant_sim(p, i), &s);
	return fabs(s.speed) / (2.0 * M_PI);
}

/* Engine i turns (above a hundredth of a revolution a second). */
static int
pe_turning(const as_plant *p, int i)
{
	return pe_rps(p, i) > 0.01;
}

/* The next interval: the plant's, or less to land near the revolutions
 * still to turn at the speed now (not under a millisecond). */
static double
pe_dt(const as_plant *p, int i, double left)
{
	double dt = as_plant_desc_sync(as_plant_desc_of(p)), rps = pe_rps(p, i);

	if (rps > 0.01 && left / rps < dt)
		dt = fmax(left / rps, 1e-3);
	return dt;
}

/* The whole plant on its clock, an interval at a time, until the chosen
 * engine has turned revs more (or PE_STEP_MAX_S has passed, or it does
 * not turn: one interval then): its other engines and the air go on with
 * it, as they must on one clock. */
int
plant_engine_step(cmd_ctx *ctx, double revs)
{
	char err[600];
	as_plant *p = as_plant_dup(ctx->ses.plant);
	int i = pe_sel(ctx);
	double r0, t0, dt;

	if (p == NULL)
		return ctx_error(ctx, "out of memory");
	r0 = pe_revs(p, i);
	t0 = as_plant_time(p);
	do {
		dt = pe_dt(p, i, revs - fabs(pe_revs(p, i) - r0));
		if (as_plant_run(p, dt, err, sizeof err) != AS_OK) {
			as_plant_free(p);
			return ctx_error(ctx, "step: %s", err);
		}
	} while (fabs(pe_revs(p, i) - r0) < revs - 1e-3 && pe_turning(p, i) &&
	         as_plant_time(p) - t0 < PE_STEP_MAX_S);
	pe_take(ctx, p);
	ctx_info(ctx, "%s: %.2f rev in %.3f s (plant t = %.3f s)\n",
	         pe_name(ctx), fabs(pe_revs(p, i) - r0), as_plant_time(p) - t0,
	         as_plant_time(p));
	plant_fault_news(ctx, t0);
	return CMD_OK;
}
