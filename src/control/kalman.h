/*
 * kalman.h - a Kalman filter on the measured speed, the alternative to the
 * notch filter that the thesis recommends (Sections 6.5, 6.9.3, 8.2).
 *
 * Model: speed w and acceleration a, a driven by white jerk (a constant-
 * acceleration model), sampled every t s:
 *   x_{k+1} = [1 t; 0 1] x_k + w_k,  Q = q [t^3/3 t^2/2; t^2/2 t]
 *   y_k = w_k + v_k,                  R = r
 * The piston-torque ripple (zero mean, Section 6.4.2) and the sensor noise
 * are the measurement noise: r = A^2 / 2 + sigma^2 for a ripple of
 * amplitude A.  q is set from the wanted bandwidth b: the steady-state
 * filter of this model has its poles at the natural frequency
 * (q / (r t))^(1/4), so q = b^4 r t.  A ramp in speed (constant
 * acceleration) is tracked without lag in steady state.
 */
#ifndef AS_CONTROL_KALMAN_H
#define AS_CONTROL_KALMAN_H

typedef struct kalman {
	double t, q, r;
	int primed;
	double x[2];        /* rad/s, rad/s^2 */
	double p[2][2];     /* covariance */
} kalman;

/* Sample time t (s), ripple amplitude a and noise sigma (rad/s, giving
 * r), bandwidth b (rad/s, giving q). */
void kalman_init(kalman *k, double t, double a, double sigma, double b);
/* One measurement; returns the estimated speed.  The first measurement
 * sets the speed (acceleration 0). */
double kalman_step(kalman *k, double y);

#endif
