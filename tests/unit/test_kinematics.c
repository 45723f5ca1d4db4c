/*
 * test_kinematics.c - crank geometry (Eqs. 3.5-3.8, 3.16) against the law
 * of cosines, the dead centres and numerical derivatives; the Wiebe
 * function's ends and integral.
 */
#include "testutil.h"

#include "model/params.h"
#include "model/kinematics.h"
#include "model/cylinder.h"
#include "sim/param_table.h"

static as_params P;
static crank_geom G;

static int
setup(void **state)
{
	(void)state;
	params_defaults(&P);
	crank_geom_init(&G, &P);
	return 0;
}

/* Piston travel from the law of cosines (Eqs. A.1-A.4), independent of the
 * lambda form of Eq. 3.5. */
static double
travel_by_cosines(double phi)
{
	double r = P.stroke / 2, l = r / P.rod_ratio;
	double a = r * cos(phi) + sqrt(l * l - r * r * sin(phi) * sin(phi));

	return l + r - a;
}

static void
test_dead_centres(void **state)
{
	crank_point pt;
	double r = P.stroke / 2, lam = P.rod_ratio;
	double area = M_PI / 4 * 0.26 * 0.26, vd = area * 0.33;

	(void)state;
	crank_eval_angle(&G, 0.0, &pt);
	assert_near(pt.x, 0.0, 1e-15);
	assert_near(pt.f2, 0.0, 1e-15);
	assert_near(pt.f3, r * (1 + lam), 1e-12);
	assert_near(pt.volume, vd / 12.0, 1e-15);   /* cr 13: Vc = Vd/12 */
	crank_eval_angle(&G, M_PI, &pt);
	assert_near(pt.x, 2 * r, 1e-12);
	assert_near(pt.f2, 0.0, 1e-12);
	assert_near(pt.f3, r * (-1 + lam), 1e-12);
	assert_near(pt.volume, vd / 12.0 + vd, 1e-12);
}

static void
test_against_cosines_and_derivatives(void **state)
{
	const double h = 1e-5;

	(void)state;
	for (double phi = -6.0; phi <= 6.0; phi += 0.37) {
		crank_point pt, lo, hi;

		crank_eval_angle(&G, phi, &pt);
		crank_eval_angle(&G, phi - h, &lo);
		crank_eval_angle(&G, phi + h, &hi);
		assert_near(pt.x, travel_by_cosines(phi), 1e-12);
		assert_near(pt.f2, (travel_by_cosines(phi + h) -
		                    travel_by_cosines(phi - h)) / (2 * h), 1e-8);
		assert_near(pt.f3, (hi.f2 - lo.f2) / (2 * h), 1e-8);
	}
}

static void
test_compression_pressure_at_tdc(void **state)
{
	engine_model em;
	cyl_state cyl[AS_MAX_CYLINDERS] = { { 0 } };
	double e[AS_MAX_CYLINDERS];
	double r = P.stroke / 2, area = M_PI / 4 * 0.26 * 0.26;
	double v_ivc = area * 0.33 / 12 + area * travel_by_cosines(P.ivc);
	double v_tdc = area * 0.33 / 12;
	double expect;

	(void)state;
	(void)r;
	engine_model_init(&em, &P);
	/* cylinder 1 closes at IVC with atmospheric air ... */
	cyl[0].closed = 1;
	e[0] = cyl_charge_invariant(&em, P.ivc);
	/* ... and is at its firing TDC at phi = 4 pi */
	expect = P.p_atm_abs * pow(v_ivc / v_tdc, P.kappa) - P.p_atm_abs;
	assert_rel(cyl_pressure_g(&em, 0, 4 * M_PI, cyl, e), expect, 1e-12);
	/* about 31 bar gauge: Miller closing leaves an effective ratio ~11.9 */
	assert_true(expect > 29e5 && expect < 33e5);
}

static void
test_open_cylinder_gives_no_torque(void **state)
{
	engine_model em;
	cyl_state cyl[AS_MAX_CYLINDERS] = { { 0 } };
	double e[AS_MAX_CYLINDERS] = { 0 }, tq, inertia;

	(void)state;
	P.piston_mass = 0.0;           /* gas force alone */
	engine_model_init(&em, &P);
	for (double phi = 0.1; phi < 12.0; phi += 0.5) {
		piston_eval(&em, phi, 10.0, cyl, e, NULL, &tq, &inertia);
		assert_near(tq, 0.0, 1e-12);
	}
	/* a closed cylinder at atmospheric pressure at its own volume: none */
	cyl[0].closed = 1;
	e[0] = cyl_charge_invariant(&em, 1.0);
	piston_eval(&em, 1.0, 10.0, cyl, e, NULL, &tq, &inertia);
	assert_near(tq, 0.0, 1e-9);
	params_defaults(&P);
}

/* At constant speed the mass force does no net work over a revolution. */
static void
test_mass_force_work_per_revolution(void **state)
{
	engine_model em;
	cyl_state cyl[AS_MAX_CYLINDERS] = { { 0 } };
	double e[AS_MAX_CYLINDERS] = { 0 }, tq, inertia, work = 0, peak = 0;
	const int n = 4000;

	(void)state;
	P.cylinders = 1;   /* in nine cylinders the mass forces cancel */
	engine_model_init(&em, &P);
	for (int i = 0; i < n; i++) {
		piston_eval(&em, 2 * M_PI * i / n, 20.0, cyl, e, NULL, &tq, &inertia);
		work += tq * 2 * M_PI / n;
		peak = fmax(peak, fabs(tq));
	}
	assert_true(peak > 1.0);   /* there is a force ... */
	assert_near(work, 0.0, 1e-9 * peak);   /* ... that does no work */
	params_defaults(&P);
}

static void
test_wiebe(void **state)
{
	engine_model em;
	double sum = 0.0, d = P.comb_duration;
	const int n = 20000;

	(void)state;
	engine_model_init(&em, &P);
	assert_near(wiebe_fraction(&em, 0.0), 0.0, 0.0);
	assert_near(wiebe_fraction(&em, d), 1.0, 1e-15);
	for (int i = 0; i < n; i++)
		sum += wiebe_slope(&em, (i + 0.5) * d / n) * d / n;
	assert_near(sum, 1.0, 1e-7);
	/* half burned where 1 - exp(-a y^4) = (1 - e^-a)/2 */
	{
		double y = pow(-log(1 - 0.5 * (1 - exp(-5.0))) / 5.0, 0.25);
		assert_near(wiebe_fraction(&em, y * d), 0.5, 1e-12);
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(test_dead_centres, setup),
		cmocka_unit_test_setup(test_against_cosines_and_derivatives, setup),
		cmocka_unit_test_setup(test_compression_pressure_at_tdc, setup),
		cmocka_unit_test_setup(test_open_cylinder_gives_no_torque, setup),
		cmocka_unit_test_setup(test_mass_force_work_per_revolution, setup),
		cmocka_unit_test_setup(test_wiebe, setup),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
