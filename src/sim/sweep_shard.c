/*
 * sweep_shard.c - a shard's file: a header that says which sweep it is a
 * part of, and its rows at full precision (17 significant digits read back
 * as the same double), so that sweep_merge.c can rebuild the rows of the
 * whole sweep bit for bit and print what the unsharded run prints.  A
 * campaign sweep's row has its campaign's figures and, as lists, what the
 * summary takes from each of its starts.
 */
#include "sim/sweep_impl.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "sim/csvbuf.h"
#include "sim/units.h"

/* The numeric metrics by name.  The metric table (metrics.c) reads them
 * by name only, and a merge must write them back: this table is checked
 * against that one whenever a header is written or read, so a metric
 * added there and not here is an error, never a silently lost column. */
#define F(field) { #field, offsetof(as_metrics, field) }
static const struct shard_field {
	const char *name;
	size_t offset;
} shard_fields[] = {
	F(t_fuel_on_s), F(t_ignition_s), F(t_disengage_s), F(t_end_s),
	F(air_used_kg), F(air_used_m3), F(bottle_start_bar), F(bottle_end_bar),
	F(bottle_drop_bar), F(purge_volumes), F(revs_to_fuel_on),
	F(max_purge_rpm), F(overshoot_rpm), F(gas_peak_lel),
	F(t_fuel_on_speed_s), F(max_rpm), F(effort_bar_s),
	F(setpoint_travel_bar), F(decel_rpm),
};
#undef F
#define N_SHARD_FIELDS ((int)(sizeof shard_fields / sizeof shard_fields[0]))

double *
shard_metric_slot(as_metrics *m, const char *name)
{
	for (int i = 0; i < N_SHARD_FIELDS; i++)
		if (strcmp(shard_fields[i].name, name) == 0)
			return (double *)((char *)m + shard_fields[i].offset);
	return NULL;
}

int
shard_metrics_known(char *err, size_t errlen)
{
	as_metrics m;

	for (int i = 0; i < as_metric_count(); i++) {
		const char *name = as_metric_name(i);

		if (strcmp(name, "outcome") != 0 && strcmp(name, "reason") != 0 &&
		    shard_metric_slot(&m, name) == NULL) {
			snprintf(err, errlen, "sweep: metric %s has no place in a "
			         "shard file (sweep_shard.c does not know it)", name);
			return -1;
		}
	}
	return 0;
}

/* FNV-1a, 64 bits: a fingerprint, not a secret; it only has to tell two
 * scenarios apart when shards were run from different ones. */
static uint64_t
shard_fnv(uint64_t h, const char *s)
{
	for (; *s != '\0'; s++) {
		h ^= (unsigned char)*s;
		h *= UINT64_C(0x100000001b3);
	}
	return h;
}

uint64_t
shard_fingerprint(const as_scenario *sc)
{
	uint64_t h = UINT64_C(0xcbf29ce484222325);
	char text[1600];

	for (int i = 0; i < as_param_count(); i++) {
		const char *name = as_param_at(i)->name;

		if (as_scenario_format(sc, name, text, sizeof text) < 0)
			continue;
		h = shard_fnv(shard_fnv(shard_fnv(h, name), "="), text);
		h = shard_fnv(h, "\n");
	}
	as_scenario_faults_line(sc, text, sizeof text);
	return shard_fnv(shard_fnv(h, "faults="), text);
}

uint64_t
as_scenario_fingerprint(const as_scenario *sc)
{
	return shard_fingerprint(sc);
}

void
sweep_shard_value(const as_sweep *sw, int k, const sweep_row *row,
                  char *buf, size_t len)
{
	const sweep_param *p = &sw->par[k];
	csvbuf o = { buf, len, 0 };
	unit_locale loc;
	double x;

	unit_locale_push(&loc);
	if (!p->numeric)
		csvbuf_word(&o, p->word[row->pick[k]]);
	else if (as_unit_from_si(p->info->qty, p->info->unit, row->value[k],
	                         &x) == 0)
		csvbuf_add(&o, "%.17g", x);
	else
		csvbuf_add(&o, "%.17g", row->value[k]);
	unit_locale_pop(&loc);
	csvbuf_finish(&o);
}

