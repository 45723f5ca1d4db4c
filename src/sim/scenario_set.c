/*
 * scenario_set.c - reading and changing one parameter of a loaded
 * scenario by name, and copying scenarios.
 *
 * A set works on a copy of the parameters (and of the catalogue when
 * starter.catalogue changes) and stores it only when everything succeeded,
 * so a bad value leaves the scenario as it was.
 */
#include "airstart/scenario.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "control/modes.h"
#include "sim/param_check.h"
#include "sim/param_table.h"
#include "sim/scenario_files.h"
#include "sim/scenario_impl.h"

static int set_catalogue(as_scenario *sc, as_params *np, char *err,
                         size_t errlen)
{
	char where[AS_PATH_MAX], msg[700];
	as_catalogue *cat = malloc(sizeof *cat);

	if (!cat) {
		snprintf(err, errlen, "starter.catalogue: out of memory");
		return -1;
	}
	int rc = sc_catalogue_load(sc->dir, 0, np->catalogue, cat, where, msg,
	                           sizeof msg);
	if (rc == -1)
		snprintf(err, errlen, "starter.catalogue: %s", msg);
	else if (rc < 0)
		snprintf(err, errlen, "%s", msg);
	else {
		sc->cat = *cat;
		memcpy(sc->catalogue_path, where, sizeof where);
	}
	free(cat);
	return rc < 0 ? -1 : 0;
}

as_scenario *as_scenario_dup(const as_scenario *sc)
{
	as_scenario *d = sc ? malloc(sizeof *d) : NULL;

	if (d)
		*d = *sc;
	return d;
}

void as_scenario_free(as_scenario *sc)
{
	free(sc);
}

int as_scenario_set(as_scenario *sc, const char *name, const char *value,
                    char *err, size_t errlen)
{
	return scenario_set_text(sc, name, value, 1, err, errlen);
}

int scenario_set_text(as_scenario *sc, const char *name, const char *value,
                      int check, char *err, size_t errlen)
{
	const as_param_info *pi = as_param_find(name);
	const as_param_info *names[PARAM_CHECK_NAMES + 1];
	as_params np;

	if (!pi) {
		snprintf(err, errlen, "unknown parameter '%s'; did you mean '%s'?",
		         name ? name : "", as_param_suggest(name));
		return -1;
	}
	np = sc->p;
	if (param_set_text(&np, pi, value, err, errlen) < 0)
		return -1;
	/* the whole scenario after the change: what start would refuse */
	if (check && params_check(&np, names, err, errlen) < 0)
		return -1;
	if (pi->qty == AS_QTY_FILE && set_catalogue(sc, &np, err, errlen) < 0)
		return -1;
	sc->p = np;
	return 0;
}

int as_scenario_format(const as_scenario *sc, const char *name,
                       char *buf, size_t len)
{
	const as_param_info *pi = as_param_find(name);

	if (!pi)
		return -1;
	param_format(&sc->p, pi, buf, len);
	return 0;
}

int as_scenario_show(const as_scenario *sc, const char *name,
                     char *buf, size_t len)
{
	const as_param_info *pi = as_param_find(name);

	if (!pi)
		return -1;
	param_show(&sc->p, pi, buf, len);
	return 0;
}

int as_scenario_changed(const as_scenario *sc, const char *name)
{
	const as_param_info *pi = as_param_find(name);

	if (!pi)
		return 0;
	if (pi->qty == AS_QTY_FILE)
		return strcmp(sc->p.catalogue, pi->def_text) != 0;
	return param_get(&sc->p, pi) != pi->def;
}

static int
same_param(const as_scenario *a, const as_scenario *b,
           const as_param_info *pi)
{
	if (!pi)
		return 0;
	if (pi->qty == AS_QTY_FILE)
		return strcmp(a->p.catalogue, b->p.catalogue) == 0;
	return param_get(&a->p, pi) == param_get(&b->p, pi);
}

int as_scenario_same_at(const as_scenario *a, const as_scenario *b, int i)
{
	return i >= 0 && i < as_param_count() && same_param(a, b, as_param_at(i));
}

const char *as_scenario_name(const as_scenario *sc)
{
	return sc->name;
}

/* Asked of the one table of modes (src/control/modes.c), so no view keeps
 * its own list of which modes hold a set point. */
int as_scenario_has_setpoint(const as_scenario *sc)
{
	return (mode_flags(sc->p.control_mode) & AS_MODEF_REGULATED) != 0;
}
