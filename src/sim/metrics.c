/*
 * metrics.c - the metric table: names, units and lookup of a start's
 * measures, shared by report, report --csv, expect and campaigns.
 */
#include "airstart/metrics.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "sim/csvbuf.h"

typedef struct metric_def {
	const char *name;
	const char *unit;
	size_t offset;   /* of the double in as_metrics; 0 for word metrics */
} metric_def;

#define M(field, unit) { #field, unit, offsetof(as_metrics, field) }

static const metric_def metric_defs[] = {
	{ "outcome", "", 0 },
	{ "reason", "", 0 },
	M(t_fuel_on_s, "s"),
	M(t_ignition_s, "s"),
	M(t_disengage_s, "s"),
	M(t_end_s, "s"),
	M(air_used_kg, "kg"),
	M(air_used_m3, "m3"),
	M(bottle_start_bar, "bar"),
	M(bottle_end_bar, "bar"),
	M(bottle_drop_bar, "bar"),
	M(purge_volumes, ""),
	M(revs_to_fuel_on, "rev"),
	M(max_purge_rpm, "rpm"),
	M(overshoot_rpm, "rpm"),
	M(gas_peak_lel, "%"),
	M(t_fuel_on_speed_s, "s"),
	M(max_rpm, "rpm"),
	M(effort_bar_s, "bar*s"),
	M(setpoint_travel_bar, "bar"),
	M(decel_rpm, "rpm"),
};

#define N_METRICS ((int)(sizeof metric_defs / sizeof metric_defs[0]))

int
as_metric_count(void)
{
	return N_METRICS;
}

const char *
as_metric_name(int i)
{
	return i >= 0 && i < N_METRICS ? metric_defs[i].name : NULL;
}

const char *
as_metric_unit(int i)
{
	return i >= 0 && i < N_METRICS ? metric_defs[i].unit : NULL;
}

const char *const *
as_metric_choices(int i)
{
	/* the words as_metric_get gives for outcome, in its order */
	static const char *const outcomes[] = {
		"none", "success", "failure", NULL
	};

	return i >= 0 && i < N_METRICS &&
	       strcmp(metric_defs[i].name, "outcome") == 0 ? outcomes : NULL;
}

int
as_metric_get(const as_metrics *m, const char *name, double *value,
              const char **text)
{
	if (strcmp(name, "outcome") == 0) {
		*text = !m->ended ? "none" : m->success ? "success" : "failure";
		return 2;
	}
	if (strcmp(name, "reason") == 0) {
		*text = m->reason;
		return 2;
	}
	for (int i = 2; i < N_METRICS; i++) {
		if (strcmp(name, metric_defs[i].name) == 0) {
			*value = *(const double *)((const char *)m +
			                           metric_defs[i].offset);
			return 1;
		}
	}
	return 0;
}

int
as_metrics_csv_header(char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };

	for (int i = 0; i < N_METRICS; i++)
		csvbuf_add(&o, "%s%s", i ? "," : "", metric_defs[i].name);
	return csvbuf_finish(&o);
}

int
as_metrics_csv_row(const as_metrics *m, char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };

	for (int i = 0; i < N_METRICS; i++) {
		const char *text = NULL;
		double v = NAN;

		if (i > 0)
			csvbuf_add(&o, ",");
		if (as_metric_get(m, metric_defs[i].name, &v, &text) == 2)
			csvbuf_word(&o, text != NULL ? text : "");
		else
			csvbuf_number(&o, v);
	}
	return csvbuf_finish(&o);
}
