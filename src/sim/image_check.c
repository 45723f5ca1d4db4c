/*
 * image_check.c - a simulation's and a scenario's image, read back,
 * checked member by member (image_check.h says why the checksum is not
 * enough).  One function per struct the images hold; each names the
 * member, its value and what is allowed.  What a build derives from the
 * model (the crank-angle table) is rebuilt and compared, not bounded.
 */
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"
#include "sim/image_check.h"
#include "sim/param_table.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* No simulation runs this long (s): a run request is bounded by an hour
 * and a session by what a person types, so a time past it is crafted. */
#define CK_T_MAX 1e9
/* The step size to try next, s: the stepper never grows one past this. */
#define CK_H_MAX 1e3
/* rad: a billion seconds at a hundred rad/s, and rad/s: no starter
 * turns a shaft a hundred times faster than an engine runs */
#define CK_PHI_MAX 1e12
#define CK_OMEGA_MAX 1e5
/* Pa: a thousand bar, past any receiver's rating */
#define CK_P_MAX 1e8

typedef struct ck {
	char *err;
	size_t len;
} ck;

static int __attribute__((format(printf, 2, 3)))
ck_bad(ck *c, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(c->err, c->len, fmt, ap);
	va_end(ap);
	return -1;
}

static int
ck_int(ck *c, const char *what, long v, long lo, long hi)
{
	if (v >= lo && v <= hi)
		return 0;
	return ck_bad(c, "%s is %ld (allowed %ld .. %ld)", what, v, lo, hi);
}

static int
ck_flag(ck *c, const char *what, int v)
{
	return ck_int(c, what, v, 0, 1);
}

static int
ck_bits(ck *c, const char *what, unsigned v, unsigned mask)
{
	if ((v & ~mask) == 0)
		return 0;
	return ck_bad(c, "%s is 0x%x (allowed bits 0x%x)", what, v, mask);
}

/* finite, within lo .. hi */
static int
ck_range(ck *c, const char *what, double v, double lo, double hi)
{
	if (isfinite(v) && v >= lo && v <= hi)
		return 0;
	return ck_bad(c, "%s is %g (allowed %g .. %g)", what, v, lo, hi);
}

static int
ck_fin(ck *c, const char *what, double v)
{
	if (isfinite(v))
		return 0;
	return ck_bad(c, "%s is %g (allowed a finite number)", what, v);
}

/* finite, or NAN for "not yet" */
static int
ck_opt(ck *c, const char *what, double v)
{
	if (isfinite(v) || isnan(v))
		return 0;
	return ck_bad(c, "%s is %g (allowed a finite number, or none)", what,
	              v);
}

/* anything but NAN (an infinity means "never" there) */
static int
ck_num(ck *c, const char *what, double v)
{
	if (!isnan(v))
		return 0;
	return ck_bad(c, "%s is nan (allowed a number)", what);
}

static int
ck_str(ck *c, const char *what, const char *s, size_t n)
{
	if (memchr(s, '\0', n) != NULL)
		return 0;
	return ck_bad(c, "%s has no end within its %zu bytes", what, n);
}

/* the member name with an index, for the messages */
static const char *
nth(char *buf, size_t n, const char *what, int i)
{
	snprintf(buf, n, "%s %d", what, i);
	return buf;
}

/* The parameters a simulation itself writes past the table's ranges:
 * the faults scale the friction terms and replace the ignition delay and
 * the allocation (faults.c), the air plant puts two receivers' volume in
 * one (receivers.c), and a start derives the ripple and the low set point
 * (engine.c).  Every other one is as `set' left it. */
static int
sim_moves(const as_param_info *pi)
{
	static const size_t moved[] = {
		offsetof(as_params, f_scale), offsetof(as_params, f_static_scale),
		offsetof(as_params, f_coulomb_scale),
		offsetof(as_params, f_viscous_scale),
		offsetof(as_params, f_stribeck_scale),
		offsetof(as_params, ignition_delay),
		offsetof(as_params, allocation_q), offsetof(as_params, tank_volume),
		offsetof(as_params, ripple), offsetof(as_params, setpoint_low),
	};

	for (size_t i = 0; i < sizeof moved / sizeof moved[0]; i++)
		if (pi->offset == moved[i])
			return 1;
	return 0;
}

