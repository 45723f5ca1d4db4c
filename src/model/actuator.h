/*
 * actuator.h - a delayed, rate-limited actuator (Section 4.3): the release
 * valve's opening, and the pressure-control valve's set point.
 *
 * A command issued at t takes effect at t + delay; from then the value moves
 * towards the commanded target at a constant rate (one for rising, one for
 * falling) and stops there.  The value is piecewise linear in time; its
 * kinks are the times returned by actuator_next_time, and the engine ends
 * an integration step on each of them, so the right-hand side stays smooth
 * within a step.
 */
#ifndef AS_MODEL_ACTUATOR_H
#define AS_MODEL_ACTUATOR_H

#define ACT_MAX_PENDING 256 /* a 0.2 s delay at a 1 ms controller sample holds 200 */

typedef struct actuator {
	double ts, xs;      /* current motion starts at time ts from value xs */
	double target;      /* and heads for target */
	double up_rate, down_rate;   /* units per second, > 0 */
	double delay;       /* s */
	int npend;          /* commands issued, not yet in effect (time order) */
	double pend_t[ACT_MAX_PENDING], pend_x[ACT_MAX_PENDING];
} actuator;

void actuator_init(actuator *a, double value, double up_rate,
                   double down_rate, double delay);
/* Command a new target at time t (takes effect at t + delay).  When the
 * queue is full the oldest pending command is dropped. */
void actuator_command(actuator *a, double t, double target);
/* Value at time t >= the last actuator_update time. */
double actuator_value(const actuator *a, double t);
/* The first kink strictly after t (a command coming into effect, or the
 * value reaching its target); INFINITY when none. */
double actuator_next_time(const actuator *a, double t);
/* Bring commands due at time t into effect.  Returns 1 when the value is
 * at its target at t and was moving just before (an end of travel). */
int actuator_update(actuator *a, double t);
/* Whether the value is moving or a command is pending. */
int actuator_busy(const actuator *a, double t);

#endif
