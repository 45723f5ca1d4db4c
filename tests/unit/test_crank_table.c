/*
 * test_crank_table.c - the crank-angle tables (crank_table.c) against the
 * exact formulas of kinematics.c: the two added derivatives, every stored
 * term at thousands of angles (the dead centres, the nodes, densely near
 * top dead centre) for the nominal engine and the corners of the accepted
 * ranges, and piston_eval's torque, inertia and dE/dt against
 * piston_eval_exact.
 */
#include "testutil.h"

#include <stdlib.h>

#include "model/params.h"
#include "model/kinematics.h"
#include "model/crank_table.h"
#include "model/cylinder.h"
#include "sim/param_table.h"

static engine_model EM;   /* 40 kB: not on the stack */

/* Largest magnitudes over a revolution of the lever A_p f2 and of one
 * cylinder's f2^2 and f2 f3: the scales of the terms that pass through
 * zero. */
typedef struct scales { double lever, f2sq, f2f3; } scales;

static scales
scales_of(const crank_geom *g)
{
	scales sc = { 0.0, 0.0, 0.0 };

	for (int i = 0; i < 7200; i++) {
		crank_point pt;

		crank_eval_angle(g, i * M_PI / 3600.0, &pt);
		sc.lever = fmax(sc.lever, fabs(g->area * pt.f2));
		sc.f2sq = fmax(sc.f2sq, pt.f2 * pt.f2);
		sc.f2f3 = fmax(sc.f2f3, fabs(pt.f2 * pt.f3));
	}
	return sc;
}

/* Worst error of the table at shaft (and cylinder) angle theta, each term
 * against its tolerance's scale. */
static double
error_at(const engine_model *em, const scales *sc, double theta)
{
	double ex[9], p, h, w, s2, s3, e2 = 0.0, e3 = 0.0, worst;

	crank_table_exact(&em->g, em->kappa, theta, ex);
	crank_table_at(&em->tab, theta, &p, &h, &w, &s2, &s3);
	for (int i = 0; i < em->n; i++) {
		crank_point pt;

		crank_eval_angle(&em->g, theta + em->offset[i], &pt);
		e2 += pt.f2 * pt.f2;
		e3 += pt.f2 * pt.f3;
	}
	worst = fabs(p - ex[0]) / ex[0];
	worst = fmax(worst, fabs(w - ex[6]) / ex[6]);
	worst = fmax(worst, fabs(h - ex[3]) / sc->lever);
	worst = fmax(worst, fabs(s2 - e2) / (em->n * sc->f2sq));
	worst = fmax(worst, fabs(s3 - e3) / (em->n * sc->f2f3));
	return worst;
}

/* The dead centres, every node and interval middle, a dense sweep of the
 * two intervals either side of top dead centre, and m angles spread over
 * two revolutions either side of zero. */
static double
worst_error(const engine_model *em, int m)
{
	scales sc = scales_of(&em->g);
	double worst = 0.0, h = em->tab.h;
	const double dead[] = { 0.0, M_PI, -M_PI, 2 * M_PI, 3 * M_PI, -4 * M_PI };

	for (size_t i = 0; i < sizeof dead / sizeof dead[0]; i++)
		worst = fmax(worst, error_at(em, &sc, dead[i]));
	for (int k = 0; k < 2 * em->tab.grid; k++)
		worst = fmax(worst, error_at(em, &sc, 0.5 * k * h));
	for (int k = -400; k <= 400; k++)
		worst = fmax(worst, error_at(em, &sc, k * h / 200.0));
	for (int k = 0; k < m; k++)
		worst = fmax(worst, error_at(em, &sc,
		                             -4 * M_PI + 8 * M_PI * (k + 0.37) / m));
	return worst;
}

/* f4 and f5 by central differences of f3 and f4. */
static void
test_higher_derivatives(void **state)
{
	as_params p;
	crank_geom g;
	const double d = 1e-5;

	(void)state;
	params_defaults(&p);
	p.rod_ratio = 0.5;   /* the largest lambda: the terms in it count */
	crank_geom_init(&g, &p);
	for (double phi = -6.0; phi <= 6.0; phi += 0.29) {
		crank_point lo, hi;
		double f4, f5, f4lo, f4hi, f5lo, f5hi;

		crank_eval_angle(&g, phi - d, &lo);
		crank_eval_angle(&g, phi + d, &hi);
		crank_eval_higher(&g, sin(phi), cos(phi), &f4, &f5);
		crank_eval_higher(&g, sin(phi - d), cos(phi - d), &f4lo, &f5lo);
		crank_eval_higher(&g, sin(phi + d), cos(phi + d), &f4hi, &f5hi);
		assert_near(f4, (hi.f3 - lo.f3) / (2 * d), 1e-8);
		assert_near(f5, (f4hi - f4lo) / (2 * d), 1e-8);
	}
	/* at top dead centre, from the series of Eq. 3.5 in phi */
	{
		double f4, f5, r = g.r, l = g.lambda;

		crank_eval_higher(&g, 0.0, 1.0, &f4, &f5);
		assert_near(f4, 0.0, 1e-15);
		assert_near(f5, r * (-1.0 - 4.0 * l + 3.0 * l * l * l), 1e-14);
	}
}

