/*
 * plant_snap.h - the plant view's snapshot: one frame of a ship's
 * starting-air plant copied out of the engine library (a row per engine,
 * the receivers, the compressors, the plant's standing alarms), and the
 * text of its rows, so that the dashboard's plant view and a trainee's
 * panel draw the same words from the same values.  Only what the plant's
 * instruments and alarms show: no fault, no cause (a trainee may see all
 * of it): plain values, no pointer, so that a shared session's frame
 * carries it to a trainee's terminal as it is.  Curses-free
 * (tools/check-layering.sh).
 */
#ifndef AS_VIEW_PLANT_SNAP_H
#define AS_VIEW_PLANT_SNAP_H

#include <stddef.h>

#include "airstart/plant.h"

#define VIEW_PLANT_ALARMS 32     /* alarm lines kept in a snapshot */
#define VIEW_PLANT_ROW_W 128     /* bytes of a row's text */

typedef struct view_plant_engine {
	char name[AS_PLANT_NAME_MAX];
	char role[24];               /* as_plant_role_name */
	as_seq_state state;          /* the engine's sequence state */
	int started;                 /* its button was pressed */
	double rpm;                  /* rpm */
	double starter_bar;          /* bar gauge, at the starter */
	double purge_pct;            /* % of the required purge; NAN: the
	                                engine purges nothing (a diesel) */
	double gas_pct;              /* %LEL in the exhaust manifold; NAN:
	                                no gas (a diesel) */
	int gas_on;                  /* the gas train open: fuel-on given on
	                                a gas engine (the engine's state) */
	int fuel_on;                 /* fuel given (the engine's state) */
	unsigned alarms;             /* enum as_alarm */
	int unacked;                 /* alarm records not acknowledged */
	double t;                    /* s, the engine's own clock (from its
	                                button) */
} view_plant_engine;

typedef struct view_plant_receiver {
	char name[AS_PLANT_NAME_MAX];
	double volume_m3;
	double bar;                  /* bar gauge, now */
	double kelvin;               /* K, now */
	double kg;                   /* kg of air, now */
	double scale_bar;            /* the gauge's full scale, bar: the
	                                highest fill or cut-out pressure */
} view_plant_receiver;

typedef struct view_plant_compressor {
	char name[AS_PLANT_NAME_MAX];
	int running;
	double rate_m3h;             /* m3/h of free air */
	double cut_in_bar, cut_out_bar;
} view_plant_compressor;

typedef struct view_plant_snap {
	char name[64];               /* the plant's */
	double t;                    /* s, the plant's clock */
	int sel;                     /* the engine `engine NAME' chose */
	int ne, nr, nc;
	view_plant_engine eng[AS_PLANT_MAX_ENGINES];
	view_plant_receiver rcv[AS_PLANT_MAX_RECEIVERS];
	view_plant_compressor cmp[AS_PLANT_MAX_COMPRESSORS];
	int nalarm;                  /* lines in alarm[] */
	int alarm_hot[VIEW_PLANT_ALARMS];   /* standing or unacknowledged */
	char alarm[VIEW_PLANT_ALARMS][VIEW_PLANT_ROW_W];
} view_plant_snap;

/* One frame of plant p, sel the engine chosen (plant_snap.c). */
void view_plant_snap_of(const as_plant *p, int sel, view_plant_snap *out);

/* The column heads of the engine rows, and engine e's row: name, role,
 * state, speed, starter pressure, purge or fuel, gas, each number with
 * its unit; the %LEL column too when wide (at least 90 columns). */
void view_plant_head(int wide, char *buf, size_t len);
void view_plant_row(const view_plant_engine *e, int wide, char *buf,
                    size_t len);
/* A compressor's line, with units. */
void view_plant_compressor_text(const view_plant_compressor *c, char *buf,
                                size_t len);

/* The first engine row to show when room rows hold them and the chosen
 * engine sel must be in sight, first the one shown before: it scrolls no
 * further than it must. */
int view_plant_first(int ne, int room, int sel, int first);

#endif
