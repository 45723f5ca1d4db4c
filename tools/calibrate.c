/*
 * calibrate.c - measure the nominal scenario against the Chapter 5 targets
 * and the statements of Sections 2.1.2, 6.4 and 6.7 for a candidate
 * air-motor law (src/model/airmotor.h, constants in tools/starter_model.h),
 * so the shipped catalogue's constants can be chosen and their fit
 * reported (README, "Calibration").
 *
 *   make calibrate ARGS='[model-key=value ...] [param.name=value ...]'
 * Prints each target with the thesis's figure and the model's value.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "starter_model.h"

#include "airstart/sim.h"
#include "sim/scenario_impl.h"
#include "model/friction.h"
#include "control/allocation.h"
#include "sim/engine_impl.h"
#include "airstart/physics.h"


typedef struct purge_window { double t0, t1, lo, hi, first, last; } purge_window;

static void
on_sample(void *ud, const as_sample *smp)
{
	purge_window *r = ud;

	if (smp->t < r->t0 || smp->t > r->t1)
		return;
	if (isnan(r->first))
		r->first = smp->speed;
	r->last = smp->speed;
	if (smp->speed < r->lo)
		r->lo = smp->speed;
	if (smp->speed > r->hi)
		r->hi = smp->speed;
}

/* One start to its outcome; the run goes on until the release valve has
 * shut, so the bottle's end pressure includes the air the free-running
 * starter drew after disengagement. */
static as_sim *
run_start(const as_scenario *sc, purge_window *pw)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (!s || as_sim_start(s, err, sizeof err)) {
		fprintf(stderr, "calibrate: %s\n", err);
		exit(1);
	}
	if (pw)
		as_sim_set_trace(s, on_sample, pw, 0.001);
	if (as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) >= AS_ERR_STATE) {
		fprintf(stderr, "calibrate: %s\n", err);
		exit(1);
	}
	return s;
}

static int
reaches_fuel_on_speed(const as_scenario *sc, double setpoint_bar)
{
	static as_scenario t;
	as_sim *s;
	int ok;

	t = *sc;
	t.p.control_mode = AS_MODE_FIXED;
	t.p.setpoint = setpoint_bar * 1e5;
	t.p.tank_volume = 10.0;
	t.p.tank_pressure = 30e5;
	s = run_start(&t, NULL);
	ok = isfinite(as_sim_metrics(s)->t_fuel_on_speed_s);
	as_sim_free(s);
	return ok;
}

static void
report_start(const char *label, as_sim *s, const purge_window *pw)
{
	const as_metrics *m = as_sim_metrics(s);

	printf("%s: %s (%s)\n", label, m->success ? "success" : "FAILURE",
	       m->reason);
	printf("  80 rpm at %.2f s, fuel-on %.2f s, first combustion %.2f s, "
	       "disengage %.2f s, outcome %.2f s\n", m->t_fuel_on_speed_s,
	       m->t_fuel_on_s, m->t_ignition_s, m->t_disengage_s, m->t_end_s);
	printf("  bottle %.2f -> %.2f bar with the valve shut, air %.3f kg\n",
	       m->bottle_start_bar, m->bottle_end_bar, m->air_used_kg);
	if (pw)
		printf("  purge speed %.1f .. %.1f rpm over %.1f .. %.1f s "
		       "(%.1f rpm first, %.1f rpm last)\n", pw->lo * AS_RPM,
		       pw->hi * AS_RPM, pw->t0, pw->t1, pw->first * AS_RPM,
		       pw->last * AS_RPM);
}

/* Purge speeds of a start: the window from 1 s after the fuel-on speed
 * to fuel-on, where the speed has flattened. */
static as_sim *
purge_run(const as_scenario *sc, purge_window *pw)
{
	as_sim *s = run_start(sc, NULL);
	const as_metrics *m = as_sim_metrics(s);
	purge_window w = { m->t_fuel_on_speed_s + 1.0, m->t_fuel_on_s, 1e9, -1e9,
	                   NAN, NAN };

	as_sim_free(s);
	*pw = w;
	return run_start(sc, pw);
}

static double
crank_air(const as_scenario *sc, double bar)
{
	static as_scenario t;
	as_sim *s;
	double air;

	t = *sc;
	t.p.tank_volume = 1.5;
	t.p.tank_pressure = bar * 1e5;
	t.p.control_mode = AS_MODE_ONOFF;
	t.p.fuel_logic = AS_FUEL_CRANK;
	s = run_start(&t, NULL);
	air = as_sim_metrics(s)->air_used_kg;
	as_sim_free(s);
	return air;
}

