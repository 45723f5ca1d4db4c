/*
 * physics.h - the mathematical and physical constants and the unit
 * conversions that the engine, the front end and the tools share, each
 * written once so that every layer converts with the same double.
 *
 * The values keep the arithmetic the code used before they were gathered
 * here (30 / pi, not 60 / (2 pi) written another way, is the same double:
 * doubling pi is exact), so results stay bit for bit what they were.
 */
#ifndef AIRSTART_PHYSICS_H
#define AIRSTART_PHYSICS_H

/* pi to more digits than a double holds: the same double as M_PI, but
 * without asking <math.h> for an X/Open name. */
#define AS_PI 3.14159265358979323846

/* Shaft speed: x rad/s is x * AS_RPM rpm; y rpm is y * AS_RAD_S_PER_RPM
 * rad/s. */
#define AS_RPM (30.0 / AS_PI)
#define AS_RAD_S_PER_RPM (AS_PI / 30.0)

#endif
