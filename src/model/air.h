/*
 * air.h - the starting-air system: bottle, pipe, valves and the starter's
 * air demand, Eqs. 4.1-4.3, 4.9-4.13, 4.16-4.18.
 *
 * Pressures here are ABSOLUTE Pa unless a name ends in _g (gauge).
 */
#ifndef AS_MODEL_AIR_H
#define AS_MODEL_AIR_H

#include "model/params.h"
#include "model/catalogue.h"

/* Darcy friction factor by Haaland's formula, Eq. 4.12 in the published
 * form (6.9/Re inside the logarithm; see README, "Model decisions"). */
double pipe_haaland(double re, double rel_roughness);
/* Colebrook's implicit formula (Eq. 4.11), solved by fixed-point iteration
 * to machine precision: the reference Haaland is tested against. */
double pipe_colebrook(double re, double rel_roughness);
/* Friction factor for any Reynolds number: laminar 64/Re (Eq. 4.10) below
 * 2300, Haaland above; finite for re -> 0 when multiplied by re. */
double pipe_friction_factor(double re, double rel_roughness);
/* Reynolds number of a mass flow mdot (kg/s) in a round pipe: 4 mdot /
 * (pi D mu), Eq. 4.4 with w = mdot / (rho A). */
double pipe_reynolds(const as_params *p, double mdot);
/* Squared pressure loss of Eq. 4.9: P1^2 - P2^2 = 16 P1 V mdot^2 f L /
 * (pi^2 m D^5) = 16 R T mdot^2 f L / (pi^2 D^5), Pa^2, for bottle
 * temperature T (K). */
double pipe_loss_sq(const as_params *p, double t_tank, double mdot);

/* Pipe constants worked out once per parameter set. */
typedef struct air_consts {
	double rel_roughness;   /* eps / D */
	double rough_term;      /* (eps / D / 3.7)^1.11 */
	double re_per_flow;     /* Re per kg/s: 4 / (pi D mu) */
	double loss_per_rt;     /* 16 R L / (pi^2 D^5): loss = this T mdot^2 f */
} air_consts;

void air_consts_init(air_consts *k, const as_params *p);

/* Inputs of one air-system evaluation. */
typedef struct air_in {
	double p_tank;      /* Pa abs, bottle, Eq. 4.1 */
	double t_tank;      /* K */
	double valve;       /* release valve opening u, 0..1 */
	double setpoint_g;  /* Pa gauge, pressure-control valve set point;
	                       +INFINITY when the valve is not in the line */
	double omega;       /* rad/s, crankshaft */
	int engaged;        /* starter pinion engaged: torque reaches the
	                       shaft; out, the starter runs at its own free
	                       speed (cat_free_speed) and draws air there */
} air_in;

typedef struct air_out {
	double p_pipe;      /* Pa abs, P2 */
	double p_starter_g; /* Pa gauge, P3 */
	double mdot;        /* kg/s out of the bottle */
	double torque;      /* N m on the crankshaft */
} air_out;

/* Solve the algebraic loop bottle -> pipe -> valves -> starter: find P2
 * with P1^2 - P2^2 = loss(mdot(P3(P2))).  The loss grows with P2 through
 * the starter's demand, so the residual is monotonic and the root is
 * bracketed in [p_atm, P1] before any evaluation.  The demand is taken in
 * closed form on the catalogue piece holding P3 (cat_piece_at,
 * cat_piece_free), found again only when an iterate leaves it; steps
 * with the square taken exactly and the loss's square root linear in the
 * flow, kept in the bracket (bisection otherwise), find P2 to 1e-10 of P1,
 * a step's end accepted unevaluated where its estimated error is ten
 * times under that.  One logarithm a solve (Haaland's; the rest from it
 * by series).  The state returned is the piece's at P2.  A pure function
 * of its arguments.  k from air_consts_init(p).  Returns the residual
 * evaluations used, 0 for a shut valve or an empty bottle. */
int air_solve(const as_params *p, const as_catalogue *cat,
              const air_consts *k, const air_in *in, air_out *out);

/* Where the last solve ended, for the next to start from: its P2 (Pa
 * abs) and the logarithm its loss was anchored on (q0 and ln q0; see
 * air.c).  All 0: nothing known.  The stages of an integrator's step,
 * and the next step's, lie within about 1e-5 of each other in P2, and
 * from there one evaluation finds the root where P1 takes two. */
typedef struct air_hint {
	double p2, q0, ln_q0;
} air_hint;

/* air_solve from h's starting point (used when P2 lies inside (p_atm,
 * p_tank), and q0 as the logarithm's anchor when q0 > 0), and h set to
 * where this one ended.  The root is air_solve's to its tolerance from
 * any hint, a damaged one included; the bits may differ from
 * air_solve's within it, so a caller that must repeat itself to the bit
 * carries h with its state. */
int air_solve_from(const as_params *p, const as_catalogue *cat,
                   const air_consts *k, const air_in *in, air_hint *h,
                   air_out *out);

/* Bottle: pressure from mass and temperature, Eq. 4.1, Pa abs. */
double tank_pressure(const as_params *p, double mass, double temp);
/* Initial mass for the parameters' gauge pressure and temperature, kg. */
double tank_initial_mass(const as_params *p);
/* Temperature derivative of adiabatic discharge, Eq. 4.3, K/s. */
double tank_dtemp(const as_params *p, double mass, double temp, double mdot);
/* Temperature derivative from charging mdot_in (kg/s) of air at t_in (K):
 * the energy balance d(m c_v T) = c_p t_in dm with dm = mdot_in dt gives
 * mdot_in (kappa t_in - T) / m, K/s (added to tank_dtemp's). */
double tank_dtemp_charge(const as_params *p, double mass, double temp,
                         double mdot_in, double t_in);
/* Temperature derivative from the heat the receiver exchanges with the
 * room at t_room (K) through its wall (beyond the thesis, whose Eq. 4.3
 * is adiabatic): Q = m c_v (t_room - T) / tau, so dT/dt = (t_room - T) /
 * tau, K/s, added to the others; at constant mass and volume T relaxes
 * to t_room as exp(-t / tau).  0 when tank.heat_tau is 0 (adiabatic).
 * Why a time constant and not a conductance: README, "The receiver and
 * the room". */
double tank_dtemp_heat(const as_params *p, double temp, double t_room);
/* The time constant of a receiver of the given volume (m^3), s:
 * tank.heat_tau at tank.heat_volume, scaled as (volume /
 * tank.heat_volume)^(1/3), the receiver's diameter at one shape; the
 * one place it is derived.  tank.heat_tau itself when tank.heat_volume is
 * 0.  tank_dtemp_heat uses it at tank_volume (the one in use). */
double tank_heat_tau(const as_params *p, double volume);
/* The same derivative for a time constant tau (s; 0: adiabatic). */
double tank_dtemp_heat_tau(double tau, double temp, double t_room);

#endif
