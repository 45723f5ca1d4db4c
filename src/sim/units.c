/*
 * units.c - parsing of numbers with units into SI and back, for every
 * quantity of the parameter table.
 *
 * One constant table lists each unit a quantity accepts with its factors;
 * parsing, formatting, the list shown in error messages and the check that a
 * unit belongs to another quantity all read it.  Numbers are read and written
 * in the C locale whatever the process locale is (the dashboard sets one),
 * through a thread-local uselocale(), so scenario files mean the same
 * everywhere.
 */
#include "sim/units.h"

#include <ctype.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct unit_def {
	as_quantity q;
	const char *name;
	double mul, div;   /* si = x * mul / div + offset */
	double offset;
} unit_def;

typedef struct qty_def {
	const char *name;  /* "a pressure" reads "30 bar is a pressure" */
	const char *article;
	const char *list;  /* what as_unit_list shows, most useful first */
} qty_def;

#define PSI_PA 6894.757293168361 /* 0.45359237 kg * 9.80665 / 0.0254^2 */

static const unit_def units[] = {
	{ AS_QTY_NONE, "-", 1, 1, 0 },
	{ AS_QTY_COUNT, "-", 1, 1, 0 },
	{ AS_QTY_COUNT, "cylinders", 1, 1, 0 },
	{ AS_QTY_PRESSURE, "Pa", 1, 1, 0 },
	{ AS_QTY_PRESSURE, "bar", 1e5, 1, 0 },
	{ AS_QTY_PRESSURE, "kPa", 1e3, 1, 0 },
	{ AS_QTY_PRESSURE, "MPa", 1e6, 1, 0 },
	{ AS_QTY_PRESSURE, "mbar", 100, 1, 0 },
	{ AS_QTY_PRESSURE, "psi", PSI_PA, 1, 0 },
	{ AS_QTY_PRESSURE, "barg", 1e5, 1, 0 },
	{ AS_QTY_PRESSURE, "psig", PSI_PA, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "Pa", 1, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "bar", 1e5, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "kPa", 1e3, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "MPa", 1e6, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "mbar", 100, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "psi", PSI_PA, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "bara", 1e5, 1, 0 },
	{ AS_QTY_PRESSURE_ABS, "psia", PSI_PA, 1, 0 },
	{ AS_QTY_PRESSURE_RATE, "Pa/s", 1, 1, 0 },
	{ AS_QTY_PRESSURE_RATE, "bar/s", 1e5, 1, 0 },
	{ AS_QTY_PRESSURE_RATE, "kPa/s", 1e3, 1, 0 },
	{ AS_QTY_PRESSURE_RATE, "bar/min", 1e5, 60, 0 },
	{ AS_QTY_VOLUME, "m3", 1, 1, 0 },
	{ AS_QTY_VOLUME, "m^3", 1, 1, 0 },
	{ AS_QTY_VOLUME, "l", 1, 1000, 0 },
	{ AS_QTY_VOLUME, "L", 1, 1000, 0 },
	{ AS_QTY_VOLUME, "dm3", 1, 1000, 0 },
	{ AS_QTY_VOLUME_FLOW, "m3/h", 1, 3600, 0 },
	{ AS_QTY_VOLUME_FLOW, "m3/min", 1, 60, 0 },
	{ AS_QTY_VOLUME_FLOW, "m3/s", 1, 1, 0 },
	{ AS_QTY_VOLUME_FLOW, "l/s", 1, 1000, 0 },
	{ AS_QTY_SPEED, "rad/s", 1, 1, 0 },
	{ AS_QTY_SPEED, "rpm", 2.0 * AS_PI, 60, 0 },
	{ AS_QTY_SPEED, "r/min", 2.0 * AS_PI, 60, 0 },
	{ AS_QTY_ANGLE, "rad", 1, 1, 0 },
	{ AS_QTY_ANGLE, "deg", AS_PI, 180, 0 },
	{ AS_QTY_ANGLE, "rev", 2.0 * AS_PI, 1, 0 },
	{ AS_QTY_TIME, "s", 1, 1, 0 },
	{ AS_QTY_TIME, "ms", 1, 1000, 0 },
	{ AS_QTY_TIME, "min", 60, 1, 0 },
	{ AS_QTY_TIME, "h", 3600, 1, 0 },
	{ AS_QTY_INERTIA, "kgm2", 1, 1, 0 },
	{ AS_QTY_INERTIA, "kg*m2", 1, 1, 0 },
	{ AS_QTY_INERTIA, "kg*m^2", 1, 1, 0 },
	{ AS_QTY_TORQUE, "Nm", 1, 1, 0 },
	{ AS_QTY_TORQUE, "N*m", 1, 1, 0 },
	{ AS_QTY_TORQUE, "kNm", 1e3, 1, 0 },
	{ AS_QTY_DAMPING, "Nms/rad", 1, 1, 0 },
	{ AS_QTY_DAMPING, "Nms", 1, 1, 0 },
	{ AS_QTY_DAMPING, "Nm/(rad/s)", 1, 1, 0 },
	{ AS_QTY_TEMPERATURE, "K", 1, 1, 0 },
	{ AS_QTY_TEMPERATURE, "degC", 1, 1, 273.15 },
	{ AS_QTY_TEMPERATURE, "C", 1, 1, 273.15 },
	{ AS_QTY_LENGTH, "m", 1, 1, 0 },
	{ AS_QTY_LENGTH, "cm", 1, 100, 0 },
	{ AS_QTY_LENGTH, "mm", 1, 1000, 0 },
	{ AS_QTY_MASS, "kg", 1, 1, 0 },
	{ AS_QTY_MASS, "g", 1, 1000, 0 },
	{ AS_QTY_MASS_FLOW, "kg/s", 1, 1, 0 },
	{ AS_QTY_MASS_FLOW, "g/s", 1, 1000, 0 },
	{ AS_QTY_MASS_FLOW, "kg/h", 1, 3600, 0 },
	{ AS_QTY_SPECIFIC_ENERGY, "J/kg", 1, 1, 0 },
	{ AS_QTY_SPECIFIC_ENERGY, "kJ/kg", 1e3, 1, 0 },
	{ AS_QTY_SPECIFIC_ENERGY, "MJ/kg", 1e6, 1, 0 },
	{ AS_QTY_DENSITY, "kg/m3", 1, 1, 0 },
	{ AS_QTY_DENSITY, "kg/m^3", 1, 1, 0 },
	{ AS_QTY_VISCOSITY, "Pa*s", 1, 1, 0 },
	{ AS_QTY_VISCOSITY, "Pas", 1, 1, 0 },
	{ AS_QTY_VISCOSITY, "mPa*s", 1, 1000, 0 },
	{ AS_QTY_GAS_CONSTANT, "J/(kg*K)", 1, 1, 0 },
	{ AS_QTY_GAS_CONSTANT, "J/kgK", 1, 1, 0 },
	{ AS_QTY_GAS_CONSTANT, "J/(kgK)", 1, 1, 0 },
	{ AS_QTY_RACK_GAIN_SPEED, "s/rad", 1, 1, 0 },
	{ AS_QTY_RACK_GAIN_SPEED, "1/rpm", 60, 2.0 * AS_PI, 0 },
	{ AS_QTY_RACK_GAIN_ANGLE, "1/rad", 1, 1, 0 },
	{ AS_QTY_RACK_GAIN_ANGLE, "1/deg", 180, AS_PI, 0 },
	{ AS_QTY_RACK_GAIN_ANGLE, "1/rev", 1, 2.0 * AS_PI, 0 },
	{ AS_QTY_FRACTION, "-", 1, 1, 0 },
	{ AS_QTY_FRACTION, "%", 1, 100, 0 },
	{ AS_QTY_FRACTION, "%LEL", 1, 100, 0 },
};

