/*
 * test_engine.c - the assembled engine: energy conservation of the
 * motored engine, stiction, misfire, mass balance of the bottle, the
 * integrator's order, and bit-for-bit repeatability.
 */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "airstart/sim.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"
#include "sim/integrator.h"
#include "model/cylinder.h"

#define DEG (M_PI / 180.0)

static as_sim *
new_sim(const as_scenario *sc)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (!s)
		fail_msg("as_sim_new: %s", err);
	return s;
}

static as_sim *
run_start(const as_scenario *sc)
{
	char err[256];
	as_sim *s = new_sim(sc);

	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_true(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) <
	            AS_ERR_STATE);
	return s;
}

/* Spin the shaft up by hand (no start: no starter, no fuel) and let it
 * coast with friction off. */
static as_sim *
motored(as_scenario *sc, double omega)
{
	as_sim *s;

	sc->p.f_scale = 0.0;
	/* these tests check the model's energy balance to 1e-7 and a hand
	 * figure of the loss per cycle to 1e-4: the integrator is held to
	 * 5 deg steps for them (the default 20 deg meets the engine's
	 * accuracy check, 0.05 rpm against a run ten times finer, not a
	 * balance of 23 J in 33.7 kJ) */
	sc->p.max_step_angle = 5.0 * DEG;
	s = new_sim(sc);
	s->stuck = 0;
	s->dir = 1;
	s->y[Y_OMEGA] = omega;
	sim_refresh(s);
	return s;
}

static double
kinetic(const as_sim *s)
{
	double tq, inertia;

	piston_eval(&s->model->em, s->y[Y_PHI], s->y[Y_OMEGA], s->cyl, s->y + Y_E0,
	            NULL, &tq, &inertia);
	return 0.5 * inertia * s->y[Y_OMEGA] * s->y[Y_OMEGA];
}

static void
cycle(as_sim *s)
{
	char err[256];

	assert_int_equal(as_sim_run(s, AS_RUN_REVS, 2.0, 0, err, sizeof err),
	                 AS_OK);
}

/* Valves at the dead centres: after the first cycle (whose charges were
 * trapped at arbitrary volumes) every cycle returns the same speed at the
 * same angle, mass forces and angle-dependent inertia included. */
