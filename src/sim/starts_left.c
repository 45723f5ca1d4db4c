/*
 * starts_left.c - "starts remaining": how many more starts the air plant
 * holds from its state now, computed by the model, not by a rule of
 * thumb: consecutive whole starts on private simulations, each from the
 * plant the one before left (at the scenario's bottle temperature, as the
 * session's starts are), counted until one fails.  With two receivers the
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

/* One whole start from plant b on sc (the compressor off, nothing
 * pending); 1 when it succeeds, with b as it leaves the plant. */
static int
trial(const as_scenario *sc, as_bottle *b, char *err, size_t errlen)
{
	as_sim *s = as_sim_new_bottle(sc, b, err, errlen);
	int ok = 0;

	if (s != NULL && as_sim_start(s, err, errlen) == 0 &&
	    as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, errlen) <
	    AS_ERR_STATE) {
		const as_metrics *m = as_sim_metrics(s);

		ok = m->ended && m->success;
		as_sim_bottle(s, 0, b);
	}
	as_sim_free(s);
	return ok;
}

int
as_starts_remaining_plant(as_scenario *sc, const as_bottle *from,
                          as_starts_left *out, char *err, size_t errlen)
{
	as_scenario *probe;
	as_bottle b = *from;
	char buf[64];
	double pa;
	int n = 0;

	out->starts = -1;
	out->left_pa = NAN;
	out->least_pa = NAN;
	out->required = 0;
	if (as_scenario_format(sc, "air.starts_required", buf, sizeof buf) == 0)
		sscanf(buf, "%d", &out->required);
	if (as_scenario_least_start(sc, &pa, err, errlen) != 0)
		return -1;
	out->least_pa = pa;
	if ((probe = as_scenario_dup(sc)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	/* the receivers' own air, and nothing that would refuse a trial */
	probe->p.comp_mode = AS_COMP_OFF;
	b.compressor_running = 0;
	b.failed = 0;
	b.repurge = 0;
	b.shutdown = 0;
	b.turning_gear = 0;
	b.gas_set = 0;
	if (isfinite(pa))
		while (n < AS_MAX_STARTS_LEFT &&
		       next_draw_pa(probe, &b) >= pa - AS_LEAST_START_TOL) {
			as_bottle next = b;

			/* a start that draws nothing would count for ever */
			if (trial(probe, &next, buf, sizeof buf) != 1 ||
			    !(plant_pa(probe, &next) < plant_pa(probe, &b)))
				break;
			n++;
			b = next;
		}
	as_scenario_free(probe);
	out->starts = n;
	out->left_pa = next_draw_pa(sc, &b);
	return 0;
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
