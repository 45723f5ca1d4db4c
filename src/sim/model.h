/*
 * model.h - the immutable part of a simulation: what is derived from the
 * scenario once, at as_sim_new, and never changes after (the starter
 * catalogue, the engine's tables, the pipe's constants).  It is 120 KB of
 * the simulation's 147 KB, so every copy of a simulation (as_sim_dup, a
 * snapshot, a backtrack point, the runs of a compare or a sweep) points at
 * one model and copies only the state.
 *
 * Shared by reference counting with C11 atomics: a sweep's threads each
 * build their own simulations today, but a copy taken in one thread and
 * freed in another (a worker handing a result back) must not race on the
 * count, and an atomic add is a few nanoseconds against a copy's
 * microseconds.  A longer-lived owner (the scenario) was the other
 * choice: it would tie every simulation's lifetime to a scenario that
 * `set', `load' and `restore' replace, so each of them would have to
 * know which simulations still point into it.
 *
 * No field of a model is written after sim_model_new returns: a field
 * that changes while a simulation runs belongs in as_sim (engine_impl.h).
 */
#ifndef AS_SIM_MODEL_H
#define AS_SIM_MODEL_H

#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "model/params.h"
#include "model/catalogue.h"
#include "model/cylinder.h"
#include "model/air.h"

typedef struct sim_model {
	atomic_int refs;     /* simulations pointing here */
	uint64_t sum;        /* FNV-1a of everything below (sim_model_sum) */
	/* what it was built from: the scenario's parameters as as_sim_new
	 * got them (before it derives control.ripple and the low set point,
	 * which are state), so a snapshot file can rebuild it */
	as_params p;
	/* what was built: a new table goes here, filled in sim_model_new */
	as_catalogue cat;    /* the scenario's, prepared, unused cells 0 */
	engine_model em;
	air_consts air_k;
} sim_model;

/* A model with one reference built from p and cat; NULL out of memory. */
sim_model *sim_model_new(const as_params *p, const as_catalogue *cat);
/* One more reference to m (returned); drop one, freeing at the last. */
sim_model *sim_model_ref(sim_model *m);
void sim_model_unref(sim_model *m);
/* The checksum of m's content (built from and built), as sim_model_new
 * stores it in m->sum: equal sums, equal models on this build. */
uint64_t sim_model_sum(const sim_model *m);
/* 1 when m is what sim_model_new(p, cat) would build. */
int sim_model_is(const sim_model *m, const as_params *p,
                 const as_catalogue *cat);

/* The catalogue's cells in use, packed (the table is sized for 64 x 64
 * nodes and a starter's has a few dozen): its byte count, the bytes into
 * out (cat_pack_size of them), and back; unpack checks sizes and gives 0,
 * or -1 with the reason. */
size_t cat_pack_size(const as_catalogue *c);
void cat_pack(const as_catalogue *c, unsigned char *out);
int cat_unpack(const unsigned char *in, size_t len, as_catalogue *c,
               char *err, size_t errlen);

/* 1 when a and b have the same nodes and values (torque, flow); their
 * prepared cells may differ, a function of those. */
int cat_same_data(const as_catalogue *a, const as_catalogue *b);

/* FNV-1a over n bytes, continuing from h (start with FNV_START). */
#define FNV_START 1469598103934665603ull
uint64_t fnv1a_more(uint64_t h, const void *p, size_t n);

#endif