int
img_check_params(const as_params *p, int strict, char *err, size_t errlen)
{
	ck c = { err, errlen };

	for (int i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		double v;

		if (pi->qty == AS_QTY_FILE)
			continue;
		v = param_get(p, pi);
		if (!strict && sim_moves(pi)) {
			if (ck_num(&c, pi->name, v))
				return -1;
		} else if (ck_range(&c, pi->name, v, pi->min, pi->max))
			return -1;
	}
	return ck_str(&c, "starter.catalogue", p->catalogue,
	              sizeof p->catalogue);
}

int
img_check_catalogue(const as_catalogue *c, char *err, size_t errlen)
{
	ck k = { err, errlen };
	as_catalogue *fresh;
	char why[200];
	int same;

	if (cat_validate(c, why, sizeof why) != 0)
		return ck_bad(&k, "%s", why);
	/* cat_validate bounds the nodes too: finite is not enough, one of
	 * 1e42 N m ran a trial start's crank angle past the crank table */
	if (!c->prepared)
		return 0;
	/* what cat_prepare derives (the cell guesses index the axes) must
	 * be what it derives from this table, bit for bit */
	if ((fresh = malloc(sizeof *fresh)) == NULL)
		return ck_bad(&k, "out of memory");
	*fresh = *c;
	cat_prepare(fresh);
	same = memcmp(fresh->free_speed, c->free_speed,
	              (size_t)c->n_pressure * sizeof c->free_speed[0]) == 0 &&
	       memcmp(&fresh->speed_guess, &c->speed_guess,
	              sizeof c->speed_guess) == 0 &&
	       memcmp(&fresh->pressure_guess, &c->pressure_guess,
	              sizeof c->pressure_guess) == 0 &&
	       memcmp(fresh->inv_dspeed, c->inv_dspeed,
	              (size_t)(c->n_speed - 1) * sizeof c->inv_dspeed[0]) == 0 &&
	       memcmp(fresh->inv_dpressure, c->inv_dpressure,
	              (size_t)(c->n_pressure - 1) *
	              sizeof c->inv_dpressure[0]) == 0;
	free(fresh);
	if (!same)
		return ck_bad(&k, "catalogue: its prepared free speeds and axis "
		              "steps differ from the ones its table gives");
	return 0;
}

int
img_check_fault(const as_fault *f, int cylinders, char *err, size_t errlen)
{
	ck c = { err, errlen };
	char why[200];

	if (ck_int(&c, "kind", (long)f->kind, 0, AS_FAULT_KIND_COUNT - 1) ||
	    ck_int(&c, "trigger", (long)f->trigger, AS_TRIG_NOW, AS_TRIG_WHEN) ||
	    ck_int(&c, "event waited for", (long)f->on, 0, AS_EV_COUNT - 1) ||
	    ck_range(&c, "time or delay (s)", f->at, 0, 1e6) ||
	    ck_range(&c, "duration (s)", f->duration, 0, 1e6) ||
	    ck_int(&c, "condition's atoms", f->when.n, 0, AS_COND_MAX) ||
	    ck_flag(&c, "condition's every", f->when.every))
		return -1;
	for (int i = 0; i < f->when.n; i++) {
		const as_cond *a = &f->when.atom[i];

		if (ck_int(&c, "condition's quantity", (long)a->var, 0,
		           AS_CV_COUNT - 1) ||
		    ck_int(&c, "condition's comparison", (long)a->op, 0,
		           AS_OP_COUNT - 1) ||
		    ck_int(&c, "condition's event", (long)a->ev, 0,
		           AS_EV_COUNT - 1) ||
		    ck_flag(&c, "condition's or", a->or_before) ||
		    ck_fin(&c, "condition's value", a->value))
			return -1;
	}
	if (f->trigger == AS_TRIG_WHEN &&
	    faults_when_check(&f->when, why, sizeof why) != 0)
		return ck_bad(&c, "%s", why);
	if (as_fault_check(f, cylinders, why, sizeof why) != 0)
		return ck_bad(&c, "%s", why);
	if (f->kind == AS_FAULT_LEAK &&
	    ck_int(&c, "leak's receiver", f->term, 0, 2))
		return -1;
	return 0;
}

