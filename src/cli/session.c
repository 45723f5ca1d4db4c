/*
 * session.c - copying and freeing the session value.
 */
#include "cli/session.h"

#include <string.h>

#include "airstart/plant.h"
#include "cli/runs.h"

void
session_free(cmd_session *s)
{
	if (s == NULL)
		return;
	as_sim_free(s->sim);
	as_scenario_free(s->sc);
	as_scenario_free(s->loaded);
	runs_free(s->runs);
	as_plant_free(s->plant);
	memset(s, 0, sizeof *s);
}

int
session_dup(const cmd_session *in, cmd_session *out)
{
	/* the whole value first, so that a plain field added later is
	 * carried without a word here; then each owned pointer its own */
	*out = *in;
	out->sc = in->sc != NULL ? as_scenario_dup(in->sc) : NULL;
	out->loaded = in->loaded != NULL ? as_scenario_dup(in->loaded) : NULL;
	out->sim = in->sim != NULL ? as_sim_dup(in->sim) : NULL;
	out->runs = in->runs != NULL ? runs_dup(in->runs) : NULL;
	out->plant = in->plant != NULL ? as_plant_dup(in->plant) : NULL;
	if ((in->sc != NULL && out->sc == NULL) ||
	    (in->loaded != NULL && out->loaded == NULL) ||
	    (in->sim != NULL && out->sim == NULL) ||
	    (in->runs != NULL && out->runs == NULL) ||
	    (in->plant != NULL && out->plant == NULL)) {
		session_free(out);
		return -1;
	}
	return 0;
}
