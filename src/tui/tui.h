/*
 * tui.h - the types the dashboard's pieces share: the snapshot copied out
 * of the engine each frame, the marks taken from the scenario, and the
 * gauge "class" (a pure layout and a draw that only calls curses).
 *
 * Nothing here includes curses, so the layout code and its unit tests
 * build without a terminal.
 */
#ifndef AS_TUI_TUI_H
#define AS_TUI_TUI_H

#include "airstart/sim.h"

#define TUI_BAR 1e-5
#define TUI_EVENTS 64           /* newest events kept in a snapshot */
#define TUI_MARKS 48            /* events marked on the trends' time axis:
                                   the first of the start's, in order */

/* Everything drawn in one frame, copied out of one as_sim. */
typedef struct tui_snap {
	as_sample s;
	as_metrics m;
	int nev;                     /* events in ev[] (the newest) */
	int ev_total;                /* events in the run's log */
	as_event ev[TUI_EVENTS];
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
	double mark_t[TUI_MARKS];    /* s: when */
	char mark_tag[TUI_MARKS];    /* trend_event_tag of each */
} tui_snap;

/* Marks in display units, from the scenario and the estimates. */
typedef struct tui_marks {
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
	double rack_max;             /* fuel.rack_max */
	double gas_warn_pct;         /* exhaust.gas_warning, %LEL */
	double gas_alarm_pct;        /* exhaust.gas_alarm, %LEL */
	double setpoint_bar;         /* control.setpoint; NAN for onoff */
	char mode[32];               /* control.mode */
} tui_marks;

/* One bar gauge laid out in cells; the draw function only paints this. */
#define GAUGE_MARKS 6

enum gauge_band { GAUGE_NORMAL = 0, GAUGE_WARN, GAUGE_ALARM };

typedef struct gauge_layout {
	int width;                   /* cells of the bar */
	double lo, hi;               /* scale, display unit */
	int fill8;                   /* filled length in eighths of a cell */
	int band;                    /* enum gauge_band of the value */
	int warn_cell, alarm_cell;   /* first cell of each band; -1 none */
	int nmarks;
	int mark_cell[GAUGE_MARKS];
	char mark_tag[GAUGE_MARKS];  /* letter under the bar */
	char name[16];               /* "SPEED" */
	char value[40];              /* "113.8 rpm" */
	char note[48];               /* "F 80 R 85 D 150 N 180" */
} gauge_layout;

typedef struct gauge_class {
	const char *name;
	void (*layout)(const tui_snap *sn, const tui_marks *mk, int width,
	               gauge_layout *out);
} gauge_class;

extern const gauge_class gauge_speed, gauge_bottle, gauge_purge,
	gauge_gas, gauge_starter, gauge_valve, gauge_rack;
/* The dashboard's gauges, top to bottom (gauge.c): the one list that the
 * view draws and the layout makes room for, and the tests count. */
extern const gauge_class *const tui_gauges[];
extern const int tui_ngauges;

/* Common layout arithmetic (gauge.c).  gauge_cell: the cell of v on a
 * width-cell scale lo..hi, clamped to 0..width-1.  gauge_fill8: the filled
 * length of v in eighths of a cell, 0..8*width. */
int gauge_cell(double lo, double hi, double v, int width);
int gauge_fill8(double lo, double hi, double v, int width);
/* Start a layout: name, scale, value fill, no marks or bands. */
void gauge_begin(gauge_layout *g, const char *name, double lo, double hi,
                 double v, int width);
/* Add a mark at v with a tag letter (ignored when v is not finite). */
void gauge_mark(gauge_layout *g, double v, char tag);
/* Warning and alarm bands from these values up (NAN: none). */
void gauge_bands(gauge_layout *g, double warn, double alarm, double v);
/* A "nice" upper end of a scale at least v: 1, 2, 2.5, 5 times 10^k. */
double gauge_nice(double v);

/* Sequence state as the control room names it (state.c). */
typedef struct tui_state {
	char label[16];              /* "PURGING": the engine's state */
	char why[160];               /* reason of FAILED, RUNNING, STOPPED */
	char alarms[48];             /* the engine's standing alarms, or "" */
	int alarm;                   /* show in the alarm colour */
	int blink;                   /* an alarm awaits acknowledgement */
} tui_state;

void tui_state_of(const tui_snap *sn, tui_state *out);

/* The panel's lamps (lamps.c): the interlocks of s that block a start
 * now as tui_snap.lamps bits (the turning shaft aside: the speed gauge
 * shows it); their words ("TURNING GEAR  SHUTDOWN", "" for none) into
 * buf; whether one of them is an alarm's (a latched shutdown). */
unsigned tui_lamps_of(const as_sim *s);
void tui_lamps_text(unsigned lamps, char *buf, size_t len);
int tui_lamps_alarm(unsigned lamps);

/* Screen layout (panel.c): rectangles for each part of the screen. */
typedef struct tui_rect {
	int y, x, h, w;
} tui_rect;

#define TUI_MAX_COLS 4
#define TUI_MIN_W 80
#define TUI_MIN_H 24

typedef struct tui_panels {
	int ok;                      /* big enough: the rest is valid */
	int gauge_h;                 /* rows per gauge: 2 or 3 */
	tui_rect title;
	tui_rect gauges[TUI_MAX_COLS];
	tui_rect trend;
	tui_rect events;
	tui_rect msg;
	tui_rect footer;
} tui_panels;

/* The output pane's wrapping (outpane.c): the rows line s takes at w
 * characters a row (1 for an empty line), and where row k of it begins,
 * with its length in bytes in *nbytes (0 past the end). */
int tui_wrap_rows(const char *s, int w);
const char *tui_wrap_at(const char *s, int w, int k, int *nbytes);

/* Lay out a w x h screen for ncols columns of gauges (1..4). */
void tui_panels_layout(int w, int h, int ncols, int ngauges,
                       tui_panels *out);
/* Nonzero when rectangles a and b share a cell. */
int tui_rect_overlap(const tui_rect *a, const tui_rect *b);

#endif