int
shard_columns(const as_sweep *sw, char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };

	csvbuf_add(&o, "row");
	for (int k = 0; k < sw->nparams; k++)
		csvbuf_add(&o, ",%s", sw->par[k].column);
	if (sw->campaign)
		csvbuf_add(&o, ",%s", SHARD_CAMPAIGN_COLS);
	for (int i = 0; !sw->campaign && i < as_metric_count(); i++)
		csvbuf_add(&o, ",%s", as_metric_name(i));
	return csvbuf_finish(&o);
}

int
shard_ncols(const as_sweep *sw)
{
	return 1 + sw->nparams + (sw->campaign ? SHARD_N_CAMPAIGN_COLS
	                                       : as_metric_count());
}

/* A number at full precision; NAN (not reached) as an empty field. */
static void
shard_number(csvbuf *o, double v)
{
	if (!isnan(v))
		csvbuf_add(o, "%.17g", v);
}

/* The campaign's figures, then its starts' success, air and time to
 * fuel-on as ';'-separated lists, one entry per start. */
static void
shard_campaign(csvbuf *o, const as_campaign *c)
{
	int k;

	csvbuf_add(o, ",%d,%d,", c->starts_ok, c->n);
	shard_number(o, c->air_used_kg);
	csvbuf_add(o, ",");
	shard_number(o, c->air_used_m3);
	csvbuf_add(o, ",");
	shard_number(o, c->n > 0 ? c->starts[0].m.bottle_start_bar : NAN);
	csvbuf_add(o, ",");
	shard_number(o, c->n > 0 ? c->starts[c->n - 1].m.bottle_end_bar : NAN);
	csvbuf_add(o, ",");
	for (k = 0; k < c->n; k++)
		csvbuf_add(o, "%s%d", k ? ";" : "", c->starts[k].m.success);
	csvbuf_add(o, ",");
	for (k = 0; k < c->n; k++) {
		csvbuf_add(o, "%s", k ? ";" : "");
		shard_number(o, c->starts[k].m.air_used_kg);
	}
	csvbuf_add(o, ",");
	for (k = 0; k < c->n; k++) {
		csvbuf_add(o, "%s", k ? ";" : "");
		shard_number(o, c->starts[k].m.t_fuel_on_s);
	}
}

int
as_sweep_shard_header(const as_sweep *sw, const char *faults, char *buf,
                      size_t len, char *err, size_t errlen)
{
	csvbuf o = { buf, len, 0 };
	char cols[4096];

	if (shard_metrics_known(err, errlen) != 0)
		return -1;
	csvbuf_add(&o, "%s %d/%d\n", SHARD_MAGIC, sw->shard_k, sw->shard_n);
	csvbuf_add(&o, "# seed %llu\n", (unsigned long long)sw->seed);
	csvbuf_add(&o, "# starts %d\n", sw->repeat);
	csvbuf_add(&o, "# rows %ld\n", as_sweep_count(sw));
	csvbuf_add(&o, "# scenario %016llx\n",
	           (unsigned long long)shard_fingerprint(sw->base));
	csvbuf_add(&o, "# faults %s\n", faults);
	if (sw->campaign)
		csvbuf_add(&o, "# campaign max %d\n", sw->co.max_starts);
	for (int k = 0; k < sw->nparams; k++)
		csvbuf_add(&o, "# spec %s\n", sw->par[k].spec);
	shard_columns(sw, cols, sizeof cols);
	csvbuf_add(&o, "%s\n", cols);
	return csvbuf_finish(&o);
}

int
as_sweep_shard_row(const as_sweep *sw, long j, char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };
	const sweep_row *row;
	unit_locale loc;
	char v[256];

	if (j < 0 || j >= sw->nrows) {
		if (len > 0)
			buf[0] = '\0';
		return 0;
	}
	row = &sw->rows[j];
	csvbuf_add(&o, "%ld", sweep_global(sw, j));
	for (int k = 0; k < sw->nparams; k++) {
		sweep_shard_value(sw, k, row, v, sizeof v);
		csvbuf_add(&o, ",%s", v);
	}
	unit_locale_push(&loc);
	if (sw->campaign)
		shard_campaign(&o, &row->c);
	for (int i = 0; !sw->campaign && i < as_metric_count(); i++) {
		const char *text = NULL;
		double x = NAN;

		csvbuf_add(&o, ",");
		if (as_metric_get(&row->m, as_metric_name(i), &x, &text) == 2)
			csvbuf_word(&o, text != NULL ? text : "");
		else
			shard_number(&o, x);
	}
	unit_locale_pop(&loc);
	csvbuf_add(&o, "\n");
	return csvbuf_finish(&o);
}
