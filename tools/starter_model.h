/*
 * starter_model.h - the constants of the air-motor law (src/model/
 * airmotor.h) the shipped catalogue (scenarios/starter-catalogue.csv) is
 * generated from, the grid it is tabulated on, and the key=value names
 * tools/gen-catalogue and tools/calibrate accept for them, in the units a
 * catalogue is read in (engine-side rpm, bar gauge).
 * The constants were calibrated against Chapter 5 (README, "Calibration").
 */
#ifndef AS_TOOLS_STARTER_MODEL_H
#define AS_TOOLS_STARTER_MODEL_H

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "model/airmotor.h"
#include "airstart/physics.h"

#define SM_BAR 1e5                   /* Pa per bar */

static inline as_airmotor
starter_model_default(void)
{
	as_airmotor m;

	m.torque_ref = 4260.0;           /* N m at stall, 14.2 bar */
	m.free_ref = 180.0 * AS_RAD_S_PER_RPM;
	m.free_exp = 0.10;
	m.p_ref = 14.2 * SM_BAR;
	m.displacement = 2.25e-3;        /* m^3 per engine-side rad */
	m.leak_ref = 0.05;               /* kg/s at 14.2 bar */
	m.inlet_temp = 293.15;           /* K: a test bed's 20 C */
	m.gov_start = 185.0 * AS_RAD_S_PER_RPM;
	m.gov_end = 210.0 * AS_RAD_S_PER_RPM;
	m.p_atm = 101325.0;
	m.gas_constant = 287.058;
	return m;
}

/* The shipped grid: engine-side rpm and bar gauge. */
static const double sm_speeds_rpm[] = {
	0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150,
	160, 170, 180, 190, 200, 210, 220, 230, 240, 250,
};
static const double sm_pressures_bar[] = {
	1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
	21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32,
};
#define SM_N(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* Set one constant from "key=value" in catalogue units; -1 if the key is
 * not one of them. */
static inline int
starter_model_set(as_airmotor *m, const char *kv)
{
	static const struct { const char *k; size_t off; double unit; } keys[] = {
		{ "torque_ref", offsetof(as_airmotor, torque_ref), 1.0 },
		{ "free_rpm", offsetof(as_airmotor, free_ref), AS_RAD_S_PER_RPM },
		{ "free_exp", offsetof(as_airmotor, free_exp), 1.0 },
		{ "ref_bar", offsetof(as_airmotor, p_ref), SM_BAR },
		{ "displacement", offsetof(as_airmotor, displacement), 1.0 },
		{ "leak", offsetof(as_airmotor, leak_ref), 1.0 },
		{ "inlet_temp", offsetof(as_airmotor, inlet_temp), 1.0 },
		{ "gov_start_rpm", offsetof(as_airmotor, gov_start), AS_RAD_S_PER_RPM },
		{ "gov_end_rpm", offsetof(as_airmotor, gov_end), AS_RAD_S_PER_RPM },
	};
	const char *eq = strchr(kv, '=');

	for (int i = 0; eq && i < SM_N(keys); i++) {
		if (strlen(keys[i].k) == (size_t)(eq - kv) &&
		    strncmp(kv, keys[i].k, (size_t)(eq - kv)) == 0) {
			*(double *)(void *)((char *)m + keys[i].off) =
				atof(eq + 1) * keys[i].unit;
			return 0;
		}
	}
	return -1;
}

/* The model on the shipped grid, in SI, into a catalogue. */
static inline void
starter_model_fill(const as_airmotor *m, as_catalogue *c)
{
	double w[SM_N(sm_speeds_rpm)], p[SM_N(sm_pressures_bar)];

	for (int i = 0; i < SM_N(sm_speeds_rpm); i++)
		w[i] = sm_speeds_rpm[i] * AS_RAD_S_PER_RPM;
	for (int i = 0; i < SM_N(sm_pressures_bar); i++)
		p[i] = sm_pressures_bar[i] * SM_BAR;
	airmotor_fill(m, w, SM_N(w), p, SM_N(p), c);
}

#endif
