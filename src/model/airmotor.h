/*
 * airmotor.h - the analytic law of a geared positive-displacement air
 * motor, from which the shipped starter catalogue is generated
 * (tools/gen-catalogue) and against which it is calibrated
 * (tools/calibrate; README, "Calibration").
 *
 * The thesis used the maker's catalogue, which is not published.  This
 * law has the shape Section 2.1.2 and Figure 2.3 give and the physics of
 * a gear motor that fills its chambers at inlet pressure:
 *   - stall torque in proportion to the inlet's gauge pressure, the
 *     pressure acting on the gear teeth: torque_ref p / p_ref;
 *   - at fixed pressure the torque falls linearly with speed to a free
 *     speed that rises with pressure, free_ref (p / p_ref)^free_exp;
 *   - the air drawn is the displaced volume filled at inlet density plus
 *     the leakage through the clearances, an orifice that also flows at
 *     stall:  mdot = rho(p) D w_m + leak_ref sqrt(rho(p) p / (rho_ref p_ref));
 *   - the pinion drives through an overrunning clutch: when the engine
 *     turns faster than the motor's free-running speed the clutch slips,
 *     the motor runs at its own free-running speed and gives no torque,
 *     so it never brakes the engine (the same holds once disengaged);
 *   - the governor is over-speed protection only (Section 2.1.2): above
 *     gov_start it throttles the inlet, down to nothing at gov_end, both
 *     above the disengagement speed, so it never acts while cranking.
 * Speeds are engine side of the pinion/flywheel gear (rad/s), pressures
 * Pa gauge at the starter inlet, as in the catalogue (Eqs. 4.17-4.18).
 */
#ifndef AS_MODEL_AIRMOTOR_H
#define AS_MODEL_AIRMOTOR_H

#include "model/catalogue.h"

typedef struct as_airmotor {
	double torque_ref;   /* N m at standstill at p_ref */
	double free_ref;     /* rad/s, free speed at p_ref */
	double free_exp;     /* free speed ~ p^free_exp, > 0: rises */
	double p_ref;        /* Pa gauge, reference pressure */
	double displacement; /* m^3 of inlet air per engine-side radian */
	double leak_ref;     /* kg/s through the clearances at p_ref */
	double inlet_temp;   /* K, inlet air temperature of the catalogue */
	double gov_start;    /* rad/s, governor starts throttling */
	double gov_end;      /* rad/s, governor has shut the inlet */
	double p_atm;        /* Pa absolute, the exhaust side */
	double gas_constant; /* J/(kg K) */
} as_airmotor;

/* Inlet air density at gauge pressure p, kg/m^3 (ideal gas). */
double airmotor_density(const as_airmotor *m, double p);
/* Leakage mass flow at gauge pressure p, kg/s; 0 for p <= 0. */
double airmotor_leak(const as_airmotor *m, double p);
/* Torque at standstill at gauge pressure p, N m; 0 for p <= 0. */
double airmotor_stall_torque(const as_airmotor *m, double p);
/* Free speed at inlet pressure p without the governor, rad/s. */
double airmotor_free_speed(const as_airmotor *m, double p);
/* Governor's throttle factor at motor speed w, 0..1. */
double airmotor_governor(const as_airmotor *m, double w);
/* Speed the motor runs at with no load at supply p, governor included:
 * the w with w = free_speed(p governor(w)), rad/s. */
double airmotor_run_speed(const as_airmotor *m, double p);
/* Torque on the engine (N m) and air drawn (kg/s) with the engine at
 * speed w (>= 0) and the supply at gauge pressure p. */
void airmotor_eval(const as_airmotor *m, double w, double p,
                   double *torque, double *flow);
/* Fill a catalogue with the law on the given grid (rad/s, Pa gauge). */
void airmotor_fill(const as_airmotor *m, const double *speeds, int ns,
                   const double *pressures, int np, as_catalogue *c);

#endif