/* "what's member", for the messages about one of a struct's members */
static const char *
of(char *buf, size_t n, const char *what, const char *member)
{
	snprintf(buf, n, "%s%s", what, member);
	return buf;
}

static int
ck_actuator(ck *c, const char *what, const actuator *a)
{
	char w[96];

	if (ck_int(c, of(w, sizeof w, what, "'s pending commands"), a->npend,
	           0, ACT_MAX_PENDING) ||
	    ck_fin(c, of(w, sizeof w, what, "'s start time"), a->ts) ||
	    ck_fin(c, of(w, sizeof w, what, "'s start value"), a->xs) ||
	    ck_fin(c, of(w, sizeof w, what, "'s target"), a->target) ||
	    ck_range(c, of(w, sizeof w, what, "'s opening rate"), a->up_rate,
	             1e-300, INFINITY) ||
	    ck_range(c, of(w, sizeof w, what, "'s closing rate"),
	             a->down_rate, 1e-300, INFINITY) ||
	    ck_range(c, of(w, sizeof w, what, "'s delay"), a->delay, 0, 1e6))
		return -1;
	for (int i = 0; i < a->npend; i++)
		if (ck_fin(c, of(w, sizeof w, what, "'s pending time"),
		           a->pend_t[i]) ||
		    ck_fin(c, of(w, sizeof w, what, "'s pending value"),
		           a->pend_x[i]))
			return -1;
	return 0;
}

/* The last step's dense output a plant reads (step_keep): finite, and
 * three components. */
static int
ck_kept(ck *c, const step_keep *k)
{
	const rk_poly *p = &k->poly;

	if (ck_flag(c, "last step kept", k->valid) ||
	    ck_flag(c, "last step in crank angle", k->in_angle) ||
	    ck_range(c, "last step's start (s)", k->t0, -1.0, CK_T_MAX) ||
	    ck_range(c, "last step's length (s)", k->h, 0.0, CK_T_MAX) ||
	    (k->valid && k->poly.n != 3 &&
	     ck_bad(c, "last step keeps %d components (allowed 3)", p->n)))
		return -1;
	for (int j = 0; j < 3; j++)
		if (ck_fin(c, "last step's dense output", p->y0[j]) ||
		    ck_fin(c, "last step's dense output", p->r2[j]) ||
		    ck_fin(c, "last step's dense output", p->r3[j]) ||
		    ck_fin(c, "last step's dense output", p->r4[j]) ||
		    ck_fin(c, "last step's dense output", p->r5[j]))
			return -1;
	return 0;
}

/* Where the last air solve ended (air.h): any P2 only moves where the
 * next begins, but a logarithm that is not its anchor's would move the
 * root itself, so it must be the library's, to the bit. */
static int
ck_air_hint(ck *c, const air_hint *h)
{
	if (ck_range(c, "last pipe pressure (Pa)", h->p2, 0.0, CK_P_MAX) ||
	    ck_range(c, "friction term's anchor", h->q0, 0.0, 1e300))
		return -1;
	if (h->q0 > 0.0 ? h->ln_q0 == log(h->q0) : h->ln_q0 == 0.0)
		return 0;
	return ck_bad(c, "friction term's logarithm is %.17g, its anchor's "
	              "is %.17g", h->ln_q0, h->q0 > 0.0 ? log(h->q0) : 0.0);
}

