/*
 * cmd-ensemble-size.c - `size N ... --ensemble M': the least receiver for
 * each member of the ensemble, per mode, as nearest-rank percentiles, so
 * that p90 is a volume enough for 90 % of the members.
 */
#include "cli/cmd-ensemble.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "cli/cmd.h"
#include "cli/cmd-ensemble-impl.h"

/* A volume, or ">V" for a member that even v_max did not satisfy. */
static void
ens_volume(char *buf, size_t len, double v, double v_max)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else if (isinf(v))
		snprintf(buf, len, ">%g", v_max);
	else
		snprintf(buf, len, "%.4f", v);
}

static void
ens_size_line(cmd_ctx *ctx, const char *mode, const as_size_opts *o,
              const as_ens_size *s)
{
	static const double q[] = { 0.0, 0.1, 0.5, 0.9, 1.0 };
	char v[16];

	ctx_printf(ctx, "%-8s  %7d  %5d", mode, s->n, s->found);
	for (int k = 0; k < 5; k++) {
		ens_volume(v, sizeof v, as_ens_quantile(s->volume, s->n,
		           q[k] > 0 ? q[k] : 1e-9), o->v_max);
		ctx_printf(ctx, "  %7s", v);
	}
	ctx_printf(ctx, "\n");
}

/* One mode's ensemble; CMD_OK (an interruption said, s->n members),
 * CMD_ERROR reported. */
static int
ens_size_mode(cmd_ctx *ctx, const cmd_ens *e, const as_size_opts *o,
              const char *mode, int no_faults, as_ens_size *s)
{
	as_scenario *sc = as_scenario_dup(ctx->ses.sc);
	char err[512] = "out of memory";
	ens_progress prog;
	as_ens_opts eo;
	int st = sc == NULL ? -1 : 0;

	memset(s, 0, sizeof *s);
	if (st == 0 && no_faults)
		as_scenario_fault_clear(sc, -1, NULL, 0);
	if (st == 0 && mode != NULL)
		st = as_scenario_set(sc, "control.mode", mode, err, sizeof err);
	ens_opts(ctx, e, "size", &prog, &eo);
	if (st == 0)
		st = as_ens_size_run(sc, o, &eo, s, err, sizeof err);
	as_scenario_free(sc);
	if (st != 0 && ens_failed(ctx, "size", st, err))
		return CMD_ERROR;
	return CMD_OK;
}

int
cmd_ens_size(cmd_ctx *ctx, const cmd_ens *e, const as_size_opts *o,
             const char *const *modes, int nmodes, int no_faults)
{
	char logic[64], mode0[64], p[64];
	int n = nmodes > 0 ? nmodes : 1;
	as_scenario *own;
	const as_scenario *sc;

	if (isnan(o->p_from))
		as_scenario_format(ctx->ses.sc, "tank.pressure", p, sizeof p);
	else
		snprintf(p, sizeof p, "%g bar", o->p_from / 1e5);
	as_scenario_format(ctx->ses.sc, "fuel.logic", logic, sizeof logic);
	as_scenario_format(ctx->ses.sc, "control.mode", mode0, sizeof mode0);
	if ((sc = cmd_fault_scenario(ctx, "size", no_faults, &own)) == NULL)
		return CMD_ERROR;
	ctx_printf(ctx, "size: least tank.volume for %d consecutive starts "
	           "from %s, fuel.logic %s; bisection to %g l\n", o->starts, p,
	           logic, o->tol * 1e3);
	cmd_faults_line(ctx, sc, no_faults, 0);
	as_scenario_free(own);
	ens_header(ctx, e, (int)e->members, 0);
	ctx_printf(ctx, "mode      members  found   min_m3   p10_m3   p50_m3   "
	           "p90_m3   max_m3\n");
	for (int i = 0; i < n; i++) {
		as_ens_size s;
		int st = ens_size_mode(ctx, e, o, nmodes > 0 ? modes[i] : NULL,
		                       no_faults, &s), cut = s.interrupted;

		if (st == CMD_OK && s.n > 0)
			ens_size_line(ctx, nmodes > 0 ? modes[i] : mode0, o, &s);
		as_ens_size_free(&s);
		if (st != CMD_OK)
			return st;
		if (cut)
			break;   /* Ctrl-C: the modes after it are not begun */
	}
	ctx_printf(ctx, "pN: the least volume enough for N %% of the members "
	           "(nearest rank, a member's own answer); >%g: not within "
	           "%g m3\n", o->v_max, o->v_max);
	return CMD_OK;
}
