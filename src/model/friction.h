/*
 * friction.h - engine friction torque, Bo & Pavelescu (Eq. 3.42), with a
 * scale factor per term and one for the whole, so faults can change each.
 */
#ifndef AS_MODEL_FRICTION_H
#define AS_MODEL_FRICTION_H

#include "model/params.h"

/* Magnitude of the friction torque, N m, at shaft speed |omega| (rad/s):
 *   scale * [tc + (ts - tc) exp(-(|omega| / ws)^delta) + fv |omega|]
 * with each of ts, tc, fv, ws multiplied by its own scale.  The caller
 * applies the sign (friction opposes motion). */
double friction_torque(const as_params *p, double omega);

/* Friction torque (N m, signed) while the shaft slides in direction dir
 * (+1 or -1): dir * [tc + (ts - tc) exp(...)] + fv * omega, scaled.  It
 * equals dir * friction_torque() when omega has the sign of dir, and is
 * smooth in omega across zero, so an integrator step that carries the
 * speed slightly past zero sees no jump; the engine treats that crossing as
 * the shaft coming to rest. */
double friction_sliding(const as_params *p, double omega, int dir);

/* Break-away torque: the friction torque at zero speed, N m. */
double friction_breakaway(const as_params *p);

#endif
