/*
 * allocation.h - control allocation (Section 6.3): the pressure set point
 * that makes the starter give a desired torque, by inverting the catalogue
 * torque table h1(w, P3) of Eq. 6.6 in pressure at the present speed
 * (Eq. 6.8), scaled by the allocation error q of Eq. 7.1 and limited by
 * the pipe pressure P2 (Eq. 6.7).
 */
#ifndef AS_CONTROL_ALLOCATION_H
#define AS_CONTROL_ALLOCATION_H

#include "model/catalogue.h"

/* P_d(tau, w) of Eq. 6.8: the gauge pressure (Pa) at which the catalogue
 * gives torque tau (N m) at engine speed w (rad/s).  At a fixed speed the
 * table is linear in pressure between its nodes (and falls linearly to 0
 * at 0 bar), so the inverse is exact for the interpolated table.  0 for
 * tau <= 0; above the table's last pressure node the last cell's slope is
 * extended, and INFINITY is returned where the table gives no more torque
 * with pressure (the demand cannot be met at any pressure).  Assumes the
 * torque does not fall with pressure. */
double alloc_pressure(const as_catalogue *c, double tau, double w);

/* The set point of Eqs. 7.1 and 6.7: q P_d(tau, w) limited to [0, p2]
 * (p2: Pa gauge available upstream of the pressure-control valve). */
double alloc_setpoint(const as_catalogue *c, double tau, double w,
                      double q, double p2);

#endif
