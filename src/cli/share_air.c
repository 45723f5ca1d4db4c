/*
 * share_air.c - the air figures of a trainee's panel: the starts the
 * plant holds now, the pressure they leave and the least starting
 * pressure.  They are the engine's one count (as_starts_remaining_plant,
 * the count `air' prints) from the plant as the session has it now (the
 * current start's receivers, or a full plant before any), so they follow
 * every start live.  The count runs on the session's scenario without
 * its prepared faults: a control room's estimate knows the plant, not
 * the causes the instructor put into it (a cold-start fault's friction
 * must not show in the trainee's figures before the trainee acts).
 */
#include "cli/share_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/campaign.h"
#include "airstart/params.h"

#define SHARE_AIR_BAR 0.1        /* count again when the plant moved this
                                    much, bar */
#define SHARE_AIR_WALL_S 1.0     /* ... at most once a second (a count is
                                    a few whole starts) */

/* Whether two scenarios hold the same parameters (the faults aside). */
static int
sh_same_params(const as_scenario *a, const as_scenario *b)
{
	for (int i = 0; i < as_param_count(); i++)
		if (!as_scenario_same_at(a, b, i))
			return 0;
	return 1;
}

/* The plant now: the session's receivers, or full before any start. */
static void
sh_plant(const cmd_ctx *ctx, as_bottle *b)
{
	if (ctx->ses.sim != NULL)
		as_sim_bottle(ctx->ses.sim, 0, b);
	else
		as_bottle_full(ctx->ses.sc, b);
}

/* The session's scenario without its faults, kept while its parameters
 * stay (the least starting pressure is searched once per copy), and the
 * preview that gives a fresh start's alarms (faults and all: an alarm
 * a start begins with is a symptom).  Nonzero when made anew. */
static int
sh_air_scenario(cmd_ctx *ctx, share_server *sv)
{
	char err[256];
	as_scenario *sc;
	as_sim *pv;

	if (sv->air_sc != NULL && sv->air_of == ctx->ses.sc &&
	    sh_same_params(sv->air_sc, ctx->ses.sc))
		return 0;
	if ((sc = as_scenario_dup(ctx->ses.sc)) == NULL)
		return 0;                /* out of memory: the old figures */
	as_scenario_fault_clear(sc, -1, NULL, 0);
	as_scenario_free(sv->air_sc);
	sv->air_sc = sc;
	sv->air_of = ctx->ses.sc;
	pv = as_sim_new(ctx->ses.sc, err, sizeof err);
	if (pv != NULL) {
		sv->next_alarms = as_sim_alarms(pv);
		sv->low_air_bar = as_sim_low_air_pressure(pv) * TUI_BAR;
	}
	as_sim_free(sv->preview);
	sv->preview = pv;
	return 1;
}

void
share_air(cmd_ctx *ctx, share_server *sv, tui_marks *mk)
{
	as_bottle b;
	char err[256];
	double pa, now = share_wall();
	int fresh = sh_air_scenario(ctx, sv);

	sh_plant(ctx, &b);
	pa = b.pressure + (b.r2_set ? b.r2_pressure : 0);
	/* a new scenario, a start given or a blow-through: at once; the
	 * plant moving during one: once a second */
	if (fresh || !sv->air_have || b.starts != sv->air_starts ||
	    b.purges != sv->air_purges ||
	    (fabs(pa - sv->air_pa) * TUI_BAR > SHARE_AIR_BAR &&
	     now - sv->air_wall >= SHARE_AIR_WALL_S)) {
		if (as_starts_remaining_plant(sv->air_sc, &b, &sv->air, err,
		                              sizeof err) != 0)
			sv->air.starts = -1;
		sv->air_have = 1;
		sv->air_pa = pa;
		sv->air_starts = b.starts;
		sv->air_purges = b.purges;
		sv->air_wall = now;
	}
	mk->min_start_bar = isfinite(sv->air.least_pa) ?
	                    sv->air.least_pa * TUI_BAR : NAN;
	mk->starts_left = isfinite(sv->air.least_pa) ? sv->air.starts : -1;
	mk->left_bar = mk->starts_left >= 0 ? sv->air.left_pa * TUI_BAR : NAN;
	if (sv->air.required > 0)
		mk->starts_required = sv->air.required;
}
