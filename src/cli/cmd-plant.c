/*
 * cmd-plant.c - the ship's starting-air plant from the operator's side:
 * `plant FILE' loads one into the session, `engine NAME' chooses the
 * engine the single-engine words address, and the plant's forms of
 * `status' (a line per engine), `start all' / `start NAME' (the buttons
 * pressed; `run' carries them: cmd-plant-seq.c) and `air' (the receivers
 * and compressors), which cmd-sequence.c and cmd-airplant.c hand over to
 * while a plant is loaded.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "airstart/params.h"
#include "airstart/plant.h"
#include "airstart/plant_faults.h"
#include "airstart/pms.h"
#include "cli/cmd-plant-fault.h"
#include "cli/complete_impl.h"

static int pl_plant(cmd_ctx *, int, char **);
static int pl_engine(cmd_ctx *, int, char **);
static void cpl_args_engine(cpl *, const cmd_ctx *, int, char **);

const cmd_entry cmd_plant_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"plant", NULL, "plant", 0, 1, "[FILE]",
	"load a starting-air plant (engines on shared receivers); no word: "
	"what is loaded", pl_plant,
	NULL, NULL
};

const cmd_entry cmd_engine_entry = {
	.flags = CMD_TRAINEE,   /* a control room chooses its engine */
	"engine", NULL, "plant", 0, 1, "[NAME]",
	"choose the plant's engine a bare start starts (marked * in status)", pl_engine,
	cpl_args_engine, NULL
};

static const as_plant_desc *
desc(const cmd_ctx *ctx)
{
	return as_plant_desc_of(ctx->ses.plant);
}

/* The plant's engine names (`engine', `start'); with all for start. */
void
plant_cpl_engines(cpl *c, const cmd_ctx *ctx, int all)
{
	if (ctx->ses.plant == NULL)
		return;
	if (all)
		cpl_add(c, "all");
	for (int i = 0; i < as_plant_desc_engines(desc(ctx)); i++)
		cpl_add(c, as_plant_desc_engine(desc(ctx), i)->name);
}

static void
cpl_args_engine(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)w;
	if (nw == 1)
		plant_cpl_engines(c, ctx, 0);
}

const as_sim *
cmd_addressed_sim(const cmd_ctx *ctx)
{
	if (ctx->ses.plant != NULL)
		return as_plant_sim(ctx->ses.plant, (int)ctx->ses.plant_sel);
	return ctx->ses.sim;
}

static int
pl_plant(cmd_ctx *ctx, int argc, char **argv)
{
	char err[900];
	as_plant_desc *d;
	as_plant *p;

	if (argc < 2) {
		if (ctx->ses.plant == NULL) {
			ctx_printf(ctx, "no plant loaded; use plant FILE\n");
			return CMD_OK;
		}
		ctx_printf(ctx, "plant %s (%s): %d engines, %d receivers, %d "
		           "compressors\n", as_plant_desc_name(desc(ctx)),
		           as_plant_desc_path(desc(ctx)),
		           as_plant_desc_engines(desc(ctx)),
		           as_plant_desc_receivers(desc(ctx)),
		           as_plant_desc_compressors(desc(ctx)));
		return CMD_OK;
	}
	d = as_plant_desc_load(argv[1], err, sizeof err);
	if (d == NULL)
		return ctx_error(ctx, "%s", err);
	p = as_plant_new(d, err, sizeof err);
	if (p == NULL) {
		as_plant_desc_free(d);
		return ctx_error(ctx, "%s: %s", argv[1], err);
	}
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
	ctx->ses.plant_sel = 0;
	if (!ctx->io.quiet)
		ctx_printf(ctx, "plant %s: %d engines, %d receivers, %d "
		           "compressors\n", as_plant_desc_name(d),
		           as_plant_desc_engines(d), as_plant_desc_receivers(d),
		           as_plant_desc_compressors(d));
	as_plant_desc_free(d);
	return CMD_OK;
}

/* The engine named, or -1 after an error naming the engines there are. */
static int
find_engine(cmd_ctx *ctx, const char *name)
{
	const as_plant_desc *d = desc(ctx);
	char names[AS_PLANT_MAX_ENGINES * (AS_PLANT_NAME_MAX + 2)] = "";
	int i = as_plant_desc_find(d, name);

	if (i >= 0)
		return i;
	for (int k = 0; k < as_plant_desc_engines(d); k++) {
		strcat(names, k ? ", " : "");
		strcat(names, as_plant_desc_engine(d, k)->name);
	}
	ctx_error(ctx, "no engine '%s' in plant %s; its engines: %s", name,
	          as_plant_desc_name(d), names);
	return -1;
}

static int
pl_engine(cmd_ctx *ctx, int argc, char **argv)
{
	int i;

	if (ctx->ses.plant == NULL)
		return ctx_error(ctx, "no plant loaded; use plant FILE first");
	if (argc < 2) {
		ctx_printf(ctx, "engine %s\n",
		           as_plant_desc_engine(desc(ctx), (int)ctx->ses.plant_sel)
		           ->name);
		return CMD_OK;
	}
	if ((i = find_engine(ctx, argv[1])) < 0)
		return CMD_ERROR;
	ctx->ses.plant_sel = i;
	if (!ctx->io.quiet)
		ctx_printf(ctx, "engine %s (%s)\n", as_plant_desc_engine(desc(ctx), i)
		           ->name, as_plant_role_name(as_plant_desc_engine(desc(ctx),
		                                                           i)->role));
	return CMD_OK;
}

