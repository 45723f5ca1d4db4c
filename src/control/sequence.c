/*
 * sequence.c - the start sequence state machine (Sections 2.1.3, 6.1.2).
 *
 * Once disengaged the starter stays out (its pinion is withdrawn); once on,
 * the fuel stays on until the start ends: the PLC latches both, so a speed
 * ripple around a threshold cannot make them chatter.
 *
 * When the starter comes out.  Eq. 2.2 reads the disengagement speed
 * alone, but the thesis defines omega_d as "the speed where we assume that
 * the torque from the combustion forces is large enough to accelerate the
 * engine, without the aid of the starting system" (Section 2.1.3), and
 * Chapter 6 orders the tasks so: purge at the fuel-on speed, fuel on, and
 * only then "accelerate the engine to the disengagement speed" (Control
 * Task 3, Section 6.6.2; objective 3 of Section 6.1, "after ignition").
 * Below the first combustion there is no such torque, so the speed means
 * nothing yet: the starter stays in until the engine has fired and runs
 * at omega_d or faster.  Read as the bare speed test, an on/off start
 * from a large bottle (100 m3 at 40 bar) passed 150 rpm at 2.85 s, still
 * purging, and the engine coasted without air or fuel to a stall at
 * 4.69 s, before the gas it was waiting for came; fuel-on alone would not
 * do either, since the gas reaches the cylinders the rack delay (1.6 s)
 * later, and the engine coasts through it just the same.  The starter's
 * own characteristic bounds the speed it drives to meanwhile (its torque
 * falls to nothing at its free speed), and an engine that never fires
 * ends on the failed-ignition rule or the time limit, which name the
 * trouble, rather than as a stall.
 */
#include "control/sequence.h"
#include "airstart/physics.h"

#include <math.h>
#include <stdio.h>
#include <string.h>


void
seq_init(seq *s)
{
	memset(s, 0, sizeof *s);
	s->state = AS_SEQ_READY;
	s->t_fo_speed = NAN;
	s->t_fuel_on = NAN;
	s->t_gas = NAN;
	s->t_gas_charge = NAN;
	s->t_ignition = NAN;
	s->t_changeover = NAN;
}

static unsigned
fail(seq *s, const char *reason)
{
	s->ended = 1;
	s->success = 0;
	s->state = AS_SEQ_FAILED;
	snprintf(s->reason, sizeof s->reason, "%s", reason);
	s->engaged = 0;
	s->fuel_on = 0;
	s->gas = 0;
	return SEQ_ACT_CLOSE_VALVE | SEQ_ACT_FUEL_OFF | SEQ_ACT_FAILURE;
}

int
seq_may_disengage(const seq *s)
{
	return s->engaged && s->fired && !s->ended;
}

/* The pinion out and the release valve shut, the engine on its own gas.
 * An engine that fired above the success speed too has left behind the
 * rising crossing the engine watches for (SEQ_SPEED_SUCCESS): it has
 * succeeded here. */
static unsigned
disengage(seq *s, const as_params *p, double omega)
{
	unsigned act = SEQ_ACT_DISENGAGE | SEQ_ACT_CLOSE_VALVE;

	s->engaged = 0;
	s->state = AS_SEQ_RUNNING;
	if (omega >= p->success_fraction * p->gov_speed) {
		s->ended = 1;
		s->success = 1;
		snprintf(s->reason, sizeof s->reason,
		         "running on its own at %.0f rpm", omega * AS_RPM);
		act |= SEQ_ACT_SUCCESS;
	}
	return act;
}

static unsigned
fuel_on(seq *s, double t)
{
	s->fuel_on = 1;
	s->t_fuel_on = t;
	s->state = AS_SEQ_FUEL_ON;
	return SEQ_ACT_FUEL_ON;
}

int
seq_changeover_pending(const seq *s, const as_params *p)
{
	return p->engine_fuel == AS_ENGINE_DUAL && s->ended && s->success &&
	       s->fuel_on && !s->on_gas && !s->blow;
}