/* The continuous state and the integrator. */
static int
ck_state(ck *c, const as_sim *s)
{
	int n = s->model->em.n;
	char w[64];

	if (ck_int(c, "state size", s->ny, Y_E0 + n, Y_E0 + n + 2) ||
	    ck_range(c, "time (s)", s->t, -1.0, CK_T_MAX) ||
	    ck_range(c, "next step (s)", s->h, 1e-300, CK_H_MAX) ||
	    ck_int(c, "steps", s->steps, 0, LONG_MAX) ||
	    ck_int(c, "rejected steps", s->rejects, 0, LONG_MAX) ||
	    ck_kept(c, &s->kept) || ck_air_hint(c, &s->air_last) ||
	    ck_range(c, "the plant's flow into the bottle (kg/s)", s->ext_rate,
	             -1e6, 1e6) ||
	    ck_flag(c, "stuck", s->stuck) ||
	    (s->dir != 1 && s->dir != -1 &&
	     ck_bad(c, "direction is %d (allowed -1 or 1)", s->dir)) ||
	    ck_bits(c, "misfiring cylinders", s->misfire,
	            n >= 32 ? ~0u : (1u << n) - 1u))
		return -1;
	/* the crank angle indexes the crank table through a long (crank
	 * table.h): a finite angle past any run's still overflows it */
	if (ck_range(c, "crank angle (rad)", s->y[Y_PHI], -CK_PHI_MAX,
	             CK_PHI_MAX) ||
	    ck_range(c, "speed (rad/s)", s->y[Y_OMEGA], -CK_OMEGA_MAX,
	             CK_OMEGA_MAX) ||
	    ck_range(c, "receiver's air (kg)", s->y[Y_MASS], 0, 1e6) ||
	    ck_range(c, "receiver's temperature (K)", s->y[Y_TEMP], 1.0, 1e4) ||
	    (s->yb != 0 && s->yb + 1 < s->ny &&
	     (ck_range(c, "other receiver's air (kg)", s->y[s->yb], 0, 1e6) ||
	      ck_range(c, "other receiver's temperature (K)", s->y[s->yb + 1],
	               1.0, 1e4))))
		return -1;
	for (int i = 0; i < s->ny; i++)
		if (ck_fin(c, nth(w, sizeof w, "state", i), s->y[i]) ||
		    ck_fin(c, nth(w, sizeof w, "derivative", i), s->f[i]) ||
		    ck_range(c, nth(w, sizeof w, "tolerance", i), s->atol[i],
		             1e-300, INFINITY))
			return -1;
	for (int i = 0; i < n; i++) {
		const cyl_state *cy = &s->cyl[i];

		if (ck_flag(c, nth(w, sizeof w, "closed, cylinder", i + 1),
		            cy->closed) ||
		    ck_flag(c, nth(w, sizeof w, "burning, cylinder", i + 1),
		            cy->burning) ||
		    ck_fin(c, nth(w, sizeof w, "fuel, cylinder", i + 1),
		           cy->fuel) ||
		    ck_fin(c, nth(w, sizeof w, "slip, cylinder", i + 1),
		           cy->slip) ||
		    ck_fin(c, nth(w, sizeof w, "heat, cylinder", i + 1),
		           cy->q_in))
			return -1;
	}
	return 0;
}

static int
ck_seq(ck *c, const seq *q)
{
	return ck_int(c, "sequence state", (long)q->state, AS_SEQ_READY,
	              AS_SEQ_STOPPED) ||
	       ck_flag(c, "sequence pressed", q->pressed) ||
	       ck_flag(c, "sequence engaged", q->engaged) ||
	       ck_flag(c, "sequence fuel-on speed seen", q->fo_speed_seen) ||
	       ck_flag(c, "sequence purge met", q->purge_met) ||
	       ck_flag(c, "sequence fuel on", q->fuel_on) ||
	       ck_flag(c, "sequence gas", q->gas) ||
	       ck_flag(c, "sequence fired", q->fired) ||
	       ck_flag(c, "sequence ended", q->ended) ||
	       ck_flag(c, "sequence success", q->success) ||
	       ck_flag(c, "sequence blow-through", q->blow) ||
	       ck_flag(c, "sequence on gas", q->on_gas) ||
	       ck_flag(c, "sequence changeover waiting", q->changeover_wait) ||
	       ck_opt(c, "sequence fuel-on speed time", q->t_fo_speed) ||
	       ck_opt(c, "sequence fuel-on time", q->t_fuel_on) ||
	       ck_opt(c, "sequence gas time", q->t_gas) ||
	       ck_opt(c, "sequence gas charge time", q->t_gas_charge) ||
	       ck_opt(c, "sequence ignition time", q->t_ignition) ||
	       ck_opt(c, "sequence changeover time", q->t_changeover) ||
	       ck_str(c, "sequence reason", q->reason, sizeof q->reason) ?
	       -1 : 0;
}

static int
ck_gov(ck *c, const governor *g)
{
	return ck_flag(c, "governor active", g->active) ||
	       ck_fin(c, "governor integral", g->integral) ||
	       ck_opt(c, "governor last sample", g->t_last) ||
	       ck_fin(c, "governor rack", g->rack) ? -1 : 0;
}

