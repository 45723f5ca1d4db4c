/*
 * scenario_faults.c - the prepared faults a scenario carries: added,
 * cleared and listed here, armed by as_sim_new in every simulation made
 * from the scenario, written by as_scenario_save and read back from a
 * [faults] section by the loader.
 */
#include "airstart/scenario.h"

#include <stdio.h>
#include <string.h>

#include "sim/scenario_impl.h"

/* The longest line the scenario loader reads (inih's 200 with the line's
 * end): a prepared fault is saved as one "ID = WORDS" line, so one that
 * would not load back is refused here rather than at the next load. */
#define SC_LINE_MAX 198

int
as_scenario_fault_add(as_scenario *sc, const as_fault *f, char *err,
                      size_t errlen)
{
	int id = sc->next_fault_id > 0 ? sc->next_fault_id : 1;
	char text[600];
	int len;

	if (as_fault_check(f, sc->p.cylinders, err, errlen) != 0)
		return -1;
	len = snprintf(NULL, 0, "%d = ", id) +
	      as_fault_format(f, text, sizeof text);
	if (len > SC_LINE_MAX) {
		snprintf(err, errlen, "in a scenario file this fault takes %d "
		         "characters, and a line holds %d: shorten its condition "
		         "(fewer parts, shorter numbers)", len, SC_LINE_MAX);
		return -1;
	}
	if (sc->nfaults == AS_MAX_FAULTS) {
		snprintf(err, errlen, "at most %d prepared faults; 'clear' one "
		         "first", AS_MAX_FAULTS);
		return -1;
	}
	/* ids only grow, so appending keeps the list in id order */
	sc->fault_id[sc->nfaults] = id;
	sc->faults[sc->nfaults] = *f;
	sc->nfaults++;
	sc->next_fault_id = id + 1;
	return id;
}

int
as_scenario_fault_clear(as_scenario *sc, int id, char *err, size_t errlen)
{
	int i, j = 0, n = 0;

	for (i = 0; i < sc->nfaults; i++) {
		if (id == -1 || sc->fault_id[i] == id) {
			n++;
			continue;
		}
		sc->fault_id[j] = sc->fault_id[i];
		sc->faults[j] = sc->faults[i];
		j++;
	}
	if (n == 0 && id != -1) {
		snprintf(err, errlen, "no fault #%d; 'faults' lists them", id);
		return -1;
	}
	sc->nfaults = j;
	return n;
}

int
as_scenario_fault_count(const as_scenario *sc)
{
	return sc->nfaults;
}

int
as_scenario_fault_at(const as_scenario *sc, int i, as_fault *f)
{
	if (i < 0 || i >= sc->nfaults)
		return -1;
	if (f != NULL)
		*f = sc->faults[i];
	return sc->fault_id[i];
}

int
as_scenario_faults_line(const as_scenario *sc, char *buf, size_t len)
{
	char what[96];
	size_t used = 0;
	int i, n;

	if (sc->nfaults == 0)
		return snprintf(buf, len, "none");
	if (len > 0)
		buf[0] = '\0';
	for (i = 0; i < sc->nfaults; i++) {
		as_fault_describe(&sc->faults[i], what, sizeof what);
		n = snprintf(buf + (used < len ? used : len),
		             used < len ? len - used : 0, "%s#%d %s",
		             i > 0 ? ", " : "", sc->fault_id[i], what);
		if (n > 0)
			used += (size_t)n;
	}
	return (int)used;
}
