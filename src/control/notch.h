/*
 * notch.h - the cascaded notch filter of Eq. 6.15 on the measured speed,
 * discretised at the controller's sample rate.
 *
 *   h(s) = prod_i (s^2 + 2 zn_i w_i s + w_i^2) / (s^2 + 2 zd_i w_i s + w_i^2)
 *
 * Three centres at the piston-torque frequency n w / 2 (Eq. 6.16) for the
 * speeds w_ref - A, w_ref, w_ref + A (80, 85, 90 rpm for the nominal
 * engine: A is the ripple bound of Eq. 6.17), so they follow the cylinder
 * count.  Each section is mapped by the bilinear (Tustin) transform
 * prewarped at its centre, so the discrete notch sits exactly on w_i.
 */
#ifndef AS_CONTROL_NOTCH_H
#define AS_CONTROL_NOTCH_H

#define NOTCH_SECTIONS 3

typedef struct biquad {
	double b0, b1, b2, a1, a2;   /* a0 = 1 */
	double s1, s2;               /* direct form II transposed state */
} biquad;

typedef struct notch {
	int n;                       /* sections in use, 0..NOTCH_SECTIONS */
	double t;                    /* s, sample time */
	double centre[NOTCH_SECTIONS]; /* rad/s, w_i of Eq. 6.15 */
	int primed;
	biquad sec[NOTCH_SECTIONS];
} notch;

/* Design the filter for an engine of `cylinders' around the speed
 * reference w_ref (rad/s) with ripple bound a (rad/s), sampled every t s.
 * A centre at or above the Nyquist frequency is left out (it could not be
 * seen in the samples anyway). */
typedef struct notch_damping {
	double zn;        /* numerator damping of every section */
	double zd_mid;    /* denominator damping of the middle centre */
	double zd_outer;  /* ... of the two outer centres */
} notch_damping;

void notch_design(notch *f, int cylinders, double w_ref, double a, double t,
                  const notch_damping *dmp);
/* One section with centre w0 (rad/s) and damping ratios zn, zd; used by
 * notch_design and by tests.  Returns 0, or -1 when w0 is not below the
 * Nyquist frequency. */
int notch_add(notch *f, double w0, double zn, double zd);
/* Filter one sample; the first sample sets the filter at rest on it (a
 * steady input passes unchanged, DC gain 1). */
double notch_step(notch *f, double x);
/* Gain |H(e^{j w t})| of the discrete filter at w rad/s. */
double notch_gain(const notch *f, double w);

#endif