/* The controller: its filter's sections index arrays, and its next
 * sample is caught up one sample at a time (ctl_fire), so one far behind
 * the clock would loop for as long as the gap. */
static int
ck_ctl(ck *c, const as_sim *s)
{
	const ctl_state *k = &s->ctl;
	double ts = s->p.sample_time;

	if (ck_actuator(c, "set point", &k->pcv) ||
	    ck_flag(c, "controller active", k->active) ||
	    ck_int(c, "controller samples", k->k, 0, LONG_MAX) ||
	    ck_int(c, "notch sections", k->nf.n, 0, NOTCH_SECTIONS) ||
	    ck_flag(c, "notch primed", k->nf.primed) ||
	    ck_flag(c, "kalman primed", k->kf.primed) ||
	    ck_flag(c, "pid primed", k->pid.primed) ||
	    ck_flag(c, "pid anti-windup", k->pid.anti_windup) ||
	    ck_flag(c, "controller reached", k->reached) ||
	    ck_opt(c, "controller's first sample", k->t0))
		return -1;
	if (!k->active)
		return 0;
	if (ck_range(c, "control.sample_time (s)", ts, 1e-6, 10) ||
	    ck_range(c, "controller's first sample (s)", k->t0, -1.0,
	             s->t + 1.0) ||
	    ck_range(c, "controller's next sample (s)", k->t_next,
	             s->t - 2.0 * ts - 1e-6, s->t + 2.0 * ts + 1e-6))
		return -1;
	return 0;
}

static int
ck_alarms(ck *c, const sim_alarms *al)
{
	char w[64];

	if (ck_bits(c, "alarms standing", al->bits, (1u << AS_AK_COUNT) - 1u) ||
	    ck_int(c, "alarm records", al->n, 0, AS_MAX_ALARMS) ||
	    ck_int(c, "alarm next id", al->next_id, al->n, INT_MAX - 1) ||
	    ck_flag(c, "low-air level from the least start", al->low_air_least))
		return -1;
	for (int i = 0; i < al->n; i++) {
		const as_alarm_info *r = &al->rec[i];

		if (ck_int(c, nth(w, sizeof w, "id of alarm record", i), r->id, 1,
		           al->next_id) ||
		    ck_int(c, nth(w, sizeof w, "kind of alarm record", i),
		           (long)r->kind, 0, AS_AK_COUNT - 1) ||
		    ck_int(c, nth(w, sizeof w, "state of alarm record", i),
		           (long)r->state, AS_AL_ACTIVE, AS_AL_CLEARED) ||
		    ck_fin(c, nth(w, sizeof w, "time of alarm record", i),
		           r->t_raised) ||
		    ck_opt(c, nth(w, sizeof w, "ack time of alarm record", i),
		           r->t_acked) ||
		    ck_opt(c, nth(w, sizeof w, "clear time of alarm record", i),
		           r->t_cleared) ||
		    ck_str(c, nth(w, sizeof w, "text of alarm record", i), r->text,
		           sizeof r->text))
			return -1;
	}
	return 0;
}

/* The crank-angle events follow from the model alone (crank_events_init):
 * the table read back must be the one this model builds, entry by entry,
 * and its cursor inside it. */
static int
ck_crank(ck *c, const as_sim *s)
{
	as_sim *fresh = calloc(1, sizeof *fresh);
	int same;

	if (fresh == NULL)
		return ck_bad(c, "out of memory");
	fresh->model = s->model;
	crank_events_init(fresh);
	same = fresh->n_crank == s->n_crank &&
	       memcmp(fresh->crank, s->crank,
	              (size_t)fresh->n_crank * sizeof s->crank[0]) == 0;
	if (!same && ck_int(c, "crank events", s->n_crank, fresh->n_crank,
	                    fresh->n_crank) == 0)
		ck_bad(c, "the crank-angle events differ from the ones its "
		       "model gives (%d events, cylinders 0 .. %d)", s->n_crank,
		       s->model->em.n - 1);
	free(fresh);
	if (!same)
		return -1;
	return ck_int(c, "next crank event", s->crank_next, 0,
	              s->n_crank - 1) ||
	       ck_range(c, "crank cycle start (rad)", s->crank_base,
	                -CK_PHI_MAX, CK_PHI_MAX) ? -1 : 0;
}

