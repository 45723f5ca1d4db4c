/*
 * sequence.h - the engine's start logic as its PLC runs it: starter on
 * until the engine has fired and reached the disengagement speed (Eq. 2.2
 * read with omega_d's definition: sequence.c), fuel on after the purge by time
 * (Eq. 2.1) or by crank angle (Eq. 6.2), gas at the cylinders the rack
 * delay after fuel-on, and the outcome of the start with its reason.
 *
 * Fuel-on is the PLC's signal: it makes the ignition live (pre-chamber or
 * pilot ignition, Section 2.1.3) and opens the gas train, whose gas reaches
 * the cylinders' admission valves t_d,f later (Table B.5's "time delay fuel
 * rack", applied to the fuel-on signal as in Section 5.2).  So every charge
 * that gets gas meets a live ignition, and a normal start sends no unburned
 * gas to the exhaust manifold.
 *
 * The engine's fuel (engine.fuel) changes the first half.  A diesel has no
 * gas to purge: its fuel (diesel injection) comes at the fuel-on speed, and
 * the charge ignites by its own compression; the rack delay stands for the
 * fuel rack and injection pumps' own lag, and "gas" below means the fuel
 * at the cylinders, whichever it is.  A dual-fuel engine starts so, on
 * diesel, and changes over to gas once it runs (SEQ_CHANGEOVER, whose
 * conditions the engine checks: step_events.c): on_gas says the fuel in
 * the cylinders is gas, and only then do the gas's rules (the manifold's
 * unburned gas, the gas trip, the re-purge) apply.
 *
 * The engine reports what happened (an input, at the instant it happened);
 * the sequence answers with actions for the engine to carry out.
 */
#ifndef AS_CONTROL_SEQUENCE_H
#define AS_CONTROL_SEQUENCE_H

#include "airstart/sim.h"
#include "model/params.h"

typedef enum seq_input {
	SEQ_START,          /* start button */
	SEQ_SPEED_FUEL_ON,  /* speed rose through the fuel-on speed */
	SEQ_PURGE_MET,      /* purge time elapsed / purge angle reached */
	SEQ_GAS_DUE,        /* rack delay after fuel-on elapsed: the gas is
	                       at the admission valves */
	SEQ_GAS_CHARGE,     /* a charge holding gas met its ignition point
	                       (burned or not): the gas is in the cylinders */
	SEQ_COMBUSTION,     /* the first charge burned */
	SEQ_SPEED_DISENGAGE,/* speed rose through the disengagement speed */
	SEQ_SPEED_SUCCESS,  /* speed rose through the success speed */
	SEQ_SPEED_STALL,    /* speed fell through the fuel-on speed after
	                       disengagement */
	SEQ_CANNOT_MOVE,    /* at rest, valve fully open, torque below
	                       break-away: it never will move */
	SEQ_FUEL_TIMEOUT,   /* fuel-on not reached in sequence.fuel_on_timeout */
	SEQ_TIME_LIMIT,     /* no outcome in sequence.time_limit */
	SEQ_STOP,           /* operator stop / abort */
	SEQ_IGNITION_TIMEOUT, /* no combustion in sequence.ignition_timeout
	                         after the first charge with gas met its
	                         ignition point */
	SEQ_BLOW_DONE,      /* blow-through: revolutions and gas level met */
	SEQ_CHANGEOVER      /* dual-fuel, running on diesel: the changeover
	                       delay is past and the manifold fit for gas */
} seq_input;

enum seq_action {
	SEQ_ACT_OPEN_VALVE = 1 << 0,
	SEQ_ACT_CLOSE_VALVE = 1 << 1,
	SEQ_ACT_FUEL_ON = 1 << 2,
	SEQ_ACT_FUEL_OFF = 1 << 3,
	SEQ_ACT_GAS = 1 << 4,
	SEQ_ACT_DISENGAGE = 1 << 5,
	SEQ_ACT_SUCCESS = 1 << 6,
	SEQ_ACT_FAILURE = 1 << 7,
	SEQ_ACT_STOP_RUNNING = 1 << 8, /* stop after success: gas off, the
	                                  outcome stays */
	SEQ_ACT_CHANGEOVER = 1 << 9    /* dual-fuel: gas from now on */
};

typedef struct seq {
	as_seq_state state;
	int pressed;         /* start button pressed */
	int engaged;         /* starter pinion engaged */
	int fo_speed_seen;   /* fuel-on speed reached once */
	int purge_met;       /* the fuel logic's purge condition is met */
	int fuel_on;         /* fuel-on given: ignition live, gas train open */
	int gas;             /* gas at the admission valves (rack delay past) */
	int fired;           /* a charge has burned */
	int ended;           /* outcome reached */
	int success;
	int blow;            /* a blow-through: no fuel-on, ends on
	                        SEQ_BLOW_DONE or the time limit */
	int on_gas;          /* the fuel the cylinders take is gas: from the
	                        button for a gas engine, from the changeover
	                        for a dual-fuel one, never for a diesel */
	int changeover_wait; /* dual-fuel: the delay passed with the manifold
	                        not fit for gas; retried as it clears */
	double t_fo_speed;   /* s, NAN before */
	double t_fuel_on;
	double t_gas;        /* s, gas reached the valves; NAN before */
	double t_gas_charge; /* s, the first charge with gas met its ignition
	                        point; NAN before */
	double t_ignition;   /* s, first combustion; NAN before */
	double t_changeover; /* s, dual-fuel's changeover to gas; NAN before */
	char reason[160];
} seq;

void seq_init(seq *s);

/* When the failed-ignition rule ends the start (SEQ_IGNITION_TIMEOUT): the
 * ignition timeout after the first charge of gas met its ignition point,
 * INFINITY when the rule has nothing to watch. */
double seq_ignition_deadline(const seq *s, const as_params *p);

/* Whether the speed rising through the disengagement speed takes the
 * starter out now: engaged, and the engine has fired (sequence.c says
 * why not before); the engine watches the crossing only then. */
int seq_may_disengage(const seq *s);

/* Whether a dual-fuel engine waits to change over: it runs on its
 * diesel after a successful start, not yet on gas. */
int seq_changeover_pending(const seq *s, const as_params *p);

/* Feed one input at time t with the shaft at speed omega (rad/s); `why' is
 * the failure detail for SEQ_CANNOT_MOVE (may be NULL).  Returns a mask of
 * enum seq_action. */
unsigned seq_feed(seq *s, const as_params *p, seq_input in, double t,
                  double omega, const char *why);

#endif
