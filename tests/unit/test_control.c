/*
 * test_control.c - the controllers and filters of Chapter 6 against
 * closed forms and limiting cases: the discrete PID (Eq. 6.31), its
 * anti-windup, the cascaded notch (Eq. 6.15), the allocation inverse
 * (Eq. 6.8), the sliding-mode law (Eqs. 6.35, 6.45), the Kalman filter,
 * and the controllers inside the engine (a copy continues bit for bit).
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"
#include "control/pid.h"
#include "control/notch.h"
#include "control/kalman.h"
#include "control/allocation.h"
#include "control/smc.h"
#include "sim/rng.h"

#include "sim/param_table.h"

/* The shipped notch damping (control.notch_*), from the parameter table. */
static notch_damping
shipped_damping(void)
{
	as_params p;

	params_defaults(&p);
	return (notch_damping){ p.notch_zn, p.notch_zd_mid, p.notch_zd_outer };
}
#define DAMPING (*(const notch_damping[]){ shipped_damping() })

#define T 0.01
#define KP (-105.0)
#define KD (-20.0)
#define KI (-16.0)
#define ALPHA 0.1
#define RPM_TO_RAD (2.0 * M_PI / 60.0)

static as_scenario *
nominal(void)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	if (!sc)
		fail_msg("%s", err);
	return sc;
}

/* A step E in the error from 0 at t = 0.  The discrete controller's
 * closed form: u_k = -(Kp E + KI E k T + Kd E / (alpha + T) r^k) with
 * r = alpha / (alpha + T); the continuous one (Eq. 6.31's step response)
 * -(Kp E + KI E t + Kd E / alpha exp(-t / alpha)) within the O(T / alpha)
 * of the discretisation. */
static void
pid_step_response(void **state)
{
	pid c;
	double e = 5.0, r = ALPHA / (ALPHA + T);

	(void)state;
	pid_init(&c, KP, KD, KI, ALPHA, T, 0);
	pid_sample(&c, 0.0, -INFINITY, INFINITY);   /* at rest: e = 0 */
	for (int k = 0; k < 300; k++) {
		double t = k * T, u = pid_sample(&c, e, -INFINITY, INFINITY);
		double disc = -(KP * e + KI * e * t + KD * e / (ALPHA + T) *
		                pow(r, k));
		double cont = -(KP * e + KI * e * t + KD * e / ALPHA *
		                exp(-t / ALPHA));

		assert_near(u, disc, 1e-9 * fabs(disc));
		assert_near(u, cont, fabs(KD * e / ALPHA) * T / ALPHA * 1.1);
	}
}

/* Eq. 6.31's derivative is limited: its high-frequency gain is Kd/alpha,
 * never the Kd/T of an unfiltered difference.  A step gives at most
 * |Kd| E / alpha, and an error alternating at the Nyquist frequency at
 * most |Kd| / alpha times its amplitude. */
static void
pid_derivative_limited(void **state)
{
	pid c;
	double e = 2.0, peak = 0.0;

	(void)state;
	pid_init(&c, 0.0, KD, 0.0, ALPHA, T, 0);
	pid_sample(&c, 0.0, -INFINITY, INFINITY);
	peak = fabs(pid_sample(&c, e, -INFINITY, INFINITY));
	assert_true(peak <= fabs(KD) * e / ALPHA);
	assert_true(peak > 0.8 * fabs(KD) * e / ALPHA);
	assert_true(peak < 0.1 * fabs(KD) * e / T);
	pid_init(&c, 0.0, KD, 0.0, ALPHA, T, 0);
	peak = 0.0;
	for (int k = 0; k < 2000; k++) {
		double u = pid_sample(&c, k % 2 ? e : -e, -INFINITY, INFINITY);
		if (k > 1000 && fabs(u) > peak)
			peak = fabs(u);
	}
	assert_true(peak <= fabs(KD) / ALPHA * e * (1.0 + 1e-12));
	assert_true(peak > 0.9 * fabs(KD) / ALPHA * e);
}

/* A saturated valve for 20 s: without anti-windup the integral grows as
 * KI e t; with it the integral stays where saturation found it, and it
 * integrates again once the error turns. */
static void
pid_anti_windup(void **state)
{
	pid plain, aw;
	double e = 50.0, hi = 1000.0;

	(void)state;
	pid_init(&plain, KP, KD, KI, ALPHA, T, 0);
	pid_init(&aw, KP, KD, KI, ALPHA, T, 1);
	for (int k = 0; k < 2000; k++) {
		pid_sample(&plain, e, 0.0, hi);
		pid_sample(&aw, e, 0.0, hi);
	}
	assert_near(plain.integral, KI * e * 2000 * T, 1e-6);
	assert_near(aw.integral, 0.0, 1e-12);
	/* error reversed: output far below the lower limit 0 pushes down,
	 * the integral is held there too; a small error inside the limits
	 * integrates */
	pid_sample(&aw, 1.0, -INFINITY, INFINITY);
	assert_near(aw.integral, KI * 1.0 * T, 1e-12);
}

