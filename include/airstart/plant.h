/*
 * plant.h - a ship's starting-air plant: several engines, each an engine
 * of its own scenario, on shared receivers charged by compressors, the
 * manifold saying which engine draws on which receivers.
 *
 * Two values: the plant description (as_plant_desc: what a plant file
 * says, loaded, saved, copied) and the plant simulation (as_plant: every
 * engine's as_sim and the shared receivers, advanced on one clock).
 * Every function that can fail returns NULL or -1 and writes one message
 * to err ("FILE:LINE: what is wrong; what is allowed"), and changes
 * nothing.  Nothing here prints, exits or keeps global state.
 */
#ifndef AIRSTART_PLANT_H
#define AIRSTART_PLANT_H

#include <stddef.h>
#include "airstart/scenario.h"
#include "airstart/sim.h"

/* What an engine is for: the class rules ask a different number of
 * consecutive starts of each (rules.h takes this enum). */
typedef enum as_plant_role {
	AS_ROLE_GENSET = 0,        /* a generator set */
	AS_ROLE_PROP_REVERSIBLE,   /* a reversible propulsion engine */
	AS_ROLE_PROP_CLUTCHED,     /* a non-reversible propulsion engine,
	                              started clutched out */
	AS_ROLE_EMERGENCY,         /* the emergency generator */
	AS_ROLE_COUNT
} as_plant_role;

/* "genset", "prop-reversible", "prop-clutched", "emergency"; NULL out of
 * range. */
const char *as_plant_role_name(as_plant_role r);
/* The role named (one of the names above), or -1. */
int as_plant_role_parse(const char *name);

#define AS_PLANT_MAX_ENGINES 16
#define AS_PLANT_MAX_RECEIVERS 8
#define AS_PLANT_MAX_COMPRESSORS 8
#define AS_PLANT_NAME_MAX 16

typedef struct as_plant_desc as_plant_desc;

#endif