static int
ck_metrics(ck *c, const as_metrics *m)
{
	return ck_flag(c, "started", m->started) ||
	       ck_flag(c, "ended", m->ended) ||
	       ck_flag(c, "success", m->success) ||
	       ck_str(c, "outcome reason", m->reason, sizeof m->reason) ?
	       -1 : 0;
}

/* The log (in place: the reader checked its count against the image's
 * items), what is pending dispatch and the counts of each kind. */
static int
ck_events(ck *c, const as_sim *s)
{
	char w[64];

	if (ck_int(c, "events", s->n_events, 0, INT_MAX / 2) ||
	    ck_int(c, "event room", s->cap_events, s->n_events, INT_MAX) ||
	    ck_flag(c, "event log full", s->log_full) ||
	    ck_int(c, "events pending", s->pend.n, 0, SIM_PENDING_MAX) ||
	    ck_int(c, "events lost", s->pend.lost, 0, INT_MAX))
		return -1;
	for (int i = 0; i < s->n_events; i++) {
		const as_event *e = &s->events[i];

		if (ck_int(c, nth(w, sizeof w, "kind of event", i + 1),
		           (long)e->kind, 0, AS_EV_COUNT - 1) ||
		    ck_range(c, nth(w, sizeof w, "time of event", i + 1), e->t,
		             -1.0, CK_T_MAX) ||
		    ck_str(c, nth(w, sizeof w, "text of event", i + 1), e->text,
		           sizeof e->text))
			return -1;
	}
	for (int i = 0; i < s->pend.n; i++)
		if (ck_int(c, nth(w, sizeof w, "pending event", i),
		           (long)s->pend.kind[i], 0, AS_EV_COUNT - 1))
			return -1;
	return 0;
}

/* The bottle between starts, the interlocks' latches. */
static int
ck_bottle(ck *c, const as_sim *s)
{
	return ck_int(c, "bottle starts", s->bottle_starts, 0, INT_MAX) ||
	       ck_int(c, "failed starts", s->bottle_failed, 0, INT_MAX) ||
	       ck_int(c, "blow-throughs", s->bottle_purges, 0, INT_MAX) ||
	       ck_int(c, "blow-through pending", s->repurge, REPURGE_NONE,
	              REPURGE_GAS_TRIP) ||
	       ck_flag(c, "turning gear", s->turning_gear) ||
	       ck_int(c, "shutdown", s->shutdown, SHUTDOWN_NONE,
	              SHUTDOWN_EMERGENCY) ||
	       ck_opt(c, "blow-through angle", s->phi_blow) ||
	       ck_range(c, "room temperature (K)", s->t_room, 1.0, 1e4) ||
	       ck_flag(c, "air figures final", s->air_final) ||
	       ck_num(c, "gas watch level", s->gw_level) ||
	       ck_flag(c, "gas watch's gas admitted", s->gw_on) ||
	       ck_opt(c, "gas watch time", s->gw_t) ||
	       ck_opt(c, "gas watch gas", s->gw_lel) ||
	       ck_fin(c, "gas", s->gas) ||
	       ck_fin(c, "start angle", s->phi0) ||
	       ck_num(c, "purge angle", s->phi_purge) ||
	       ck_opt(c, "gas angle", s->phi_gas) ||
	       ck_fin(c, "success speed", s->omega_success) ||
	       ck_opt(c, "strobe speed", s->strobe_w) ? -1 : 0;
}

/* The air plant: which receiver is where in y (yb indexes it). */
static int
ck_plant(ck *c, const as_sim *s)
{
	int n = s->model->em.n;
	int two = s->p.tank_count >= 2;

	if (ck_int(c, "compressor mode", s->comp_mode, AS_COMP_OFF,
	           AS_COMP_AUTO) ||
	    ck_flag(c, "compressor running", s->comp_running) ||
	    ck_bits(c, "receivers full", s->comp_full, 3u) ||
	    ck_flag(c, "bottle carried", s->bottle_own) ||
	    ck_int(c, "receiver in use", s->recv_use, two ? 1 : 0, two ? 3 : 0) ||
	    ck_bits(c, "receivers drawn on", s->recv_drawn, 3u) ||
	    ck_range(c, "volume of the receiver apart (m3)", s->vol_b, 0, 1e6) ||
	    ck_range(c, "volume of receiver 1 (m3)", s->vol[0], 0, 1e6) ||
	    ck_range(c, "volume of receiver 2 (m3)", s->vol[1], 0, 1e6))
		return -1;
	/* one apart: its mass and temperature follow the cylinders' */
	if (s->recv_use == 1 || s->recv_use == 2)
		return ck_int(c, "index of the receiver apart", s->yb, Y_E0 + n,
		              Y_E0 + n) ||
		       ck_int(c, "state size", s->ny, Y_E0 + n + 2, Y_E0 + n + 2) ?
		       -1 : 0;
	return ck_int(c, "index of the receiver apart", s->yb, 0, 0) ||
	       ck_int(c, "state size", s->ny, Y_E0 + n, Y_E0 + n) ? -1 : 0;
}

