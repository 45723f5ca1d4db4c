/*
 * faults.c - the instructor's malfunctions: a fixed table of faults inside
 * the simulation, each applied now, at a time or on an event, for a while
 * or until cleared, and the effects they have on the model.
 *
 * No heap: the table is part of struct as_sim, so a copy of the simulation
 * carries its faults and continues bit for bit.  Nothing here logs or
 * refreshes the derivative: the table reports the events it wants logged
 * (fault_report) and the engine (engine_faults.c) logs them once the
 * table is through, so no event reaches the table while it is looping.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/units.h"

#define TIME_EPS 1e-12
#define LEAK_FADE 0.2e5   /* Pa gauge over which a leak dies out, at least */

#define SENSOR_MAX_RPM 100.0   /* as control.sensor_noise allows */

static double *
scale_field(as_params *p, int term)
{
	switch (term) {
	case AS_FT_STATIC: return &p->f_static_scale;
	case AS_FT_COULOMB: return &p->f_coulomb_scale;
	case AS_FT_VISCOUS: return &p->f_viscous_scale;
	case AS_FT_STRIBECK: return &p->f_stribeck_scale;
	default: return &p->f_scale;
	}
}

static void
valve_hold(as_sim *s, double x)
{
	actuator_init(&s->valve, x, 1.0 / s->p.valve_open_time,
	              1.0 / s->p.valve_close_time, s->p.valve_delay);
}

/*
 * Everything a fault changes is recomputed from the base values and the
 * active faults in id order: scales multiply, leaks add, and for the valve
 * and the ignition delay the latest fault wins.  A valve that comes unstuck
 * starts from where it was held towards what the sequence last asked for.
 */
static void
update_effects(as_sim *s)
{
	faults_state *fs = &s->faults;
	int i, t, stuck = 0, was_stuck = fs->valve_stuck;
	double valve_at = 0.0, x;

	s->misfire = fs->base_misfire;
	for (t = 0; t < 5; t++)
		*scale_field(&s->p, t) = fs->base_scale[t];
	s->p.ignition_delay = fs->base_ignition_delay;
	s->p.allocation_q = fs->base_allocation_q;
	fs->starter_scale = 1.0;
	fs->leak = 0.0;
	fs->leak_r[0] = fs->leak_r[1] = 0.0;
	fs->sensor_noise = 0.0;
	fs->sensor_bias = 0.0;
	fs->sensor_dropout = 0;
	memset(fs->fuel_delay, 0, sizeof fs->fuel_delay);
	for (i = 0; i < fs->n; i++) {
		const as_fault *f = &fs->slot[i].f;

		if (fs->slot[i].state != AS_FAULT_ACTIVE)
			continue;
		switch (f->kind) {
		case AS_FAULT_MISFIRE:
			s->misfire |= f->cylinders;
			break;
		case AS_FAULT_FRICTION:
			*scale_field(&s->p, f->term) *= f->value;
			break;
		case AS_FAULT_STARTER_WEAR:
			fs->starter_scale *= f->value;
			break;
		case AS_FAULT_VALVE_STUCK:
			stuck = 1;
			valve_at = f->value;
			break;
		case AS_FAULT_LEAK:
			fs->leak += f->value;
			fs->leak_r[fs->slot[i].recv == 2] += f->value;
			break;
		case AS_FAULT_IGNITION_DELAY:
			s->p.ignition_delay = f->value;
			break;
		case AS_FAULT_SENSOR:
			/* independent noise sources add in quadrature */
			if (f->term == AS_SENSOR_NOISE)
				fs->sensor_noise = hypot(fs->sensor_noise, f->value);
			else if (f->term == AS_SENSOR_BIAS)
				fs->sensor_bias += f->value;
			else
				fs->sensor_dropout = 1;
			break;
		case AS_FAULT_ALLOCATION:
			s->p.allocation_q = f->value;
			break;
		case AS_FAULT_FUEL_DELAY:
			/* per cylinder, the latest fault wins, as the ignition
			 * delay's does */
			for (t = 0; t < AS_MAX_CYLINDERS; t++)
				if (f->cylinders >> t & 1u)
					fs->fuel_delay[t] = f->value;
			break;
		default:
			break;
		}
	}
	fs->valve_stuck = stuck;
	if (stuck) {
		valve_hold(s, valve_at);
	} else if (was_stuck) {
		x = actuator_value(&s->valve, s->t);
		valve_hold(s, x);
		if (x != fs->valve_want)
			actuator_command(&s->valve, s->t, fs->valve_want);
	}
	fs->dirty = 1;   /* the engine refreshes the derivative */
}

