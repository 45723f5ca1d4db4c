/*
 * plant_role.h - what an engine of a starting-air plant is for: the role
 * the class rules count its starts by (rules.h) and the plant file names
 * (plant.h).  One small header so that both include the one enum.
 *
 * plant.h, written at the same time, defines the same enum (the same
 * names and values) without a guard; this one stands aside when plant.h
 * came first (AIRSTART_PLANT_H) or when a header defined it under
 * AS_PLANT_ROLE_DEFINED.  To keep one definition, plant.h includes this
 * header in place of its own enum and the AIRSTART_PLANT_H test below
 * goes (it would then hide the enum from plant.h itself).
 */
#ifndef AIRSTART_PLANT_ROLE_H
#define AIRSTART_PLANT_ROLE_H

#if !defined(AS_PLANT_ROLE_DEFINED) && !defined(AIRSTART_PLANT_H)
#define AS_PLANT_ROLE_DEFINED
typedef enum as_plant_role {
	AS_ROLE_GENSET = 0,         /* generator set (auxiliary engine) */
	AS_ROLE_PROP_REVERSIBLE,    /* propulsion, reversible (direct drive) */
	AS_ROLE_PROP_CLUTCHED,      /* propulsion, non-reversible, started
	                               declutched or on a CP propeller */
	AS_ROLE_EMERGENCY,          /* emergency generator set, own air */
	AS_ROLE_COUNT
} as_plant_role;
#endif

#endif