/* The purge or fuel word of a state: what the panel's lamp would say. */
static const char *
fuel_word(as_seq_state st)
{
	switch (st) {
	case AS_SEQ_FUEL_ON:
	case AS_SEQ_FIRING:
	case AS_SEQ_RUNNING:
		return "fuel on";
	default:
		return "fuel off";
	}
}

int
plant_cmd_status(cmd_ctx *ctx)
{
	const as_plant_desc *d = desc(ctx);
	char acting[512];

	for (int i = 0; i < as_plant_desc_engines(d); i++) {
		const as_sim *s = as_plant_sim(ctx->ses.plant, i);
		as_sample smp;

		as_sim_sample(s, &smp);
		ctx_printf(ctx, "%-4s %-15s %-9s %6.1f rpm  starter %5.2f bar  "
		           "purge %3.0f %%  %s%s\n", as_plant_desc_engine(d, i)->name,
		           as_plant_role_name(as_plant_desc_engine(d, i)->role),
		           as_seq_state_name(smp.state), smp.speed * 60.0 / (2 * M_PI),
		           smp.p_starter / 1e5, fmin(smp.purge, 9.99) * 100.0,
		           fuel_word(smp.state), i == ctx->ses.plant_sel ? "  *" : "");
	}
	ctx_printf(ctx, "t = %.3f s\n", as_plant_time(ctx->ses.plant));
	plant_fault_acting(ctx->ses.plant, acting, sizeof acting);
	if (acting[0] != '\0' && !ctx->trainee_view)
		ctx_printf(ctx, "faults acting: %s\n", acting);
	return CMD_OK;
}

int
plant_cmd_air(cmd_ctx *ctx)
{
	const as_plant_desc *d = desc(ctx);

	for (int r = 0; r < as_plant_desc_receivers(d); r++) {
		double pg, t, m;
		char fault[64] = "";
		as_plant_receiver_state(ctx->ses.plant, r, &pg, &t, &m);
		/* the faults are causes, which the trainee's view hides: it
		 * shows the gauges (a receiver that does not fall, a
		 * compressor stopped) */
		if (as_plant_receiver_isolated(ctx->ses.plant, r) &&
		    !ctx->trainee_view)
			snprintf(fault, sizeof fault, "  isolated");
		if (as_plant_receiver_leak(ctx->ses.plant, r) > 0 &&
		    !ctx->trainee_view)
			snprintf(fault + strlen(fault), sizeof fault - strlen(fault),
			         "  leak %g kg/s",
			         as_plant_receiver_leak(ctx->ses.plant, r));
		ctx_printf(ctx, "receiver %-4s %5.2f m3  %6.2f bar  %6.1f K  %7.2f "
		           "kg%s\n", as_plant_desc_receiver(d, r)->name,
		           as_plant_desc_receiver(d, r)->volume, pg / 1e5, t, m,
		           fault);
	}
	for (int c = 0; c < as_plant_desc_compressors(d); c++) {
		const as_plant_compressor *cp = as_plant_desc_compressor(d, c);
		char list[128] = "";
		for (int r = 0; r < as_plant_desc_receivers(d); r++)
			if (cp->charges & (1u << r)) {
				strcat(list, list[0] ? " " : "");
				strcat(list, as_plant_desc_receiver(d, r)->name);
			}
		ctx_printf(ctx, "compressor %-4s %5.1f m3/h  cut-in %5.2f bar  "
		           "cut-out %5.2f bar  %s  charges %s\n", cp->name,
		           cp->rate * 3600.0, cp->cut_in / 1e5, cp->cut_out / 1e5,
		           as_plant_compressor_failed(ctx->ses.plant, c) &&
		           !ctx->trainee_view ? "failed" :
		           as_plant_compressor_running(ctx->ses.plant, c) ? "running" :
		           "stopped", list);
	}
	return CMD_OK;
}

/* `start all', `start NAME' or `start' (the engine chosen): the start
 * buttons pressed, each engine's interlocks deciding (one refusing
 * refuses the command: no engine is pressed), a line per press; `run',
 * `step' or the dashboard's clock then carries the starts on the plant's
 * one clock (cmd-plant-seq.c), as the single engine's `start' does. */
int
plant_cmd_start(cmd_ctx *ctx, const char *which)
{
	const as_plant_desc *d = desc(ctx);
	char err[600];
	int lo = (int)ctx->ses.plant_sel, hi = lo + 1;
	as_plant *p;
	int n0 = plant_seq_count(ctx);
	double t0 = as_plant_time(ctx->ses.plant);

	if (which != NULL && strcasecmp(which, "all") == 0) {
		lo = 0;
		hi = as_plant_desc_engines(d);
	} else if (which != NULL) {
		if ((lo = find_engine(ctx, which)) < 0)
			return CMD_ERROR;
		hi = lo + 1;
	}
	if ((p = as_plant_dup(ctx->ses.plant)) == NULL)
		return ctx_error(ctx, "out of memory");
	for (int i = lo; i < hi; i++)
		if (as_plant_seq_press(p, i, err, sizeof err) != 0) {
			/* an exercise counts the refusal by the interlock that
			 * made it (the engine as the button read it) */
			exercise_start_attempt(ctx, as_plant_sim(p, i));
			as_plant_free(p);
			return ctx_error(ctx, "start refused: %s", err);
		}
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
	d = as_plant_desc_of(p);
	for (int i = lo; i < hi && !ctx->io.quiet; i++)
		ctx_printf(ctx, "%-4s start button pressed at t = %.3f s\n",
		           as_plant_desc_engine(d, i)->name, as_plant_time(p));
	plant_seq_news(ctx, n0);
	plant_fault_news(ctx, t0);
	return CMD_OK;
}