/* An application or removal, for the engine to log. */
static void
note_change(fault_report *rep, const fault_slot *sl, int cleared,
            const char *why)
{
	fault_note *n;
	char d[96];

	if (rep->n == FAULT_REPORT_MAX)
		return;   /* cannot happen: two per slot at most */
	n = &rep->note[rep->n++];
	as_fault_describe(&sl->f, d, sizeof d);
	n->kind = cleared ? AS_EV_FAULT_CLEARED : AS_EV_FAULT;
	if (cleared)
		snprintf(n->text, sizeof n->text, "#%d %s %s", sl->id, d, why);
	else
		snprintf(n->text, sizeof n->text, "#%d %s", sl->id, d);
}

/* Apply sl now; a fault with 'every' applied again starts its duration
 * again. */
static void
activate(as_sim *s, fault_slot *sl, fault_report *rep)
{
	sl->state = AS_FAULT_ACTIVE;
	/* a leak belongs to the receiver it was given on (term: 1, 2), or
	 * else to the one in use when it begins */
	if (sl->f.kind == AS_FAULT_LEAK && (sl->f.term == 1 || sl->f.term == 2))
		sl->recv = sl->f.term;
	else
		sl->recv = s->recv_use == 2 ? 2 : 1;
	sl->refire = 0;
	sl->fired++;
	sl->t_applied = s->t;
	sl->t_due = NAN;
	sl->t_clear = sl->f.duration > 0.0 ? s->t + sl->f.duration : INFINITY;
	note_change(rep, sl, 0, "");
}

static void
remove_slot(as_sim *s, int i)
{
	faults_state *fs = &s->faults;

	memmove(&fs->slot[i], &fs->slot[i + 1],
	        (size_t)(fs->n - i - 1) * sizeof fs->slot[0]);
	fs->n--;
}

static int
check_range(const char *what, double v, double lo, double hi, char *err,
            size_t errlen)
{
	if (isfinite(v) && v >= lo && v <= hi)
		return 0;
	snprintf(err, errlen, "%s %g is out of range; allowed %g .. %g", what,
	         v, lo, hi);
	return -1;
}

/* A speed v (rad/s) within lo .. hi rpm.  The limits are converted to
 * rad/s the way a typed value is (units.c: x 2 pi / 60), never v back to
 * rpm: 100 rpm typed is 10.471975511965978 rad/s, which times 30 / pi
 * gives 100.00000000000001 and was refused as above the 100 allowed
 * (property test, seed 11, scenario 45571). */
static int
check_rpm(const char *what, double v, double lo, double hi, char *err,
          size_t errlen)
{
	if (isfinite(v) && v >= U_RPM(lo) && v <= U_RPM(hi))
		return 0;
	/* enough digits that a value just past a limit does not read as it */
	snprintf(err, errlen, "%s %.10g is out of range; allowed %g .. %g",
	         what, v * AS_RPM, lo, hi);
	return -1;
}

int
as_fault_check(const as_fault *f, int cylinders, char *err, size_t errlen)
{
	unsigned all = cylinders >= 32 ? ~0u : (1u << cylinders) - 1u;

	switch (f->kind) {
	case AS_FAULT_MISFIRE:
	case AS_FAULT_FUEL_DELAY:
		if (f->cylinders == 0 || (f->cylinders & ~all) != 0) {
			snprintf(err, errlen, "%s: cylinders are 1 .. %d on "
			         "this engine", as_fault_kind_name(f->kind),
			         cylinders);
			return -1;
		}
		if (f->kind == AS_FAULT_MISFIRE)
			return 0;
		/* a start's gas comes well within a minute of fuel-on; a
		 * delay of zero would change nothing */
		return check_range("fuel delay (s)", f->value, 0.001, 60, err,
		                   errlen);
	case AS_FAULT_FRICTION:
		if (f->term < AS_FT_ALL || f->term > AS_FT_STRIBECK) {
			snprintf(err, errlen, "friction: unknown term");
			return -1;
		}
		return check_range("friction scale", f->value, 0, 10, err,
		                   errlen);
	case AS_FAULT_STARTER_WEAR:
		return check_range("starter-wear scale", f->value, 0, 1, err,
		                   errlen);
	case AS_FAULT_VALVE_STUCK:
		return check_range("valve opening", f->value, 0, 1, err, errlen);
	case AS_FAULT_LEAK:
		return check_range("leak rate (kg/s)", f->value, 0, 10, err,
		                   errlen);
	case AS_FAULT_IGNITION_DELAY:
		return check_range("ignition delay (s)", f->value, 0, 30, err,
		                   errlen);
	case AS_FAULT_SENSOR:
		/* checked in rpm, the unit an operator gives them in */
		if (f->term == AS_SENSOR_NOISE)
			return check_rpm("sensor noise SD (rpm)", f->value, 0,
			                 SENSOR_MAX_RPM, err, errlen);
		if (f->term == AS_SENSOR_BIAS)
			return check_rpm("sensor bias (rpm)", f->value,
			                 -SENSOR_MAX_RPM, SENSOR_MAX_RPM, err,
			                 errlen);
		if (f->term == AS_SENSOR_DROPOUT)
			return 0;
		snprintf(err, errlen, "sensor: unknown fault");
		return -1;
	case AS_FAULT_ALLOCATION:
		/* the range of control.allocation_q */
		return check_range("allocation q", f->value, 0.1, 10, err,
		                   errlen);
	default:
		snprintf(err, errlen, "unknown fault kind");
		return -1;
	}
}

