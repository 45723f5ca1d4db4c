/*
 * exhaust.h - purging of the exhaust manifold and unburned gas in it.
 *
 * The engine pumps its total swept volume every two revolutions (Eq. 2.4).
 * The manifold is one well-mixed volume: each exhaust stroke pushes one
 * swept volume of cylinder contents in and the same volume of mixture out
 * towards the turbocharger.
 */
#ifndef AS_MODEL_EXHAUST_H
#define AS_MODEL_EXHAUST_H

#include "model/params.h"

/* Air volume pumped through the cylinders over `revs' revolutions, m^3. */
double exhaust_pumped(const as_params *p, double revs);
/* Crank travel from the start that pumps purge_factor manifold volumes,
 * rad: phi_p - phi_0 of Eq. 6.2. */
double exhaust_purge_angle(const as_params *p);
/* Fraction of the required purge done after `revs' revolutions (1 when
 * done).  fuel.purge_factor 0 asks for no purge: done from the start. */
double exhaust_purge_fraction(const as_params *p, double revs);
/* Gas volume fraction after a well-mixed volume v_ex at fraction c takes in
 * v_in of contents at fraction y (and loses as much of its mixture):
 * dc/dv = (y - c)/v_ex integrated exactly. */
double exhaust_mix(double c, double y, double v_in, double v_ex);

/* Fuel gas in one cylinder's charge, kg, when the rack is at z and the
 * shaft turns at omega: Eq. 3.23 read as the engine's gas mass flow k z,
 * shared by the n charges of one 4 pi cycle. */
double fuel_charge(const as_params *p, double rack, double omega);

#endif
