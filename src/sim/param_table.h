/*
 * param_table.h - reading and writing as_params fields through the table.
 */
#ifndef AS_SIM_PARAM_TABLE_H
#define AS_SIM_PARAM_TABLE_H

#include <stddef.h>
#include "airstart/params.h"
#include "model/params.h"

/* Every field at its table default (the nominal C26:33L9 values). */
void params_defaults(as_params *p);

/* SI value of a numeric field (COUNT and CHOICE fields as their int). */
double param_get(const as_params *p, const as_param_info *pi);
/* Store an SI value after the range check; -1 with message when out of
 * range (the message names the range in the display unit). */
int param_set(as_params *p, const as_param_info *pi, double si,
              char *err, size_t errlen);
/* Parse text (with unit / choice name / path) and store it. */
int param_set_text(as_params *p, const as_param_info *pi, const char *text,
                   char *err, size_t errlen);
/* Format the value in its display unit with the unit, as the shortest
 * text that reads back as the same double: "24.9 bar". */
void param_format(const as_params *p, const as_param_info *pi,
                  char *buf, size_t len);
/* Format an SI number of pi's quantity in pi's display unit, no unit. */
void param_format_si(const as_param_info *pi, double si, char *buf, size_t len);
/* The same for people (show, the man page): six significant digits, whole
 * numbers in full, so 8.38 rad/s is "80.0231 rpm", not "80.02310538660498". */
void param_show(const as_params *p, const as_param_info *pi, char *buf,
                size_t len);
void param_show_si(const as_param_info *pi, double si, char *buf, size_t len);

/* Text of the SI value si that param_set_text reads back as exactly si:
 * the display unit's number when one converts back exactly ("499.3"),
 * else the SI number with its unit ("2490001.123 Pa").  -1 for CHOICE and
 * FILE parameters, which have no number. */
int param_format_exact(const as_param_info *pi, double si, char *buf,
                       size_t len);

#endif