static int
check_trigger(const as_sim *s, const as_fault *f, char *err, size_t errlen)
{
	if (check_range("duration (s)", f->duration, 0, 1e6, err, errlen))
		return -1;
	switch (f->trigger) {
	case AS_TRIG_NOW:
		return 0;
	case AS_TRIG_AT:
		if (check_range("time (s)", f->at, 0, 1e6, err, errlen))
			return -1;
		if (f->at < s->t - TIME_EPS) {
			snprintf(err, errlen, "at %g s is past: the simulation is "
			         "at %.3f s", f->at, s->t);
			return -1;
		}
		return 0;
	case AS_TRIG_ON:
		if ((int)f->on < 0 || f->on >= AS_EV_COUNT ||
		    f->on == AS_EV_FAULT || f->on == AS_EV_FAULT_CLEARED) {
			snprintf(err, errlen, "a fault cannot wait for that event");
			return -1;
		}
		return check_range("delay (s)", f->at, 0, 1e6, err, errlen);
	case AS_TRIG_WHEN:
		return faults_when_check(&f->when, err, errlen);
	default:
		snprintf(err, errlen, "unknown trigger");
		return -1;
	}
}

void
faults_init(as_sim *s)
{
	faults_state *fs = &s->faults;
	int t;

	memset(fs, 0, sizeof *fs);
	fs->next_id = 1;
	fs->base_misfire = s->misfire;
	for (t = 0; t < 5; t++)
		fs->base_scale[t] = *scale_field(&s->p, t);
	fs->base_ignition_delay = s->p.ignition_delay;
	fs->base_allocation_q = s->p.allocation_q;
	fs->starter_scale = 1.0;
}

int
faults_fire(as_sim *s, fault_report *rep)
{
	faults_state *fs = &s->faults;
	int i, changed = 0;

	faults_watch(s);
	for (i = 0; i < fs->n; i++) {
		fault_slot *sl = &fs->slot[i];

		if ((sl->state != AS_FAULT_ACTIVE && !isnan(sl->t_due) &&
		     sl->t_due <= s->t + TIME_EPS) ||
		    (sl->state == AS_FAULT_ACTIVE && sl->refire)) {
			activate(s, sl, rep);
			changed = 1;
		}
	}
	for (i = 0; i < fs->n; i++) {
		fault_slot *sl = &fs->slot[i];

		if (sl->state != AS_FAULT_ACTIVE ||
		    sl->t_clear > s->t + TIME_EPS)
			continue;
		note_change(rep, sl, 1, "expired");
		changed = 1;
		if (sl->f.trigger == AS_TRIG_WHEN && sl->f.when.every) {
			/* back to waiting for the condition's next edge */
			sl->state = AS_FAULT_SCHEDULED;
			sl->t_due = sl->t_applied = NAN;
			sl->t_clear = INFINITY;
		} else {
			remove_slot(s, i--);
		}
	}
	if (changed)
		update_effects(s);
	return changed;
}

double
faults_next_time(const as_sim *s)
{
	const faults_state *fs = &s->faults;
	double next = INFINITY, t;
	int i;

	for (i = 0; i < fs->n; i++) {
		t = fs->slot[i].state == AS_FAULT_ACTIVE ? fs->slot[i].t_clear :
		    fs->slot[i].t_due;
		if (t > s->t + TIME_EPS && t < next)
			next = t;
	}
	return next;
}

