/*
 * scenario_impl.h - the body of as_scenario, shared by the scenario loader
 * and the simulation engine (which copies the parameters and catalogue out
 * of it at as_sim_new).
 */
#ifndef AS_SIM_SCENARIO_IMPL_H
#define AS_SIM_SCENARIO_IMPL_H

#include "airstart/scenario.h"
#include "airstart/sim.h"
#include "model/params.h"
#include "model/catalogue.h"

struct as_scenario {
	as_params p;                    /* every parameter, SI */
	as_catalogue cat;               /* loaded from p.catalogue */
	char name[64];                  /* short name, e.g. "c26-33l9" */
	char dir[AS_PATH_MAX];          /* folder relative names resolve in;
	                                   "" for the compiled-in scenario */
	char catalogue_path[AS_PATH_MAX]; /* where cat came from, or
	                                   "built-in:NAME" */
	/* the prepared faults, in id order (scenario_faults.c) */
	int nfaults;
	int next_fault_id;              /* 0 reads as 1 */
	int fault_id[AS_MAX_FAULTS];
	as_fault faults[AS_MAX_FAULTS];
	/* as_scenario_least_start's answer and the parameters it is for
	 * (least_start.c): valid while p matches least_for but for the bottle
	 * pressure, so no setter has to remember to clear it */
	int least_known;
	double least_pa;                /* Pa gauge; INFINITY: none starts */
	as_params least_for;
};

/* as_scenario_set, with the checks between parameters (param_check.h)
 * left to the caller when check is 0: a sweep row sets several parameters
 * that may fit together only once all are set, then checks the whole. */
int scenario_set_text(as_scenario *sc, const char *name, const char *value,
                      int check, char *err, size_t errlen);

/* least_start.c: the cached least starting pressure for sc's present
 * parameters, or NAN when it has not been computed for them. */
double sc_least_start_cached(const as_scenario *sc);

/* One whole start from pa (Pa gauge) on a private copy of base, the
 * compressor off, the prepared faults in or out: 1 success, 0 not, -1 an
 * error (in err).  *end_pa (may be NULL) gets the bottle pressure at the
 * end (least_start.c; the least starting pressure's probes and the starts
 * remaining use it). */
int sc_trial_start(const as_scenario *base, double pa, int with_faults,
                   double *end_pa, char *err, size_t errlen);

/* Multiply the starter catalogue's torque (flow 0) or air-flow table
 * (flow 1) by f and forget the cached least starting pressure
 * (cat_scale.c). */
void sc_scale_catalogue(as_scenario *sc, int flow, double f);

#endif
