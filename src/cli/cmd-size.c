/*
 * cmd-size.c - `size N [MODE...]': the least bottle volume for N
 * consecutive starts, per mode, by bisection on real campaigns (the
 * library's as_size_run), as a table, a row per mode as CSV (--csv FILE)
 * and named answers size.MODE.*; --ensemble hands over to
 * cmd-ensemble-size.c, --plant to cmd-size-plant.c.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "cli/cmd-campaign.h"
#include "cli/cmd-campaign-csv.h"
#include "cli/cmd-ensemble.h"
#include "cli/cmd-opt.h"
#include "cli/cmd-rules.h"
#include "cli/plot-store.h"
#include "cli/study-csv.h"

static int camp_size(cmd_ctx *, int, char **);

static const cmd_opt camp_opt_from = {
	.name = "--from", .arg = "PRESSURE", .kind = CMD_OPT_QTY,
	.qty = AS_QTY_PRESSURE, .unit = "bar",
	.help = "the bottle pressure of the first start (default "
	        "tank.pressure; a bare number is in bar)",
};
static const cmd_opt camp_opt_tol = {
	.name = "--tol", .arg = "VOLUME", .kind = CMD_OPT_QTY,
	.qty = AS_QTY_VOLUME, .unit = "l",
	.help = "bisection to this width, at least 0.001 l (default 1 l; a "
	        "bare number is in litres)",
};

static const cmd_opt *const camp_size_opts[] = {
	&camp_opt_from, &camp_opt_tol, &camp_opt_angle, &camp_opt_seed,
	&camp_opt_keep_temperature, &camp_opt_rest, &cmd_opt_no_faults,
	&cmd_opt_ensemble, &cmd_opt_ensemble_seed, &cmd_opt_size_plant,
	&study_opt_csv, &study_opt_summary, NULL
};

const cmd_entry cmd_size_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"size", NULL, "campaigns", 1, -1, "N [MODE...] [OPTION...]",
	"least bottle volume for N consecutive starts (--plant: the loaded "
	"plant's receivers for its class rules); --ensemble N: its spread",
	camp_size,
	cpl_args_size, camp_size_opts
};

static void
camp_size_line(cmd_ctx *ctx, const char *mode, const as_size_opts *o,
               const as_size_result *r)
{
	if (!r->found)
		ctx_printf(ctx, "%-8s  not possible: even %g m3 gives %d of %d "
		           "starts\n", mode, o->v_max, r->starts_at_max,
		           o->starts);
	else
		/* the volume rounded up, the failing one down, so that the
		 * printed volume still gives the starts it is printed for */
		ctx_printf(ctx, "%-8s  %9.4f  %11.4f  %9d  %6ld\n", mode,
		           ceil(r->volume * 1e4) / 1e4,
		           floor(r->volume_fail * 1e4) / 1e4, r->campaigns,
		           r->sims);
}

/* Size for one mode (NULL: the scenario's own).  0, -1 reported, or
 * AS_CAMPAIGN_INTERRUPTED (said). */
static int
camp_size_mode(cmd_ctx *ctx, const char *mode, const as_size_opts *o,
               int no_faults, as_size_result *r)
{
	as_scenario *sc = as_scenario_dup(ctx->ses.sc);
	char err[256] = "out of memory";
	int st = sc == NULL ? -1 : 0;

	if (st == 0 && no_faults)
		as_scenario_fault_clear(sc, -1, NULL, 0);
	if (st == 0 && mode != NULL)
		st = as_scenario_set(sc, "control.mode", mode, err, sizeof err);
	if (st == 0)
		st = as_size_run(sc, o, r, err, sizeof err);
	as_scenario_free(sc);
	if (st == AS_CAMPAIGN_INTERRUPTED) {
		char what[320];

		snprintf(what, sizeof what, "%s %s", mode != NULL ? mode :
		         "the scenario's mode", err);
		camp_interrupted(ctx, "size", what);
	} else if (st != 0) {
		ctx_error(ctx, "size: %s: %s", mode != NULL ? mode : "mode", err);
	}
	return st;
}

/* What size found, as text: the conditions, then a mode a line (left
 * out when the rows are on the output as CSV). */