int
main(int argc, char **argv)
{
	as_airmotor mdl = starter_model_default();
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	static as_scenario t;
	double lo = 5.0, hi = 30.0;

	if (!sc) {
		fprintf(stderr, "calibrate: %s\n", err);
		return 1;
	}
	for (int i = 1; i < argc; i++) {
		char name[128];
		const char *eq = strchr(argv[i], '=');
		if (!eq || starter_model_set(&mdl, argv[i]) == 0)
			continue;
		snprintf(name, sizeof name, "%.*s", (int)(eq - argv[i]), argv[i]);
		if (as_scenario_set(sc, name, eq + 1, err, sizeof err)) {
			fprintf(stderr, "calibrate: %s\n", err);
			return 2;
		}
	}
	starter_model_fill(&mdl, &sc->cat);

	if (!reaches_fuel_on_speed(sc, hi))
		printf("target 1: not even %.1f bar reaches 80 rpm\n", hi);
	else {
		while (hi - lo > 0.02) {
			double mid = 0.5 * (lo + hi);
			if (reaches_fuel_on_speed(sc, mid))
				hi = mid;
			else
				lo = mid;
		}
		printf("target 1: least constant supply that accelerates from rest "
		       "to 80 rpm %.2f bar (thesis about 14.2)\n", hi);
	}
	{
		purge_window pw;
		as_sim *s = purge_run(sc, &pw);
		report_start("target 2: 24.9 bar, 0.5 m3, onoff", s, &pw);
		as_sim_free(s);
	}
	{
		purge_window pw;
		as_sim *s;
		t = *sc;
		t.p.tank_pressure = 14.9e5;
		s = purge_run(&t, &pw);
		report_start("target 3: 14.9 bar", s, &pw);
		as_sim_free(s);
	}
	{
		int n = 0, fail = 0;
		t = *sc;
		printf("target 4: consecutive starts, 0.5 m3 from 24.9 bar:");
		while (!fail && n <= 10) {
			as_sim *s = run_start(&t, NULL);
			const as_metrics *m = as_sim_metrics(s);
			printf(" %.1f%s", m->bottle_start_bar, m->success ? "ok" : "x");
			t.p.tank_pressure = m->bottle_end_bar * 1e5;
			n += m->success;
			fail = !m->success;
			as_sim_free(s);
		}
		printf(" -> %d starts (thesis: two)\n", n);
	}
	{
		purge_window pw;
		as_sim *s;
		t = *sc;
		t.p.control_mode = AS_MODE_FIXED;
		t.p.setpoint = 14.2e5;
		s = purge_run(&t, &pw);
		report_start("6.7: fixed 14.2 bar valve, 24.9 bar", s, &pw);
		as_sim_free(s);
	}
	{
		double pk[3];
		const double bar[3] = { 20.0, 30.0, 30.0 }, vol[3] = { 0.5, 0.5, 1.5 };
		for (int i = 0; i < 3; i++) {
			as_sim *s;
			t = *sc;
			t.p.tank_pressure = bar[i] * 1e5;
			t.p.tank_volume = vol[i];
			s = run_start(&t, NULL);
			pk[i] = as_sim_metrics(s)->max_purge_rpm;
			as_sim_free(s);
		}
		printf("6.4: onoff purge peak %.1f rpm from 20 bar, %.1f rpm from 30 "
		       "bar (0.5 m3), %.1f rpm from 30 bar (1.5 m3); disengagement "
		       "150 rpm\n", pk[0], pk[1], pk[2]);
	}
	{
		double a30 = crank_air(sc, 30.0), a20 = crank_air(sc, 20.0);
		printf("air: onoff, crank purge, 1.5 m3: %.3f kg from 30 bar, %.3f kg "
		       "from 20 bar, ratio %.3f (an air motor: about the inlet "
		       "density's 1.5)\n", a30, a20, a30 / a20);
	}
	{
		char e2[256];
		as_sim *s = as_sim_new(sc, e2, sizeof e2);
		double w_ref = s->p.on_speed + s->p.ripple;
		double need = 1.2 * friction_torque(&s->p, w_ref);
		printf("Eq. 6.20: torque %.0f Nm (1.2 x friction) at %.1f rpm needs "
		       "%.2f bar (thesis 4.5 bar; there %.0f Nm)\n", need,
		       w_ref * AS_RPM, alloc_pressure(&s->model->cat, need, w_ref) / 1e5,
		       cat_torque(&s->model->cat, w_ref, 4.5e5));
		printf("free-running starter: %.0f rpm at 5 bar, %.0f at 15, %.0f "
		       "at 25, %.0f at 30 (engine side); over-speed governor "
		       "%.0f..%.0f rpm\n", cat_free_speed(&s->model->cat, 5e5, NULL) * AS_RPM,
		       cat_free_speed(&s->model->cat, 15e5, NULL) * AS_RPM,
		       cat_free_speed(&s->model->cat, 25e5, NULL) * AS_RPM,
		       cat_free_speed(&s->model->cat, 30e5, NULL) * AS_RPM,
		       mdl.gov_start * AS_RPM, mdl.gov_end * AS_RPM);
		printf("ripple: pistons +-%.2f rpm at 80 rpm, +-%.2f rpm at 110 rpm "
		       "(thesis about +-5)\n", piston_ripple(&s->model->em, 80 / AS_RPM) * AS_RPM,
		       piston_ripple(&s->model->em, 110 / AS_RPM) * AS_RPM);
		as_sim_free(s);
	}
	as_scenario_free(sc);
	return 0;
}