static int
ck_slot(ck *c, const fault_slot *sl, int cylinders, int i)
{
	char why[200];

	if (img_check_fault(&sl->f, cylinders, why, sizeof why) != 0)
		return ck_bad(c, "fault slot %d: %s", i, why);
	if (ck_int(c, "fault slot's id", sl->id, 1, INT_MAX - 1) ||
	    ck_int(c, "fault slot's state", (long)sl->state, AS_FAULT_SCHEDULED,
	           AS_FAULT_ACTIVE) ||
	    ck_opt(c, "fault slot's due time", sl->t_due) ||
	    ck_opt(c, "fault slot's application time", sl->t_applied) ||
	    ck_num(c, "fault slot's clearing time", sl->t_clear) ||
	    ck_int(c, "fault slot's applications", sl->fired, 0, INT_MAX) ||
	    ck_int(c, "fault slot's receiver", sl->recv, 0, 2) ||
	    ck_flag(c, "fault slot's condition", sl->cond_prev) ||
	    ck_flag(c, "fault slot's new edge", sl->refire))
		return -1;
	return 0;
}

static int
ck_faults(ck *c, const as_sim *s)
{
	const faults_state *fs = &s->faults;
	int n = s->model->em.n;
	char w[64];

	if (ck_int(c, "faults", fs->n, 0, AS_MAX_FAULTS) ||
	    ck_int(c, "next fault id", fs->next_id, 1, INT_MAX - 1) ||
	    ck_flag(c, "faults changed", fs->dirty) ||
	    ck_flag(c, "faults held", fs->hold) ||
	    ck_bits(c, "base misfire", fs->base_misfire,
	            n >= 32 ? ~0u : (1u << n) - 1u) ||
	    ck_fin(c, "base ignition delay", fs->base_ignition_delay) ||
	    ck_fin(c, "base allocation q", fs->base_allocation_q) ||
	    ck_fin(c, "starter scale", fs->starter_scale) ||
	    ck_range(c, "leak (kg/s)", fs->leak, 0, 1e3) ||
	    ck_range(c, "leak of receiver 1 (kg/s)", fs->leak_r[0], 0, 1e3) ||
	    ck_range(c, "leak of receiver 2 (kg/s)", fs->leak_r[1], 0, 1e3) ||
	    ck_flag(c, "valve stuck", fs->valve_stuck) ||
	    ck_fin(c, "valve wanted", fs->valve_want) ||
	    ck_fin(c, "sensor noise", fs->sensor_noise) ||
	    ck_fin(c, "sensor bias", fs->sensor_bias) ||
	    ck_flag(c, "sensor dropout", fs->sensor_dropout))
		return -1;
	for (int i = 0; i < 5; i++)
		if (ck_fin(c, nth(w, sizeof w, "base friction scale", i),
		           fs->base_scale[i]))
			return -1;
	for (int i = 0; i < AS_MAX_CYLINDERS; i++)
		if (ck_range(c, nth(w, sizeof w, "fuel delay of cylinder", i + 1),
		             fs->fuel_delay[i], 0, 1e6))
			return -1;
	for (int i = 0; i < fs->n; i++)
		if (ck_slot(c, &fs->slot[i], n, i))
			return -1;
	return 0;
}

static int
ck_books(ck *c, const sim_books *b)
{
	return ck_num(c, "books opened", b->t0) ||
	       ck_num(c, "books receivers", b->recv0) ||
	       ck_num(c, "books air", b->air0) ||
	       ck_num(c, "books flows", b->flows) ||
	       ck_num(c, "books slack", b->slack) ||
	       ck_flag(c, "books end saved", b->end_saved) ? -1 : 0;
}