static int
camp_size_text(cmd_ctx *ctx, const camp_size_table *t, const char *from,
               const char *logic, int no_faults, const study_out *so)
{
	as_scenario *own;
	const as_scenario *sc;

	ctx_printf(ctx, "size: least tank.volume for %d consecutive starts "
	           "from %s, fuel.logic %s; bisection to %g l\n", t->o->starts,
	           from, logic, t->o->tol * 1e3);
	if ((sc = cmd_fault_scenario(ctx, "size", no_faults, &own)) == NULL)
		return CMD_ERROR;
	cmd_faults_line(ctx, sc, no_faults, 0);
	as_scenario_free(own);
	camp_rules(ctx, ctx->ses.sc, &t->o->campaign, NULL);
	if (study_out_rows_here(so))
		return CMD_OK;
	ctx_printf(ctx, "mode      volume_m3  fails_at_m3  campaigns  starts\n");
	for (int i = 0; i < t->n; i++)
		camp_size_line(ctx, t->mode[i], t->o, &t->res[i]);
	return CMD_OK;
}

static int
camp_size(cmd_ctx *ctx, int argc, char **argv)
{
	as_size_opts o;
	as_size_result res[32];
	const char *modes[32];
	char logic[64], mode0[64], p[64], *end;
	int i, nmodes = 0, nres, st, no_faults = 0;
	cmd_optval v;
	long n = strtol(argv[1], &end, 10);
	cmd_ens ens;
	study_out so = { 0 };

	if (cmd_size_plant_handover(ctx, argc, argv, &st))  /* --plant */
		return st;
	if (end == argv[1] || *end != '\0' || n < 1 || n > 1000)
		return ctx_error(ctx, "size: '%s': give the number of starts, "
		                 "1 to 1000", argv[1]);
	as_size_opts_default(&o, (int)n);
	cmd_ens_init(&ens);
	for (i = 2; i < argc; i++) {
		if (argv[i][0] != '-') {
			if (nmodes == 32)
				return ctx_error(ctx, "size: at most 32 modes");
			modes[nmodes++] = argv[i];
			continue;
		}
		if (cmd_opt_read(ctx, "size", camp_size_opts, argc, argv, &i,
		                 &v) != CMD_OK)
			return CMD_ERROR;
		if (v.opt == &camp_opt_from)
			o.p_from = v.si;
		else if (v.opt == &camp_opt_tol)
			o.tol = v.si;
		else if (v.opt == &cmd_opt_no_faults)
			no_faults = 1;
		else if (!study_out_take(&so, &v) && !camp_option(&v, &o.campaign))
			cmd_ens_take(&ens, &v);
	}
	if (camp_check_rest(ctx, "size", &o.campaign) != CMD_OK ||
	    study_out_check(ctx, "size", &so) != CMD_OK)
		return CMD_ERROR;
	if (!(o.tol >= AS_SIZE_TOL_MIN))
		return ctx_error(ctx, "size: --tol %g l: the bisection narrows to "
		                 "%g l at the finest (a narrower width is below "
		                 "what the volumes resolve)", o.tol * 1e3,
		                 AS_SIZE_TOL_MIN * 1e3);
	if (cmd_ens_check(ctx, "size", &ens) != CMD_OK)
		return CMD_ERROR;
	if (ens.members > 0)
		return cmd_ens_size(ctx, &ens, &o, modes, nmodes, no_faults, &so);
	if (so.summary != NULL)
		return ctx_error(ctx, "size: --summary goes with --ensemble N (its "
		                 "quantiles); size N's rows, a mode each, are its "
		                 "answer: --csv FILE");
	if (isnan(o.p_from))
		as_scenario_format(ctx->ses.sc, "tank.pressure", p, sizeof p);
	else
		snprintf(p, sizeof p, "%g bar", o.p_from / 1e5);
	nres = nmodes > 0 ? nmodes : 1;
	o.campaign.interrupt = ctx->interrupt;
	for (i = 0; i < nres; i++) {
		st = camp_size_mode(ctx, nmodes > 0 ? modes[i] : NULL, &o,
		                    no_faults, &res[i]);
		if (st == AS_CAMPAIGN_INTERRUPTED) {
			nres = i;   /* the modes sized before it */
			break;
		}
		if (st != 0)
			return CMD_ERROR;
	}
	if (nres == 0)
		return CMD_OK;
	plot_store_size(ctx, &o, nmodes > 0 ? modes : NULL, nres, res);
	as_scenario_format(ctx->ses.sc, "fuel.logic", logic, sizeof logic);
	as_scenario_format(ctx->ses.sc, "control.mode", mode0, sizeof mode0);
	{
		const char *names[32];
		camp_size_table t = { &o, strtod(p, NULL), nres, names, res };

		for (i = 0; i < nres; i++)
			names[i] = nmodes > 0 ? modes[i] : mode0;
		camp_size_answers(ctx, &t);
		study_out_begin(ctx, &so);
		st = camp_size_text(ctx, &t, p, logic, no_faults, &so);
		if (st == CMD_OK)
			st = study_out_write(ctx, &so, "size", camp_size_csv, NULL,
			                     &t, NULL);
		study_out_end(ctx, &so);
	}
	return st;
}
