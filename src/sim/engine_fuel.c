/*
 * engine_fuel.c - what the engine's fuel (engine.fuel) allows the front
 * ends to ask of it: a diesel has no gas in its exhaust manifold and
 * nothing to purge, so a rule about the manifold's gas or the purge (an
 * exercise's gas limit, its gas abort, its penalty for a start without
 * the purge) cannot apply to it.  Decided here, once, so every front end
 * refuses the same rule with the same words.
 */
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"

#include <stdio.h>

int
as_scenario_has_gas(const as_scenario *sc)
{
	return sc->p.engine_fuel != AS_ENGINE_DIESEL;
}

int
as_scenario_purges(const as_scenario *sc)
{
	return sc->p.engine_fuel == AS_ENGINE_GAS;
}

int
as_scenario_gas_rule(const as_scenario *sc, const char *what, char *err,
                     size_t errlen)
{
	if (as_scenario_has_gas(sc))
		return 0;
	snprintf(err, errlen, "%s: %s is a diesel engine (engine.fuel diesel): "
	         "it has no gas in its exhaust manifold and no purge before "
	         "its fuel, so the rule cannot apply", what, sc->name);
	return -1;
}
