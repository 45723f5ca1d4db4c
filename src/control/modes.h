/*
 * modes.h - the control modes (control.mode) and what each is, in one
 * table (modes.c): its name and whether a pressure-control valve stands
 * before the starter, whether a controller samples the speed, whether it
 * asks a torque of the allocation, whether it integrates.  Everything that
 * must tell the modes apart by such a property (the controller hook, the
 * fault notes, `help inject', the panel's estimate) asks the table.
 */
#ifndef AS_CONTROL_MODES_H
#define AS_CONTROL_MODES_H

#include "airstart/params.h"
#include "model/params.h"

/* control.mode's choices in enum as_control_mode's order, NULL-ended:
 * the parameter table's list. */
extern const char *const mode_names[AS_MODE_COUNT + 1];

/* The AS_MODEF_* properties of mode (enum as_control_mode); 0 when out of
 * range. */
unsigned mode_flags(int mode);

#endif
