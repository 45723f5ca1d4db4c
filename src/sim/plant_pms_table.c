/*
 * plant_pms_table.c - blackout recoveries in a row: how many times the
 * receivers, as filled, let the PMS bring back the engines it needs, with
 * the compressors off and with them running (pms.h).
 *
 * Each recovery starts from the receivers the one before left: after a
 * blackout the engines that run are stopped and the plant runs on for the
 * sequence's interval (the engines coast to rest, the compressors charge
 * when they are on), then the next blackout comes.  That chain is why the
 * rows run one after another and not in threads: every row needs the one
 * before it.
 */
#include "sim/plant_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The plant d as filled, its compressors left out unless charging. */
static as_plant *
table_plant(const as_plant_desc *d, int charging, char *err, size_t errlen)
{
	as_plant_desc *c = as_plant_desc_dup(d);
	as_plant *p;

	if (c == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (!charging) {
		/* a plant of one engine runs its scenario's own compressor:
		 * that one is switched off too */
		c->nc = 0;
		for (int i = 0; i < c->ne; i++)
			if (as_scenario_set(c->sc[i], "compressor.mode", "off", err,
			                    errlen) != 0) {
				as_plant_desc_free(c);
				return NULL;
			}
	}
	p = as_plant_new(c, err, errlen);
	as_plant_desc_free(c);
	return p;
}

/* The engines that run stopped, then the plant on for the interval. */
static int
between(as_plant *p, double interval, char *err, size_t errlen)
{
	char why[256];

	for (int i = 0; i < p->d->ne; i++)
		if (as_sim_state(p->sim[i]) == AS_SEQ_RUNNING)
			(void)as_sim_stop(p->sim[i], why, sizeof why);
	if (interval > 0.0 &&
	    as_plant_run(p, interval, err, errlen) != AS_OK)
		return -1;
	return 0;
}

static void
keep_row(as_pms_row *row, const as_pms_outcome *o)
{
	memset(row, 0, sizeof *row);
	row->running = o->running;
	row->t_first = o->t_first;
	row->air_used_kg = o->air_used_kg;
	row->receiver_min_bar = o->receiver_min_bar;
	memcpy(row->receiver_bar, o->receiver_bar, sizeof row->receiver_bar);
}

int
as_plant_recoveries(const as_plant_desc *d, const as_pms *pms, int charging,
                    int max, as_pms_table *out, char *err, size_t errlen)
{
	as_plant *p;
	int rc = 0;

	memset(out, 0, sizeof *out);
	out->charging = charging != 0;
	if (max < 1 || max > AS_PMS_TABLE_MAX) {
		snprintf(err, errlen, "recoveries: at most 1 to %d blackouts",
		         AS_PMS_TABLE_MAX);
		return -1;
	}
	if ((p = table_plant(d, charging, err, errlen)) == NULL)
		return -1;
	for (int n = 0; n < max; n++) {
		as_pms_outcome o;
		rc = as_plant_blackout(p, pms, &o, err, errlen);
		if (rc == 0)
			keep_row(&out->row[out->nrows++], &o);
		as_pms_outcome_free(&o);
		if (rc != 0 || !o.recovered)
			break;
		out->recoveries++;
		if (n + 1 < max && (rc = between(p, pms->interval, err,
		                                 errlen)) != 0)
			break;
	}
	out->capped = rc == 0 && out->recoveries == max;
	as_plant_free(p);
	return rc;
}
