/*
 * cmd-ensemble.c - `--ensemble N [--ensemble-seed S]' of campaign and
 * size: the options, the header that says what was varied and by how
 * much, and the spread of the answer (starts per receiver as counts of
 * members, the receiver volume as nearest-rank percentiles).  The sweep's
 * ensemble is printed by cmd-ensemble-sweep.c.
 */
#include "cli/cmd-ensemble.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/ensemble.h"
#include "cli/cmd.h"
#include "cli/cmd-ensemble-impl.h"

void
cmd_ens_init(cmd_ens *e)
{
	memset(e, 0, sizeof *e);
	e->seed = 1;
}

int
cmd_ens_option(cmd_ctx *ctx, const char *cmd, int argc, char **argv,
               int *i, cmd_ens *e)
{
	const char *opt = argv[*i], *w = *i + 1 < argc ? argv[*i + 1] : "";
	int members = strcmp(opt, "--ensemble") == 0;
	long lo = members ? AS_ENS_MIN_MEMBERS : 0;
	long hi = members ? AS_ENS_MAX_MEMBERS : 2147483647L, v;
	char *end;

	if (!members && strcmp(opt, "--ensemble-seed") != 0)
		return -1;
	errno = 0;
	v = strtol(w, &end, 10);
	if (end == w || *end != '\0' || errno != 0 || v < lo || v > hi) {
		if (members)
			return ctx_error(ctx, "%s: --ensemble '%s': give the members, "
			                 "%ld to %ld (one member has no spread: "
			                 "without --ensemble %s gives the nominal "
			                 "answer)", cmd, w, lo, hi, cmd);
		return ctx_error(ctx, "%s: --ensemble-seed '%s': give a whole "
		                 "number from %ld to %ld", cmd, w, lo, hi);
	}
	if (members) {
		e->members = v;
	} else {
		e->seed = v;
		e->seed_given = 1;
	}
	*i += 1;
	return CMD_OK;
}

int
cmd_ens_check(cmd_ctx *ctx, const char *cmd, const cmd_ens *e)
{
	if (e->seed_given && e->members == 0)
		return ctx_error(ctx, "%s: --ensemble-seed draws an ensemble's "
		                 "members: give --ensemble N with it", cmd);
	return CMD_OK;
}

void
ens_opts(cmd_ctx *ctx, const cmd_ens *e, const char *cmd, ens_progress *p,
         as_ens_opts *o)
{
	as_ens_opts_default(o, (int)e->members);
	o->seed = (uint64_t)e->seed;
	o->interrupt = ctx->interrupt;
	p->ctx = ctx;
	p->cmd = cmd;
	p->last_pct = -1;
	/* on a terminal only, over itself, as the sweep shows its runs */
	if (ctx->interactive && ctx->source == NULL && !ctx->quiet &&
	    isatty(fileno(ctx->err))) {
		o->progress = ens_show_progress;
		o->ud = p;
	}
}

void
ens_show_progress(void *ud, int done, int total)
{
	ens_progress *p = ud;
	int pct = total > 0 ? (int)(100L * done / total) : 100;

	if (pct == p->last_pct && done != total)
		return;
	p->last_pct = pct;
	fprintf(p->ctx->err, "\r%s --ensemble: %d of %d %s (%d %%)%s", p->cmd,
	        done, total, strcmp(p->cmd, "sweep") == 0 ? "runs" : "members",
	        pct, done == total ? "\n" : "");
	fflush(p->ctx->err);
}

void
ens_header(cmd_ctx *ctx, const cmd_ens *e, int done, int to_err)
{
	char text[2048];
	int n, len;
	const as_ens_bound *b;
	as_ens_opts o;

	as_ens_opts_default(&o, (int)e->members);
	b = as_ens_table(&o, &n);
	char count[48];

	/* interrupted: the members that completed, of those asked for */
	if (done < e->members)
		snprintf(count, sizeof count, "%d of %ld", done, e->members);
	else
		snprintf(count, sizeof count, "%ld", e->members);
	len = snprintf(text, sizeof text, "ensemble: %s members, ensemble "
	               "seed %ld; each a copy of the scenario as run (the faults "
	               "above), times factors drawn uniformly per member:\n", count,
	               e->seed);
	for (int k = 0; k < n && len < (int)sizeof text; k++)
		len += snprintf(text + len, sizeof text - (size_t)len,
		                "  %-21s x%.2f .. x%.2f (+-%2.0f %%)  %s\n",
		                b[k].name, 1.0 - b[k].half, 1.0 + b[k].half,
		                100.0 * b[k].half, b[k].why);
	if (to_err) {
		fputs(text, ctx->err);
		fflush(ctx->err);
	} else {
		ctx_printf(ctx, "%s", text);
	}
}

/* The factors of member i as CSV fields after its number. */
void
ens_csv_factors(char *buf, size_t len, const double *f, int n)
{
	int at = 0;

	buf[0] = '\0';
	for (int k = 0; k < n && at < (int)len; k++)
		at += snprintf(buf + at, len - (size_t)at, ",%.6f", f[k]);
}

