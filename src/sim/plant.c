/*
 * plant.c - the plant simulation: every engine's as_sim and the shared
 * receivers and compressors, advanced on one clock.
 *
 * The coupling.  The plant's clock moves in synchronisation intervals
 * (plant.sync, 50 ms by default).  At the start of each, every engine's
 * bottle is set to the receivers it draws on as one (their masses and
 * volumes added, the temperature the masses' mean: the manifold joins
 * them), and given the others' flow into them (the other engines' draws
 * less the compressors', as the last interval measured it), which the
 * bottle follows through the interval besides the engine's own draw
 * (ext_rate, rhs.c).  The engine runs the interval on its own integrator,
 * and what it drew is what its bottle lost with that flow added back (its
 * starter's air and its leaks).  The plant then takes each engine's draw
 * from its receivers in proportion to their masses, lets the air left in
 * each expand as the engine's own bottle does (T m^(1 - kappa) constant),
 * adds the compressors' air at the room's temperature and relaxes each
 * receiver toward the room.  Why this and not one combined state: each
 * engine keeps its own integrator, events and step sizes (a single state
 * vector would make every engine step at the smallest step any engine
 * needs, and would rebuild the engine's stepper); the others' flow held
 * over an interval makes the coupling's error second order in it; and the
 * books close exactly, since the plant moves only the masses the engines
 * report.
 *
 * Steps not cut.  An engine in a start does not land on the interval's
 * end: it runs on to the end of the step that crosses it (sim_run_past),
 * and the plant reads its bottle's and starter's air at the end inside
 * that step, from the step's dense output (sim_probe).  Its next boundary
 * is given at its own clock, up to a step ahead of the plant's: the
 * receivers less what it drew since the plant's time, with the others'
 * flow meanwhile.  A cut at every synchronisation cost each engine of a
 * blackout 545 steps where alone it takes 449.  What needs one clock
 * lands: every stop (the end of a run, a view's frame) brings each
 * engine's clock to the plant's; an engine at rest, after its outcome
 * (the PMS judges an outcome at the plant's time) or in a blow-through
 * lands at every synchronisation; and the PMS judges an engine only when
 * its clock is the plant's (plant_pms.c).
 *
 * Order.  Every engine's boundary is taken before any runs, and the
 * plant sums the draws in the order of the engines' names (unique), not
 * of the file, so listing the engines in another order gives the same
 * numbers to the bit.
 *
 * Engines in step.  Engines that are one value (generator sets of one
 * scenario pressed together on the same receivers: a blackout) stay one
 * to their outcomes; each interval the first of them is stepped and the
 * others are made copies of it (claim_twins, sim_twin.c), which is what
 * stepping each would give, to the bit, at the price of one.
 *
 * One engine.  A plant of one engine is not coupled at all: its
 * scenario's receivers (tank.count, tank.volume, ...) and compressor are
 * set from the plant's, and it runs its own air plant, as a single start
 * does, so that a plant of one is today's start byte for byte.
 */
#include "sim/plant_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "sim/sim_twin.h"

#define T_EPS 1e-9           /* s: an engine's clock at the plant's */

/* Engine i's simulation on bottle b (NULL: full), sharing like's model or
 * that of an engine made before it from the same scenario. */
static as_sim *
make_sim(as_plant *p, int i, const as_bottle *b, const as_sim *like,
         char *err, size_t errlen)
{
	return plant_base_sim(p->base, i, b, like, err, errlen);
}

