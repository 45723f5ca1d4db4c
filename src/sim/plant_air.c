/*
 * plant_air.c - the plant's own air between two synchronisation
 * intervals: the compressors' pressure switches and their air, and the
 * receivers after the engines' draws (expansion of the air left, the
 * compressors' air at the room's temperature, the room's heat).
 */
#include "sim/plant_impl.h"

#include <math.h>

/* The compressors' switches (the lowest receiver each charges against
 * its cut-in and cut-out) and their air into the receivers over dt. */
void
plant_compressors(as_plant *p, double dt, double *in)
{
	const as_plant_desc *d = p->d;

	for (int r = 0; r < d->nr; r++)
		in[r] = 0.0;
	for (int c = 0; c < d->nc; c++) {
		const as_plant_compressor *cp = &d->cmp[c];
		double q = cp->rate * p->rho_atm * dt, vol = 0.0;
		/* a failed compressor charges nothing, and none charges an
		 * isolated receiver (plant_faults.c) */
		unsigned charges = plant_faults_charges(p, c);
		int low = 0, all_full = 1;

		if (charges == 0) {
			p->comp_on[c] = 0;
			continue;
		}
		for (int r = 0; r < d->nr; r++) {
			double pg;
			if (!(charges & (1u << r)))
				continue;
			as_plant_receiver_state(p, r, &pg, NULL, NULL);
			if (pg < cp->cut_in)
				low = 1;
			if (pg >= cp->cut_out)
				p->comp_full[c] |= 1u << r;
			else if (pg < cp->cut_in)
				p->comp_full[c] &= ~(1u << r);
			if (!(p->comp_full[c] & (1u << r)))
				all_full = 0;
		}
		if (low)
			p->comp_on[c] = 1;
		if (all_full)
			p->comp_on[c] = 0;
		if (!p->comp_on[c])
			continue;
		for (int r = 0; r < d->nr; r++)
			if ((charges & (1u << r)) && !(p->comp_full[c] & (1u << r)))
				vol += d->rcv[r].volume;
		for (int r = 0; r < d->nr; r++)
			if ((charges & (1u << r)) && !(p->comp_full[c] & (1u << r)))
				in[r] += q * d->rcv[r].volume / vol;
	}
}

/* The receivers after the interval: draws out, compressors in, the
 * room's heat. */
void
plant_receivers_step(as_plant *p, const double *out, const double *in, double dt)
{
	for (int r = 0; r < p->d->nr; r++) {
		plant_recv *rv = &p->r[r];
		double room = p->d->rcv[r].temperature;
		double tau = 90.0 * cbrt(p->d->rcv[r].volume / 0.5);
		double m1 = rv->m - out[r];

		if (out[r] != 0.0 && m1 > 0.0)
			rv->temp *= pow(m1 / rv->m, p->kappa - 1.0);
		if (in[r] > 0.0)
			rv->temp = (m1 * rv->temp + in[r] * room) / (m1 + in[r]);
		rv->m = m1 + in[r];
		rv->temp = room + (rv->temp - room) * exp(-dt / tau);
	}
}