/* The nominal engine (cr 13, lambda 0.25, kappa 1.4, nine cylinders). */
static void
test_nominal_table(void **state)
{
	as_params p;
	double ex[9], v, h, w, s2, s3;

	(void)state;
	params_defaults(&p);
	engine_model_init(&EM, &p);
	assert_true(EM.tab.grid > 0);
	assert_int_equal(EM.tab.grid % (2 * p.cylinders), 0);
	assert_true(worst_error(&EM, 20000) <= CT_TOL);
	/* at a node the table holds the exact terms */
	for (int k = 0; k < EM.tab.grid; k += 7) {
		double th = k * EM.tab.h;

		crank_table_exact(&EM.g, EM.kappa, th, ex);
		crank_table_at(&EM.tab, th, &v, &h, &w, &s2, &s3);
		assert_rel(v, ex[0], 1e-13);
		assert_rel(w, ex[6], 1e-13);
		assert_near(h, ex[3], 1e-13 * EM.g.area * EM.g.r);
	}
	/* the mean reciprocating inertia from the nodes */
	assert_rel(EM.tab.mean_f2sq, crank_mean_f2_squared(&EM.g), 1e-13);
}

/* The corners of the accepted ranges of compression ratio, rod ratio and
 * kappa (param_table.c) on 1, 2, 9, 14 and 20 cylinders: each gets a table
 * and it meets the tolerance. */
static void
test_extreme_tables(void **state)
{
	const double cr[] = { 2.0, 40.0 }, lam[] = { 0.05, 0.5 };
	const double kap[] = { 1.01, 2.0 };
	const int ncyl[] = { 1, 2, 9, 14, 20 };
	as_params p;

	(void)state;
	for (int a = 0; a < 2; a++)
		for (int b = 0; b < 2; b++)
			for (int c = 0; c < 2; c++)
				for (int d = 0; d < 5; d++) {
					params_defaults(&p);
					p.compression_ratio = cr[a];
					p.rod_ratio = lam[b];
					p.kappa = kap[c];
					p.cylinders = ncyl[d];
					engine_model_init(&EM, &p);
					assert_true(EM.tab.grid > 0);
					assert_true(worst_error(&EM, 3000) <= CT_TOL);
				}
}

/* Off the accepted ranges the grid rule gives up and the exact path is
 * taken, to the last bit. */
static void
test_fallback_is_exact(void **state)
{
	as_params p;
	cyl_state cyl[AS_MAX_CYLINDERS] = { { 0 } };
	double e[AS_MAX_CYLINDERS], de1[AS_MAX_CYLINDERS], de2[AS_MAX_CYLINDERS];

	(void)state;
	params_defaults(&p);
	p.compression_ratio = 200.0;
	p.rod_ratio = 0.5;
	p.kappa = 2.0;
	engine_model_init(&EM, &p);
	assert_int_equal(EM.tab.grid, 0);
	for (int i = 0; i < EM.n; i++) {
		cyl[i].closed = i % 2;
		cyl[i].burning = i % 4 == 1;
		cyl[i].q_in = 5e3;
		e[i] = cyl_charge_invariant(&EM, EM.ivc);
	}
	for (double phi = -3.0; phi < 20.0; phi += 0.77) {
		double t1, t2, i1, i2;

		piston_eval(&EM, phi, 12.0, cyl, e, de1, &t1, &i1);
		piston_eval_exact(&EM, phi, 12.0, cyl, e, de2, &t2, &i2);
		assert_true(t1 == t2 && i1 == i2);
		for (int i = 0; i < EM.n; i++)
			assert_true(de1[i] == de2[i]);
	}
}

/* Torque, inertia and dE/dt of piston_eval against piston_eval_exact over
 * random valve states, charges (atmospheric at closing to firing
 * pressures) and burning cylinders, at shaft angles over many cycles
 * either way. */