/* The nominal notch: centres at n w / 2 for 80, 85, 90 rpm (Eq. 6.16);
 * at least 20 dB down on each, within 0.5 dB at a tenth and ten times it.
 * Ten times the centre is above the Nyquist frequency of a 10 ms sample,
 * so the pass band is checked on the same design sampled at 1 ms. */
static void
notch_centres_and_pass_band(void **state)
{
	notch f, fast;
	double w_ref = 85.0 * RPM_TO_RAD, a = 5.0 * RPM_TO_RAD;
	const double rpm[3] = { 80.0, 85.0, 90.0 };

	(void)state;
	notch_design(&f, 9, w_ref, a, T, &DAMPING);
	notch_design(&fast, 9, w_ref, a, 0.001, &DAMPING);
	assert_int_equal(f.n, 3);
	for (int i = 0; i < 3; i++) {
		double wc = 9.0 * rpm[i] * RPM_TO_RAD / 2.0;

		assert_near(f.centre[i], wc, 1e-12);
		assert_true(20.0 * log10(notch_gain(&f, wc)) <= -20.0);
		assert_true(20.0 * log10(notch_gain(&fast, wc)) <= -20.0);
		assert_true(fabs(20.0 * log10(notch_gain(&f, 0.1 * wc))) <= 0.5);
		assert_true(fabs(20.0 * log10(notch_gain(&fast, 0.1 * wc))) <= 0.5);
		assert_true(fabs(20.0 * log10(notch_gain(&fast, 10.0 * wc))) <= 0.5);
	}
	/* six cylinders: the centres follow the count */
	notch_design(&f, 6, w_ref, a, T, &DAMPING);
	assert_near(f.centre[1], 6.0 * w_ref / 2.0, 1e-12);
}

/* The same in the time domain, independent of notch_gain: a ripple at
 * the middle centre on top of a steady speed leaves at most a tenth of its
 * amplitude, and the steady speed passes unchanged from the first sample. */
static void
notch_time_domain(void **state)
{
	notch f;
	double w_ref = 85.0 * RPM_TO_RAD, a = 5.0 * RPM_TO_RAD;
	double wc = 9.0 * w_ref / 2.0, amp = 0.5, worst = 0.0;

	(void)state;
	notch_design(&f, 9, w_ref, a, T, &DAMPING);
	assert_near(notch_step(&f, w_ref), w_ref, 1e-12);
	for (int k = 1; k < 1000; k++) {
		double y = notch_step(&f, w_ref + amp * sin(wc * k * T));
		if (k > 500 && fabs(y - w_ref) > worst)
			worst = fabs(y - w_ref);
	}
	assert_true(worst < 0.1 * amp);
}

/* Allocation: P_d(h1(w, p), w) = p for pressures inside the table, at
 * speeds on and between the grid nodes, to the rounding of the linear
 * interpolation; and the limits of Eqs. 6.7 and 7.1. */
static void
allocation_round_trip(void **state)
{
	as_scenario *sc = nominal();
	const as_catalogue *c = &sc->cat;
	const double rpm[] = { 0.0, 37.5, 85.0, 87.3, 92.0 };
	double top = c->pressure[c->n_pressure - 1];

	(void)state;
	for (size_t i = 0; i < sizeof rpm / sizeof rpm[0]; i++) {
		double w = rpm[i] * RPM_TO_RAD;

		for (double p = 0.05e5; p <= top; p += 0.37e5) {
			double tau = cat_torque(c, w, p);
			assert_near(alloc_pressure(c, tau, w), p, 1e-6 * top);
		}
		/* q scales the set point (Eq. 7.1); P2 limits it (Eq. 6.7) */
		assert_near(alloc_setpoint(c, cat_torque(c, w, 5e5), w, 0.7, 30e5),
		            3.5e5, 1e-3);
		assert_near(alloc_setpoint(c, cat_torque(c, w, 20e5), w, 1.3, 24e5),
		            24e5, 1e-9);
	}
	assert_near(alloc_pressure(c, -5.0, 1.0), 0.0, 0.0);
	assert_near(alloc_setpoint(c, 1e9, 1.0, 1.0, 15e5), 15e5, 0.0);
	as_scenario_free(sc);
}

static const smc_gains smc_thesis = {
	0.3, 0.2, 0.1, 0.3, 390.0, 4900.0, 23000.0
};

/* Eq. 6.35: the correction opposes the error (e = w - w_ref: too fast
 * gives less torque), and is odd in e; with eps2 large Eq. 6.45 is linear,
 * tanh(e / eps2) ~ e / eps2, and the law is -(I L + (I K + sigma)
 * (1 + eps1) / eps2) e. */
static void
smc_sign_and_linear_limit(void **state)
{
	smc_gains g = smc_thesis;
	double rho1 = 1200.0, rho2 = smc_rho2(&g, 20.0, 84.0);

	(void)state;
	for (double e = -3.0; e <= 3.0; e += 0.25) {
		double u = smc_torque(&g, e, rho1, rho2);
		if (e > 0.0)
			assert_true(u < 0.0);
		if (e < 0.0)
			assert_true(u > 0.0);
		assert_near(u, -smc_torque(&g, -e, rho1, rho2), 1e-9);
	}
	g.eps2 = 1e4;
	for (double e = -3.0; e <= 3.0; e += 0.5) {
		double lin = -(g.inertia * g.l + (g.inertia * g.k + rho1 + rho2) *
		               (1.0 + g.eps1) / g.eps2) * e;
		assert_near(smc_torque(&g, e, rho1, rho2), lin, 1e-6 * fabs(lin) +
		            1e-12);
	}
}

