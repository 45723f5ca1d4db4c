/*
 * smc.h - the continuous sliding-mode speed controller of Section 6.9:
 * the control law Eq. 6.35 with sigma = I0 rho (Eq. 6.40), the bounds of
 * Eqs. 6.10, 6.13 and 6.14, and the smoothed switch of Eq. 6.45.
 *
 *   tau_e = -I^ L e - (I^ K + sigma) Psi(e),   e = w - w_ref
 *   Psi(e) = (1 + eps1) tanh(e / eps2)
 *   sigma = I0 rho = rho1(w) + rho2(phi)       (Eqs. 6.14, 6.40)
 *
 * Note the error sign: Section 6.9 uses e = w - w_ref, the opposite of the
 * PID's.  The switch gain sigma does not depend on I0: it cancels.
 */
#ifndef AS_CONTROL_SMC_H
#define AS_CONTROL_SMC_H

typedef struct smc_gains {
	double k;          /* rad/s^2 */
	double l;          /* 1/s */
	double eps1;       /* - */
	double eps2;       /* rad/s */
	double inertia;    /* kg m^2, I^ */
	double piston_amp; /* N m, tau_p,a */
	double comb_amp;   /* N m, tau_c,a */
} smc_gains;

/* Piston-torque bound rho2 of Eq. 6.13, N m, at the crank angle phi (rad)
 * turned since the start, with the purge angle phi_p (rad since the start,
 * Eq. 6.2).  The thesis prints the combustion term as
 * 1 / (1 + exp(-6 (phi + 84))), which is 1 from the first degree on; its
 * own text says the combustion bound applies from phi >= phi_p, and phi_p of
 * the nominal engine is 83.8 rad: read as exp(-6 (phi - phi_p)). */
double smc_rho2(const smc_gains *g, double phi, double phi_p);

/* Control law Eq. 6.35: desired starter torque, N m (may be negative; the
 * starter gives only positive torque, the caller limits it), for the error
 * e = w - w_ref (rad/s) and the friction bound rho1 (N m, Eq. 6.10). */
double smc_torque(const smc_gains *g, double e, double rho1, double rho2);

#endif