void
ens_csv_names(cmd_ctx *ctx)
{
	int n;
	as_ens_opts o;
	const as_ens_bound *b;

	as_ens_opts_default(&o, 2);
	b = as_ens_table(&o, &n);
	for (int k = 0; k < n; k++)
		ctx_printf(ctx, ",%s", b[k].name);
}

/* Ctrl-C: what completed is printed as a smaller ensemble. */
int
ens_failed(cmd_ctx *ctx, const char *cmd, int st, const char *err)
{
	if (st == AS_CAMPAIGN_INTERRUPTED) {
		ctx_printf(ctx, "%s%s --ensemble: %s\n", ctx->interactive ? "\n" :
		           "", cmd, err);
		return 0;
	}
	ctx_error(ctx, "%s --ensemble: %s", cmd, err);
	return 1;
}

static void
ens_campaign_csv(cmd_ctx *ctx, const as_ens_campaign *c,
                 const as_ens_bin *bins, int nbins)
{
	char f[1024];

	ctx_printf(ctx, "member");
	ens_csv_names(ctx);
	ctx_printf(ctx, ",starts_ok,starts,air_used_kg,air_per_start_kg\n");
	for (int i = 0; i < c->n; i++) {
		ens_csv_factors(f, sizeof f, c->factor + (size_t)i *
		                (size_t)c->nbounds, c->nbounds);
		ctx_printf(ctx, "%d%s,%d,%d,%.6g,%.6g\n", i + 1, f,
		           c->starts_ok[i], c->starts[i], c->air_kg[i],
		           c->air_per_start_kg[i]);
	}
	ctx_printf(ctx, "\nstarts_ok,members,fraction\n");
	for (int b = 0; b < nbins; b++)
		ctx_printf(ctx, "%d,%d,%.6g\n", bins[b].value, bins[b].count,
		           (double)bins[b].count / c->n);
}

static void
ens_campaign_table(cmd_ctx *ctx, const as_ens_campaign *c,
                   const as_ens_bin *bins, int nbins, int max)
{
	const double *a = c->air_per_start_kg;
	int at_max = 0;

	ctx_printf(ctx, "starts per receiver:");
	for (int b = 0; b < nbins; b++)
		ctx_printf(ctx, "%s %d in %.0f %% (%d/%d)", b ? "," : "",
		           bins[b].value, 100.0 * bins[b].count / c->n,
		           bins[b].count, c->n);
	ctx_printf(ctx, "\nair per start: min %.3f kg, median %.3f kg, max "
	           "%.3f kg (each member's successful starts' mean)\n",
	           as_ens_quantile(a, c->n, 1e-9), as_ens_quantile(a, c->n, 0.5),
	           as_ens_quantile(a, c->n, 1.0));
	/* a member that never failed was cut by --max: its count is a floor */
	for (int i = 0; i < c->n; i++)
		at_max += c->starts_ok[i] == c->starts[i];
	if (at_max > 0)
		ctx_printf(ctx, "%d of %d members reached --max %d starts without "
		           "a failure: the receiver holds at least that\n", at_max,
		           c->n, max);
}

int
cmd_ens_campaign(cmd_ctx *ctx, const cmd_ens *e, const as_campaign_opts *o,
                 int no_faults, int csv)
{
	as_scenario *own;
	const as_scenario *sc = cmd_fault_scenario(ctx, "campaign", no_faults,
	                                           &own);
	as_ens_bin *bins = NULL;
	as_ens_campaign c;
	ens_progress prog;
	as_ens_opts eo;
	char err[512];
	int st, nbins;

	if (sc == NULL)
		return CMD_ERROR;
	ens_opts(ctx, e, "campaign", &prog, &eo);
	st = as_ens_campaign_run(sc, o, &eo, &c, err, sizeof err);
	if (st != 0 && ens_failed(ctx, "campaign", st, err)) {
		as_scenario_free(own);
		as_ens_campaign_free(&c);
		return CMD_ERROR;
	}
	cmd_faults_line(ctx, sc, no_faults, csv);
	as_scenario_free(own);
	ens_header(ctx, e, c.n, csv);
	/* a bin per member at most: every count is kept */
	bins = calloc((size_t)c.n + 1, sizeof *bins);
	if (bins == NULL) {
		as_ens_campaign_free(&c);
		return ctx_error(ctx, "campaign --ensemble: out of memory");
	}
	nbins = as_ens_histogram(c.starts_ok, c.n, bins, c.n);
	if (c.n == 0)
		ctx_printf(ctx, "campaign --ensemble: no member completed\n");
	else if (csv)
		ens_campaign_csv(ctx, &c, bins, nbins);
	else
		ens_campaign_table(ctx, &c, bins, nbins, o->max_starts);
	free(bins);
	as_ens_campaign_free(&c);
	return CMD_OK;
}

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
	as_scenario *sc = as_scenario_dup(ctx->sc);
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
		as_scenario_format(ctx->sc, "tank.pressure", p, sizeof p);
	else
		snprintf(p, sizeof p, "%g bar", o->p_from / 1e5);
	as_scenario_format(ctx->sc, "fuel.logic", logic, sizeof logic);
	as_scenario_format(ctx->sc, "control.mode", mode0, sizeof mode0);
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