/* Eq. 6.13's bound: 1.5 tau_p,a over the first revolution, about 1.1
 * tau_p,a until the purge angle, tau_c,a added after it. */
static void
smc_bound_shape(void **state)
{
	const smc_gains *g = &smc_thesis;

	(void)state;
	assert_near(smc_rho2(g, 2.0, 84.0), 1.5 * 4900.0, 0.01 * 4900.0);
	assert_near(smc_rho2(g, 40.0, 84.0), 1.1 * 4900.0, 1e-6);
	assert_near(smc_rho2(g, 100.0, 84.0), 1.1 * 4900.0 + 23000.0, 1e-6);
}

/* The Kalman filter's constant-acceleration model tracks a speed ramp
 * without lag once settled, and averages a ripple down. */
static void
kalman_tracks_ramp(void **state)
{
	kalman k;
	double a = 5.0 * RPM_TO_RAD, slope = 4.0, worst = 0.0;

	(void)state;
	kalman_init(&k, T, a, 0.0, 3.0);
	for (int i = 0; i < 3000; i++) {
		double w = 1.0 + slope * i * T, x = kalman_step(&k, w);
		if (i > 2500 && fabs(x - w) > worst)
			worst = fabs(x - w);
	}
	assert_true(worst < 1e-6);
	assert_near(k.x[1], slope, 1e-6);
	/* a 38 rad/s ripple of amplitude A is cut to well under A / 4 */
	kalman_init(&k, T, a, 0.0, 3.0);
	worst = 0.0;
	for (int i = 0; i < 3000; i++) {
		double x = kalman_step(&k, 9.0 + a * sin(38.0 * i * T));
		if (i > 2000 && fabs(x - 9.0) > worst)
			worst = fabs(x - 9.0);
	}
	assert_true(worst < 0.25 * a);
}

/* The sensor noise's draws (the library's one generator, sim/rng.c, on
 * its sensor stream): deterministic for a seed, mean 0 and variance 1. */
static void
noise_gauss_moments(void **state)
{
	rng_state s1, s2;
	double sum = 0.0, sq = 0.0;
	int n = 200000;

	(void)state;
	rng_seed(&s1, 42, RNG_STREAM_SENSOR);
	rng_seed(&s2, 42, RNG_STREAM_SENSOR);
	for (int i = 0; i < n; i++) {
		double x = rng_normal(&s1);
		assert_true(x == rng_normal(&s2));
		sum += x;
		sq += x * x;
	}
	assert_near(sum / n, 0.0, 0.01);
	assert_near(sq / n, 1.0, 0.01);
}

/* Every controller mode starts the nominal engine; a copy taken mid-start
 * (controller, filter, noise generator and set point queue inside the
 * struct) ends with the same numbers bit for bit. */
static void
modes_start_and_copy(void **state)
{
	static const char *const modes[] = { "dual", "pid", "pid-aw", "smc" };
	char err[256];

	(void)state;
	for (size_t i = 0; i < sizeof modes / sizeof modes[0]; i++) {
		as_scenario *sc = nominal();
		as_sim *s, *d;

		assert_int_equal(as_scenario_set(sc, "control.mode", modes[i],
		                                 err, sizeof err), 0);
		assert_int_equal(as_scenario_set(sc, "control.sensor_noise", "1",
		                                 err, sizeof err), 0);
		s = as_sim_new(sc, err, sizeof err);
		assert_non_null(s);
		assert_int_equal(as_sim_start(s, err, sizeof err), 0);
		as_sim_run(s, AS_RUN_TIME, 2.5, 0, err, sizeof err);
		d = as_sim_dup(s);
		as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
		as_sim_run(d, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
		assert_int_equal(as_sim_metrics(s)->success, 1);
		assert_true(as_sim_metrics(s)->air_used_kg ==
		            as_sim_metrics(d)->air_used_kg);
		assert_true(as_sim_metrics(s)->t_end_s == as_sim_metrics(d)->t_end_s);
		assert_true(as_sim_metrics(s)->effort_bar_s > 0.0);
		as_sim_free(s);
		as_sim_free(d);
		as_scenario_free(sc);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(pid_step_response),
		cmocka_unit_test(pid_derivative_limited),
		cmocka_unit_test(pid_anti_windup),
		cmocka_unit_test(notch_centres_and_pass_band),
		cmocka_unit_test(notch_time_domain),
		cmocka_unit_test(allocation_round_trip),
		cmocka_unit_test(smc_sign_and_linear_limit),
		cmocka_unit_test(smc_bound_shape),
		cmocka_unit_test(kalman_tracks_ramp),
		cmocka_unit_test(noise_gauss_moments),
		cmocka_unit_test(modes_start_and_copy),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
