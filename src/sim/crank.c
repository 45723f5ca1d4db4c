/*
 * crank.c - crank-angle events: valve closing and opening, start and end of
 * heat release, for every cylinder, in the order the shaft meets them.
 *
 * Each cylinder's events sit at fixed angles of its own cycle; in
 * cylinder-1 angles they form one sorted list per 4 pi, walked forward as
 * the shaft turns.  A shaft turning backwards (a rock-back against a
 * compression before it stops) does not walk the list: the valve states are
 * re-derived from the valve timing when it comes to rest (crank_events_seek).
 *
 * The events change only the crank's own state (cylinders, the manifold's
 * gas, the cursor): what the rest of the engine must hear (the sequence,
 * the alarms, the log) is returned as CRANK_FX_* bits and carried out by
 * the engine (sim_crank_fire), never from here.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdlib.h>

#include "model/exhaust.h"

#define CYCLE (4.0 * M_PI)

static int
by_angle(const void *a, const void *b)
{
	const crank_event *x = a, *y = b;

	if (x->angle != y->angle)
		return x->angle < y->angle ? -1 : 1;
	return x->cyl != y->cyl ? x->cyl - y->cyl : x->kind - y->kind;
}

static double
wrap(double a)
{
	double w = fmod(a, CYCLE);

	return w < 0.0 ? w + CYCLE : w;
}

void
crank_events_init(as_sim *s)
{
	const engine_model *em = &s->model->em;
	double at[4];

	at[CK_IVC] = em->ivc;
	at[CK_EVO] = em->evo;
	at[CK_COMB_START] = em->comb_start;
	at[CK_COMB_END] = em->comb_start + em->comb_dur;
	s->n_crank = 0;
	for (int i = 0; i < em->n; i++) {
		for (int k = 0; k < 4; k++) {
			crank_event *ce = &s->crank[s->n_crank++];
			ce->angle = wrap(at[k] - em->offset[i]);
			ce->cyl = i;
			ce->kind = k;
		}
	}
	qsort(s->crank, s->n_crank, sizeof s->crank[0], by_angle);
}

/* Valve states from the timing at angle phi; a cylinder found newly shut
 * holds atmospheric air at its present volume. */
static void
resync_valves(as_sim *s, double phi)
{
	for (int i = 0; i < s->model->em.n; i++) {
		double th = cyl_phase(&s->model->em, i, phi);
		int closed = cyl_is_closed(&s->model->em, th);

		if (closed && !s->cyl[i].closed)
			s->y[Y_E0 + i] = cyl_charge_invariant(&s->model->em, th);
		if (!closed)
			s->cyl[i].burning = 0;
		s->cyl[i].closed = closed;
	}
}

/* Whether an event would change anything as the cylinders stand now: a
 * burn cannot start in a charge without gas, nor end where none burns,
 * and an exhaust valve cannot open an open cylinder.  Only the crank's
 * own events change these states, and every cylinder closes (an event
 * that always acts) before its burn, so an idle event stays idle until the
 * shaft reaches it.  Each event is a located root (a step taken again to
 * it): passing over the idle ones halves the roots while no gas flows. */
static int
crank_event_acts(const as_sim *s, const crank_event *ce)
{
	const cyl_state *c = &s->cyl[ce->cyl];

	switch (ce->kind) {
	case CK_COMB_START:
		return c->closed && c->fuel > 0.0;
	case CK_COMB_END:
		return c->burning;
	case CK_EVO:
		return c->closed;
	default:
		return 1;
	}
}

static void
cursor_advance(as_sim *s)
{
	if (++s->crank_next == s->n_crank) {
		s->crank_next = 0;
		s->crank_base += CYCLE;
	}
}

/* The cursor on to the next event that acts (an intake closing always
 * does, so this ends within one cycle). */
static void
cursor_skip_idle(as_sim *s)
{
	for (int k = 0; k < s->n_crank &&
	     !crank_event_acts(s, &s->crank[s->crank_next]); k++)
		cursor_advance(s);
}

void
crank_events_seek(as_sim *s, double phi)
{
	double base = floor(phi / CYCLE) * CYCLE;
	int k = 0;

	resync_valves(s, phi);
	while (k < s->n_crank && base + s->crank[k].angle <= phi)
		k++;
	if (k == s->n_crank) {
		k = 0;
		base += CYCLE;
	}
	s->crank_next = k;
	s->crank_base = base;
	cursor_skip_idle(s);
}

double
crank_next_angle(const as_sim *s)
{
	return s->crank_base + s->crank[s->crank_next].angle;
}

/*
 * The speed sampled stroboscopically, at every intake-valve closing: one
 * comes every 4 pi / n of crank angle, at the same phase of the piston-
 * torque ripple, so the ripple drops out and what is left is the trend.
 * From the first combustion to the outcome its largest fall from one
 * sample to the next is decel_rpm (the "never decelerates" of Chapter 7).
 */