int
img_check_sim(const as_sim *s, char *err, size_t errlen)
{
	ck c = { err, errlen };
	char why[200];

	if (s->p.cylinders != s->model->em.n)
		return ck_bad(&c, "engine.cylinders is %d, its model's %d",
		              s->p.cylinders, s->model->em.n);
	if (img_check_params(&s->p, 0, why, sizeof why) != 0)
		return ck_bad(&c, "parameter %s", why);
	if (ck_str(&c, "scenario name", s->scenario, sizeof s->scenario) ||
	    ck_state(&c, s) || ck_actuator(&c, "release valve", &s->valve) ||
	    ck_seq(&c, &s->seq) || ck_gov(&c, &s->gov) || ck_ctl(&c, s) ||
	    ck_alarms(&c, &s->al) || ck_crank(&c, s) || ck_metrics(&c, &s->m) ||
	    ck_events(&c, s) || ck_bottle(&c, s) || ck_plant(&c, s) ||
	    ck_faults(&c, s) || ck_books(&c, &s->books))
		return -1;
	return 0;
}

int
img_check_scenario(const as_scenario *sc, char *err, size_t errlen)
{
	ck c = { err, errlen };
	char why[200];

	if (img_check_params(&sc->p, 1, why, sizeof why) != 0)
		return ck_bad(&c, "parameter %s", why);
	if (img_check_catalogue(&sc->cat, why, sizeof why) != 0)
		return ck_bad(&c, "%s", why);
	if (ck_str(&c, "name", sc->name, sizeof sc->name) ||
	    ck_str(&c, "folder", sc->dir, sizeof sc->dir) ||
	    ck_str(&c, "catalogue path", sc->catalogue_path,
	           sizeof sc->catalogue_path) ||
	    ck_int(&c, "prepared faults", sc->nfaults, 0, AS_MAX_FAULTS) ||
	    ck_int(&c, "next fault id", sc->next_fault_id, 0, INT_MAX - 1) ||
	    ck_flag(&c, "least start known", sc->least_known) ||
	    ck_num(&c, "least start pressure", sc->least_pa))
		return -1;
	for (int i = 0; i < sc->nfaults; i++) {
		if (ck_int(&c, "prepared fault's id", sc->fault_id[i], 1,
		           INT_MAX - 1))
			return -1;
		if (img_check_fault(&sc->faults[i], sc->p.cylinders, why,
		                    sizeof why) != 0)
			return ck_bad(&c, "prepared fault %d: %s", sc->fault_id[i],
			              why);
	}
	return 0;
}

/* The members checked above, in the struct's order (image_check.h). */
#define MB(f) { #f, offsetof(as_sim, f), sizeof(((as_sim *)0)->f) }
static const img_member sim_members[] = {
	MB(model), MB(p), MB(scenario), MB(ny), MB(t), MB(y), MB(f),
	MB(atol), MB(h), MB(steps), MB(rejects), MB(kept), MB(ext_rate),
	MB(air_last), MB(stuck), MB(dir),
	MB(cyl), MB(misfire), MB(valve), MB(seq), MB(gov), MB(ctl),
	MB(gas), MB(phi0), MB(phi_purge), MB(phi_gas), MB(omega_success),
	MB(p_break), MB(strobe_w), MB(al), MB(n_crank), MB(crank),
	MB(crank_next), MB(crank_base), MB(m), MB(n_events), MB(cap_events),
	MB(log_full), MB(events), MB(ev_seen), MB(pend), MB(bottle_starts),
	MB(bottle_failed), MB(bottle_purges), MB(repurge), MB(turning_gear),
	MB(shutdown), MB(phi_blow), MB(t_room), MB(air_final), MB(gw_level),
	MB(gw_on), MB(gw_t), MB(gw_lel), MB(comp_mode),
	MB(comp_running), MB(comp_full), MB(bottle_own), MB(recv_use),
	MB(recv_drawn), MB(yb), MB(vol_b), MB(vol), MB(faults), MB(books),
	MB(att),
};
#undef MB

const img_member *
img_sim_members(int *n)
{
	*n = (int)(sizeof sim_members / sizeof sim_members[0]);
	return sim_members;
}