as_plant *
as_plant_dup(const as_plant *p)
{
	as_plant *c = malloc(sizeof *c);

	if (c == NULL)
		return NULL;
	/* the base (the description, the engines at rest) is shared: a copy
	 * holds each engine's state only (plant_make.c) */
	*c = *p;
	memset(c->sim, 0, sizeof c->sim);
	c->run = NULL;
	c->was = NULL;
	plant_base_ref(c->base);
	if (p->was != NULL && (c->was = plant_attempts_dup(p->was)) == NULL) {
		as_plant_free(c);
		return NULL;
	}
	if (p->run != NULL && (c->run = plant_pms_run_dup(p->run)) == NULL) {
		as_plant_free(c);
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
	plant_pms_run_free(p->run);
	plant_attempts_free(p->was);
	plant_base_unref(p->base);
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
		plant_seam_boundary(p->sim[i], m, temp, v, 0.0);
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
			plant_seam_boundary(s, m, temp, v, 0.0);
		as_sim_free(p->sim[i]);
		p->sim[i] = s;
		p->t0[i] = p->t;
	}
	if (as_sim_start(p->sim[i], why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", p->d->eng[i].name, why);
		return -1;
	}
	plant_engine_at_clock(p, i);
	return 0;
}

void
plant_engine_at_clock(as_plant *p, int i)
{
	p->m_at[i] = plant_seam_mass(p->sim[i]);
	p->a_at[i] = plant_seam_air(p->sim[i]);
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
		plant_seam_boundary(p->sim[i], m, temp, v, 0.0);
	if (as_sim_blow_through(p->sim[i], why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", p->d->eng[i].name, why);
		return -1;
	}
	plant_engine_at_clock(p, i);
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

/* Run engine s on to its first step's end at or past t (its clock),
 * landing on nothing before land that the plant asks (the engine's own
 * events it lands on as ever). */
static as_status
engine_past(as_sim *s, double t, double land, char *err, size_t errlen)
{
	for (int k = 0; k < 16; k++) {
		as_status st;

		if (t - plant_seam_time(s) <= T_EPS)
			return AS_OK;
		st = plant_seam_run_past(s, t, land, err, errlen);
		if (st != AS_OK && st != AS_STOPPED)
			return st;
	}
	snprintf(err, errlen, "an engine's clock does not reach t = %.6f s", t);
	return AS_ERR_STATE;
}

/* s: how far engine i's clock runs ahead of the plant's */
static double
lead_of(const as_plant *p, int i)
{
	return p->t0[i] + plant_seam_time(p->sim[i]) - p->t;
}

/* What the others (the other engines on engine i's receivers and the
 * compressors) put into those receivers, kg/s (a draw negative), as they
 * did over the last interval: the engine's bottle follows it through the
 * interval (ext_rate, rhs.c) besides its own draw, which its integrator
 * follows itself.  The bottle so stands as the receivers will to second
 * order in the interval (the others' flow taken constant over it), at no
 * cost to the books: what the engine drew is measured on its own bottle
 * and is all the plant takes from the receivers. */
static double
others_rate(const as_plant *p, int i, double m)
{
	if (!(p->prev_dt > 0.0) || !(p->prev_gm[i] > 0.0))
		return 0.0;
	return ((m - p->prev_gm[i]) + p->prev_drawn[i]) / p->prev_dt;
}

/* Engine i's boundary for the coming interval: the air of its receivers
 * now (kg), the bottle it runs from (kg, K, m^3) and the others' flow
 * into it (kg/s).  An engine whose clock leads the plant's (it ran past
 * the last synchronisation) is given it at its own clock: less what it
 * drew since the plant's time (*pre, kg: its bottle's loss there on the
 * last boundary, the others' flow of that one added back), with what the
 * others put in meanwhile. */
static void
boundary_of(const as_plant *p, int i, double *gm, double *bm, double *bt,
            double *v, double *rate, double *pre)
{
	const as_sim *s = p->sim[i];
	double temp, lead = lead_of(p, i);

	group_of(p, i, gm, &temp, v);
	*rate = others_rate(p, i, *gm);
	*pre = 0.0;
	if (lead > T_EPS)
		*pre = p->m_at[i] - plant_seam_mass(s) + plant_seam_rate(s) * lead;
	*bm = *gm - *pre + *rate * (lead > T_EPS ? lead : 0.0);
	*bt = temp * pow(*bm / *gm, p->kappa - 1.0);
}

/* Every engine's boundary for the coming interval of dt (boundary_of),
 * once: gm[i] its receivers' air, bm, bt, bv[i] its bottle.  Nothing they
 * read (the receivers, the faults, the last interval's draws) moves while
 * the engines run the interval, so they are taken before the first runs;
 * taking engine k's again for every engine before it that might lead it
 * cost a power of n^2 / 2 an interval. */
typedef struct bounds {
	double gm[AS_PLANT_MAX_ENGINES], bm[AS_PLANT_MAX_ENGINES];
	double bt[AS_PLANT_MAX_ENGINES], bv[AS_PLANT_MAX_ENGINES];
	double rate[AS_PLANT_MAX_ENGINES], pre[AS_PLANT_MAX_ENGINES];
	int soft[AS_PLANT_MAX_ENGINES];   /* runs past the interval's end */
} bounds;

/* soft: the interval's end is no stop (the next bound lies beyond) */
static void
bounds_of(const as_plant *p, int soft, bounds *b)
{
	for (int i = 0; i < p->d->ne; i++) {
		b->soft[i] = soft && plant_seam_free_running(p->sim[i]);
		boundary_of(p, i, &b->gm[i], &b->bm[i], &b->bt[i], &b->bv[i],
		            &b->rate[i], &b->pre[i]);
	}
}

/* The engines after i that stand in step with it follow it over the
 * interval: the same value (sim_twin.c) on the same boundary from the
 * same clock.  Each such k gets lead[k] = i + 1 (0: none).  Stepping an
 * engine costs a thousand times its comparison, and generator sets of
 * one scenario pressed together stay in step to their outcomes. */
static void
claim_twins(const as_plant *p, int i, const bounds *b, int *lead)
{
	for (int k = i + 1; k < p->d->ne; k++)
		if (lead[k] == 0 && p->t0[k] == p->t0[i] &&
		    b->bm[k] == b->bm[i] && b->bt[k] == b->bt[i] &&
		    b->bv[k] == b->bv[i] && b->rate[k] == b->rate[i] &&
		    b->soft[k] == b->soft[i] &&
		    p->m_at[k] == p->m_at[i] && p->a_at[k] == p->a_at[i] &&
		    sim_twin_same(p->sim[k], p->sim[i]))
			lead[k] = i + 1;
}

/* Engine i over the interval to the plant's time t1: given the bottle b
 * holds for it and run past t1 up to cap (b->soft) or landed on t1, when
 * its clock has not passed t1 already; what it drew and its starter took
 * from the plant's time to t1, read at t1 inside its last step; and its
 * mark moved there. */
static as_status
engine_interval(as_plant *p, int i, const bounds *b, double t1, double cap,
                double *drawn, double *air, char *err, size_t errlen)
{
	as_sim *s = p->sim[i];
	double t0 = p->t0[i], from = p->t + lead_of(p, i), m1, a1, taken;
	as_status st;

	/* on each boundary the bottle lost the engine's own draw less what
	 * the others' flow put in (rhs.c): that flow is added back, so the
	 * draw is the engine's alone */
	if (from < t1 - T_EPS) {
		taken = b->pre[i] + b->bm[i] + b->rate[i] * (t1 - from);
		plant_seam_boundary(s, b->bm[i], b->bt[i], b->bv[i], b->rate[i]);
		st = b->soft[i] ? engine_past(s, t1 - t0, cap - t0, err, errlen) :
		     engine_to(s, t1 - t0, err, errlen);
		if (st != AS_OK)
			return st;
	} else {
		/* a step of its own took it past t1 already (an interval cut
		 * short by a fault's time): on the bottle it had */
		taken = p->m_at[i] + plant_seam_rate(s) * (t1 - p->t);
	}
	if (plant_seam_probe(s, t1 - t0, &m1, &a1) != 0) {
		snprintf(err, errlen, "its state at t = %.6f s is not known",
		         t1);
		return AS_ERR_STATE;
	}
	*drawn = taken - m1;
	*air = a1 - p->a_at[i];
	p->m_at[i] = m1;
	p->a_at[i] = a1;
	return AS_OK;
}

/* One synchronisation interval of dt, coupled: every engine's clock at
 * its end, or up to a step past it and no later than cap (> the end:
 * the end is no stop, and an engine free to run past it takes no step
 * cut there; the plant reads it at the end inside its step). */
static as_status
interval(as_plant *p, double dt, double cap, char *err, size_t errlen)
{
	const as_plant_desc *d = p->d;
	double out[AS_PLANT_MAX_RECEIVERS] = { 0 }, in[AS_PLANT_MAX_RECEIVERS];
	double drawn[AS_PLANT_MAX_ENGINES], air[AS_PLANT_MAX_ENGINES];
	double *gm;
	bounds b;
	int lead[AS_PLANT_MAX_ENGINES] = { 0 };  /* k follows lead[k] - 1 */
	char e2[400];

	/* a fault that changes what the engines draw on makes the last
	 * interval's draws no guide to this one's */
	if (plant_faults_step(p))
		p->prev_dt = 0.0;
	bounds_of(p, cap > p->t + dt + T_EPS, &b);
	gm = b.gm;
	for (int i = 0; i < d->ne; i++) {
		if (lead[i] > 0) {
			/* in step with an earlier engine: its interval is this
			 * one's, to the bit */
			int j = lead[i] - 1;
			if (sim_twin_copy(p->sim[i], p->sim[j]) != 0) {
				snprintf(err, errlen, "%s: out of memory",
				         d->eng[i].name);
				return AS_ERR_STATE;
			}
			drawn[i] = drawn[j];
			air[i] = air[j];
			p->m_at[i] = p->m_at[j];
			p->a_at[i] = p->a_at[j];
			p->copied++;
			continue;
		}
		p->stepped++;
		claim_twins(p, i, &b, lead);
		as_status st = engine_interval(p, i, &b, p->t + dt, cap, &drawn[i],
		                               &air[i], e2, sizeof e2);
		if (st != AS_OK) {
			snprintf(err, errlen, "%s: %s", d->eng[i].name, e2);
			return st;
		}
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

/* Every engine's clock at the plant's: at a stop (0), or -1 with the
 * one that is not. */
static int
all_at_clock(const as_plant *p, char *err, size_t errlen)
{
	for (int i = 0; i < p->d->ne; i++)
		if (!plant_engine_on_clock(p, i)) {
			snprintf(err, errlen, "%s: its clock is %.6f s from the "
			         "plant's at a stop", p->d->eng[i].name,
			         lead_of(p, i));
			return -1;
		}
	return 0;
}

as_status
plant_advance(as_plant *p, double seconds, double bound, char *err,
              size_t errlen)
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
		as_status st = interval(p, dt, fmin(p->t + dt + p->d->sync,
		                                    bound), err, errlen);
		if (st != AS_OK)
			return st;
	}
	if (bound <= end + T_EPS && all_at_clock(p, err, errlen) != 0)
		return AS_ERR_STATE;
	return AS_OK;
}

int
plant_engine_on_clock(const as_plant *p, int i)
{
	return fabs(lead_of(p, i)) <= T_EPS;
}

as_status
plant_catch_up(as_plant *p, char *err, size_t errlen)
{
	double ahead = 0.0;

	if (!p->coupled)
		return AS_OK;
	for (int i = 0; i < p->d->ne; i++)
		ahead = fmax(ahead, lead_of(p, i));
	if (!(ahead > T_EPS))
		return AS_OK;
	return plant_advance(p, ahead, p->t + ahead, err, errlen);
}

as_status
as_plant_run(as_plant *p, double seconds, char *err, size_t errlen)
{
	return plant_advance(p, seconds, p->t + seconds, err, errlen);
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
		/* judged at the plant's clock: an engine that ran past it ends
		 * there only when the plant's clock has caught up */
		if (!as_sim_metrics(p->sim[i])->ended ||
		    !as_sim_air_final(p->sim[i]) || !plant_engine_on_clock(p, i))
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
		double dt = plant_faults_dt(p, p->d->sync);
		as_status st = interval(p, dt, p->t + dt + p->d->sync, err,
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
