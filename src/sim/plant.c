/*
 * plant.c - the plant simulation: every engine's as_sim and the shared
 * receivers and compressors, advanced on one clock.
 *
 * The coupling.  The plant's clock moves in synchronisation intervals
 * (plant.sync, 50 ms by default).  At the start of each, every engine's
 * bottle is set to the receivers it draws on as one (their masses and
 * volumes added, the temperature the masses' mean: the manifold joins
 * them) as they will stand at the interval's middle by what the others
 * (the other engines, the compressors) did in the last interval, the
 * engine runs the interval on its own integrator from that boundary
 * (following its own draw itself), and the mass its bottle lost is what
 * it drew (its starter's air and its leaks).  The plant then takes each
 * engine's draw from its receivers in proportion to their masses, lets
 * the air left in each expand as the engine's own bottle does
 * (T m^(1 - kappa) constant), adds the compressors' air at the room's
 * temperature and relaxes each receiver toward the room.  Why this and
 * not one combined state: each engine keeps its own integrator, events
 * and step sizes (a single state vector would make every engine step at
 * the smallest step any engine needs, and would rebuild the engine's
 * stepper); with the midpoint boundary the coupling's error is second
 * order in the interval (four engines starting at once: the air each uses
 * is the same to 1e-6 with intervals of 1 ms and of 100 ms; without it
 * 50 ms moved it by 3e-4); and the books close exactly, since the plant
 * moves only the masses the engines report.
 *
 * Order.  Every engine runs from the same boundary, and the plant sums
 * the draws in the order of the engines' names (unique), not of the
 * file, so listing the engines in another order gives the same numbers
 * to the bit.
 *
 * One engine.  A plant of one engine is not coupled at all: its
 * scenario's receivers (tank.count, tank.volume, ...) and compressor are
 * set from the plant's, and it runs its own air plant, as a single start
 * does.  Synchronising would cut its integrator's steps at every
 * interval and move its figures in the last digits, and a plant of one
 * must be today's start byte for byte.
 */
#include "sim/plant_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"

#define T_EPS 1e-9           /* s: an engine's clock at the plant's */

static int
popcount(unsigned x)
{
	int n = 0;
	for (; x; x &= x - 1)
		n++;
	return n;
}

static int set_num(as_scenario *sc, const char *name, double v,
                   const char *unit, char *err, size_t errlen)
{
	char buf[64];
	snprintf(buf, sizeof buf, "%.17g %s", v, unit);
	return as_scenario_set(sc, name, buf, err, errlen);
}

/* The one engine's scenario with the plant's receivers and compressor as
 * its own (at most two receivers; the compressors' rates added). */
static int
own_air(const as_plant_desc *d, as_scenario *sc, char *err, size_t errlen)
{
	const as_plant_engine *e = &d->eng[0];
	int k = 0, rc = 0;
	double rate = 0.0;
	const as_plant_compressor *first = NULL;

	if (popcount(e->draws) > 2) {
		snprintf(err, errlen, "engine %s: an engine alone draws on at most "
		         "two receivers", e->name);
		return -1;
	}
	rc |= as_scenario_set(sc, "tank.count", popcount(e->draws) == 2 ? "2" :
	                      "1", err, errlen);
	for (int r = 0; r < d->nr && rc == 0; r++) {
		const as_plant_receiver *rv = &d->rcv[r];
		const char *pre = k == 0 ? "tank" : "tank2";
		char n[32];
		if (!(e->draws & (1u << r)))
			continue;
		snprintf(n, sizeof n, "%s.volume", pre);
		rc |= set_num(sc, n, rv->volume, "m3", err, errlen);
		snprintf(n, sizeof n, "%s.pressure", pre);
		rc |= set_num(sc, n, rv->pressure / 1e5, "bar", err, errlen);
		if (k == 0)
			rc |= set_num(sc, "tank.temperature", rv->temperature, "K",
			              err, errlen);
		k++;
	}
	for (int c = 0; c < d->nc; c++)
		if (d->cmp[c].charges & e->draws) {
			rate += d->cmp[c].rate;
			if (first == NULL)
				first = &d->cmp[c];
		}
	if (first != NULL && rc == 0) {
		rc |= set_num(sc, "compressor.rate", rate * 3600.0, "m3/h", err,
		              errlen);
		/* the scenario holds its cut-in below its cut-out at every
		 * set: the cut-out first when the new cut-in is at or above
		 * the old cut-out, else the cut-in first (one order always
		 * passes, the new pair being in order) */
		if (set_num(sc, "compressor.cut_out", first->cut_out / 1e5, "bar",
		            err, errlen) != 0)
			rc |= set_num(sc, "compressor.cut_in", first->cut_in / 1e5,
			              "bar", err, errlen) |
			      set_num(sc, "compressor.cut_out", first->cut_out / 1e5,
			              "bar", err, errlen);
		else
			rc |= set_num(sc, "compressor.cut_in", first->cut_in / 1e5,
			              "bar", err, errlen);
		rc |= as_scenario_set(sc, "compressor.mode", "auto", err, errlen);
	}
	if (popcount(e->draws) == 2 && rc == 0)
		rc |= as_scenario_set(sc, "tank.selector", "both", err, errlen);
	return rc ? -1 : 0;
}