#define N_UNITS (sizeof units / sizeof units[0])

static const qty_def qtys[AS_QTY_COUNT_] = {
	[AS_QTY_NONE] = { "dimensionless number", "a", "-" },
	[AS_QTY_COUNT] = { "whole number", "a", "-" },
	[AS_QTY_PRESSURE] = { "pressure", "a", "bar psi Pa kPa MPa mbar barg psig" },
	[AS_QTY_PRESSURE_ABS] = { "absolute pressure", "an",
	                          "bar Pa kPa MPa mbar psi bara psia" },
	[AS_QTY_PRESSURE_RATE] = { "pressure rate", "a",
	                           "bar/s Pa/s kPa/s bar/min" },
	[AS_QTY_VOLUME] = { "volume", "a", "m3 l L dm3 m^3" },
	[AS_QTY_VOLUME_FLOW] = { "volume flow", "a", "m3/h m3/min m3/s l/s" },
	[AS_QTY_SPEED] = { "speed", "a", "rpm rad/s r/min" },
	[AS_QTY_ANGLE] = { "angle", "an", "deg rad rev" },
	[AS_QTY_TIME] = { "time", "a", "s ms min h" },
	[AS_QTY_INERTIA] = { "moment of inertia", "a", "kgm2 kg*m2 kg*m^2" },
	[AS_QTY_TORQUE] = { "torque", "a", "Nm N*m kNm" },
	[AS_QTY_DAMPING] = { "viscous friction coefficient", "a",
	                     "Nms/rad Nms Nm/(rad/s)" },
	[AS_QTY_TEMPERATURE] = { "temperature", "a", "K degC C" },
	[AS_QTY_LENGTH] = { "length", "a", "m cm mm" },
	[AS_QTY_MASS] = { "mass", "a", "kg g" },
	[AS_QTY_MASS_FLOW] = { "mass flow", "a", "kg/s g/s kg/h" },
	[AS_QTY_SPECIFIC_ENERGY] = { "specific energy", "a", "MJ/kg kJ/kg J/kg" },
	[AS_QTY_DENSITY] = { "density", "a", "kg/m3 kg/m^3" },
	[AS_QTY_VISCOSITY] = { "dynamic viscosity", "a", "Pa*s Pas mPa*s" },
	[AS_QTY_GAS_CONSTANT] = { "gas constant", "a",
	                          "J/(kg*K) J/kgK J/(kgK)" },
	[AS_QTY_RACK_GAIN_SPEED] = { "rack gain per speed", "a", "s/rad 1/rpm" },
	[AS_QTY_RACK_GAIN_ANGLE] = { "rack gain per angle", "a",
	                             "1/rad 1/deg 1/rev" },
	[AS_QTY_FRACTION] = { "fraction", "a", "% - %LEL" },
	[AS_QTY_CHOICE] = { "choice", "a", "" },
	[AS_QTY_FILE] = { "file name", "a", "" },
};

