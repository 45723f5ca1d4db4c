/*
 * starter_model.h - the analytic air-starter model the shipped catalogue
 * (scenarios/starter-catalogue.csv) was generated from.
 *
 * The thesis used the manufacturer's catalogue, which is not published.
 * This model has the catalogue's documented shape (Section 2.1.2, Figure
 * 2.3): at fixed supply pressure the torque falls linearly with speed to
 * the free speed, the air flow rises with speed and with pressure, and the
 * starter's own governor throttles the supply above its governed speed.
 * Its constants were calibrated against Chapter 5 (README, "Calibration").
 * Speeds are engine-side rpm, pressures bar gauge.
 */
#ifndef AS_TOOLS_STARTER_MODEL_H
#define AS_TOOLS_STARTER_MODEL_H

#include <math.h>

typedef struct starter_model {
	double torque_ref;      /* Nm at standstill at the reference pressure */
	double torque_exp;      /* standstill torque ~ (p / p_ref)^torque_exp */
	double free_rpm;        /* free speed at the reference pressure */
	double free_exp;        /* free speed ~ (p / p_ref)^free_exp */
	double ref_bar;         /* reference pressure, bar */
	double gov_start_rpm;   /* governor starts throttling */
	double gov_end_rpm;     /* governor has shut the supply */
	double flow_per_rpm;    /* kg/s per rpm at the reference pressure */
	double flow_leak;       /* kg/s at standstill, reference pressure */
} starter_model;

#define STARTER_MODEL_DEFAULT { 3330.0, 0.5, 300.0, 0.30, 10.0, 95.0, \
                                125.0, 0.0075, 0.0 }

/* Throttle factor of the governor at engine speed rpm, 0..1. */
static inline double
starter_governor(const starter_model *m, double rpm)
{
	if (rpm <= m->gov_start_rpm)
		return 1.0;
	if (rpm >= m->gov_end_rpm)
		return 0.0;
	return (m->gov_end_rpm - rpm) / (m->gov_end_rpm - m->gov_start_rpm);
}

static inline double
starter_free_rpm(const starter_model *m, double bar)
{
	double x = bar / m->ref_bar;
	return x > 0.0 ? m->free_rpm * pow(x, m->free_exp) : 0.0;
}

static inline void
starter_eval(const starter_model *m, double rpm, double bar,
             double *torque, double *flow)
{
	double pe = bar * starter_governor(m, rpm);
	double wf = starter_free_rpm(m, pe);
	double t = 0.0;

	if (pe > 0.0 && rpm < wf)
		t = m->torque_ref * pow(pe / m->ref_bar, m->torque_exp) *
		    (1.0 - rpm / wf);
	*torque = t;
	*flow = pe / m->ref_bar * (m->flow_per_rpm * rpm + m->flow_leak);
}

#endif
