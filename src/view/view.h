/*
 * view.h - the view layer: what every panel of a session shows, read from
 * the engine and curses-free, so that both the dashboard (src/tui) and a
 * shared session's trainee server (src/cli/share_frame.c) build their
 * frames from one code.  Here: the snapshot copied out of the engine each
 * frame, the marks taken from the scenario, and the lamps of the start
 * interlocks.  The trend buffers are in view/trend.h, the starts-left
 * estimate in view/estimate.h.
 *
 * Nothing in src/view includes curses (tools/check-layering.sh).
 */
#ifndef AS_VIEW_VIEW_H
#define AS_VIEW_VIEW_H

#include <stddef.h>

#include "airstart/sim.h"

#define VIEW_BAR 1e-5
#define VIEW_EVENTS 64           /* newest events kept in a snapshot */
#define VIEW_MARKS 48            /* events marked on the trends' time axis:
                                   the first of the start's, in order */

/* Everything drawn in one frame, copied out of one as_sim. */
typedef struct view_snap {
	as_sample s;
	as_metrics m;
	int nev;                     /* events in ev[] (the newest) */
	int ev_total;                /* events in the run's log */
	as_event ev[VIEW_EVENTS];
	unsigned misfire;            /* mask the dashboard set */
	int started;                 /* a start exists (not the preview) */
	int blow;                    /* it is a blow-through, not a start */
	unsigned alarms;             /* the engine's alarms (enum as_alarm) */
	unsigned next_alarms;        /* those a fresh start would begin with */
	int unacked;                 /* alarm records not acknowledged */
	double low_air_bar;          /* the engine's low-air level, bar */
	unsigned lamps;              /* the start interlocks blocking now
	                                (bit 1u << AS_IL_*), the turning
	                                shaft aside: the panel's lamps */
	int nmark;                   /* events with a letter on the time axis */
	double mark_t[VIEW_MARKS];    /* s: when */
	char mark_tag[VIEW_MARKS];    /* view_trend_event_tag of each */
} view_snap;

/* Marks in display units, from the scenario and the estimates. */
typedef struct view_marks {
	double on_rpm;               /* fuel.on_speed */
	double ref_rpm;              /* fuel.on_speed + control.ripple */
	double disengage_rpm;        /* starter.disengage_speed */
	double running_rpm;          /* success_fraction * governor.speed */
	double gov_rpm;              /* governor.speed */
	double bottle_bar;           /* tank.pressure at the start */
	double min_start_bar;        /* least bottle pressure that starts;
	                                NAN while unknown */
	int starts_left;             /* starts the bottle holds; -1 unknown */
	int starts_required;         /* air.starts_required; 0: not shown */
	double left_bar;             /* bottle pressure after those starts:
	                                what tells a thrifty mode from a
	                                wasteful one with as many starts;
	                                NAN while unknown */
	double purge_revs;           /* revolutions for the required purge */
	int no_purge;                /* the start purges nothing: it is on
	                                diesel (as_scenario_purges) */
	int no_gas;                  /* a diesel: no gas, no gas detector
	                                (as_scenario_has_gas) */
	double rack_max;             /* fuel.rack_max */
	double gas_warn_pct;         /* exhaust.gas_warning, %LEL */
	double gas_alarm_pct;        /* exhaust.gas_alarm, %LEL */
	double setpoint_bar;         /* control.setpoint; NAN for onoff */
	char mode[32];               /* control.mode */
} view_marks;

/* The panel's lamps (lamps.c): the interlocks of s that block a start
 * now as view_snap.lamps bits (the turning shaft aside: the speed gauge
 * shows it); their words ("TURNING GEAR  SHUTDOWN", "" for none) into
 * buf; whether one of them is an alarm's (a latched shutdown). */
unsigned view_lamps_of(const as_sim *s);
void view_lamps_text(unsigned lamps, char *buf, size_t len);
int view_lamps_alarm(unsigned lamps);

/* A "nice" upper end of a scale at least v: 1, 2, 2.5, 5 times 10^k
 * (scale.c): the gauges' scales and the trends' time span. */
double view_nice(double v);

/* One frame's snapshot of s (started: a start exists, not the preview):
 * its sample, metrics, alarms, lamps and VIEW_EVENTS newest events
 * (snap.c).  The dashboard's, and a shared session's frames. */
void view_snap_of(const as_sim *s, int started, view_snap *sn);

#endif
