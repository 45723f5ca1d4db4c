/*
 * cylinder.h - gas and mass forces of n cylinders on the crankshaft,
 * Eqs. 3.13-3.35, with Wiebe heat release (Eqs. 3.18-3.21).
 *
 * While its valves are closed a cylinder's charge is described by
 * E = P V^kappa.  Eq. 3.13 then reads dE/dt = (kappa - 1) V^(kappa-1) dQ/dt:
 * E is constant during compression and expansion (the exact isentrope, no
 * integration error) and changes only while heat is released.  While a
 * valve is open the cylinder is at atmospheric pressure.
 */
#ifndef AS_MODEL_CYLINDER_H
#define AS_MODEL_CYLINDER_H

#include "model/params.h"
#include "model/kinematics.h"
#include "model/crank_table.h"

/* Discrete state of one cylinder, changed at valve and combustion events. */
typedef struct cyl_state {
	int closed;      /* both valves shut: E is the charge's invariant */
	int burning;     /* inside its heat-release window with fuel alight */
	double fuel;     /* kg of gas in this cycle's charge, unburned */
	double slip;     /* share of this charge's gas that will not burn */
	double q_in;     /* J released over the whole window, Eq. 3.21 */
} cyl_state;

typedef struct engine_model {
	crank_geom g;
	int n;                                  /* cylinders */
	double offset[AS_MAX_CYLINDERS];        /* rad, Eq. 3.34 */
	double off_sin[AS_MAX_CYLINDERS];
	double off_cos[AS_MAX_CYLINDERS];
	double mp;                              /* reciprocating mass, kg */
	double i_base;   /* kg m^2: I minus the mean reciprocating inertia */
	double kappa, p_atm;                    /* -, Pa abs */
	double ivc, evo, comb_start, comb_dur;  /* rad in the 4 pi cycle */
	double wa, wm, wnorm;                   /* Wiebe a, m, 1/(1-e^-a) */
	int wm_int;      /* m when a whole number (y^m by products), else -1 */
	/* the angle-only terms of piston_eval, built by engine_model_init;
	 * last, so the scalars above share a cache line */
	crank_table tab;
} engine_model;

void engine_model_init(engine_model *em, const as_params *p);

/* Angle of cylinder i (0-based) in its own cycle, [0, 4 pi). */
double cyl_phase(const engine_model *em, int i, double phi);
/* Whether valve timing has cylinder i shut at phase theta. */
int cyl_is_closed(const engine_model *em, double theta);
/* E = P V^kappa of atmospheric air in the volume at phase theta. */
double cyl_charge_invariant(const engine_model *em, double theta);

/* Burned fraction x_b and its slope dx_b/dphi (1/rad) at angle u (rad)
 * after the start of combustion, Heywood's form 1 - exp(-a y^(m+1)) that
 * Eqs. 3.19/3.32 differentiate, normalised to reach exactly 1 at the end
 * of the window. */
double wiebe_fraction(const engine_model *em, double u);
double wiebe_slope(const engine_model *em, double u);

/* Piston torque (N m) on the crankshaft, Eq. 3.35 with gauge gas pressure
 * and the reciprocating mass force by d'Alembert, and the effective shaft
 * inertia (kg m^2) with the reciprocating masses' angle-dependent part.
 * e[i] is cylinder i's invariant; de (may be NULL) receives dE/dt.
 * Reads the crank-angle table (crank_table.h) when the engine has one,
 * which agrees with piston_eval_exact to about 1e-10 of the torque's
 * scale; otherwise it is piston_eval_exact. */
void piston_eval(const engine_model *em, double phi, double omega,
                 const cyl_state *cyl, const double *e, double *de,
                 double *torque, double *inertia);
/* The same from the formulas of kinematics.c at every call: the
 * reference the table is tested against. */
void piston_eval_exact(const engine_model *em, double phi, double omega,
                       const cyl_state *cyl, const double *e, double *de,
                       double *torque, double *inertia);

/* The speed ripple the pistons cause at a steady mean speed omega (rad/s)
 * without combustion: half its peak-to-peak, rad/s.  Every charge is
 * trapped at its intake-valve closing (the steady cycle), the kinetic
 * energy swings by the running integral of the piston torque about its
 * mean, and d(I w^2 / 2) = I w dw turns that into speed.  This is A_w,max
 * of Eq. 6.17 when the thesis's "about +-5 rpm" is not taken as given. */
double piston_ripple(const engine_model *em, double omega);

/* Gauge pressure of cylinder i, Pa, for traces and tests. */
double cyl_pressure_g(const engine_model *em, int i, double phi,
                      const cyl_state *cyl, const double *e);

#endif