static int same_nocase(const char *a, const char *b)
{
	while (*a && tolower((unsigned char)*a) == tolower((unsigned char)*b)) {
		a++;
		b++;
	}
	return *a == *b;
}

/* Look a unit name up within q.  An exact spelling wins; otherwise a
 * case-insensitive match is taken when it is the only one, so "RPM" and
 * "Bar" work while "mPa*s" stays apart from "MPa". */
static const unit_def *unit_find(as_quantity q, const char *name)
{
	const unit_def *loose = NULL;
	int n_loose = 0;

	for (size_t i = 0; i < N_UNITS; i++) {
		if (units[i].q != q)
			continue;
		if (strcmp(units[i].name, name) == 0)
			return &units[i];
		if (same_nocase(units[i].name, name)) {
			n_loose++;
			loose = &units[i];
		}
	}
	return n_loose == 1 ? loose : NULL;
}

/* The quantity a unit name belongs to, for "30 bar is a pressure"; the
 * first in table order when several share it. */
static const unit_def *unit_find_any(const char *name)
{
	for (size_t i = 0; i < N_UNITS; i++)
		if (strcmp(units[i].name, name) == 0 && units[i].q != AS_QTY_COUNT)
			return &units[i];
	for (size_t i = 0; i < N_UNITS; i++)
		if (same_nocase(units[i].name, name) && units[i].q != AS_QTY_COUNT)
			return &units[i];
	return NULL;
}

static double to_si(const unit_def *u, double x)
{
	return x * u->mul / u->div + u->offset;
}

static int is_numeric(as_quantity q)
{
	return q >= AS_QTY_NONE && q < AS_QTY_COUNT_ &&
	       q != AS_QTY_CHOICE && q != AS_QTY_FILE;
}

/* "m3 l L dm3" -> "m3, l, L, dm3" for messages. */
static void list_commas(as_quantity q, char *buf, size_t len)
{
	size_t o = 0;

	for (const char *s = as_unit_list(q); *s && o + 3 < len; s++) {
		if (*s == ' ') {
			buf[o++] = ',';
			buf[o++] = ' ';
		} else {
			buf[o++] = *s;
		}
	}
	buf[o] = '\0';
}