static void
strobe_speed(as_sim *s, double omega)
{
	double fall;

	if (!isfinite(s->m.t_ignition_s) || s->seq.ended)
		return;
	fall = isnan(s->strobe_w) ? 0.0 : (s->strobe_w - omega) * AS_RPM;
	if (fall > s->m.decel_rpm)
		s->m.decel_rpm = fall;
	s->strobe_w = omega;
}

static void
close_charge(as_sim *s, int i, double theta)
{
	cyl_state *c = &s->cyl[i];
	double omega = s->y[Y_OMEGA];

	strobe_speed(s, omega);
	c->closed = 1;
	c->burning = 0;
	c->q_in = 0.0;
	c->fuel = 0.0;
	c->slip = 0.0;
	s->y[Y_E0 + i] = cyl_charge_invariant(&s->model->em, theta);
	/* Gas is in the charge only once it has reached the admission valves,
	 * the rack delay after fuel-on.  Eq. 2.1: while the starter is in, gas
	 * is admitted only at or above the fuel-on speed; a start that sags
	 * below it gets no gas until it recovers, rather than filling the
	 * manifold at a crawl.  A fuel-delay fault holds one cylinder's gas
	 * back longer (Test 2, Section 7.2.2). */
	if (s->seq.gas && (omega >= s->p.on_speed || !s->seq.engaged) &&
	    !faults_fuel_held(s, i)) {
		double rack = governor_sample(&s->gov, &s->p, s->t, omega);
		c->fuel = fuel_charge(&s->p, rack, omega);
		/* slip is the gas's (a diesel charge burns whole) */
		if (s->seq.on_gas &&
		    s->y[Y_PHI] - s->phi_gas < s->p.slip_cycles * CYCLE)
			c->slip = s->p.slip;
	}
}

/* The ignition is live from fuel-on (after combustion.ignition_delay, 0
 * unless a fault delays it) until the gas is cut. */
static int
ignition_live(const as_sim *s)
{
	return s->seq.fuel_on &&
	       s->t >= s->seq.t_fuel_on + s->p.ignition_delay - 1e-12;
}

/* A charge with gas meets the ignition near top dead centre: what slips
 * stays in the cylinder and leaves on the exhaust stroke, like the whole
 * charge of a misfiring cylinder or one without a live ignition. */
static unsigned
ignite(as_sim *s, int i)
{
	cyl_state *c = &s->cyl[i];
	unsigned fx = 0;
	double burn;

	if (!c->closed || c->fuel <= 0.0)
		return 0;
	/* the combustion monitor's clock starts at the first charge of gas,
	 * whether or not it burns (the failed-ignition rule): the sequence's,
	 * which the engine feeds */
	if (isnan(s->seq.t_gas_charge))
		fx |= CRANK_FX_GAS_CHARGE;
	if (!ignition_live(s) || (s->misfire >> i & 1u))
		return fx;
	burn = c->fuel * (1.0 - c->slip);
	c->fuel -= burn;
	if (burn <= 0.0)
		return fx;
	c->burning = 1;
	c->q_in = s->p.comb_efficiency * s->p.heating_value * burn;
	if (!s->seq.fired)
		fx |= CRANK_FX_FIRED;   /* the engine logs it and tells the
		                           sequence */
	return fx;
}

/* Exhaust stroke: one swept volume of the cylinder's contents goes into
 * the manifold, carrying any gas that did not burn. */
static void
exhaust(as_sim *s, int i)
{
	cyl_state *c = &s->cyl[i];
	double vd = s->model->em.g.vd, y = 0.0;

	/* unburned diesel (engine.fuel diesel, a dual-fuel engine before
	 * its changeover) is no gas the detector reads: the stroke only
	 * dilutes what the manifold holds */
	if (c->fuel > 0.0 && s->seq.on_gas) {
		y = c->fuel / s->p.gas_density / vd;
		if (y > 1.0)
			y = 1.0;
	}
	/* the peak, the alarms and the trip are the engine's (sim_gas_check,
	 * on CRANK_FX_GAS) */
	s->gas = exhaust_mix(s->gas, y, vd, s->p.exhaust_volume);
	c->closed = 0;
	c->burning = 0;
	c->fuel = 0.0;
}

unsigned
crank_fire(as_sim *s, int *cyl)
{
	const crank_event *ce = &s->crank[s->crank_next];
	double theta = cyl_phase(&s->model->em, ce->cyl, crank_next_angle(s));
	unsigned fx = 0;

	*cyl = ce->cyl;

	switch (ce->kind) {
	case CK_IVC:
		close_charge(s, ce->cyl, theta);
		break;
	case CK_COMB_START:
		fx = ignite(s, ce->cyl);
		break;
	case CK_COMB_END:
		s->cyl[ce->cyl].burning = 0;
		break;
	case CK_EVO:
		if (s->cyl[ce->cyl].closed) {
			exhaust(s, ce->cyl);
			fx = CRANK_FX_GAS;
		}
		break;
	}
	cursor_advance(s);
	cursor_skip_idle(s);
	return fx;
}
