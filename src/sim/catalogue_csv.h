/*
 * catalogue_csv.h - reading the starter catalogue from CSV text.
 */
#ifndef AS_SIM_CATALOGUE_CSV_H
#define AS_SIM_CATALOGUE_CSV_H

#include <stddef.h>
#include "model/catalogue.h"

/* The header line every catalogue file starts with (after comments). */
#define CAT_CSV_HEADER "speed_rpm,pressure_bar,torque_Nm,air_flow_kg_s"

/* Parse the whole text of a catalogue CSV (fname only names it in
 * messages) into *c, in SI: speed rad/s engine side, pressure Pa gauge,
 * torque N m, flow kg/s; then cat_validate.  The rows form a full grid:
 * grouped by ascending pressure, the same ascending speeds in every group,
 * 2 .. AS_CAT_MAX_NODES of each.  Returns 0, or -1 with "FILE:LINE: what is
 * wrong; what is allowed" in err and *c unchanged. */
int cat_csv_parse(const char *text, const char *fname, as_catalogue *c,
                  char *err, size_t errlen);

#endif
