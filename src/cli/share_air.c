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
#include "view/estimate.h"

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

/* The plant the panel shows (plant: the start under way, or the one the
 * next start makes), or full without one. */
static void
sh_plant(const cmd_ctx *ctx, const as_sim *plant, as_bottle *b)
{
	if (plant != NULL)
		as_sim_bottle(plant, 0, b);
	else
		as_bottle_full(ctx->ses.sc, b);
}

/* The copy of sc a trainee's count runs on: its faults taken out (a
 * control room's estimate knows the plant, not the causes the instructor
 * put into it).  Kept in *keep while sc's parameters stay (the least
 * starting pressure is searched once per copy).  NULL: out of memory. */
static as_scenario *
sh_trainee_sc(const as_scenario *sc, as_scenario **keep)
{
	as_scenario *t;

	if (*keep != NULL && sh_same_params(*keep, sc))
		return *keep;
	if ((t = as_scenario_dup(sc)) == NULL)
		return NULL;
	as_scenario_fault_clear(t, -1, NULL, 0);
	as_scenario_free(*keep);
	*keep = t;
	return t;
}

int
share_trainee_starts(const as_scenario *sc, as_scenario **keep,
                     const as_bottle *b, as_starts_left *out, char *err,
                     size_t errlen)
{
	as_scenario *own = NULL, *t;
	as_bottle full;
	int r;

	if (keep == NULL)
		keep = &own;
	if ((t = sh_trainee_sc(sc, keep)) == NULL)
		return snprintf(err, errlen, "out of memory"), -1;
	if (b == NULL) {
		as_bottle_full(t, &full);
		b = &full;
	}
	r = as_starts_remaining_plant(t, b, out, err, errlen);
	as_scenario_free(own);
	return r;
}

void
share_trainee_marks(const as_scenario *sc, as_scenario **keep,
                    const as_bottle *b, view_marks *mk)
{
	as_starts_left sl;
	char err[256];

	view_marks_fill(share_trainee_starts(sc, keep, b, &sl, err, sizeof err),
	                &sl, mk);
}

/* The preview that gives a fresh start's alarms (faults and all: an
 * alarm a start begins with is a symptom), made again with the scenario;
 * nonzero when the trainee's copy is new. */
static int
sh_air_scenario(cmd_ctx *ctx, share_server *sv)
{
	char err[256];
	as_sim *pv;

	if (sv->air_sc != NULL && sv->air_of == ctx->ses.sc &&
	    sh_same_params(sv->air_sc, ctx->ses.sc))
		return 0;
	if (sh_trainee_sc(ctx->ses.sc, &sv->air_sc) == NULL)
		return 0;                /* out of memory: the old figures */
	sv->air_of = ctx->ses.sc;
	pv = as_sim_new(ctx->ses.sc, err, sizeof err);
	if (pv != NULL) {
		sv->next_alarms = as_sim_alarms(pv);
		sv->low_air_bar = as_sim_low_air_pressure(pv) * VIEW_BAR;
	}
	as_sim_free(sv->preview);
	sv->preview = pv;
	return 1;
}

void
share_air(cmd_ctx *ctx, share_server *sv, const as_sim *plant,
          view_marks *mk)
{
	as_bottle b;
	char err[256];
	double pa, now = share_wall();
	int fresh = sh_air_scenario(ctx, sv);

	sh_plant(ctx, plant, &b);
	pa = b.pressure + (b.r2_set ? b.r2_pressure : 0);
	/* a new scenario, a start given or a blow-through: at once; the
	 * plant moving during one: once a second */
	if (fresh || !sv->air_have || b.starts != sv->air_starts ||
	    b.purges != sv->air_purges ||
	    (fabs(pa - sv->air_pa) * VIEW_BAR > SHARE_AIR_BAR &&
	     now - sv->air_wall >= SHARE_AIR_WALL_S)) {
		sv->air_rc = share_trainee_starts(ctx->ses.sc, &sv->air_sc, &b,
		                                  &sv->air, err, sizeof err);
		sv->air_have = 1;
		sv->air_pa = pa;
		sv->air_starts = b.starts;
		sv->air_purges = b.purges;
		sv->air_wall = now;
	}
	view_marks_fill(sv->air_rc, &sv->air, mk);
}