static void
check_against_exact(const as_params *p, unsigned seed)
{
	cyl_state cyl[AS_MAX_CYLINDERS] = { { 0 } };
	double e[AS_MAX_CYLINDERS], de1[AS_MAX_CYLINDERS], de2[AS_MAX_CYLINDERS];
	double omega = 15.0;
	scales sc;

	engine_model_init(&EM, p);
	assert_true(EM.tab.grid > 0);
	sc = scales_of(&EM.g);
	srand(seed);
	for (int trial = 0; trial < 3000; trial++) {
		double phi = -60.0 + 300.0 * rand() / RAND_MAX, t1, t2, i1, i2;
		double scale = EM.mp * omega * omega * EM.n * sc.f2f3;
		double de_scale = 0.0;

		for (int i = 0; i < EM.n; i++) {
			double th = cyl_phase(&EM, i, phi);
			crank_point pt;

			cyl[i].closed = rand() % 3 != 0;
			cyl[i].burning = cyl[i].closed && rand() % 3 == 0;
			cyl[i].q_in = 2e4 * rand() / RAND_MAX;
			/* between the charge at closing and 60 times it */
			e[i] = cyl_charge_invariant(&EM, EM.ivc) *
			       (1.0 + 59.0 * rand() / RAND_MAX);
			crank_eval_angle(&EM.g, th, &pt);
			if (cyl[i].closed)
				scale += sc.lever * (e[i] / pow(pt.volume, EM.kappa)
				                     + EM.p_atm);
		}
		piston_eval(&EM, phi, omega, cyl, e, de1, &t1, &i1);
		piston_eval_exact(&EM, phi, omega, cyl, e, de2, &t2, &i2);
		assert_near(t1, t2, CT_TOL * scale);
		assert_rel(i1, i2, 1e-12);
		for (int i = 0; i < EM.n; i++)
			de_scale = fmax(de_scale, fabs(de2[i]));
		for (int i = 0; i < EM.n; i++) {
			if (!cyl[i].burning)
				assert_true(de1[i] == 0.0 && de2[i] == 0.0);
			assert_near(de1[i], de2[i], CT_TOL * de_scale + 1e-300);
		}
	}
}

static void
test_piston_eval_nominal(void **state)
{
	as_params p;

	(void)state;
	params_defaults(&p);
	check_against_exact(&p, 11u);
}

static void
test_piston_eval_extremes(void **state)
{
	as_params p;

	(void)state;
	params_defaults(&p);
	p.compression_ratio = 40.0;
	p.rod_ratio = 0.5;
	p.kappa = 2.0;
	p.cylinders = 14;
	check_against_exact(&p, 12u);
	params_defaults(&p);
	p.compression_ratio = 2.0;
	p.rod_ratio = 0.5;
	p.kappa = 1.01;
	p.cylinders = 1;
	check_against_exact(&p, 13u);
}

/* An angle whose interval count a long cannot hold (a diverging trial
 * stage, a crafted image: the snapshot fuzzer found 1.8e22 intervals) is
 * folded into a revolution pair before the cast; the terms stay the
 * table's, finite and inside the range of one revolution, and a NaN reads
 * as angle 0.  At 2^60 rad every double is a whole multiple of 4 pi's
 * intervals' size, so the folded angle is exact to the grid's interval. */
static void
test_huge_angles_fold(void **state)
{
	as_params p;
	double v, h, w, s2, s3, v0, h0, w0, s20, s30;
	const double huge[] = { 1.5e20, -1.5e20, 1e300, -1e300, 0x1p60 };

	(void)state;
	params_defaults(&p);
	engine_model_init(&EM, &p);
	crank_table_at(&EM.tab, 0.0, &v0, &h0, &w0, &s20, &s30);
	for (size_t i = 0; i < sizeof huge / sizeof huge[0]; i++) {
		crank_table_at(&EM.tab, huge[i], &v, &h, &w, &s2, &s3);
		assert_true(isfinite(v) && isfinite(h) && isfinite(w));
		assert_true(isfinite(s2) && isfinite(s3));
		assert_true(v > 0.0 && w > 0.0 && s2 >= 0.0);
	}
	crank_table_at(&EM.tab, NAN, &v, &h, &w, &s2, &s3);
	assert_rel(v, v0, 1e-15);
	assert_rel(w, w0, 1e-15);
	crank_table_at(&EM.tab, INFINITY, &v, &h, &w, &s2, &s3);
	assert_rel(v, v0, 1e-15);
	/* below the fold nothing changes: a long run's angle, 1e6 rad,
	 * is the table's at that angle */
	crank_table_at(&EM.tab, 1e6, &v, &h, &w, &s2, &s3);
	{
		double ex[9];

		crank_table_exact(&EM.g, EM.kappa, 1e6, ex);
		assert_rel(v, ex[0], 1e-8);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_higher_derivatives),
		cmocka_unit_test(test_nominal_table),
		cmocka_unit_test(test_extreme_tables),
		cmocka_unit_test(test_fallback_is_exact),
		cmocka_unit_test(test_piston_eval_nominal),
		cmocka_unit_test(test_piston_eval_extremes),
		cmocka_unit_test(test_huge_angles_fold),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
