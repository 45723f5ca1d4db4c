/*
 * params.h - the one parameter table: names, quantities, units, ranges,
 * defaults and help of every model and controller parameter.
 *
 * The table is constant data; scenario loading, set/show, range checks, tab
 * completion, `help params' and the man page all read it.  Values are kept
 * in SI units (pressures gauge, Pa); text values may carry a unit of the
 * parameter's quantity ("30 bar", "435 psi", "80 rpm", "499.3 deg", "1500 l"),
 * and a bare number is in the parameter's display unit.
 */
#ifndef AIRSTART_PARAMS_H
#define AIRSTART_PARAMS_H

#include <stddef.h>

typedef enum as_quantity {
	AS_QTY_NONE = 0,      /* dimensionless */
	AS_QTY_COUNT,         /* whole number */
	AS_QTY_PRESSURE,      /* Pa gauge */
	AS_QTY_PRESSURE_ABS,  /* Pa absolute */
	AS_QTY_PRESSURE_RATE, /* Pa/s */
	AS_QTY_VOLUME,        /* m^3 */
	AS_QTY_SPEED,         /* rad/s (angular speed) */
	AS_QTY_ANGLE,         /* rad */
	AS_QTY_TIME,          /* s */
	AS_QTY_INERTIA,       /* kg m^2 */
	AS_QTY_TORQUE,        /* N m */
	AS_QTY_DAMPING,       /* N m s/rad */
	AS_QTY_TEMPERATURE,   /* K */
	AS_QTY_LENGTH,        /* m */
	AS_QTY_MASS,          /* kg */
	AS_QTY_MASS_FLOW,     /* kg/s */
	AS_QTY_SPECIFIC_ENERGY, /* J/kg */
	AS_QTY_DENSITY,       /* kg/m^3 */
	AS_QTY_VISCOSITY,     /* Pa s */
	AS_QTY_GAS_CONSTANT,  /* J/(kg K) */
	AS_QTY_RACK_GAIN_SPEED, /* rack units per rad/s */
	AS_QTY_RACK_GAIN_ANGLE, /* rack units per rad */
	AS_QTY_FRACTION,      /* 0..1, accepts "%" */
	AS_QTY_CHOICE,        /* one of a list of names */
	AS_QTY_FILE,          /* a path */
	AS_QTY_VOLUME_FLOW,   /* m^3/s (of free air, for a compressor) */
	AS_QTY_COUNT_
} as_quantity;

typedef struct as_param_info {
	const char *name;     /* dotted: section.key */
	as_quantity qty;
	const char *unit;     /* display unit: bare numbers are read in it */
	double min, max;      /* SI, inclusive */
	double def;           /* SI default (nominal C26:33L9) */
	const char *const *choices; /* AS_QTY_CHOICE: NULL-terminated */
	const char *def_text; /* AS_QTY_FILE / AS_QTY_CHOICE default as text */
	const char *help;     /* one line */
	size_t offset;        /* into the model's as_params */
} as_param_info;

/*
 * The control modes' properties (control.mode), from the one table of
 * them (src/control/modes.c):
 */
#define AS_MODEF_REGULATED 1u   /* a pressure-control valve holds a set
                                   pressure before the starter: all but
                                   onoff, which passes the pipe's on */
#define AS_MODEF_FEEDBACK 2u    /* a controller samples the speed sensor
                                   every control.sample_time (the sensor
                                   faults act on it) */
#define AS_MODEF_TORQUE 4u      /* it asks a starter torque, which the
                                   allocation turns into a pressure
                                   (Section 6.3; the allocation fault,
                                   Eq. 7.1) */
#define AS_MODEF_INTEGRATING 8u /* it has an integral term (the PIDs) */
/* The AS_MODEF_* flags of the mode named name ("pid"); -1 when there is
 * no such mode. */
int as_mode_flags(const char *name);
/* The modes with every flag of want, in the table's order, as text:
 * "pid, pid-aw and smc".  Returns how many. */
int as_mode_list(unsigned want, char *buf, size_t len);

int as_param_count(void);
const as_param_info *as_param_at(int i);
/* Exact name, or an alias kept for scripts; NULL when unknown. */
const as_param_info *as_param_find(const char *name);
/* The nearest known name by edit distance, for "did you mean"; never NULL. */
const char *as_param_suggest(const char *name);

/* An SI number of pi's quantity as people read it: in pi's display unit,
 * without the unit, to six significant digits (whole numbers in full);
 * a choice parameter's index as its word.  What `show' prints. */
void as_param_show_si(const as_param_info *pi, double si, char *buf,
                      size_t len);

/* Parse text such as "30 bar", "8.38 rad/s", "80rpm", "1.5" into SI for the
 * quantity q, the bare number taken in default_unit.  Returns 0, or -1 with
 * a message naming the allowed units.  Never touches anything on failure. */
int as_unit_parse(as_quantity q, const char *default_unit, const char *text,
                  double *si, char *err, size_t errlen);
/* Convert an SI value to the named unit of quantity q; -1 when the unit does
 * not belong to q. */
int as_unit_from_si(as_quantity q, const char *unit, double si, double *out);
/* Space-separated list of the units q accepts ("bar psi Pa kPa MPa"). */
const char *as_unit_list(as_quantity q);
const char *as_quantity_name(as_quantity q);

#endif
