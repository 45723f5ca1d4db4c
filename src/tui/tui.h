/*
 * tui.h - the types the dashboard's pieces share: the gauge "class" (a
 * pure layout and a draw that only calls curses), the state label and the
 * screen layout.  The snapshot and the marks they lay out are the view
 * layer's (view/view.h), which the trainee server reads too.
 *
 * Nothing here includes curses, so the layout code and its unit tests
 * build without a terminal.
 */
#ifndef AS_TUI_TUI_H
#define AS_TUI_TUI_H

#include "airstart/sim.h"
#include "view/view.h"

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
	void (*layout)(const view_snap *sn, const view_marks *mk, int width,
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

/* Sequence state as the control room names it (state.c). */
typedef struct tui_state {
	char label[16];              /* "PURGING": the engine's state */
	char why[160];               /* reason of FAILED, RUNNING, STOPPED */
	char alarms[48];             /* the engine's standing alarms, or "" */
	int alarm;                   /* show in the alarm colour */
	int blink;                   /* an alarm awaits acknowledgement */
} tui_state;

void tui_state_of(const view_snap *sn, tui_state *out);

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