void unit_locale_push(unit_locale *l)
{
	l->c = newlocale(LC_ALL_MASK, "C", (locale_t)0);
	l->old = l->c ? uselocale(l->c) : (locale_t)0;
}

void unit_locale_pop(unit_locale *l)
{
	if (l->c) {
		uselocale(l->old);
		freelocale(l->c);
	}
}

/* Numbers are scanned by hand so that hex, "inf" and "nan", which strtod
 * would take, are refused; strtod then converts the checked text under the
 * C locale, which keeps the decimal point a '.'. */
size_t unit_scan_number(const char *s, double *v)
{
	char buf[80];
	size_t n = 0, digits = 0;

	if (s[n] == '+' || s[n] == '-')
		n++;
	for (; isdigit((unsigned char)s[n]); n++)
		digits++;
	if (s[n] == '.')
		for (n++; isdigit((unsigned char)s[n]); n++)
			digits++;
	if (digits == 0)
		return 0;
	if (s[n] == 'e' || s[n] == 'E') {
		size_t m = n + 1;
		if (s[m] == '+' || s[m] == '-')
			m++;
		if (isdigit((unsigned char)s[m])) {
			while (isdigit((unsigned char)s[m]))
				m++;
			n = m;
		}
	}
	if (n >= sizeof buf)
		return 0;
	memcpy(buf, s, n);
	buf[n] = '\0';

	unit_locale l;
	unit_locale_push(&l);
	double x = strtod(buf, NULL);
	unit_locale_pop(&l);
	if (!isfinite(x))
		return 0;
	*v = x;
	return n;
}

/* The fewest significant digits of v whose text reads back, through u
 * when u is given (to exactly si), else as exactly v; whole numbers up to
 * 1e17 in full (%g writes 300 as "3e+02" at one digit). */
static void
shortest_back(double v, const unit_def *u, double si, char *buf, size_t len)
{
	unit_locale l;
	int prec = 1;

	unit_locale_push(&l);
	for (; prec < 17; prec++) {
		double back;

		snprintf(buf, len, "%.*g", prec, v);
		back = strtod(buf, NULL);
		if (u != NULL ? to_si(u, back) == si : back == v)
			break;
	}
	int e10 = v != 0 ? (int)floor(log10(fabs(v))) : 0;
	if (e10 >= prec && e10 < 17)
		prec = e10 + 1;
	snprintf(buf, len, "%.*g", prec, v);
	unit_locale_pop(&l);
}

void unit_shortest(double v, char *buf, size_t len)
{
	shortest_back(v, NULL, 0.0, buf, len);
}

int unit_shortest_si(as_quantity q, const char *unit, double si, char *buf,
                     size_t len)
{
	const unit_def *u = is_numeric(q) && unit ? unit_find(q, unit) : NULL;
	double x;

	if (u == NULL || unit_display_exact(q, unit, si, &x) != 0)
		return -1;
	/* x converts back to si, but a shorter text may too: 15 deg and
	 * 14.999999999999998 deg are one angle in rad */
	shortest_back(x, u, si, buf, len);
	return 0;
}

const char *unit_si_name(as_quantity q)
{
	if (!is_numeric(q))
		return NULL;
	for (size_t i = 0; i < N_UNITS; i++)
		if (units[i].q == q && units[i].mul == 1 && units[i].div == 1 &&
		    units[i].offset == 0)
			return units[i].name;
	return NULL;
}

/* The unit part of a value: everything after the number and blanks, with
 * trailing blanks dropped.  Returns -1 when it does not fit. */
static int unit_text(const char *s, char *unit, size_t len)
{
	while (isspace((unsigned char)*s))
		s++;
	size_t n = strlen(s);
	while (n > 0 && isspace((unsigned char)s[n - 1]))
		n--;
	if (n >= len)
		return -1;
	memcpy(unit, s, n);
	unit[n] = '\0';
	return 0;
}

static void wrong_quantity(as_quantity q, const unit_def *other,
                           const char *what, const char *text,
                           char *err, size_t errlen)
{
	char list[160];
	char shown[64];

	list_commas(q, list, sizeof list);
	unit_text(text, shown, sizeof shown);
	if (what)
		snprintf(err, errlen, "%s is %s %s; %s is %s %s: use %s", shown,
		         qtys[other->q].article, qtys[other->q].name, what,
		         qtys[q].article, qtys[q].name, list);
	else
		snprintf(err, errlen, "%s is %s %s, not %s %s: use %s", shown,
		         qtys[other->q].article, qtys[other->q].name,
		         qtys[q].article, qtys[q].name, list);
}

