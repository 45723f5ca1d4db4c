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
	const char *help;
} metric_def;

#define M(field, unit, help) \
	{ #field, unit, offsetof(as_metrics, field), help }

static const metric_def metric_defs[] = {
	{ "outcome", "", 0, "success or failure, or none before the outcome" },
	{ "reason", "", 0, "why the start ended, in words" },
	M(t_fuel_on_s, "s",
	  "time from the start button to gas admission"),
	M(t_ignition_s, "s",
	  "time to the first combustion"),
	M(t_disengage_s, "s",
	  "time at which the starter disengaged"),
	M(t_end_s, "s",
	  "time of the outcome"),
	M(air_used_kg, "kg",
	  "starting air taken from the bottle, until the "
	  "release valve had closed after the outcome"),
	M(air_used_m3, "m3",
	  "the same as a volume at atmospheric density"),
	M(bottle_start_bar, "bar",
	  "bottle pressure at the start button"),
	M(bottle_end_bar, "bar",
	  "bottle pressure once the release valve had "
	  "closed after the outcome"),
	M(bottle_drop_bar, "bar",
	  "bottle pressure drop over the start; with two receivers the "
	  "sum of the drops of those it drew on (across a switch-over: "
	  "both), the air it took"),
	M(purge_volumes, "",
	  "exhaust-manifold volumes pumped before fuel-on"),
	M(revs_to_fuel_on, "rev",
	  "crankshaft revolutions before fuel-on"),
	M(max_purge_rpm, "rpm",
	  "highest speed between the fuel-on speed and fuel-on"),
	M(overshoot_rpm, "rpm",
	  "how far the purge speed rose above its reference"),
	M(gas_peak_lel, "%",
	  "peak unburned gas in the exhaust manifold, per cent "
	  "of the lower explosive limit"),
	M(t_fuel_on_speed_s, "s",
	  "time at which the fuel-on speed was first "
	  "reached"),
	M(max_rpm, "rpm",
	  "highest shaft speed from the start button until the release "
	  "valve had closed after the outcome (the run-up and its "
	  "overshoot past the success speed)"),
	M(effort_bar_s, "bar*s",
	  "controller effort: the set point command integrated "
	  "over the start, bar s (not reached for onoff and fixed)"),
	M(setpoint_travel_bar, "bar",
	  "total change of the set point command: how "
	  "much the controller chatters"),
	M(decel_rpm, "rpm",
	  "largest fall of the speed from one intake-valve closing "
	  "to the next (every 4 pi / n of crank angle, so the same phase of the "
	  "piston-torque ripple) between the first combustion and the outcome; "
	  "0 when the engine never decelerates, not reached without ignition"),
	/* the per-receiver figures: after the metrics of every start, so
	 * the tables of one receiver keep their columns */
	{ "receiver1_start_bar", "bar", offsetof(as_metrics, recv_start_bar),
	  "receiver 1's pressure at the start button (two receivers apart)" },
	{ "receiver1_end_bar", "bar", offsetof(as_metrics, recv_end_bar),
	  "receiver 1's pressure when the start's air figures are final" },
	{ "receiver2_start_bar", "bar", offsetof(as_metrics, recv_start_bar) +
	  sizeof(double), "receiver 2's pressure at the start button" },
	{ "receiver2_end_bar", "bar", offsetof(as_metrics, recv_end_bar) +
	  sizeof(double), "receiver 2's pressure when the start's air "
	  "figures are final" },
};

#define N_ALL ((int)(sizeof metric_defs / sizeof metric_defs[0]))
#define N_METRICS (N_ALL - 4)

int
as_metric_count(void)
{
	return N_METRICS;
}

int
as_metric_count_all(void)
{
	return N_ALL;
}

int
as_metrics_per_receiver(const as_metrics *m)
{
	return !isnan(m->recv_start_bar[0]) && !isnan(m->recv_start_bar[1]);
}

int
as_metric_shown(const as_metrics *m, int i)
{
	return i >= 0 && (i < N_METRICS ||
	                  (i < N_ALL && as_metrics_per_receiver(m)));
}

const char *
as_metric_name(int i)
{
	return i >= 0 && i < N_ALL ? metric_defs[i].name : NULL;
}

const char *
as_metric_unit(int i)
{
	return i >= 0 && i < N_ALL ? metric_defs[i].unit : NULL;
}

const char *
as_metric_help(int i)
{
	return i >= 0 && i < N_ALL ? metric_defs[i].help : NULL;
}

const char *const *
as_metric_choices(int i)
{
	/* the words as_metric_get gives for outcome, in its order */
	static const char *const outcomes[] = {
		"none", "success", "failure", NULL
	};

	return i >= 0 && i < N_ALL &&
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
	for (int i = 2; i < N_ALL; i++) {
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
	return as_metrics_csv_header_ex(0, buf, len);
}

int
as_metrics_csv_header_ex(int receivers, char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };
	int n = receivers ? N_ALL : N_METRICS;

	for (int i = 0; i < n; i++)
		csvbuf_add(&o, "%s%s", i ? "," : "", metric_defs[i].name);
	return csvbuf_finish(&o);
}

int
as_metrics_csv_row(const as_metrics *m, char *buf, size_t len)
{
	return as_metrics_csv_row_ex(m, 0, buf, len);
}

int
as_metrics_csv_row_ex(const as_metrics *m, int receivers, char *buf,
                      size_t len)
{
	csvbuf o = { buf, len, 0 };
	int n = receivers ? N_ALL : N_METRICS;

	for (int i = 0; i < n; i++) {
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
