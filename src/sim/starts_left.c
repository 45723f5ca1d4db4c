/*
 * starts_left.c - "starts remaining": how many more starts the air plant
 * holds from its state now, computed by the model, not by a rule of
 * thumb: consecutive whole starts on private simulations, each from the
 * plant the one before left (at the scenario's bottle temperature, as the
 * session's starts are), each asked of the one predicate the start button
 * and the studies share (as_sim_try_start), counted until one fails or
 * the low-air interlock refuses one.  With two receivers the
 * plant is both, as the selector and the automatic switch-over use them:
 * the starts a drained receiver no longer gives, the other gives.  Two
 * modes may get as many starts from a bottle (both 2 from the nominal
 * 0.5 m3 at 24.9 bar) while one leaves far more air in it, hence the
 * pressure left too.  The compressor is off in these starts: the count is
 * what the receivers hold, not what they will hold.
 */
#include "airstart/campaign.h"

#include <math.h>
#include <stdio.h>

#include "airstart/params.h"
#include "sim/scenario_impl.h"

/* The pressure the next start draws on: the receiver in use, or the
 * other when the switch-over would hand over to it at the button. */
static double
next_draw_pa(const as_scenario *sc, const as_bottle *b)
{
	double p1 = b->pressure, p2 = b->r2_set ? b->r2_pressure :
	            sc->p.tank2_pressure;
	int use = b->recv_use ? b->recv_use : sc->p.tank_selector + 1;

	if (sc->p.tank_count < 2 || use == 3)
		return p1;
	if (use == 2) {
		double t = p1;
		p1 = p2;
		p2 = t;
	}
	return p1 < sc->p.tank_switch_over && p2 > sc->p.tank_switch_over ?
	       p2 : p1;
}

/* Both receivers' pressures together: falls with every start. */
static double
plant_pa(const as_scenario *sc, const as_bottle *b)
{
	if (sc->p.tank_count < 2 || b->recv_use == 3)
		return b->pressure;
	return b->pressure + (b->r2_set ? b->r2_pressure : sc->p.tank2_pressure);
}

/* One whole start from plant b on sc (the compressor off, nothing the
 * operator clears pending), asked of the one predicate; b as it leaves
 * the plant when the start was made. */
static int
trial(const as_scenario *sc, as_bottle *b, as_start_check *chk, char *err,
      size_t errlen)
{
	as_sim *s = as_sim_new_bottle(sc, b, err, errlen);
	int rc = -1;

	if (s != NULL && as_sim_try_start(s, chk, err, errlen) == 0) {
		rc = 0;
		if (chk->verdict != AS_START_REFUSED)
			as_sim_bottle(s, 0, b);
	}
	as_sim_free(s);
	return rc;
}

/* Count from b on the probe copy: out->starts and out->next. */
static int
count_starts(const as_scenario *probe, as_bottle b, as_starts_left *out,
             char *err, size_t errlen)
{
	int n = 0;

	out->next = AS_START_SUCCEEDS;
	while (n < AS_MAX_STARTS_LEFT) {
		as_bottle next = b;
		as_start_check chk;

		if (trial(probe, &next, &chk, err, errlen) != 0)
			return -1;
		out->next = chk.verdict;
		if (chk.verdict != AS_START_SUCCEEDS)
			break;
		/* a start that draws nothing would count for ever */
		if (!(plant_pa(probe, &next) < plant_pa(probe, &b))) {
			out->next = AS_START_FAILS;
			break;
		}
		n++;
		b = next;
	}
	out->starts = n;
	out->left_pa = next_draw_pa(probe, &b);
	return 0;
}

int
as_starts_remaining_plant(as_scenario *sc, const as_bottle *from,
                          as_starts_left *out, char *err, size_t errlen)
{
	as_scenario *probe;
	as_bottle b = *from;
	char buf[64];
	double pa;
	int rc;

	out->starts = -1;
	out->left_pa = NAN;
	out->least_pa = NAN;
	out->refuse_pa = NAN;
	out->next = AS_START_FAILS;
	out->required = 0;
	if (as_scenario_format(sc, "air.starts_required", buf, sizeof buf) == 0)
		sscanf(buf, "%d", &out->required);
	/* the level is the start button's, whether its interlock is on or
	 * not: the count stands beside it */
	if (as_scenario_least_start(sc, &pa, err, errlen) != 0)
		return -1;
	out->least_pa = pa;
	if (sc->p.il_low_air && isfinite(pa))
		out->refuse_pa = pa + sc->p.il_low_air_margin;
	if ((probe = as_scenario_dup(sc)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	/* the receivers' own air, and nothing the operator clears by hand */
	probe->p.comp_mode = AS_COMP_OFF;
	b.compressor_running = 0;
	b.failed = 0;
	b.repurge = 0;
	b.shutdown = 0;
	b.turning_gear = 0;
	b.gas_set = 0;
	rc = count_starts(probe, b, out, err, errlen);
	as_scenario_free(probe);
	if (rc != 0)
		out->starts = -1;
	return rc;
}

int
as_starts_remaining(as_scenario *sc, double from_pa, as_starts_left *out,
                    char *err, size_t errlen)
{
	as_bottle b;

	as_bottle_full(sc, &b);
	b.pressure = from_pa;
	return as_starts_remaining_plant(sc, &b, out, err, errlen);
}

int
as_sim_starts_remaining(as_scenario *sc, const as_sim *s,
                        as_starts_left *out, char *err, size_t errlen)
{
	as_bottle b;

	if (s != NULL)
		as_sim_bottle(s, 0, &b);
	else
		as_bottle_full(sc, &b);
	return as_starts_remaining_plant(sc, &b, out, err, errlen);
}
