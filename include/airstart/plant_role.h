/*
 * plant_role.h - what an engine of a starting-air plant is for: the role
 * the class rules count its starts by (rules.h) and the plant file names
 * (plant.h).  One small header so that both include the one enum.
 */
#ifndef AIRSTART_PLANT_ROLE_H
#define AIRSTART_PLANT_ROLE_H

typedef enum as_plant_role {
	AS_ROLE_GENSET = 0,         /* generator set (auxiliary engine) */
	AS_ROLE_PROP_REVERSIBLE,    /* propulsion, reversible (direct drive) */
	AS_ROLE_PROP_CLUTCHED,      /* propulsion, non-reversible, started
	                               declutched or on a CP propeller */
	AS_ROLE_EMERGENCY,          /* emergency generator set, own air */
	AS_ROLE_COUNT
} as_plant_role;

#endif
