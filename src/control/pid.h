/*
 * pid.h - the discrete PID with limited derivative of Eq. 6.31, with an
 * optional anti-windup (the thesis's recommendation, Sections 7.3, 8.2).
 *
 *   u = -(Kp e + D + I),   alpha dD/dt + D = Kd de/dt,   dI/dt = KI e
 *
 * The minus sign is Eq. 6.23's: with the printed negative gains and
 * e = w_ref - w, a slow engine (e > 0) asks for positive starter torque.
 * Sampled every T seconds: the integral by forward Euler (the output at
 * t_k uses the error up to t_{k-1}, so a step's integral is exactly
 * KI E t_k), the derivative filter by backward Euler (stable for any T;
 * its jump on a step is Kd E / (alpha + T), never more than the Kd/alpha
 * high-frequency bound of Eq. 6.31).
 */
#ifndef AS_CONTROL_PID_H
#define AS_CONTROL_PID_H

typedef struct pid {
	double kp, kd, ki, alpha;  /* gains as printed; alpha in s */
	double t;                  /* s, sample time */
	int anti_windup;           /* conditional integration when saturated */
	int primed;                /* a previous error exists */
	double e_prev;             /* previous error */
	double d;                  /* filtered derivative term D */
	double integral;           /* integral term I (includes KI) */
	double u;                  /* last output before limits */
} pid;

/* Set the gains and sample time t > 0; zeroes the state. */
void pid_init(pid *c, double kp, double kd, double ki, double alpha,
              double t, int anti_windup);

/* One sample with error e.  lo <= hi are the output limits the actuator
 * can deliver now (for the anti-windup; ignored without it).  Returns the
 * unlimited output -(Kp e + D + I); the caller applies the limits.  The
 * first sample takes the derivative of e as zero (no kick on start). */
double pid_sample(pid *c, double e, double lo, double hi);

#endif
