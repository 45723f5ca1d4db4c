/*
 * metrics.h - what every start is measured by (report, report --csv,
 * expect, campaign tables).  Names carry their unit; they are part of the
 * script interface and stay stable.
 */
#ifndef AIRSTART_METRICS_H
#define AIRSTART_METRICS_H

#include <stddef.h>

typedef struct as_metrics {
	int started;            /* a start button press happened */
	int ended;              /* an outcome was reached */
	int success;            /* outcome: 1 success, 0 failure */
	char reason[160];       /* why it ended ("running at 190 rpm", "stall") */
	double t_fuel_on_s;     /* NAN until reached */
	double t_ignition_s;
	double t_disengage_s;
	double t_end_s;         /* time of the outcome */
	double air_used_kg;
	double air_used_m3;     /* at atmospheric density */
	double bottle_start_bar; /* gauge */
	double bottle_end_bar;
	double bottle_drop_bar;
	double purge_volumes;   /* manifold volumes pumped before fuel-on */
	double revs_to_fuel_on;
	double max_purge_rpm;   /* highest speed between fuel-on speed and fuel-on */
	double overshoot_rpm;   /* max purge speed above the speed reference */
	double gas_peak_lel;    /* percent of LEL, manifold, whole start */
	double t_fuel_on_speed_s; /* first time at the fuel-on speed */
	double max_rpm;         /* highest shaft speed from the start button
	                           until the release valve has shut after
	                           the outcome (the air figures' window) */
	double effort_bar_s;    /* controller effort: integral of the set point
	                           command, bar s (NAN for onoff, fixed) */
	double setpoint_travel_bar; /* total change of the set point command,
	                           bar: how much the controller chatters */
	double decel_rpm;       /* largest fall of the speed from one intake-
	                           valve closing to the next (every 4 pi / n:
	                           the same phase of the piston-torque ripple)
	                           from the first combustion to the outcome;
	                           0 when it only rises, NAN before ignition */
	/* Two receivers apart (tank.count 2): receiver 1's and 2's gauge
	 * pressure at the start button and when the start's air figures are
	 * final; NAN with one receiver (or both in parallel, one receiver).
	 * bottle_drop_bar is then the sum of the drops of the receivers the
	 * start drew on (the one in use at the button and any it switched
	 * over to): the air the start took, whichever receiver it came
	 * from; bottle_start_bar is the one in use at the button's,
	 * bottle_end_bar the one in use at the end's. */
	double recv_start_bar[2];
	double recv_end_bar[2];
} as_metrics;

/* Metric names in table order, for report and completion.
 * as_metric_count() metrics belong to every start (the columns of every
 * table); after them, up to as_metric_count_all(), come the per-receiver
 * figures receiver1_start_bar, receiver1_end_bar, receiver2_start_bar,
 * receiver2_end_bar (recv_start_bar, recv_end_bar), which a start has
 * only when it drew on two receivers apart (tank.count 2, not parallel).
 * Name, unit, help, choices and as_metric_get take every index or name. */
int as_metric_count(void);
int as_metric_count_all(void);
/* 1 when the start has the per-receiver figures (two receivers apart). */
int as_metrics_per_receiver(const as_metrics *m);
/* Whether a view lists metric i for this start: every metric of every
 * start, and the per-receiver figures when it has them. */
int as_metric_shown(const as_metrics *m, int i);
const char *as_metric_name(int i);
const char *as_metric_unit(int i);      /* "s", "kg", "bar", "%", "" */
/* Metric i as a table's column, its unit in the name (as_metric_name
 * when it already ends in its unit or has none: air_used_kg,
 * purge_volumes, outcome; else NAME_UNIT with % as pct: gas_peak_lel_pct,
 * revs_to_fuel_on_rev), written like snprintf. */
int as_metric_column(int i, char *buf, size_t len);
/* What the metric measures: lower case, no full stop (the manual's
 * METRICS list and `help report'). */
const char *as_metric_help(int i);
/* The words a word metric can take, NULL-terminated ("none", "success",
 * "failure" for outcome); NULL for a number or for free text (reason). */
const char *const *as_metric_choices(int i);
/* Look a metric up by name.  Returns 1 and *value for a number (NAN when not
 * reached), 2 and *text for a word (outcome, reason), 0 for an unknown name. */
int as_metric_get(const as_metrics *m, const char *name, double *value,
                  const char **text);

/* The metric names as one CSV header line, and a start's metrics as one
 * CSV row, in table order and without a newline: numbers as %.6g (never
 * localized), a metric not reached as an empty field, words quoted when
 * they hold a comma, quote or newline.  Like snprintf: returns the length
 * needed, writes at most len bytes including the NUL. */
int as_metrics_csv_header(char *buf, size_t len);
int as_metrics_csv_row(const as_metrics *m, char *buf, size_t len);
/* The same with the per-receiver columns after the others when receivers
 * is non-zero (a table of starts on two receivers apart). */
int as_metrics_csv_header_ex(int receivers, char *buf, size_t len);
int as_metrics_csv_row_ex(const as_metrics *m, int receivers, char *buf,
                          size_t len);

#endif