static void
test_motored_conserves_energy(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s;
	double k1;

	(void)state;
	sc->p.ivc = 540 * DEG;
	sc->p.evo = 180 * DEG;
	s = motored(sc, 15.0);
	cycle(s);
	k1 = kinetic(s);
	for (int i = 0; i < 3; i++) {
		cycle(s);
		assert_rel(kinetic(s), k1, 1e-7);
	}
	/* the revolution goal lands on whole cycles */
	assert_near(remainder(s->y[Y_PHI], 4 * M_PI), 0.0, 1e-9);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* With Table B.3's timing each cylinder loses, every cycle, the work of
 * a charge trapped at V_ivc and released at V_evo > V_ivc:
 * W = (p0 V_ivc - p_evo V_evo)/(kappa-1) - p0 (V_evo - V_ivc). */
static void
test_motored_loss_per_cycle(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = motored(sc, 15.0);
	crank_point ivc, evo;
	double k = sc->p.kappa, p0 = sc->p.p_atm_abs, w, p_evo, k1, k2;

	(void)state;
	crank_eval_angle(&s->model->em.g, sc->p.ivc, &ivc);
	crank_eval_angle(&s->model->em.g, sc->p.evo, &evo);
	p_evo = p0 * pow(ivc.volume / evo.volume, k);
	w = (p0 * ivc.volume - p_evo * evo.volume) / (k - 1) -
	    p0 * (evo.volume - ivc.volume);
	assert_true(w < 0.0);   /* over-expansion: a small loss */
	cycle(s);
	k1 = kinetic(s);
	cycle(s);
	k2 = kinetic(s);
	/* a difference of two 44 kJ energies: 1e-4 of 23 J is 5e-8 of each */
	assert_rel(k2 - k1, 9 * w, 1e-4);
	as_sim_free(s);
	as_scenario_free(sc);
}

typedef struct span { double lo, hi; } span;

static void
track_speed(void *ud, const as_sample *smp)
{
	span *sp = ud;

	sp->lo = fmin(sp->lo, smp->speed);
	sp->hi = fmax(sp->hi, smp->speed);
}

/* The ripple estimate (A_w,max of Eq. 6.17) against the ripple of a
 * motored engine simulated through a whole steady cycle. */
static void
test_ripple_estimate(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = motored(sc, 11.5);
	span sp = { INFINITY, -INFINITY };
	double est;

	(void)state;
	/* the first cycle's charges are not the steady ones (and take the
	 * shaft down to about 9.4 rad/s) */
	cycle(s);
	as_sim_set_trace(s, track_speed, &sp, 1e-4);
	cycle(s);
	est = piston_ripple(&s->model->em, 0.5 * (sp.hi + sp.lo));
	assert_rel(0.5 * (sp.hi - sp.lo), est, 0.03);
	/* a few rpm at the fuel-on speed, as the thesis's +-5 rpm says */
	est = piston_ripple(&s->model->em, sc->p.on_speed) * 60 / (2 * M_PI);
	assert_true(est > 2.0 && est < 6.0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* Below break-away the shaft does not move at all. */
static void
test_stiction(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s;
	const as_metrics *m;

	(void)state;
	sc->p.tank_pressure = 4.0e5;   /* starter 4260 x 4 / 14.2 = 1200 Nm < 1400 Nm */
	s = run_start(sc);
	m = as_sim_metrics(s);
	assert_true(m->ended && !m->success);
	assert_non_null(strstr(m->reason, "no break-away"));
	assert_near(s->y[Y_PHI], sc->p.crank_angle, 0.0);
	assert_near(s->y[Y_OMEGA], 0.0, 0.0);
	assert_true(s->stuck);
	as_sim_free(s);
	/* above break-away (4260 x 5.5 / 14.2 = 1650 Nm) it moves (and may
	 * stall on compression) */
	sc->p.tank_pressure = 5.5e5;
	s = run_start(sc);
	assert_true(s->y[Y_PHI] > sc->p.crank_angle);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A misfiring cylinder burns nothing; its gas goes to the manifold. */
static void
test_misfire(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = new_sim(sc);
	char err[256];
	int others_burned = 0;
	double peak_nominal;

	(void)state;
	as_sim_set_misfire(s, 1u);   /* cylinder 1 */
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	while (!s->seq.ended) {
		assert_true(as_sim_run(s, AS_RUN_TIME, 0.002, 0, err, sizeof err) <
		            AS_ERR_STATE);
		assert_near(s->cyl[0].q_in, 0.0, 0.0);
		for (int i = 1; i < 9; i++)
			others_burned |= s->cyl[i].q_in > 0.0;
	}
	assert_true(others_burned);
	assert_true(as_sim_metrics(s)->success);
	as_sim_free(s);

	s = run_start(sc);
	peak_nominal = as_sim_metrics(s)->gas_peak_lel;
	as_sim_free(s);
	/* all nine misfire: no ignition, more gas than a normal start */
	s = new_sim(sc);
	as_sim_set_misfire(s, 0x1ffu);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	assert_false(as_sim_metrics(s)->success);
	assert_true(isnan(as_sim_metrics(s)->t_ignition_s));
	assert_true(as_sim_metrics(s)->gas_peak_lel > peak_nominal);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* The bottle's mass balances the air used, and P/rho^kappa holds. */
static void
test_bottle_balance(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *s = new_sim(sc);
	char err[256];
	double m0 = s->y[Y_MASS], t0 = s->y[Y_TEMP], inv0, inv1;

	(void)state;
	as_sample smp;
	double gas_m0, gas_m1;

	inv0 = tank_pressure(&s->p, m0, t0) / pow(m0, s->p.kappa);
	as_sim_start(s, err, sizeof err);
	as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	assert_rel(m0 - s->y[Y_MASS], s->y[Y_AIR], 1e-9);
	/* the air the start reports against the bottle's own balance: the
	 * ideal-gas mass m = P V / (R T) from the scenario's pressure and
	 * temperature at the button and the gauges at the end */
	as_sim_sample(s, &smp);
	gas_m0 = (sc->p.tank_pressure + sc->p.p_atm_abs) * sc->p.tank_volume /
	         (sc->p.gas_constant * sc->p.tank_temperature);
	gas_m1 = (smp.p_tank + sc->p.p_atm_abs) * sc->p.tank_volume /
	         (sc->p.gas_constant * smp.t_tank);
	assert_true(gas_m0 - gas_m1 > 0.5);   /* a start draws kilograms */
	assert_rel(as_sim_metrics(s)->air_used_kg, gas_m0 - gas_m1, 1e-9);
	inv1 = tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) /
	       pow(s->y[Y_MASS], s->p.kappa);
	assert_rel(inv1, inv0, 1e-6);
	assert_true(s->y[Y_TEMP] < t0);   /* expansion cools the bottle */
	as_sim_free(s);
	as_scenario_free(sc);
}

static int
decay(void *ctx, double t, const double *y, double *f)
{
	(void)ctx;
	f[0] = -y[0] + cos(t);
	return 0;
}

/* Fifth order: halving the step divides the error by about 32. */
static void
test_integrator_order(void **state)
{
	double atol[1] = { 1e-12 };
	rk_tol tol = { 1e-12, atol };
	double errs[2];

	(void)state;
	for (int k = 0; k < 2; k++) {
		int n = 10 << k;
		double h = 2.0 / n, y[1] = { 1.0 }, f[1], y1[1], f1[1], t = 0;
		decay(NULL, 0, y, f);
		for (int i = 0; i < n; i++) {
			assert_true(rk_step(decay, NULL, 1, t, y, f, h, &tol, y1, f1, NULL) >= 0);
			y[0] = y1[0];
			f[0] = f1[0];
			t += h;
		}
		/* y = (cos t + sin t)/2 + e^-t / 2 */
		errs[k] = fabs(y[0] - (0.5 * (cos(2.0) + sin(2.0)) + 0.5 * exp(-2.0)));
	}
	assert_true(errs[0] / errs[1] > 25 && errs[0] / errs[1] < 40);
}

/* The dense output inside one step: exact at both ends, and its local
 * error at mid-step falls as h^5 (halving h divides it by about 32),
 * where the cubic Hermite's falls as h^4 (by about 16). */
static void
test_integrator_dense_order(void **state)
{
	double atol[1] = { 1e-12 };
	rk_tol tol = { 1e-12, atol };
	double e_dense[2], e_herm[2];

	(void)state;
	for (int k = 0; k < 2; k++) {
		double h = 0.1 / (1 << k), y[1] = { 1.0 }, f[1], y1[1], f1[1];
		double mid[1], ends[1], exact;
		rk_stages st;

		decay(NULL, 0, y, f);
		assert_true(rk_step(decay, NULL, 1, 0.0, y, f, h, &tol, y1, f1,
		                    &st) >= 0);
		rk_dense(1, h, 0.0, y, f, y1, f1, &st, ends);
		assert_true(ends[0] == y[0]);
		rk_dense(1, h, 1.0, y, f, y1, f1, &st, ends);
		assert_true(fabs(ends[0] - y1[0]) <= 1e-15);
		exact = 0.5 * (cos(h / 2) + sin(h / 2)) + 0.5 * exp(-h / 2);
		rk_dense(1, h, 0.5, y, f, y1, f1, &st, mid);
		e_dense[k] = fabs(mid[0] - exact);
		/* the cubic Hermite through both ends, at mid-step */
		mid[0] = 0.5 * (y[0] + y1[0]) + h / 8.0 * (f[0] - f1[0]);
		e_herm[k] = fabs(mid[0] - exact);
	}
	assert_true(e_dense[0] / e_dense[1] > 25 && e_dense[0] / e_dense[1] < 40);
	assert_true(e_herm[0] / e_herm[1] > 12 && e_herm[0] / e_herm[1] < 20);
	assert_true(e_dense[1] < e_herm[1]);
}

static void
count_samples(void *ud, const as_sample *smp)
{
	(void)smp;
	++*(int *)ud;
}

/* The same scenario and commands give the same numbers bit for bit; a
 * copy continues exactly like the original; a trace changes nothing. */
static void
test_repeatable(void **state)
{
	as_scenario *sc = tu_nominal();
	as_sim *a = run_start(sc), *b, *c, *d;
	char err[256];
	int samples = 0;

	(void)state;
	b = new_sim(sc);
	as_sim_set_trace(b, count_samples, &samples, 0.01);
	as_sim_start(b, err, sizeof err);
	as_sim_run(b, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	assert_true(samples > 500);
	assert_memory_equal(as_sim_metrics(a), as_sim_metrics(b),
	                    sizeof(as_metrics));
	assert_memory_equal(a->y, b->y, a->ny * sizeof a->y[0]);

	c = new_sim(sc);
	as_sim_start(c, err, sizeof err);
	as_sim_run(c, AS_RUN_TIME, 3.0, 0, err, sizeof err);
	d = as_sim_dup(c);
	as_sim_run(c, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	as_sim_run(d, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	assert_memory_equal(as_sim_metrics(c), as_sim_metrics(d),
	                    sizeof(as_metrics));
	assert_memory_equal(c->y, d->y, c->ny * sizeof c->y[0]);
	/* stopping at 3 s splits a step: the same start to within tolerance */
	assert_rel(as_sim_metrics(c)->air_used_kg, as_sim_metrics(a)->air_used_kg,
	           1e-6);
	as_sim_free(a);
	as_sim_free(b);
	as_sim_free(c);
	as_sim_free(d);
	as_scenario_free(sc);
}

/* The default tolerances are within the accuracy the engine promises: air
 * used within 0.1 % of a run ten times finer. */
static void
test_accuracy_against_fine_run(void **state)
{
	as_scenario *sc = tu_nominal(), *fine = as_scenario_dup(sc);
	as_sim *a, *b;

	(void)state;
	fine->p.rtol /= 10;
	fine->p.max_step_angle /= 10;
	a = run_start(sc);
	b = run_start(fine);
	assert_rel(as_sim_metrics(a)->air_used_kg, as_sim_metrics(b)->air_used_kg,
	           1e-3);
	assert_near(as_sim_metrics(a)->t_disengage_s,
	            as_sim_metrics(b)->t_disengage_s, 1e-3);
	as_sim_free(a);
	as_sim_free(b);
	as_scenario_free(sc);
	as_scenario_free(fine);
}

/* fuel.purge_factor 0 asks for no purge: the purge reads 100 % at rest,
 * purge-complete is the start's own instant, and the crank logic admits
 * gas the moment the fuel-on speed is reached (the two events share t). */
static void
test_no_purge(void **state)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_sample smp;
	double t_speed = NAN, t_purge = NAN;

	(void)state;
	sc->p.purge_factor = 0.0;
	sc->p.fuel_logic = AS_FUEL_CRANK;
	as_sim *s = new_sim(sc);
	as_sim_sample(s, &smp);
	assert_near(smp.purge, 1.0, 0.0);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err);
	for (int i = 0; i < as_sim_event_count(s); i++) {
		const as_event *e = as_sim_event_at(s, i);
		if (e->kind == AS_EV_PURGE_COMPLETE)
			t_purge = e->t;
		if (e->kind == AS_EV_FUEL_ON_SPEED)
			t_speed = e->t;
	}
	assert_near(t_purge, 0.0, 0.0);
	assert_true(isfinite(t_speed));
	assert_near(as_sim_metrics(s)->t_fuel_on_s, t_speed, 0.0);
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A break-away that no catalogue pressure gives is said in words: the
 * reason names the torque needed (1e6 N m) and no inf or nan. */
static void
test_breakaway_beyond_catalogue(void **state)
{
	as_scenario *sc = tu_nominal();

	(void)state;
	sc->p.f_static = 1e6;
	as_sim *s = run_start(sc);
	const char *why = as_sim_metrics(s)->reason;
	assert_non_null(strstr(why, "needs 1000000 Nm, no supply pressure "
	                       "gives it"));
	assert_null(strstr(why, "inf"));
	assert_null(strstr(why, "nan"));
	as_sim_free(s);
	as_scenario_free(sc);
}

/* A parameter pair that set would refuse (a scenario filled by a
 * program) is refused by as_sim_new with the same message. */
static void
test_new_refuses_bad_pair(void **state)
{
	char err[512] = "";
	as_scenario *sc = tu_nominal();

	(void)state;
	sc->p.sample_time = 0.001;
	sc->p.valve_delay = 0.3;
	assert_null(as_sim_new(sc, err, sizeof err));
	assert_non_null(strstr(err, "valve.delay 0.3 s is 300 samples"));
	as_scenario_free(sc);
}

/* A trace callback that cannot write raises the interrupt flag: the run
 * stops after the step in progress.  Rows go at 0, dt, 2 dt, ...; the
 * fifth (t = 4 dt) fails; no step is longer than 0.1 s, so the run stands
 * in [0.04, 0.14) s, and once the flag is down a later run goes on. */
typedef struct failing_trace {
	as_interrupt_flag flag;
	int rows;
} failing_trace;

static void
fail_fifth(void *ud, const as_sample *smp)
{
	failing_trace *ft = ud;

	(void)smp;
	if (++ft->rows == 5)
		ft->flag = 1;
}

static void
test_trace_failure_stops(void **state)
{
	char err[256];
	as_scenario *sc = tu_nominal();
	as_sim *s = new_sim(sc);
	as_sample smp;
	static failing_trace ft;

	(void)state;
	as_sim_set_trace(s, fail_fifth, &ft, 0.01);
	as_sim_set_interrupt(s, &ft.flag);
	assert_int_equal(as_sim_start(s, err, sizeof err), 0);
	assert_int_equal(as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err),
	                 AS_INTERRUPTED);
	assert_true(ft.rows >= 5);
	as_sim_sample(s, &smp);
	assert_true(smp.t >= 0.04 - 1e-12 && smp.t < 0.04 + 0.1);
	ft.flag = 0;
	as_sim_set_trace(s, NULL, NULL, 0.0);
	assert_true(as_sim_run(s, AS_RUN_TIME, 0.5, 0, err, sizeof err) <
	            AS_ERR_STATE);
	as_sim_free(s);
	as_scenario_free(sc);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_motored_conserves_energy),
		cmocka_unit_test(test_motored_loss_per_cycle),
		cmocka_unit_test(test_ripple_estimate),
		cmocka_unit_test(test_stiction),
		cmocka_unit_test(test_misfire),
		cmocka_unit_test(test_bottle_balance),
		cmocka_unit_test(test_integrator_order),
		cmocka_unit_test(test_integrator_dense_order),
		cmocka_unit_test(test_repeatable),
		cmocka_unit_test(test_accuracy_against_fine_run),
		cmocka_unit_test(test_no_purge),
		cmocka_unit_test(test_breakaway_beyond_catalogue),
		cmocka_unit_test(test_new_refuses_bad_pair),
		cmocka_unit_test(test_trace_failure_stops),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