unsigned
seq_feed(seq *s, const as_params *p, seq_input in, double t, double omega,
         const char *why)
{
	char buf[160];

	if (in == SEQ_CHANGEOVER) {
		if (!seq_changeover_pending(s, p))
			return 0;
		s->on_gas = 1;
		s->changeover_wait = 0;
		s->t_changeover = t;
		return SEQ_ACT_CHANGEOVER;
	}

	/* after a success the engine runs on its gas until the operator
	 * stops it; the start's outcome stays what it was */
	if (s->ended && in == SEQ_STOP && s->fuel_on) {
		s->fuel_on = 0;
		s->state = AS_SEQ_STOPPED;
		return SEQ_ACT_FUEL_OFF | SEQ_ACT_STOP_RUNNING;
	}
	if (s->ended && in != SEQ_START)
		return 0;
	/* a blow-through turns the engine on air alone: no fuel-on, and it
	 * ends when done or at the time limit, as a stop, not a failure */
	if (s->blow && (in == SEQ_PURGE_MET || in == SEQ_FUEL_TIMEOUT))
		return 0;
	if (s->blow && in == SEQ_SPEED_FUEL_ON) {
		if (!s->fo_speed_seen) {
			s->fo_speed_seen = 1;
			s->t_fo_speed = t;
		}
		return 0;
	}
	if (s->blow && (in == SEQ_TIME_LIMIT || in == SEQ_BLOW_DONE)) {
		unsigned act;

		if (in == SEQ_BLOW_DONE)
			snprintf(buf, sizeof buf, "blow-through done");
		else
			snprintf(buf, sizeof buf, "blow-through not done within "
			         "%.3g s (sequence.time_limit)", p->time_limit);
		act = fail(s, buf);
		s->success = in == SEQ_BLOW_DONE;
		s->state = AS_SEQ_STOPPED;
		return act;
	}
	switch (in) {
	case SEQ_START:
		seq_init(s);
		s->pressed = 1;
		s->engaged = 1;
		s->state = AS_SEQ_CRANKING;
		/* a diesel start, a dual-fuel one's too, has nothing to purge
		 * for: its fuel comes at the fuel-on speed */
		s->on_gas = p->engine_fuel == AS_ENGINE_GAS;
		s->purge_met = !s->on_gas;
		return SEQ_ACT_OPEN_VALVE;
	case SEQ_SPEED_FUEL_ON:
		if (!s->fo_speed_seen) {
			s->fo_speed_seen = 1;
			s->t_fo_speed = t;
			if (s->state == AS_SEQ_CRANKING)
				s->state = AS_SEQ_PURGING;
		}
		if (s->purge_met && !s->fuel_on)
			return fuel_on(s, t);
		return 0;
	case SEQ_PURGE_MET:
		s->purge_met = 1;
		if (!s->fuel_on && omega >= p->on_speed)
			return fuel_on(s, t);
		return 0;
	case SEQ_GAS_DUE:
		if (!s->fuel_on || s->gas)
			return 0;
		s->gas = 1;
		s->t_gas = t;
		return SEQ_ACT_GAS;
	case SEQ_GAS_CHARGE:
		if (s->gas && isnan(s->t_gas_charge))
			s->t_gas_charge = t;
		return 0;
	case SEQ_COMBUSTION:
		if (!s->fuel_on || s->fired)
			return 0;
		s->fired = 1;
		s->t_ignition = t;
		s->state = s->engaged ? AS_SEQ_FIRING : AS_SEQ_RUNNING;
		/* driven past omega_d before it fired: out now */
		if (s->engaged && omega >= p->disengage_speed)
			return disengage(s, p, omega);
		return 0;
	case SEQ_SPEED_DISENGAGE:
		if (!seq_may_disengage(s))
			return 0;
		return disengage(s, p, omega);
	case SEQ_SPEED_SUCCESS:
		if (s->engaged || !s->fired)
			return 0;
		s->ended = 1;
		s->success = 1;
		s->state = AS_SEQ_RUNNING;
		snprintf(s->reason, sizeof s->reason,
		         "running on its own at %.0f rpm", omega * AS_RPM);
		return SEQ_ACT_SUCCESS;
	case SEQ_SPEED_STALL:
		if (s->engaged)
			return 0;
		snprintf(buf, sizeof buf, "stall: speed fell below %.0f rpm after "
		         "disengagement", p->on_speed * AS_RPM);
		return fail(s, buf);
	case SEQ_CANNOT_MOVE:
		return fail(s, why ? why : "no break-away");
	case SEQ_FUEL_TIMEOUT:
		if (s->fuel_on)
			return 0;
		snprintf(buf, sizeof buf, "fuel-on not reached within %.3g s",
		         p->fuel_on_timeout);
		return fail(s, buf);
	case SEQ_TIME_LIMIT:
		snprintf(buf, sizeof buf, "%s not reached within %.3g s",
		         s->engaged ? "disengagement" : "running speed",
		         p->time_limit);
		return fail(s, buf);
	case SEQ_STOP: {
		unsigned act = fail(s, "stopped by the operator");
		s->state = AS_SEQ_STOPPED;
		return act;
	}
	case SEQ_IGNITION_TIMEOUT:
		if (!s->gas || s->fired)
			return 0;
		if (!s->on_gas && !isnan(s->t_gas_charge))
			snprintf(buf, sizeof buf, "failed ignition: no combustion "
			         "within %.3g s of the first charge of diesel: fuel "
			         "shut off", p->ignition_timeout);
		else if (!s->on_gas)
			snprintf(buf, sizeof buf, "failed ignition: diesel at the "
			         "injectors but no charge took it (below the fuel-on "
			         "speed): fuel shut off");
		else if (!isnan(s->t_gas_charge))
			snprintf(buf, sizeof buf, "failed ignition: no combustion "
			         "within %.3g s of the first charge of gas: gas shut "
			         "off; re-purge the exhaust manifold before the next "
			         "start", p->ignition_timeout);
		else
			snprintf(buf, sizeof buf, "failed ignition: gas at the "
			         "valves but no charge took it (below the fuel-on "
			         "speed): gas shut off; re-purge the exhaust manifold "
			         "before the next start");
		return fail(s, buf);
	case SEQ_BLOW_DONE:
		return 0;   /* only a blow-through, above */
	case SEQ_CHANGEOVER:
		return 0;   /* above: it comes after the start's end */
	}
	return 0;
}

double
seq_ignition_deadline(const seq *s, const as_params *p)
{
	double from;

	if (!s->gas || s->fired || s->ended)
		return INFINITY;
	/* the clock starts at the first charge of gas, and at the latest one
	 * revolution at the fuel-on speed after the gas reached the valves:
	 * by then a charge turning that fast has taken gas */
	from = s->t_gas + 2.0 * M_PI / p->on_speed;
	if (s->t_gas_charge < from)
		from = s->t_gas_charge;
	return from + p->ignition_timeout;
}