void
faults_on_event(as_sim *s, as_event_kind k)
{
	faults_state *fs = &s->faults;
	int i;

	for (i = 0; i < fs->n; i++) {
		fault_slot *sl = &fs->slot[i];

		if (sl->state == AS_FAULT_SCHEDULED &&
		    sl->f.trigger == AS_TRIG_ON && sl->f.on == k) {
			sl->state = AS_FAULT_ARMED;
			sl->t_due = s->t + sl->f.at;
			fs->dirty = 1;
		}
	}
	faults_watch(s);   /* an event atom may have turned a condition */
}

int
faults_fuel_held(const as_sim *s, int i)
{
	double d = s->faults.fuel_delay[i];

	return d > 0.0 && !(s->t >= s->seq.t_gas + d - TIME_EPS);
}

void
faults_valve_command(as_sim *s, double target)
{
	s->faults.valve_want = target;
	if (!s->faults.valve_stuck)
		actuator_command(&s->valve, s->t, target);
}

/*
 * The leak is a rate in kg/s that must die out as the bottle reaches
 * atmosphere.  It does so linearly over a band of pressure above it, and
 * the band's width sets how fast the bottle settles at its end: in the
 * band d(leak)/dm = (L / w) dp/dm = L R T / (w V), so the excess air
 * drains with the time constant tau = w V / (L R T).  With the band a
 * fixed 0.2 bar, a kg/s leak in a bottle of a litre has tau ~ 1e-4 s,
 * while the stepper takes steps of up to 0.1 s at rest (MAX_STEP_TIME):
 * the explicit Dormand-Prince step is then far outside its stability
 * (|h lambda| < 3.3), and the error control only holds the mass to its
 * tolerance by letting the state chatter across the band's lower corner,
 * so that a step with both ends below atmosphere (no leak there) had
 * stages above it that leaked.  The receivers lost air no end rate
 * accounts for, and the air books (invariants.c) broke (property test,
 * seed 11: scenarios 50847, 52758, 59965, each against a compressor's
 * trickle that held the bottle at its equilibrium in the band).
 *
 * So the band is never narrower than the width that gives tau of
 * LEAK_TAU_MIN = the longest step: h lambda <= 1 for every step, where
 * the step's amplification (1 + z + ... + z^6/600, z = h lambda in
 * [-1, 0]) is positive and below one, so the pressure settles onto its
 * end without overshoot and never crosses the corner within a step.  In
 * the band the leak is then (p - p_atm) V / (R T tau): the air above an
 * atmosphere's worth draining with the time constant tau.  A leak of
 * ordinary size in a ship's bottle (under ~2 kg/s per m3 at 300 K) keeps
 * the 0.2 bar band and its behaviour exactly; only a leak that would
 * empty its bottle's last air in well under a step gets the wider band.
 */
#define LEAK_TAU_MIN 0.1   /* s: the stepper's longest step */

double
faults_leak(const as_sim *s, double p_tank, double t_tank)
{
	return faults_leak_at(s, s->faults.leak, p_tank, t_tank,
	                      s->p.tank_volume);
}

double
faults_leak_at(const as_sim *s, double rate, double p_tank, double t_tank,
               double vol)
{
	double width, g;

	width = rate * s->p.gas_constant * t_tank * LEAK_TAU_MIN / vol;
	if (!(width > LEAK_FADE))
		width = LEAK_FADE;
	g = (p_tank - s->p.p_atm_abs) / width;
	if (g <= 0.0)
		return 0.0;
	return rate * (g < 1.0 ? g : 1.0);
}

int
faults_insert(as_sim *s, int id, const as_fault *f, char *err,
              size_t errlen)
{
	faults_state *fs = &s->faults;
	fault_slot *sl;
	int i, at;

	if (as_fault_check(f, s->p.cylinders, err, errlen) ||
	    check_trigger(s, f, err, errlen))
		return -1;
	if (fs->n == AS_MAX_FAULTS) {
		snprintf(err, errlen, "at most %d faults at a time; 'clear' "
		         "one first", AS_MAX_FAULTS);
		return -1;
	}
	if (id < 1) {
		snprintf(err, errlen, "fault id %d; ids are 1 or more", id);
		return -1;
	}
	/* the table stays in id order, whatever order ids come in */
	for (at = 0; at < fs->n && fs->slot[at].id < id; at++)
		;
	if (at < fs->n && fs->slot[at].id == id) {
		snprintf(err, errlen, "fault #%d exists already", id);
		return -1;
	}
	for (i = fs->n; i > at; i--)
		fs->slot[i] = fs->slot[i - 1];
	fs->n++;
	sl = &fs->slot[at];
	memset(sl, 0, sizeof *sl);
	sl->id = id;
	sl->f = *f;
	sl->state = AS_FAULT_SCHEDULED;
	sl->t_due = f->trigger == AS_TRIG_NOW ? s->t :
	            f->trigger == AS_TRIG_AT ? f->at : NAN;   /* ON, WHEN */
	sl->t_applied = NAN;
	sl->t_clear = INFINITY;
	if (id >= fs->next_id)
		fs->next_id = id + 1;
	return id;
}