int unit_parse_named(as_quantity q, const char *default_unit,
                     const char *what, const char *text,
                     double *si, char *err, size_t errlen)
{
	char list[160], unit[48];
	const char *pre = what ? what : "";
	const char *sep = what ? ": " : "";
	double x;

	if (!is_numeric(q)) {
		snprintf(err, errlen, "%s%sa %s takes no number", pre, sep,
		         as_quantity_name(q));
		return -1;
	}
	list_commas(q, list, sizeof list);
	const char *s = text ? text : "";
	while (isspace((unsigned char)*s))
		s++;
	if (*s == '\0') {
		snprintf(err, errlen, "%s%sempty value; give a number with an "
		         "optional unit: %s", pre, sep, list);
		return -1;
	}
	size_t n = unit_scan_number(s, &x);
	if (n == 0) {
		snprintf(err, errlen, "%s%s'%s' is not a number; give a number "
		         "with an optional unit: %s", pre, sep, s, list);
		return -1;
	}
	if (unit_text(s + n, unit, sizeof unit) < 0) {
		snprintf(err, errlen, "%s%sjunk after the number in '%s'; "
		         "use a unit: %s", pre, sep, s, list);
		return -1;
	}
	const unit_def *u = unit_find(q, unit[0] ? unit : default_unit);
	if (!u && unit[0] == '\0' && q == AS_QTY_NONE)
		u = unit_find(q, "-");
	if (!u) {
		const unit_def *other = unit[0] ? unit_find_any(unit) : NULL;
		if (other)
			wrong_quantity(q, other, what, s, err, errlen);
		else if (unit[0])
			snprintf(err, errlen, "%s%sunknown unit '%s' in '%s'; "
			         "use %s", pre, sep, unit, s, list);
		else
			snprintf(err, errlen, "%s%sno display unit '%s' for %s",
			         pre, sep, default_unit ? default_unit : "",
			         as_quantity_name(q));
		return -1;
	}
	if (q == AS_QTY_COUNT && x != floor(x)) {
		snprintf(err, errlen, "%s%s'%s' is not a whole number", pre, sep, s);
		return -1;
	}
	double v = to_si(u, x);
	if (!isfinite(v)) {
		snprintf(err, errlen, "%s%s'%s' is too large", pre, sep, s);
		return -1;
	}
	*si = v;
	return 0;
}

int as_unit_parse(as_quantity q, const char *default_unit, const char *text,
                  double *si, char *err, size_t errlen)
{
	return unit_parse_named(q, default_unit, NULL, text, si, err, errlen);
}

int as_unit_from_si(as_quantity q, const char *unit, double si, double *out)
{
	const unit_def *u = is_numeric(q) && unit ? unit_find(q, unit) : NULL;

	if (!u)
		return -1;
	*out = (si - u->offset) * u->div / u->mul;
	return 0;
}

const char *as_unit_list(as_quantity q)
{
	if (q < AS_QTY_NONE || q >= AS_QTY_COUNT_)
		return "";
	return qtys[q].list;
}

const char *as_quantity_name(as_quantity q)
{
	if (q < AS_QTY_NONE || q >= AS_QTY_COUNT_)
		return "unknown quantity";
	return qtys[q].name;
}

/* Division and multiplication each round, so (si -> display -> si) can miss
 * by an ulp; the neighbours of the first guess usually hit it exactly. */
int unit_display_exact(as_quantity q, const char *unit, double si, double *out)
{
	const unit_def *u = is_numeric(q) && unit ? unit_find(q, unit) : NULL;

	if (!u)
		return -1;
	double z = (si - u->offset) * u->div / u->mul;
	if (!isfinite(z))
		return -1;
	double up = z, down = z;
	for (int i = 0; i < 8; i++) {
		if (to_si(u, up) == si) {
			*out = up;
			return 0;
		}
		if (to_si(u, down) == si) {
			*out = down;
			return 0;
		}
		up = nextafter(up, INFINITY);
		down = nextafter(down, -INFINITY);
	}
	return -1;
}
