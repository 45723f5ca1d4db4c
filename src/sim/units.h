/*
 * units.h - unit conversion internals shared by the parameter table and the
 * catalogue reader, so that a default written in the table, a value read
 * from a file and a value written back all go through the same arithmetic
 * and agree bit for bit.
 *
 * A unit converts as  si = x * mul / div + offset  (offset only for degC);
 * keeping exact divisors (1000 for mm, 100 for %) as divisions makes
 * "36 mm" give the same double as the literal 0.036.
 */
#ifndef AS_SIM_UNITS_H
#define AS_SIM_UNITS_H

#include <locale.h>
#include <stddef.h>
#include "airstart/params.h"
#include "airstart/physics.h"

/* The factors the parameter table writes its defaults with. */
#define U_DEG(x)  ((x) * AS_PI / 180.0)
#define U_RPM(x)  ((x) * (2.0 * AS_PI) / 60.0)
#define U_BAR(x)  ((x) * 1e5 / 1.0)
#define U_MM(x)   ((x) * 1.0 / 1000.0)
#define U_PCT(x)  ((x) * 1.0 / 100.0)
#define U_MJKG(x) ((x) * 1e6 / 1.0)

/* Like as_unit_parse, but when `what' (a parameter name) is not NULL the
 * message names it: "30 bar is a pressure; tank.volume is a volume: use m3,
 * l, L, dm3".  Returns 0, or -1 with the message; *si untouched on failure. */
int unit_parse_named(as_quantity q, const char *default_unit,
                     const char *what, const char *text,
                     double *si, char *err, size_t errlen);

/* Strict decimal number: [+-]digits[.digits][e[+-]digits], no hex, inf or
 * nan.  Returns the number of characters used (0: not a number) and stores
 * the value, which is finite. */
size_t unit_scan_number(const char *s, double *v);

/* The SI unit's name for q ("Pa", "m3", "rad/s", "-"), NULL for CHOICE and
 * FILE. */
const char *unit_si_name(as_quantity q);

/* A value in `unit' that converts back to exactly si (0), or -1 when the
 * unit is not q's or no such double exists (then write si in SI). */
int unit_display_exact(as_quantity q, const char *unit, double si,
                       double *out);

/* Shortest decimal text (at most 17 digits, C locale) that strtod reads
 * back as exactly v. */
void unit_shortest(double v, char *buf, size_t len);

/* The shortest text of si in `unit' that converts back to exactly si
 * (0), or -1 as unit_display_exact. */
int unit_shortest_si(as_quantity q, const char *unit, double si, char *buf,
                     size_t len);

/* Numbers in files and messages are never localized, whatever locale the
 * front end set: code between push and pop formats and reads in the C
 * locale (this thread only; nesting is fine). */
typedef struct unit_locale {
	locale_t c, old;
} unit_locale;
void unit_locale_push(unit_locale *l);
void unit_locale_pop(unit_locale *l);

#endif
