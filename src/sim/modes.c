/*
 * modes.c - what a control mode is, asked of the engine library so that
 * no view keeps its own list of mode names: whether the mode puts a
 * pressure-control valve with a set point between the receiver and the
 * starter (every mode but onoff, which has the release valve alone).
 */
#include "airstart/sim.h"

#include "sim/scenario_impl.h"

int
as_scenario_has_setpoint(const as_scenario *sc)
{
	return sc->p.control_mode != AS_MODE_ONOFF;
}
