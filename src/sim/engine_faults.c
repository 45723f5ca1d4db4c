/*
 * engine_faults.c - the engine's side of the fault table: the public
 * calls that add and clear faults, and the firing the stepper asks for
 * between steps.  The table (faults.c) reports what changed; only here
 * are its events logged and the derivative refreshed, after the table is
 * through, so a fault's event never reaches the table while it loops.
 */
#include "sim/engine_impl.h"

#include <stdio.h>

/* Log what the table reported, in its order, and refresh the derivative
 * when the effects changed. */
static void
apply_report(as_sim *s, const fault_report *rep, int changed)
{
	for (int i = 0; i < rep->n; i++)
		sim_log(s, rep->note[i].kind, "%s", rep->note[i].text);
	if (changed)
		sim_refresh(s);
}

int
sim_faults_fire(as_sim *s)
{
	fault_report rep;
	int changed;

	rep.n = 0;
	rep.changed = 0;
	changed = faults_fire(s, &rep);
	apply_report(s, &rep, changed);
	return changed;
}

int
as_sim_fault_add_id(as_sim *s, int id, const as_fault *f, char *err,
                    size_t errlen)
{
	if (faults_insert(s, id, f, err, errlen) < 0)
		return -1;
	sim_faults_fire(s);   /* one due now applies now */
	s->faults.dirty = 1;
	if (sim_drain(s, err, errlen) != 0)
		return -1;
	return id;
}

int
as_sim_fault_add(as_sim *s, const as_fault *f, char *err, size_t errlen)
{
	return as_sim_fault_add_id(s, s->faults.next_id, f, err, errlen);
}

int
as_sim_fault_clear(as_sim *s, int id, char *err, size_t errlen)
{
	fault_report rep;
	int n;

	rep.n = 0;
	rep.changed = 0;
	n = faults_remove(s, id, &rep, err, errlen);
	if (n < 0)
		return -1;
	apply_report(s, &rep, rep.changed);
	if (sim_drain(s, err, errlen) != 0)
		return -1;
	return n;
}
