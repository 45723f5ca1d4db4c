/*
 * cat_scale.c - the starter catalogue scaled in a copy of a scenario: its
 * torque or its air-flow table multiplied by one factor, the way the
 * sensitivity study and the ensembles doubt the catalogue (thesis 5.2.2:
 * each real starter differs from the maker's test-bed figures).
 */
#include "sim/scenario_impl.h"

void
sc_scale_catalogue(as_scenario *sc, int flow, double f)
{
	as_catalogue *c = &sc->cat;
	double *tab = flow ? c->flow : c->torque;

	for (int i = 0; i < c->n_speed * c->n_pressure; i++)
		tab[i] *= f;
	cat_prepare(c);
	/* the least starting pressure is of the catalogue too, which its
	 * cache does not compare */
	sc->least_known = 0;
}