int
faults_remove(as_sim *s, int id, fault_report *rep, char *err,
              size_t errlen)
{
	faults_state *fs = &s->faults;
	int i, n = 0, active = 0;

	for (i = 0; i < fs->n; i++) {
		fault_slot *sl = &fs->slot[i];

		if (id != -1 && sl->id != id)
			continue;
		active |= sl->state == AS_FAULT_ACTIVE;
		note_change(rep, sl, 1, sl->state == AS_FAULT_ACTIVE ? "cleared" :
		            "cancelled");
		remove_slot(s, i--);
		n++;
	}
	if (n == 0 && id != -1) {
		snprintf(err, errlen, "no fault #%d; 'faults' lists them", id);
		return -1;
	}
	if (active)
		update_effects(s);
	rep->changed = active;
	return n;
}

int
as_sim_fault_count(const as_sim *s)
{
	return s->faults.n;
}

int
as_sim_fault_at(const as_sim *s, int i, as_fault_info *out)
{
	const fault_slot *sl;

	if (i < 0 || i >= s->faults.n)
		return -1;
	sl = &s->faults.slot[i];
	out->id = sl->id;
	out->f = sl->f;
	out->state = sl->state;
	out->t_due = sl->t_due;
	out->t_applied = sl->t_applied;
	out->t_clear = sl->t_clear;
	out->cond_true = sl->f.trigger == AS_TRIG_WHEN && sl->cond_prev;
	out->fired = sl->fired;
	return 0;
}

int
as_sim_fault_find(const as_sim *s, int id, as_fault_info *out)
{
	int i;

	for (i = 0; i < s->faults.n; i++)
		if (s->faults.slot[i].id == id)
			return as_sim_fault_at(s, i, out);
	return -1;
}

void
as_fault_describe(const as_fault *f, char *buf, size_t len)
{
	size_t used;
	int i, first = 1;

	switch (f->kind) {
	case AS_FAULT_MISFIRE:
	case AS_FAULT_FUEL_DELAY:
		used = (size_t)snprintf(buf, len, "%s ",
		                        as_fault_kind_name(f->kind));
		for (i = 0; i < 32 && used < len; i++) {
			if (!(f->cylinders >> i & 1u))
				continue;
			used += (size_t)snprintf(buf + used, len - used, "%s%d",
			                         first ? "" : ",", i + 1);
			first = 0;
		}
		if (f->kind == AS_FAULT_FUEL_DELAY && used < len)
			snprintf(buf + used, len - used, " by %g s", f->value);
		return;
	case AS_FAULT_FRICTION:
		snprintf(buf, len, "friction %s x%g",
		         as_friction_term_name(f->term), f->value);
		return;
	case AS_FAULT_STARTER_WEAR:
		snprintf(buf, len, "starter-wear x%g (%.0f %% torque lost)",
		         f->value, (1.0 - f->value) * 100.0);
		return;
	case AS_FAULT_VALVE_STUCK:
		if (f->value == 1.0)
			snprintf(buf, len, "valve stuck open");
		else if (f->value == 0.0)
			snprintf(buf, len, "valve stuck closed");
		else
			snprintf(buf, len, "valve stuck at %g %%",
			         f->value * 100.0);
		return;
	case AS_FAULT_LEAK:
		if (f->term == 1 || f->term == 2)
			snprintf(buf, len, "leak %g kg/s from receiver %d",
			         f->value, f->term);
		else
			snprintf(buf, len, "leak %g kg/s from the bottle",
			         f->value);
		return;
	case AS_FAULT_IGNITION_DELAY:
		snprintf(buf, len, "ignition-delay %g s", f->value);
		return;
	case AS_FAULT_SENSOR:
		if (f->term == AS_SENSOR_DROPOUT)
			snprintf(buf, len, "sensor dropout (reading held)");
		else
			snprintf(buf, len, "sensor %s %s%.4g rpm",
			         as_sensor_fault_name(f->term),
			         f->term == AS_SENSOR_BIAS && f->value >= 0 ? "+" :
			         "", f->value * AS_RPM);
		return;
	case AS_FAULT_ALLOCATION:
		snprintf(buf, len, "allocation q %g", f->value);
		return;
	default:
		snprintf(buf, len, "?");
		return;
	}
}