static void
sort_by_name(as_plant *p)
{
	const as_plant_desc *d = p->d;

	for (int i = 0; i < d->ne; i++)
		p->order[i] = i;
	for (int i = 1; i < d->ne; i++)
		for (int j = i; j > 0 && strcmp(d->eng[p->order[j - 1]].name,
		                                d->eng[p->order[j]].name) > 0; j--) {
			int x = p->order[j];
			p->order[j] = p->order[j - 1];
			p->order[j - 1] = x;
		}
}

/* Engine i's scenario as the plant runs it: in a plant of more than one,
 * one receiver of its own (the plant's boundary) and no compressor; alone,
 * the plant's receivers and compressors as its own.  NULL with why. */
static as_scenario *
prepared_scenario(const as_plant *p, int i, char *err, size_t errlen)
{
	const as_plant_desc *d = p->d;
	as_scenario *sc = as_scenario_dup(d->sc[i]);
	int rc;

	if (sc == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (p->coupled)
		rc = (as_scenario_set(sc, "tank.count", "1", err, errlen) |
		      as_scenario_set(sc, "compressor.mode", "off", err, errlen));
	else
		rc = own_air(d, sc, err, errlen);
	if (rc != 0) {
		as_scenario_free(sc);
		return NULL;
	}
	return sc;
}

/* Engine i's simulation on bottle b (NULL: full), sharing like's model or
 * that of an engine made before it from the same scenario. */
static as_sim *
make_sim(as_plant *p, int i, const as_bottle *b, const as_sim *like,
         char *err, size_t errlen)
{
	const as_plant_desc *d = p->d;
	char e2[400];
	as_scenario *sc = prepared_scenario(p, i, e2, sizeof e2);
	as_sim *s = NULL;

	for (int j = 0; j < i && like == NULL; j++)
		if (strcmp(d->eng[j].scenario, d->eng[i].scenario) == 0)
			like = p->sim[j];
	if (sc != NULL)
		s = as_sim_new_like(sc, b, like, e2, sizeof e2);
	as_scenario_free(sc);
	if (s == NULL)
		snprintf(err, errlen, "engine %s: %s", d->eng[i].name, e2);
	return s;
}

as_plant *
as_plant_new(const as_plant_desc *d, char *err, size_t errlen)
{
	as_plant *p = calloc(1, sizeof *p);

	if (p == NULL || (p->d = as_plant_desc_dup(d)) == NULL) {
		free(p);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	p->coupled = d->ne > 1;
	sort_by_name(p);
	for (int i = 0; i < d->ne; i++)
		if ((p->sim[i] = make_sim(p, i, NULL, NULL, err, errlen)) == NULL) {
			as_plant_free(p);
			return NULL;
		}
	plant_seam_air_consts(p->sim[0], &p->r_gas, &p->kappa, &p->p_atm,
	                      &p->rho_atm);
	for (int r = 0; r < d->nr; r++) {
		p->r[r].temp = d->rcv[r].temperature;
		p->r[r].m = (d->rcv[r].pressure + p->p_atm) * d->rcv[r].volume /
		            (p->r_gas * p->r[r].temp);
	}
	return p;
}

as_plant *
as_plant_dup(const as_plant *p)
{
	as_plant *c = malloc(sizeof *c);

	if (c == NULL)
		return NULL;
	*c = *p;
	memset(c->sim, 0, sizeof c->sim);
	c->d = as_plant_desc_dup(p->d);
	if (c->d == NULL) {
		free(c);
		return NULL;
	}
	for (int i = 0; i < p->d->ne; i++)
		if ((c->sim[i] = as_sim_dup(p->sim[i])) == NULL) {
			as_plant_free(c);
			return NULL;
		}
	return c;
}

void
as_plant_free(as_plant *p)
{
	if (p == NULL)
		return;
	for (int i = 0; i < AS_PLANT_MAX_ENGINES; i++)
		as_sim_free(p->sim[i]);
	as_plant_desc_free(p->d);
	free(p);
}

const as_plant_desc *as_plant_desc_of(const as_plant *p) { return p->d; }
double as_plant_time(const as_plant *p) { return p->t; }

const as_sim *
as_plant_sim(const as_plant *p, int i)
{
	return i >= 0 && i < p->d->ne ? p->sim[i] : NULL;
}

/* The receivers engine i draws on, as one: kg, K, m^3 (those isolated
 * left out: plant_faults.c; none open, the manifold's air at the room's
 * pressure in the volume of its receivers). */
static void
group_of(const as_plant *p, int i, double *m, double *temp, double *v)
{
	unsigned draws = plant_faults_draws(p, i);
	double mt = 0.0;

	*m = *v = 0.0;
	if (draws == 0) {
		plant_faults_dead_group(p, i, m, temp, v);
		return;
	}
	for (int r = 0; r < p->d->nr; r++)
		if (draws & (1u << r)) {
			*m += p->r[r].m;
			mt += p->r[r].m * p->r[r].temp;
			*v += p->d->rcv[r].volume;
		}
	*temp = mt / *m;
}

int
as_plant_start(as_plant *p, int i, char *err, size_t errlen)
{
	char why[300];
	double m, temp, v;
	as_sim *s;

	if (i < 0 || i >= p->d->ne) {
		snprintf(err, errlen, "no engine %d in the plant", i + 1);
		return -1;
	}
	if (p->coupled) {
		/* the button reads the receivers as they stand */
		group_of(p, i, &m, &temp, &v);
		plant_seam_boundary(p->sim[i], m, temp, v);
	}
	if (as_sim_can_start(p->sim[i], why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", p->d->eng[i].name, why);
		return -1;
	}
	/* time has run on the engine: it is made afresh on the bottle it
	 * stands on (its interlock state, its manifold's gas), so its clock
	 * and its start's figures begin at this button */
	if (plant_seam_time(p->sim[i]) > 0.0) {
		as_bottle b;
		as_sim_bottle(p->sim[i], 1, &b);
		s = make_sim(p, i, &b, p->sim[i], err, errlen);
		if (s == NULL)
			return -1;
		if (plant_faults_engine_made(p, i, s, why, sizeof why) != 0) {
			as_sim_free(s);
			snprintf(err, errlen, "%s: %s", p->d->eng[i].name, why);
			return -1;
		}
		if (p->coupled)
			plant_seam_boundary(s, m, temp, v);
		as_sim_free(p->sim[i]);
		p->sim[i] = s;
		p->t0[i] = p->t;
	}
	if (as_sim_start(p->sim[i], why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", p->d->eng[i].name, why);
		return -1;
	}
	return 0;
}

/* The blow-through as the start button makes it: the engine made afresh
 * on the bottle it stands on when time has run on it, its clock from
 * here (the PMS's retry after a failed ignition, plant_pms.c). */
int
as_plant_blow_through(as_plant *p, int i, char *err, size_t errlen)
{
	char why[300];
	double m = 0.0, temp = 0.0, v = 0.0;

	if (i < 0 || i >= p->d->ne) {
		snprintf(err, errlen, "no engine %d in the plant", i + 1);
		return -1;
	}
	if (p->coupled)
		group_of(p, i, &m, &temp, &v);
	if (plant_seam_time(p->sim[i]) > 0.0) {
		as_bottle b;
		as_sim *s;
		as_sim_bottle(p->sim[i], 1, &b);
		if ((s = make_sim(p, i, &b, p->sim[i], err, errlen)) == NULL)
			return -1;
		as_sim_free(p->sim[i]);
		p->sim[i] = s;
		p->t0[i] = p->t;
	}
	if (p->coupled)
		plant_seam_boundary(p->sim[i], m, temp, v);
	if (as_sim_blow_through(p->sim[i], why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", p->d->eng[i].name, why);
		return -1;
	}
	return 0;
}

/* Run engine s on until its clock reads t (a run by time may stop early
 * at an outcome: then it is asked again). */
static as_status
engine_to(as_sim *s, double t, char *err, size_t errlen)
{
	for (int k = 0; k < 16; k++) {
		double left = t - plant_seam_time(s);
		as_status st;

		if (left <= T_EPS)
			return AS_OK;
		st = as_sim_run(s, AS_RUN_TIME, left, AS_EV_START, err, errlen);
		if (st != AS_OK && st != AS_STOPPED)
			return st;
	}
	snprintf(err, errlen, "an engine's clock does not reach t = %.6f s", t);
	return AS_ERR_STATE;
}

/* What the others (the other engines on engine i's receivers and the
 * compressors) do to them over half of the coming interval, kg, from
 * what they did in the last one: the engine then runs the interval from
 * the receivers as they will stand at its middle, less its own draw,
 * which its integrator follows itself.  That makes the coupling's error
 * second order in the interval instead of first (the engine no longer
 * sees the others' air only at the next synchronisation), at no cost to
 * the books: what the engine drew is still measured from the boundary it
 * was given. */
static double
midpoint_others(const as_plant *p, int i, double m, double dt)
{
	double others;

	if (!(p->prev_dt > 0.0) || !(p->prev_gm[i] > 0.0))
		return 0.0;
	others = (m - p->prev_gm[i]) + p->prev_drawn[i];
	return 0.5 * others * (dt / p->prev_dt);
}

/* One synchronisation interval of dt, coupled. */
static as_status
interval(as_plant *p, double dt, char *err, size_t errlen)
{
	const as_plant_desc *d = p->d;
	double out[AS_PLANT_MAX_RECEIVERS] = { 0 }, in[AS_PLANT_MAX_RECEIVERS];
	double drawn[AS_PLANT_MAX_ENGINES], air[AS_PLANT_MAX_ENGINES];
	double gm[AS_PLANT_MAX_ENGINES];
	char e2[400];

	/* a fault that changes what the engines draw on makes the last
	 * interval's draws no guide to this one's */
	if (plant_faults_step(p))
		p->prev_dt = 0.0;
	for (int i = 0; i < d->ne; i++) {
		double m, temp, v, a0, bm;
		group_of(p, i, &m, &temp, &v);
		gm[i] = m;
		bm = m + midpoint_others(p, i, m, dt);
		plant_seam_boundary(p->sim[i], bm,
		                    temp * pow(bm / m, p->kappa - 1.0), v);
		a0 = plant_seam_air(p->sim[i]);
		as_status st = engine_to(p->sim[i], p->t + dt - p->t0[i], e2,
		                         sizeof e2);
		if (st != AS_OK) {
			snprintf(err, errlen, "%s: %s", d->eng[i].name, e2);
			return st;
		}
		drawn[i] = bm - plant_seam_mass(p->sim[i]);
		air[i] = plant_seam_air(p->sim[i]) - a0;
	}
	for (int i = 0; i < d->ne; i++) {
		p->prev_gm[i] = gm[i];
		p->prev_drawn[i] = drawn[i];
	}
	p->prev_dt = dt;
	/* the draws summed in the order of the names */
	for (int k = 0; k < d->ne; k++) {
		int i = p->order[k];
		unsigned draws = plant_faults_draws(p, i);
		for (int r = 0; r < d->nr; r++)
			if (draws & (1u << r))
				out[r] += drawn[i] * (p->r[r].m / gm[i]);
		if (draws == 0)   /* the manifold's own air (plant_faults.c) */
			p->books.receivers_lost += drawn[i];
		p->books.starters += air[i];
		p->books.leaks += drawn[i] - air[i];
	}
	plant_faults_leaks(p, dt, out);
	plant_compressors(p, dt, in);
	for (int r = 0; r < d->nr; r++) {
		p->books.receivers_lost += out[r];
		p->books.compressed += in[r];
	}
	plant_receivers_step(p, out, in, dt);
	p->t += dt;
	/* and at its end, so that the plant stands as its faults say at
	 * every time it stops at */
	if (plant_faults_step(p))
		p->prev_dt = 0.0;
	return AS_OK;
}

as_status
as_plant_run(as_plant *p, double seconds, char *err, size_t errlen)
{
	double end = p->t + seconds;

	if (!(seconds > 0.0 && isfinite(seconds))) {
		snprintf(err, errlen, "run: the amount must be a positive number");
		return AS_ERR_ARG;
	}
	if (!p->coupled) {
		as_status st = engine_to(p->sim[0], end - p->t0[0], err, errlen);
		p->t = p->t0[0] + plant_seam_time(p->sim[0]);
		return st;
	}
	while (p->t < end - T_EPS) {
		double dt = plant_faults_dt(p, fmin(p->d->sync, end - p->t));
		as_status st = interval(p, dt, err, errlen);
		if (st != AS_OK)
			return st;
	}
	return AS_OK;
}

/* Every engine whose button was pressed has its outcome and its valve
 * shut behind it. */
static int
all_ended(const as_plant *p, int *pressed)
{
	*pressed = 0;
	for (int i = 0; i < p->d->ne; i++) {
		as_seq_state st = as_sim_state(p->sim[i]);
		if (st == AS_SEQ_READY && as_sim_metrics(p->sim[i])->ended == 0)
			continue;
		(*pressed)++;
		if (!as_sim_metrics(p->sim[i])->ended || !as_sim_air_final(p->sim[i]))
			return 0;
	}
	return 1;
}

as_status
as_plant_run_outcome(as_plant *p, char *err, size_t errlen)
{
	double t0 = p->t;
	int pressed;

	if (!p->coupled) {
		as_status st = as_sim_run(p->sim[0], AS_RUN_OUTCOME, 0, AS_EV_START,
		                          err, errlen);
		p->t = p->t0[0] + plant_seam_time(p->sim[0]);
		return st == AS_STOPPED ? AS_OK : st;
	}
	while (!all_ended(p, &pressed)) {
		if (p->t - t0 >= AS_RUN_MAX_S) {
			snprintf(err, errlen, "no outcome within %g s", AS_RUN_MAX_S);
			return AS_ERR_STATE;
		}
		as_status st = interval(p, plant_faults_dt(p, p->d->sync), err,
		                        errlen);
		if (st != AS_OK)
			return st;
	}
	if (pressed == 0) {
		snprintf(err, errlen, "no start under way; use start first");
		return AS_ERR_STATE;
	}
	return AS_OK;
}

/* The one engine's own receivers: the plant's k-th drawn on is its
 * receiver k + 1 (a receiver it does not draw on stays as filled). */
static int
own_receiver(const as_plant *p, int r, double *pg, double *temp)
{
	as_receivers rv;
	int k = 0;

	if (!(p->d->eng[0].draws & (1u << r)))
		return -1;
	for (int j = 0; j < r; j++)
		if (p->d->eng[0].draws & (1u << j))
			k++;
	as_sim_receivers(p->sim[0], &rv);
	*pg = rv.p[k];
	*temp = rv.temp[k];
	return 0;
}

void
as_plant_receiver_state(const as_plant *p, int r, double *pg, double *temp,
                        double *mass)
{
	double m = p->r[r].m, t = p->r[r].temp, g;

	g = m * p->r_gas * t / p->d->rcv[r].volume - p->p_atm;
	if (!p->coupled && own_receiver(p, r, &g, &t) == 0)
		m = (g + p->p_atm) * p->d->rcv[r].volume / (p->r_gas * t);
	if (pg)
		*pg = g;
	if (temp)
		*temp = t;
	if (mass)
		*mass = m;
}

int
as_plant_compressor_running(const as_plant *p, int c)
{
	as_compressor_info ci;

	if (c < 0 || c >= p->d->nc)
		return 0;
	if (!p->coupled) {
		as_sim_compressor_info(p->sim[0], &ci);
		return (p->d->cmp[c].charges & p->d->eng[0].draws) && ci.running;
	}
	return p->comp_on[c];
}

void
as_plant_books_get(const as_plant *p, as_plant_books *out)
{
	*out = p->books;
}
