/*
 * plant_seam.c - the plant's seam into an engine: the engine's bottle
 * set as the boundary the plant's receivers make, and read back.
 *
 * An engine in a plant of more than one has one receiver of its own
 * (tank.count 1) and no compressor: its bottle stands for the receivers
 * it draws on, reset from them at the start of every synchronisation
 * interval.  The engine's own air books open again at the first step of
 * every run (invariants.c), so a boundary set between two runs is within
 * them; the derivative is recomputed from the new state, as after any
 * command that changes it.
 */
#include "sim/plant_impl.h"

#include "sim/engine_impl.h"

void
plant_seam_boundary(as_sim *s, double mass, double temp, double vol,
                    double rate)
{
	s->y[Y_MASS] = mass;
	s->y[Y_TEMP] = temp;
	s->p.tank_volume = vol;
	s->ext_rate = rate;
	s->kept.valid = 0;   /* the last step's air is not this bottle's */
	sim_refresh(s);
}

double
plant_seam_mass(const as_sim *s)
{
	return s->y[Y_MASS];
}

double
plant_seam_air(const as_sim *s)
{
	return s->y[Y_AIR];
}

double
plant_seam_time(const as_sim *s)
{
	return s->t;
}

void
plant_seam_air_consts(const as_sim *s, double *r_gas, double *kappa,
                      double *p_atm, double *rho_atm)
{
	*r_gas = s->p.gas_constant;
	*kappa = s->p.kappa;
	*p_atm = s->p.p_atm_abs;
	*rho_atm = s->p.density_atm;
}

int
plant_seam_probe(const as_sim *s, double t, double *mass, double *air)
{
	return sim_probe(s, t, mass, air);
}

as_status
plant_seam_run_past(as_sim *s, double t, double land, char *err,
                    size_t errlen)
{
	return sim_run_past(s, t, land, err, errlen);
}

int
plant_seam_free_running(const as_sim *s)
{
	return s->seq.pressed && !s->seq.ended && !s->seq.blow;
}

double
plant_seam_rate(const as_sim *s)
{
	return s->ext_rate;
}
